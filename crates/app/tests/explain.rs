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
