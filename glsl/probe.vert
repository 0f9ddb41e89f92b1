#version 450
// Driver probes (src/probes/): up to three points in clip space (x, y, depth) from push
// constants, no vertex buffers; the probe picks the topology (a line, a triangle).

layout(push_constant) uniform Probe {
    vec4 points[3];
} probe;

void main() {
    gl_Position = vec4(probe.points[gl_VertexIndex].xyz, 1.0);
}
