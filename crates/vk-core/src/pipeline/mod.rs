//! Graphics pipelines described as plain data.
//!
//! A [`PipelineDesc`] holds every piece of fixed-function state a pass uses: the GL 3
//! renderer set the same state with individual calls (`glPolygonMode`, `glCullFace`,
//! `glLineWidth`, `glPolygonOffset`, `glDepthFunc`, `glBlendFunc`, `glVertexAttribPointer`)
//! right before drawing. Vulkan bakes it into an immutable `VkPipeline`, apart from the
//! states listed as dynamic. Because the description is data, `Display` prints exactly what
//! a pass uses, and [`Pipeline::new`] is the only place that turns it into create-infos.

use std::ffi::CStr;
use std::sync::Arc;

use ash::vk;

mod blend;
mod display;

pub use blend::{BlendEquation, BlendFactors, BlendState};

use crate::descriptors::DescriptorSetLayout;
use crate::device::Device;
use crate::error::{Check, Result, VkError};
use crate::shader::ShaderModule;

/// Depth bias (GL: `glEnable(GL_POLYGON_OFFSET_*)` + `glPolygonOffset(slope, constant)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthBias {
    /// `depthBiasConstantFactor`: multiples of the depth format's minimum resolvable step.
    pub constant: f32,
    /// `depthBiasSlopeFactor`: multiples of the polygon's maximum depth slope.
    pub slope: f32,
    /// `depthBiasClamp` (0 = no clamp; non-zero needs the `depthBiasClamp` feature).
    pub clamp: f32,
}

/// Rasterization state (GL: `glPolygonMode`, `glCullFace`, `glFrontFace`, `glLineWidth`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterState {
    /// FILL, LINE (needs `fillModeNonSolid`) or POINT.
    pub polygon_mode: vk::PolygonMode,
    /// Which faces are discarded.
    pub cull_mode: vk::CullModeFlags,
    /// Which winding is front-facing.
    pub front_face: vk::FrontFace,
    /// Line width when LINE_WIDTH is not dynamic (> 1 needs `wideLines`).
    pub line_width: f32,
    /// Depth bias, if enabled.
    pub depth_bias: Option<DepthBias>,
}

/// Depth test state (GL: `glEnable(GL_DEPTH_TEST)`, `glDepthFunc`, `glDepthMask`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthState {
    /// Depth test on.
    pub test: bool,
    /// Depth writes on.
    pub write: bool,
    /// The comparison.
    pub compare: vk::CompareOp,
}

impl DepthState {
    /// GL's `glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); glDepthMask(GL_TRUE)`.
    pub const LESS: Self = Self {
        test: true,
        write: true,
        compare: vk::CompareOp::LESS,
    };
}

impl RasterState {
    /// Filled triangles, no culling, counter-clockwise front faces, 1-px lines, no depth
    /// bias: GL's defaults after `glFrontFace(GL_CCW)`.
    pub const FILL: Self = Self {
        polygon_mode: vk::PolygonMode::FILL,
        cull_mode: vk::CullModeFlags::NONE,
        front_face: vk::FrontFace::COUNTER_CLOCKWISE,
        line_width: 1.0,
        depth_bias: None,
    };
}

/// One vertex attribute (GL: `glVertexAttribPointer(location, …, offset)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VertexAttribute {
    /// Which vertex buffer binding it reads.
    pub binding: u32,
    /// Shader input location.
    pub location: u32,
    /// Data format.
    pub format: vk::Format,
    /// Byte offset in the vertex.
    pub offset: u32,
}

/// Vertex input: interleaved bindings (GL: the VAO's layout).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexInput {
    /// Bytes per vertex of each binding, in binding order (0, 1, ...).
    pub strides: Vec<u32>,
    /// The attributes the vertex shader consumes.
    pub attributes: Vec<VertexAttribute>,
}

impl VertexInput {
    /// No vertex buffers: the vertex shader builds its vertices from `gl_VertexIndex` and
    /// storage buffers (GL: a draw with an empty VAO bound).
    pub fn none() -> Self {
        Self {
            strides: vec![],
            attributes: vec![],
        }
    }
}

/// One specialization constant: a value fixed when the pipeline is built
/// (`layout(constant_id = ID) const ...` in GLSL).
///
/// GL 3 has no equivalent: a GL program keeps every branch and a uniform picks one per draw
/// (`glUniform1i(u_model, ...)`). A Vulkan pipeline can fix such values at creation, and the
/// driver's compiler then drops the code the value turns off: a style's pipeline runs only
/// the code that style uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SpecConstant {
    /// `constant_id` in the shader.
    pub id: u32,
    /// The GLSL name, for printing.
    pub name: &'static str,
    /// The value: a 32-bit int, uint or bool (`VkBool32`: 0 or 1).
    pub value: u32,
}

/// Everything needed to build one graphics pipeline.
#[derive(Clone, Debug, PartialEq)]
pub struct PipelineDesc {
    /// For messages and printing.
    pub name: String,
    /// Primitive topology (GL: the `mode` of `glDrawElements`).
    pub topology: vk::PrimitiveTopology,
    /// Vertex layout.
    pub vertex_input: VertexInput,
    /// Rasterization.
    pub raster: RasterState,
    /// Depth test.
    pub depth: DepthState,
    /// Blending.
    pub blend: BlendState,
    /// States set at record time with `vkCmdSet*`.
    pub dynamic: Vec<vk::DynamicState>,
    /// MSAA samples of the target.
    pub samples: vk::SampleCountFlags,
    /// Colour attachment format (dynamic rendering).
    pub color_format: vk::Format,
    /// Depth attachment format.
    pub depth_format: vk::Format,
    /// Specialization constants, given to both stages (a stage ignores ids it does not
    /// declare).
    pub specialization: Vec<SpecConstant>,
}

/// A `VkPipelineLayout`: the descriptor set layouts and push-constant ranges.
pub struct PipelineLayout {
    device: Arc<Device>,
    layout: vk::PipelineLayout,
}

impl PipelineLayout {
    /// Creates a layout called `name` (the name validation messages and frame debuggers
    /// show).
    pub fn new(
        device: &Arc<Device>,
        name: &str,
        sets: &[&DescriptorSetLayout],
        push_constants: &[vk::PushConstantRange],
    ) -> Result<Self> {
        let raw_sets: Vec<_> = sets.iter().map(|s| s.raw()).collect();
        let info = vk::PipelineLayoutCreateInfo::default()
            .set_layouts(&raw_sets)
            .push_constant_ranges(push_constants);
        // SAFETY: valid device; the set layouts are alive.
        let layout = unsafe { device.raw().create_pipeline_layout(&info, None) }
            .check("vkCreatePipelineLayout")?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(layout, name) };
        Ok(Self {
            device: device.clone(),
            layout,
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::PipelineLayout {
        self.layout
    }
}

impl Drop for PipelineLayout {
    fn drop(&mut self) {
        // SAFETY: owners drop pipelines and wait for the device first.
        unsafe { self.device.raw().destroy_pipeline_layout(self.layout, None) };
    }
}

/// A graphics `VkPipeline` built from a [`PipelineDesc`].
pub struct Pipeline {
    device: Arc<Device>,
    pipeline: vk::Pipeline,
    desc: PipelineDesc,
}

const ENTRY: &CStr = c"main";

impl Pipeline {
    /// Builds the pipeline. Fails with a clear message if the state needs a feature the
    /// device lacks (callers choose a fallback before getting here).
    pub fn new(
        device: &Arc<Device>,
        layout: &PipelineLayout,
        desc: &PipelineDesc,
        vertex: &ShaderModule,
        fragment: Option<&ShaderModule>,
    ) -> Result<Self> {
        let features = device.features();
        let r = &desc.raster;
        if r.polygon_mode != vk::PolygonMode::FILL && !features.fill_mode_non_solid {
            return Err(VkError::Unsupported(format!(
                "pipeline '{}' needs fillModeNonSolid for polygonMode {:?}",
                desc.name, r.polygon_mode
            )));
        }
        let spec = SpecializationData::new(&desc.specialization);
        let spec_info = spec.info();
        let mut stages = vec![vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::VERTEX)
            .module(vertex.raw())
            .name(ENTRY)
            .specialization_info(&spec_info)];
        // No fragment shader: a depth-only pipeline (legal in Vulkan; GL needs a program
        // with an empty fragment stage and glColorMask(GL_FALSE, ...)).
        if let Some(fragment) = fragment {
            stages.push(
                vk::PipelineShaderStageCreateInfo::default()
                    .stage(vk::ShaderStageFlags::FRAGMENT)
                    .module(fragment.raw())
                    .name(ENTRY)
                    .specialization_info(&spec_info),
            );
        }
        let bindings: Vec<_> = desc
            .vertex_input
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
        let attributes: Vec<_> = desc
            .vertex_input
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
        let vertex_input = vk::PipelineVertexInputStateCreateInfo::default()
            .vertex_binding_descriptions(&bindings)
            .vertex_attribute_descriptions(&attributes);
        let input_assembly =
            vk::PipelineInputAssemblyStateCreateInfo::default().topology(desc.topology);
        // Viewport and scissor are always dynamic: the same pipeline serves any target size.
        let viewport = vk::PipelineViewportStateCreateInfo::default()
            .viewport_count(1)
            .scissor_count(1);
        let bias = r.depth_bias.unwrap_or(DepthBias {
            constant: 0.0,
            slope: 0.0,
            clamp: 0.0,
        });
        let clamp = if features.depth_bias_clamp {
            bias.clamp
        } else {
            0.0
        };
        let line_width = if desc.dynamic.contains(&vk::DynamicState::LINE_WIDTH) {
            1.0
        } else {
            device.clamp_line_width(r.line_width)
        };
        let raster = vk::PipelineRasterizationStateCreateInfo::default()
            .polygon_mode(r.polygon_mode)
            .cull_mode(r.cull_mode)
            .front_face(r.front_face)
            .line_width(line_width)
            .depth_bias_enable(r.depth_bias.is_some())
            .depth_bias_constant_factor(bias.constant)
            .depth_bias_slope_factor(bias.slope)
            .depth_bias_clamp(clamp);
        let multisample =
            vk::PipelineMultisampleStateCreateInfo::default().rasterization_samples(desc.samples);
        let depth = vk::PipelineDepthStencilStateCreateInfo::default()
            .depth_test_enable(desc.depth.test)
            .depth_write_enable(desc.depth.write)
            .depth_compare_op(desc.depth.compare);
        let eq = desc.blend.equation.unwrap_or(BlendEquation::OVER);
        let blend_attachment = [vk::PipelineColorBlendAttachmentState::default()
            .blend_enable(desc.blend.equation.is_some())
            .src_color_blend_factor(eq.color.src)
            .dst_color_blend_factor(eq.color.dst)
            .color_blend_op(eq.color.op)
            .src_alpha_blend_factor(eq.alpha.src)
            .dst_alpha_blend_factor(eq.alpha.dst)
            .alpha_blend_op(eq.alpha.op)
            .color_write_mask(desc.blend.write_mask)];
        let blend = vk::PipelineColorBlendStateCreateInfo::default().attachments(&blend_attachment);
        let mut dynamic_states = vec![vk::DynamicState::VIEWPORT, vk::DynamicState::SCISSOR];
        dynamic_states.extend(desc.dynamic.iter().copied());
        let dynamic = vk::PipelineDynamicStateCreateInfo::default().dynamic_states(&dynamic_states);
        let color_formats = [desc.color_format];
        let mut rendering = vk::PipelineRenderingCreateInfo::default()
            .color_attachment_formats(&color_formats)
            .depth_attachment_format(desc.depth_format);
        let info = vk::GraphicsPipelineCreateInfo::default()
            .stages(&stages)
            .vertex_input_state(&vertex_input)
            .input_assembly_state(&input_assembly)
            .viewport_state(&viewport)
            .rasterization_state(&raster)
            .multisample_state(&multisample)
            .depth_stencil_state(&depth)
            .color_blend_state(&blend)
            .dynamic_state(&dynamic)
            .layout(layout.raw())
            .push_next(&mut rendering);
        // SAFETY: the device, layout, modules and the device's pipeline cache are alive
        // (`device` owns the cache; the caller's borrows keep the rest); every pointer in
        // `info` refers to locals that outlive the call; the cache is internally synchronized
        // (no EXTERNALLY_SYNCHRONIZED flag), so concurrent creation is allowed.
        let pipelines = unsafe {
            device
                .raw()
                .create_graphics_pipelines(device.pipeline_cache(), &[info], None)
        }
        .map_err(|(_, result)| VkError::Call {
            call: "vkCreateGraphicsPipelines",
            result,
        })?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(pipelines[0], &format!("pipeline: {}", desc.name)) };
        Ok(Self {
            device: device.clone(),
            pipeline: pipelines[0],
            desc: desc.clone(),
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Pipeline {
        self.pipeline
    }

    /// The description it was built from.
    pub fn desc(&self) -> &PipelineDesc {
        &self.desc
    }
}

/// The bytes and map entries of a `VkSpecializationInfo`, kept together so the info's
/// pointers stay valid while it is used.
pub(crate) struct SpecializationData {
    entries: Vec<vk::SpecializationMapEntry>,
    data: Vec<u8>,
}

impl SpecializationData {
    /// Packs `constants` as consecutive 32-bit values.
    pub(crate) fn new(constants: &[SpecConstant]) -> Self {
        let entries = constants
            .iter()
            .enumerate()
            .map(|(i, c)| vk::SpecializationMapEntry {
                constant_id: c.id,
                offset: 4 * i as u32,
                size: 4,
            })
            .collect();
        let data = constants
            .iter()
            .flat_map(|c| c.value.to_ne_bytes())
            .collect();
        Self { entries, data }
    }

    /// The create-info, borrowing `self`.
    pub(crate) fn info(&self) -> vk::SpecializationInfo<'_> {
        vk::SpecializationInfo::default()
            .map_entries(&self.entries)
            .data(&self.data)
    }
}

impl Drop for Pipeline {
    fn drop(&mut self) {
        // SAFETY: owners wait for the device before dropping pipelines.
        unsafe { self.device.raw().destroy_pipeline(self.pipeline, None) };
    }
}
