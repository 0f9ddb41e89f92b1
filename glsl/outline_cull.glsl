// The storage buffers of the outline's occlusion culling (set 1, outline/cull.rs): the mesh,
// the model pass's depth copied out, its max-depth levels, and the faces kept.
#include "frame.glsl"

layout(set = 1, binding = 0, std430) readonly buffer Vertices { float vertex_data[]; }; // 9 floats each
layout(set = 1, binding = 1, std430) readonly buffer Indices { uint index_data[]; };
// The depth attachment after the model pass, one float per pixel, top row first.
layout(set = 1, binding = 2, std430) readonly buffer Depth { float depth_data[]; };
// The farthest depth in each 8x8-pixel tile, then in each 8x8 block of tiles (64x64
// pixels), and (before the tiles) in each 8-pixel column of a row of tiles.
layout(set = 1, binding = 3, std430) buffer Tiles { float tiles[]; };
layout(set = 1, binding = 4, std430) buffer Blocks { float blocks[]; };
layout(set = 1, binding = 7, std430) buffer Columns { float columns[]; };
// The corners of every face kept, three indices each, in the order the faces were found.
layout(set = 1, binding = 5, std430) writeonly buffer Kept { uint kept[]; };
// A VkDrawIndexedIndirectCommand (index_count grows by 3 per face kept), then the face count.
layout(set = 1, binding = 6, std430) buffer Draw {
    uint index_count;
    uint instance_count;
    uint first_index;
    int vertex_offset;
    uint first_instance;
    uint face_count;
} draw;

// Half the line width plus the pixels a wide line reaches past its end points and the
// rounding of the box to whole pixels, in pixels.
layout(push_constant) uniform Cull { vec4 reach; } cull;

const uint TILE = 8u;

uvec2 image_size() { return uvec2(frame.viewport.xy); }
uvec2 tile_grid() { return (image_size() + TILE - 1u) / TILE; }
uvec2 block_grid() { return (tile_grid() + TILE - 1u) / TILE; }
