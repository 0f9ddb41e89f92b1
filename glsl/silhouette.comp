#version 450
// Outline faces, one invocation per face: a face that is back-facing from the eye with a
// front-facing face (or a border) within RINGS faces is one whose wide back-face lines can
// show past the front surface, so the outline pass draws only these instead of every back
// face (src/passes/outline/silhouette.rs says why three rings).
// The facing test is exact for what the rasterizer culls: the sign of n.(eye - p) is the
// sign of the projected triangle's area, for any point p of the face's plane.
#include "frame.glsl"

layout(local_size_x = 64) in;
layout(constant_id = 0) const int RINGS = 3; // 1 to 3

layout(set = 1, binding = 0, std430) readonly buffer Vertices { float vertex_data[]; };  // 9 floats each
layout(set = 1, binding = 2, std430) readonly buffer Indices { uint index_data[]; };
layout(set = 1, binding = 3, std430) writeonly buffer Faces { uint face_indices[]; };
// A VkDrawIndexedIndirectCommand, then the limits and the count of faces found.
layout(set = 1, binding = 4, std430) buffer Draw {
    uint index_count;
    uint instance_count;
    uint first_index;
    int vertex_offset;
    uint first_instance;
    uint face_count;
    uint max_faces;
    uint wanted;
} draw;
layout(set = 1, binding = 5, std430) readonly buffer Adjacency { int adjacency[]; };   // 3 faces per face, -1 = border

vec3 position(uint i) {
    return vec3(vertex_data[9 * i], vertex_data[9 * i + 1], vertex_data[9 * i + 2]);
}

bool front_facing(uint f) {
    vec3 a = position(index_data[3 * f]);
    vec3 b = position(index_data[3 * f + 1]);
    vec3 c = position(index_data[3 * f + 2]);
    return dot(cross(b - a, c - a), frame.eye.xyz - a) > 0.0;
}

void main() {
    uint f = gl_GlobalInvocationID.x;
    if (f >= draw.face_count || front_facing(f)) {
        return;
    }
    bool edge = false;
    for (int k = 0; k < 3; k++) {
        int g = adjacency[3 * f + uint(k)];
        edge = edge || g < 0 || front_facing(uint(g));
        if (RINGS >= 2 && !edge) {
            for (int l = 0; l < 3; l++) {
                int h = adjacency[3 * uint(g) + uint(l)];
                edge = edge || h < 0 || front_facing(uint(h));
                if (RINGS >= 3 && !edge) {
                    for (int m = 0; m < 3; m++) {
                        int e = adjacency[3 * uint(h) + uint(m)];
                        edge = edge || e < 0 || front_facing(uint(e));
                    }
                }
            }
        }
    }
    if (!edge) {
        return;
    }
    // Slots below max_faces are written; index_count counts only those, so the draw never
    // reads past what was written; `wanted` counts every face for the host.
    uint slot = atomicAdd(draw.wanted, 1u);
    if (slot < draw.max_faces) {
        face_indices[3 * slot] = index_data[3 * f];
        face_indices[3 * slot + 1] = index_data[3 * f + 1];
        face_indices[3 * slot + 2] = index_data[3 * f + 2];
        atomicAdd(draw.index_count, 3u);
    }
}
