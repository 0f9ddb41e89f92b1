#version 450
// Line extraction, one invocation per face (rtsc's draw_face_isoline, from the math):
// contours are the zero crossings of n.v across the face, kept where kappa_r > 0;
// suggestive contours the zero crossings of kr on faces not entirely back-facing, kept
// where the test s = sin(theta) D_w kappa_r - t cos(theta) is positive, cut exactly where
// s changes sign, with rtsc's fade alpha = s / (s + fade cos(theta)) at each end;
// suggestive highlights (DeCarlo and Rusinkiewicz 2007) the same zero set where
// -sin(theta) D_w kappa_r is above its threshold; principal highlights where the view
// lies in the plane of n and e2 (v.e1 = 0) and (k1^2 - k2^2) cos(theta) is above its
// threshold. The view-independent lines come from feature_lines.glsl, apparent ridges
// from apparent_ridges.glsl. Per-vertex n.v, kr and num, and each face's facing, come
// from line_view.comp (view_data), run just before.
#include "frame.glsl"
#include "lines.glsl"
#include "line_buffers.glsl"
#include "line_variant.glsl"
#include "line_kinds.glsl"
#include "line_emit.glsl"
#include "feature_lines.glsl"
#include "apparent_ridges.glsl"

layout(local_size_x = 64) in;

// Vertex i's per-view quantities, as line_view.comp computed them for this view.
PerView quantities(uint i) {
    uint o = draw.face_count + 3u * i;
    PerView q;
    q.ndotv = view_data[o];
    q.kr = view_data[o + 1u];
    q.num = view_data[o + 2u];
    return q;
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
void emit_clipped(vec3 a, vec3 b, float ga, float gb, float alpha_a, float alpha_b, uint kind) {
    if (ga <= 0.0 && gb <= 0.0) {
        return;
    }
    if (ga > 0.0 && gb > 0.0) {
        emit(a, alpha_a, b, alpha_b, kind);
        return;
    }
    float t = crossing(ga, gb);
    vec3 m = mix(a, b, t);
    if (ga > 0.0) {
        emit(a, alpha_a, m, 0.0, kind);
    } else {
        emit(m, 0.0, b, alpha_b, kind);
    }
}

// rtsc's fade at a point where the test is s above its threshold (cos theta = d).
float fade_alpha(float s, float d) {
    float fade = frame.line_tests.y;
    return fade > 0.0 ? max(s, 0.0) / (max(s, 0.0) + fade * max(d, 1e-6)) : 1.0;
}

// The zero set of kr (kappa_r = 0) on front-facing parts where the test s (num - t ndotv
// at the vertices) is positive, faded: suggestive contours (s from +num) and suggestive
// highlights (s from -num).
void kr_lines(vec3 p[3], vec3 kr, vec3 ndotv, vec3 s, uint kind) {
    int odd;
    float w1, w2;
    if (!isoline(kr, odd, w1, w2)) {
        return;
    }
    int j = (odd + 1) % 3, k = (odd + 2) % 3;
    vec3 a = mix(p[odd], p[j], w1);
    vec3 b = mix(p[odd], p[k], w2);
    float sa = mix(s[odd], s[j], w1);
    float sb = mix(s[odd], s[k], w2);
    float da = mix(ndotv[odd], ndotv[j], w1);
    float db = mix(ndotv[odd], ndotv[k], w2);
    // Only front-facing parts (cos theta > 0) with the test passed. Suggestive highlights
    // in rtsc's grey: their ink at frame.lines.z.
    float ink = kind == KIND_SUGGESTIVE_HIGHLIGHT ? frame.lines.z : 1.0;
    emit_clipped(a, b, min(sa, da), min(sb, db), ink * fade_alpha(sa, da), ink * fade_alpha(sb, db), kind);
}

// Principal highlights: the zero set of v.e1 (e1 turned to agree with the corner of the
// largest |k1|; a face whose directions differ by more than 45 degrees has none), kept
// where (k1^2 - k2^2) n.v is above its threshold (frame.feature_tests.y).
void principal_highlights(vec3 p[3], uint i[3], vec3 ndotv) {
    vec3 e1[3];
    vec2 k[3];
    int ref = 0;
    for (int j = 0; j < 3; j++) {
        uint o = 12u * i[j];
        e1[j] = vec3(surface_data[o + 3u], surface_data[o + 4u], surface_data[o + 5u]);
        k[j] = vec2(surface_data[o + 6u], surface_data[o + 7u]);
        if (abs(k[j].x) > abs(k[ref].x)) {
            ref = j;
        }
    }
    vec3 f;
    vec3 g;
    float t = frame.feature_tests.y;
    for (int j = 0; j < 3; j++) {
        float agree = dot(e1[j], e1[ref]);
        if (abs(agree) < 0.70710678) {
            return;
        }
        vec3 dir = agree < 0.0 ? -e1[j] : e1[j];
        f[j] = dot(normalize(frame.eye.xyz - p[j]), dir);
        g[j] = (k[j].x * k[j].x - k[j].y * k[j].y) * ndotv[j] - t;
    }
    int odd;
    float w1, w2;
    if (!isoline(f, odd, w1, w2)) {
        return;
    }
    int j = (odd + 1) % 3, l = (odd + 2) % 3;
    float ga = mix(g[odd], g[j], w1);
    float gb = mix(g[odd], g[l], w2);
    float aa = max(ga, 0.0) / max(max(ga, 0.0) + t, 1e-30);
    float ab = max(gb, 0.0) / max(max(gb, 0.0) + t, 1e-30);
    emit_clipped(mix(p[odd], p[j], w1), mix(p[odd], p[l], w2), ga, gb, aa, ab, KIND_PRINCIPAL_HIGHLIGHT);
}

void main() {
    uint f = gl_GlobalInvocationID.x;
    if (f >= draw.face_count) {
        return;
    }
    begin_face(f);
    uint i[3] = uint[3](index_data[3 * f], index_data[3 * f + 1], index_data[3 * f + 2]);
    vec3 p[3] = vec3[3](position(i[0]), position(i[1]), position(i[2]));
    feature_lines(f, i, p);
    if (APPARENT_RIDGES) {
        apparent_ridges(f, i, p);
    }
    if (!(CONTOURS || SUGGESTIVE || SUGGESTIVE_HIGHLIGHTS || PRINCIPAL_HIGHLIGHTS)) {
        return;
    }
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
        emit_clipped(a, b, mix(kr[odd], kr[j], w1), mix(kr[odd], kr[k], w2), 1.0, 1.0, KIND_CONTOUR);
    }

    bool front = any(greaterThan(ndotv, vec3(0.0)));
    vec3 num = vec3(q[0].num, q[1].num, q[2].num);
    if (SUGGESTIVE && front) {
        kr_lines(p, kr, ndotv, num - frame.line_tests.x * ndotv, KIND_SUGGESTIVE);
    }
    if (SUGGESTIVE_HIGHLIGHTS && front) {
        kr_lines(p, kr, ndotv, -num - frame.line_tests.w * ndotv, KIND_SUGGESTIVE_HIGHLIGHT);
    }
    if (PRINCIPAL_HIGHLIGHTS && front) {
        principal_highlights(p, i, ndotv);
    }
}
