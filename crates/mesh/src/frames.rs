//! Tangent frames for the curvature estimate (`curvature.rs`): turning a frame from one
//! normal to another, a face's frame in its corners' vertex frames, and re-expressing the
//! curvature tensor (symmetric 2-tensor) and its derivative (symmetric 3-tensor) in another
//! frame of the same plane.

use glam::Vec3;

/// Rotates the frame (u, v) with normal `from` so its normal becomes `to` (the rotation
/// about from × to), keeping it tangent to the new normal.
fn rotate_frame(u: Vec3, v: Vec3, from: Vec3, to: Vec3) -> (Vec3, Vec3) {
    let d = from.dot(to);
    if d <= -0.9999 {
        return (-u, -v);
    }
    let perp_raw = to - from * d;
    let sin = perp_raw.length();
    if sin < 1e-12 {
        return (u, v);
    }
    let perp = perp_raw / sin;
    // The rotation maps from → to and perp → perp·d − from·sin, and fixes from × to.
    let perp_rot = perp * d - from * sin;
    let turn = |w: Vec3| {
        let (a, b) = (w.dot(from), w.dot(perp));
        w - from * a - perp * b + to * a + perp_rot * b
    };
    (turn(u), turn(v))
}

/// Re-expresses the 2-D symmetric tensor (e, f, g) given in frame (u, v) in frame
/// (nu, nv) (all four tangent to the same plane), with `m` = [[nu·u, nu·v], [nv·u, nv·v]].
pub(crate) fn project_tensor(m: [[f32; 2]; 2], e: f32, f: f32, g: f32) -> (f32, f32, f32) {
    let [[u1, v1], [u2, v2]] = m;
    (
        u1 * u1 * e + 2.0 * u1 * v1 * f + v1 * v1 * g,
        u1 * u2 * e + (u1 * v2 + u2 * v1) * f + v1 * v2 * g,
        u2 * u2 * e + 2.0 * u2 * v2 * f + v2 * v2 * g,
    )
}

/// Re-expresses the symmetric 3-tensor (a, b, c, d) given in frame (u, v) in frame
/// (nu, nv), with `m` as for [`project_tensor`].
pub(crate) fn project_cubic(m: [[f32; 2]; 2], c: [f32; 4]) -> [f32; 4] {
    let [x, y] = m;
    // C(p, q, r) for 2-vectors in the old frame.
    let eval = |p: [f32; 2], q: [f32; 2], r: [f32; 2]| {
        c[0] * p[0] * q[0] * r[0]
            + c[1] * (p[0] * q[0] * r[1] + p[0] * q[1] * r[0] + p[1] * q[0] * r[0])
            + c[2] * (p[0] * q[1] * r[1] + p[1] * q[0] * r[1] + p[1] * q[1] * r[0])
            + c[3] * p[1] * q[1] * r[1]
    };
    [eval(x, x, x), eval(x, x, y), eval(x, y, y), eval(y, y, y)]
}

pub(crate) fn transpose(m: [[f32; 2]; 2]) -> [[f32; 2]; 2] {
    [[m[0][0], m[1][0]], [m[0][1], m[1][1]]]
}

/// A face's frame and its corners' copies of it: the edge direction t, the in-plane b and
/// the face normal nf, and (t, b) turned into each corner vertex's tangent plane (the
/// rotation from nf to the vertex normal). Computed once per face: the tensor fit turns
/// the face's tensor into the vertex frames with them, and the derivative fit turns the
/// vertex tensors into the face frame with the same four dot products (the inverse
/// rotation is the transpose: t · R⁻¹p = Rt · p).
#[derive(Clone, Copy)]
pub(crate) struct FaceFrame {
    pub t: Vec3,
    pub b: Vec3,
    corner: [(Vec3, Vec3); 3],
}

impl FaceFrame {
    pub fn new(p: [Vec3; 3], f: &[usize; 3], normal: &[Vec3]) -> Self {
        let t = (p[1] - p[0]).normalize_or_zero();
        let nf = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        let b = nf.cross(t);
        Self {
            t,
            b,
            corner: [0, 1, 2].map(|k| rotate_frame(t, b, nf, normal[f[k]])),
        }
    }

    /// Corner `k`'s turned face frame dotted with the vertex frame (d1, d2):
    /// [[tu·d1, tu·d2], [tv·d1, tv·d2]], the change of basis between the two frames.
    pub fn basis(&self, k: usize, d1: Vec3, d2: Vec3) -> [[f32; 2]; 2] {
        let (tu, tv) = self.corner[k];
        [[tu.dot(d1), tu.dot(d2)], [tv.dot(d1), tv.dot(d2)]]
    }
}
