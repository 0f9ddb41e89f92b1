//! `toonvk twin`: the report's frame through GL 3.3 (llvmpipe, EGL) and Vulkan (lavapipe)
//! from one style, compared pixel by pixel; each known difference shown both ways.
//!
//! Tolerances (measured on this project's machines, lavapipe and llvmpipe of Mesa 22.3.6):
//! matched, the blob's report frame differs in 6 of 307,200 pixels (FLIP mean < 0.00001) and
//! the skull's in 0.004 %; the tests allow FLIP mean 0.001 and 0.05 % of pixels (the issue
//! asked for FLIP 0.01). Each difference left at GL's default must be far above that.

mod common;

use common::{ok, temp_dir, toonvk};

/// The figures of one line of `twin`'s output ("whole frame", "outline", "model pass"):
/// (FLIP mean, share of pixels that differ in %).
fn figures(stdout: &str, pass: &str) -> (f32, f32) {
    let line = stdout
        .lines()
        .find(|l| l.starts_with(pass))
        .unwrap_or_else(|| panic!("no '{pass}' line in:\n{stdout}"));
    let mean: f32 = line
        .split("FLIP mean ")
        .nth(1)
        .and_then(|r| r.split(',').next())
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("no FLIP mean in '{line}'"));
    let share: f32 = line
        .split(", ")
        .find(|p| p.ends_with("% of pixels differ"))
        .and_then(|p| p.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no share in '{line}'"));
    (mean, share)
}

/// Every "N % of pixels differ" of a line, in order.
fn shares(line: &str) -> Vec<f32> {
    line.split(" % of pixels differ")
        .filter_map(|part| part.rsplit(' ').next()?.parse().ok())
        .collect()
}

fn twin(name: &str, args: &[&str]) -> (std::path::PathBuf, String) {
    let dir = temp_dir(name);
    let mut all = vec!["twin", "--out", "out"];
    all.extend_from_slice(args);
    let o = ok(&dir, &all);
    (dir, String::from_utf8_lossy(&o.stdout).into_owned())
}

fn agrees(stdout: &str, pass: &str) {
    let (mean, share) = figures(stdout, pass);
    assert!(
        mean <= 0.001 && share <= 0.05,
        "{pass}: GL and Vulkan differ (FLIP mean {mean}, {share} % of pixels):\n{stdout}"
    );
}

fn skull() -> Option<String> {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/models/skull/skull.obj");
    if p.is_file() {
        return Some(p.to_string_lossy().into_owned());
    }
    assert!(
        std::env::var("TOONVK_REQUIRE_MODELS").is_err(),
        "TOONVK_REQUIRE_MODELS is set but {} is missing",
        p.display()
    );
    println!("skipped: no ../shared/models");
    None
}

#[test]
fn the_report_frame_agrees_between_gl_and_vulkan_on_the_blob() {
    let (dir, out) = twin("twin-blob", &[]);
    assert!(out.contains("GL:     llvmpipe"), "{out}");
    assert!(
        out.contains("OpenGL") && out.contains("Vulkan: llvmpipe"),
        "{out}"
    );
    for pass in ["model pass", "outline", "whole frame"] {
        agrees(&out, pass);
    }
    // The same verdict from `toonvk diff`, the check.
    ok(
        &dir,
        &[
            "diff",
            "out/gl.png",
            "out/vulkan.png",
            "--threshold",
            "0.01",
        ],
    );
    assert!(dir.join("out/flip.png").is_file());
}

#[test]
fn the_report_frame_agrees_on_the_skull_and_the_stencil_outline_too() {
    let Some(skull) = skull() else { return };
    let (_, lines) = twin("twin-skull", &[&skull]);
    agrees(&lines, "whole frame");
    let (dir, stencil) = twin(
        "twin-skull-stencil",
        &[&skull, "--set", "outline.method=\"stencil\""],
    );
    agrees(&stencil, "whole frame");
    agrees(&stencil, "outline");
    // The stencil outline is the silhouette alone: fewer outline pixels than the back-face
    // lines, which also draw inside the model (the eye sockets, the jaw).
    let black = |p: &std::path::Path| common::rgba(p).pixels().filter(|q| q[0] == 0).count();
    let with_stencil = black(&dir.join("out/vulkan-outline.png"));
    let (dir_lines, _) = twin("twin-skull-lines", &[&skull]);
    let with_lines = black(&dir_lines.join("out/vulkan-outline.png"));
    assert!(
        with_stencil + 200 < with_lines,
        "stencil outline {with_stencil} px, lines {with_lines} px"
    );
}

#[test]
fn the_flat_sphere_agrees_only_when_the_provoking_vertex_matches() {
    let flat = [
        "builtin:sphere:320",
        "--set",
        "shading.interpolation=\"flat\"",
    ];
    let (_, matched) = twin("twin-flat", &flat);
    agrees(&matched, "whole frame");
    let mut native = flat.to_vec();
    native.extend(["--native", "provoking-vertex"]);
    let (_, differs) = twin("twin-flat-native", &native);
    let (mean, share) = figures(&differs, "whole frame");
    assert!(
        mean > 0.05 && share > 5.0,
        "GL's last vertex against Vulkan's first: {differs}"
    );
    // Matched on the Vulkan side instead: VK_EXT_provoking_vertex's last vertex.
    native.extend(["--set", "shading.provoking_vertex=\"last\""]);
    let (_, by_vulkan) = twin("twin-flat-vulkan-last", &native);
    agrees(&by_vulkan, "whole frame");
}

#[test]
fn wide_lines_differ_unless_vulkan_draws_them_as_gl_does() {
    let (_, native) = twin("twin-lines-native", &["--native", "wide-lines"]);
    let (mean, share) = figures(&native, "outline");
    // Vulkan's strict lines are rectangles: about 10 % more outline pixels on the blob.
    assert!(mean > 0.002 && share > 0.05, "{native}");
}

#[test]
fn every_difference_is_demonstrated_both_ways() {
    let (dir, out) = twin("twin-differences", &["--differences"]);
    for d in [
        "provoking-vertex",
        "clip-depth",
        "depth-format",
        "srgb",
        "wide-lines",
    ] {
        let line = out
            .lines()
            .find(|l| l.starts_with(d))
            .unwrap_or_else(|| panic!("no {d} in:\n{out}"));
        // Native first, matched second.
        let share = shares(line)[1];
        assert!(share <= 0.05, "{d} matched: {line}");
        for f in [
            "gl-native.png",
            "vulkan-native.png",
            "gl-matched.png",
            "vulkan-matched.png",
            "flip-native.png",
        ] {
            assert!(dir.join("out").join(d).join(f).is_file(), "{d}/{f}");
        }
    }
    for (d, at_least) in [
        ("provoking-vertex", 5.0),
        ("srgb", 5.0),
        ("wide-lines", 0.05),
        ("depth-format", 0.05),
    ] {
        let line = out.lines().find(|l| l.starts_with(d)).unwrap();
        let share = shares(line)[0];
        assert!(
            share > at_least,
            "{d} at GL's default should differ: {line}"
        );
    }
}

#[test]
fn a_style_the_twin_does_not_draw_is_refused_by_name() {
    let dir = temp_dir("twin-refused");
    let o = toonvk(&dir, &["twin", "--out", "out", "--style", "gooch"]);
    assert_eq!(o.status.code(), Some(1));
    let err = common::stderr(&o);
    assert!(
        err.contains("shading.model") && err.contains("GL twin"),
        "{err}"
    );
}

/// The twin's pictures never go over an input: a texture kept as DIR/gl.png is refused,
/// named, and left as it was.
#[test]
fn the_twin_never_writes_over_an_input() {
    let dir = temp_dir("twin-input");
    std::fs::create_dir_all(dir.join("out")).unwrap();
    let texture = image::RgbaImage::from_pixel(8, 8, image::Rgba([200, 100, 50, 255]));
    texture.save(dir.join("out/gl.png")).unwrap();
    let before = std::fs::read(dir.join("out/gl.png")).unwrap();
    let o = toonvk(&dir, &["twin", "--out", "out", "--texture", "out/gl.png"]);
    assert_eq!(o.status.code(), Some(1));
    let err = common::stderr(&o);
    assert!(
        err.contains("refusing to write") && err.contains("gl.png"),
        "{err}"
    );
    assert_eq!(std::fs::read(dir.join("out/gl.png")).unwrap(), before);
}
