#version 450
// Outline culling, step 3 with outline.each_edge_once (outline/cull.rs): each edge of the
// back faces kept, once. Two kept back faces that share an edge would draw it twice, each
// with its own depth offset; one line with the smaller of the two offsets passes the depth
// test wherever either would, and the lines are one colour, so the picture is the same
// with half the lines. The face with the lower number emits a shared edge.
#include "outline_cull.glsl"

layout(local_size_x = 64) in;

void main() {
    uint f = gl_GlobalInvocationID.x;
    if (f >= draw.face_count) {
        return;
    }
    float own = face_offset[f];
    if (own < 0.0) {
        return; // not drawn as a back face
    }
    for (uint k = 0u; k < 3u; k++) {
        int n = adjacency[3u * f + k];
        float offset = own;
        if (n >= 0) {
            float theirs = face_offset[uint(n)];
            if (theirs >= 0.0) {
                if (uint(n) < f) {
                    continue; // the neighbour emits it
                }
                offset = min(own, theirs);
            }
        }
        uint at = atomicAdd(edge_draw.vertex_count, 2u) / 2u;
        edges[3u * at] = index_data[3u * f + k];
        edges[3u * at + 1u] = index_data[3u * f + (k + 1u) % 3u];
        edges[3u * at + 2u] = floatBitsToUint(offset);
    }
}
