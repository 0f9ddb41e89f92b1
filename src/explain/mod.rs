//! `toonvk explain`: the GL 3 calls each pass of a frame replaces, the Vulkan state or
//! command that does the job with its value on this device, and the differences that bite.
//!
//! Nothing here is written down twice: the pipeline state comes from the [`PipelineDesc`]s
//! the pipelines were built from, the dynamic state from the commands a frame of the style
//! really recorded ([`Traced`], `Recorder::traced`), the limits and features from the
//! device. Each pass module says what it replaces (`describe` in `src/passes/*`); this
//! module holds the frame's own steps (clear, viewport, resolve, read-back) and the lookups
//! the passes share.

use serde::Serialize;
use vk_core::compute::ComputePipeline;
use vk_core::device::Device;
use vk_core::pipeline::PipelineDesc;
use vk_core::record::Traced;
use vk_core::vk;

use crate::passes::TargetFormat;
use crate::style::Style;

mod diagram;
mod differences;
mod format;
mod frame;
mod lines;
mod model;
mod outline;
mod page;
mod shaders;

pub use page::{depth_as_grey, PassPictures};

pub use frame::explain;

/// Whose GL call a mapping names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Origin {
    /// The report's LWJGL program made this call.
    Report,
    /// What toonvk adds (sRGB, MSAA, an offscreen target, ...), as a GL program would do it.
    Toonvk,
    /// rtsc's (the line drawing toonvk's extracted lines reproduce).
    Rtsc,
    /// No GL 3 call does this (compute, culling): what came nearest, in words.
    NoGl,
}

impl Origin {
    /// How the text marks it.
    pub fn label(self) -> &'static str {
        match self {
            Origin::Report => "the report's",
            Origin::Toonvk => "toonvk's",
            Origin::Rtsc => "rtsc's",
            Origin::NoGl => "no GL 3 call",
        }
    }
}

/// One GL call and what replaces it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mapping {
    /// Whose call it is: the report's, toonvk's own, rtsc's, or none.
    pub origin: Origin,
    /// The GL 3 call(s), as the report's LWJGL pipeline makes them.
    pub gl: String,
    /// The Vulkan state or command that does the job (and the feature it needs).
    pub vulkan: String,
    /// Its value in this frame on this device: pipeline state, or dynamic state as recorded.
    pub value: String,
}

impl Mapping {
    /// A mapping of `origin`'s GL call `gl` to `vulkan`, with its `value` in this frame.
    pub fn new(origin: Origin, gl: &str, vulkan: &str, value: String) -> Self {
        Self {
            origin,
            gl: gl.into(),
            vulkan: vulkan.into(),
            value,
        }
    }
}

/// One pass of the frame, explained.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PassExplanation {
    /// Short name (`outline`), as `toonvk explain PASS` takes it.
    pub name: String,
    /// What it does, in a line.
    pub title: String,
    /// The file that owns it.
    pub source: String,
    /// The pipelines it uses, with every state value (as `toonvk passes` prints them).
    pub pipelines: Vec<String>,
    /// GL calls and their Vulkan counterparts.
    pub mappings: Vec<Mapping>,
    /// The commands the pass recorded in this frame, in order.
    pub commands: Vec<String>,
    /// Behaviour differences from GL that bite.
    pub notes: Vec<String>,
}

/// One recorded command, in recording order.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Step {
    /// The pass (section) it was recorded in.
    pub pass: String,
    /// `vkCmdDraw…`, `vkCmdPipelineBarrier2`, …
    pub call: String,
    /// Its arguments as recorded.
    pub args: String,
    /// For a barrier: the hazard it prevents (which write, which read), as the code says.
    pub why: String,
}

/// A whole frame explained.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Explanation {
    /// The device and its driver.
    pub device: String,
    /// The driver alone (what the generated docs name: the device name carries the host
    /// CPU's vector width on lavapipe).
    pub driver: String,
    /// The style the frame was drawn with.
    pub style: String,
    /// The passes, in recording order.
    pub passes: Vec<PassExplanation>,
    /// Every command of the frame in recording order, then the read-back.
    pub steps: Vec<Step>,
    /// Each pipeline's creation time this run, for the text and the page (it varies from
    /// run to run and with the pipeline cache, so the Markdown leaves it out).
    pub pipeline_times: Vec<String>,
}

/// What a pass's `describe` reads: the recorded frame, the pipelines, the device.
pub struct Facts<'a> {
    /// The device.
    pub device: &'a Device,
    /// The target's formats and samples.
    pub target: TargetFormat,
    /// The target's size.
    pub extent: vk::Extent2D,
    /// The frame's commands, with `section` markers between passes.
    pub trace: &'a [Traced],
    /// The graphics pipelines built for the frame.
    pub graphics: Vec<&'a PipelineDesc>,
    /// The compute pipelines built for the frame.
    pub compute: Vec<&'a ComputePipeline>,
    /// The style drawn.
    pub style: &'a Style,
    /// The descriptor set layouts (name and bindings).
    pub set_layouts: Vec<&'a str>,
    /// Each graphics pipeline with its creation time (not in the generated docs: it varies).
    pub pipeline_times: Vec<(&'a str, std::time::Duration)>,
}

impl<'a> Facts<'a> {
    /// The commands of section `name` (empty when the frame did not record it).
    pub fn section(&self, name: &str) -> &'a [Traced] {
        let Some(start) = self
            .trace
            .iter()
            .position(|t| t.call == "section" && t.args == name)
        else {
            return &[];
        };
        let rest = &self.trace[start + 1..];
        let end = rest
            .iter()
            .position(|t| t.call == "section")
            .unwrap_or(rest.len());
        &rest[..end]
    }

    /// The arguments of each `call` recorded in section `name`.
    pub fn recorded(&self, name: &str, call: &str) -> Vec<&'a str> {
        self.section(name)
            .iter()
            .filter(|t| t.call == call)
            .map(|t| t.args.as_str())
            .collect()
    }

    /// The pipelines bound in section `name`, by their descriptions.
    pub fn bound(&self, name: &str) -> Vec<&'a PipelineDesc> {
        let names: Vec<&str> = self
            .recorded(name, "vkCmdBindPipeline")
            .into_iter()
            .filter_map(|a| a.strip_prefix("GRAPHICS '")?.strip_suffix('\''))
            .collect();
        self.graphics
            .iter()
            .copied()
            .filter(|d| names.contains(&d.name.as_str()))
            .collect()
    }

    /// "present" or "absent" for a feature the device reports, with whether toonvk uses it.
    pub fn feature(&self, name: &str) -> String {
        let f = self.device.features();
        let has = match name {
            "wideLines" => f.wide_lines,
            "fillModeNonSolid" => f.fill_mode_non_solid,
            "depthBiasClamp" => f.depth_bias_clamp,
            "samplerAnisotropy" => f.sampler_anisotropy,
            _ => false,
        };
        format!("{name}: {}", if has { "present" } else { "absent" })
    }

    /// The commands of a section as text lines.
    pub fn commands(&self, name: &str) -> Vec<String> {
        self.section(name)
            .iter()
            .map(|t| {
                if t.args.is_empty() {
                    t.call.to_owned()
                } else {
                    format!("{}({})", t.call, t.args)
                }
            })
            .collect()
    }
}

/// A pipeline's cull mode: the state, or the values recorded when it is dynamic.
pub fn cull_mode(desc: &PipelineDesc, recorded: &[&str]) -> String {
    if desc.dynamic.contains(&vk::DynamicState::CULL_MODE) {
        format!(
            "dynamic CULL_MODE, recorded: {}",
            if recorded.is_empty() {
                "nothing".to_owned()
            } else {
                recorded.join(", then ")
            }
        )
    } else if desc.raster.cull_mode.is_empty() {
        "NONE".into()
    } else {
        format!("{:?}", desc.raster.cull_mode)
    }
}

/// A pipeline's line width, or the values recorded.
pub fn line_width(desc: &PipelineDesc, recorded: &[&str]) -> String {
    if desc.dynamic.contains(&vk::DynamicState::LINE_WIDTH) {
        format!("dynamic LINE_WIDTH, recorded: {}", recorded.join(", "))
    } else {
        format!("{}", desc.raster.line_width)
    }
}

/// A pipeline's depth bias, or the values recorded.
pub fn depth_bias(desc: &PipelineDesc, recorded: &[&str]) -> String {
    match desc.raster.depth_bias {
        None => "depthBiasEnable = false".into(),
        Some(_) if desc.dynamic.contains(&vk::DynamicState::DEPTH_BIAS) => format!(
            "depthBiasEnable = true, dynamic DEPTH_BIAS, recorded: {}",
            recorded.join("; ")
        ),
        Some(b) => format!(
            "depthBiasEnable = true, constant {}, clamp {}, slope {}",
            b.constant, b.clamp, b.slope
        ),
    }
}

/// The depth test of a pipeline.
pub fn depth_test(desc: &PipelineDesc) -> String {
    format!(
        "depthTestEnable = {}, depthWriteEnable = {}, depthCompareOp = {:?}",
        desc.depth.test, desc.depth.write, desc.depth.compare
    )
}

/// The depth-bias constant's unit on this device: the depth format's minimum resolvable
/// difference, against GL's `units` on the usual 24-bit depth buffer.
fn depth_bias_unit(format: vk::Format) -> String {
    match format {
        vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT => {
            "the depth format is D32_SFLOAT: one unit of depthBiasConstantFactor is 2^(e - 23), e the \
             exponent of the primitive's largest depth (2^-24 = 6.0e-8 at depths 0.5 to 1, 2^-30 = 9.3e-10 \
             at 0.01); GL's `units` on a 24-bit fixed-point buffer is one value everywhere (at most \
             2 x 2^-24, implementation-dependent): about the same at the far half of the range, coarser \
             near the camera (`toonvk twin --differences`, depth-format)"
                .to_owned()
        }
        f => format!(
            "the depth format is {f:?}: for an n-bit fixed-point format one unit of \
             depthBiasConstantFactor is an implementation-dependent value of at most 2 x 2^-n \
             (exactly 2^-n only with VK_EXT_depth_bias_control's depthBiasExact), as GL's `units`"
        ),
    }
}

/// The notes on wide lines and depth bias that the outline pass needs, with this device's
/// numbers.
pub fn line_notes(f: &Facts<'_>) -> Vec<String> {
    let info = f.device.info();
    vec![
        format!(
            "Line width: this device draws {} to {} pixels in steps of {} ({}); GL guarantees width 1 \
             only, antialiased or not (ALIASED_LINE_WIDTH_RANGE and SMOOTH_LINE_WIDTH_RANGE may be \
             [1, 1]), and a forward-compatible core context refuses widths above 1 \
             (GL_INVALID_VALUE); Vulkan needs the wideLines feature and clamps to lineWidthRange.",
            info.line_width_range[0],
            info.line_width_range[1],
            info.line_width_granularity,
            f.feature("wideLines")
        ),
        format!(
            "strictLines = {}: wide lines are {}. GL specifies both of its kinds: a non-antialiased \
             wide line is runs of round(width) pixels along the minor axis (an x-major line is that \
             many pixels tall in every column), an antialiased one a rectangle; VK_EXT_line_rasterization's \
             BRESENHAM mode draws GL's runs (style outline.line_rasterization; `toonvk twin` measures it).",
            info.strict_lines,
            if info.strict_lines {
                "rectangles around the segment (as GL's antialiased lines, without the coverage)"
            } else {
                "parallelograms whose ends are aligned with the minor axis (close to GL's non-antialiased runs)"
            }
        ),
        format!("Depth bias: {}.", depth_bias_unit(f.target.depth)),
        "glPolygonOffset(factor, units) takes the slope first; vkCmdSetDepthBias(constant, clamp, slope) \
         the constant first."
            .into(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fixed-point unit is not taught as exactly 2^-n (the specification bounds it by
    /// 2 x 2^-n; depthBiasExact makes it exact); the float unit follows the exponent.
    #[test]
    fn the_depth_bias_unit_is_taught_as_the_specification_says() {
        let fixed = depth_bias_unit(vk::Format::D24_UNORM_S8_UINT);
        assert!(
            fixed.contains("at most 2 x 2^-n") && fixed.contains("depthBiasExact"),
            "{fixed}"
        );
        let float = depth_bias_unit(vk::Format::D32_SFLOAT);
        assert!(float.contains("2^(e - 23)"), "{float}");
    }
}
