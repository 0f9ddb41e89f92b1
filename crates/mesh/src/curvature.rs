//! Per-vertex curvature (Rusinkiewicz, "Estimating curvatures and their derivatives on
//! triangle meshes", 3DPVT 2004), implemented from the paper's math.
//!
//! On the welded mesh (UV seams do not split it):
//! 1. each vertex gets a smooth normal and a tangent frame;
//! 2. each face fits its second fundamental form II to the change of the vertex normals
//!    along its three edges (least squares: II·(e·t, e·b) ≈ (Δn·t, Δn·b));
//! 3. the face tensors are rotated into each corner's vertex frame and averaged with
//!    mixed-Voronoi corner-area weights (Meyer et al. 2003);
//! 4. each vertex tensor is diagonalised into principal curvatures and directions;
//! 5. the same fit on the change of the curvature tensor gives the derivative tensor C
//!    (four numbers: C111, C112, C122, C222 in the principal frame).
//!
//! Sign: convex is positive for outward normals (a sphere of radius R has 1/R).

use glam::Vec3;
use rayon::prelude::*;

use crate::feature_size;
use crate::frames::{project_cubic, project_tensor, transpose, FaceFrame};
use crate::normals::smooth_normals;
use crate::runs::scatter_faces;
use crate::vertex::Vertex;
use crate::weld::weld_positions;

/// Curvature at one vertex.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VertexCurvature {
    /// Unit normal used for the estimate (smooth, welded).
    pub normal: Vec3,
    /// First principal direction (|k1| ≥ |k2|).
    pub pdir1: Vec3,
    /// Second principal direction.
    pub pdir2: Vec3,
    /// First principal curvature.
    pub k1: f32,
    /// Second principal curvature.
    pub k2: f32,
    /// Derivative tensor in the principal frame: C(e1,e1,e1), C(e1,e1,e2), C(e1,e2,e2), C(e2,e2,e2).
    pub dcurv: [f32; 4],
}

/// Curvature of a whole mesh.
#[derive(Clone, Debug)]
pub struct Curvature {
    /// One entry per vertex of the input (split vertices share their welded value).
    pub vertices: Vec<VertexCurvature>,
    /// rtsc's feature size: thresholds divided by fs² become scale-free.
    pub feature_size: f32,
}

/// Solves the symmetric positive (semi-)definite system `a x = b` by Gaussian elimination
/// with partial pivoting; singular systems give zeros.
fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> [f64; N] {
    for col in 0..N {
        let pivot = (col..N)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        if a[pivot][col].abs() < 1e-30 {
            return [0.0; N];
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = a[col];
        for row in col + 1..N {
            let f = a[row][col] / pivot_row[col];
            for (x, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let mut s = b[row];
        for k in row + 1..N {
            s -= a[row][k] * x[k];
        }
        x[row] = s / a[row][row];
    }
    x
}

/// Corner areas of a triangle: each corner's share of the Voronoi regions of the three
/// vertices, clipped to the triangle. Non-obtuse: the circumcentre's barycentric weights
/// split the area. Obtuse at corner i: the circumcentre lies outside, and each of the two
/// other corners keeps the quarter-disc-like region bounded by its edges' perpendicular
/// bisectors, −¼ l² A / (e_i · e), with the rest going to corner i (as trimesh2 computes
/// the point areas rtsc's curvatures are weighted by).
fn corner_areas(p: [Vec3; 3]) -> [f32; 3] {
    let e = [p[2] - p[1], p[0] - p[2], p[1] - p[0]];
    let area = 0.5 * e[0].cross(e[1]).length();
    let l2 = [
        e[0].length_squared(),
        e[1].length_squared(),
        e[2].length_squared(),
    ];
    // Weight of edge i in the Voronoi areas: l_i² (l_j² + l_k² − l_i²) ∝ l_i² cot(angle_i).
    let w = [
        l2[0] * (l2[1] + l2[2] - l2[0]),
        l2[1] * (l2[2] + l2[0] - l2[1]),
        l2[2] * (l2[0] + l2[1] - l2[2]),
    ];
    for i in 0..3 {
        if w[i] <= 0.0 {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let mut c = [0.0; 3];
            // Corner j lies between edges k (towards i) and i; l2[k] is |e_k|², etc.
            c[j] = -0.25 * l2[k] * area / e[i].dot(e[k]);
            c[k] = -0.25 * l2[j] * area / e[i].dot(e[j]);
            c[i] = area - c[j] - c[k];
            if c.iter().all(|a| a.is_finite()) {
                return c;
            }
            return [area / 3.0; 3];
        }
    }
    let s = 0.5 * area / (w[0] + w[1] + w[2]);
    [s * (w[1] + w[2]), s * (w[0] + w[2]), s * (w[0] + w[1])]
}

/// Computes curvature and its derivative for every vertex of `vertices`/`indices`, with
/// the feature size from rtsc's draw over `vertices`.
pub fn compute(vertices: &[Vertex], indices: &[u32]) -> Curvature {
    compute_with(vertices, indices, &[])
}

/// [`compute`], with the feature size from the vertices in `sample` (as
/// [`crate::Mesh::feature_sample`]: rtsc's draw from the file; empty: from `vertices`).
pub fn compute_with(vertices: &[Vertex], indices: &[u32], sample: &[u32]) -> Curvature {
    // Computed on the model moved to the origin and scaled to unit size, then scaled back:
    // the squared lengths and thresholds below would overflow or vanish in f32 for models
    // at 1e10 or 1e-9 (curvature scales as 1/size, its derivative as 1/size²).
    let bounds = crate::Bounds::of(vertices.iter().map(|v| v.position));
    let (c, r) = (bounds.center(), bounds.radius());
    if !(r > 0.0 && r.is_finite()) {
        return compute_unit(vertices, indices, sample);
    }
    let unit: Vec<Vertex> = vertices
        .iter()
        .map(|v| Vertex {
            position: ((Vec3::from(v.position) - c) / r).into(),
            ..*v
        })
        .collect();
    let mut out = compute_unit(&unit, indices, sample);
    for v in &mut out.vertices {
        v.k1 /= r;
        v.k2 /= r;
        for d in &mut v.dcurv {
            *d /= r * r;
        }
    }
    out.feature_size *= r;
    out
}

/// [`compute`] for a model of about unit size. The loops over faces run on every core
/// (`runs.rs`); the result does not depend on how many there are.
fn compute_unit(vertices: &[Vertex], indices: &[u32], sample: &[u32]) -> Curvature {
    let welded = weld_positions(vertices.iter().map(|v| v.position));
    let n = welded.count;
    // Welded positions, normals and faces.
    let mut pos = vec![Vec3::ZERO; n];
    for (i, v) in vertices.iter().enumerate() {
        pos[welded.id[i] as usize] = Vec3::from(v.position);
    }
    let _ = smooth_normals;
    // Max's (1999) weights, as trimesh2 (and so rtsc) computes the normals its curvature
    // starts from: each face adds (a x b) / (|a|^2 |b|^2) at a corner with edges a, b.
    let normal: Vec<Vec3> =
        scatter_faces(indices.len() / 3, n, |faces, normal: &mut [[f32; 3]]| {
            for t in indices[3 * faces.start..3 * faces.end].chunks_exact(3) {
                let c = [0, 1, 2].map(|k| welded.id[t[k] as usize] as usize);
                for k in 0..3 {
                    let (p0, p1, p2) = (pos[c[k]], pos[c[(k + 1) % 3]], pos[c[(k + 2) % 3]]);
                    let (a, b) = ((p1 - p0).as_dvec3(), (p2 - p0).as_dvec3());
                    let w = a.length_squared() * b.length_squared();
                    if w > 0.0 && w.is_finite() {
                        let sum = Vec3::from(normal[c[k]]) + (a.cross(b) / w).as_vec3();
                        normal[c[k]] = sum.into();
                    }
                }
            }
        })
        .into_par_iter()
        .map(|v| Vec3::from(v).normalize_or(Vec3::Z))
        .collect();
    let faces: Vec<[usize; 3]> = indices
        .chunks_exact(3)
        .map(|t| [0, 1, 2].map(|k| welded.id[t[k] as usize] as usize))
        .filter(|f| f[0] != f[1] && f[1] != f[2] && f[0] != f[2])
        .collect();

    // Initial vertex frames: any incident edge, made tangent.
    let mut pdir1 = vec![Vec3::ZERO; n];
    for f in &faces {
        for k in 0..3 {
            let (a, b) = (f[k], f[(k + 1) % 3]);
            if pdir1[a] == Vec3::ZERO {
                pdir1[a] = (pos[b] - pos[a]).cross(normal[a]).normalize_or_zero();
            }
        }
    }
    let mut pdir2: Vec<Vec3> = (0..n).map(|i| normal[i].cross(pdir1[i])).collect();

    let corners: Vec<[f32; 3]> = faces
        .par_iter()
        .map(|f| corner_areas(f.map(|i| pos[i])))
        .collect();
    let point_area: Vec<f32> = scatter_faces(faces.len(), n, |run, area: &mut [[f32; 1]]| {
        for (f, c) in faces[run.clone()].iter().zip(&corners[run]) {
            for k in 0..3 {
                area[f[k]][0] += c[k];
            }
        }
    })
    .into_iter()
    .map(|[a]| a)
    .collect();

    // Face frames, and their copies in the corners' vertex frames.
    let frames: Vec<FaceFrame> = faces
        .par_iter()
        .map(|f| FaceFrame::new(f.map(|i| pos[i]), f, &normal))
        .collect();
    // A corner's weight in its vertex's sums: its area over the vertex's point area.
    let weight = |f: &[usize; 3], c: &[f32; 3], k: usize| {
        let a = point_area[f[k]];
        (a > 0.0).then(|| c[k] / a)
    };

    // Second fundamental form per face, accumulated into vertex frames.
    let tensor = scatter_faces(faces.len(), n, |run, tensor: &mut [[f32; 3]]| {
        let runs = faces[run.clone()].iter().zip(&corners[run.clone()]);
        for ((f, c), fr) in runs.zip(&frames[run]) {
            let p = f.map(|i| pos[i]);
            let mut m = [[0.0f64; 3]; 3];
            let mut rhs = [0.0f64; 3];
            for k in 0..3 {
                let (i, j) = (f[(k + 1) % 3], f[(k + 2) % 3]);
                let e = p[(k + 2) % 3] - p[(k + 1) % 3];
                let dn = normal[j] - normal[i];
                let (u, v) = (e.dot(fr.t) as f64, e.dot(fr.b) as f64);
                let (dnu, dnv) = (dn.dot(fr.t) as f64, dn.dot(fr.b) as f64);
                // Rows [u v 0]·(e f g) = dnu and [0 u v]·(e f g) = dnv.
                m[0][0] += u * u;
                m[0][1] += u * v;
                m[1][1] += u * u + v * v;
                m[1][2] += u * v;
                m[2][2] += v * v;
                rhs[0] += dnu * u;
                rhs[1] += dnu * v + dnv * u;
                rhs[2] += dnv * v;
            }
            m[1][0] = m[0][1];
            m[2][1] = m[1][2];
            let [e, ff, g] = solve(m, rhs).map(|x| x as f32);
            for k in 0..3 {
                let vi = f[k];
                if let Some(w) = weight(f, c, k) {
                    // The face's tensor in the vertex frame: basis rows are the frame's axes.
                    let b = fr.basis(k, pdir1[vi], pdir2[vi]);
                    let (a, bb, cc) = project_tensor(transpose(b), e, ff, g);
                    tensor[vi][0] += w * a;
                    tensor[vi][1] += w * bb;
                    tensor[vi][2] += w * cc;
                }
            }
        }
    });

    // Diagonalise: principal curvatures and directions, |k1| ≥ |k2|.
    let mut k1 = vec![0.0f32; n];
    let mut k2 = vec![0.0f32; n];
    for i in 0..n {
        let [a, b, c] = tensor[i];
        let half_diff = 0.5 * (a - c);
        let r = (half_diff * half_diff + b * b).sqrt();
        let mean = 0.5 * (a + c);
        let (l1, l2) = (mean + r, mean - r);
        // Eigenvector of l1 in the (pdir1, pdir2) frame.
        let angle = 0.5 * (2.0 * b).atan2(a - c);
        let (s, co) = angle.sin_cos();
        let d1 = pdir1[i] * co + pdir2[i] * s;
        let d2 = normal[i].cross(d1);
        if l1.abs() >= l2.abs() {
            (k1[i], k2[i], pdir1[i], pdir2[i]) = (l1, l2, d1, d2);
        } else {
            (k1[i], k2[i], pdir1[i], pdir2[i]) = (l2, l1, d2, -d1);
        }
        pdir2[i] = normal[i].cross(pdir1[i]);
    }

    // Derivative of curvature: fit C to the change of the curvature tensor along edges.
    let dcurv = scatter_faces(faces.len(), n, |run, dcurv: &mut [[f32; 4]]| {
        let runs = faces[run.clone()].iter().zip(&corners[run.clone()]);
        for ((f, c), fr) in runs.zip(&frames[run]) {
            let p = f.map(|i| pos[i]);
            let bases = [0, 1, 2].map(|k| fr.basis(k, pdir1[f[k]], pdir2[f[k]]));
            // Each vertex's tensor in the face frame.
            let fcurv: [[f32; 3]; 3] = [0, 1, 2].map(|k| {
                let (a, bb, cc) = project_tensor(bases[k], k1[f[k]], 0.0, k2[f[k]]);
                [a, bb, cc]
            });
            let mut m = [[0.0f64; 4]; 4];
            let mut rhs = [0.0f64; 4];
            for k in 0..3 {
                let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                let e = p[j] - p[i];
                let (u, v) = (e.dot(fr.t) as f64, e.dot(fr.b) as f64);
                let d = [0, 1, 2].map(|q| (fcurv[j][q] - fcurv[i][q]) as f64);
                // Δe = a u + b v; Δf = b u + c v; Δg = c u + d v.
                m[0][0] += u * u;
                m[0][1] += u * v;
                m[1][1] += 2.0 * u * u + v * v;
                m[1][2] += 2.0 * u * v;
                m[2][2] += u * u + 2.0 * v * v;
                m[2][3] += u * v;
                m[3][3] += v * v;
                rhs[0] += u * d[0];
                rhs[1] += v * d[0] + 2.0 * u * d[1];
                rhs[2] += 2.0 * v * d[1] + u * d[2];
                rhs[3] += v * d[2];
            }
            m[1][0] = m[0][1];
            m[2][1] = m[1][2];
            m[3][2] = m[2][3];
            let cf = solve(m, rhs).map(|x| x as f32);
            for k in 0..3 {
                if let Some(w) = weight(f, c, k) {
                    let proj = project_cubic(transpose(bases[k]), cf);
                    for q in 0..4 {
                        dcurv[f[k]][q] += w * proj[q];
                    }
                }
            }
        }
    });

    // rtsc's feature size, from the vertices rtsc draws (feature_size.rs): the file's, as
    // `sample` records them, or else these vertices in order.
    let at = |i: usize| {
        [
            k1[welded.id[i] as usize].abs(),
            k2[welded.id[i] as usize].abs(),
        ]
    };
    let samples: Vec<f32> = if sample.is_empty() {
        feature_size::draws(vertices.len()).flat_map(at).collect()
    } else {
        sample
            .iter()
            .flat_map(|&i| match i as usize {
                i if i < vertices.len() => at(i),
                _ => [0.0, 0.0], // a vertex no face uses: flat, as trimesh2 has it
            })
            .collect()
    };
    let bounds = crate::Bounds::of(pos.iter().map(|p| p.to_array()));
    let feature_size = feature_size::from_samples(samples, bounds.radius());

    let vertices = welded
        .id
        .par_iter()
        .map(|&g| {
            let g = g as usize;
            VertexCurvature {
                normal: normal[g],
                pdir1: pdir1[g],
                pdir2: pdir2[g],
                k1: k1[g],
                k2: k2[g],
                dcurv: dcurv[g],
            }
        })
        .collect();
    Curvature {
        vertices,
        feature_size,
    }
}
