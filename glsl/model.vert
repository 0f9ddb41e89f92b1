#version 450
// Model pass, vertex stage: transforms to clip space and hands the fragment stage
// view-space position and normal (lighting is per fragment, as in the report), the normal
// once more without interpolation (flat shading), and the texture coordinate.
//
// Each output exists only in the interface variants that need it (HAS_SURFACE, HAS_FLAT,
// HAS_UV, HAS_LINES: build.rs compiles all 16, model/interface.rs picks one per style). A
// CPU rasterizer sets up and interpolates every varying the fragment stage declares, read
// or not; GL 3 linked one program with all of them.
#include "frame.glsl"
#include "model_variant.glsl"
#include "lines.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_uvw;
layout(location = 3) in vec3 in_smooth_normal;
layout(location = 4) in vec3 in_pdir1;
layout(location = 5) in vec2 in_k;
layout(location = 6) in vec4 in_dcurv;

#if HAS_SURFACE
layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
#endif
#if HAS_FLAT
layout(location = 2) flat out vec3 v_flat_normal;
#endif
#if HAS_UV
layout(location = 3) out vec2 v_uv;
#endif
#if HAS_LINES
layout(location = 4) out vec4 v_lines; // ndotv, kr, SC test (num - t ndotv), ndotv for the fade
#endif

void main() {
#if HAS_SURFACE
    v_position = (frame.model_view * vec4(in_position, 1.0)).xyz;
    v_normal = mat3(frame.normal_matrix) * in_normal;
#endif
#if HAS_FLAT
    v_flat_normal = mat3(frame.normal_matrix) * in_normal;
#endif
#if HAS_UV
    // OBJ's v axis points up, Vulkan's image rows go down.
    v_uv = vec2(in_uvw.x, 1.0 - in_uvw.y);
#endif
    // The same product as every other pass (outline, floor, lines), so depths agree.
    gl_Position = frame.mvp * vec4(in_position, 1.0);
#if HAS_LINES
    v_lines = vec4(0.0);
    if (BAND_CONTOURS || BAND_SUGGESTIVE) {
        PerView q = per_view(in_position, normalize(in_smooth_normal), in_pdir1, in_k, in_dcurv, frame.eye.xyz);
        v_lines = vec4(q.ndotv, q.kr, q.num - frame.line_tests.x * q.ndotv, q.ndotv);
    }
#endif
}
