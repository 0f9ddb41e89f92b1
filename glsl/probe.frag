#version 450
// Driver probes: every covered sample white, so coverage reads back as intensity.

layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(1.0);
}
