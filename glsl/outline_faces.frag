#version 450
// Which back face each outline pixel belongs to: its number plus one (0: no line), into
// an R32_UINT target (src/passes/outline/shown.rs).

layout(location = 0) flat in uint face;
layout(location = 0) out uint out_face;

void main() {
    out_face = face;
}
