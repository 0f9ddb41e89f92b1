#version 450
// Which back face each outline pixel belongs to (toonvk bench's culling efficiency,
// src/passes/outline/shown.rs): the outline's lines drawn from the faces' own corners,
// pulled from the index and vertex buffers (no index buffer bound: vertex 3f + k is corner
// k of face f), each carrying its face's number, plus one, to the fragment stage.
#include "frame.glsl"

layout(set = 1, binding = 0, std430) readonly buffer Vertices { float data[]; } vertices;
layout(set = 1, binding = 1, std430) readonly buffer Indices { uint data[]; } indices;

layout(location = 0) flat out uint face;

void main() {
    uint v = indices.data[gl_VertexIndex] * 9u; // 9 floats per vertex, position first
    vec3 p = vec3(vertices.data[v], vertices.data[v + 1u], vertices.data[v + 2u]);
    gl_Position = frame.mvp * vec4(p, 1.0);
    face = uint(gl_VertexIndex) / 3u + 1u;
}
