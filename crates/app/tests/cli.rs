//! The `toonvk` binary end to end: default render, determinism across processes, devices,
//! and bad input (clear one-line errors naming the file, non-zero exit, never a panic).
//! Every run has `TOONVK_VALIDATE=1`, so a validation message fails it (exit 3), and picks
//! lavapipe by driver id.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn toonvk(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_toonvk"))
        .args(args)
        .current_dir(dir)
        .env("TOONVK_VALIDATE", "1")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .env_remove("RUST_LOG")
        .output()
        .expect("run toonvk")
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("toonvk-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The command failed cleanly: non-zero, one `error:` line naming `needle`, no panic.
fn assert_clean_error(o: &Output, needle: &str) {
    let err = stderr(o);
    assert!(!o.status.success(), "expected failure, stderr: {err}");
    assert_ne!(o.status.code(), Some(101), "panicked: {err}");
    assert!(!err.contains("panicked"), "panicked: {err}");
    let errors: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
    assert_eq!(errors.len(), 1, "one error line expected: {err}");
    assert!(
        errors[0].contains(needle),
        "error should name '{needle}': {err}"
    );
}

#[test]
fn no_arguments_renders_the_default_model() {
    let dir = temp_dir("default");
    let o = toonvk(&dir, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(dir.join("toon.png"))
        .expect("toon.png")
        .to_rgba8();
    assert_eq!(img.dimensions(), (1280, 720));
    // Not blank: some outline-black and some non-white pixels.
    assert!(img.pixels().any(|p| p[0] < 30 && p[1] < 30 && p[2] < 30));
    assert!(img.pixels().filter(|p| p[0] < 235).count() > 10_000);
}

#[test]
fn two_processes_write_identical_bytes() {
    let dir = temp_dir("determinism");
    let args = |out: &'static str| {
        vec![
            "render",
            "builtin:blob:20000",
            "--size",
            "400x300",
            "-o",
            out,
        ]
    };
    assert!(toonvk(&dir, &args("a.png")).status.success());
    assert!(toonvk(&dir, &args("b.png")).status.success());
    let a = std::fs::read(dir.join("a.png")).unwrap();
    let b = std::fs::read(dir.join("b.png")).unwrap();
    assert!(a == b, "two processes rendered different bytes");
}

#[test]
fn options_change_the_picture() {
    let dir = temp_dir("options");
    let base = ["render", "builtin:sphere:5000", "--size", "200x200"];
    let run = |extra: &[&str], out: &str| {
        let mut a: Vec<&str> = base.to_vec();
        a.extend_from_slice(extra);
        a.extend_from_slice(&["-o", out]);
        let o = toonvk(&dir, &a);
        assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
        image::open(dir.join(out)).unwrap().to_rgba8()
    };
    let plain = run(&[], "plain.png");
    let dark = |img: &image::RgbaImage| img.pixels().filter(|p| p[0] < 30).count();
    assert!(dark(&run(&["--no-outline"], "noline.png")) < dark(&plain) / 4);
    assert!(dark(&run(&["--outline-width", "9"], "wide.png")) > dark(&plain));
    let bg = run(&["--background", "0,0,1"], "blue.png");
    assert_eq!(bg.get_pixel(0, 0).0, [0, 0, 255, 255]);
    let small = run(&["--camera", "0,0,20"], "far.png");
    assert!(
        small.pixels().filter(|p| p[2] < 235).count()
            < plain.pixels().filter(|p| p[2] < 235).count()
    );
}

#[test]
fn devices_lists_lavapipe_and_the_pick() {
    let o = toonvk(&temp_dir("devices"), &["devices"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        out.contains("llvmpipe") && out.contains("wideLines") && out.contains("lineWidthRange"),
        "{out}"
    );
    assert!(out.contains("picked: ["), "{out}");
}

#[test]
fn passes_prints_the_outline_state() {
    let o = toonvk(&temp_dir("passes"), &["passes"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        out.contains("polygonMode  = LINE") && out.contains("cullMode     = FRONT"),
        "{out}"
    );
    assert!(
        out.contains("vkCmdSetLineWidth") && out.contains("vkCmdSetDepthBias"),
        "{out}"
    );
}

#[test]
fn missing_file() {
    let o = toonvk(&temp_dir("missing"), &["render", "nothere.obj"]);
    assert_clean_error(&o, "nothere.obj");
}

#[test]
fn unparsable_obj_names_file_and_line() {
    let dir = temp_dir("unparsable");
    std::fs::write(
        dir.join("bad.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 one 0\nf 1 2 3\n",
    )
    .unwrap();
    let o = toonvk(&dir, &["render", "bad.obj"]);
    assert_clean_error(&o, "bad.obj:3:");
}

#[test]
fn face_index_out_of_range() {
    let dir = temp_dir("range");
    std::fs::write(
        dir.join("range.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
    )
    .unwrap();
    let o = toonvk(&dir, &["render", "range.obj"]);
    assert_clean_error(&o, "range.obj:4:");
}

#[test]
fn empty_mesh() {
    let dir = temp_dir("empty");
    std::fs::write(dir.join("empty.obj"), "# no faces\n").unwrap();
    let o = toonvk(&dir, &["render", "empty.obj"]);
    assert_clean_error(&o, "empty.obj");
}

#[test]
fn binary_garbage_is_an_error_not_a_panic() {
    let dir = temp_dir("garbage");
    let bytes: Vec<u8> = (0..4096u32)
        .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    std::fs::write(dir.join("garbage.obj"), bytes).unwrap();
    let o = toonvk(&dir, &["render", "garbage.obj"]);
    assert_clean_error(&o, "garbage.obj");
}

#[test]
fn missing_mtl_and_texture_warn_and_render() {
    let dir = temp_dir("fallback");
    std::fs::write(dir.join("m.mtl"), "newmtl a\nKd 1 0 0\nmap_Kd gone.png\n").unwrap();
    std::fs::write(
        dir.join("m.obj"),
        "mtllib m.mtl\nmtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n",
    )
    .unwrap();
    let o = toonvk(&dir, &["render", "m.obj", "--size", "64x64"]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("gone.png") && err.contains("gone.mtl"),
        "warnings expected: {err}"
    );
}

#[test]
fn bad_options_are_clear_errors() {
    let dir = temp_dir("options-bad");
    for (args, needle) in [
        (vec!["render", "--size", "0x0"], "1 to 16384"),
        (vec!["render", "--camera", "1"], "YAW,PITCH"),
        (vec!["render", "--light", "sun:1,2,3"], "dir:X,Y,Z"),
        (vec!["render", "--bands", "1000"], "bands"),
        (vec!["render", "builtin:teapot"], "teapot"),
        (vec!["render", "--device", "no-such-gpu"], "no-such-gpu"),
    ] {
        let o = toonvk(&dir, &args);
        assert!(!o.status.success(), "{args:?} should fail");
        assert_ne!(
            o.status.code(),
            Some(101),
            "{args:?} panicked: {}",
            stderr(&o)
        );
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn no_vulkan_driver_is_a_clear_error() {
    let dir = temp_dir("nodriver");
    let o = Command::new(env!("CARGO_BIN_EXE_toonvk"))
        .args(["render", "builtin:cube", "--size", "32x32"])
        .current_dir(&dir)
        .env("VK_DRIVER_FILES", "/nonexistent/icd.json")
        .env("VK_ICD_FILENAMES", "/nonexistent/icd.json")
        .env_remove("TOONVK_DEVICE")
        .output()
        .unwrap();
    assert_clean_error(&o, "no Vulkan device");
}
