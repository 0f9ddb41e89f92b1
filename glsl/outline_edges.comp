#version 450
// Outline culling, step 3 with outline.each_edge_once (outline/cull.rs): each edge of the
// back faces kept, once. Two kept back faces that share an edge would draw it twice, each
// with its own depth offset; one line with the smaller of the two offsets passes the depth
// test wherever either would, and the lines are one colour, so the picture is the same
// with half the lines. The face with the lower number emits a shared edge.
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "outline_cull.glsl"

layout(local_size_x = 64) in;

void main() {
    // Over the candidates (the back faces in the image): no other face is drawn by its
    // edges.
    uint i = gl_GlobalInvocationID.x;
    if (i >= draw.candidate_count) {
        return;
    }
    uint f = candidates[i].x;
    float own = face_offset[f];
    if (own < 0.0) {
        return; // not drawn as a back face
    }
    // Which of its edges it emits, with which offset; then their room in the list, one
    // atomicAdd per subgroup (SUBGROUP_APPEND).
    float offsets[3];
    uint count = 0u;
    for (uint k = 0u; k < 3u; k++) {
        int n = adjacency[3u * f + k];
        offsets[k] = own;
        if (n >= 0) {
            float theirs = face_offset[uint(n)];
            if (theirs >= 0.0) {
                if (uint(n) < f) {
                    offsets[k] = -1.0; // the neighbour emits it
                    continue;
                }
                offsets[k] = min(own, theirs);
            }
        }
        count++;
    }
    uint at;
    SUBGROUP_APPEND(edge_draw.vertex_count, 2u * count, at);
    at /= 2u;
    for (uint k = 0u; k < 3u; k++) {
        if (offsets[k] < 0.0) {
            continue;
        }
        edges[3u * at] = index_data[3u * f + k];
        edges[3u * at + 1u] = index_data[3u * f + (k + 1u) % 3u];
        edges[3u * at + 2u] = floatBitsToUint(offsets[k]);
        at++;
    }
}
