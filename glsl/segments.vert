#version 450
// Segment drawing: every 6 vertices are one extracted segment (vertex i is corner i % 6
// of segment i / 6), all in one instance: lavapipe pays a fixed cost per instance, which
// for tens of thousands of one-quad instances was most of the line drawing. (A fixed
// index buffer that draws 4 vertices per quad was measured too: no faster on lavapipe.)
// Each segment is expanded here into a screen-aligned quad around it, one pixel wider than the line on every side; the fragment
// shader cuts the quad down to a capsule (round caps, so consecutive segments join
// smoothly) with an antialiased edge. (GL: what glLineWidth + GL_LINE_SMOOTH did in rtsc,
// without the width limit; the draw leaves out the kinds not in its mask.)
#include "frame.glsl"
#include "line_buffers.glsl"
#include "line_draw.glsl"
#include "line_kinds.glsl"

// Where this corner is relative to the segment, in pixels: x along it from end a, y across.
layout(location = 0) noperspective out vec2 v_local;
// The segment's length in pixels, the line's half width, the fade at each end.
layout(location = 1) flat out vec4 v_shape;
layout(location = 2) flat out uint v_kind;

const vec2 CORNERS[6] = vec2[6](vec2(0, -1), vec2(1, -1), vec2(1, 1), vec2(0, -1), vec2(1, 1), vec2(0, 1));

void main() {
    uint index = uint(gl_VertexIndex) / 6u;
    Segment s = segments[min(index, draw.max_segments - 1u)];
    v_kind = s.kind;
    if (index >= draw.max_segments || (line_draw.kind_mask & (1u << s.kind)) == 0u) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // past the far plane: clipped
        v_local = vec2(0.0);
        v_shape = vec4(0.0);
        return;
    }
    vec2 corner = CORNERS[uint(gl_VertexIndex) % 6u];
    vec3 pa = s.a, pb = s.b;
    if (s.kind == KIND_OUTLINE) {
        // Behind the surface by frame.outline.w (model units, along the view ray): the
        // model's own faces next to a jagged silhouette hide the band, the background and
        // farther folds do not (the report's back-face lines lie on the back faces).
        pa += normalize(pa - frame.eye.xyz) * frame.outline.w;
        pb += normalize(pb - frame.eye.xyz) * frame.outline.w;
    }
    vec4 ca = frame.mvp * vec4(pa, 1.0);
    vec4 cb = frame.mvp * vec4(pb, 1.0);
    vec2 half_size = 0.5 * frame.viewport.xy;
    vec2 sa = ca.xy / ca.w * half_size;
    vec2 sb = cb.xy / cb.w * half_size;
    vec2 dir = sb - sa;
    float len = length(dir);
    dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
    vec2 normal = vec2(-dir.y, dir.x);
    float half_width;
    // Outline edges: a band w/2 wide just outside the silhouette (the part of the report's
    // w-wide back-face lines that shows), on the right of a -> b, where the face is not.
    vec2 shift = vec2(0.0);
    if (s.kind == KIND_OUTLINE) {
        half_width = 0.25 * frame.outline.z;
        shift = -normal * half_width;
    } else {
        half_width = 0.5 * frame.line_kinds[s.kind].w;
    }
    float r = half_width + 1.0;
    bool at_a = corner.x < 0.5;
    vec4 c = at_a ? ca : cb;
    vec2 offset_px = shift + normal * corner.y * r + dir * (at_a ? -r : r);
    c.xy += offset_px / half_size * c.w;
    gl_Position = c;
    v_local = vec2(at_a ? -r : len + r, corner.y * r);
    v_shape = vec4(len, half_width, unpackUnorm2x16(s.alpha));
}
