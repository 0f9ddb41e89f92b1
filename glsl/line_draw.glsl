// The push constants of one segment draw (src/passes/lines/draw.rs): which line types it
// draws (one bit per kind) and, for the ink composite, their colour.
layout(push_constant, std430) uniform LineDraw {
    uint kind_mask;
    uint pad0;
    uint pad1;
    uint pad2;
    vec4 color; // rgb: the colour the composite lays down
} line_draw;
