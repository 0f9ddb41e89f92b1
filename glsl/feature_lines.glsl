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
// An edge shared by two faces is drawn by the face with the smaller index only.

vec3 face_normal(vec3 a, vec3 b, vec3 c) {
    vec3 n = cross(b - a, c - a);
    float len = length(n);
    return len > 1e-30 ? n / len : vec3(0.0);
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

// One end of a ridge segment on edge a-b: where e crosses zero (linear in |e|), with the
// fade of |k1| there.
void ridge_point(vec3 pa, vec3 pb, float ea, float eb, float ka, float kb, out vec3 p, out float alpha) {
    float w = abs(ea) / max(abs(ea) + abs(eb), 1e-30);
    p = mix(pa, pb, w);
    float t = frame.feature_tests.x;
    float k = max(abs(mix(ka, kb, w)) - t, 0.0);
    alpha = k / max(k + t, 1e-30);
}

// Ridges (sign = 1) or valleys (sign = -1) across the face.
void ridge_lines(vec3 p[3], vec3 e1[3], vec2 k[3], vec4 c[3], float sign, uint kind) {
    for (int i = 0; i < 3; i++) {
        if (sign * k[i].x <= 0.0) {
            return;
        }
    }
    // t points the way k1 grows (for valleys, the way |k1| grows); it does not depend on
    // which way e1 points, since e = C(e1, e1, e1) changes sign with e1.
    vec3 t[3];
    float e[3];
    for (int i = 0; i < 3; i++) {
        e[i] = c[i].x;
        t[i] = sign * e[i] * e1[i];
    }
    // Edge i runs from corner i to i+1; it crosses a ridge where t turns round along it
    // and points towards the crossing from both ends (a maximum, not a minimum).
    bool z[3];
    int crossings = 0;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        vec3 d = p[j] - p[i];
        z[i] = dot(t[i], t[j]) <= 0.0 && (dot(t[i], d) >= 0.0 || dot(t[j], d) <= 0.0);
        crossings += z[i] ? 1 : 0;
    }
    if (crossings < 2) {
        return;
    }
    vec3 q[3];
    float alpha[3];
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        ridge_point(p[i], p[j], e[i], e[j], k[i].x, k[j].x, q[i], alpha[i]);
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
    float km = abs(k[0].x + k[1].x + k[2].x) / 3.0 - frame.feature_tests.x;
    float am = max(km, 0.0) / max(max(km, 0.0) + frame.feature_tests.x, 1e-30);
    for (int i = 0; i < 3; i++) {
        if (alpha[i] > 0.0 || am > 0.0) {
            emit(q[i], alpha[i], m, am, kind);
        }
    }
}

// Every view-independent line type the pipeline is specialised for, on face f with
// corners p and vertex indices i.
void feature_lines(uint f, uint i[3], vec3 p[3]) {
    if (BOUNDARIES || CREASES || MATERIAL_BOUNDARIES) {
        edge_lines(f, p);
    }
    if (RIDGES || VALLEYS) {
        vec3 e1[3];
        vec2 k[3];
        vec4 c[3];
        for (int j = 0; j < 3; j++) {
            uint o = 12u * i[j];
            e1[j] = vec3(surface_data[o + 3u], surface_data[o + 4u], surface_data[o + 5u]);
            k[j] = vec2(surface_data[o + 6u], surface_data[o + 7u]);
            c[j] = vec4(surface_data[o + 8u], surface_data[o + 9u], surface_data[o + 10u], surface_data[o + 11u]);
        }
        if (RIDGES) {
            ridge_lines(p, e1, k, c, 1.0, KIND_RIDGE);
        }
        if (VALLEYS) {
            ridge_lines(p, e1, k, c, -1.0, KIND_VALLEY);
        }
    }
}
