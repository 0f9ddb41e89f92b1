//! The crease angle on real models: hard-surface models get hard edges, smooth ones stay
//! as they were. The Cornell box (no normals, no smoothing groups) changes a lot between
//! the default 60° and 180° (smooth everywhere); the Stanford bunny (a scan, no normals)
//! and spot (normals in the file) do not change.

mod common;

use common::{flip, models_dir, render_samples, with_gpu};
use mesh::LoadOptions;
use toonvk::{Camera, Style};
use vk_core::vk;

fn picture(gpu: &toonvk::Gpu, rel: &str, crease: f32) -> toonvk::RgbaImage {
    let path = models_dir().unwrap().join(rel);
    let options = LoadOptions {
        crease_degrees: crease,
        ..Default::default()
    };
    let mesh = mesh::Mesh::load_with(path.to_str().unwrap(), &options).unwrap();
    render_samples(
        gpu,
        &mesh,
        Camera::default(),
        &Style::report(),
        (320, 240),
        vk::SampleCountFlags::TYPE_1,
    )
}

#[test]
fn hard_surfaces_get_edges_and_smooth_models_do_not_change() {
    if models_dir().is_none() {
        return;
    }
    with_gpu(|gpu| {
        for (rel, low, high) in [
            ("cornell_box/CornellBox-Original.obj", 0.02, 1.0),
            ("bunny/stanford-bunny.obj", 0.0, 0.001),
            ("spot/spot.obj", 0.0, 0.0001),
        ] {
            let (mean, _, _) = flip(&picture(gpu, rel, 180.0), &picture(gpu, rel, 60.0));
            println!("{rel}: crease 60° against 180°: FLIP mean {mean:.5}");
            assert!(
                (low..=high).contains(&mean),
                "{rel}: FLIP mean {mean}, expected {low} to {high}"
            );
        }
    });
}
