#version 450
// Outline pass, fragment stage: a flat colour (black by default).
#include "frame.glsl"

layout(location = 0) out vec4 out_color;

void main() {
    out_color = frame.outline_color;
}
