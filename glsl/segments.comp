#version 450
// Line extraction, one invocation per face (rtsc's draw_face_isoline, from the math):
// contours are the zero crossings of n.v across the face, kept where kappa_r > 0;
// suggestive contours the zero crossings of kr on faces not entirely back-facing, kept
// where the test s = sin(theta) D_w kappa_r - t cos(theta) is positive, cut exactly where
// s changes sign, with rtsc's fade alpha = s / (s + fade cos(theta)) at each end.
#include "frame.glsl"
#include "lines.glsl"
#include "line_buffers.glsl"
#include "line_variant.glsl"

layout(local_size_x = 64) in;

vec3 position(uint i) {
    return vec3(vertex_data[9 * i], vertex_data[9 * i + 1], vertex_data[9 * i + 2]);
}

PerView quantities(uint i) {
    uint o = 12 * i;
    vec3 n = normalize(vec3(surface_data[o], surface_data[o + 1], surface_data[o + 2]));
    vec3 pdir1 = vec3(surface_data[o + 3], surface_data[o + 4], surface_data[o + 5]);
    vec2 k = vec2(surface_data[o + 6], surface_data[o + 7]);
    vec4 c = vec4(surface_data[o + 8], surface_data[o + 9], surface_data[o + 10], surface_data[o + 11]);
    return per_view(position(i), n, pdir1, k, c, frame.eye.xyz);
}

// The face this invocation extracts, and how many segments it has emitted so far.
uint face;
uint emitted = 0u;

void emit(vec3 a, float alpha_a, vec3 b, float alpha_b) {
    if (PHASE == 0) {
        emitted++;
        offsets[face] = emitted;
        return;
    }
    uint slot;
    if (PHASE == 2) {
        slot = atomicAdd(draw.instance_count, 1u);
    } else {
        slot = offsets[face] + emitted;
        emitted++;
    }
    if (slot < draw.max_segments) {
        segments[slot].a = vec4(a, alpha_a);
        segments[slot].b = vec4(b, alpha_b);
    }
}

// Where the linear function with values fa, fb at a, b crosses zero.
float crossing(float fa, float fb) {
    return fa / (fa - fb);
}

// The zero crossing of `val` across the face: the two edge points from the odd vertex.
// Returns false if the face has no crossing. `w1`, `w2` are the edge parameters.
bool isoline(vec3 val, out int odd, out float w1, out float w2) {
    bvec3 pos = greaterThan(val, vec3(0.0));
    if (all(pos) || !any(pos)) {
        return false;
    }
    odd = (pos.x == pos.y) ? 2 : ((pos.x == pos.z) ? 1 : 0);
    int j = (odd + 1) % 3;
    int k = (odd + 2) % 3;
    w1 = crossing(val[odd], val[j]);
    w2 = crossing(val[odd], val[k]);
    return true;
}

// Emits the part of a -> b where the linear function g (ga at a, gb at b) is positive.
void emit_clipped(vec3 a, vec3 b, float ga, float gb, float alpha_a, float alpha_b) {
    if (ga <= 0.0 && gb <= 0.0) {
        return;
    }
    if (ga > 0.0 && gb > 0.0) {
        emit(a, alpha_a, b, alpha_b);
        return;
    }
    float t = crossing(ga, gb);
    vec3 m = mix(a, b, t);
    if (ga > 0.0) {
        emit(a, alpha_a, m, 0.0);
    } else {
        emit(m, 0.0, b, alpha_b);
    }
}

void main() {
    uint f = gl_GlobalInvocationID.x;
    if (f >= draw.face_count) {
        return;
    }
    face = f;
    if (PHASE == 0) {
        offsets[f] = 0u;
    }
    uint i[3] = uint[3](index_data[3 * f], index_data[3 * f + 1], index_data[3 * f + 2]);
    vec3 p[3] = vec3[3](position(i[0]), position(i[1]), position(i[2]));
    PerView q[3] = PerView[3](quantities(i[0]), quantities(i[1]), quantities(i[2]));
    vec3 ndotv = vec3(q[0].ndotv, q[1].ndotv, q[2].ndotv);
    vec3 kr = vec3(q[0].kr, q[1].kr, q[2].kr);
    int odd;
    float w1, w2;

    if (CONTOURS && isoline(ndotv, odd, w1, w2)) {
        int j = (odd + 1) % 3, k = (odd + 2) % 3;
        vec3 a = mix(p[odd], p[j], w1);
        vec3 b = mix(p[odd], p[k], w2);
        // rtsc keeps contours where kappa_r > 0 (the "inside" part is hidden anyway).
        emit_clipped(a, b, mix(kr[odd], kr[j], w1), mix(kr[odd], kr[k], w2), 1.0, 1.0);
    }

    if (SUGGESTIVE && any(greaterThan(ndotv, vec3(0.0))) && isoline(kr, odd, w1, w2)) {
        int j = (odd + 1) % 3, k = (odd + 2) % 3;
        float t = frame.line_tests.x;
        vec3 s = vec3(q[0].num - t * q[0].ndotv, q[1].num - t * q[1].ndotv, q[2].num - t * q[2].ndotv);
        vec3 a = mix(p[odd], p[j], w1);
        vec3 b = mix(p[odd], p[k], w2);
        float sa = mix(s[odd], s[j], w1);
        float sb = mix(s[odd], s[k], w2);
        float da = mix(ndotv[odd], ndotv[j], w1);
        float db = mix(ndotv[odd], ndotv[k], w2);
        float fade = frame.line_tests.y;
        float alpha_a = fade > 0.0 ? max(sa, 0.0) / (max(sa, 0.0) + fade * max(da, 1e-6)) : 1.0;
        float alpha_b = fade > 0.0 ? max(sb, 0.0) / (max(sb, 0.0) + fade * max(db, 1e-6)) : 1.0;
        // Only front-facing parts (cos theta > 0) with the test passed.
        emit_clipped(a, b, min(sa, da), min(sb, db), alpha_a, alpha_b);
    }
}
