//! What the outline pass replaces, for `toonvk explain`: the report's outline render loop.

use super::{
    cull_mode, depth_bias, depth_test, line_notes, line_width, Facts, Mapping, Origin,
    PassExplanation,
};

/// The outline pass of the frame `f` recorded; `None` when the style drew no outline.
pub fn describe(f: &Facts<'_>) -> Option<PassExplanation> {
    let s = "outline";
    let d = *f.bound(s).first()?;
    let lines = d.raster.polygon_mode == vk_core::vk::PolygonMode::LINE;
    let m = Mapping::new;
    let mut mappings = vec![
        m(
            Origin::Report,
            "glEnable(GL_CULL_FACE); glCullFace(GL_FRONT)",
            "cullMode",
            cull_mode(d, &f.recorded(s, "vkCmdSetCullMode")),
        ),
        m(
            Origin::Report,
            "glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)",
            "polygonMode = LINE, device feature fillModeNonSolid",
            format!(
                "{:?}; {}",
                d.raster.polygon_mode,
                f.feature("fillModeNonSolid")
            ),
        ),
        m(
            Origin::Report,
            "glLineWidth(5)",
            "dynamic LINE_WIDTH, vkCmdSetLineWidth, device feature wideLines",
            format!(
                "{}; {}",
                line_width(d, &f.recorded(s, "vkCmdSetLineWidth")),
                f.feature("wideLines")
            ),
        ),
        m(
            Origin::Report,
            "glEnable(GL_POLYGON_OFFSET_LINE); glPolygonOffset(4, 8)",
            "depthBiasEnable, dynamic DEPTH_BIAS, vkCmdSetDepthBias(constant, clamp, slope)",
            depth_bias(d, &f.recorded(s, "vkCmdSetDepthBias")),
        ),
        m(
            Origin::Report,
            "glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS)",
            "depthTestEnable, depthWriteEnable, depthCompareOp",
            depth_test(d),
        ),
        m(
            Origin::Report,
            "glUniform4fv(u_color, black)",
            "outline_color in the Frame uniform block",
            format!("{:?} (style outline.color)", f.style.outline.color),
        ),
    ];
    let culling = f.commands("outline culling");
    if culling.is_empty() {
        mappings.push(m(
            Origin::Report,
            "glDrawElements(GL_TRIANGLES, …) per material",
            "vkCmdDrawIndexed per material",
            f.recorded(s, "vkCmdDrawIndexed").join("; "),
        ));
    } else {
        mappings.push(m(
            Origin::NoGl,
            "(no GL 3 call: GL 3 drew every back face; an occlusion query per object was the nearest thing)",
            "occlusion culling (src/passes/outline/cull.rs): rendering ends, the depth is copied to a buffer, \
             compute passes take its farthest depth per 8x8 tile and 64x64 block and keep the back \
             faces whose lines can be nearer than that; the picture is the same (style outline.cull)",
            {
                let n = |c: &str| culling.iter().filter(|t| t.starts_with(c)).count();
                format!(
                    "{} commands: {} copy, {} update, {} dispatches, {} barriers (each with its hazard in the recording-order walkthrough)",
                    culling.len(),
                    n("vkCmdCopyImageToBuffer"),
                    n("vkCmdUpdateBuffer"),
                    n("vkCmdDispatch"),
                    n("vkCmdPipelineBarrier2")
                )
            },
        ));
        mappings.push(m(
            Origin::Report,
            "glDrawElements(GL_TRIANGLES, …) per material",
            "vkCmdDrawIndexedIndirect of the faces kept (index count written by the culling)",
            f.recorded(s, "vkCmdDrawIndexedIndirect").join("; "),
        ));
        let edges = f.recorded(s, "vkCmdDrawIndirect");
        if !edges.is_empty() {
            mappings.push(m(
                Origin::NoGl,
                "(no GL 3 call: glPolygonOffset offsets polygons only, so each face drew its three lines)",
                "each kept edge once (style outline.each_edge_once): the culling lists an edge two kept \
                 faces share once, with the smaller of their offsets (each face's depth bias, computed \
                 as the rasterizer computes it); a LINE_LIST pipeline pulls the edges and adds the \
                 offset to each end's window depth in the vertex shader; the picture is the same",
                format!("vkCmdDrawIndirect of the edges: {}", edges.join("; ")),
            ));
        }
    }
    if let Some(st) = &d.stencil {
        mappings.push(m(
            Origin::Report,
            "model: glEnable(GL_STENCIL_TEST); glStencilFunc(GL_ALWAYS, 1, 0xFF); glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE); \
             outline: glStencilMask(0x00); glStencilFunc(GL_NOTEQUAL, 1, 0xFF) (the report's stencil method)",
            "a depth/stencil format (also the rendering's pStencilAttachment); the model pipeline's \
             VkStencilOpState writes 1 (compareOp ALWAYS, passOp REPLACE); this pipeline's tests it",
            format!(
                "compareOp {:?}, reference {}, compareMask 0x{:02X}, writeMask 0x{:02X}; depth format {:?}",
                st.compare, st.reference, st.compare_mask, st.write_mask, d.depth_format
            ),
        ));
    }
    if d.raster.line_mode == vk_core::pipeline::LineMode::Bresenham {
        mappings.push(m(
            Origin::NoGl,
            "(GL's non-antialiased wide lines: runs of round(width) pixels along the minor axis)",
            "VkPipelineRasterizationLineStateCreateInfoEXT.lineRasterizationMode = BRESENHAM \
             (VK_EXT_line_rasterization, feature bresenhamLines)",
            "BRESENHAM (style outline.line_rasterization)".into(),
        ));
    }
    if !lines {
        mappings.push(m(
            Origin::NoGl,
            "(no GL 3 call: the inverted hull of rtsc and Sascha Willems' toon example)",
            "polygonMode FILL, cullMode FRONT, hull.vert pushes each vertex out along its smoothed normal",
            d.name.clone(),
        ));
    }
    Some(PassExplanation {
        name: s.into(),
        title: "back faces drawn as wide lines behind the model (the report's outline render loop)"
            .into(),
        source: "src/passes/outline/mod.rs, cull.rs; glsl/outline.vert, outline.frag, hull.vert, outline_tiles.comp, outline_cull.comp".into(),
        pipelines: f.bound(s).iter().map(|d| d.to_string()).collect(),
        mappings,
        commands: f.commands(s),
        notes: line_notes(f),
    })
}
