#version 450
// Outline pass, vertex stage: position only.
#include "frame.glsl"

layout(location = 0) in vec3 in_position;

void main() {
    gl_Position = frame.mvp * vec4(in_position, 1.0);
}
