//! One scene drawn and judged against its reference, and the scenes of a run spread over
//! `--jobs` threads.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use anyhow::Result;
use toonvk::compare::{judge, LevelStats, Tolerance};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::{samples_flag, Headless};
use toonvk::{RgbaImage, Scene as DrawScene};

use super::{Scene, Status, Suite, Verdict};

/// One scene's outcome.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SceneResult {
    /// `SUITE.scene`.
    pub name: String,
    /// What it did.
    pub status: Status,
    /// Against the expected results.
    pub verdict: Verdict,
    /// Pixels that differ from the reference, in 8-bit levels.
    pub levels: Option<LevelStats>,
    /// The tolerance the scene was judged with.
    pub tolerance: Option<Tolerance>,
    /// FLIP mean of the pixels beyond the level tolerance.
    pub flip_mean: Option<f32>,
    /// FLIP 99th percentile, likewise.
    pub flip_p99: Option<f32>,
    /// The figures or the error, in a line.
    pub message: String,
    /// Milliseconds to draw and compare.
    pub millis: u64,
    /// The picture drawn (file in the output folder).
    pub actual: Option<String>,
    /// FLIP's heat map (file in the output folder), when it failed.
    pub heat_map: Option<String>,
    /// The reference used.
    pub reference: Option<String>,
}

/// Draws `scene` on `device`.
pub(crate) fn draw(gpu: &toonvk::Gpu, scene: &Scene) -> Result<RgbaImage> {
    let options = mesh::LoadOptions {
        crease_degrees: scene.style.shading.crease_angle,
        ..Default::default()
    };
    let mesh = mesh::Mesh::load_with(&scene.model, &options)?;
    let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &scene.style.texture)?;
    let samples = samples_flag(scene.samples)?;
    let mut headless = Headless::with_samples(&gpu.device, scene.size[0], scene.size[1], samples)?;
    Ok(headless.render(&DrawScene {
        mesh: &gpu_mesh,
        camera: scene.camera,
        style: &scene.style,
    })?)
}

/// Where a run looks things up.
pub(crate) struct Places {
    pub(crate) references: std::path::PathBuf,
    pub(crate) out: Option<std::path::PathBuf>,
}

/// Draws and compares one scene.
pub(crate) fn run_scene(
    gpu: &toonvk::Gpu,
    suite: &Suite,
    scene: &Scene,
    places: &Places,
) -> SceneResult {
    let start = Instant::now();
    let mut r = SceneResult {
        name: scene.full_name.clone(),
        status: Status::Pass,
        verdict: Verdict::Pass,
        levels: None,
        tolerance: Some(scene.tolerance),
        flip_mean: None,
        flip_p99: None,
        message: String::new(),
        millis: 0,
        actual: None,
        heat_map: None,
        reference: None,
    };
    let reference = places
        .references
        .join(&suite.name)
        .join(format!("{}.png", scene.name));
    r.reference = Some(reference.display().to_string());
    match draw(gpu, scene) {
        Err(e) => {
            r.status = Status::Crash;
            r.message = format!("{e:#}");
        }
        Ok(image) => {
            if let Some(out) = &places.out {
                let file = format!("{}.png", r.name);
                if image.save_png(&out.join(&file)).is_ok() {
                    r.actual = Some(file);
                }
            }
            match RgbaImage::load_png(&reference) {
                Err(_) if !reference.exists() => {
                    r.status = Status::Fail;
                    r.message = format!(
                        "no reference {} (write it with --bless, or compare with another driver's with --reference-driver)",
                        reference.display()
                    );
                }
                Err(e) => {
                    r.status = Status::Fail;
                    r.message = format!("{e}");
                }
                Ok(refimg) => match judge(&refimg, &image, scene.tolerance) {
                    Err(e) => {
                        r.status = Status::Fail;
                        r.message = e.to_string();
                    }
                    Ok(j) => {
                        r.levels = Some(j.levels);
                        r.flip_mean = Some(j.flip.mean);
                        r.flip_p99 = Some(j.flip.p99);
                        r.message = j.to_string();
                        if !j.pass() {
                            r.status = Status::Fail;
                            if let Some(out) = &places.out {
                                let file = format!("{}.diff.png", r.name);
                                if j.flip.heat_map.save_png(&out.join(&file)).is_ok() {
                                    r.heat_map = Some(file);
                                }
                            }
                        }
                    }
                },
            }
        }
    }
    r.millis = start.elapsed().as_millis() as u64;
    r
}

/// Runs `scenes` over `jobs` threads, results in suite order; `each` sees every result as
/// it comes.
pub(crate) fn run_all(
    gpu: &toonvk::Gpu,
    suite: &Suite,
    scenes: &[&Scene],
    places: &Places,
    jobs: usize,
    each: &(dyn Fn(&SceneResult) + Sync),
) -> Vec<SceneResult> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<SceneResult>>> = Mutex::new(vec![None; scenes.len()]);
    std::thread::scope(|s| {
        for _ in 0..jobs.max(1) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(scene) = scenes.get(i) else { break };
                let r = run_scene(gpu, suite, scene, places);
                each(&r);
                results.lock().unwrap()[i] = Some(r);
            });
        }
    });
    results
        .into_inner()
        .unwrap()
        .into_iter()
        .flatten()
        .collect()
}
