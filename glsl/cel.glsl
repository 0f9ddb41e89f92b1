// Cel banding: the report's "reduce extreme light and dark values" clamp, then n bands.

// Quantises x (already clamped to [lo, hi]) into n levels spread evenly from lo to hi:
// band i of n covers [lo + i (hi-lo)/n, lo + (i+1)(hi-lo)/n) and takes the value
// lo + i (hi-lo)/(n-1), so the darkest band is lo and the brightest hi (n = 1: all hi).
vec3 cel_band(vec3 x, float n, float lo, float hi) {
    if (n < 1.5) {
        return vec3(hi);
    }
    vec3 t = clamp((x - lo) / max(hi - lo, 1e-6), 0.0, 1.0);
    vec3 i = min(floor(t * n), n - 1.0);
    return lo + (hi - lo) * i / (n - 1.0);
}
