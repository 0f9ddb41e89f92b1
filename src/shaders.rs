//! SPIR-V compiled by `build.rs` from `glsl/`.

macro_rules! spirv {
    ($name:literal) => {
        include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".spv"))
    };
}

/// `glsl/model.vert`.
pub const MODEL_VERT: &[u8] = spirv!("model.vert");
/// `glsl/model.frag`.
pub const MODEL_FRAG: &[u8] = spirv!("model.frag");
/// `glsl/outline.vert`.
pub const OUTLINE_VERT: &[u8] = spirv!("outline.vert");
/// `glsl/outline.frag`.
pub const OUTLINE_FRAG: &[u8] = spirv!("outline.frag");
/// `glsl/hull.vert`.
pub const HULL_VERT: &[u8] = spirv!("hull.vert");
/// `glsl/segments.comp`.
pub const SEGMENTS_COMP: &[u8] = spirv!("segments.comp");
/// `glsl/report_lines.comp`.
pub const REPORT_LINES_COMP: &[u8] = spirv!("report_lines.comp");
/// `glsl/segments.vert`.
pub const SEGMENTS_VERT: &[u8] = spirv!("segments.vert");
/// `glsl/segments.frag`.
pub const SEGMENTS_FRAG: &[u8] = spirv!("segments.frag");
/// `glsl/segments_hidden.frag`.
pub const SEGMENTS_HIDDEN_FRAG: &[u8] = spirv!("segments_hidden.frag");
/// `glsl/probe.vert`.
pub const PROBE_VERT: &[u8] = spirv!("probe.vert");
/// `glsl/probe.frag`.
pub const PROBE_FRAG: &[u8] = spirv!("probe.frag");
/// `glsl/line_view.comp`.
pub const LINE_VIEW_COMP: &[u8] = spirv!("line_view.comp");
/// `glsl/line_scan.comp`.
pub const LINE_SCAN_COMP: &[u8] = spirv!("line_scan.comp");
/// `glsl/segments_ink.frag`.
pub const SEGMENTS_INK_FRAG: &[u8] = spirv!("segments_ink.frag");
/// `glsl/segments_composite.frag`.
pub const SEGMENTS_COMPOSITE_FRAG: &[u8] = spirv!("segments_composite.frag");
/// `glsl/fullscreen.vert`.
pub const FULLSCREEN_VERT: &[u8] = spirv!("fullscreen.vert");
