#version 450
// Hidden segments, drawn faintly through the surface.
#define HIDDEN 1
#include "segments_body.glsl"
