//! The other ways to run a suite: googletest's protocol (for deqp-runner), the probes as
//! results, and blessing references.

use std::io::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use toonvk::compare::level_stats;
use toonvk::RgbaImage;

use super::{draw, run_scene, Places, Scene, SceneResult, Status, Suite, Verdict};

/// googletest's protocol for deqp-runner: `[ RUN      ]` then `[       OK ]`,
/// `[  FAILED  ]` or `[  SKIPPED ]` per test, on standard output.
pub(super) fn gtest(gpu: &toonvk::Gpu, suite: &Suite, scenes: &[&Scene], references: &Path) -> i32 {
    let places = Places {
        references: references.to_owned(),
        out: None,
    };
    let mut failed = false;
    for s in scenes {
        println!("[ RUN      ] {}", s.full_name);
        let _ = std::io::stdout().flush();
        let r = run_scene(gpu, suite, s, &places);
        eprintln!("{}: {}", r.name, r.message);
        match r.status {
            Status::Pass => println!("[       OK ] {} ({} ms)", r.name, r.millis),
            Status::Skip => println!("[  SKIPPED ] {} ({} ms)", r.name, r.millis),
            Status::Fail | Status::Crash => {
                failed = true;
                println!("[  FAILED  ] {} ({} ms)", r.name, r.millis);
            }
        }
    }
    i32::from(failed)
}

/// The probes named in `wanted` (`probes.NAME`), as results.
pub(super) fn probe_results(gpu: &toonvk::Gpu, wanted: &[String]) -> Result<Vec<SceneResult>> {
    if wanted.is_empty() {
        return Ok(Vec::new());
    }
    let prober = toonvk::probes::Prober::new(&gpu.device)?;
    Ok(toonvk::probes::all(&prober)
        .into_iter()
        .filter(|(n, _)| wanted.iter().any(|w| w == &format!("probes.{n}")))
        .map(|(n, r)| {
            let (status, message) = match r {
                Ok(p) if !p.supported => (Status::Skip, format!("not supported: {}", p.demanded)),
                Ok(p) => (
                    if p.pass { Status::Pass } else { Status::Fail },
                    format!("demanded: {}; observed: {}", p.demanded, p.observed),
                ),
                Err(e) => (Status::Crash, format!("{e:#}")),
            };
            SceneResult {
                name: format!("probes.{n}"),
                status,
                verdict: Verdict::Pass,
                levels: None,
                tolerance: None,
                flip_mean: None,
                flip_p99: None,
                message,
                millis: 0,
                actual: None,
                heat_map: None,
                reference: None,
            }
        })
        .collect())
}

/// The probes in googletest's protocol.
pub(super) fn gtest_probes(gpu: &toonvk::Gpu, wanted: &[String]) -> Result<i32> {
    let mut failed = false;
    for r in probe_results(gpu, wanted)? {
        println!("[ RUN      ] {}", r.name);
        eprintln!("{}: {}", r.name, r.message);
        match r.status {
            Status::Pass => println!("[       OK ] {} (0 ms)", r.name),
            Status::Skip => println!("[  SKIPPED ] {} (0 ms)", r.name),
            Status::Fail | Status::Crash => {
                failed = true;
                println!("[  FAILED  ] {} (0 ms)", r.name);
            }
        }
    }
    Ok(i32::from(failed))
}

/// Writes the references of `scenes` for this driver and says what changed.
pub(super) fn bless(
    gpu: &toonvk::Gpu,
    suite: &Suite,
    scenes: &[&Scene],
    references: &Path,
    info: &vk_core::device::PhysicalDeviceInfo,
) -> Result<i32> {
    let dir = references.join(&suite.name);
    std::fs::create_dir_all(&dir)?;
    let (mut new, mut changed, mut same) = (0, 0, 0);
    for s in scenes {
        let image = draw(gpu, s).with_context(|| s.full_name.clone())?;
        let path = dir.join(format!("{}.png", s.name));
        let what = match RgbaImage::load_png(&path)
            .ok()
            .map(|old| level_stats(&old, &image, s.tolerance.levels))
        {
            None => {
                new += 1;
                "new".to_owned()
            }
            Some(Ok(l)) if l.differ == 0 => {
                same += 1;
                "unchanged".to_owned()
            }
            Some(Ok(l)) => {
                changed += 1;
                format!("changed: {l}")
            }
            Some(Err(e)) => {
                changed += 1;
                format!("changed: {e}")
            }
        };
        // The old reference was read to say what changed: blessing replaces it on purpose.
        mesh::files::release_input(&path);
        image.save_png(&path)?;
        println!("{}: {what}", s.full_name);
    }
    toonvk::safe_write::write_atomic(
        &references.join("DRIVER.txt"),
        format!(
            "device: {}\ndriver: {}\nvulkan: {}\ncpu: {}\ncode path: {}\n",
            info.name,
            info.driver,
            info.api_version_string(),
            super::host::cpu_model(),
            super::host::code_path()
        )
        .as_bytes(),
    )?;
    println!(
        "blessed {} in {}: {new} new, {changed} changed, {same} unchanged",
        scenes.len(),
        dir.display()
    );
    Ok(0)
}
