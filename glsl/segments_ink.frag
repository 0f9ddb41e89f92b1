#version 450
// Visible segments, as ink: how much light each pixel's darkest line lets through, into
// the alpha channel (blendOp MIN).
#define INK 1
#include "segments_body.glsl"
