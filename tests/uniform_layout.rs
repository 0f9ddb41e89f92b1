//! The uniform block as the shaders compiled it against `FrameUniforms` as Rust lays it
//! out: every member of `glsl/frame.glsl`'s `Frame`, read back from the SPIR-V of every
//! shader that declares it (names and `Offset` decorations), must sit at the byte offset
//! of the Rust field of the same name, and the sizes must agree. Swapping two members on
//! one side only fails here. No Vulkan device needed.

use std::mem::offset_of;

use toonvk::frame::FrameUniforms;
use toonvk::shaders;
use vk_core::reflect::block_members;

/// (name, byte offset) of every `FrameUniforms` field, in declaration order.
fn rust_fields() -> Vec<(&'static str, usize)> {
    macro_rules! fields {
        ($($f:ident),* $(,)?) => {
            vec![$((stringify!($f), offset_of!(FrameUniforms, $f))),*]
        };
    }
    fields!(
        view,
        proj,
        model,
        normal_matrix,
        model_view,
        mvp,
        viewport,
        ambient,
        specular,
        terminator,
        bands,
        outline_color,
        rim_color,
        rim,
        up,
        gooch,
        tf2,
        ramp,
        mtoon,
        mtoon_shade,
        texture_levels,
        palette,
        lights,
        eye,
        lines,
        line_tests,
        line_color,
        hidden_color,
        outline,
        feature_tests,
        line_kinds,
    )
}

#[test]
fn frame_block_offsets_match_the_rust_struct() {
    let rust = rust_fields();
    let modules = [
        ("model.vert", shaders::MODEL_VERT),
        ("model.frag", shaders::MODEL_FRAG),
        ("outline.vert", shaders::OUTLINE_VERT),
        ("hull.vert", shaders::HULL_VERT),
        ("segments.comp", shaders::SEGMENTS_COMP),
        ("report_lines.comp", shaders::REPORT_LINES_COMP),
        ("segments.vert", shaders::SEGMENTS_VERT),
    ];
    let mut checked = 0;
    for (name, spirv) in modules {
        let Some(members) = block_members(spirv, "Frame") else {
            continue; // this shader does not declare the block
        };
        checked += 1;
        let glsl: Vec<(&str, usize)> = members
            .iter()
            .map(|m| (m.name.as_str(), m.offset as usize))
            .collect();
        assert_eq!(
            glsl, rust,
            "{name}: the Frame block (left: GLSL names and offsets from SPIR-V) differs from FrameUniforms (right)"
        );
        // The last member is one vec4 per line type: the block ends there.
        let end = members.last().unwrap().offset as usize + 16 * toonvk::style::LINE_KINDS;
        assert_eq!(
            end,
            std::mem::size_of::<FrameUniforms>(),
            "{name}: block size"
        );
    }
    assert!(checked >= 3, "only {checked} shaders declare Frame");
}

/// The reader itself: a block name that is not there gives None, bad bytes give None.
#[test]
fn reflection_reports_absent_blocks() {
    assert!(block_members(shaders::MODEL_FRAG, "NoSuchBlock").is_none());
    assert!(block_members(b"not spir-v at all", "Frame").is_none());
    let material = block_members(shaders::MODEL_FRAG, "Material").expect("push constants");
    let names: Vec<&str> = material.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["diffuse", "specular"]);
    assert_eq!(material[1].offset, 16);
}

/// The segment list's header as the shaders compiled it (`Draw` in
/// `glsl/line_buffers.glsl`) against `LineHeader`: names, offsets and size.
#[test]
fn line_header_matches_the_rust_struct() {
    use toonvk::passes::lines::LineHeader;
    macro_rules! fields {
        ($($f:ident),* $(,)?) => {
            vec![$((stringify!($f), offset_of!(LineHeader, $f))),*]
        };
    }
    let rust = fields!(
        vertex_count,
        instance_count,
        first_vertex,
        first_instance,
        face_count,
        max_segments
    );
    let mut checked = 0;
    for (name, spirv) in [
        ("segments.comp", shaders::SEGMENTS_COMP),
        ("report_lines.comp", shaders::REPORT_LINES_COMP),
        ("segments.vert", shaders::SEGMENTS_VERT),
    ] {
        let Some(members) = block_members(spirv, "Draw") else {
            continue;
        };
        checked += 1;
        let glsl: Vec<(&str, usize)> = members
            .iter()
            .map(|m| (m.name.as_str(), m.offset as usize))
            .collect();
        assert_eq!(glsl, rust, "{name}: Draw block against LineHeader");
        let end = members.last().unwrap().offset as usize + 4;
        assert_eq!(
            end,
            std::mem::size_of::<LineHeader>(),
            "{name}: header size"
        );
    }
    assert!(checked >= 2, "only {checked} shaders declare Draw");
}

/// Every member of the Frame block is read by some shader: no field is written that no
/// shader uses.
#[test]
fn every_frame_member_is_read_by_a_shader() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/glsl");
    let sources: String = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name() != "frame.glsl")
        .map(|e| std::fs::read_to_string(e.path()).unwrap())
        .collect();
    for (field, _) in rust_fields() {
        assert!(
            sources.contains(&format!("frame.{field}")),
            "Frame.{field} is written by FrameUniforms but no shader reads frame.{field}"
        );
    }
}

/// One extracted segment as the shaders compiled it (`Segment` in
/// `glsl/line_buffers.glsl`) against `SegmentData`, which the SVG output reads back.
#[test]
fn segment_matches_the_rust_struct() {
    use toonvk::passes::lines::{SegmentData, SEGMENT_BYTES};
    let rust = vec![
        ("a", offset_of!(SegmentData, a)),
        ("kind", offset_of!(SegmentData, kind)),
        ("b", offset_of!(SegmentData, b)),
        ("alpha", offset_of!(SegmentData, alpha)),
    ];
    for (name, spirv) in [
        ("segments.comp", shaders::SEGMENTS_COMP),
        ("report_lines.comp", shaders::REPORT_LINES_COMP),
        ("segments.vert", shaders::SEGMENTS_VERT),
    ] {
        let members =
            block_members(spirv, "Segment").unwrap_or_else(|| panic!("{name}: no Segment"));
        let glsl: Vec<(&str, usize)> = members
            .iter()
            .map(|m| (m.name.as_str(), m.offset as usize))
            .collect();
        assert_eq!(glsl, rust, "{name}: Segment against SegmentData");
        assert_eq!(
            members.last().unwrap().offset as u64 + 4,
            SEGMENT_BYTES,
            "{name}: size"
        );
    }
}
