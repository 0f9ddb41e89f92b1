#version 450
// Visible segments.
#include "segments_body.glsl"
