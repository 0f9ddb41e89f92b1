// The storage buffers of line extraction (set 1): the mesh as the compute stage reads it,
// and the segments it writes, drawn by segments.vert with an indirect draw.

// One extracted segment: object-space end points, its line type (line_kinds.glsl) and
// rtsc's fade at each end (packUnorm2x16(alpha_a, alpha_b)). 32 bytes in std430.
struct Segment {
    vec3 a;
    uint kind;
    vec3 b;
    uint alpha;
};

layout(set = 1, binding = 0, std430) readonly buffer Vertices { float vertex_data[]; };  // 9 floats each
layout(set = 1, binding = 1, std430) readonly buffer Surface { float surface_data[]; };  // 12 floats each
layout(set = 1, binding = 2, std430) readonly buffer Indices { uint index_data[]; };
layout(set = 1, binding = 3, std430) buffer Segments { Segment segments[]; };
// A VkDrawIndirectCommand (one instance of 6 vertices per segment: the extraction adds 6
// to vertex_count for each segment it finds), then the limits.
layout(set = 1, binding = 4, std430) buffer Draw {
    uint vertex_count;
    uint instance_count;
    uint first_vertex;
    uint first_instance;
    uint face_count;
    uint max_segments;
} draw;
layout(set = 1, binding = 5, std430) readonly buffer Adjacency { int adjacency[]; };   // 3 faces per face, -1 = border
// Per face: its segment count (counting phase), then where its segments start (after the scan).
layout(set = 1, binding = 6, std430) buffer Offsets { uint offsets[]; };
// Per face: its material (the index of its draw range), for material boundaries.
layout(set = 1, binding = 7, std430) readonly buffer FaceMaterials { uint face_material[]; };
// What the view makes of the mesh, written by line_view.comp before each extraction: per
// face (the first face_count entries) 1.0 where it is turned to the eye (outline edges),
// then per vertex three floats, n.v, kr and num (lines.glsl), for the view-dependent lines.
// Each is computed once instead of once per face that reads it (a vertex has about six).
layout(set = 1, binding = 8, std430) buffer ViewData { float view_data[]; };

// The number of vertices (the surface buffer holds 12 floats for each).
uint vertex_count() {
    return uint(surface_data.length()) / 12u;
}
