//! What the extracted lines replace, for `toonvk explain`: rtsc's CPU loop over faces and its
//! GL line drawing, and the report's shader-side contour test.

use super::{depth_test, Facts, Mapping, Origin, PassExplanation};

/// The compute pass that extracts the segments; `None` when the frame extracted nothing.
pub fn describe_extraction(f: &Facts<'_>) -> Option<PassExplanation> {
    let s = "lines extraction";
    let bound = f.recorded(s, "vkCmdBindPipeline");
    let bound = *bound.first()?;
    let pipelines: Vec<String> = f
        .compute
        .iter()
        .filter(|p| bound.contains(p.name()))
        .map(|p| {
            let mut t = format!("compute pipeline '{}'", p.name());
            for c in p.specialization() {
                t += &format!(
                    "\n  specialization[{:>2}]        = {} = {}",
                    c.id, c.name, c.value
                );
            }
            t
        })
        .collect();
    Some(PassExplanation {
        name: "extraction".into(),
        title: "line segments (contours, suggestive contours and the other line types) found on the GPU, one invocation per face".into(),
        source: "src/passes/lines/mod.rs; glsl/segments.comp, report_lines.comp, feature_lines.glsl".into(),
        pipelines,
        mappings: vec![
            Mapping::new(
                Origin::NoGl,
                "(no GL 3 call: compute is GL 4.3) rtsc's CPU loop over faces, then glBegin(GL_LINES) (legacy GL, not in GL 3 core); the report's third method ran in its shaders: n.v per face against the neighbours, contour fragments set black, one pass (lines.method = \"report\" is that test here)",
                "a compute pipeline, vkCmdDispatch over the faces; atomicAdd appends to a storage buffer",
                format!("{bound}; {}", f.recorded(s, "vkCmdDispatch").join(", ")),
            ),
            Mapping::new(
                Origin::Toonvk,
                "glBufferSubData (reset the count)",
                "vkCmdUpdateBuffer outside rendering",
                f.recorded(s, "vkCmdUpdateBuffer").join("; "),
            ),
            Mapping::new(
                Origin::Toonvk,
                "glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT) (GL 4.3)",
                "vkCmdPipelineBarrier2: compute writes before the vertex shader's and the indirect draw's reads",
                f.recorded(s, "vkCmdPipelineBarrier2").join("; "),
            ),
        ],
        commands: f.commands(s),
        notes: vec![
            "On one sample it runs after the model pass, in a pause in rendering (vkCmdEndRendering, the dispatches, \
             vkCmdBeginRendering with loadOp = LOAD): on lavapipe, whose dispatches run on compute \
             threads while the rasterizer threads still draw the model submitted before them, that gave \
             about 10 % more frames on the cat with segment lines and 6 % on the skull in `ink` than \
             extracting first (docs/performance.md)."
                .into(),
            "Extraction runs only when the eye in object space, the mesh or the line switches change; \
             a frame that only moves the light draws the segments already found."
                .into(),
        ],
    })
}

/// The draw of the extracted segments; `None` when the frame drew none.
pub fn describe_draw(f: &Facts<'_>) -> Option<PassExplanation> {
    let s = "lines";
    let descs = f.bound(s);
    let d = *descs.iter().find(|d| d.depth.test).or(descs.first())?;
    let blend = |d: &vk_core::pipeline::PipelineDesc| match d.blend.equation {
        Some(e) => format!(
            "'{}': color {:?}·src {:?} {:?}·dst, alpha {:?}·src {:?} {:?}·dst, writeMask {:?}",
            d.name,
            e.color.src,
            e.color.op,
            e.color.dst,
            e.alpha.src,
            e.alpha.op,
            e.alpha.dst,
            d.blend.write_mask
        ),
        None => format!("'{}': blend off", d.name),
    };
    let mut mappings = vec![
        Mapping::new(
            Origin::Rtsc,
            "glLineWidth(2.5); glEnable(GL_LINE_SMOOTH) (rtsc)",
            "segments.vert expands each segment into a screen-aligned quad of any width (no wideLines needed); the fragment shader cuts a round-capped capsule with an antialiased edge",
            format!("width {} px (style lines.width, per line type in the uniform block)", f.style.lines.width),
        ),
        Mapping::new(
            Origin::Rtsc,
            "glDepthFunc(GL_LEQUAL); glDepthMask(GL_FALSE)",
            "depthCompareOp, depthWriteEnable",
            depth_test(d),
        ),
        Mapping::new(
            Origin::Rtsc,
            "glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) (rtsc's faded, smoothed lines)",
            "ink: alphaBlendOp = MIN into alpha only (overlapping segments do not darken twice), then a full-screen composite ONE_MINUS_DST_ALPHA / DST_ALPHA; \"over\" for transparent pictures and hidden lines",
            descs.iter().map(|d| blend(d)).collect::<Vec<_>>().join("; "),
        ),
        Mapping::new(
            Origin::Rtsc,
            "glDrawArrays(GL_LINES, 0, n) with n counted on the CPU",
            "vkCmdDrawIndirect: the count the compute pass wrote",
            f.recorded(s, "vkCmdDrawIndirect").join("; "),
        ),
    ];
    if let Some(h) = descs.iter().find(|d| d.name.contains("hidden")) {
        mappings.push(Mapping::new(
            Origin::Rtsc,
            "glDisable(GL_DEPTH_TEST) (the hidden lines, drawn first in grey)",
            "a second pipeline with depthTestEnable = false",
            depth_test(h),
        ));
    }
    Some(PassExplanation {
        name: s.into(),
        title: "the extracted segments drawn as capsules over the model, as ink".into(),
        source: "src/passes/lines/draw.rs; glsl/segments.vert, segments_body.glsl, segments_ink.frag, segments_composite.frag, segments.frag, segments_hidden.frag"
            .into(),
        pipelines: descs.iter().map(|d| d.to_string()).collect(),
        mappings,
        commands: f.commands(s),
        notes: Vec::new(),
    })
}
