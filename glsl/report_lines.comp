#version 450
// The report's line method (its "implementation three"), one invocation per face: the dot
// product of the face normal with the view direction; zero (a sign change to a neighbour)
// is a contour; a front face whose value is well below its neighbours' mean is a
// suggestive contour. Contours are emitted as the shared mesh edge; a suggestive face as the
// segment across it between the midpoints of the edges to its two brightest neighbours.
// The view-independent line types come from feature_lines.glsl, as in segments.comp.
#include "frame.glsl"
#include "line_buffers.glsl"
#include "line_variant.glsl"
#include "line_kinds.glsl"
#include "line_emit.glsl"
#include "feature_lines.glsl"

layout(local_size_x = 64) in;

vec3 corner(uint f, int k) {
    return position(index_data[3 * f + uint(k)]);
}

float facing(uint f) {
    vec3 a = corner(f, 0), b = corner(f, 1), c = corner(f, 2);
    vec3 n = cross(b - a, c - a);
    float len = length(n);
    if (len < 1e-20) {
        return 0.0;
    }
    return dot(n / len, normalize(frame.eye.xyz - (a + b + c) / 3.0));
}

void main() {
    uint f = gl_GlobalInvocationID.x;
    if (f >= draw.face_count) {
        return;
    }
    begin_face(f);
    uint i[3] = uint[3](index_data[3 * f], index_data[3 * f + 1], index_data[3 * f + 2]);
    vec3 p[3] = vec3[3](position(i[0]), position(i[1]), position(i[2]));
    feature_lines(f, i, p);
    float d = facing(f);
    if (d <= 0.0) {
        return;
    }
    // Edge k runs from corner k to corner k+1; adjacency[3f + k] is the face across it.
    float nd[3];
    float sum = 0.0;
    int count = 0;
    for (int k = 0; k < 3; k++) {
        int g = adjacency[3 * f + uint(k)];
        nd[k] = g >= 0 ? facing(uint(g)) : -1.0;
        if (CONTOURS && nd[k] <= 0.0) {
            emit(corner(f, k), 1.0, corner(f, (k + 1) % 3), 1.0, KIND_CONTOUR);
        }
        if (g >= 0) {
            sum += nd[k];
            count++;
        }
    }
    if (SUGGESTIVE && count == 3 && d < frame.line_tests.z * (sum / 3.0)) {
        int low = nd[0] < nd[1] ? (nd[0] < nd[2] ? 0 : 2) : (nd[1] < nd[2] ? 1 : 2);
        int e1 = (low + 1) % 3, e2 = (low + 2) % 3;
        vec3 m1 = 0.5 * (corner(f, e1) + corner(f, (e1 + 1) % 3));
        vec3 m2 = 0.5 * (corner(f, e2) + corner(f, (e2 + 1) % 3));
        emit(m1, 1.0, m2, 1.0, KIND_SUGGESTIVE);
    }
}
