// Cel banding: the report's "reduce extreme light and dark values" clamp, then n bands.

// Index of the band x falls in, 0..n-1, optionally with edges smoothed over one pixel:
// with y = t n, the hard index is floor(y); the smooth one replaces each unit step at an
// integer y by a ramp as wide as fwidth(y), the change of y across one pixel.
float band_index(float t, float n, bool aa) {
    float y = clamp(t, 0.0, 1.0) * n;
    float g = y - 0.5;
    float step_ = aa ? smoothstep(0.5 - 0.5 * fwidth(y), 0.5 + 0.5 * fwidth(y), fract(g))
                     : step(0.5, fract(g));
    return clamp(floor(g) + step_, 0.0, n - 1.0);
}

// "even" mode: n levels spread from lo to hi (n = 1: everything hi).
vec3 cel_even(vec3 x, float n, float lo, float hi, bool aa) {
    if (n < 1.5) {
        return vec3(hi);
    }
    vec3 t = (x - lo) / max(hi - lo, 1e-6);
    vec3 i = vec3(band_index(t.r, n, aa), band_index(t.g, n, aa), band_index(t.b, n, aa));
    return lo + (hi - lo) * i / (n - 1.0);
}

// "even" mode on one value (grey light: every channel is the same).
float cel_even1(float x, float n, float lo, float hi, bool aa) {
    if (n < 1.5) {
        return hi;
    }
    float i = band_index((x - lo) / max(hi - lo, 1e-6), n, aa);
    return lo + (hi - lo) * i / (n - 1.0);
}

// "report" mode: the report's per-channel formula, floor(c n) / n.
vec3 cel_report(vec3 x, float n) {
    return floor(x * n) / n;
}

// Per-channel levels of a texture colour (0..1): n levels from 0 to 1.
vec3 cel_levels(vec3 c, float n) {
    if (n < 1.5) {
        return vec3(1.0);
    }
    return min(floor(c * n), n - 1.0) / (n - 1.0);
}
