//! The `toonvk` binary end to end: default render, determinism across processes, devices,
//! and bad input (clear one-line errors naming the file, non-zero exit, never a panic).
//! Every run has `TOONVK_VALIDATE=1`, so a validation message fails it (exit 3), and picks
//! lavapipe by driver id.

use std::process::{Command, Output};

mod common;

use common::{stderr, temp_dir, toonvk};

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
    // sRGB, as colour pickers give it: 0.5 is pixel 127.5 (188 if it were linear), #ff8800
    // is (255, 136, 0).
    let grey = run(&["--background", "0.5,0.5,0.5"], "grey.png");
    let g = grey.get_pixel(0, 0).0;
    assert!(
        (127..=128).contains(&g[0]) && g[0] == g[1] && g[1] == g[2],
        "{g:?}"
    );
    let orange = run(&["--background", "#ff8800"], "orange.png");
    assert_eq!(orange.get_pixel(0, 0).0, [255, 136, 0, 255]);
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
    // Dynamic state as recorded, not placeholder zeros; NONE printed; compute pipelines too.
    assert!(
        out.contains("recorded                   = vkCmdSetLineWidth(5)")
            && out.contains(
                "recorded                   = vkCmdSetDepthBias(constant 8, clamp 0, slope 4)"
            ),
        "{out}"
    );
    assert!(
        !out.contains("constant 0 slope 0 clamp 0 (dynamic"),
        "{out}"
    );
    assert!(out.contains("cullMode     = NONE"), "{out}");
    assert!(
        out.contains("compute pipeline 'lines extraction") && out.contains("vkCmdDispatch("),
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

/// Values the option parser checks are usage errors: exit 2, naming the option the user
/// typed; negative numbers are values, not options.
#[test]
fn usage_errors_exit_2_and_negative_values_are_accepted() {
    let dir = temp_dir("usage");
    for (args, option) in [
        (vec!["render", "--camera", "30"], "--camera"),
        (vec!["render", "--camera", "a,b"], "--camera"),
        (vec!["render", "--fov", "0"], "--fov"),
        (vec!["render", "--fov", "nan"], "--fov"),
        (vec!["render", "--light", "dir:0,0,0"], "--light"),
        (vec!["render", "--light", "point:1,2"], "--light"),
    ] {
        let o = toonvk(&dir, &args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(option), "{args:?} should name {option}: {err}");
    }
    let o = toonvk(
        &dir,
        &[
            "render", "--camera", "-30,-10", "--size", "32x32", "-o", "neg.png",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = toonvk(
        &dir,
        &[
            "render",
            "--camera=-30,-10",
            "--size",
            "32x32",
            "-o",
            "eq.png",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    // The same camera as the `=` form, which always worked.
    assert_eq!(
        std::fs::read(dir.join("neg.png")).unwrap(),
        std::fs::read(dir.join("eq.png")).unwrap()
    );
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

#[test]
fn sheet_writes_labelled_tiles() {
    let dir = temp_dir("sheet");
    let o = toonvk(
        &dir,
        &[
            "sheet",
            "bands",
            "builtin:sphere:5000",
            "--tile",
            "160x120",
            "-o",
            "bands.png",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(dir.join("bands.png")).unwrap().to_rgba8();
    // 6 tiles, 3 per row, each with a 28-px label strip.
    assert_eq!(img.dimensions(), (3 * 160, 2 * (120 + 28)));
    // The label strips hold black text pixels.
    let label_row = 120 + 14;
    assert!(
        (0..480).any(|x| img.get_pixel(x, label_row).0[0] == 0),
        "no label text"
    );
    for kind in ["stages", "lights", "styles"] {
        let o = toonvk(
            &dir,
            &[
                "sheet",
                kind,
                "builtin:sphere:2000",
                "--tile",
                "96x72",
                "-o",
                "s.png",
            ],
        );
        assert!(o.status.success(), "{kind}: {}", stderr(&o));
    }
    // A textures sheet needs a texture.
    let o = toonvk(&dir, &["sheet", "textures", "builtin:sphere:2000"]);
    assert_clean_error(&o, "--texture");
}

#[test]
fn style_prints_every_key_and_style_files_are_checked() {
    let dir = temp_dir("style");
    let o = toonvk(&dir, &["style", "report"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success());
    for key in [
        "[bands]",
        "count = 4",
        "[terminator]",
        "high = 0.16",
        "[outline]",
        "width = 5.0",
        "[gooch]",
        "[tf2]",
        "[mtoon]",
        "[texture]",
        "[rim]",
    ] {
        assert!(out.contains(key), "missing {key} in:\n{out}");
    }
    std::fs::write(dir.join("mine.toml"), &*out).unwrap();
    let o = toonvk(
        &dir,
        &[
            "render",
            "builtin:cube",
            "--style",
            "mine.toml",
            "--size",
            "64x64",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::write(dir.join("bad.toml"), "[outline]\nwidht = 3\n").unwrap();
    let o = toonvk(&dir, &["render", "builtin:cube", "--style", "bad.toml"]);
    assert_clean_error(&o, "widht");
    let o = toonvk(
        &dir,
        &["render", "builtin:cube", "--set", "bands.count=lots"],
    );
    assert_clean_error(&o, "bands.count");
}

#[test]
fn flat_interpolation_changes_a_coarse_sphere() {
    let dir = temp_dir("flat");
    let args = |extra: &'static str, out: &'static str| {
        vec![
            "render",
            "builtin:sphere:200",
            "--size",
            "128x128",
            "--bands",
            "0",
            "--no-outline",
            "--set",
            "lighting.ambient=[0.0, 0.0, 0.0]",
            "--set",
            "lighting.specular=[0.0, 0.0, 0.0]",
            "--set",
            "terminator.enabled=false",
            "--set",
            extra,
            "-o",
            out,
        ]
    };
    assert!(
        toonvk(&dir, &args("shading.interpolation=smooth", "smooth.png"))
            .status
            .success()
    );
    assert!(
        toonvk(&dir, &args("shading.interpolation=flat", "flat.png"))
            .status
            .success()
    );
    // Fraction of horizontally adjacent object pixels with equal colour: flat faces are
    // uniform, smooth shading changes from pixel to pixel.
    let uniform = |f: &str| {
        let img = image::open(dir.join(f)).unwrap().to_rgba8();
        let (mut same, mut pairs) = (0, 0);
        for y in 0..128 {
            for x in 0..127 {
                let (a, b) = (img.get_pixel(x, y).0, img.get_pixel(x + 1, y).0);
                if a[0] < 250 && b[0] < 250 {
                    pairs += 1;
                    same += (a == b) as u32;
                }
            }
        }
        same as f32 / pairs.max(1) as f32
    };
    let (flat, smooth) = (uniform("flat.png"), uniform("smooth.png"));
    assert!(flat > smooth + 0.2, "flat {flat} vs smooth {smooth}");
}

#[test]
fn line_and_outline_flags() {
    let dir = temp_dir("lineflags");
    for method in ["band", "segments", "report"] {
        let o = toonvk(
            &dir,
            &[
                "render",
                "builtin:torus:5000",
                "--size",
                "160x120",
                "--lines",
                "contours,suggestive",
                "--line-method",
                method,
                "--line-width",
                "3",
                "-o",
                "l.png",
            ],
        );
        assert!(o.status.success(), "{method}: {}", stderr(&o));
    }
    for (mode, method) in [("px", "hull"), ("world", "lines"), ("world", "hull")] {
        let o = toonvk(
            &dir,
            &[
                "render",
                "builtin:torus:5000",
                "--size",
                "160x120",
                "--outline-method",
                method,
                "--outline-width-mode",
                mode,
                "-o",
                "o.png",
            ],
        );
        assert!(o.status.success(), "{method} {mode}: {}", stderr(&o));
    }
    let o = toonvk(&dir, &["render", "--lines", "ridges,wrinkles"]);
    assert_clean_error(&o, "wrinkles");
    let o = toonvk(
        &dir,
        &[
            "render",
            "builtin:torus:2000",
            "--size",
            "96x64",
            "--lines",
            "all",
            "-o",
            "all.png",
        ],
    );
    assert!(o.status.success(), "--lines all: {}", stderr(&o));
    let o = toonvk(&dir, &["render", "--line-method", "magic"]);
    assert_clean_error(&o, "magic");
    let o = toonvk(&dir, &["render", "--outline-method", "glow"]);
    assert_clean_error(&o, "glow");
}

#[test]
fn bench_reports_medians_and_ratios() {
    let dir = temp_dir("bench");
    let o = toonvk(
        &dir,
        &[
            "bench",
            // Culled from 5000 faces (outline.cull_min_faces).
            "builtin:torus:6000",
            "--size",
            "96x64",
            "--frames",
            "3",
            "--floor",
            "--json",
            "b.json",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("model pass only")
            && out.contains("segment lines")
            && out.contains("x1.00 of the model pass")
            && out.contains("of the floor")
            && out.contains("per pass (split rendering, ms)")
            && out.contains("memory: GPU"),
        "{out}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("b.json")).unwrap()).unwrap();
    for key in [
        "model",
        "triangles",
        "size",
        "samples",
        "device",
        "driver",
        "frames",
        "load",
        "floor",
        "results",
        "memory",
        "scale",
    ] {
        assert!(!json[key].is_null(), "no '{key}' in {json}");
    }
    for key in [
        "gpu_allocated_bytes",
        "gpu_reserved_bytes",
        "host_heap_peak_bytes",
        "peak_resident_bytes",
    ] {
        assert!(
            json["memory"][key].as_u64().is_some(),
            "memory.{key} in {json}"
        );
    }
    let results = json["results"].as_array().unwrap();
    assert_eq!(results.len(), 8, "{json}");
    // The report's back-face lines are culled on lavapipe (one sample): how many faces
    // were kept is reported; the configuration with every face has no count.
    let kept = &results[1]["outline_faces_kept"];
    assert_eq!(results[1]["config"], "model + outline (back-face lines)");
    let (k, n) = (
        kept["kept"].as_u64().unwrap(),
        kept["faces"].as_u64().unwrap(),
    );
    assert!(k <= n && n == json["triangles"].as_u64().unwrap(), "{kept}");
    assert!(results[2]["outline_faces_kept"].is_null(), "{}", results[2]);
    // The culling's measure: the faces whose lines show are among those in front of the
    // model, which are among those kept; each efficiency is the ratio it names.
    let r = &results[1];
    let shown = r["outline_faces_shown"].as_u64().unwrap();
    let unoccluded = r["outline_faces_unoccluded"].as_u64().unwrap();
    assert!(
        0 < shown && shown <= unoccluded && unoccluded <= k,
        "shown {shown}, in front of the model {unoccluded}, kept {k}: {r}"
    );
    let ratio = |key: &str| r[key].as_f64().unwrap();
    assert!((ratio("outline_cull_efficiency") - shown as f64 / k as f64).abs() < 1e-9);
    assert!(
        (ratio("outline_cull_efficiency_bound") - shown as f64 / unoccluded as f64).abs() < 1e-9
    );
    for r in results.iter().chain([&json["floor"]]) {
        for stat in ["gpu_ms", "cpu_ms", "wall_ms"] {
            let (m, p) = (
                r[stat]["median"].as_f64().unwrap(),
                r[stat]["p95"].as_f64().unwrap(),
            );
            assert!(m > 0.0 && p >= m, "{stat} of {r}");
        }
        assert!(r["fps"].as_f64().unwrap() > 0.0, "{r}");
        assert!(r["ratio_to_floor"].as_f64().unwrap() > 0.0, "{r}");
        let passes = r["passes_split_ms"].as_object().unwrap();
        let names: Vec<&str> = passes.keys().map(|k| k.as_str()).collect();
        assert_eq!(
            names,
            [
                "line drawing",
                "line extraction",
                "model",
                "outline",
                "outline culling"
            ],
            "{r}"
        );
    }
    assert_eq!(results[0]["ratio_to_model_pass"].as_f64(), Some(1.0));
}

#[test]
fn bench_checks_its_arguments_before_measuring() {
    let dir = temp_dir("bench-args");
    let o = toonvk(&dir, &["bench", "--frames", "0"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--frames"), "{}", stderr(&o));
    let o = toonvk(
        &dir,
        &["bench", "builtin:cube", "--json", "/nonexistent/dir/b.json"],
    );
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("/nonexistent/dir/b.json")
            && !String::from_utf8_lossy(&o.stdout).contains("model pass only"),
        "{e}"
    );
    let o = toonvk(&dir, &["render", "--msaa", "3", "-o", "m.png"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("3 MSAA samples"), "{}", stderr(&o));
    let o = toonvk(&dir, &["render", "--msaa", "64", "-o", "m.png"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("supports 1, 4"), "{}", stderr(&o));
    assert!(!dir.join("m.png").exists());
}

/// Without a display the viewer says so in one line, without winit's source paths.
#[test]
fn view_without_a_display_is_one_clear_line() {
    let dir = temp_dir("nodisplay");
    let o = Command::new(env!("CARGO_BIN_EXE_toonvk"))
        .arg("view")
        .current_dir(&dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .output()
        .unwrap();
    assert_clean_error(&o, "cannot open a window");
    let err = stderr(&o);
    assert!(!err.contains(".rs:") && !err.contains(".cargo"), "{err}");
}

/// The conventions of a command-line tool: --version names the build's revision, shell
/// completions and a man page generate, -q silences warnings and -v adds information,
/// --validate is the flag form of TOONVK_VALIDATE.
#[test]
fn version_completions_man_page_and_verbosity() {
    let dir = temp_dir("conventions");
    let out = |o: &Output| String::from_utf8_lossy(&o.stdout).into_owned();
    let o = toonvk(&dir, &["--version"]);
    assert!(o.status.success());
    let v = out(&o);
    assert!(
        v.starts_with("toonvk 0.") && v.contains('(') && v.contains(')'),
        "{v}"
    );
    for shell in ["bash", "zsh", "fish"] {
        let o = toonvk(&dir, &["completions", shell]);
        assert!(o.status.success() && out(&o).contains("toonvk"), "{shell}");
    }
    let o = toonvk(&dir, &["man"]);
    assert!(o.status.success() && out(&o).contains(".TH toonvk 1"));
    std::fs::write(
        dir.join("w.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n",
    )
    .unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["render", "w.obj", "--size", "32x32", "-o", "w.png"];
        args.extend_from_slice(extra);
        let o = toonvk(&dir, &args);
        assert!(o.status.success(), "{}", stderr(&o));
        stderr(&o)
    };
    assert!(run(&[]).contains("w.obj:5: face 'f 1 2'"));
    assert!(!run(&["-q"]).contains("WARN"));
    assert!(run(&["-v"]).contains("INFO"));
    // --validate without the variable: a validation message would exit 3.
    let o = Command::new(env!("CARGO_BIN_EXE_toonvk"))
        .args(["render", "--validate", "--size", "32x32", "-o", "v.png"])
        .current_dir(&dir)
        .env_remove("TOONVK_VALIDATE")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .env("RUST_LOG", "info")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("validation"), "{}", stderr(&o));
}
