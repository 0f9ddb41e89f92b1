#version 450
// The viewer's panel (src/overlay.rs): egui's triangles, positions in points from the top
// left, colours sRGB-encoded and premultiplied by alpha (egui's Color32).

layout(push_constant) uniform Screen {
    // The target's size in points (pixels / pixels_per_point).
    vec2 size;
} screen;

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color; // R8G8B8A8_UNORM: the bytes as 0..1

layout(location = 0) out vec2 v_uv;
layout(location = 1) out vec4 v_color;

void main() {
    v_uv = uv;
    v_color = color;
    // Points from the top left to clip space, +Y up (the recorder sets GL's viewport).
    vec2 ndc = 2.0 * position / screen.size - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
