//! `toonvk explain` on lavapipe: every GL call of the report's pipeline has its Vulkan
//! counterpart and live value; changing a pass's state changes what it prints; the
//! committed `docs/gl-to-vulkan.md` is what the code produces.

mod common;

use common::{ok, stderr, temp_dir, toonvk};
use serde_json::Value;

fn explain(args: &[&str]) -> Value {
    let dir = temp_dir("explain");
    let mut a = vec!["explain", "--format", "json"];
    a.extend(args);
    let o = ok(&dir, &a);
    serde_json::from_slice(&o.stdout).expect("JSON")
}

/// The value of the mapping whose GL side contains `gl` (in pass `pass`), and its Vulkan side.
fn mapping(e: &Value, pass: &str, gl: &str) -> (String, String) {
    let p = e["passes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == pass)
        .unwrap_or_else(|| panic!("no pass {pass}"));
    let m = p["mappings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["gl"].as_str().unwrap().contains(gl))
        .unwrap_or_else(|| panic!("{pass}: no mapping for {gl}"));
    (
        m["vulkan"].as_str().unwrap().to_owned(),
        m["value"].as_str().unwrap().to_owned(),
    )
}

#[test]
fn every_gl_call_of_the_report_has_its_vulkan_state_and_value() {
    let e = explain(&[]);
    for (pass, gl, vulkan, value) in [
        ("outline", "glCullFace(GL_FRONT)", "cullMode", "FRONT"),
        (
            "outline",
            "glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)",
            "fillModeNonSolid",
            "LINE; fillModeNonSolid: present",
        ),
        ("outline", "glLineWidth(5)", "wideLines", "recorded: 5"),
        (
            "outline",
            "glPolygonOffset",
            "vkCmdSetDepthBias",
            "constant 8, clamp 0, slope 4",
        ),
        (
            "outline",
            "glDepthFunc(GL_LESS)",
            "depthCompareOp",
            "depthCompareOp = LESS",
        ),
        (
            "model",
            "glDisable(GL_CULL_FACE)",
            "vkCmdSetCullMode",
            "recorded: BACK",
        ),
        ("model", "glShadeModel", "FLAT", "FLAT = 0"),
        ("model", "glUniform3fv", "uniform buffer", "set 0"),
        (
            "model",
            "glUniform4fv(u_diffuse",
            "vkCmdPushConstants",
            "32 bytes",
        ),
        (
            "model",
            "glBindTexture",
            "combined image sampler",
            "TEXTURE = 0",
        ),
        (
            "model",
            "glGenerateMipmap",
            "vkCmdBlitImage",
            "samplerAnisotropy",
        ),
        (
            "model",
            "glDrawElements",
            "vkCmdDrawIndexed",
            "indices from 0",
        ),
        (
            "frame",
            "glClear(GL_COLOR_BUFFER_BIT",
            "loadOp = CLEAR",
            "CLEAR to (1, 1, 1, 1)",
        ),
        (
            "frame",
            "glBindFramebuffer",
            "vkCmdBeginRendering",
            "D32_SFLOAT",
        ),
        (
            "frame",
            "glBlitFramebuffer",
            "resolveMode = AVERAGE",
            "1 sample",
        ),
        (
            "frame",
            "glEnable(GL_FRAMEBUFFER_SRGB)",
            "_SRGB",
            "R8G8B8A8_SRGB",
        ),
        ("frame", "glViewport", "negative height", "height -480"),
        (
            "readback",
            "glReadPixels",
            "vkCmdCopyImageToBuffer",
            "optimalBufferCopyRowPitchAlignment",
        ),
    ] {
        let (v, val) = mapping(&e, pass, gl);
        assert!(
            v.contains(vulkan),
            "{pass} {gl}: Vulkan side '{v}' should name {vulkan}"
        );
        assert!(
            val.contains(value),
            "{pass} {gl}: value '{val}' should show {value}"
        );
    }
    // The differences that bite, with this device's numbers.
    let text = e.to_string();
    for needle in [
        "[0, 1] where GL's is [-1, 1]",
        "negative height",
        "lineWidthRange",
        "strictLines",
        "D32_SFLOAT: one unit",
    ] {
        assert!(text.contains(needle), "the notes should explain {needle}");
    }
}

#[test]
fn a_changed_pass_state_changes_the_explanation() {
    let e = explain(&[
        "--set",
        "outline.width=8",
        "--set",
        "outline.depth_bias_constant=3",
    ]);
    assert!(mapping(&e, "outline", "glLineWidth")
        .1
        .contains("recorded: 8"));
    assert!(mapping(&e, "outline", "glPolygonOffset")
        .1
        .contains("constant 3, clamp 0, slope 4"));
    let hull = explain(&["--set", "outline.method=\"hull\""]);
    assert!(mapping(&hull, "outline", "glPolygonMode")
        .1
        .starts_with("FILL"));
    // Lines extracted: the compute pass and the draw appear, and the model is pushed back.
    let ink = explain(&["--style", "ink", "--set", "lines.method=\"segments\""]);
    assert!(mapping(&ink, "extraction", "CPU loop over faces")
        .1
        .contains("workgroups"));
    assert!(mapping(&ink, "lines", "glDrawArrays")
        .0
        .contains("vkCmdDrawIndirect"));
    assert!(mapping(&ink, "model", "glPolygonOffset")
        .1
        .contains("constant 30, clamp 0, slope 5"));
    // An open mesh draws both sides.
    let open = explain(&["--model", "builtin:bump:2000"]);
    assert!(mapping(&open, "model", "glDisable(GL_CULL_FACE)")
        .1
        .contains("BACK, then FRONT"));
    // One pass, and a clear usage error for a pass the frame does not have.
    let only = explain(&["outline"]);
    assert_eq!(only["passes"].as_array().unwrap().len(), 1);
    let o = toonvk(&temp_dir("explain-bad"), &["explain", "lines"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("its passes: frame, model, outline, readback"));
}

/// The committed `docs/NAME` equals `toonvk explain --style report ARGS`.
fn current(name: &str, args: &[&str]) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let committed = std::fs::read_to_string(root.join("docs").join(name)).expect(name);
    let mut all = vec!["explain", "--style", "report"];
    all.extend_from_slice(args);
    let now = String::from_utf8(ok(&temp_dir("explain-doc"), &all).stdout).unwrap();
    if now != committed {
        let out = std::env::temp_dir().join(format!("{name}.actual"));
        std::fs::write(&out, &now).unwrap();
        panic!(
            "docs/{name} is stale: run scripts/gen-docs.sh (the output now is in {})",
            out.display()
        );
    }
}

#[test]
fn the_frame_diagram_is_current() {
    current("frame.svg", &["--format", "svg"]);
}

#[test]
fn the_generated_gl_to_vulkan_doc_is_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let committed =
        std::fs::read_to_string(root.join("docs/gl-to-vulkan.md")).expect("docs/gl-to-vulkan.md");
    let o = ok(
        &temp_dir("explain-doc"),
        &["explain", "--style", "report", "--format", "markdown"],
    );
    let now = String::from_utf8(o.stdout).unwrap();
    if now != committed {
        let out = std::env::temp_dir().join("gl-to-vulkan.actual.md");
        std::fs::write(&out, &now).unwrap();
        panic!(
            "docs/gl-to-vulkan.md is stale: run scripts/gen-docs.sh (the output now is in {})",
            out.display()
        );
    }
}

/// Every string of an explanation (mappings, notes, steps), for text checks.
fn strings(e: &Value) -> Vec<String> {
    let mut out = Vec::new();
    fn walk(v: &Value, out: &mut Vec<String>) {
        match v {
            Value::String(s) => out.push(s.clone()),
            Value::Array(a) => a.iter().for_each(|x| walk(x, out)),
            Value::Object(o) => o.values().for_each(|x| walk(x, out)),
            _ => {}
        }
    }
    walk(e, &mut out);
    out
}

/// Wherever the text speaks of `flat` shading it names the provoking vertex (a `flat`
/// varying is one vertex's value: the first in Vulkan, the last in GL), never derivatives.
#[test]
fn flat_shading_is_taught_as_the_provoking_vertex() {
    let e = explain(&["--set", "shading.interpolation=\"flat\""]);
    let flat: Vec<String> = strings(&e)
        .into_iter()
        .filter(|s| s.contains("FLAT specialization") || s.contains("flat` varying"))
        .collect();
    assert!(!flat.is_empty(), "no text on flat shading");
    for s in &flat {
        assert!(
            s.contains("provoking vertex"),
            "flat without the provoking vertex: {s}"
        );
        assert!(!s.contains("derivative"), "flat taught as derivatives: {s}");
    }
}

/// The corrections of the study text hold: none of the old errors is back.
#[test]
fn the_study_text_keeps_its_corrections() {
    for style in ["report", "ink"] {
        let all = strings(&explain(&["--style", style])).join("\n");
        for wrong in [
            "screen-space derivatives",
            "only antialiased wide lines are required",
            "GL leaves it to the implementation",
            "cut along the major axis",
            "mean the same steps",
            "the report's and rtsc's CPU loop",
            "resolves happen in linear light",
        ] {
            assert!(!all.contains(wrong), "{style}: '{wrong}' is back");
        }
    }
}

/// Each barrier of the frame says which hazard it prevents, and the read-back's barrier to
/// the host is there, in the text and in the code's constants.
#[test]
fn every_barrier_names_its_hazard_and_the_read_back_has_its_host_barrier() {
    for style in ["report", "ink"] {
        let e = explain(&["--style", style]);
        let steps = e["steps"].as_array().unwrap();
        let barriers: Vec<&Value> = steps
            .iter()
            .filter(|s| s["call"] == "vkCmdPipelineBarrier2")
            .collect();
        assert!(barriers.len() >= 3, "{style}: {} barriers", barriers.len());
        for b in &barriers {
            assert!(
                b["why"].as_str().unwrap().len() > 20,
                "{style}: a barrier without its hazard: {b}"
            );
        }
        let host = steps
            .iter()
            .find(|s| s["pass"] == "readback" && s["args"].as_str().unwrap().contains("HOST_READ"))
            .unwrap_or_else(|| panic!("{style}: no host barrier in the read-back"));
        assert!(host["why"].as_str().unwrap().contains("host"), "{host}");
        // Load and store ops of each rendering scope are in the walkthrough.
        let begin = steps
            .iter()
            .find(|s| s["call"] == "vkCmdBeginRendering")
            .unwrap();
        let args = begin["args"].as_str().unwrap();
        assert!(
            args.contains("loadOp") && args.contains("storeOp"),
            "{args}"
        );
    }
}

/// The Markdown has its contents, marks whose call each one is, links the GL peers and the
/// report's figure 13, and keeps every table cell short.
#[test]
fn the_gl_to_vulkan_page_can_be_navigated() {
    let o = ok(
        &temp_dir("explain-nav"),
        &["explain", "--style", "report", "--format", "markdown"],
    );
    let md = String::from_utf8(o.stdout).unwrap();
    assert!(md.contains("\n## Contents\n"));
    assert!(md.contains("\n## The frame in recording order\n"));
    for link in [
        "rtsc",
        "glmark2",
        "toonvk sheet stages",
        "gl-twin.md",
        "frame.svg",
    ] {
        assert!(md.contains(link), "no {link}");
    }
    let mut rows = 0;
    for line in md.lines().filter(|l| l.starts_with("| `")) {
        rows += 1;
        let cells: Vec<&str> = line.split(" | ").collect();
        assert_eq!(cells.len(), 4, "a row without its four cells: {line}");
        assert!(
            ["the report's", "toonvk's", "rtsc's", "no GL 3 call"].contains(&cells[1]),
            "unmarked: {line}"
        );
        for c in cells {
            assert!(
                c.len() <= 600,
                "a cell of {} characters: {}…",
                c.len(),
                &c[..80]
            );
        }
    }
    assert!(rows > 20, "{rows} rows");
}

/// The frame page: every pass in order, each drawing pass with its colour and depth after
/// it (PNG data URIs of the frame's size), checked in a real browser where Chromium is here.
#[test]
fn the_frame_page_shows_each_pass_with_its_attachments() {
    use base64::Engine;
    let dir = temp_dir("explain-page");
    ok(&dir, &["explain", "--format", "html", "-o", "frame.html"]);
    let html = std::fs::read_to_string(dir.join("frame.html")).unwrap();
    let mut at = 0;
    for pass in ["frame", "model", "outline", "readback"] {
        let i = html[at..]
            .find(&format!("<h2 id=\"pass-{pass}\">"))
            .unwrap_or_else(|| panic!("no {pass}, or out of order"));
        at += i;
    }
    let pictures: Vec<&str> = html.split("src=\"data:image/png;base64,").skip(1).collect();
    assert_eq!(
        pictures.len(),
        4,
        "colour and depth after the model and the outline (the report draws no extracted lines)"
    );
    for p in &pictures {
        let b64 = &p[..p.find('"').unwrap()];
        let png = base64::engine::general_purpose::STANDARD
            .decode(b64)
            .unwrap();
        let img = image::load_from_memory(&png).unwrap();
        assert_eq!((img.width(), img.height()), (640, 480));
    }
    // Colour after the model has no outline; after the outline it has one.
    let decode = |k: usize| {
        let b64 = &pictures[k][..pictures[k].find('"').unwrap()];
        let png = base64::engine::general_purpose::STANDARD
            .decode(b64)
            .unwrap();
        image::load_from_memory(&png).unwrap().to_rgba8()
    };
    let dark = |i: &image::RgbaImage| i.pixels().filter(|p| p[0] < 40).count();
    assert!(
        dark(&decode(2)) > dark(&decode(0)) + 500,
        "the outline's pixels"
    );
    let chromium = ["chromium", "chromium-browser"].into_iter().find(|c| {
        std::process::Command::new(c)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    });
    if !common::tools_present(chromium.is_some(), "chromium") {
        return;
    }
    let shot = dir.join("page.png");
    let o = std::process::Command::new(chromium.unwrap())
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--window-size=1280,2400",
        ])
        .arg(format!("--screenshot={}", shot.display()))
        .arg(format!("file://{}", dir.join("frame.html").display()))
        .output()
        .unwrap();
    assert!(
        shot.is_file(),
        "no screenshot: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let page = common::rgba(&shot);
    let ink = page.pixels().filter(|p| p[0] < 128).count();
    assert!(
        ink > 20_000,
        "the page drew almost nothing: {ink} dark pixels"
    );
}
