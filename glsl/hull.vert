#version 450
// Inverted-hull outline, vertex stage: the model pushed out along its smoothed normals
// (welded across hard edges so the hull does not tear). Width in pixels: the offset is
// made in clip space, so it is the same on screen at any distance. Width in model units:
// the offset is made in object space, so a far model gets a thinner outline.
#include "frame.glsl"
#include "material.glsl"

// Fixed per pipeline (src/passes/outline.rs): offset in model units, else in pixels.
layout(constant_id = 0) const bool WORLD_WIDTH = false;

layout(location = 0) in vec3 in_position;
layout(location = 3) in vec3 in_smooth_normal;

void main() {
    vec3 n = normalize(in_smooth_normal);
    if (WORLD_WIDTH) {
        gl_Position = frame.mvp * vec4(in_position + n * frame.outline.y, 1.0);
        return;
    }
    vec4 clip = frame.mvp * vec4(in_position, 1.0);
    vec3 nv = mat3(frame.normal_matrix) * n;
    // The normal's direction on screen, in pixels; offset by outline.x pixels along it.
    vec2 dir = (frame.proj * vec4(nv, 0.0)).xy * frame.viewport.xy;
    float len = length(dir);
    if (len > 1e-8) {
        clip.xy += dir / len * frame.outline.x * 2.0 * frame.viewport.zw * clip.w;
    }
    gl_Position = clip;
}
