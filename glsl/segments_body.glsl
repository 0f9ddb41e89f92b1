// Segment drawing, fragment stage: the capsule of half width w around the segment, with a
// one-pixel antialiased edge (coverage = w + 0.5 - distance, clamped; GL_LINE_SMOOTH's ramp
// across a line, with round ends instead of its butt ends), times rtsc's fade
// interpolated along it. The coverage is taken in sRGB terms, as rtsc's blending in a
// non-sRGB framebuffer did: black ink of coverage a leaves 1 - a of the paper's sRGB value.
//   INK (segments_ink.frag): writes only alpha, the light the ink lets through, with
//     blendOp MIN: where segments overlap (every join), the darkest wins instead of the
//     two blending twice (no beads); segments_composite.frag then lays the colour down.
//   HIDDEN (segments_hidden.frag): the faint colour of hidden lines, blended "over".
//   neither: the line type's colour, blended "over" (transparent pictures).
#include "frame.glsl"
#include "color.glsl"
#include "line_kinds.glsl"

layout(location = 0) noperspective in vec2 v_local;
layout(location = 1) flat in vec4 v_shape;
layout(location = 2) flat in uint v_kind;
layout(location = 0) out vec4 out_color;

void main() {
    float len = v_shape.x;
    float half_width = v_shape.y;
    float beyond = max(max(-v_local.x, v_local.x - len), 0.0);
    float d = length(vec2(beyond, v_local.y));
    float coverage = clamp(half_width + 0.5 - d, 0.0, 1.0);
#ifndef INK
    if (frame.lines.y > 0.5) {
        // GL_LINE_SMOOTH as Mesa's draw module draws it for rtsc (lines.ink = false): the
        // same ramp across, butt ends with a one-pixel ramp centred on each end point, so
        // two segments meeting at a point cover it c and 1 - c (blended, a slight dip).
        float ends = clamp(min(v_local.x, len - v_local.x) + 0.5, 0.0, 1.0);
        coverage = clamp(half_width + 0.5 - abs(v_local.y), 0.0, 1.0) * min(ends, len);
    }
#endif
    float along = len > 1e-6 ? clamp(v_local.x / len, 0.0, 1.0) : 0.0;
    float a = coverage * clamp(mix(v_shape.z, v_shape.w, along), 0.0, 1.0);
    if (a <= 0.0) {
        discard;
    }
    // The share of the background left, in linear light, for an sRGB-space coverage a.
    float through = srgb_to_linear(vec3(1.0 - a)).x;
#ifdef INK
    out_color = vec4(0.0, 0.0, 0.0, through);
#else
#ifdef HIDDEN
    vec3 c = frame.hidden_color.rgb;
#else
    vec3 c = v_kind == KIND_OUTLINE ? frame.outline_color.rgb : frame.line_kinds[v_kind].rgb;
#endif
    out_color = vec4(c, 1.0 - through);
#endif
}
