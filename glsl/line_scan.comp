#version 450
// Between the two extraction phases: each face's segment count becomes where its segments
// start (an exclusive prefix sum, in face order), and the total becomes the draw's instance
// count, so the order of the segment list no longer depends on which thread ran first.
// One workgroup: 256 invocations each sum a run of faces, one scans the 256 sums, then
// each writes its run's offsets. Every loop stays under 65,536 iterations (llvmpipe ends a
// loop after 65,535, LP_MAX_TGSI_LOOP_ITERATIONS): up to 16.7 million faces.
#include "line_buffers.glsl"

layout(local_size_x = 256) in;

shared uint partial[256];

void main() {
    uint n = draw.face_count;
    uint per = (n + 255u) / 256u;
    uint i = gl_LocalInvocationID.x;
    uint start = min(i * per, n);
    uint end = min(start + per, n);
    uint s = 0u;
    for (uint f = start; f < end; f++) {
        s += offsets[f];
    }
    partial[i] = s;
    barrier();
    if (i == 0u) {
        uint sum = 0u;
        for (uint k = 0u; k < 256u; k++) {
            uint c = partial[k];
            partial[k] = sum;
            sum += c;
        }
        draw.vertex_count = 6u * sum;
    }
    barrier();
    uint run = partial[i];
    for (uint f = start; f < end; f++) {
        uint c = offsets[f];
        offsets[f] = run;
        run += c;
    }
}
