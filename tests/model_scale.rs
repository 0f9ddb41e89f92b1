//! Scale invariance: one sphere written as OBJ at 1, 1e11 and 1e-9 units draws the same
//! picture in the report style and with extracted lines. Normals, curvature, the feature
//! size and the camera work at any scale the loader accepts (±1e12); in f32 the cross
//! products of a model at 1e11 would overflow and those at 1e-9 underflow.

mod common;

use common::{flip, render_samples, with_gpu};
use toonvk::style::builtin;
use toonvk::Camera;
use vk_core::vk;

/// A UV sphere of `radius` as OBJ text (quads, no normals).
fn sphere_obj(radius: f64) -> String {
    let (rings, segments) = (32, 64);
    let mut s = String::new();
    for i in 0..=rings {
        let t = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let p = 2.0 * std::f64::consts::PI * j as f64 / segments as f64;
            s += &format!(
                "v {:e} {:e} {:e}\n",
                radius * t.sin() * p.cos(),
                radius * t.cos(),
                radius * t.sin() * p.sin()
            );
        }
    }
    for i in 0..rings {
        for j in 0..segments {
            let a = i * segments + j + 1;
            let b = i * segments + (j + 1) % segments + 1;
            s += &format!("f {a} {b} {} {}\n", b + segments, a + segments);
        }
    }
    s
}

#[test]
fn a_sphere_looks_the_same_at_every_scale() {
    let load = |radius: f64| {
        let path = common::temp_path(&format!("sphere-{radius:e}.obj"));
        std::fs::write(&path, sphere_obj(radius)).unwrap();
        mesh::Mesh::load(path.to_str().unwrap()).unwrap()
    };
    let meshes = [load(1.0), load(1e11), load(1e-9)];
    with_gpu(|gpu| {
        for style in ["report", "ink"] {
            let style = builtin(style).unwrap();
            let pictures: Vec<_> = meshes
                .iter()
                .map(|m| {
                    render_samples(
                        gpu,
                        m,
                        Camera::parse("20,10").unwrap(),
                        &style,
                        (128, 128),
                        vk::SampleCountFlags::TYPE_1,
                    )
                })
                .collect();
            for (k, scale) in [(1, "1e11"), (2, "1e-9")] {
                let (mean, _, _) = flip(&pictures[0], &pictures[k]);
                println!(
                    "{}: scale {scale} against 1: FLIP mean {mean:.5}",
                    style.name
                );
                assert!(
                    mean < 0.002,
                    "{} at scale {scale}: FLIP mean {mean}",
                    style.name
                );
            }
        }
    });
}
