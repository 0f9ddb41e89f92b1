// Segment drawing, fragment stage: the line colour with rtsc's fade as alpha; HIDDEN
// (defined by segments_hidden.frag) selects the faint colour of hidden lines.
#include "frame.glsl"

layout(location = 0) in float v_alpha;
layout(location = 0) out vec4 out_color;

void main() {
#ifdef HIDDEN
    vec3 c = frame.hidden_color.rgb;
#else
    vec3 c = frame.line_color.rgb;
#endif
    out_color = vec4(c, clamp(v_alpha, 0.0, 1.0));
}
