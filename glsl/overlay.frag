#version 450
// The panel's colour: egui multiplies its vertex colour by the texture in gamma space (both
// sRGB-encoded, premultiplied), as egui's own painters do. The target is an sRGB format,
// which encodes what is written: the product is decoded to linear first, so that the stored
// bytes are egui's. Blending (ONE, ONE_MINUS_SRC_ALPHA: premultiplied "over") is then in
// linear light.

#include "color.glsl"

layout(set = 0, binding = 0) uniform sampler2D panel_texture;

layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec4 v_color;

layout(location = 0) out vec4 out_color;

void main() {
    vec4 gamma = v_color * texture(panel_texture, v_uv);
    // Premultiplied sRGB to premultiplied linear: un-premultiply, decode, premultiply.
    vec3 straight = gamma.a > 0.0 ? gamma.rgb / gamma.a : vec3(0.0);
    out_color = vec4(srgb_to_linear(straight) * gamma.a, gamma.a);
}
