#version 450
// The outline's back-face edges drawn once each (outline.each_edge_once): line primitives
// pulled from the edge list (no vertex or index buffer: vertex 2e + k is end k of edge e),
// each end's window depth pushed back by the edge's offset, the depth bias the rasterizer
// gives the face it came from (Vulkan applies depth bias to polygons only). The buffers
// are the culling's set 1 (outline_cull.glsl), read only here.
#include "frame.glsl"

layout(set = 1, binding = 0, std430) readonly buffer Vertices { float vertex_data[]; };
layout(set = 1, binding = 9, std430) readonly buffer Edges { uint edges[]; };

void main() {
    uint e = uint(gl_VertexIndex) / 2u;
    uint v = edges[3u * e + uint(gl_VertexIndex) % 2u] * 9u; // 9 floats per vertex
    float offset = uintBitsToFloat(edges[3u * e + 2u]);
    vec4 c = frame.mvp * vec4(vertex_data[v], vertex_data[v + 1u], vertex_data[v + 2u], 1.0);
    // The position divided through (w = 1): the window depth is then exactly z/w plus
    // the offset, clamped as the rasterizer clamps it, with no rounding of a multiply by
    // w and a divide back.
    vec3 n = c.xyz / c.w;
    gl_Position = vec4(n.xy, min(n.z + offset, 1.0), 1.0);
}
