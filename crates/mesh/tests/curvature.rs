//! Curvature against analytic sphere, cylinder and torus meshes at increasing resolution:
//! the errors must fall as the edges shrink. The measured errors and rates are printed
//! (`cargo test -p mesh --test curvature -- --nocapture`).

use std::f32::consts::{PI, TAU};

use glam::Vec3;
use mesh::curvature::compute;
use mesh::shapes;
use mesh::{Material, Mesh, Vertex};

/// An open cylinder of radius `r` along Y, `nu` segments around, `nv` rows, height 2.
fn cylinder(r: f32, nu: usize, nv: usize) -> Mesh {
    let mut vertices = Vec::new();
    for j in 0..=nv {
        for i in 0..nu {
            let a = TAU * i as f32 / nu as f32;
            let y = -1.0 + 2.0 * j as f32 / nv as f32;
            vertices.push(Vertex {
                position: [r * a.sin(), y, r * a.cos()],
                normal: [a.sin(), 0.0, a.cos()],
                uvw: [0.0; 3],
            });
        }
    }
    let mut indices = Vec::new();
    for j in 0..nv {
        for i in 0..nu {
            let at = |i: usize, j: usize| (j * nu + i % nu) as u32;
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    Mesh::single(
        "cylinder",
        vertices,
        indices,
        Material::colored("c", [1.0; 3]),
    )
}

/// RMS of `f` over vertices accepted by `keep`.
fn rms(mesh: &Mesh, keep: impl Fn(Vec3) -> bool, f: impl Fn(usize, Vec3) -> f32) -> f32 {
    let mut sum = 0.0f64;
    let mut n = 0usize;
    for (i, v) in mesh.vertices.iter().enumerate() {
        let p = Vec3::from(v.position);
        if keep(p) {
            let e = f(i, p) as f64;
            sum += e * e;
            n += 1;
        }
    }
    (sum / n.max(1) as f64).sqrt() as f32
}

fn rates(name: &str, errors: &[(f32, f32)]) {
    for w in errors.windows(2) {
        let rate = (w[0].1 / w[1].1).ln() / (w[0].0 / w[1].0).ln();
        println!(
            "{name}: edge {:.4} -> {:.4}: error {:.5} -> {:.5} (order {rate:.2})",
            w[0].0, w[1].0, w[0].1, w[1].1
        );
    }
    // Errors at float rounding (below 1e-4) count as exact: on a sphere, Max's normal
    // weights are exact at every vertex and so is the fit, at any resolution.
    for w in errors.windows(2) {
        assert!(
            w[1].1 < w[0].1 || w[1].1 < 1e-4,
            "{name}: error did not fall: {errors:?}"
        );
    }
}

#[test]
fn sphere_curvatures_approach_one_over_r() {
    let r = 2.0f32;
    let mut errors = Vec::new();
    for tris in [2_000usize, 8_000, 32_000] {
        let m = shapes::uv_sphere(r, tris);
        let c = compute(&m.vertices, &m.indices);
        let edge = PI * r / ((tris as f32 / 4.0).sqrt());
        // Away from the poles, where the UV sphere's triangles degenerate.
        let keep = |p: Vec3| p.y.abs() < 0.9 * r;
        let e = rms(&m, keep, |i, _| {
            let v = &c.vertices[i];
            ((v.k1 - 1.0 / r).abs() + (v.k2 - 1.0 / r).abs()) * r
        });
        let ed = rms(&m, keep, |i, _| {
            c.vertices[i].dcurv.iter().map(|x| x.abs()).sum::<f32>() * r * r
        });
        println!(
            "sphere {tris}: relative k error {e:.5}, |C|·R² {ed:.5}, feature size {:.4}",
            c.feature_size
        );
        assert!(e < 0.05, "sphere k error {e}");
        assert!(e < 1e-3, "Max's weights make the sphere exact: {e}");
        assert!(ed < 0.2, "sphere C should be ~0: {ed}");
        errors.push((edge, e));
    }
    rates("sphere k", &errors);
}

#[test]
fn cylinder_curvatures_are_one_over_r_and_zero() {
    let r = 0.5f32;
    let mut errors = Vec::new();
    for n in [24usize, 48, 96] {
        let m = cylinder(r, n, n / 2);
        let c = compute(&m.vertices, &m.indices);
        let keep = |p: Vec3| p.y.abs() < 0.8;
        let e = rms(&m, keep, |i, p| {
            let v = &c.vertices[i];
            let around = Vec3::new(p.z, 0.0, -p.x).normalize();
            // k1 = 1/r along the circle, k2 = 0 along the axis.
            (v.k1 - 1.0 / r).abs() * r + v.k2.abs() * r + (1.0 - v.pdir1.dot(around).abs())
        });
        println!("cylinder {n}: error {e:.2e}");
        errors.push((TAU * r / n as f32, e));
    }
    // On a regular cylinder grid the welded normals are exactly radial, so the fit is exact:
    // the error is rounding at every resolution (about 1e-6), not a discretisation error.
    assert!(
        errors.iter().all(|(_, e)| *e < 1e-4),
        "cylinder errors {errors:?}"
    );
}

#[test]
fn torus_curvatures_and_derivative_match_the_closed_form() {
    // builtin torus: R = 1, r = 0.4 about +Y. k_u = cos v / (R + r cos v), k_v = 1/r;
    // C(e_u, e_u, e_v) = −R sin v / (r (R + r cos v)²).
    let (big, small) = (1.0f32, 0.4f32);
    let mut errors = Vec::new();
    let mut derr = Vec::new();
    for tris in [4_000usize, 16_000, 64_000] {
        let m = shapes::torus(big, small, tris);
        let c = compute(&m.vertices, &m.indices);
        let e = rms(
            &m,
            |_| true,
            |i, p| {
                let rho = (p.x * p.x + p.z * p.z).sqrt();
                let cosv = (rho - big) / small;
                let ku = cosv / (big + small * cosv);
                let kv = 1.0 / small;
                let v = &c.vertices[i];
                let (mut got, mut want) = ([v.k1, v.k2], [kv, ku]);
                got.sort_by(f32::total_cmp);
                want.sort_by(f32::total_cmp);
                ((got[0] - want[0]).abs() + (got[1] - want[1]).abs()) * small
            },
        );
        // C in the principal frame: with e1 along the tube (k_v, the larger) and e2 around
        // the axis, C(e2,e2,e1) = C112 in rtsc's ordering is the one non-zero term.
        let de = rms(
            &m,
            |_| true,
            |i, p| {
                let rho = (p.x * p.x + p.z * p.z).sqrt();
                let cosv = ((rho - big) / small).clamp(-1.0, 1.0);
                let sinv = p.y / small;
                let want = -big * sinv / (small * (big + small * cosv).powi(2));
                let v = &c.vertices[i];
                // Sign of the frame is arbitrary: compare magnitudes of C122 (e1 e2 e2).
                (v.dcurv[2].abs() - want.abs()).abs() * small * small
            },
        );
        let edge = TAU * big / (2.0 * (tris as f32 / 4.0).sqrt());
        println!(
            "torus {tris}: k error {e:.5}, C error {de:.5}, feature size {:.4}",
            c.feature_size
        );
        assert!(e < 0.06, "torus k error {e}");
        errors.push((edge, e));
        derr.push((edge, de));
    }
    rates("torus k", &errors);
    rates("torus C", &derr);
}

/// An irregular sphere (the UV sphere's vertices moved along the surface by up to a third
/// of an edge, so its triangles are of every shape, obtuse ones included): the curvature
/// stays 1/R. trimesh2's estimate, which rtsc uses, gives a median k2 of 0.80 on such a mesh
/// (measured with `scripts/compare-rtsc.sh`'s build); the normal weights and the clipped
/// Voronoi areas here keep it exact.
#[test]
fn an_irregular_sphere_keeps_its_curvature() {
    let r = 1.5f32;
    let mut m = shapes::uv_sphere(r, 8000);
    let mut state = 12345u32;
    let mut next = || {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (state >> 8) as f32 / (1u32 << 24) as f32 - 0.5
    };
    let edge = PI * r / (8000f32 / 4.0).sqrt();
    for v in &mut m.vertices {
        let p = Vec3::from(v.position);
        let moved = (p + Vec3::new(next(), next(), next()) * 0.66 * edge).normalize() * r;
        v.position = moved.to_array();
        v.normal = (moved / r).to_array();
    }
    // Split vertices (the seam) must move together: weld them again by taking the first.
    let welded = mesh::weld::weld_positions(
        shapes::uv_sphere(r, 8000)
            .vertices
            .iter()
            .map(|v| v.position),
    );
    let mut first = vec![usize::MAX; welded.count];
    for (i, &g) in welded.id.iter().enumerate() {
        if first[g as usize] == usize::MAX {
            first[g as usize] = i;
        }
    }
    for (i, &g) in welded.id.iter().enumerate() {
        m.vertices[i].position = m.vertices[first[g as usize]].position;
    }
    let c = compute(&m.vertices, &m.indices);
    // Away from the poles, where the jitter folds the UV sphere's thin triangles over.
    let mut k: Vec<f32> = c
        .vertices
        .iter()
        .zip(&m.vertices)
        .filter(|(_, p)| p.position[1].abs() < 0.8 * r)
        .flat_map(|(v, _)| [v.k1 * r, v.k2 * r])
        .collect();
    k.sort_by(f32::total_cmp);
    let at = |q: f32| k[((k.len() - 1) as f32 * q) as usize];
    println!(
        "irregular sphere: k·R percentiles 5 {:.4}, 50 {:.4}, 95 {:.4}",
        at(0.05),
        at(0.5),
        at(0.95)
    );
    assert!((at(0.5) - 1.0).abs() < 0.01 && at(0.05) > 0.95 && at(0.95) < 1.05);
}

/// The per-face sums run on every core; the faces are cut into a fixed number of runs, so
/// the result is the same bits on one thread as on several (a picture does not change with
/// the machine it is rendered on).
#[test]
fn curvature_does_not_depend_on_the_thread_count() {
    let m = shapes::blob(20_000);
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool")
            .install(|| compute(&m.vertices, &m.indices))
    };
    let one = on(1);
    for threads in [2, 3, 7] {
        let many = on(threads);
        assert_eq!(one.feature_size.to_bits(), many.feature_size.to_bits());
        let differ = one
            .vertices
            .iter()
            .zip(&many.vertices)
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(
            differ, 0,
            "{differ} vertices differ between 1 and {threads} threads"
        );
    }
}
