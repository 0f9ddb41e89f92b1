#version 450
// Outline culling, step 1 (outline/cull.rs): a two-level max-depth ("hierarchical Z")
// pyramid of the model pass's depth, for outline_cull.comp, in two dispatches:
//   LEVEL 1: the farthest depth of each 8x8 tile, one invocation per tile;
//   LEVEL 2: of each 8x8 block of tiles (64x64 pixels).
// llvmpipe loads a storage buffer lane by lane, one access per component it cannot prove
// uniform, so the cost of this pass is its number of loads: with ROWS_OF_VEC4 (the image
// width a multiple of 4, so that every tile row starts on a 16-byte boundary) a tile row
// is two vec4 loads instead of eight float loads (measured: docs/performance.md).
// GL 3 had no compute stage: the closest it came was an occlusion query per object
// (glBeginQuery(GL_SAMPLES_PASSED)), which costs the draw it is meant to save.
#include "outline_cull.glsl"

layout(local_size_x = 64) in;
layout(constant_id = 0) const int LEVEL = 1;
layout(constant_id = 1) const bool ROWS_OF_VEC4 = false;

// The same depth as four pixels per element (outline_cull.glsl's Depth, read whole).
layout(set = 1, binding = 2, std430) readonly buffer Depth4 { vec4 depth_quads[]; };

float max4(vec4 v) { return max(max(v.x, v.y), max(v.z, v.w)); }

void main() {
    uint i = gl_GlobalInvocationID.x;
    uvec2 size = image_size();
    uvec2 dst = LEVEL == 1 ? tile_grid() : block_grid();
    if (i >= dst.x * dst.y) {
        return;
    }
    uvec2 at = uvec2(i % dst.x, i / dst.x);
    float farthest = 0.0;
    if (LEVEL == 1) {
        uvec2 lo = at * TILE;
        uvec2 hi = min(lo + TILE, size);
        for (uint y = lo.y; y < hi.y; y++) {
            if (ROWS_OF_VEC4) {
                // lo.x and the width are multiples of 4: the tile row is one or two
                // whole elements (one at the right edge of a width of 8k + 4).
                uint q = (y * size.x + lo.x) / 4u;
                vec4 m = depth_quads[q];
                if (hi.x - lo.x > 4u) {
                    m = max(m, depth_quads[q + 1u]);
                }
                farthest = max(farthest, max4(m));
            } else {
                for (uint x = lo.x; x < hi.x; x++) {
                    farthest = max(farthest, depth_data[y * size.x + x]);
                }
            }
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
