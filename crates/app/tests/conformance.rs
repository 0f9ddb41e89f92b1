//! `toonvk conformance` on lavapipe: the default suite passes against the committed
//! references; a changed reference fails exactly that scene (JUnit read with a real XML
//! parser, the HTML report shows it first); baselines, flakes and skips judge as deqp-runner
//! does; the googletest protocol lists and runs exactly the named tests, and deqp-runner's
//! `gtest-runner` (when installed: scripts/setup-conformance.sh) runs the suite, in shards too.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{stderr, temp_dir, toonvk};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn results(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("results.json")).unwrap()).unwrap()
}

fn verdicts(dir: &Path) -> Vec<(String, String)> {
    results(dir)["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["name"].as_str().unwrap().to_owned(),
                r["verdict"].as_str().unwrap().to_owned(),
            )
        })
        .collect()
}

/// The failing test cases named in a JUnit file, read with an XML parser.
fn junit_failures(dir: &Path) -> (usize, Vec<String>) {
    let text = std::fs::read_to_string(dir.join("junit.xml")).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("junit.xml is XML");
    let cases: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("testcase"))
        .collect();
    let failed = cases
        .iter()
        .filter(|c| c.children().any(|n| n.has_tag_name("failure")))
        .map(|c| {
            format!(
                "{}.{}",
                c.attribute("classname").unwrap(),
                c.attribute("name").unwrap()
            )
        })
        .collect();
    (cases.len(), failed)
}

#[test]
fn the_default_suite_passes_and_a_changed_reference_fails_that_scene() {
    let dir = temp_dir("conformance");
    let out = dir.join("out");
    let o = toonvk(
        &dir,
        &["conformance", "--jobs", "2", "--out", out.to_str().unwrap()],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let (cases, failed) = junit_failures(&out);
    assert!(cases >= 25, "{cases} scenes");
    assert!(failed.is_empty(), "{failed:?}");
    assert!(verdicts(&out).iter().all(|(_, v)| v == "Pass"));
    assert_eq!(results(&out)["header"]["driver_key"], "lavapipe");
    // Deterministic: one job draws the same bytes as two (extracted segments included:
    // they are counted, scanned and written in face order, not appended by atomics).
    let single = dir.join("single");
    let o = toonvk(
        &dir,
        &[
            "conformance",
            "--jobs",
            "1",
            "--out",
            single.to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(0));
    for (name, _) in verdicts(&out) {
        if name.starts_with("probes.") {
            continue;
        }
        let f = format!("{name}.png");
        assert!(
            std::fs::read(out.join(&f)).unwrap() == std::fs::read(single.join(&f)).unwrap(),
            "{name}: --jobs 1 and --jobs 2 drew different bytes"
        );
    }
    // One reference altered: exactly that scene fails, and the report shows it first.
    let refs = dir.join("refs");
    copy_dir(&repo().join("conformance/references"), &refs);
    let altered = refs.join("lavapipe/default/gooch_blob.png");
    let mut img = image::open(&altered).unwrap().to_rgba8();
    for y in 20..60 {
        for x in 20..80 {
            img.put_pixel(x, y, image::Rgba([255, 0, 255, 255]));
        }
    }
    img.save(&altered).unwrap();
    let out2 = dir.join("out2");
    let args = [
        "conformance",
        "--references",
        refs.to_str().unwrap(),
        "--out",
        out2.to_str().unwrap(),
    ];
    let o = toonvk(&dir, &args);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let (_, failed) = junit_failures(&out2);
    assert_eq!(failed, ["default.gooch_blob"]);
    let html = std::fs::read_to_string(out2.join("report.html")).unwrap();
    let first_row = html.find("<tr class=").unwrap();
    assert!(
        html[first_row..].starts_with("<tr class=\"bad\" id=\"default.gooch_blob\""),
        "worst first"
    );
    assert!(
        out2.join("default.gooch_blob.diff.png").exists(),
        "the heat map is written"
    );

    // The baseline expects it: as expected, exit 0; the flakes file does the same.
    std::fs::write(dir.join("fails.txt"), "default.gooch_blob,Fail\n").unwrap();
    let mut with_baseline = args.to_vec();
    with_baseline.extend(["--baseline", "fails.txt"]);
    let o = toonvk(&dir, &with_baseline);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(verdicts(&out2).contains(&("default.gooch_blob".into(), "ExpectedFail".into())));
    std::fs::write(dir.join("flakes.txt"), "default\\.gooch.*\n").unwrap();
    let mut with_flakes = args.to_vec();
    with_flakes.extend(["--flakes", "flakes.txt"]);
    assert_eq!(toonvk(&dir, &with_flakes).status.code(), Some(0));
    assert!(verdicts(&out2).contains(&("default.gooch_blob".into(), "KnownFlake".into())));

    // An expected failure that passes is reported, and fails the run.
    let o = toonvk(
        &dir,
        &[
            "conformance",
            "--out",
            out.to_str().unwrap(),
            "--baseline",
            "fails.txt",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(verdicts(&out).contains(&("default.gooch_blob".into(), "UnexpectedPass".into())));
    assert!(stderr(&o).contains("UnexpectedPass: default.gooch_blob"));

    // Skips are not run.
    std::fs::write(dir.join("skips.txt"), "default\\.(gooch|tf2)_blob\n").unwrap();
    let o = toonvk(
        &dir,
        &[
            "conformance",
            "--out",
            out.to_str().unwrap(),
            "--skips",
            "skips.txt",
        ],
    );
    assert_eq!(o.status.code(), Some(0));
    let skipped: Vec<_> = verdicts(&out)
        .into_iter()
        .filter(|(_, v)| v == "Skip")
        .collect();
    assert_eq!(skipped.len(), 2);

    // Another driver's references are not used unless asked for.
    let o = toonvk(
        &dir,
        &[
            "conformance",
            "--out",
            out.to_str().unwrap(),
            "--reference-driver",
            "nvidia",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("no reference"), "{}", stderr(&o));
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn the_gtest_protocol_lists_and_runs_the_named_tests() {
    let dir = temp_dir("gtest");
    let o = toonvk(&dir, &["conformance", "--gtest_list_tests"]);
    assert!(o.status.success());
    let list = String::from_utf8(o.stdout).unwrap();
    // googletest's layout: `Group.` lines, then `  test` lines under each.
    let mut tests = Vec::new();
    let mut group = None;
    for l in list.lines() {
        if let Some(t) = l.strip_prefix("  ") {
            assert!(!t.contains('.') && !t.contains(' '), "{l}");
            tests.push(format!("{}{t}", group.expect("a group first")));
        } else {
            assert!(l.ends_with('.') && !l.contains(' '), "{l}");
            group = Some(l);
        }
    }
    assert!(tests.contains(&"default.report_blob".to_owned()));
    assert!(tests.contains(&"probes.wide_lines".to_owned()));

    let o = toonvk(
        &dir,
        &[
            "conformance",
            "--gtest_filter=default.msaa4:probes.srgb_encoding:default.report_blob",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 6, "{out}");
    assert_eq!(lines[0], "[ RUN      ] default.report_blob");
    assert!(
        lines[1].starts_with("[       OK ] default.report_blob ("),
        "{out}"
    );
    assert_eq!(lines[2], "[ RUN      ] default.msaa4");
    assert_eq!(lines[4], "[ RUN      ] probes.srgb_encoding");
    assert!(
        lines[5].starts_with("[       OK ] probes.srgb_encoding"),
        "{out}"
    );

    // deqp-runner's gtest-runner, on every core, then in three shards.
    let runner = [
        "gtest-runner",
        concat!(env!("HOME"), "/.cargo/bin/gtest-runner"),
    ]
    .into_iter()
    .find(|r| Command::new(r).arg("--version").output().is_ok());
    let Some(runner) = runner else {
        println!("skipped the deqp-runner part: no gtest-runner (scripts/setup-conformance.sh installs it)");
        return;
    };
    let run = |out: &Path, extra: &[&str]| {
        let o = Command::new(runner)
            .args(["run", "--gtest", env!("CARGO_BIN_EXE_toonvk"), "--output"])
            .arg(out)
            .args(["--jobs", "2", "--tests-per-group", "4"])
            .args(extra)
            .args(["--", "conformance"])
            .env("TOONVK_DEVICE", "driver:lavapipe")
            .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "gtest-runner: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
        let mut rows: Vec<(String, String)> = csv
            .lines()
            .map(|l| {
                let f: Vec<&str> = l.split(',').collect();
                (f[0].to_owned(), f[1].to_owned())
            })
            .collect();
        rows.sort();
        rows
    };
    let all = run(&dir.join("all"), &[]);
    assert_eq!(all.len(), tests.len());
    assert!(all.iter().all(|(_, s)| s == "Pass"), "{all:?}");
    let mut shards = Vec::new();
    for k in 1..=3 {
        let f = k.to_string();
        shards.extend(run(
            &dir.join(format!("shard{k}")),
            &["--fraction", "3", "--fraction-start", &f],
        ));
    }
    shards.sort();
    assert_eq!(shards, all, "three shards cover every scene once");

    // deqp-runner's suite mode, where toonvk sits beside a driver's other suites.
    let deqp = Path::new(runner).with_file_name("deqp-runner");
    let out = dir.join("suite");
    let o = Command::new(if deqp.exists() {
        deqp.as_os_str()
    } else {
        "deqp-runner".as_ref()
    })
    .args([
        "suite",
        "--suite",
        "conformance/deqp-runner-suite.toml",
        "--jobs",
        "2",
        "--output",
    ])
    .arg(&out)
    .current_dir(repo())
    .env("TOONVK", env!("CARGO_BIN_EXE_toonvk"))
    .env("TOONVK_DEVICE", "driver:lavapipe")
    .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
    .output()
    .unwrap();
    assert!(
        o.status.success(),
        "deqp-runner suite: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), all.len());
    assert!(
        csv.lines().all(|l| l.split(',').nth(1) == Some("Pass")),
        "{csv}"
    );
}

#[test]
fn the_models_suite_passes_where_the_models_are() {
    if !repo().join("../shared/models").is_dir() {
        assert!(
            std::env::var("TOONVK_REQUIRE_MODELS").is_err(),
            "TOONVK_REQUIRE_MODELS is set but ../shared/models is missing"
        );
        println!("skipped: no ../shared/models");
        return;
    }
    let dir = temp_dir("conformance-models");
    let suite = repo().join("conformance/models.toml");
    let o = toonvk(
        &dir,
        &[
            "conformance",
            suite.to_str().unwrap(),
            "--jobs",
            "2",
            "--out",
            "out",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(junit_failures(&dir.join("out")).1, Vec::<String>::new());
}

#[test]
fn compare_two_runs_and_check_suite_files() {
    let dir = temp_dir("conformance-compare");
    let suite = |bands: u32| {
        format!(
            "name = \"mini\"\n\n[[scene]]\nname = \"a\"\nmodel = \"builtin:sphere:2000\"\nset = [\"bands.count = {bands}\"]\n\n[[scene]]\nname = \"b\"\nmodel = \"builtin:torus:2000\"\n"
        )
    };
    std::fs::write(dir.join("one.toml"), suite(4)).unwrap();
    std::fs::write(dir.join("two.toml"), suite(2)).unwrap();
    // No references for this suite: every scene fails, but the pictures are written.
    for (s, out) in [("one.toml", "A"), ("two.toml", "B"), ("one.toml", "A2")] {
        let o = toonvk(&dir, &["conformance", s, "--out", out]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    }
    let o = toonvk(&dir, &["conformance", "compare", "A", "B", "--out", "cmp"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("mini.a: FLIP mean") && !text.contains("mini.b:"),
        "{text}"
    );
    assert!(dir.join("cmp/mini.a.diff.png").exists());
    let o = toonvk(
        &dir,
        &[
            "conformance",
            "compare",
            "A",
            "A2/results.json",
            "--out",
            "cmp2",
        ],
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );

    // A suite with a misspelt key: a usage error naming the file and the line.
    std::fs::write(
        dir.join("bad.toml"),
        "name = \"x\"\n\n[[scene]]\nname = \"a\"\nmodle = \"builtin:cube\"\n",
    )
    .unwrap();
    let o = toonvk(&dir, &["conformance", "bad.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("bad.toml:5: unknown field `modle`"),
        "{}",
        stderr(&o)
    );
}

/// A copy of the references in `from` with every colour channel shifted by `delta` levels
/// (saturating), in every picture or only in `only`'s.
fn shifted_references(from: &Path, to: &Path, delta: i16, only: Option<&str>) {
    copy_dir(from, to);
    let dir = to.join("lavapipe/default");
    for e in std::fs::read_dir(&dir).unwrap().flatten() {
        let p = e.path();
        if p.extension().is_none_or(|x| x != "png")
            || only.is_some_and(|o| p.file_stem().unwrap() != o)
        {
            continue;
        }
        let mut img = image::open(&p).unwrap().to_rgba8();
        for px in img.pixels_mut() {
            for c in &mut px.0[..3] {
                *c = (*c as i16 + delta).clamp(0, 255) as u8;
            }
        }
        img.save(&p).unwrap();
    }
}

/// References made on a CPU whose pictures are one level lighter, or darker, everywhere
/// than this one's (another CPU's rsqrt estimate moves lavapipe's sRGB store by one level)
/// pass; two levels, in one scene only, fail exactly that scene.
#[test]
fn references_one_level_lighter_or_darker_pass_and_two_levels_fail() {
    let dir = temp_dir("conformance-levels");
    // This machine's own pictures as references, then shifted.
    let here = dir.join("here");
    let o = toonvk(
        &dir,
        &[
            "conformance",
            "--bless",
            "--references",
            here.to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let run = |refs: &Path, out: &Path| {
        toonvk(
            &dir,
            &[
                "conformance",
                "--jobs",
                "2",
                "--references",
                refs.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
        )
    };
    for (name, delta) in [("lighter", 1), ("darker", -1)] {
        let refs = dir.join(name);
        shifted_references(&here, &refs, delta, None);
        let out = dir.join(format!("out-{name}"));
        let o = run(&refs, &out);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        // Every shaded pixel differs from these references, by one level.
        let r = results(&out);
        let l = &r["results"][0]["levels"];
        assert!(l["differ"].as_u64().unwrap() > 5_000, "{l}");
        assert_eq!(l["max"].as_u64().unwrap(), 1, "{l}");
    }
    let refs = dir.join("two");
    shifted_references(&here, &refs, 2, Some("gooch_blob"));
    let out = dir.join("out-two");
    let o = run(&refs, &out);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(junit_failures(&out).1, ["default.gooch_blob"]);
    assert!(
        stderr(&o).contains("beyond the level tolerance"),
        "{}",
        stderr(&o)
    );
}

/// Real regressions, made with `--set` on every scene (the pixels a code regression would
/// change: the depth bias's sign, half the line width, one band more, a band edge a few
/// pixels away, the texture not applied): each fails the scenes that draw that feature and
/// leaves those that do not alone.
#[test]
fn real_regressions_fail_the_scenes_that_draw_them() {
    let dir = temp_dir("conformance-regressions");
    let light = "lighting.lights=[{kind = \"dir\", vector = [0.45, -0.55, -1.0], color = [1.0, 1.0, 1.0], intensity = 0.87}]";
    // (what, the overrides, scenes that must fail, scenes that must pass)
    type Case<'a> = (&'a str, &'a [&'a str], &'a [&'a str], &'a [&'a str]);
    let cases: [Case; 5] = [
        (
            "depth bias sign flipped",
            &[
                "outline.depth_bias_constant=-8",
                "outline.depth_bias_slope=-4",
            ],
            &[
                "report_blob",
                "outline_lines_wide",
                "outline_lines_world",
                "bands_hard_edges",
                "msaa4",
            ],
            // The hull and the silhouette-edge outline use no depth bias.
            &["outline_hull_px", "outline_hull_world", "ink_blob"],
        ),
        (
            "line width halved",
            &["outline.width=2.5", "lines.width=1.25"],
            &[
                "report_blob",
                "outline_lines_wide",
                "outline_hull_px",
                "outline_only",
                "ink_blob",
                "lines_segments",
                "lines_band",
                "lines_creases_boundaries",
            ],
            &[],
        ),
        (
            "band count off by one",
            &["bands.count=5"],
            &[
                "report_blob",
                "gooch_blob",
                "tf2_blob",
                "flat_sphere",
                "msaa4",
            ],
            // Already 5 bands, and the unlit ones.
            &["bands_hard_edges", "unlit_torus", "normals_torus"],
        ),
        (
            "band edge moved",
            &[light],
            &["report_blob", "bands_hard_edges", "flat_sphere", "tf2_blob"],
            &["unlit_torus", "normals_torus", "ink_blob", "outline_only"],
        ),
        (
            "texture not applied",
            &["texture.enabled=false"],
            &[
                "texture_plain",
                "texture_levels",
                "palette_kmeans",
                "palette_median_cut",
                "palette_list",
            ],
            &["report_blob", "gooch_blob", "msaa4"],
        ),
    ];
    for (k, (what, sets, fail, pass)) in cases.iter().enumerate() {
        let out = dir.join(format!("out{k}"));
        let mut args = vec!["conformance", "--jobs", "2", "--out", out.to_str().unwrap()];
        for s in *sets {
            args.extend(["--set", s]);
        }
        let o = toonvk(&dir, &args);
        assert_eq!(o.status.code(), Some(1), "{what}: {}", stderr(&o));
        let failed = junit_failures(&out).1;
        for f in *fail {
            assert!(
                failed.contains(&format!("default.{f}")),
                "{what}: default.{f} passed; failed: {failed:?}"
            );
        }
        for p in *pass {
            assert!(
                !failed.contains(&format!("default.{p}")),
                "{what}: default.{p} failed"
            );
        }
    }
}

/// The suite's tolerances cover every measured run (conformance/spread/), and a
/// measurement beyond them is named.
#[test]
fn the_tolerances_cover_the_measured_spread() {
    let dir = temp_dir("conformance-spread");
    let o = toonvk(&dir, &["conformance", "spread", "--check"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("0 not covered"),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    // One measured run with more outliers than a scene allows.
    let spread = dir.join("spread");
    std::fs::create_dir_all(&spread).unwrap();
    let theirs = std::fs::read_dir(repo().join("conformance/spread"))
        .unwrap()
        .flatten()
        .find(|e| e.path().extension().is_some_and(|x| x == "toml"))
        .unwrap()
        .path();
    let text = std::fs::read_to_string(theirs).unwrap();
    let worse = text.replacen("msaa4 = [", "msaa4 = [999, 99, 9] # was [", 1);
    assert_ne!(worse, text);
    std::fs::write(spread.join("worse.toml"), worse).unwrap();
    let o = toonvk(
        &dir,
        &["conformance", "spread", "--check", "--spread", "spread"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("default.msaa4: allows 2 px beyond ±1 levels, a measured run had 99"),
        "{}",
        stderr(&o)
    );
}

/// The suite on the path RenderDoc 1.24 takes (lavapipe used as Vulkan 1.2, the 1.3
/// commands from their extensions), validation on: every scene passes.
#[test]
fn the_suite_passes_on_the_vulkan_1_2_path() {
    let dir = temp_dir("conformance-vk12");
    let o = Command::new(env!("CARGO_BIN_EXE_toonvk"))
        .args(["-v", "conformance", "--jobs", "2", "--out", "out"])
        .current_dir(&dir)
        .env("TOONVK_VULKAN_API", "1.2")
        .env("TOONVK_VALIDATE", "1")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .env_remove("RUST_LOG")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("used as Vulkan 1.2"), "{}", stderr(&o));
    assert!(junit_failures(&dir.join("out")).1.is_empty());
}
