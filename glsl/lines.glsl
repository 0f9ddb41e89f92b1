// Per-view line quantities at a vertex (rtsc's compute_perview, from DeCarlo et al. 2003
// and 2004), in object space:
//   ndotv = n.v (contours are its zero set);
//   kr = k1 u^2 + k2 v^2 = kappa_r sin^2(theta), with (u, v) the view vector in the principal
//        frame (suggestive contours are its zero set);
//   num = sin(theta) D_w kappa_r = C(w,w,w) sin(theta) - 2 tau^2 cos(theta), the tau form;
//   the test for suggestive contours is num / ndotv = D_w kappa_r tan(theta) > threshold.
struct PerView {
    float ndotv;
    float kr;
    float num;
};

PerView per_view(vec3 p, vec3 n, vec3 pdir1, vec2 k, vec4 c, vec3 eye) {
    PerView o;
    vec3 view = normalize(eye - p);
    vec3 pdir2 = cross(n, pdir1);
    float u = dot(view, pdir1);
    float v = dot(view, pdir2);
    float u2 = u * u;
    float v2 = v * v;
    o.ndotv = dot(n, view);
    o.kr = k.x * u2 + k.y * v2;
    float s2 = u2 + v2;
    if (s2 < 1e-12) {
        o.num = 0.0;
        return o;
    }
    float cwww = u2 * (u * c.x + 3.0 * v * c.y) + v2 * (3.0 * u * c.z + v * c.w);
    float tau = (k.y - k.x) * u * v / s2;
    o.num = cwww / s2 - 2.0 * o.ndotv * tau * tau;
    return o;
}
