//! `toonvk conformance`: a suite of scenes drawn on one device and compared with that
//! driver's references (FLIP), judged against the driver's expected results, reported as
//! JUnit XML, JSON and a self-contained HTML page; or, for deqp-runner's `gtest-runner`, the
//! same scenes listed and run in googletest's protocol.

pub mod args;
mod baseline;
mod compare;
pub mod host;
mod modes;
mod report;
pub mod spread;
pub mod suite;
mod traces;

use std::io::{IsTerminal, Write as _};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use anyhow::{Context, Result};
use toonvk::compare::{judge, LevelStats, Tolerance};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::{samples_flag, Headless};
use toonvk::{RgbaImage, Scene as DrawScene};
use vk_core::validation::ValidationMessage;
use vk_core::vk;

pub use baseline::{Baseline, Status, Verdict};
pub use suite::{Scene, Suite};

use crate::usage::usage;
pub use args::ConformanceArgs;

/// The name a driver's references and baselines go under: `lavapipe`, `nvidia`, `radv`…
pub fn driver_key(id: vk::DriverId, name: &str) -> String {
    match id {
        vk::DriverId::MESA_LLVMPIPE => "lavapipe".into(),
        vk::DriverId::NVIDIA_PROPRIETARY => "nvidia".into(),
        vk::DriverId::MESA_RADV => "radv".into(),
        vk::DriverId::INTEL_OPEN_SOURCE_MESA => "anv".into(),
        vk::DriverId::AMD_PROPRIETARY => "amd".into(),
        _ => name
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() {
                    c.to_ascii_lowercase()
                } else {
                    '_'
                }
            })
            .collect(),
    }
}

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
pub(super) fn draw(gpu: &toonvk::Gpu, scene: &Scene) -> Result<RgbaImage> {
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
pub(super) struct Places {
    pub(super) references: PathBuf,
    pub(super) out: Option<PathBuf>,
}

/// Draws and compares one scene.
pub(super) fn run_scene(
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
fn run_all(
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

/// `toonvk conformance`.
pub fn run(args: &ConformanceArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    if let Some(args::ConformanceCommand::Compare {
        a,
        b,
        out,
        threshold,
    }) = &args.command
    {
        return match compare::compare(a, b, out, *threshold)? {
            0 => Ok(Vec::new()),
            _ => Err(crate::usage::Exit(1).into()),
        };
    }
    if let Some(args::ConformanceCommand::Spread {
        runs,
        out,
        check,
        suite,
        spread,
    }) = &args.command
    {
        return match check {
            true => spread::check(suite.as_deref(), spread.as_deref()).map(|_| Vec::new()),
            false => spread::run(runs, out.as_deref()).map(|_| Vec::new()),
        };
    }
    let mut suite =
        Suite::load(args.suite.as_deref()).map_err(|e| crate::usage::Usage(format!("{e:#}")))?;
    suite
        .set_all(&args.set)
        .map_err(|e| crate::usage::Usage(format!("{e:#}")))?;
    if args.gtest_list_tests {
        // googletest's layout: `Group.` then `  test`, nothing else on standard output.
        println!("{}.", suite.name);
        for s in &suite.scenes {
            println!("  {}", s.name);
        }
        println!("probes.");
        for n in toonvk::probes::NAMES {
            println!("  {n}");
        }
        return Ok(Vec::new());
    }
    let probe_names: Vec<String> = toonvk::probes::NAMES
        .iter()
        .map(|n| format!("probes.{n}"))
        .collect();
    let (selected, probes): (Vec<&Scene>, Vec<String>) = match &args.gtest_filter {
        Some(f) => {
            let names: Vec<&str> = f.split(':').filter(|n| !n.is_empty()).collect();
            for n in &names {
                if !suite.scenes.iter().any(|s| &s.full_name == n)
                    && !probe_names.iter().any(|p| p == n)
                {
                    return usage(format!(
                        "--gtest_filter: no test {n} in suite {}",
                        suite.name
                    ));
                }
            }
            (
                suite
                    .scenes
                    .iter()
                    .filter(|s| names.contains(&s.full_name.as_str()))
                    .collect(),
                probe_names
                    .iter()
                    .filter(|p| names.contains(&p.as_str()))
                    .cloned()
                    .collect(),
            )
        }
        None => (suite.scenes.iter().collect(), probe_names.clone()),
    };

    let gpu = crate::render_cmd::gpu(args.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    let info = gpu.device.info().clone();
    let driver = driver_key(info.driver_id, &info.driver);
    let reference_driver = args
        .reference_driver
        .clone()
        .unwrap_or_else(|| driver.clone());
    let root = suite::dir();
    let references = args
        .references
        .clone()
        .unwrap_or_else(|| root.join("references"))
        .join(&reference_driver);
    let code = if let Some(dir) = &args.traces {
        traces::write(&suite, dir, &references, args.device.as_deref(), &driver)?
    } else if args.gtest_filter.is_some() {
        modes::gtest(&gpu, &suite, &selected, &references) | modes::gtest_probes(&gpu, &probes)?
    } else if args.bless {
        modes::bless(&gpu, &suite, &selected, &references, &info)?
    } else {
        let base = |ext: &str, given: &Option<PathBuf>| {
            given
                .clone()
                .unwrap_or_else(|| root.join(format!("{reference_driver}-{ext}.txt")))
        };
        let baseline = Baseline::load(
            &base("fails", &args.baseline),
            &base("flakes", &args.flakes),
            &base("skips", &args.skips),
        )?;
        std::fs::create_dir_all(&args.out)
            .with_context(|| format!("--out {}", args.out.display()))?;
        let places = Places {
            references: references.clone(),
            out: Some(args.out.clone()),
        };
        let (run, skipped): (Vec<&Scene>, Vec<&Scene>) = selected
            .iter()
            .partition(|s| !baseline.skipped(&s.full_name));
        let done = AtomicUsize::new(0);
        let total = run.len();
        // A progress bar on a terminal, a line per scene otherwise (CI logs).
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = indicatif::ProgressBar::new(total as u64);
            b.set_style(
                indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}")
                    .expect("a valid template"),
            );
            b
        });
        let progress = |r: &SceneResult| {
            let k = done.fetch_add(1, Ordering::Relaxed) + 1;
            match &bar {
                Some(b) => {
                    b.set_message(format!("{} {:?}", r.name, r.status));
                    b.inc(1);
                }
                None => {
                    let _ = writeln!(
                        std::io::stderr().lock(),
                        "[{k}/{total}] {} {:?}",
                        r.name,
                        r.status
                    );
                }
            }
        };
        let mut results = run_all(&gpu, &suite, &run, &places, args.jobs as usize, &progress);
        if let Some(b) = &bar {
            b.finish_and_clear();
        }
        results.extend(modes::probe_results(&gpu, &probes)?);
        for s in skipped {
            results.push(SceneResult {
                name: s.full_name.clone(),
                status: Status::Skip,
                verdict: Verdict::Skip,
                levels: None,
                tolerance: None,
                flip_mean: None,
                flip_p99: None,
                message: "skipped by the skips file".into(),
                millis: 0,
                actual: None,
                heat_map: None,
                reference: None,
            });
        }
        for r in &mut results {
            r.verdict = baseline.judge(&r.name, r.status);
        }
        let header = report::Header {
            suite: suite.name.clone(),
            device: info.name.clone(),
            driver: info.driver.clone(),
            driver_key: driver.clone(),
            reference_driver: reference_driver.clone(),
            cpu: host::cpu_model(),
            code_path: host::code_path(),
        };
        report::write_all(&args.out, &header, &results)?;
        let bad: Vec<&SceneResult> = results.iter().filter(|r| r.verdict.unexpected()).collect();
        for r in &bad {
            eprintln!("{:?}: {}: {}", r.verdict, r.name, r.message);
        }
        println!(
            "{}: {} scenes and probes on {} ({}), references {}: {} as expected, {} unexpected; reports in {}",
            suite.name,
            results.len(),
            info.name,
            driver,
            reference_driver,
            results.len() - bad.len(),
            bad.len(),
            args.out.display()
        );
        if bad.is_empty() {
            0
        } else {
            1
        }
    };
    drop(gpu);
    let messages = sink.take();
    if code != 0 && messages.is_empty() {
        // Exit 1: unexpected results (the reports say which; not an error line).
        return Err(crate::usage::Exit(1).into());
    }
    Ok(messages)
}
