#version 450
// What the view makes of the mesh, before the extraction (segments.comp, report_lines.comp)
// reads it: one invocation per face and per vertex (the larger count), writing view_data:
// - per face, 1.0 if it is turned to the eye (faces_eye), for the outline's silhouette
//   edges: each face is then tested once, not once more by each of its three neighbours;
// - per vertex, n.v, kr and num (lines.glsl, rtsc's compute_perview), for contours,
//   suggestive contours and the highlight lines: once per vertex, not once per face
//   around it.
// The same specialization constants as the extraction it feeds: a variant without
// outline edges or view-dependent lines compiles to nothing here.
#include "frame.glsl"
#include "lines.glsl"
#include "line_buffers.glsl"
#include "line_variant.glsl"
#include "line_kinds.glsl"
#include "line_emit.glsl"
#include "feature_lines.glsl"

layout(local_size_x = 64) in;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (OUTLINE_EDGES && i < draw.face_count) {
        uint j = 3u * i;
        bool front = faces_eye(position(index_data[j]), position(index_data[j + 1u]), position(index_data[j + 2u]));
        view_data[i] = front ? 1.0 : 0.0;
    }
    if ((CONTOURS || SUGGESTIVE || SUGGESTIVE_HIGHLIGHTS || PRINCIPAL_HIGHLIGHTS) && i < vertex_count()) {
        uint o = 12u * i;
        vec3 n = normalize(vec3(surface_data[o], surface_data[o + 1u], surface_data[o + 2u]));
        vec3 pdir1 = vec3(surface_data[o + 3u], surface_data[o + 4u], surface_data[o + 5u]);
        vec2 k = vec2(surface_data[o + 6u], surface_data[o + 7u]);
        vec4 c = vec4(surface_data[o + 8u], surface_data[o + 9u], surface_data[o + 10u], surface_data[o + 11u]);
        PerView q = per_view(position(i), n, pdir1, k, c, frame.eye.xyz);
        uint w = draw.face_count + 3u * i;
        view_data[w] = q.ndotv;
        view_data[w + 1u] = q.kr;
        view_data[w + 2u] = q.num;
    }
}
