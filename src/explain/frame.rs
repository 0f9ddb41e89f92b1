//! The frame's own steps around the passes (the target, the clear, the viewport, the
//! resolve, the read-back), and the whole frame explained in recording order.

use vk_core::vk;

use super::{Explanation, Facts, Mapping, Origin, PassExplanation, Step};

/// The frame's own steps: what GL did with the default framebuffer and global state.
fn frame(f: &Facts<'_>) -> PassExplanation {
    let info = f.device.info();
    let begin = f.recorded("frame", "vkCmdBeginRendering");
    let viewport = f.recorded("frame", "vkCmdSetViewport");
    let barriers: Vec<String> = f
        .trace
        .iter()
        .filter(|t| t.call == "vkCmdPipelineBarrier2")
        .map(|t| t.args.clone())
        .collect();
    let samples = f.target.samples.as_raw();
    PassExplanation {
        name: "frame".into(),
        title: "the target, the clear, the viewport and the resolve around the passes".into(),
        source: "src/renderer/record.rs (Renderer::record), crates/vk-core/src/record/rendering.rs, target.rs".into(),
        pipelines: Vec::new(),
        mappings: vec![
            Mapping {
                origin: Origin::Toonvk,
                gl: "glBindFramebuffer(GL_FRAMEBUFFER, fbo) (an FBO with colour and depth renderbuffers)".into(),
                vulkan: "dynamic rendering (Vulkan 1.3): vkCmdBeginRendering with VkRenderingAttachmentInfo; no VkRenderPass or VkFramebuffer objects".into(),
                value: format!(
                    "colour {:?}, depth {:?}, {samples} sample(s)",
                    f.target.color, f.target.depth
                ),
            },
            Mapping {
                origin: Origin::Report,
                gl: "glClearColor(r, g, b, a); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)".into(),
                vulkan: "loadOp = CLEAR with clearValue on each attachment of vkCmdBeginRendering".into(),
                value: begin.join("; "),
            },
            Mapping {
                origin: Origin::Report,
                gl: "glViewport(0, 0, w, h)".into(),
                vulkan: "dynamic VIEWPORT and SCISSOR, vkCmdSetViewport with a negative height".into(),
                value: viewport.join("; "),
            },
            Mapping {
                origin: Origin::Report,
                gl: "glFrontFace(GL_CCW) (the default)".into(),
                vulkan: "frontFace = COUNTER_CLOCKWISE in every pipeline".into(),
                value: f
                    .graphics
                    .first()
                    .map(|d| format!("{:?}", d.raster.front_face))
                    .unwrap_or_default(),
            },
            Mapping {
                origin: Origin::Toonvk,
                gl: "glEnable(GL_FRAMEBUFFER_SRGB)".into(),
                vulkan: "an _SRGB colour format: writes are encoded; blending happens in linear light, and resolves should (the specification says should, not must). The report never enabled it: its linear values went into an 8-bit buffer".into(),
                value: format!("{:?}", f.target.color),
            },
            Mapping {
                origin: Origin::Toonvk,
                gl: "glEnable(GL_MULTISAMPLE) on an MSAA FBO, then glBlitFramebuffer to a single-sample one".into(),
                vulkan: "rasterizationSamples in each pipeline; resolveMode = AVERAGE into a resolve attachment at vkCmdEndRendering".into(),
                value: if samples > 1 {
                    format!("{samples} samples, resolved at the end of rendering")
                } else {
                    "1 sample: no resolve (lavapipe's default; --msaa 4 turns it on)".into()
                },
            },
        ],
        commands: {
            let mut c = f.commands("frame");
            c.extend(f.commands("end"));
            c
        },
        notes: vec![
            "Clip space: Vulkan's depth is [0, 1] where GL's is [-1, 1], so the projection is a [0, 1] one \
             (glam's perspective_rh, \"directx\" convention): a gluPerspective matrix put into Vulkan loses \
             the near half of the depth range. Window depth is [0, 1] in both; what one polygon-offset unit \
             means depends on the depth format, not the API (see the outline's depth-bias note)."
                .into(),
            "Y: Vulkan's framebuffer y points down. The viewport above has y = height and a negative height \
             (core since Vulkan 1.1), so clip-space +Y is up as in GL and counter-clockwise triangles stay \
             front faces; without the flip every image is upside down and the cull modes swap."
                .into(),
            format!(
                "Barriers: GL orders writes and reads between draws and passes itself; this frame \
                 records {} pipeline barriers, each listed with the hazard it prevents in the \
                 recording-order walkthrough.",
                barriers.len()
            ),
            format!(
                "Driver: {}, Vulkan {}.{}.{}",
                info.driver,
                vk::api_version_major(info.api_version),
                vk::api_version_minor(info.api_version),
                vk::api_version_patch(info.api_version)
            ),
        ],
    }
}

/// Reading the picture back (`Headless::render`).
fn readback(f: &Facts<'_>) -> PassExplanation {
    let align = f.device.info().row_pitch_alignment;
    PassExplanation {
        name: "readback".into(),
        title: "the finished picture copied to host memory".into(),
        source: "crates/vk-core/src/target.rs (read_back)".into(),
        pipelines: Vec::new(),
        mappings: vec![Mapping {
                origin: Origin::Toonvk,
            gl: "glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, buf) (with GL_PACK_ROW_LENGTH)".into(),
            vulkan: "a layout transition to TRANSFER_SRC_OPTIMAL, vkCmdCopyImageToBuffer into a host-visible buffer, \
                     a COPY/TRANSFER_WRITE -> HOST/HOST_READ memory barrier, vkQueueSubmit with a fence, \
                     vkWaitForFences, then the mapped memory"
                .into(),
            value: format!("rows padded to optimalBufferCopyRowPitchAlignment = {align} bytes"),
        }],
        // Formatted from the constants the read-back records with (vk-core target.rs).
        commands: vk_core::target::read_back_steps(f.device, f.extent),
        notes: vec![
            "GL's glReadPixels waits for the GPU itself; Vulkan makes the wait explicit: the copy is a \
             command like any other and the host reads only after the fence signals. The fence alone \
             is not enough: \"Signaling a fence and waiting on the host does not guarantee that the \
             results of memory accesses will be visible to the host\" (the specification's \
             synchronization chapter), so a barrier from the copy's writes to HOST_READ comes first."
                .into(),
            "Rows come top first: the negative viewport already put +Y at the top, so no flip is needed \
             (GL's glReadPixels returns the bottom row first)."
                .into(),
        ],
    }
}

/// Every command of the frame in recording order, each barrier with its hazard, then the
/// read-back's commands.
fn steps(f: &Facts<'_>) -> Vec<Step> {
    let mut pass = "frame".to_owned();
    let mut out = Vec::new();
    for t in f.trace {
        if t.call == "section" {
            pass = t.args.clone();
            continue;
        }
        let (args, why) = match t.args.split_once(" — ") {
            Some((a, w)) => (a.to_owned(), w.to_owned()),
            None => (t.args.clone(), String::new()),
        };
        out.push(Step {
            pass: pass.clone(),
            call: t.call.to_owned(),
            args,
            why,
        });
    }
    for c in vk_core::target::read_back_steps(f.device, f.extent) {
        let (command, why) = c.split_once(" — ").unwrap_or((c.as_str(), ""));
        let (call, args) = command
            .split_once('(')
            .map_or((command, ""), |(a, b)| (a, b.trim_end_matches(')')));
        out.push(Step {
            pass: "readback".into(),
            call: call.to_owned(),
            args: args.to_owned(),
            why: why.to_owned(),
        });
    }
    out
}

/// Explains the frame `trace` recorded, pass by pass.
pub fn explain(f: &Facts<'_>) -> Explanation {
    // In the order the frame recorded them (the extraction follows the model pass, in the
    // pause in rendering, unless the frame was timed pass by pass).
    let at = |section: &str| {
        f.trace
            .iter()
            .position(|t| t.call == "section" && t.args == section)
            .unwrap_or(usize::MAX)
    };
    let mut recorded = [
        (at("lines extraction"), super::lines::describe_extraction(f)),
        (at("model"), super::model::describe(f)),
        (at("outline"), super::outline::describe(f)),
        (at("lines"), super::lines::describe_draw(f)),
    ];
    recorded.sort_by_key(|(i, _)| *i);
    let mut passes = vec![frame(f)];
    passes.extend(recorded.into_iter().filter_map(|(_, p)| p));
    passes.push(readback(f));
    passes.push(super::shaders::describe(f));
    let info = f.device.info();
    Explanation {
        device: format!("{} ({})", info.name, info.driver),
        driver: info.driver.clone(),
        style: f.style.name.clone(),
        passes,
        steps: steps(f),
        pipeline_times: f
            .pipeline_times
            .iter()
            .map(|(name, t)| format!("'{name}': {:.1} ms", t.as_secs_f64() * 1e3))
            .collect(),
    }
}
