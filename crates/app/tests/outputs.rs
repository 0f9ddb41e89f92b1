//! What `render` writes: transparent PNG (alpha 0 exactly where nothing is drawn), PNG on
//! standard output, JPEG, turntables as numbered files and as one animated GIF, and several
//! models in one run.

mod common;

use std::process::Command;

use common::{ok, rgba, temp_dir};

#[test]
fn transparent_png_is_clear_exactly_outside_the_drawing() {
    let dir = temp_dir("transparent");
    // Contours on, so that lines away from the silhouette count too. A background colour
    // no pixel of the model has marks, in the opaque picture, where nothing is drawn.
    let common = [
        "render",
        "builtin:blob:6000",
        "--size",
        "240x180",
        "--lines",
        "contours,suggestive",
        "--line-method",
        "segments",
        "--msaa",
        "4",
        // Coloured ink: premultiplied black would look right even without un-premultiplying.
        "--set",
        "outline.color=[0.9, 0.1, 0.6, 1.0]",
        "--set",
        "lines.color=[0.1, 0.3, 0.9]",
    ];
    let mut opaque = common.to_vec();
    opaque.extend(["--background", "#00ff00", "-o", "opaque.png"]);
    ok(&dir, &opaque);
    // The same without lines: where the two differ, segments were drawn. An opaque
    // picture lays segments down as ink (overlaps at joins darken once), a transparent one
    // blends them "over" (its alpha is the coverage), so only there the colours may differ.
    let mut bare = common.to_vec();
    bare[5] = "none";
    bare.extend(["--background", "#00ff00", "-o", "bare.png"]);
    ok(&dir, &bare);
    let lines_free = rgba(&dir.join("bare.png"));
    let mut clear = common.to_vec();
    clear.extend([
        "--background",
        "#00ff00",
        "--transparent",
        "-o",
        "clear.png",
    ]);
    ok(&dir, &clear);
    let (o, t) = (rgba(&dir.join("opaque.png")), rgba(&dir.join("clear.png")));
    let (mut empty, mut covered) = (0, 0);
    for ((p, q), b) in o.pixels().zip(t.pixels()).zip(lines_free.pixels()) {
        if p.0 == [0, 255, 0, 255] {
            assert_eq!(q.0[3], 0, "alpha must be 0 where nothing is drawn");
            empty += 1;
        } else {
            assert!(
                q.0[3] > 0,
                "alpha must be above 0 where the model or a line is"
            );
            covered += 1;
            if q.0[3] == 255 && p == b {
                // Within rounding: alpha 254.6 stores as 255 and shows a trace of green.
                let close = (0..3).all(|k| p.0[k].abs_diff(q.0[k]) <= 2);
                assert!(close, "fully covered pixels keep their colour: {p:?} {q:?}");
            }
        }
    }
    assert!(
        empty > 1000 && covered > 1000,
        "{empty} empty, {covered} covered"
    );
    // Edges are partly covered (4 samples), not cut out, and their colour is straight
    // alpha: composited over the green background (in linear light) they give the opaque
    // picture's pixel.
    let lin = |c: u8| {
        let c = c as f32 / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    let enc = |c: f32| {
        let c = if c <= 0.0031308 {
            c * 12.92
        } else {
            1.055 * c.powf(1.0 / 2.4) - 0.055
        };
        (c * 255.0).round() as i32
    };
    let mut partial = 0;
    for ((p, q), b) in o.pixels().zip(t.pixels()).zip(lines_free.pixels()) {
        let a = q.0[3] as f32 / 255.0;
        if q.0[3] == 0 || q.0[3] == 255 || p != b {
            continue;
        }
        partial += 1;
        let green = [0.0, 1.0, 0.0];
        for (k, g) in green.iter().enumerate() {
            let over = enc(lin(q.0[k]) * a + g * (1.0 - a));
            assert!(
                (over - p.0[k] as i32).abs() <= 4,
                "an edge pixel over the background: {q:?} over green is not {p:?}"
            );
        }
    }
    assert!(partial > 100, "{partial} partly covered pixels");
    println!("{empty} clear, {covered} covered ({partial} partly)");
}

#[test]
fn stdout_jpeg_and_several_models() {
    let dir = temp_dir("outputs");
    ok(&dir, &["render", "--size", "160x120", "-o", "file.png"]);
    let o = Command::new(env!("CARGO_BIN_EXE_toonvk"))
        .args(["render", "--size", "160x120", "-o", "-"])
        .current_dir(&dir)
        .env("TOONVK_VALIDATE", "1")
        .env("TOONVK_DEVICE", "driver:lavapipe")
        .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", common::stderr(&o));
    let from_stdout = image::load_from_memory(&o.stdout).expect("stdout is a PNG");
    assert_eq!(from_stdout.to_rgba8(), rgba(&dir.join("file.png")));
    assert!(common::stderr(&o).contains("wrote standard output"));

    ok(&dir, &["render", "--size", "160x120", "-o", "file.jpg"]);
    let jpeg = rgba(&dir.join("file.jpg"));
    assert_eq!(jpeg.dimensions(), (160, 120));
    let mean = common::flip_mean(&jpeg, &rgba(&dir.join("file.png")));
    assert!(mean < 0.05, "the JPEG is the picture: FLIP {mean}");

    std::fs::create_dir_all(dir.join("out")).unwrap();
    let o = ok(
        &dir,
        &[
            "render",
            "builtin:torus:2000",
            "builtin:cube",
            "--size",
            "64x48",
            "-o",
            "out/{name}.png",
        ],
    );
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("out/torus.png") && text.contains("out/cube.png"),
        "{text}"
    );
    assert_ne!(
        rgba(&dir.join("out/torus.png")),
        rgba(&dir.join("out/cube.png"))
    );
}

#[test]
fn a_turntable_turns_once_around() {
    let dir = temp_dir("turntable");
    let model = "builtin:blob:4000";
    ok(
        &dir,
        &["render", model, "--size", "120x90", "-o", "plain.png"],
    );
    ok(
        &dir,
        &[
            "render",
            model,
            "--size",
            "120x90",
            "--turntable",
            "12",
            "-o",
            "turn-{frame}.png",
        ],
    );
    let frames: Vec<image::RgbaImage> = (0..12)
        .map(|i| rgba(&dir.join(format!("turn-{i:02}.png"))))
        .collect();
    assert_eq!(
        frames[0],
        rgba(&dir.join("plain.png")),
        "frame 0 is the plain render"
    );
    for i in 0..12 {
        for j in i + 1..12 {
            assert_ne!(frames[i], frames[j], "frames {i} and {j} are the same");
        }
    }
    assert!(!dir.join("turn-12.png").exists());

    // The same turntable as one animated GIF.
    ok(
        &dir,
        &[
            "render",
            model,
            "--size",
            "120x90",
            "--turntable",
            "12",
            "-o",
            "turn.gif",
        ],
    );
    use image::AnimationDecoder;
    let file = std::io::BufReader::new(std::fs::File::open(dir.join("turn.gif")).unwrap());
    let gif: Vec<image::Frame> = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(gif.len(), 12);
    // GIF has 256 colours a frame: close to the PNG frame, not equal.
    let mean = common::flip_mean(gif[0].buffer(), &frames[0]);
    assert!(mean < 0.05, "GIF frame 0 is the first frame: FLIP {mean}");
}

#[test]
fn colours_in_srgb_hex_in_style_files_and_sets() {
    let dir = temp_dir("hex-colours");
    std::fs::write(dir.join("s.toml"), "background = \"#e6e6ff\"\n").unwrap();
    ok(
        &dir,
        &[
            "render", "--style", "s.toml", "--size", "64x48", "-o", "file.png",
        ],
    );
    ok(
        &dir,
        &[
            "render",
            "--set",
            "background=#e6e6ff",
            "--size",
            "64x48",
            "-o",
            "set.png",
        ],
    );
    ok(
        &dir,
        &[
            "render",
            "--background",
            "#e6e6ff",
            "--size",
            "64x48",
            "-o",
            "flag.png",
        ],
    );
    for f in ["file.png", "set.png", "flag.png"] {
        assert_eq!(
            rgba(&dir.join(f)).get_pixel(0, 0).0,
            [230, 230, 255, 255],
            "{f}"
        );
    }
}

#[test]
fn diff_and_render_reference_compare_with_flip() {
    let dir = temp_dir("diff");
    ok(&dir, &["render", "--size", "120x90", "-o", "a.png"]);
    ok(
        &dir,
        &["render", "--size", "120x90", "--bands", "2", "-o", "b.png"],
    );
    // The same picture: mean 0, exit 0.
    let o = ok(&dir, &["diff", "a.png", "a.png"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("FLIP mean 0.0000"));
    // Different: exit 1, the heat map written, the figures printed.
    let o = common::toonvk(&dir, &["diff", "a.png", "b.png", "-o", "heat.png"]);
    assert_eq!(o.status.code(), Some(1), "{}", common::stderr(&o));
    assert!(common::stderr(&o).contains("above the threshold 0.02"));
    assert_eq!(rgba(&dir.join("heat.png")).dimensions(), (120, 90));
    // A loose threshold passes the same pair.
    ok(&dir, &["diff", "a.png", "b.png", "--threshold", "0.5"]);
    // render --reference: the same render passes, another fails with its heat map beside it.
    ok(
        &dir,
        &[
            "render",
            "--size",
            "120x90",
            "--reference",
            "a.png",
            "-o",
            "c.png",
        ],
    );
    let o = common::toonvk(
        &dir,
        &[
            "render",
            "--size",
            "120x90",
            "--bands",
            "2",
            "--reference",
            "a.png",
            "-o",
            "d.png",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(dir.join("d.diff.png").exists());
    let o = common::toonvk(&dir, &["diff", "a.png", "missing.png"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(common::stderr(&o).contains("missing.png"));
}

/// `-o FILE.svg` writes the line drawing alone, `--svg FILE` beside the picture (also for
/// a multisampled picture, whose lines come from a single-sample frame), and bad
/// combinations are usage errors before any work.
#[test]
fn svg_output_alone_and_beside_the_picture() {
    let dir = temp_dir("svg");
    let base = [
        "render",
        "builtin:torus:4000",
        "--style",
        "ink",
        "--size",
        "200x150",
    ];
    let mut alone = base.to_vec();
    alone.extend(["-o", "lines.svg"]);
    ok(&dir, &alone);
    let mut beside = base.to_vec();
    beside.extend(["--msaa", "4", "--svg", "beside.svg", "-o", "picture.png"]);
    ok(&dir, &beside);
    assert!(dir.join("picture.png").exists());
    for name in ["lines.svg", "beside.svg"] {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
        let ids: Vec<&str> = doc
            .root_element()
            .children()
            .filter(|n| n.has_tag_name("g"))
            .filter_map(|n| n.attribute("id"))
            .collect();
        assert_eq!(ids, ["outline", "contours", "suggestive"], "{name}");
        let paths = doc.descendants().filter(|n| n.has_tag_name("path")).count();
        assert!(paths >= 3, "{name}: {paths} paths");
    }
    let lines = |a: &std::path::Path, b: &std::path::Path| {
        std::fs::read_to_string(a).unwrap() == std::fs::read_to_string(b).unwrap()
    };
    assert!(
        lines(&dir.join("lines.svg"), &dir.join("beside.svg")),
        "the same lines either way"
    );
    // A turntable writes one SVG per frame.
    let mut turn = base.to_vec();
    turn.extend([
        "--turntable",
        "3",
        "-o",
        "t-{frame}.png",
        "--svg",
        "t-{frame}.svg",
    ]);
    ok(&dir, &turn);
    for f in 0..3 {
        assert!(dir.join(format!("t-{f}.svg")).exists());
    }
    for (args, needle) in [
        (vec!["--svg", "x.png"], "x.png"),
        (vec!["-o", "a.svg", "--svg", "b.svg"], "already SVG"),
        (
            vec!["--turntable", "3", "-o", "t{frame}.png", "--svg", "t.svg"],
            "{frame}",
        ),
        (vec!["-o", "a.svg", "--reference", "r.png"], "--reference"),
    ] {
        let mut a = base.to_vec();
        a.extend(args);
        let o = Command::new(env!("CARGO_BIN_EXE_toonvk"))
            .args(&a)
            .current_dir(&dir)
            .env("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1")
            .output()
            .unwrap();
        let err = common::stderr(&o);
        assert!(!o.status.success() && err.contains(needle), "{a:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
