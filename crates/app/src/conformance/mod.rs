//! `toonvk conformance`: a suite of scenes drawn on one device and compared with that
//! driver's references (FLIP), judged against the driver's expected results, reported as
//! JUnit XML, JSON and a self-contained HTML page; or, for deqp-runner's `gtest-runner`, the
//! same scenes listed and run in googletest's protocol.

pub mod args;
mod compare;
pub mod host;
mod modes;
mod report;
mod run;
pub mod spread;
mod traces;

use std::io::{IsTerminal, Write as _};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, Result};
use vk_core::validation::ValidationMessage;
use vk_core::vk;

pub use toonvk_suite::{suite, Baseline, Scene, Status, Suite, Verdict};

use crate::usage::usage;
pub use args::ConformanceArgs;
pub(crate) use run::{draw, run_all, run_scene, Places, SceneResult};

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
        // A broken baseline or an --out that cannot be a folder is a setup error (exit 2),
        // not a failing scene (exit 1).
        let setup = |e: anyhow::Error| crate::usage::Usage(format!("{e:#}"));
        let baseline = Baseline::load(
            &base("fails", &args.baseline),
            &base("flakes", &args.flakes),
            &base("skips", &args.skips),
            [
                args.baseline.is_some(),
                args.flakes.is_some(),
                args.skips.is_some(),
            ],
        )
        .map_err(setup)?;
        if args.out.exists() && !args.out.is_dir() {
            return usage(format!(
                "--out {}: not a folder (the reports and pictures go in a folder)",
                args.out.display()
            ));
        }
        std::fs::create_dir_all(&args.out)
            .with_context(|| format!("--out {}", args.out.display()))
            .map_err(setup)?;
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
