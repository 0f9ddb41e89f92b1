#version 450
// Model pass, vertex stage: transforms to clip space and hands the fragment stage
// view-space position and normal (lighting is per fragment, as in the report).
#include "frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;

void main() {
    vec4 view_pos = frame.view * frame.model * vec4(in_position, 1.0);
    v_position = view_pos.xyz;
    v_normal = mat3(frame.normal_matrix) * in_normal;
    gl_Position = frame.proj * view_pos;
}
