//! A judged run of the suite: each scene drawn and compared, its result judged against
//! the driver's expected results (fails, flakes, skips), progress on the terminal or a line
//! per scene in CI logs, and the reports written.

use std::io::{IsTerminal, Write as _};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, Result};
use toonvk::Gpu;

use super::{
    host, modes, report, run_all, suite, Baseline, Places, Scene, SceneResult, Status, Suite,
    Verdict,
};
use crate::cli::ConformanceArgs;
use crate::usage::usage;

/// Which driver ran, which one's references it is compared with, and where they are.
pub struct Drivers {
    /// The key of the driver that ran (`lavapipe`, `nvidia`…).
    pub driver: String,
    /// The key of the references' driver.
    pub reference_driver: String,
    /// The references' folder.
    pub references: PathBuf,
}

/// Runs `selected` and `probes`, judges and reports them; returns the exit code (1 when a
/// result was unexpected).
pub fn run(
    gpu: &Gpu,
    suite: &Suite,
    selected: &[&Scene],
    probes: &[String],
    args: &ConformanceArgs,
    drivers: &Drivers,
) -> Result<i32> {
    let Drivers {
        driver,
        reference_driver,
        references,
    } = drivers;
    let info = gpu.device.info();
    let root = suite::dir();
    let baseline = load_baseline(args, &root, reference_driver)?;
    if args.out.exists() && !args.out.is_dir() {
        return usage(format!(
            "--out {}: not a folder (the reports and pictures go in a folder)",
            args.out.display()
        ));
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("--out {}", args.out.display()))
        .map_err(|e| crate::usage::Usage(format!("{e:#}")))?;
    let places = Places {
        references: references.clone(),
        out: Some(args.out.clone()),
    };
    let (run, skipped): (Vec<&Scene>, Vec<&Scene>) = selected
        .iter()
        .partition(|s| !baseline.skipped(&s.full_name));
    let progress = Progress::new(run.len());
    let mut results = run_all(gpu, suite, &run, &places, args.jobs as usize, &|r| {
        progress.one_done(r)
    });
    progress.finish();
    results.extend(modes::probe_results(gpu, probes)?);
    results.extend(skipped.iter().map(|s| skipped_result(s)));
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
    Ok(if bad.is_empty() { 0 } else { 1 })
}

/// The expected results: the files given, or the reference driver's beside the suite. A
/// broken one is a setup error (exit 2), not a failing scene (exit 1).
fn load_baseline(
    args: &ConformanceArgs,
    root: &std::path::Path,
    reference_driver: &str,
) -> Result<Baseline> {
    let base = |ext: &str, given: &Option<PathBuf>| {
        given
            .clone()
            .unwrap_or_else(|| root.join(format!("{reference_driver}-{ext}.txt")))
    };
    Baseline::load(
        &base("fails", &args.baseline),
        &base("flakes", &args.flakes),
        &base("skips", &args.skips),
        [
            args.baseline.is_some(),
            args.flakes.is_some(),
            args.skips.is_some(),
        ],
    )
    .map_err(|e| crate::usage::Usage(format!("{e:#}")).into())
}

/// The result of a scene the skips file skips.
fn skipped_result(s: &Scene) -> SceneResult {
    SceneResult {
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
    }
}

/// A progress bar on a terminal, a line per scene otherwise (CI logs).
struct Progress {
    done: AtomicUsize,
    total: usize,
    bar: Option<indicatif::ProgressBar>,
}

impl Progress {
    fn new(total: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = indicatif::ProgressBar::new(total as u64);
            b.set_style(
                indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}")
                    .expect("a valid template"),
            );
            b
        });
        Self {
            done: AtomicUsize::new(0),
            total,
            bar,
        }
    }

    fn one_done(&self, r: &SceneResult) {
        let k = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        match &self.bar {
            Some(b) => {
                b.set_message(format!("{} {:?}", r.name, r.status));
                b.inc(1);
            }
            None => {
                let _ = writeln!(
                    std::io::stderr().lock(),
                    "[{k}/{}] {} {:?}",
                    self.total,
                    r.name,
                    r.status
                );
            }
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
