#version 450
// Outline culling, step 1 (outline/cull.rs): a two-level max-depth ("hierarchical Z")
// pyramid of the model pass's depth, for outline_cull.comp, in three dispatches:
//   LEVEL 0: the farthest depth of each 8-pixel column of a tile row (neighbouring
//            invocations read neighbouring pixels, which a CPU device loads together);
//   LEVEL 1: of each 8x8 tile, from its 8 columns;
//   LEVEL 2: of each 8x8 block of tiles (64x64 pixels).
// GL 3 had no compute stage: the closest it came was an occlusion query per object
// (glBeginQuery(GL_SAMPLES_PASSED)), which costs the draw it is meant to save.
#include "outline_cull.glsl"

layout(local_size_x = 64) in;
layout(constant_id = 0) const int LEVEL = 0;

void main() {
    uint i = gl_GlobalInvocationID.x;
    uvec2 size = image_size();
    if (LEVEL == 0) {
        // Column x of tile row r: rows 8r .. 8r + 7.
        uint rows = tile_grid().y;
        if (i >= size.x * rows) {
            return;
        }
        uint x = i % size.x, r = i / size.x;
        uint y1 = min(TILE * r + TILE, size.y);
        float farthest = 0.0;
        for (uint y = TILE * r; y < y1; y++) {
            farthest = max(farthest, depth_data[y * size.x + x]);
        }
        columns[i] = farthest;
        return;
    }
    uvec2 dst = LEVEL == 1 ? tile_grid() : block_grid();
    if (i >= dst.x * dst.y) {
        return;
    }
    uvec2 at = uvec2(i % dst.x, i / dst.x);
    float farthest = 0.0;
    if (LEVEL == 1) {
        uint x1 = min(TILE * at.x + TILE, size.x);
        for (uint x = TILE * at.x; x < x1; x++) {
            farthest = max(farthest, columns[at.y * size.x + x]);
        }
        tiles[i] = farthest;
    } else {
        uvec2 src = tile_grid();
        uvec2 lo = at * TILE;
        uvec2 hi = min(lo + TILE, src);
        for (uint y = lo.y; y < hi.y; y++) {
            for (uint x = lo.x; x < hi.x; x++) {
                farthest = max(farthest, tiles[y * src.x + x]);
            }
        }
        blocks[i] = farthest;
    }
}
