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
mod mapping;
mod state;

pub use blend::{BlendEquation, BlendFactors, BlendState};
pub use state::{
    DepthBias, DepthState, LineMode, RasterState, SpecConstant, StencilTest, VertexAttribute,
    VertexInput,
};

use crate::descriptors::DescriptorSetLayout;
use crate::device::Device;
use crate::error::{Check, Result, VkError};
use crate::shader::ShaderModule;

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
    /// Stencil test (None: off); needs a depth format with a stencil aspect.
    pub stencil: Option<StencilTest>,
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
    /// Its set layouts, held (sets bound with it are checked against them).
    sets: Vec<Arc<DescriptorSetLayout>>,
    /// Bytes of push constants it declares (pushes are checked against it).
    push_bytes: u32,
}

impl PipelineLayout {
    /// Creates a layout called `name` (the name validation messages and frame debuggers
    /// show).
    pub fn new(
        device: &Arc<Device>,
        name: &str,
        sets: &[&Arc<DescriptorSetLayout>],
        push_constants: &[vk::PushConstantRange],
    ) -> Result<Arc<Self>> {
        let raw_sets: Vec<_> = sets.iter().map(|s| s.raw()).collect();
        let info = vk::PipelineLayoutCreateInfo::default()
            .set_layouts(&raw_sets)
            .push_constant_ranges(push_constants);
        // SAFETY: valid device; the set layouts are alive.
        let layout = unsafe { device.raw().create_pipeline_layout(&info, None) }
            .check("vkCreatePipelineLayout")?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(layout, name) };
        Ok(Arc::new(Self {
            device: device.clone(),
            layout,
            sets: sets.iter().map(|s| Arc::clone(s)).collect(),
            push_bytes: push_constants
                .iter()
                .map(|r| r.offset + r.size)
                .max()
                .unwrap_or(0),
        }))
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::PipelineLayout {
        self.layout
    }

    /// The layout of set `index` (None past the last set).
    pub fn set_layout(&self, index: u32) -> Option<&DescriptorSetLayout> {
        self.sets.get(index as usize).map(|s| &**s)
    }

    /// Bytes of push constants the layout declares.
    pub fn push_constant_bytes(&self) -> u32 {
        self.push_bytes
    }
}

impl Drop for PipelineLayout {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for); every `Pipeline` made with this
        // layout holds its Arc, so none is alive.
        unsafe { self.device.raw().destroy_pipeline_layout(self.layout, None) };
    }
}

/// A graphics `VkPipeline` built from a [`PipelineDesc`].
pub struct Pipeline {
    device: Arc<Device>,
    pipeline: vk::Pipeline,
    /// Its layout, held: it outlives the pipeline whatever order their owners drop in.
    layout: Arc<PipelineLayout>,
    desc: PipelineDesc,
    created_in: std::time::Duration,
}

const ENTRY: &CStr = c"main";

impl Pipeline {
    /// Builds the pipeline. Fails with a clear message if the state needs a feature the
    /// device lacks (callers choose a fallback before getting here).
    pub fn new(
        device: &Arc<Device>,
        layout: &Arc<PipelineLayout>,
        desc: &PipelineDesc,
        vertex: &ShaderModule,
        fragment: Option<&ShaderModule>,
    ) -> Result<Self> {
        let started = std::time::Instant::now();
        mapping::check_supported(desc, &device.features())?;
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
        let (bindings, attributes) = mapping::vertex_input(&desc.vertex_input);
        let vertex_input = vk::PipelineVertexInputStateCreateInfo::default()
            .vertex_binding_descriptions(&bindings)
            .vertex_attribute_descriptions(&attributes);
        let input_assembly =
            vk::PipelineInputAssemblyStateCreateInfo::default().topology(desc.topology);
        // Viewport and scissor are always dynamic: the same pipeline serves any target size.
        let viewport = vk::PipelineViewportStateCreateInfo::default()
            .viewport_count(1)
            .scissor_count(1);
        let r = &desc.raster;
        let mut line_state = vk::PipelineRasterizationLineStateCreateInfoEXT::default()
            .line_rasterization_mode(vk::LineRasterizationModeEXT::BRESENHAM);
        let mut provoking_state =
            vk::PipelineRasterizationProvokingVertexStateCreateInfoEXT::default()
                .provoking_vertex_mode(vk::ProvokingVertexModeEXT::LAST_VERTEX);
        let mut raster = mapping::rasterization(desc, device);
        if r.line_mode == LineMode::Bresenham {
            raster = raster.push_next(&mut line_state);
        }
        if r.provoking_last {
            raster = raster.push_next(&mut provoking_state);
        }
        let multisample =
            vk::PipelineMultisampleStateCreateInfo::default().rasterization_samples(desc.samples);
        let depth = mapping::depth_stencil(desc);
        let blend_attachment = [mapping::blend_attachment(&desc.blend)];
        let blend = vk::PipelineColorBlendStateCreateInfo::default().attachments(&blend_attachment);
        let mut dynamic_states = vec![vk::DynamicState::VIEWPORT, vk::DynamicState::SCISSOR];
        dynamic_states.extend(desc.dynamic.iter().copied());
        let dynamic = vk::PipelineDynamicStateCreateInfo::default().dynamic_states(&dynamic_states);
        let color_formats = [desc.color_format];
        // A depth/stencil format is both attachments of the rendering (rendering.rs), so
        // every pipeline drawing into it names it as both.
        let stencil_format = if crate::target::has_stencil(desc.depth_format) {
            desc.depth_format
        } else {
            vk::Format::UNDEFINED
        };
        let mut rendering = vk::PipelineRenderingCreateInfo::default()
            .color_attachment_formats(&color_formats)
            .depth_attachment_format(desc.depth_format)
            .stencil_attachment_format(stencil_format);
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
            layout: layout.clone(),
            desc: desc.clone(),
            created_in: started.elapsed(),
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

    /// The layout it was built with (what its descriptor sets and push constants bind to).
    pub fn layout(&self) -> &PipelineLayout {
        &self.layout
    }

    /// How long `vkCreateGraphicsPipelines` (and the checks before it) took: the driver
    /// compiles the SPIR-V here (a pipeline-cache hit skips most of it).
    pub fn created_in(&self) -> std::time::Duration {
        self.created_in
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
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none uses the pipeline.
        unsafe { self.device.raw().destroy_pipeline(self.pipeline, None) };
    }
}
