// The storage buffers of the outline's occlusion culling (set 1, outline/cull.rs): the mesh,
// the model pass's depth copied out, its max-depth levels, and the faces kept.
#include "frame.glsl"

layout(set = 1, binding = 0, std430) readonly buffer Vertices { float vertex_data[]; }; // 9 floats each
layout(set = 1, binding = 1, std430) readonly buffer Indices { uint index_data[]; };
// The depth attachment after the model pass, one float per pixel, top row first.
layout(set = 1, binding = 2, std430) readonly buffer Depth { float depth_data[]; };
// The farthest depth in each 8x8-pixel tile, then in each 8x8 block of tiles (64x64
// pixels).
layout(set = 1, binding = 3, std430) buffer Tiles { float tiles[]; };
layout(set = 1, binding = 4, std430) buffer Blocks { float blocks[]; };
// The corners of every face kept, three indices each, in the order the faces were found.
layout(set = 1, binding = 5, std430) writeonly buffer Kept { uint kept[]; };
// A VkDrawIndexedIndirectCommand (index_count grows by 3 per face drawn as a face), then the
// face count and the faces kept.
layout(set = 1, binding = 6, std430) buffer Draw {
    uint index_count;
    uint instance_count;
    uint first_index;
    int vertex_offset;
    uint first_instance;
    uint face_count;
    // The faces whose lines can show (drawn as faces, or by their edges once each).
    uint kept_count;
} draw;

// Each edge once (outline.each_edge_once): per face, the depth offset its lines take if
// it is drawn (a back face kept), else -1; the faces across each face's edges (corner k to
// k+1; -1 at a border or a non-manifold edge); the edges drawn, three words each (its two
// corners' vertices, the offset's bits); their VkDrawIndirectCommand (two vertices each).
layout(set = 1, binding = 7, std430) buffer FaceOffsets { float face_offset[]; };
layout(set = 1, binding = 8, std430) readonly buffer Adjacency { int adjacency[]; };
layout(set = 1, binding = 9, std430) buffer Edges { uint edges[]; };
layout(set = 1, binding = 10, std430) buffer EdgeDraw {
    uint vertex_count;
    uint instance_count;
    uint first_vertex;
    uint first_instance;
} edge_draw;

// Half the line width plus the pixels a wide line reaches past its end points and the
// rounding of the box to whole pixels, in pixels.
// y, z: the depth bias's constant and slope factors (each edge once).
layout(push_constant) uniform Cull { vec4 reach; } cull;

const uint TILE = 8u;

uvec2 image_size() { return uvec2(frame.viewport.xy); }
uvec2 tile_grid() { return (image_size() + TILE - 1u) / TILE; }
uvec2 block_grid() { return (tile_grid() + TILE - 1u) / TILE; }
