#version 450
// Which back faces' outline lines pass the model's depth test at some pixel (toonvk
// bench, src/passes/outline/shown.rs): drawn with depth writes off, so that each line is
// tested against the model's depth alone, never against another line. The tests run
// before this shader (early_fragment_tests), so a fragment that reaches it has passed, and
// marks its face. These are the fewest faces any culling by the model's depth can keep;
// GL would need GL 4.2's image stores or GL 4.3's storage buffers for it.
layout(early_fragment_tests) in;

layout(location = 0) flat in uint face;
layout(location = 0) out uint out_face;

layout(set = 1, binding = 2, std430) writeonly buffer Unoccluded { uint unoccluded[]; };

void main() {
    unoccluded[face - 1u] = 1u;
    // The same number as the lines drawn after it write over it (every pixel reached
    // here is reached by them too).
    out_face = face;
}
