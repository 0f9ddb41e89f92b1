//! Reference images compared with NVIDIA FLIP. Thresholds: mean FLIP error ≤ 0.01 and
//! 99th percentile ≤ 0.25 (a few edge pixels may move between llvmpipe versions; a
//! changed band, outline or colour moves the mean well past 0.01).
//!
//! Regenerate on purpose with `TOONVK_BLESS=1 cargo test --test reference_images`.

mod common;

use common::{compare_with_reference, render, shared_model, with_gpu, Tolerance};
use toonvk::{Camera, Light, Style};

const TOL: Tolerance = Tolerance {
    mean: 0.01,
    p99: 0.25,
};
const SIZE: (u32, u32) = (640, 360);

#[test]
fn default_model() {
    let mesh = mesh::Mesh::load(mesh::DEFAULT_MODEL).unwrap();
    let img = with_gpu(|gpu| {
        render(
            gpu,
            &mesh,
            Camera::default(),
            Light::default(),
            Style::report(),
            SIZE,
        )
    });
    compare_with_reference("default_model", &img, TOL);
}

#[test]
fn spot() {
    let Some(mesh) = shared_model("spot/spot.obj") else {
        return;
    };
    // Spot faces −Z: look at her from the front left.
    let camera = Camera::parse("210,10").unwrap();
    let img = with_gpu(|gpu| render(gpu, &mesh, camera, Light::default(), Style::report(), SIZE));
    compare_with_reference("spot", &img, TOL);
}

#[test]
fn cornell_box() {
    let Some(mesh) = shared_model("cornell_box/CornellBox-Original.obj") else {
        return;
    };
    let camera = Camera::parse("0,0").unwrap();
    let img = with_gpu(|gpu| {
        render(
            gpu,
            &mesh,
            camera,
            Light::parse("dir:0,0,-1").unwrap(),
            Style::report(),
            SIZE,
        )
    });
    compare_with_reference("cornell_box", &img, TOL);
}
