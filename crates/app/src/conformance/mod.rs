//! `toonvk conformance`: a suite of scenes drawn on one device and compared with that
//! driver's references (FLIP), judged against the driver's expected results, reported as
//! JUnit XML, JSON and a self-contained HTML page; or, for deqp-runner's `gtest-runner`, the
//! same scenes listed and run in googletest's protocol.

mod compare;
pub mod host;
mod judged;
mod modes;
mod report;
mod run;
pub mod spread;
mod traces;

use anyhow::Result;
use vk_core::validation::ValidationMessage;
use vk_core::vk;

pub use toonvk_suite::{suite, Baseline, Scene, Status, Suite, Verdict};

pub use crate::cli::ConformanceArgs;
use crate::usage::usage;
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
    if let Some(command) = &args.command {
        return subcommand(command);
    }
    let mut suite =
        Suite::load(args.suite.as_deref()).map_err(|e| crate::usage::Usage(format!("{e:#}")))?;
    suite
        .set_all(&args.set)
        .map_err(|e| crate::usage::Usage(format!("{e:#}")))?;
    if args.gtest_list_tests {
        list_tests(&suite);
        return Ok(Vec::new());
    }
    let (selected, probes) = select(&suite, args.gtest_filter.as_deref())?;
    let gpu = crate::render_cmd::gpu(args.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    let info = gpu.device.info().clone();
    let driver = driver_key(info.driver_id, &info.driver);
    let reference_driver = args
        .reference_driver
        .clone()
        .unwrap_or_else(|| driver.clone());
    let references = args
        .references
        .clone()
        .unwrap_or_else(|| suite::dir().join("references"))
        .join(&reference_driver);
    let code = if let Some(dir) = &args.traces {
        traces::write(&suite, dir, &references, args.device.as_deref(), &driver)?
    } else if args.gtest_filter.is_some() {
        modes::gtest(&gpu, &suite, &selected, &references) | modes::gtest_probes(&gpu, &probes)?
    } else if args.bless {
        modes::bless(&gpu, &suite, &selected, &references, &info)?
    } else {
        let drivers = judged::Drivers {
            driver,
            reference_driver,
            references,
        };
        judged::run(&gpu, &suite, &selected, &probes, args, &drivers)?
    };
    drop(gpu);
    let messages = sink.take();
    if code != 0 && messages.is_empty() {
        // Exit 1: unexpected results (the reports say which; not an error line).
        return Err(crate::usage::Exit(1).into());
    }
    Ok(messages)
}

/// `conformance compare` and `conformance spread`.
fn subcommand(command: &crate::cli::ConformanceCommand) -> Result<Vec<ValidationMessage>> {
    match command {
        crate::cli::ConformanceCommand::Compare {
            a,
            b,
            out,
            threshold,
        } => match compare::compare(a, b, out, *threshold)? {
            0 => Ok(Vec::new()),
            _ => Err(crate::usage::Exit(1).into()),
        },
        crate::cli::ConformanceCommand::Spread {
            runs,
            out,
            check,
            suite,
            spread,
        } => match check {
            true => spread::check(suite.as_deref(), spread.as_deref()).map(|_| Vec::new()),
            false => spread::run(runs, out.as_deref()).map(|_| Vec::new()),
        },
    }
}

/// `--gtest_list_tests`: googletest's layout, `Group.` then `  test`, nothing else on
/// standard output.
fn list_tests(suite: &Suite) {
    println!("{}.", suite.name);
    for s in &suite.scenes {
        println!("  {}", s.name);
    }
    println!("probes.");
    for n in toonvk::probes::NAMES {
        println!("  {n}");
    }
}

/// The scenes and probes to run: all, or those `--gtest_filter` names (an unknown name is
/// a usage error).
fn select<'s>(suite: &'s Suite, filter: Option<&str>) -> Result<(Vec<&'s Scene>, Vec<String>)> {
    let probe_names: Vec<String> = toonvk::probes::NAMES
        .iter()
        .map(|n| format!("probes.{n}"))
        .collect();
    let Some(f) = filter else {
        return Ok((suite.scenes.iter().collect(), probe_names));
    };
    let names: Vec<&str> = f.split(':').filter(|n| !n.is_empty()).collect();
    for n in &names {
        if !suite.scenes.iter().any(|s| &s.full_name == n) && !probe_names.iter().any(|p| p == n) {
            return usage(format!(
                "--gtest_filter: no test {n} in suite {}",
                suite.name
            ));
        }
    }
    Ok((
        suite
            .scenes
            .iter()
            .filter(|s| names.contains(&s.full_name.as_str()))
            .collect(),
        probe_names
            .into_iter()
            .filter(|p| names.contains(&p.as_str()))
            .collect(),
    ))
}
