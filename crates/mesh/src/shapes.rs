//! Generated models, selected as `builtin:NAME[:TRIANGLES]`.
//!
//! Every shape takes an approximate triangle count so benchmarks can scale it from 1k to
//! 1M triangles. All have texture coordinates (a (u, v) parameterisation of the surface).
//!
//! | name | what | why |
//! |---|---|---|
//! | `blob` (default) | a sphere with six smooth lobes | curved regions, concave valleys between the lobes (suggestive contours), UVs |
//! | `sphere` | unit sphere | analytic outline radius |
//! | `torus` | R = 1, r = 0.4, axis +Y | analytic contours, genus 1 |
//! | `bump` | Gaussian bump on a square plate, σ = 0.5, axis +Z | a suggestive contour on the circle ρ = σ seen along the axis |
//! | `cube` | unit cube, 24 vertices | hard edges |

use std::f32::consts::{PI, TAU};

use glam::Vec3;

use crate::error::MeshError;
use crate::material::Material;
use crate::normals::smooth_normals;
use crate::vertex::Vertex;
use crate::Mesh;

/// The shapes `builtin:` knows, with their default triangle counts.
pub const BUILTINS: &[(&str, usize)] = &[
    ("blob", 40_000),
    ("sphere", 20_000),
    ("torus", 20_000),
    ("bump", 20_000),
    ("cube", 12),
];

/// Largest triangle count a builtin accepts.
pub const MAX_TRIANGLES: usize = 4_000_000;

/// Parses `NAME[:TRIANGLES]` (the part after `builtin:`) and generates the shape.
pub fn builtin(spec: &str) -> Result<Mesh, MeshError> {
    let (name, count) = match spec.split_once(':') {
        Some((n, c)) => {
            let count: usize = c.trim().parse().map_err(|_| {
                MeshError::Builtin(format!(
                    "builtin:{spec}: triangle count '{c}' is not a whole number"
                ))
            })?;
            (n, Some(count))
        }
        None => (spec, None),
    };
    let Some(&(_, default)) = BUILTINS.iter().find(|(n, _)| *n == name) else {
        let names: Vec<_> = BUILTINS.iter().map(|(n, _)| *n).collect();
        return Err(MeshError::Builtin(format!(
            "unknown builtin model '{name}'; known: {}",
            names.join(", ")
        )));
    };
    let tris = count.unwrap_or(default);
    if !(12..=MAX_TRIANGLES).contains(&tris) {
        return Err(MeshError::Builtin(format!(
            "builtin:{name}: triangle count {tris} is outside 12..={MAX_TRIANGLES}"
        )));
    }
    let mut mesh = match name {
        "blob" => blob(tris),
        "sphere" => uv_sphere(1.0, tris),
        "torus" => torus(1.0, 0.4, tris),
        "bump" => gaussian_bump(0.5, 0.5, 2.0, tris),
        "cube" => cube(1.0),
        _ => unreachable!("names checked above"),
    };
    mesh.name = format!("builtin:{spec}");
    Ok(mesh)
}

/// A (u, v) grid of `nu × nv` quads over a surface `f(i, j) -> position`, two triangles per
/// quad. Grid points that are the same surface point (seams, poles) must be given the same
/// position bit for bit by `f`, so that welding joins them. `flip` reverses the winding
/// (for parameterisations whose v runs downward as seen from outside).
fn grid(
    nu: usize,
    nv: usize,
    flip: bool,
    f: impl Fn(usize, usize) -> Vec3,
) -> (Vec<Vertex>, Vec<u32>) {
    let mut vertices = Vec::with_capacity((nu + 1) * (nv + 1));
    for j in 0..=nv {
        for i in 0..=nu {
            vertices.push(Vertex {
                position: f(i, j).into(),
                normal: [0.0; 3],
                uvw: [i as f32 / nu as f32, j as f32 / nv as f32, 0.0],
            });
        }
    }
    let mut indices = Vec::with_capacity(nu * nv * 6);
    let at = |i: usize, j: usize| (j * (nu + 1) + i) as u32;
    for j in 0..nv {
        for i in 0..nu {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if flip {
                indices.extend_from_slice(&[a, d, c, a, c, b]);
            } else {
                indices.extend_from_slice(&[a, b, c, a, c, d]);
            }
        }
    }
    // Drop triangles that collapse at poles (two equal corners).
    let mut kept = Vec::with_capacity(indices.len());
    for t in indices.chunks_exact(3) {
        let p = |k: usize| vertices[t[k] as usize].position;
        if p(0) != p(1) && p(1) != p(2) && p(0) != p(2) {
            kept.extend_from_slice(t);
        }
    }
    (vertices, kept)
}

/// Sets every normal to the smooth, welded normal of the mesh.
fn with_smooth_normals(mut vertices: Vec<Vertex>, indices: &[u32]) -> Vec<Vertex> {
    let normals = smooth_normals(&vertices, indices);
    for (v, n) in vertices.iter_mut().zip(normals) {
        v.normal = n;
    }
    vertices
}

/// Direction on the unit sphere for grid column `i` of `nu` and row `j` of `nv` (row 0 is
/// the +Y pole). Seam columns and poles are exact so they weld.
fn sphere_dir(i: usize, j: usize, nu: usize, nv: usize) -> Vec3 {
    if j == 0 {
        return Vec3::Y;
    }
    if j == nv {
        return Vec3::NEG_Y;
    }
    let phi = TAU * (i % nu) as f32 / nu as f32;
    let theta = PI * j as f32 / nv as f32;
    Vec3::new(
        theta.sin() * phi.sin(),
        theta.cos(),
        theta.sin() * phi.cos(),
    )
}

/// A UV sphere of `radius` about the origin with about `tris` triangles and analytic normals.
pub fn uv_sphere(radius: f32, tris: usize) -> Mesh {
    // 2·nu·(nv − 1) triangles with nu = 2·nv.
    let nv = ((tris as f32 / 4.0).sqrt().round() as usize).max(3);
    let nu = 2 * nv;
    let (mut vertices, indices) = grid(nu, nv, true, |i, j| sphere_dir(i, j, nu, nv) * radius);
    for v in &mut vertices {
        v.normal = Vec3::from(v.position).normalize().into();
    }
    Mesh::single(
        "sphere",
        vertices,
        indices,
        Material::colored("sphere", [0.85, 0.85, 0.85]),
    )
}

/// A torus about the +Y axis, major radius `major`, tube radius `minor`, analytic normals.
pub fn torus(major: f32, minor: f32, tris: usize) -> Mesh {
    // 2·nu·nv triangles with nu = 2·nv (around the axis, around the tube).
    let nv = ((tris as f32 / 4.0).sqrt().round() as usize).max(3);
    let nu = 2 * nv;
    let point = |i: usize, j: usize| {
        let u = TAU * (i % nu) as f32 / nu as f32;
        let v = TAU * (j % nv) as f32 / nv as f32;
        let ring = Vec3::new(u.sin(), 0.0, u.cos());
        (
            ring * (major + minor * v.cos()) + Vec3::Y * (minor * v.sin()),
            ring,
            v,
        )
    };
    let (mut vertices, indices) = grid(nu, nv, false, |i, j| point(i, j).0);
    for (k, v) in vertices.iter_mut().enumerate() {
        let (i, j) = (k % (nu + 1), k / (nu + 1));
        let (_, ring, a) = point(i, j);
        v.normal = (ring * a.cos() + Vec3::Y * a.sin()).normalize().into();
    }
    Mesh::single(
        "torus",
        vertices,
        indices,
        Material::colored("torus", [0.9, 0.75, 0.35]),
    )
}

/// A square plate `[-half, half]²` in the XY plane with a Gaussian bump of `height` and
/// width `sigma` at its centre: z = height·exp(−ρ²/(2σ²)). Seen along +Z, its suggestive
/// contour is the circle ρ = σ, where the radial curvature changes sign.
pub fn gaussian_bump(sigma: f32, height: f32, half: f32, tris: usize) -> Mesh {
    let n = ((tris as f32 / 2.0).sqrt().round() as usize).max(2);
    let z = |x: f32, y: f32| height * (-(x * x + y * y) / (2.0 * sigma * sigma)).exp();
    let coord = |i: usize| -half + 2.0 * half * i as f32 / n as f32;
    let (mut vertices, indices) = grid(n, n, false, |i, j| {
        let (x, y) = (coord(i), coord(j));
        Vec3::new(x, y, z(x, y))
    });
    for v in &mut vertices {
        let [x, y, h] = v.position;
        // ∇z = −z·(x, y)/σ²; the normal is (−∂z/∂x, −∂z/∂y, 1) normalised.
        let s = h / (sigma * sigma);
        v.normal = Vec3::new(x * s, y * s, 1.0).normalize().into();
    }
    Mesh::single(
        "bump",
        vertices,
        indices,
        Material::colored("bump", [0.6, 0.8, 0.9]),
    )
}

/// The default model: a sphere with six smooth lobes. The valleys between lobes are
/// concave (suggestive contours appear there), the lobes are smooth convex regions, and it
/// carries spherical texture coordinates.
pub fn blob(tris: usize) -> Mesh {
    let nv = ((tris as f32 / 4.0).sqrt().round() as usize).max(3);
    let nu = 2 * nv;
    let lobes = [
        (Vec3::new(0.0, 1.0, 0.1), 0.55),
        (Vec3::new(0.95, -0.3, 0.35), 0.5),
        (Vec3::new(-0.9, -0.25, 0.45), 0.5),
        (Vec3::new(0.15, -0.95, -0.35), 0.4),
        (Vec3::new(-0.35, 0.25, -1.0), 0.45),
        (Vec3::new(0.35, 0.3, 0.9), 0.35),
    ];
    let lobes: Vec<(Vec3, f32)> = lobes.iter().map(|&(d, a)| (d.normalize(), a)).collect();
    let (vertices, indices) = grid(nu, nv, true, |i, j| {
        let d = sphere_dir(i, j, nu, nv);
        let r = 0.7
            + lobes
                .iter()
                .map(|&(c, a)| a * (-(1.0 - d.dot(c)) * 5.0).exp())
                .sum::<f32>();
        d * r
    });
    let vertices = with_smooth_normals(vertices, &indices);
    Mesh::single(
        "blob",
        vertices,
        indices,
        Material::colored("blob", [0.9, 0.28, 0.08]),
    )
}

/// An axis-aligned cube of edge `size` about the origin: 6 faces × 4 vertices, flat normals.
pub fn cube(size: f32) -> Mesh {
    let h = size / 2.0;
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            let u =
                Vec3::from_array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]][axis]) * sign;
            let v = n.cross(u);
            let base = vertices.len() as u32;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                vertices.push(Vertex {
                    position: ((n + u * a + v * b) * h).into(),
                    normal: n.into(),
                    uvw: [(a + 1.0) / 2.0, (b + 1.0) / 2.0, 0.0],
                });
            }
            indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    Mesh::single(
        "cube",
        vertices,
        indices,
        Material::colored("cube", [0.8, 0.8, 0.8]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_counts_scale() {
        for name in ["blob", "sphere", "torus", "bump"] {
            for tris in [1_000usize, 100_000] {
                let m = builtin(&format!("{name}:{tris}")).unwrap();
                let n = m.triangle_count() as f64;
                assert!(
                    (n / tris as f64 - 1.0).abs() < 0.1,
                    "{name}:{tris} has {n} triangles"
                );
            }
        }
    }

    #[test]
    fn closed_shapes_are_consistently_wound_outward() {
        for name in ["blob", "sphere", "torus", "cube"] {
            let m = builtin(name).unwrap();
            for t in m.indices.chunks_exact(3) {
                let p = |k: usize| Vec3::from(m.vertices[t[k] as usize].position);
                let face = (p(1) - p(0)).cross(p(2) - p(0));
                let n = Vec3::from(m.vertices[t[0] as usize].normal);
                assert!(face.dot(n) > 0.0, "{name}: triangle {t:?} faces inward");
            }
        }
    }

    #[test]
    fn bad_specs_are_errors() {
        assert!(builtin("teapot")
            .unwrap_err()
            .to_string()
            .contains("known: blob"));
        assert!(builtin("sphere:lots").is_err());
        assert!(builtin("sphere:3").is_err());
    }
}
