//! From a [`PipelineDesc`] to the create-info structs, one pure function per piece of
//! state (as wgpu-hal's `conv.rs` maps its descriptors): what each GL call became, in one
//! place each, with the device's limits applied. [`super::Pipeline::new`] chains them.

use ash::vk;

use super::{
    BlendEquation, BlendState, DepthBias, LineMode, PipelineDesc, StencilTest, VertexInput,
};
use crate::device::{Device, RendererFeatures};
use crate::error::{Result, VkError};

/// Fails, naming the pipeline and the feature, if `desc` needs something the device lacks
/// (callers choose a fallback before getting here).
pub(super) fn check_supported(desc: &PipelineDesc, features: &RendererFeatures) -> Result<()> {
    let r = &desc.raster;
    let missing = |what: String| {
        Err(VkError::Unsupported(format!(
            "pipeline '{}' {what}",
            desc.name
        )))
    };
    if r.polygon_mode != vk::PolygonMode::FILL && !features.fill_mode_non_solid {
        return missing(format!(
            "needs fillModeNonSolid for polygonMode {:?}",
            r.polygon_mode
        ));
    }
    if r.line_mode == LineMode::Bresenham && !features.bresenham_lines {
        return missing(
            "asks for Bresenham lines; the device has no VK_EXT_line_rasterization bresenhamLines"
                .into(),
        );
    }
    if r.provoking_last && !features.provoking_vertex_last {
        return missing(
            "asks for the last provoking vertex; the device has no VK_EXT_provoking_vertex provokingVertexLast"
                .into(),
        );
    }
    if desc.stencil.is_some() && !crate::target::has_stencil(desc.depth_format) {
        return missing(format!(
            "tests the stencil but its depth format {:?} has no stencil aspect",
            desc.depth_format
        ));
    }
    Ok(())
}

/// The vertex bindings (one per stride, per-vertex rate) and attributes (GL:
/// `glVertexAttribPointer` per attribute, `glBindVertexBuffer` per binding).
pub(super) fn vertex_input(
    input: &VertexInput,
) -> (
    Vec<vk::VertexInputBindingDescription>,
    Vec<vk::VertexInputAttributeDescription>,
) {
    let bindings = input
        .strides
        .iter()
        .enumerate()
        .map(|(b, &stride)| {
            vk::VertexInputBindingDescription::default()
                .binding(b as u32)
                .stride(stride)
                .input_rate(vk::VertexInputRate::VERTEX)
        })
        .collect();
    let attributes = input
        .attributes
        .iter()
        .map(|a| {
            vk::VertexInputAttributeDescription::default()
                .location(a.location)
                .binding(a.binding)
                .format(a.format)
                .offset(a.offset)
        })
        .collect();
    (bindings, attributes)
}

/// Rasterization (GL: `glPolygonMode`, `glCullFace`, `glFrontFace`, `glLineWidth`,
/// `glPolygonOffset`): the line width clamped to the device's (1 where it is dynamic: set
/// per draw), the bias clamp dropped without `depthBiasClamp`. The line and provoking
/// vertex extensions' structs are chained by the caller.
pub(super) fn rasterization(
    desc: &PipelineDesc,
    device: &Device,
) -> vk::PipelineRasterizationStateCreateInfo<'static> {
    let r = &desc.raster;
    let bias = r.depth_bias.unwrap_or(DepthBias {
        constant: 0.0,
        slope: 0.0,
        clamp: 0.0,
    });
    let clamp = if device.features().depth_bias_clamp {
        bias.clamp
    } else {
        0.0
    };
    let line_width = if desc.dynamic.contains(&vk::DynamicState::LINE_WIDTH) {
        1.0
    } else {
        device.clamp_line_width(r.line_width)
    };
    vk::PipelineRasterizationStateCreateInfo::default()
        .polygon_mode(r.polygon_mode)
        .cull_mode(r.cull_mode)
        .front_face(r.front_face)
        .line_width(line_width)
        .depth_bias_enable(r.depth_bias.is_some())
        .depth_bias_constant_factor(bias.constant)
        .depth_bias_slope_factor(bias.slope)
        .depth_bias_clamp(clamp)
}

/// Depth and stencil tests (GL: `glDepthFunc`, `glDepthMask`, `glStencilFunc`,
/// `glStencilOp`, `glStencilMask`); the stencil state is the same for both faces.
pub(super) fn depth_stencil(
    desc: &PipelineDesc,
) -> vk::PipelineDepthStencilStateCreateInfo<'static> {
    let st = desc.stencil.unwrap_or(StencilTest {
        compare: vk::CompareOp::ALWAYS,
        pass: vk::StencilOp::KEEP,
        reference: 0,
        compare_mask: 0,
        write_mask: 0,
    });
    let face = vk::StencilOpState::default()
        .fail_op(vk::StencilOp::KEEP)
        .depth_fail_op(vk::StencilOp::KEEP)
        .pass_op(st.pass)
        .compare_op(st.compare)
        .compare_mask(st.compare_mask)
        .write_mask(st.write_mask)
        .reference(st.reference);
    vk::PipelineDepthStencilStateCreateInfo::default()
        .depth_test_enable(desc.depth.test)
        .depth_write_enable(desc.depth.write)
        .depth_compare_op(desc.depth.compare)
        .stencil_test_enable(desc.stencil.is_some())
        .front(face)
        .back(face)
}

/// The colour attachment's blending (GL: `glBlendFuncSeparate`, `glBlendEquationSeparate`,
/// `glColorMask`).
pub(super) fn blend_attachment(blend: &BlendState) -> vk::PipelineColorBlendAttachmentState {
    let eq = blend.equation.unwrap_or(BlendEquation::OVER);
    vk::PipelineColorBlendAttachmentState::default()
        .blend_enable(blend.equation.is_some())
        .src_color_blend_factor(eq.color.src)
        .dst_color_blend_factor(eq.color.dst)
        .color_blend_op(eq.color.op)
        .src_alpha_blend_factor(eq.alpha.src)
        .dst_alpha_blend_factor(eq.alpha.dst)
        .alpha_blend_op(eq.alpha.op)
        .color_write_mask(blend.write_mask)
}
