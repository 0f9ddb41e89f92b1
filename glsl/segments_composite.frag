#version 450
// After the ink pass: lays the lines' colour down once per pixel, in proportion to the ink
// (the alpha the ink pass left: colour = line · (1 - alpha) + colour · alpha), and puts
// alpha back to 1 (blend factors ONE_MINUS_DST_ALPHA / DST_ALPHA, then ONE / ZERO).
#include "line_draw.glsl"

layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(line_draw.color.rgb, 1.0);
}
