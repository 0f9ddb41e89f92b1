// How an extraction invocation (one per face) hands its segments over, in the phase the
// pipeline is specialised to (PHASE, line_variant.glsl): count them, write them at the
// face's offset, or append them with atomicAdd.

// The face this invocation extracts, and how many segments it has emitted so far.
uint face;
uint emitted = 0u;

vec3 position(uint i) {
    return vec3(vertex_data[9 * i], vertex_data[9 * i + 1], vertex_data[9 * i + 2]);
}

void emit(vec3 a, float alpha_a, vec3 b, float alpha_b, uint kind) {
    if (PHASE == 0) {
        emitted++;
        offsets[face] = emitted;
        return;
    }
    uint slot;
    if (PHASE == 2) {
        slot = atomicAdd(draw.vertex_count, 6u) / 6u;
    } else {
        slot = offsets[face] + emitted;
        emitted++;
    }
    if (slot < draw.max_segments) {
        segments[slot].a = a;
        segments[slot].kind = kind;
        segments[slot].b = b;
        segments[slot].alpha = packUnorm2x16(vec2(alpha_a, alpha_b));
    }
}

// Starts face f's extraction (the counting phase starts its count at zero).
void begin_face(uint f) {
    face = f;
    if (PHASE == 0) {
        offsets[f] = 0u;
    }
}
