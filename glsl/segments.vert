#version 450
// Segment drawing: each instance is one extracted segment, expanded here into a
// screen-aligned quad `lines.z` pixels wide, with square caps of half the width so that
// consecutive segments join without gaps (GL: what glLineWidth cannot do portably).
#include "frame.glsl"
#include "line_buffers.glsl"

layout(location = 0) out float v_alpha;

const vec2 CORNERS[6] = vec2[6](vec2(0, -1), vec2(1, -1), vec2(1, 1), vec2(0, -1), vec2(1, 1), vec2(0, 1));

void main() {
    if (uint(gl_InstanceIndex) >= draw.max_segments) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // past the far plane: clipped
        v_alpha = 0.0;
        return;
    }
    Segment s = segments[gl_InstanceIndex];
    vec2 corner = CORNERS[gl_VertexIndex];
    mat4 mvp = frame.proj * frame.view * frame.model;
    vec4 ca = mvp * vec4(s.a.xyz, 1.0);
    vec4 cb = mvp * vec4(s.b.xyz, 1.0);
    vec2 half_size = 0.5 * frame.viewport.xy;
    vec2 sa = ca.xy / ca.w * half_size;
    vec2 sb = cb.xy / cb.w * half_size;
    vec2 dir = sb - sa;
    float len = length(dir);
    dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
    vec2 normal = vec2(-dir.y, dir.x);
    vec4 c = corner.x < 0.5 ? ca : cb;
    float w = 0.5 * frame.lines.x;
    vec2 offset_px = normal * corner.y * w + dir * (corner.x < 0.5 ? -w : w);
    c.xy += offset_px / half_size * c.w;
    gl_Position = c;
    v_alpha = corner.x < 0.5 ? s.a.w : s.b.w;
}
