//! SPIR-V compiled by `build.rs` from `glsl/`.

macro_rules! spirv {
    ($name:literal) => {
        include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".spv"))
    };
}

/// The 16 interface variants build.rs compiles of a model stage (15: every switch on).
macro_rules! variants {
    ($name:literal) => {
        [
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".0.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".1.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".2.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".3.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".4.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".5.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".6.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".7.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".8.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".9.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".10.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".11.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".12.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".13.spv")),
            include_bytes!(concat!(env!("OUT_DIR"), "/", $name, ".14.spv")),
            spirv!($name),
        ]
    };
}

/// `glsl/model.vert` with every interface switch on (all outputs).
pub const MODEL_VERT: &[u8] = spirv!("model.vert");
/// `glsl/model.vert` per interface variant (index: `passes::model::ModelInterface::bits`).
pub const MODEL_VERT_VARIANTS: [&[u8]; 16] = variants!("model.vert");
/// `glsl/model.frag` per interface variant (index: `passes::model::ModelInterface::bits`).
pub const MODEL_FRAG_VARIANTS: [&[u8]; 16] = variants!("model.frag");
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
/// `glsl/probe_ramp.frag`.
pub const PROBE_RAMP_FRAG: &[u8] = spirv!("probe_ramp.frag");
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
/// Outline culling: the farthest depth per tile and per block of tiles.
pub const OUTLINE_TILES_COMP: &[u8] = spirv!("outline_tiles.comp");
/// Outline culling: the back faces whose lines can show.
pub const OUTLINE_CULL_COMP: &[u8] = spirv!("outline_cull.comp");
/// Outline culling, each edge once: the kept back faces' edges, once each.
pub const OUTLINE_EDGES_COMP: &[u8] = spirv!("outline_edges.comp");
/// The outline's edges drawn once each, pulled from the edge list.
pub const OUTLINE_EDGES_VERT: &[u8] = spirv!("outline_edges.vert");
/// The outline's lines from pulled corners, with their face's number (the culling's measure).
pub const OUTLINE_FACES_VERT: &[u8] = spirv!("outline_faces.vert");
/// The face numbers into an integer target.
pub const OUTLINE_FACES_FRAG: &[u8] = spirv!("outline_faces.frag");
/// The faces whose lines pass the model's depth test, marked in a storage buffer.
pub const OUTLINE_FACES_UNOCCLUDED_FRAG: &[u8] = spirv!("outline_faces_unoccluded.frag");
/// The viewer's panel: egui's triangles in points.
pub const OVERLAY_VERT: &[u8] = spirv!("overlay.vert");
/// The panel's colour, egui's sRGB-encoded product decoded for an sRGB target.
pub const OVERLAY_FRAG: &[u8] = spirv!("overlay.frag");

include!(concat!(env!("OUT_DIR"), "/glsl_sources.rs"));

/// The text of `glsl/NAME` (what `build.rs` compiled), for the GL twin.
pub fn glsl_source(name: &str) -> Option<&'static str> {
    GLSL_SOURCES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, s)| *s)
}
