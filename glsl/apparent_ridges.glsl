// Apparent ridges (Judd, Durand and Adelson 2007), from the math: lines where the
// curvature of the surface as it appears on the screen is at a maximum across them.
//
// At a vertex, with the view v, the normal n and cos(theta) = n.v, the screen projection P
// of the tangent plane shrinks the direction w (v projected on the plane, unit) by
// cos(theta): P = I + (cos(theta) - 1) w w^T in the principal frame. The view-dependent
// shape operator Q = S P^-1 = S + (sec(theta) - 1) S w w^T takes a step on the screen to
// the change of the normal; q1 is the largest eigenvalue of Q^T Q (the squared largest
// screen curvature) and y1 its eigenvector, a screen direction, which P^-1 y1 takes back to
// the surface. D q1, the derivative of q1 per pixel-independent screen length along y1,
// comes from the faces around the vertex: the line from the vertex along +-P^-1 y1 crosses
// the far edge of one face each way; q1 is interpolated there and divided by the screen
// length of the step; the two estimates are averaged. The lines are the maxima of q1
// across them (extremum_lines), kept where q1 is above the threshold / fs^2
// (frame.feature_tests.z). Included by segments.comp after feature_lines.glsl.

// q1 and the surface direction P^-1 y1 at vertex i (q1 = 0 where it faces away).
void view_curvature(uint i, out float q1, out vec3 dir) {
    uint o = 12u * i;
    vec3 p = position(i);
    vec3 n = normalize(vec3(surface_data[o], surface_data[o + 1u], surface_data[o + 2u]));
    vec3 e1 = vec3(surface_data[o + 3u], surface_data[o + 4u], surface_data[o + 5u]);
    vec3 e2 = cross(n, e1);
    vec2 k = vec2(surface_data[o + 6u], surface_data[o + 7u]);
    vec3 v = normalize(frame.eye.xyz - p);
    float c = dot(n, v);
    q1 = 0.0;
    dir = e1;
    if (c <= 1e-3) {
        return;
    }
    vec2 w = vec2(dot(v, e1), dot(v, e2));
    float s = length(w);
    w = s > 1e-6 ? w / s : vec2(1.0, 0.0);
    float m = 1.0 / c - 1.0;
    // Q = S + m S w w^T, row by row.
    mat2 q = mat2(k.x * (1.0 + m * w.x * w.x), k.y * m * w.x * w.y,   // column 0
                  k.x * m * w.x * w.y, k.y * (1.0 + m * w.y * w.y));  // column 1
    mat2 qq = transpose(q) * q;
    // The larger eigenvalue of the symmetric 2x2 [[a, b], [b, d]] and its eigenvector.
    float a = qq[0][0], b = qq[1][0], d = qq[1][1];
    float mean = 0.5 * (a + d);
    float r = sqrt(max(0.25 * (a - d) * (a - d) + b * b, 0.0));
    q1 = mean + r;
    vec2 y = abs(b) > 1e-12 ? vec2(b, q1 - a) : (a >= d ? vec2(1.0, 0.0) : vec2(0.0, 1.0));
    y = normalize(y);
    // Back to the surface: stretch the w component by sec(theta).
    vec2 x = y + m * dot(w, y) * w;
    dir = normalize(x.x * e1 + x.y * e2);
}

// Where the ray from pv along t crosses the segment a-b (in the plane of the three), as
// the parameter r along a-b; false if it does not (or runs backwards).
bool ray_crosses(vec3 pv, vec3 t, vec3 a, vec3 b, out float r) {
    // In units of the face's size, so that no product overflows or underflows f32 at any
    // model scale; r does not depend on the unit.
    float unit = max(length(a - pv), length(b - pv));
    if (!(unit > 0.0) || isinf(unit)) {
        return false;
    }
    pv /= unit;
    a /= unit;
    b /= unit;
    vec3 n = cross(a - pv, b - pv);
    float nn = dot(n, n);
    if (nn < 1e-30) {
        return false;
    }
    vec3 t_in = t - dot(t, n) / nn * n; // t in the face's plane
    vec3 e = b - a;
    // pv + s t_in = a + r e: solve in the plane with two cross products.
    vec3 c1 = cross(t_in, e);
    float den = dot(c1, n);
    if (abs(den) < 1e-30) {
        return false;
    }
    float s = dot(cross(a - pv, e), n) / den;
    r = dot(cross(a - pv, t_in), n) / den;
    return s > 0.0 && r >= 0.0 && r <= 1.0;
}

// The screen length of the step d (orthographic at the vertex, view v).
float screen_length(vec3 d, vec3 v) {
    return length(d - dot(d, v) * v);
}

// D q1 at corner k of face f (vertex index vi), along `dir` from q1 = q: walks the faces
// around the vertex through the adjacency (at most 32), one way and then, from a border,
// the other, until a step each way along +-dir has crossed a far edge.
float view_curvature_derivative(uint f, int k, float q, vec3 dir) {
    uint vi = index_data[3u * f + uint(k)];
    vec3 pv = position(vi);
    vec3 v = normalize(frame.eye.xyz - pv);
    float sum = 0.0;
    int found = 0;
    bool ahead = false, behind = false;
    for (int way = 0; way < 2 && !(ahead && behind); way++) {
        uint g = f;
        int c = k;
        for (int step = 0; step < 32; step++) {
            uint ia = index_data[3u * g + uint((c + 1) % 3)];
            uint ib = index_data[3u * g + uint((c + 2) % 3)];
            vec3 pa = position(ia), pb = position(ib);
            float r;
            for (int side = 0; side < 2; side++) {
                bool done = side == 0 ? ahead : behind;
                vec3 t = side == 0 ? dir : -dir;
                if (!done && ray_crosses(pv, t, pa, pb, r)) {
                    float qa, qb;
                    vec3 unused;
                    view_curvature(ia, qa, unused);
                    view_curvature(ib, qb, unused);
                    vec3 hit = mix(pa, pb, r);
                    float len = screen_length(hit - pv, v);
                    if (len > 1e-12) {
                        float dq = (mix(qa, qb, r) - q) / len;
                        sum += side == 0 ? dq : -dq;
                        found++;
                    }
                    if (side == 0) {
                        ahead = true;
                    } else {
                        behind = true;
                    }
                }
            }
            if (ahead && behind) {
                break;
            }
            // The next face around the vertex: across the edge from the vertex to corner
            // c + 1 (way 0) or from corner c + 2 to the vertex (way 1).
            int edge = way == 0 ? c : (c + 2) % 3;
            int next = adjacency[3u * g + uint(edge)];
            if (next < 0 || uint(next) == f) {
                break;
            }
            g = uint(next);
            // The corner of g at the vertex (welded: the same position).
            int found_corner = -1;
            for (int j = 0; j < 3; j++) {
                if (position(index_data[3u * g + uint(j)]) == pv) {
                    found_corner = j;
                }
            }
            if (found_corner < 0) {
                break;
            }
            c = found_corner;
        }
    }
    return found > 0 ? sum / float(found) : 0.0;
}

// Apparent ridges across face f (corners p, vertex indices i): front-facing corners only.
void apparent_ridges(uint f, uint i[3], vec3 p[3]) {
    float q[3];
    vec3 dir[3];
    for (int j = 0; j < 3; j++) {
        view_curvature(i[j], q[j], dir[j]);
        if (q[j] <= 0.0) {
            return;
        }
    }
    float e[3];
    vec3 g[3];
    for (int j = 0; j < 3; j++) {
        // One orientation across the face (the derivative changes sign with it).
        if (j > 0 && dot(dir[j], dir[0]) < 0.0) {
            dir[j] = -dir[j];
        }
        e[j] = view_curvature_derivative(f, j, q[j], dir[j]);
        g[j] = e[j] * dir[j];
    }
    extremum_lines(p, g, e, q, frame.feature_tests.z, KIND_APPARENT_RIDGE);
}
