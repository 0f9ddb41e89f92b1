//! `toonvk-fuzz TARGET [--seconds N] [--seed S]`: structure-aware fuzzing on stable Rust.
//!
//! Targets: `obj` (an OBJ and its MTL, with `mtllib`/`map_Kd` naming devices, FIFOs,
//! missing and outside files), `model` (PLY, STL, glTF, GLB), `style` (a style TOML and
//! `--set` overrides), `image` (texture files), `gltf-graph` (glTF node graphs and
//! accessors), `png-header` (PNG headers a decoder allocates from), `suite` (conformance
//! suites and their baselines). Each round makes an input either from random bytes through
//! `arbitrary` (a grammar of the format's statements, with hostile values) or by mutating
//! a file of `crates/fuzz/corpus/TARGET` (bit flips, splices, repeated lines), runs the
//! parser on a worker thread and checks: no panic, no more than a few seconds per input.
//! A failing input is written to `crates/fuzz/crashes/TARGET-N.*` and the run exits 1.
//! Regression inputs found this way belong in `corpus/` (the tests load every file there).

#![forbid(unsafe_code)]

use toonvk_fuzz::{rng, targets};

use std::path::PathBuf;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// How long one input may take before it counts as a hang.
const PER_INPUT: Duration = Duration::from_secs(10);

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: toonvk-fuzz obj|model|style|image|gltf-graph|png-header|suite [--seconds N] [--seed S]";
    let Some(target) = args.first().cloned() else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let mut seconds = 60u64;
    let mut seed = 0x7007_u64 ^ std::process::id() as u64;
    let mut it = args[1..].iter();
    while let Some(a) = it.next() {
        let value = it.next().and_then(|v| v.parse().ok());
        match (a.as_str(), value) {
            ("--seconds", Some(v)) => seconds = v,
            ("--seed", Some(v)) => seed = v,
            _ => {
                eprintln!("{usage}");
                std::process::exit(2);
            }
        }
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let corpus = targets::corpus(&root.join("corpus").join(&target));
    let work = std::env::temp_dir().join(format!("toonvk-fuzz-{target}-{}", std::process::id()));
    std::fs::create_dir_all(&work).expect("temporary folder");
    targets::prepare(&work);
    let run: fn(&targets::Input, &std::path::Path) = match target.as_str() {
        "obj" => targets::obj,
        "model" => targets::model,
        "style" => targets::style,
        "image" => targets::image,
        "gltf-graph" => toonvk_fuzz::graphs::gltf_graph,
        "png-header" => toonvk_fuzz::graphs::png_header,
        "suite" => toonvk_fuzz::graphs::suite,
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    };
    // Panics are the findings: keep their messages short and on stderr.
    std::panic::set_hook(Box::new(|info| eprintln!("panic: {info}")));
    let start = Instant::now();
    let mut rng = rng::Rng::new(seed);
    let (mut rounds, mut errors) = (0u64, 0u64);
    let mut slowest = Duration::ZERO;
    while start.elapsed() < Duration::from_secs(seconds) {
        let input = targets::make(&target, &mut rng, &corpus);
        let (tx, rx) = mpsc::channel();
        let job_input = input.clone();
        let job_work = work.clone();
        let t = Instant::now();
        std::thread::spawn(move || {
            let ok = std::panic::catch_unwind(|| run(&job_input, &job_work)).is_ok();
            let _ = tx.send(ok);
        });
        let verdict = rx.recv_timeout(PER_INPUT);
        let took = t.elapsed();
        slowest = slowest.max(took);
        rounds += 1;
        match verdict {
            Ok(true) => {}
            Ok(false) => errors += save(&root, &target, &input, "panic"),
            Err(_) => {
                save(&root, &target, &input, "hang");
                eprintln!("hang: an input took more than {PER_INPUT:?}");
                std::process::exit(1);
            }
        }
    }
    let _ = std::fs::remove_dir_all(&work);
    println!(
        "toonvk-fuzz {target}: {rounds} inputs in {:.0} s (seed {seed}), {errors} failures, slowest input {:.3} s",
        start.elapsed().as_secs_f64(),
        slowest.as_secs_f64()
    );
    if errors > 0 {
        std::process::exit(1);
    }
}

/// Writes a failing input under `crashes/`; returns 1.
fn save(root: &std::path::Path, target: &str, input: &targets::Input, why: &str) -> u64 {
    let dir = root.join("crashes");
    let _ = std::fs::create_dir_all(&dir);
    let n = std::fs::read_dir(&dir).map(|d| d.count()).unwrap_or(0);
    for (ext, bytes) in &input.files {
        let p = dir.join(format!("{target}-{n}-{why}.{ext}"));
        let _ = std::fs::write(&p, bytes);
        eprintln!("saved {}", p.display());
    }
    1
}
