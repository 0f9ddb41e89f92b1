//! `suite`: conformance suites and baselines from a grammar of their keys.

use std::path::Path;

use crate::rng::Rng;
use crate::targets::Input;

use super::pick_of;

/// A conformance suite and its baseline files, from a grammar of the suite's keys with
/// hostile values.
pub fn suite_files(rng: &mut Rng, corpus: &[(String, Vec<u8>)]) -> Vec<(String, Vec<u8>)> {
    let values = [
        "0",
        "1",
        "-1",
        "nan",
        "inf",
        "-inf",
        "1e40",
        "2.5",
        "\"\"",
        "\"x\"",
        "[]",
        "[0, 0]",
        "[192, 144]",
        "[1, 70000]",
        "[\"a\"]",
        "{}",
        "true",
        "\"builtin:cube\"",
        "\"builtin:torus:0\"",
        "\"missing.obj\"",
        "\"/dev/zero\"",
        "\"report\"",
        "\"nonsense\"",
        "[\"bands.count = 3\"]",
        "[\"bands.count = -1\"]",
        "[\"nope = 1\"]",
        "\"20,35\"",
        "\"iso\"",
        "[\"dir:0,0,0\"]",
        "[\"point:1,2,3\"]",
    ];
    let keys = [
        "name",
        "model",
        "style",
        "set",
        "camera",
        "view",
        "light",
        "size",
        "samples",
        "levels",
        "outliers",
        "flip_mean",
        "flip_p99",
        "extra",
    ];
    let mut t = String::new();
    if rng.below(2) == 0 && !corpus.is_empty() {
        t = String::from_utf8_lossy(&pick_of(rng, corpus).1).into_owned();
        // Mutate: repeat or drop a line, or replace a value.
        let mut lines: Vec<String> = t.lines().map(str::to_owned).collect();
        for _ in 0..1 + rng.below(4) {
            if lines.is_empty() {
                break;
            }
            let i = rng.below(lines.len());
            match rng.below(3) {
                0 => {
                    let l = lines[i].clone();
                    lines.insert(i, l);
                }
                1 => {
                    lines.remove(i);
                }
                _ => {
                    if let Some((k, _)) = lines[i].split_once('=') {
                        lines[i] = format!("{k}= {}", pick_of(rng, &values));
                    }
                }
            }
        }
        t = lines.join("\n");
    } else {
        t += &format!(
            "name = {}\n",
            pick_of(rng, &["\"h\"", "\"a b\"", "\"\"", "1"])
        );
        if rng.below(2) == 0 {
            t += "\n[defaults]\n";
            for _ in 0..rng.below(4) {
                let k = pick_of(
                    rng,
                    &[
                        "size",
                        "samples",
                        "levels",
                        "outliers",
                        "flip_mean",
                        "flip_p99",
                        "x",
                    ],
                );
                t += &format!("{k} = {}\n", pick_of(rng, &values));
            }
        }
        for i in 0..rng.below(4) {
            t += &format!("\n[[scene]]\nname = \"s{i}\"\nmodel = \"builtin:cube\"\n");
            for _ in 0..rng.below(5) {
                t += &format!("{} = {}\n", pick_of(rng, &keys), pick_of(rng, &values));
            }
        }
    }
    let lines = [
        "h.s0,Fail",
        "h.s1,Crash",
        "h.s0",
        "h.s0,Broken",
        ",Fail",
        "# comment",
        "h\\.s.*",
        "(",
        "[z-a]",
        "(a*)*b",
        "\u{0}",
        "x{99999}",
        "",
    ];
    let mut text = || {
        (0..rng.below(5))
            .map(|_| *pick_of(rng, &lines))
            .collect::<Vec<_>>()
            .join("\n")
            .into_bytes()
    };
    vec![
        ("toml".into(), t.into_bytes()),
        ("fails".into(), text()),
        ("flakes".into(), text()),
        ("skips".into(), text()),
    ]
}

/// `suite`: the suite and its baselines read and checked: no panic, no hang.
pub fn suite(input: &Input, work: &Path) {
    let get = |ext: &str| {
        input
            .files
            .iter()
            .find(|(e, _)| e == ext)
            .map(|(_, b)| b.clone())
            .unwrap_or_default()
    };
    let path = work.join("suite.toml");
    std::fs::write(&path, get("toml")).expect("write");
    let mut paths = Vec::new();
    for ext in ["fails", "flakes", "skips"] {
        let p = work.join(format!("{ext}.txt"));
        std::fs::write(&p, get(ext)).expect("write");
        paths.push(p);
    }
    if let Ok(mut s) = toonvk_suite::Suite::load(Some(&path)) {
        let _ = s.set_all(&["bands.count=3".into()]);
    }
    let _ = toonvk_suite::Baseline::load(&paths[0], &paths[1], &paths[2], [true, true, true]);
}
