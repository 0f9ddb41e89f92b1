//! Smooth vertex normals where the file has none.
//!
//! Each triangle adds its unit normal, weighted by its corner angle, to the welded position
//! of each corner (Thürmer & Wüthrich's angle weighting: the result does not depend on how
//! a flat region is triangulated). Every vertex then takes the normalised sum of its group,
//! so vertices split by UV seams get the same normal.

use glam::Vec3;

use crate::vertex::Vertex;
use crate::weld::weld_positions;

/// Angle-weighted face-normal sums per welded position, normalised.
pub fn smooth_normals(vertices: &[Vertex], indices: &[u32]) -> Vec<[f32; 3]> {
    let welded = weld_positions(vertices.iter().map(|v| v.position));
    let mut sums = vec![Vec3::ZERO; welded.count];
    for tri in indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| Vec3::from(vertices[tri[k] as usize].position));
        let face = (p[1] - p[0]).cross(p[2] - p[0]);
        if face.length_squared() <= f32::MIN_POSITIVE {
            continue; // degenerate triangle: no direction to contribute
        }
        let face = face.normalize();
        for k in 0..3 {
            let a = p[(k + 1) % 3] - p[k];
            let b = p[(k + 2) % 3] - p[k];
            let angle = a.angle_between(b);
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
}
