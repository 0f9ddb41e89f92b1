// The lines that do not depend on the view, one face at a time (included by both
// extraction shaders, after line_emit.glsl):
// - boundaries: edges with no face across them (rtsc's "boundaries", Freestyle's borders);
// - creases: edges whose two faces' normals differ by more than `lines.crease_angle`
//   (frame.feature_tests.w holds its cosine);
// - material boundaries: edges between faces of different materials;
// - ridges and valleys (Ohtake, Belyaev and Seidel 2004, rtsc's tests): where the larger
//   principal curvature k1 (> 0 on ridges, < 0 on valleys) is extremal along its own
//   direction e1, i.e. where e = D_e1 k1 changes sign, kept with a fade where |k1| is above
//   `lines.ridge_threshold` / fs (frame.feature_tests.x).
// An edge shared by two faces is drawn by the face with the smaller index only. Ridges and
// valleys skip faces turned away from the eye (as rtsc does), so they are extracted again
// when the view changes, with the view-dependent types.

// The unit normal of triangle a b c (zero if degenerate), from unit edge vectors: the
// cross product of raw edges overflows f32 in its length for a model 1e11 units across.
vec3 face_normal(vec3 a, vec3 b, vec3 c) {
    vec3 u = b - a, v = c - a;
    float lu = length(u), lv = length(v);
    if (!(lu > 0.0 && lv > 0.0) || isinf(lu) || isinf(lv)) {
        // length() itself can overflow: scale first.
        float m = max(max(abs(u.x), abs(u.y)), max(max(abs(u.z), abs(v.x)), max(abs(v.y), abs(v.z))));
        if (!(m > 0.0)) {
            return vec3(0.0);
        }
        u /= m;
        v /= m;
        lu = length(u);
        lv = length(v);
        if (!(lu > 0.0 && lv > 0.0)) {
            return vec3(0.0);
        }
    }
    vec3 n = cross(u / lu, v / lv);
    float len = length(n);
    return len > 1e-12 ? n / len : vec3(0.0);
}

void edge_lines(uint f, vec3 p[3]) {
    vec3 nf = face_normal(p[0], p[1], p[2]);
    for (int k = 0; k < 3; k++) {
        int g = adjacency[3 * f + uint(k)];
        vec3 a = p[k];
        vec3 b = p[(k + 1) % 3];
        if (g < 0) {
            if (BOUNDARIES) {
                emit(a, 1.0, b, 1.0, KIND_BOUNDARY);
            }
            continue;
        }
        if (uint(g) < f) {
            continue;
        }
        if (CREASES) {
            uint j = 3u * uint(g);
            vec3 ng = face_normal(position(index_data[j]), position(index_data[j + 1u]), position(index_data[j + 2u]));
            if (dot(nf, ng) < frame.feature_tests.w) {
                emit(a, 1.0, b, 1.0, KIND_CREASE);
            }
        }
        if (MATERIAL_BOUNDARIES && face_material[f] != face_material[uint(g)]) {
            emit(a, 1.0, b, 1.0, KIND_MATERIAL_BOUNDARY);
        }
    }
}

// One end of an extremum line on edge a-b: where e crosses zero (linear in |e|), with the
// fade of the strength s there against the threshold t: alpha = (s - t) / s.
void extremum_point(vec3 pa, vec3 pb, float ea, float eb, float sa, float sb, float t, out vec3 p, out float alpha) {
    float w = abs(ea) / max(abs(ea) + abs(eb), 1e-30);
    p = mix(pa, pb, w);
    float k = max(mix(sa, sb, w) - t, 0.0);
    alpha = k / max(k + t, 1e-30);
}

// The lines across the face where a quantity is at a maximum along a direction (Ohtake et
// al.'s test, as rtsc uses it for ridges, valleys and apparent ridges): at corner i, e[i]
// is the quantity's derivative along the direction d[i] and g[i] = e[i] d[i] points the
// way it grows (whichever way d[i] points). Edge i (corner i to i+1) crosses the line
// where g turns round along it and points towards the crossing from both ends. s is the
// strength faded against `threshold`.
void extremum_lines(vec3 p[3], vec3 g[3], float e[3], float s[3], float threshold, uint kind) {
    bool z[3];
    int crossings = 0;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        vec3 d = p[j] - p[i];
        z[i] = dot(g[i], g[j]) <= 0.0 && (dot(g[i], d) >= 0.0 || dot(g[j], d) <= 0.0);
        crossings += z[i] ? 1 : 0;
    }
    if (crossings < 2) {
        return;
    }
    vec3 q[3];
    float alpha[3];
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        extremum_point(p[i], p[j], e[i], e[j], s[i], s[j], threshold, q[i], alpha[i]);
    }
    if (crossings == 2) {
        int a = z[0] ? 0 : 1;
        int b = z[2] ? 2 : 1;
        if (alpha[a] > 0.0 || alpha[b] > 0.0) {
            emit(q[a], alpha[a], q[b], alpha[b], kind);
        }
        return;
    }
    // Three crossings: each to the centroid.
    vec3 m = (p[0] + p[1] + p[2]) / 3.0;
    float km = max((s[0] + s[1] + s[2]) / 3.0 - threshold, 0.0);
    float am = km / max(km + threshold, 1e-30);
    for (int i = 0; i < 3; i++) {
        if (alpha[i] > 0.0 || am > 0.0) {
            emit(q[i], alpha[i], m, am, kind);
        }
    }
}

// Ridges (sign = 1) or valleys (sign = -1) across the face: k1 of that sign at all three
// corners, extremal along e1 (e = C(e1, e1, e1) = D_e1 k1), faded against |k1|.
void ridge_lines(vec3 p[3], vec3 e1[3], vec2 k[3], vec4 c[3], float sign, uint kind) {
    vec3 g[3];
    float e[3];
    float s[3];
    for (int i = 0; i < 3; i++) {
        if (sign * k[i].x <= 0.0) {
            return;
        }
        e[i] = c[i].x;
        g[i] = sign * e[i] * e1[i];
        s[i] = abs(k[i].x);
    }
    extremum_lines(p, g, e, s, frame.feature_tests.x, kind);
}

// The largest absolute component of v (a positive scale that keeps a product's sign).
float max_abs(vec3 v) {
    vec3 a = abs(v);
    return max(max(a.x, a.y), a.z);
}

// Whether triangle a b c (counter-clockwise) is turned towards the eye: the sign of the
// triple product (b - a) x (c - a) . (eye - a), each factor scaled to at most 1 first (a
// positive scale keeps the sign; unscaled, the product overflows f32 at 1e13 units and
// underflows at 1e-13). No square roots: this runs four times per face every frame.
bool faces_eye(vec3 a, vec3 b, vec3 c) {
    vec3 u = b - a, v = c - a, w = frame.eye.xyz - a;
    float su = max(max_abs(u), max_abs(v));
    float sw = max_abs(w);
    if (!(su > 0.0) || !(sw > 0.0)) {
        return false;
    }
    return dot(cross(u / su, v / su), w / sw) > 0.0;
}

// Silhouette edges for the outline (faces_eye evaluated once per face by line_view.comp): on a face turned to the eye, each edge whose face
// across is turned away (or missing), from corner k to k+1, so that the face lies on the
// left of the segment on the screen (its corners run counter-clockwise there).
void outline_edges(uint f, vec3 p[3]) {
    // Each face's facing, from line_view.comp (faces_eye).
    if (view_data[f] == 0.0) {
        return;
    }
    for (int k = 0; k < 3; k++) {
        int g = adjacency[3 * f + uint(k)];
        bool away = g < 0 || view_data[uint(g)] == 0.0;
        if (away) {
            emit(p[k], 1.0, p[(k + 1) % 3], 1.0, KIND_OUTLINE);
        }
    }
}

// Every view-independent line type the pipeline is specialised for, on face f with
// corners p and vertex indices i.
void feature_lines(uint f, uint i[3], vec3 p[3]) {
    if (BOUNDARIES || CREASES || MATERIAL_BOUNDARIES) {
        edge_lines(f, p);
    }
    if (OUTLINE_EDGES) {
        outline_edges(f, p);
    }
    if (RIDGES || VALLEYS) {
        vec3 e1[3];
        vec2 k[3];
        vec4 c[3];
        bool front = false;
        for (int j = 0; j < 3; j++) {
            uint o = 12u * i[j];
            vec3 n = vec3(surface_data[o], surface_data[o + 1u], surface_data[o + 2u]);
            front = front || dot(n, frame.eye.xyz - p[j]) > 0.0;
            e1[j] = vec3(surface_data[o + 3u], surface_data[o + 4u], surface_data[o + 5u]);
            k[j] = vec2(surface_data[o + 6u], surface_data[o + 7u]);
            c[j] = vec4(surface_data[o + 8u], surface_data[o + 9u], surface_data[o + 10u], surface_data[o + 11u]);
        }
        // rtsc's back-face cull: a face turned away entirely has none (its lines would
        // show through the silhouette where the depth bias lets them).
        if (RIDGES && front) {
            ridge_lines(p, e1, k, c, 1.0, KIND_RIDGE);
        }
        if (VALLEYS && front) {
            ridge_lines(p, e1, k, c, -1.0, KIND_VALLEY);
        }
    }
}
