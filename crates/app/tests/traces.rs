//! `toonvk conformance --traces` for Mesa CI's trace jobs: the bit-stable scenes captured as
//! gfxreconstruct traces replay under piglit's replayer and match the checksums of
//! `traces.yml`; traces of a changed picture fail it. Needs a display (its own Xvfb when
//! there is none), gfxreconstruct and piglit (scripts/setup-conformance.sh installs them);
//! without them it says so and passes, unless TOONVK_REQUIRE_TRACE_TOOLS=1 (CI sets it).

mod common;
mod display;

use std::path::Path;
use std::process::{Command, Output};

use common::{stderr, temp_dir};

fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// Whether gfxreconstruct and piglit's replayer are here; with TOONVK_REQUIRE_TRACE_TOOLS=1
/// their absence fails the test.
fn tools() -> bool {
    let replay = Command::new("gfxrecon-replay").arg("--version").output();
    let piglit = Command::new(repo().join("scripts/piglit-replay"))
        .arg("--help")
        .output();
    let have = replay.is_ok_and(|o| o.status.success()) && piglit.is_ok_and(|o| o.status.success());
    common::tools_present(have, "gfxrecon-replay or piglit replayer")
}

fn run(display: &str, dir: &Path, program: &Path, args: &[&str]) -> Output {
    Command::new(program)
        .args(args)
        .current_dir(dir)
        .env("DISPLAY", display)
        .env_remove("WAYLAND_DISPLAY")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .output()
        .expect("run")
}

fn piglit(display: &str, dir: &Path, traces: &str, yml: &str, out: &str) -> Output {
    run(
        display,
        dir,
        &repo().join("scripts/piglit-replay"),
        &[
            "compare",
            "yaml",
            "--device-name",
            "lavapipe",
            "--yaml-file",
            yml,
            "--db-path",
            traces,
            "--output",
            out,
        ],
    )
}

#[test]
fn traces_replay_under_piglit_and_a_changed_picture_fails() {
    if !tools() {
        return;
    }
    let Some(d) = display::display(false) else {
        return;
    };
    let dir = temp_dir("traces");
    let toonvk = Path::new(env!("CARGO_BIN_EXE_toonvk"));
    let o = run(&d.name, &dir, toonvk, &["conformance", "--traces", "good"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let yml = std::fs::read_to_string(dir.join("good/traces.yml")).unwrap();
    // The scenes the measured spread keeps (none differed from the reference on any run).
    for scene in [
        "bands_report_mode",
        "outline_only",
        "outline_lines_world",
        "unlit_torus",
    ] {
        let trace = format!("default.{scene}.gfxr");
        assert!(yml.contains(&format!("path: {trace}")), "{yml}");
        assert!(dir.join("good").join(&trace).is_file());
    }
    assert!(
        !yml.contains("report_blob"),
        "a smooth-shaded scene is not bit-stable"
    );

    let o = piglit(&d.name, &dir, "good", "good/traces.yml", "out-good");
    let log = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{log}{}", stderr(&o));
    assert_eq!(log.matches("Images match for").count(), 4, "{log}");

    // The same scenes with a thinner outline: the checksums of the good run no longer hold.
    let o = run(
        &d.name,
        &dir,
        toonvk,
        &[
            "conformance",
            "--traces",
            "thin",
            "--set",
            "outline.width=3",
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("is not the reference"),
        "{}",
        stderr(&o)
    );
    let o = piglit(&d.name, &dir, "thin", "good/traces.yml", "out-thin");
    let log = String::from_utf8_lossy(&o.stdout);
    assert_ne!(o.status.code(), Some(0), "{log}");
    assert!(log.contains("Images differ for"), "{log}");
}
