//! Smooth vertex normals where the file has none.
//!
//! Each triangle adds its unit normal, weighted by its corner angle, to the welded position
//! of each corner (Thürmer & Wüthrich's angle weighting: the result does not depend on how
//! a flat region is triangulated). Every vertex then takes the normalised sum of its group,
//! so vertices split by UV seams get the same normal.

use glam::Vec3;
use rayon::prelude::*;

use crate::hash::FastMap;
use crate::vertex::Vertex;
use crate::weld::{weld_positions, Rings};

/// Angle-weighted face-normal sums per welded position, normalised.
pub fn smooth_normals(vertices: &[Vertex], indices: &[u32]) -> Vec<[f32; 3]> {
    let welded = weld_positions(vertices.iter().map(|v| v.position));
    let mut sums = vec![Vec3::ZERO; welded.count];
    for tri in indices.chunks_exact(3) {
        // f64, as in `corner_normals`: no overflow or underflow at any model scale.
        let p =
            [0, 1, 2].map(|k| glam::DVec3::from(Vec3::from(vertices[tri[k] as usize].position)));
        let face = (p[1] - p[0]).cross(p[2] - p[0]);
        if face.length_squared() == 0.0 || !face.is_finite() {
            continue; // degenerate triangle: no direction to contribute
        }
        let face = face.normalize().as_vec3();
        for k in 0..3 {
            let a = p[(k + 1) % 3] - p[k];
            let b = p[(k + 2) % 3] - p[k];
            let angle = a.angle_between(b) as f32;
            if angle.is_finite() {
                sums[welded.id[tri[k] as usize] as usize] += face * angle;
            }
        }
    }
    welded
        .id
        .iter()
        .map(|&g| {
            let n = sums[g as usize];
            if n.length_squared() > 0.0 {
                n.normalize().into()
            } else {
                [0.0, 0.0, 1.0]
            }
        })
        .collect()
}

/// Replaces the normals of the vertices where `missing[i]` is true.
pub fn fill_missing_normals(vertices: &mut [Vertex], indices: &[u32], missing: &[bool]) {
    if !missing.iter().any(|&m| m) {
        return;
    }
    let normals = smooth_normals(vertices, indices);
    for (i, v) in vertices.iter_mut().enumerate() {
        if missing[i] {
            v.normal = normals[i];
        }
    }
}

/// How computed normals are shared between the faces around a position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Smoothing {
    /// By the OBJ smoothing group of each face: smooth within a group, split between
    /// groups (the per-face group keys come with the faces).
    Groups,
    /// By angle: a face's corner averages the faces around its position whose normals are
    /// within this many degrees of its own; sharper edges stay hard (180: smooth everywhere).
    Crease(f32),
}

/// Most faces around one position that the crease test compares pairwise.
pub const MAX_RING: usize = 256;

/// Fills in the normals of the vertices where `missing[i]` is true, per face corner, and
/// splits a vertex where its corners get different normals. `face_group[f]` is the
/// smoothing key of face `f` (used with [`Smoothing::Groups`]). Returns the vertices and
/// indices (unchanged where nothing is missing).
pub fn corner_normals(
    mut vertices: Vec<Vertex>,
    mut indices: Vec<u32>,
    missing: &[bool],
    face_group: &[u64],
    smoothing: Smoothing,
) -> (Vec<Vertex>, Vec<u32>) {
    if !missing.iter().any(|&m| m) {
        return (vertices, indices);
    }
    let welded = weld_positions(vertices.iter().map(|v| v.position));
    let faces = indices.len() / 3;
    let corner_pos: Vec<u32> = indices.iter().map(|&i| welded.id[i as usize]).collect();
    // Unit face normals and corner angles (zero for degenerate faces).
    let mut face_n = vec![Vec3::ZERO; faces];
    let mut angle = vec![0.0f32; 3 * faces];
    // In f64: a face of a model at 1e11 has a cross product whose squared length overflows
    // f32, one at 1e-9 one that underflows. Each face on its own: on every core.
    face_n
        .par_iter_mut()
        .zip(angle.par_chunks_mut(3))
        .enumerate()
        .for_each(|(f, (face_n, angle))| {
            let p = [0, 1, 2].map(|k| {
                glam::DVec3::from(Vec3::from(vertices[indices[3 * f + k] as usize].position))
            });
            let n = (p[1] - p[0]).cross(p[2] - p[0]);
            if n.length_squared() == 0.0 || !n.is_finite() {
                return;
            }
            *face_n = n.normalize().as_vec3();
            for k in 0..3 {
                let a = (p[(k + 1) % 3] - p[k]).angle_between(p[(k + 2) % 3] - p[k]);
                angle[k] = if a.is_finite() { a as f32 } else { 0.0 };
            }
        });
    let rings = Rings::new(&corner_pos, welded.count);
    let cos_limit = match smoothing {
        Smoothing::Crease(deg) if deg < 180.0 => deg.max(0.0).to_radians().cos() - 1e-6,
        _ => -2.0,
    };
    // Position by position: the faces around it are gathered once into `local`, then each
    // corner there sums the ones it shares a surface with. Around a position with very many
    // faces (a fan's centre, or a hostile file with 100,000 faces on one vertex) that would
    // be quadratic: there corners take the sum of their group, or of all faces. The
    // positions are cut into blocks that run on every core, each writing the normals of its
    // own rings' corners (`ring_normal`, in ring order).
    const BLOCK: usize = 2048;
    let mut ring_normal = vec![[0.0f32; 3]; rings.corners.len()];
    let mut blocks = Vec::new();
    let mut rest = ring_normal.as_mut_slice();
    for w0 in (0..welded.count).step_by(BLOCK) {
        let w1 = (w0 + BLOCK).min(welded.count);
        let len = (rings.start[w1] - rings.start[w0]) as usize;
        let (block, tail) = rest.split_at_mut(len);
        blocks.push((w0..w1, block));
        rest = tail;
    }
    blocks.into_par_iter().for_each(|(positions, out)| {
        let mut local: Vec<(Vec3, f32, u64)> = Vec::new();
        let mut group_sums: FastMap<u64, Vec3> = FastMap::default();
        let first = rings.start[positions.start] as usize;
        for w in positions {
            let ring = rings.at(w);
            if !ring.iter().any(|&o| missing[indices[o as usize] as usize]) {
                continue;
            }
            local.clear();
            local.extend(ring.iter().map(|&o| {
                let f = o as usize / 3;
                (face_n[f], angle[o as usize], face_group[f])
            }));
            let total: Vec3 = local.iter().map(|(n, a, _)| *n * *a).sum();
            let hub = ring.len() > MAX_RING;
            if hub && smoothing == Smoothing::Groups {
                group_sums.clear();
                for (n, a, g) in &local {
                    *group_sums.entry(*g).or_insert(Vec3::ZERO) += *n * *a;
                }
            }
            let row = rings.start[w] as usize - first;
            for (k, &o) in ring.iter().enumerate() {
                if !missing[indices[o as usize] as usize] {
                    continue;
                }
                let (nf, _, gf) = local[k];
                let mut sum = match (hub, smoothing) {
                    (true, Smoothing::Groups) => group_sums[&gf],
                    (true, Smoothing::Crease(_)) => total,
                    (false, Smoothing::Groups) => local
                        .iter()
                        .filter(|(_, _, g)| *g == gf)
                        .map(|(n, a, _)| *n * *a)
                        .sum(),
                    (false, Smoothing::Crease(_)) => local
                        .iter()
                        .filter(|(n, _, _)| n.dot(nf) >= cos_limit)
                        .map(|(n, a, _)| *n * *a)
                        .sum(),
                };
                if sum.length_squared() == 0.0 {
                    // A degenerate face: take its neighbours' direction.
                    sum = total;
                }
                out[row + k] = sum.normalize_or(Vec3::Z).into();
            }
        }
    });
    // In order: a vertex takes its first corner's normal, and is split where another of
    // its corners has a different one.
    let mut assigned = vec![false; vertices.len()];
    let mut splits: FastMap<(u32, [u32; 3]), u32> = FastMap::default();
    for (&o, &n) in rings.corners.iter().zip(&ring_normal) {
        let c = o as usize;
        let i = indices[c] as usize;
        if !missing[i] {
            continue;
        }
        if !assigned[i] {
            assigned[i] = true;
            vertices[i].normal = n;
        } else if vertices[i].normal != n {
            let key = (i as u32, n.map(f32::to_bits));
            let next = vertices.len() as u32;
            let j = *splits.entry(key).or_insert_with(|| {
                let mut v = vertices[i];
                v.normal = n;
                vertices.push(v);
                next
            });
            indices[c] = j;
        }
    }
    (vertices, indices)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    /// A cube with 24 vertices (split per face, as an OBJ with per-face normals is): the
    /// smooth normal at each corner points along the corner's diagonal.
    #[test]
    fn cube_corners_get_diagonal_normals() {
        let mesh = shapes::cube(1.0);
        let normals = smooth_normals(&mesh.vertices, &mesh.indices);
        for (v, n) in mesh.vertices.iter().zip(&normals) {
            let expected = Vec3::from(v.position).normalize();
            assert!(
                Vec3::from(*n).dot(expected) > 0.9999,
                "corner {:?}: normal {n:?}",
                v.position
            );
        }
    }

    /// A UV sphere: computed normals match the analytic ones, also on the seam and poles.
    #[test]
    fn sphere_normals_match_radial_direction() {
        let mesh = shapes::uv_sphere(2.0, 5000);
        let normals = smooth_normals(&mesh.vertices, &mesh.indices);
        let worst = mesh
            .vertices
            .iter()
            .zip(&normals)
            .map(|(v, n)| Vec3::from(*n).angle_between(Vec3::from(v.position).normalize()))
            .fold(0.0f32, f32::max);
        assert!(
            worst.to_degrees() < 0.5,
            "worst normal error {} degrees",
            worst.to_degrees()
        );
    }

    /// A cube with shared corners (8 vertices, no normals): at a 60° crease every face is
    /// flat (24 vertices, normals along the axes); at 180° the corners are smooth.
    #[test]
    fn crease_angle_splits_a_cube_into_flat_faces() {
        let shared = shapes::cube(1.0);
        let welded = weld_positions(shared.vertices.iter().map(|v| v.position));
        let mut vertices = vec![Vertex::default(); welded.count];
        for (k, v) in shared.vertices.iter().enumerate() {
            vertices[welded.id[k] as usize].position = v.position;
        }
        let indices: Vec<u32> = shared
            .indices
            .iter()
            .map(|&i| welded.id[i as usize])
            .collect();
        let missing = vec![true; vertices.len()];
        let groups = vec![0; indices.len() / 3];
        let (v, i) = corner_normals(
            vertices.clone(),
            indices.clone(),
            &missing,
            &groups,
            Smoothing::Crease(60.0),
        );
        assert_eq!(v.len(), 24);
        for t in i.chunks_exact(3) {
            let p: Vec<Vec3> = t
                .iter()
                .map(|&k| Vec3::from(v[k as usize].position))
                .collect();
            let face = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
            for &k in t {
                assert!(Vec3::from(v[k as usize].normal).dot(face) > 0.9999);
            }
        }
        let (v, _) = corner_normals(
            vertices,
            indices,
            &missing,
            &groups,
            Smoothing::Crease(180.0),
        );
        assert_eq!(v.len(), 8);
        for x in &v {
            assert!(Vec3::from(x.normal).dot(Vec3::from(x.position).normalize()) > 0.9999);
        }
    }
}
