#version 450
// Outline culling, step 2 (outline/cull.rs): keeps each face whose wide lines could show.
// A face is dropped only when the outline pipeline would draw none of its pixels:
//   - it faces the eye (the pipeline culls front faces: glCullFace(GL_FRONT)), or
//   - its lines lie behind the model everywhere they reach: the nearest depth its lines
//     can have is no nearer than the farthest depth the model left under its box (the
//     lines' depth test is LESS, and the depth bias only pushes them further back).
// Anything in doubt (a corner behind the eye, a box too big for 16 tiles of either level,
// an edge-on face) is kept, so the picture is the one every back face gives.
#include "outline_cull.glsl"

// The kept faces' offsets are written for the edge pass (outline_edges.comp).
layout(constant_id = 0) const bool EACH_EDGE_ONCE = false;
// The occlusion test against the model's depth; without it (each edge once for a small
// mesh, before the model pass) every back face in the image is kept.
layout(constant_id = 1) const bool OCCLUSION = true;

layout(local_size_x = 64) in;

// The farthest depth the model left in the pixel box lo..hi (inclusive), or 1.0 (the
// clear value: nothing nearer can be ruled out) where the box needs too many tiles.
float farthest_under(uvec2 lo, uvec2 hi) {
    uvec2 t0 = lo / TILE, t1 = hi / TILE;
    uvec2 n = t1 - t0 + 1u;
    if (n.x * n.y <= 16u) {
        uint w = tile_grid().x;
        float m = 0.0;
        for (uint y = t0.y; y <= t1.y; y++) {
            for (uint x = t0.x; x <= t1.x; x++) {
                m = max(m, tiles[y * w + x]);
            }
        }
        return m;
    }
    uvec2 b0 = t0 / TILE, b1 = t1 / TILE;
    n = b1 - b0 + 1u;
    if (n.x * n.y <= 16u) {
        uint w = block_grid().x;
        float m = 0.0;
        for (uint y = b0.y; y <= b1.y; y++) {
            for (uint x = b0.x; x <= b1.x; x++) {
                m = max(m, blocks[y * w + x]);
            }
        }
        return m;
    }
    return 1.0;
}

// The depth offset the rasterizer gives a polygon (Vulkan's depth bias, as lavapipe computes
// it for a float depth buffer): the slope factor times the larger of |dz/dx| and |dz/dy|
// in window coordinates, plus the constant factor times the smallest step of a float at
// the polygon's largest depth (2^(e - 23) for its exponent e).
float polygon_offset(vec2 s[3], float z[3]) {
    vec3 e = vec3(s[0] - s[2], z[0] - z[2]);
    vec3 g = vec3(s[1] - s[2], z[1] - z[2]);
    float det = e.x * g.y - e.y * g.x;
    float a = e.y * g.z - e.z * g.y;
    float b = e.z * g.x - e.x * g.z;
    float slope = max(abs(a / det), abs(b / det));
    float zmax = max(abs(z[0]), max(abs(z[1]), abs(z[2])));
    int exponent = int((floatBitsToUint(zmax) >> 23u) & 0xffu) - 23;
    float step = exponent > 0 ? uintBitsToFloat(uint(exponent) << 23u) : 0.0;
    return cull.reach.y * step + cull.reach.z * slope;
}

// Set by lines_can_show for a face with a corner behind the eye.
bool behind_eye = false;

bool lines_can_show(uint f) {
    vec4 c[3];
    for (uint k = 0u; k < 3u; k++) {
        uint v = index_data[3u * f + k];
        vec3 p = vec3(vertex_data[9u * v], vertex_data[9u * v + 1u], vertex_data[9u * v + 2u]);
        c[k] = frame.mvp * vec4(p, 1.0);
    }
    if (min(c[0].w, min(c[1].w, c[2].w)) <= 0.0) {
        behind_eye = true;
        return true; // a corner behind the eye: no box to test
    }
    vec2 size = frame.viewport.xy;
    vec2 s[3];
    float z[3];
    for (uint k = 0u; k < 3u; k++) {
        vec3 n = c[k].xyz / c[k].w;
        // The window position (GL's viewport orientation: y flipped, rows from the top).
        s[k] = vec2(0.5 + 0.5 * n.x, 0.5 - 0.5 * n.y) * size;
        z[k] = n.z;
    }
    // Twice the signed area in window pixels; counter-clockwise in GL terms (front) is
    // negative here, as the y axis points down. Only clearly front faces are dropped.
    vec2 e1 = s[1] - s[0], e2 = s[2] - s[0];
    float area = e1.x * e2.y - e1.y * e2.x;
    if (area < -0.01) {
        return false;
    }
    vec2 lo = min(s[0], min(s[1], s[2])) - cull.reach.x;
    vec2 hi = max(s[0], max(s[1], s[2])) + cull.reach.x;
    if (any(lessThan(hi, vec2(0.0))) || any(greaterThanEqual(lo, size))) {
        return false; // no pixel of its lines is in the image
    }
    // Along a wide line depth is interpolated between its end points and goes on past
    // them for the pixels beyond: allow two pixels' worth of each edge's depth slope.
    float slope = 0.0;
    for (uint k = 0u; k < 3u; k++) {
        uint l = (k + 1u) % 3u;
        slope = max(slope, abs(z[l] - z[k]) / max(distance(s[k], s[l]), 1.0));
    }
    float nearest = min(z[0], min(z[1], z[2])) - 2.0 * slope - 1e-6;
    // Each edge once, its lines are drawn with exactly its offset (outline_edges.vert):
    // their depth is that much farther, everywhere.
    float offset = EACH_EDGE_ONCE && area > 0.0 ? polygon_offset(s, z) : 0.0;
    uvec2 a = uvec2(max(lo, vec2(0.0)));
    uvec2 b = min(uvec2(max(hi, vec2(0.0))), image_size() - 1u);
    bool show = !OCCLUSION || nearest + offset < farthest_under(a, b);
    if (EACH_EDGE_ONCE && show && area > 0.0) {
        // Drawn as a back face: its edges take its offset (the edge pass reads it).
        face_offset[f] = offset;
    }
    return show;
}

void main() {
    uint f = gl_GlobalInvocationID.x;
    if (f >= draw.face_count) {
        return;
    }
    if (EACH_EDGE_ONCE) {
        face_offset[f] = -1.0; // not drawn, unless lines_can_show says otherwise
    }
    if (!lines_can_show(f)) {
        return;
    }
    atomicAdd(draw.kept_count, 1u);
    // Each edge once: the edge pass draws the back faces' edges; only a face with a corner
    // behind the eye (its offset is the clipped polygon's, not computable here) is drawn
    // as a face, with the pipeline's own depth bias.
    if (EACH_EDGE_ONCE && !behind_eye) {
        return;
    }
    uint at = atomicAdd(draw.index_count, 3u);
    for (uint k = 0u; k < 3u; k++) {
        kept[at + k] = index_data[3u * f + k];
    }
}
