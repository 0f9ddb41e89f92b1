#version 450
// Driver probes: the sRGB store. Each pixel of the 64x64 probe target writes its own
// linear value, (index + 0.5) / 4096 with index = 64 y + x: 4096 values, exact in float,
// from 0 to 1, that the colour attachment's R8G8B8A8_SRGB format encodes on store.

layout(location = 0) out vec4 out_color;

void main() {
    uvec2 p = uvec2(gl_FragCoord.xy);
    float v = (float(p.y * 64u + p.x) + 0.5) / 4096.0;
    out_color = vec4(v, v, v, 1.0);
}
