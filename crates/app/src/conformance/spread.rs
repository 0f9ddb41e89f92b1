//! `toonvk conformance spread RUN…`: how far each scene's picture strays from its reference
//! over runs on different CPUs and lavapipe code paths, as data (`conformance/spread/`) and
//! as a table; and the check that a suite's tolerances cover what was measured.
//!
//! A tolerance must come from measured spread: each scene allows at least the pixels beyond
//! the level tolerance that any measured run had, and the suite's test reads these files.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};

use super::Suite;

/// One scene in one run: pixels that differ from the reference, pixels beyond the level
/// tolerance, the largest difference in levels.
pub type Row = [u32; 3];

/// One run: where it drew and what each scene gave.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Run {
    /// The CPU's model name.
    pub cpu: String,
    /// The lavapipe variables set, or "default".
    pub code_path: String,
    /// The driver as it reports itself.
    pub driver: String,
    /// Scene name (without the suite) → its row.
    pub scenes: BTreeMap<String, Row>,
}

/// A spread file.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spread {
    /// The suite measured.
    pub suite: String,
    /// The level tolerance the "beyond" counts were taken at.
    pub levels: u8,
    /// The runs.
    pub run: Vec<Run>,
}

/// Reads one run's `results.json` (its --out folder or the file).
fn read_run(path: &Path) -> Result<(String, u8, Run)> {
    let file = if path.is_dir() {
        path.join("results.json")
    } else {
        path.to_owned()
    };
    let bytes = mesh::files::read_file(&file, "results", mesh::files::file_limit())?;
    let v: serde_json::Value =
        serde_json::from_slice(&bytes).with_context(|| file.display().to_string())?;
    let h = &v["header"];
    let text = |k: &str| -> Result<String> {
        h[k].as_str()
            .map(str::to_owned)
            .with_context(|| format!("{}: header.{k} is missing", file.display()))
    };
    let suite = text("suite")?;
    let mut scenes = BTreeMap::new();
    let mut levels = None;
    for r in v["results"].as_array().into_iter().flatten() {
        let (Some(name), Some(l)) = (r["name"].as_str(), r["levels"].as_object()) else {
            continue;
        };
        let n = |k: &str| l.get(k).and_then(|x| x.as_u64()).unwrap_or(0) as u32;
        let short = name.split_once('.').map(|(_, s)| s).unwrap_or(name);
        scenes.insert(short.to_owned(), [n("differ"), n("beyond"), n("max")]);
        levels = r["tolerance"]["levels"]
            .as_u64()
            .map(|x| x as u8)
            .or(levels);
    }
    if scenes.is_empty() {
        bail!("{}: no compared scenes", file.display());
    }
    let run = Run {
        cpu: text("cpu")?,
        code_path: text("code_path")?,
        driver: text("driver")?,
        scenes,
    };
    Ok((suite, levels.unwrap_or(1), run))
}

/// Gathers `runs` into one spread (they must be of one suite, at one level tolerance).
pub fn gather(runs: &[std::path::PathBuf]) -> Result<Spread> {
    let mut out: Option<Spread> = None;
    for p in runs {
        let (suite, levels, run) = read_run(p)?;
        match &mut out {
            None => {
                out = Some(Spread {
                    suite,
                    levels,
                    run: vec![run],
                })
            }
            Some(s) if s.suite == suite && s.levels == levels => s.run.push(run),
            Some(s) => bail!(
                "{}: suite {suite} at ±{levels} levels, the others {} at ±{}",
                p.display(),
                s.suite,
                s.levels
            ),
        }
    }
    out.context("no runs given")
}

/// The table: one row per scene, one column per run, `differ/beyond/max`.
pub fn table(s: &Spread) -> String {
    let mut names: Vec<&String> = s.run.iter().flat_map(|r| r.scenes.keys()).collect();
    names.sort();
    names.dedup();
    let mut t = format!(
        "Each cell: pixels that differ from the reference / pixels more than {} level(s) off / the largest difference in levels.\n\n| scene |",
        s.levels
    );
    for r in &s.run {
        t += &format!(" {} ({}) |", r.cpu, r.code_path);
    }
    t += "\n|---|";
    t += &"---|".repeat(s.run.len());
    t += "\n";
    for n in names {
        t += &format!("| {n} |");
        for r in &s.run {
            match r.scenes.get(n) {
                Some([d, b, m]) => t += &format!(" {d}/{b}/{m} |"),
                None => t += " – |",
            }
        }
        t += "\n";
    }
    t
}

/// The largest "beyond" each scene had in any run of `spreads` (for `suite`), at `levels`.
pub fn worst(spreads: &[Spread], suite: &str, levels: u8) -> BTreeMap<String, u32> {
    let mut w = BTreeMap::new();
    for s in spreads
        .iter()
        .filter(|s| s.suite == suite && s.levels == levels)
    {
        for r in &s.run {
            for (n, row) in &r.scenes {
                let e = w.entry(n.clone()).or_insert(0);
                *e = (*e).max(row[1]);
            }
        }
    }
    w
}

/// Reads every `*.toml` in `dir`.
pub fn load_dir(dir: &Path) -> Result<Vec<Spread>> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .with_context(|| dir.display().to_string())?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
        .iter()
        .map(|p| {
            let bytes = mesh::files::read_file(p, "spread", mesh::files::file_limit())?;
            let text = String::from_utf8(bytes)
                .map_err(|_| anyhow::anyhow!("{}: not UTF-8 text", p.display()))?;
            toml::from_str(&text).with_context(|| p.display().to_string())
        })
        .collect()
}

/// Scenes of `suite` whose tolerance allows fewer pixels beyond its levels than a measured
/// run had, or that no run measured: one line each (empty: all covered).
pub fn uncovered(suite: &Suite, spreads: &[Spread]) -> Vec<String> {
    let mut bad = Vec::new();
    for scene in &suite.scenes {
        let t = scene.tolerance;
        let w = worst(spreads, &suite.name, t.levels);
        match w.get(&scene.name) {
            None => bad.push(format!(
                "{}: no measured spread at ±{} levels",
                scene.full_name, t.levels
            )),
            Some(&b) if b > t.outliers => bad.push(format!(
                "{}: allows {} px beyond ±{} levels, a measured run had {b}",
                scene.full_name, t.outliers, t.levels
            )),
            Some(_) => {}
        }
    }
    bad
}

/// `toonvk conformance spread`: prints the table, writes the data with `out`.
pub fn run(runs: &[std::path::PathBuf], out: Option<&Path>) -> Result<()> {
    let s = gather(runs)?;
    print!("{}", table(&s));
    if let Some(out) = out {
        let text = format!(
            "# Measured spread of the {} suite against its references: written by\n# `toonvk conformance spread` (scripts/measure-spread.sh). Each scene: pixels that differ,\n# pixels more than `levels` off, the largest difference in levels.\n{}",
            s.suite,
            toml::to_string(&s)?
        );
        toonvk::safe_write::write_atomic(out, text.as_bytes())?;
        eprintln!("wrote {}", out.display());
    }
    Ok(())
}

/// `toonvk conformance spread --check`: names each scene of the suite (the default one
/// without `suite`) whose tolerance falls short of a run measured in `dir` (default
/// conformance/spread); exit 1 if any does.
pub fn check(suite: Option<&Path>, dir: Option<&Path>) -> Result<()> {
    let suite = Suite::load(suite).map_err(|e| crate::usage::Usage(format!("{e:#}")))?;
    let dir = dir
        .map(Path::to_owned)
        .unwrap_or_else(|| super::suite::dir().join("spread"));
    let spreads = load_dir(&dir)?;
    let bad = uncovered(&suite, &spreads);
    for b in &bad {
        eprintln!("{b}");
    }
    println!(
        "{}: {} scenes, {} not covered by the measured spread ({} runs in {})",
        suite.name,
        suite.scenes.len(),
        bad.len(),
        spreads.iter().map(|s| s.run.len()).sum::<usize>(),
        dir.display()
    );
    match bad.len() {
        0 => Ok(()),
        _ => Err(crate::usage::Exit(1).into()),
    }
}
