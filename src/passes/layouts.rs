//! The descriptor-set and pipeline layouts the passes share.
//!
//! GL equivalent: the binding points a program's uniforms and samplers are attached to
//! (`glUniformBlockBinding`, `glUniform1i(sampler, unit)`). Vulkan declares them up front:
//! set 0 holds the frame's uniform block for every pass; set 1 the material's texture (model
//! and outline passes) or the line buffers (line extraction and drawing).

use std::sync::Arc;

use vk_core::descriptors::DescriptorSetLayout;
use vk_core::device::Device;
use vk_core::pipeline::PipelineLayout;
use vk_core::vk;

/// Bytes of the per-draw push constants (`glsl/frame.glsl`'s `Material`).
pub const PUSH_CONSTANT_BYTES: u32 = 32;

/// The shared layouts (each pipeline layout holds its set layouts, each pipeline its
/// layout: no drop order to keep).
pub struct Layouts {
    /// Set 0 + the material set + push constants: model, outline and hull pipelines.
    pub model: Arc<PipelineLayout>,
    /// Set 0 + the line set + push constants: extraction and segment pipelines.
    pub lines: Arc<PipelineLayout>,
    /// Set 0 + the cull set + the lines' reach (compute push constant): the outline's
    /// occlusion culling (`outline/cull.rs`).
    pub cull: Arc<PipelineLayout>,
    /// Set 0 + the cull set + the model's push constants: the outline's edges drawn once
    /// each, from the culling's edge list (`outline/cull.rs`); compatible with `model`
    /// for set 0, so the frame's set stays bound.
    pub outline_edges: Arc<PipelineLayout>,
    /// Set 0: the frame's uniform buffer (vertex, fragment and compute stages).
    pub frame_set: Arc<DescriptorSetLayout>,
    /// Set 1 of the model pass: the material's texture.
    pub material_set: Arc<DescriptorSetLayout>,
    /// Set 1 of the line pipelines: vertices, surface, indices, segments, the indirect
    /// draw, adjacency, per-face offsets, per-face materials, the view data (storage
    /// buffers 0–8).
    pub line_set: Arc<DescriptorSetLayout>,
    /// Set 1 of the outline culling: vertices, indices, the depth copy, its two max-depth
    /// levels, the faces kept, their indirect draw, the column maxima, and for each edge
    /// once the faces' offsets, the adjacency, the edges and their draw (storage buffers
    /// 0–11).
    pub cull_set: Arc<DescriptorSetLayout>,
}

impl Layouts {
    /// Creates every layout.
    pub fn new(device: &Arc<Device>) -> crate::Result<Self> {
        let frame_set = Arc::new(DescriptorSetLayout::new(
            device,
            "set 0: frame uniforms",
            &[vk::DescriptorSetLayoutBinding::default()
                .binding(0)
                .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                .descriptor_count(1)
                .stage_flags(
                    vk::ShaderStageFlags::VERTEX
                        | vk::ShaderStageFlags::FRAGMENT
                        | vk::ShaderStageFlags::COMPUTE,
                )],
        )?);
        let material_set = Arc::new(material_set_layout(device)?);
        // Storage buffers 0..n, read by compute and vertex stages.
        let storage = |n: u32| -> Vec<_> {
            (0..n)
                .map(|b| {
                    vk::DescriptorSetLayoutBinding::default()
                        .binding(b)
                        .descriptor_type(vk::DescriptorType::STORAGE_BUFFER)
                        .descriptor_count(1)
                        .stage_flags(vk::ShaderStageFlags::COMPUTE | vk::ShaderStageFlags::VERTEX)
                })
                .collect()
        };
        let bindings = storage(9);
        let line_set = Arc::new(DescriptorSetLayout::new(
            device,
            "set 1: line buffers",
            &bindings,
        )?);
        let cull_bindings = storage(11);
        let cull_set = Arc::new(DescriptorSetLayout::new(
            device,
            "set 1: outline culling buffers",
            &cull_bindings,
        )?);
        let push = [vk::PushConstantRange::default()
            .stage_flags(vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT)
            .offset(0)
            .size(PUSH_CONSTANT_BYTES)];
        let model = PipelineLayout::new(
            device,
            "layout: model, outline (frame, material)",
            &[&frame_set, &material_set],
            &push,
        )?;
        let lines = PipelineLayout::new(
            device,
            "layout: lines (frame, line buffers)",
            &[&frame_set, &line_set],
            &push,
        )?;
        let reach = [vk::PushConstantRange::default()
            .stage_flags(vk::ShaderStageFlags::COMPUTE)
            .offset(0)
            .size(16)];
        let cull = PipelineLayout::new(
            device,
            "layout: outline culling (frame, culling buffers)",
            &[&frame_set, &cull_set],
            &reach,
        )?;
        let outline_edges = PipelineLayout::new(
            device,
            "layout: outline edges (frame, culling buffers, material push constants)",
            &[&frame_set, &cull_set],
            &push,
        )?;
        Ok(Self {
            model,
            lines,
            cull,
            outline_edges,
            frame_set,
            material_set,
            line_set,
            cull_set,
        })
    }
}

pub use crate::gpu_mesh::materials::material_set_layout;
