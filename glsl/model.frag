#version 450
// Model pass, fragment stage. One source for every shading model; the specialization
// constants of model_variant.glsl say which, and which effects, so each style's pipeline
// holds only its own code. The report's model (MODEL_PHONG) is its figure 3: ambient +
// diffuse + Blinn-Phong specular + the terminator rim, then the clamp and the cel bands.
// Bands quantise the summed light of all lights, not each light.
#include "frame.glsl"
#include "material.glsl"
#include "model_variant.glsl"
#include "color.glsl"
#include "cel.glsl"

// Only the inputs of this interface variant are declared (see model.vert); the code that
// reads a missing one is never live in a pipeline built on that variant, and reads a
// constant here so that every variant compiles.
#if HAS_SURFACE
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
#else
#define v_position vec3(0.0, 0.0, -1.0)
#define v_normal vec3(0.0, 0.0, 1.0)
#endif
#if HAS_FLAT
layout(location = 2) flat in vec3 v_flat_normal;
#else
#define v_flat_normal vec3(0.0, 0.0, 1.0)
#endif
#if HAS_UV
layout(location = 3) in vec2 v_uv;
#else
#define v_uv vec2(0.0)
#endif
#if HAS_LINES
layout(location = 4) in vec4 v_lines;
#else
#define v_lines vec4(0.0)
#endif

layout(set = 1, binding = 0) uniform sampler2D material_texture;

layout(location = 0) out vec4 out_color;

// Kd times the texture colour (cel-levelled and palette-mapped if asked for).
vec3 base_color() {
    vec3 c = material.diffuse.rgb;
    if (TEXTURE && material.diffuse.w > 0.5) {
        vec3 s = linear_to_srgb(texture(material_texture, v_uv).rgb);
        if (TEXTURE_LEVELS) {
            s = cel_levels(s, frame.texture_levels.x);
        }
        if (PALETTE_SIZE > 0) {
            vec3 best = frame.palette[0].rgb;
            float best_d = 1e9;
            for (int i = 0; i < PALETTE_SIZE; i++) {
                vec3 d = s - frame.palette[i].rgb;
                float dd = dot(d, d);
                if (dd < best_d) {
                    best_d = dd;
                    best = frame.palette[i].rgb;
                }
            }
            s = best;
        }
        c *= srgb_to_linear(s);
    }
    return c;
}

vec3 light_dir(int i) {
    vec3 l = frame.lights[i].vector.xyz;
    return ((POINT_LIGHTS >> i) & 1) == 0 ? normalize(-l) : normalize(l - v_position);
}

float shininess() {
    return material.specular.w >= 0.0 ? material.specular.w : frame.specular.w;
}

vec3 specular_term(vec3 n, vec3 v) {
    if (!SPECULAR) {
        return vec3(0.0);
    }
    vec3 s = vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT; i++) {
        vec3 l = light_dir(i);
        if (dot(n, l) > 0.0) {
            vec3 h = normalize(l + v);
            s += frame.lights[i].color.rgb * pow(max(dot(n, h), 0.0), shininess());
        }
    }
    return s * frame.specular.rgb * material.specular.rgb;
}

vec3 band(vec3 x) {
    x = clamp(x, vec3(frame.bands.y), vec3(frame.bands.z));
    if (BAND_MODE == BANDS_OFF) {
        return x;
    }
    if (BAND_MODE == BANDS_REPORT) {
        return cel_report(x, frame.bands.x);
    }
    if (GREY_LIGHT) {
        // Every channel holds the same value: band it once.
        return vec3(cel_even1(x.r, frame.bands.x, frame.bands.y, frame.bands.z, BAND_AA));
    }
    return cel_even(x, frame.bands.x, frame.bands.y, frame.bands.z, BAND_AA);
}

// A scalar 0..1 through the bands (Gooch, MToon): n levels from 0 to 1.
float band_scalar(float t) {
    if (BAND_MODE == BANDS_OFF) {
        return t;
    }
    return cel_even1(t, frame.bands.x, 0.0, 1.0, BAND_AA);
}

vec3 ramp(float x) {
    vec3 c = frame.ramp[0].rgb;
    for (int i = 1; i < RAMP_STOPS; i++) {
        vec4 a = frame.ramp[i - 1];
        vec4 b = frame.ramp[i];
        if (x >= a.w) {
            c = mix(a.rgb, b.rgb, clamp((x - a.w) / max(b.w - a.w, 1e-5), 0.0, 1.0));
        }
    }
    return c;
}

// Mean n.l over the lights, weighted by their brightness: -1..1.
float mean_ndotl(vec3 n) {
    float sum = 0.0;
    float weight = 0.0;
    for (int i = 0; i < LIGHT_COUNT; i++) {
        float w = luminance(frame.lights[i].color.rgb);
        sum += w * dot(n, light_dir(i));
        weight += w;
    }
    return weight > 0.0 ? sum / weight : 0.0;
}

// Coverage of a band |f| < (w/2) |grad f| around the zero set of f (the gradient in
// pixels, from dFdx and dFdy: fwidth's |dx| + |dy| would widen diagonal lines by up to
// sqrt 2): its width is w pixels whatever the distance, the curvature or the direction,
// with a one-pixel anti-aliased edge.
float band(float f, float w) {
    float d = abs(f) / max(length(vec2(dFdx(f), dFdy(f))), 1e-8);
    return 1.0 - smoothstep(0.5 * w - 0.5, 0.5 * w + 0.5, d);
}

// The band method's lines: contours where n.v = 0 (kept where kappa_r > 0, as rtsc trims
// them), suggestive contours where kappa_r = 0 on front faces with D_w kappa_r tan(theta)
// above the threshold, faded as rtsc fades them. Only one side of a contour is ever
// visible (the other faces away), so its band is twice as wide: w pixels show.
float line_band_coverage() {
    float w = frame.lines.x;
    float c = 0.0;
    if (BAND_CONTOURS && v_lines.y > 0.0) {
        c = band(v_lines.x, 2.0 * w);
    }
    if (BAND_SUGGESTIVE && gl_FrontFacing && v_lines.w > 0.0 && v_lines.z > 0.0) {
        float fade = frame.line_tests.y > 0.0 ? v_lines.z / (v_lines.z + frame.line_tests.y * v_lines.w) : 1.0;
        c = max(c, band(v_lines.y, w) * fade);
    }
    return c;
}

void main() {
    vec3 n = normalize(FLAT ? v_flat_normal : v_normal);
    if (!gl_FrontFacing) {
        n = -n; // open meshes: light the inside as a surface of its own
    }
    vec3 v = normalize(-v_position);
    vec3 base = base_color();
    vec3 color;

    if (SHADING_MODEL == MODEL_PHONG) {
        vec3 lighting = frame.ambient.rgb;
        for (int i = 0; i < LIGHT_COUNT; i++) {
            float d = dot(n, light_dir(i));
            lighting += frame.lights[i].color.rgb * max(d, 0.0);
            // The report's rim: grey where the light grazes the surface (0 < n.l < 0.16).
            if (TERMINATOR && d > frame.terminator.x && d < frame.terminator.y) {
                lighting += vec3(frame.terminator.z);
            }
        }
        lighting += specular_term(n, v);
        color = base * band(lighting);
    } else if (SHADING_MODEL == MODEL_GOOCH) {
        // Gooch et al.: blend from cool to warm by (1 + n.l) / 2.
        float t = band_scalar((1.0 + mean_ndotl(n)) * 0.5);
        vec3 cool = vec3(0.0, 0.0, frame.gooch.x) + frame.gooch.z * base;
        vec3 warm = vec3(frame.gooch.y, frame.gooch.y, 0.0) + frame.gooch.w * base;
        color = mix(cool, warm, t) + specular_term(n, v);
    } else if (SHADING_MODEL == MODEL_TF2) {
        // Mitchell et al.: ambient + sum of c_i * warp((alpha n.l + beta)^gamma).
        vec3 lighting = frame.ambient.rgb;
        for (int i = 0; i < LIGHT_COUNT; i++) {
            float hl = pow(clamp(frame.tf2.x * dot(n, light_dir(i)) + frame.tf2.y, 0.0, 1.0), frame.tf2.z);
            lighting += frame.lights[i].color.rgb * ramp(hl);
        }
        color = base * band(lighting) + specular_term(n, v);
    } else if (SHADING_MODEL == MODEL_MTOON) {
        // MToon: shade = linearstep(-1 + toony, 1 - toony, n.l + shift); lit/shade blend.
        float lo = -1.0 + frame.mtoon.y;
        float hi = 1.0 - frame.mtoon.y;
        float s = clamp((mean_ndotl(n) + frame.mtoon.x - lo) / max(hi - lo, 1e-4), 0.0, 1.0);
        s = band_scalar(s);
        color = mix(base * frame.mtoon_shade.rgb, base, s);
    } else if (SHADING_MODEL == MODEL_NORMALS) {
        // Debugging: the view-space normal as the byte values of a normal map (the target
        // encodes to sRGB, so the value written is decoded first).
        color = srgb_to_linear(n * 0.5 + 0.5);
    } else {
        color = base;
    }

    if (RIM) {
        // Fresnel rim: pow(saturate(1 - n.v + lift), power), masked by light and by "up".
        float f = pow(clamp(1.0 - dot(n, v) + frame.rim.y, 0.0, 1.0), frame.rim.x);
        float mask = 1.0;
        if (RIM_LIGHT_MASK) {
            float lit = 0.0;
            for (int i = 0; i < LIGHT_COUNT; i++) {
                lit += max(dot(n, light_dir(i)), 0.0);
            }
            mask = mix(1.0, clamp(lit, 0.0, 1.0), frame.rim.z);
        }
        if (RIM_UP_BIAS) {
            mask *= mix(1.0, max(dot(n, frame.up.xyz), 0.0), frame.rim.w);
        }
        color += frame.rim_color.rgb * f * mask;
    }
    if (BAND_CONTOURS || BAND_SUGGESTIVE) {
        // Coverage in sRGB terms, as the segments' ink (segments_body.glsl) and rtsc's
        // blending take it: black ink of coverage c leaves 1 - c of the sRGB value.
        float through = srgb_to_linear(vec3(1.0 - line_band_coverage())).x;
        color = mix(frame.line_color.rgb, color, through);
    }
    out_color = vec4(color, 1.0);
}
