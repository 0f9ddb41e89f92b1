//! The renderer: pipelines, the uniform block, and the one `record` that draws a scene
//! into any target — an offscreen image (headless, tests) or a swapchain image (window).

use std::sync::Arc;

use vk_core::buffer::Buffer;
use vk_core::compute::ComputePipeline;
use vk_core::descriptors::{DescriptorPool, DescriptorSetLayout};
use vk_core::device::Device;
use vk_core::pipeline::{Pipeline, PipelineDesc, PipelineLayout};
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::target::TargetViews;
use vk_core::{vk, MemoryLocation};

use crate::camera::Camera;
use crate::frame::{frame_bytes, outline_widths, FRAME_UNIFORMS_SIZE};
use crate::gpu_mesh::{line_set_layout, material_set_layout, GpuMesh};
use crate::passes::{self, TargetFormat};
use crate::shaders;
use crate::style::{LineMethod, OutlineMethod, Style};

/// What to draw: a mesh seen by a camera, in a style (which holds the lights).
#[derive(Clone, Copy)]
pub struct Scene<'a> {
    /// The model.
    pub mesh: &'a GpuMesh,
    /// The camera.
    pub camera: Camera,
    /// Shading, lights and outline parameters.
    pub style: &'a Style,
}

/// Per-frame-in-flight resources: a uniform buffer and the descriptor set pointing at it.
struct FrameSlot {
    ubo: Buffer,
    set: vk::DescriptorSet,
}

/// Pipelines and per-frame resources for one target format.
pub struct Renderer {
    device: Arc<Device>,
    target: TargetFormat,
    // Declaration order is drop order: pipelines before their layout, sets' pool before
    // the set layout.
    outline: Option<Pipeline>,
    hull: Pipeline,
    model: Pipeline,
    segments_compute: ComputePipeline,
    report_compute: ComputePipeline,
    segments: Pipeline,
    segments_hidden: Pipeline,
    slots: Vec<FrameSlot>,
    _pool: DescriptorPool,
    layout: PipelineLayout,
    line_layout: PipelineLayout,
    _line_set_layout: DescriptorSetLayout,
    _set_layout: DescriptorSetLayout,
    _material_layout: DescriptorSetLayout,
}

impl Renderer {
    /// Builds the pipelines for `target` and `frames` frames in flight.
    pub fn new(device: &Arc<Device>, target: TargetFormat, frames: usize) -> crate::Result<Self> {
        let set_layout = DescriptorSetLayout::new(
            device,
            &[vk::DescriptorSetLayoutBinding::default()
                .binding(0)
                .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                .descriptor_count(1)
                .stage_flags(
                    vk::ShaderStageFlags::VERTEX
                        | vk::ShaderStageFlags::FRAGMENT
                        | vk::ShaderStageFlags::COMPUTE,
                )],
        )?;
        let push = [vk::PushConstantRange::default()
            .stage_flags(vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT)
            .offset(0)
            .size(32)];
        let material_layout = material_set_layout(device)?;
        let layout = PipelineLayout::new(device, &[&set_layout, &material_layout], &push)?;
        let pool = DescriptorPool::new(
            device,
            frames as u32,
            &[vk::DescriptorPoolSize {
                ty: vk::DescriptorType::UNIFORM_BUFFER,
                descriptor_count: frames as u32,
            }],
        )?;
        let mut slots = Vec::with_capacity(frames);
        for _ in 0..frames {
            let ubo = Buffer::new(
                device,
                "frame uniforms",
                FRAME_UNIFORMS_SIZE as u64,
                vk::BufferUsageFlags::UNIFORM_BUFFER,
                MemoryLocation::CpuToGpu,
            )?;
            let set = pool.allocate(&set_layout)?;
            pool.write_uniform_buffer(set, 0, ubo.raw(), FRAME_UNIFORMS_SIZE as u64);
            slots.push(FrameSlot { ubo, set });
        }

        let model = Pipeline::new(
            device,
            &layout,
            &passes::model::pipeline_desc(target),
            &ShaderModule::new(device, shaders::MODEL_VERT)?,
            &ShaderModule::new(device, shaders::MODEL_FRAG)?,
        )?;
        let outline = if device.features().fill_mode_non_solid {
            Some(Pipeline::new(
                device,
                &layout,
                &passes::outline::pipeline_desc(target),
                &ShaderModule::new(device, shaders::OUTLINE_VERT)?,
                &ShaderModule::new(device, shaders::OUTLINE_FRAG)?,
            )?)
        } else {
            log::warn!("no fillModeNonSolid: the outline pass is skipped");
            None
        };
        let line_set_layout = line_set_layout(device)?;
        let line_layout = PipelineLayout::new(device, &[&set_layout, &line_set_layout], &push)?;
        let segments_compute = ComputePipeline::new(
            device,
            &line_layout,
            &ShaderModule::new(device, shaders::SEGMENTS_COMP)?,
        )?;
        let report_compute = ComputePipeline::new(
            device,
            &line_layout,
            &ShaderModule::new(device, shaders::REPORT_LINES_COMP)?,
        )?;
        let segments_vert = ShaderModule::new(device, shaders::SEGMENTS_VERT)?;
        let segments = Pipeline::new(
            device,
            &line_layout,
            &passes::lines::pipeline_desc(target, false),
            &segments_vert,
            &ShaderModule::new(device, shaders::SEGMENTS_FRAG)?,
        )?;
        let segments_hidden = Pipeline::new(
            device,
            &line_layout,
            &passes::lines::pipeline_desc(target, true),
            &segments_vert,
            &ShaderModule::new(device, shaders::SEGMENTS_HIDDEN_FRAG)?,
        )?;
        let hull = Pipeline::new(
            device,
            &layout,
            &passes::outline::hull_pipeline_desc(target),
            &ShaderModule::new(device, shaders::HULL_VERT)?,
            &ShaderModule::new(device, shaders::OUTLINE_FRAG)?,
        )?;
        Ok(Self {
            device: device.clone(),
            target,
            outline,
            hull,
            model,
            segments_compute,
            report_compute,
            segments,
            segments_hidden,
            slots,
            _pool: pool,
            layout,
            line_layout,
            _line_set_layout: line_set_layout,
            _set_layout: set_layout,
            _material_layout: material_layout,
        })
    }

    /// The target format the pipelines were built for.
    pub fn target(&self) -> TargetFormat {
        self.target
    }

    /// The state of every pipeline, in drawing order.
    pub fn pipeline_descs(&self) -> Vec<&PipelineDesc> {
        self.outline
            .iter()
            .chain([
                &self.hull,
                &self.model,
                &self.segments_hidden,
                &self.segments,
            ])
            .map(Pipeline::desc)
            .collect()
    }

    /// Writes the uniform block of frame `slot` for `scene` at `extent`. The caller makes
    /// sure the GPU no longer reads that slot (a fence per frame in flight).
    pub fn prepare(
        &mut self,
        slot: usize,
        scene: &Scene<'_>,
        extent: vk::Extent2D,
    ) -> crate::Result<()> {
        let bytes = frame_bytes(
            &scene.camera,
            scene.style,
            &scene.mesh.bounds,
            [extent.width, extent.height],
            &scene.mesh.palette,
            scene.mesh.feature_size,
        );
        self.slots[slot].ubo.write(0, &bytes)?;
        Ok(())
    }

    /// Records the whole frame into `rec`: clear, outline pass, model pass. The final image
    /// is left in `COLOR_ATTACHMENT_OPTIMAL`.
    pub fn record(&self, rec: &Recorder<'_>, slot: usize, views: &TargetViews, scene: &Scene<'_>) {
        let extracted = passes::lines::uses_segments(scene.style);
        if extracted {
            let compute = match scene.style.lines.method {
                LineMethod::Report => &self.report_compute,
                _ => &self.segments_compute,
            };
            passes::lines::extract(
                rec,
                compute,
                &self.line_layout,
                self.slots[slot].set,
                scene.mesh,
            );
        }
        let bg = scene.style.background;
        rec.begin_rendering(views, [bg[0], bg[1], bg[2], 1.0]);
        rec.set_viewport_gl(views.extent);
        rec.bind_vertex_buffers(&[&scene.mesh.vertices, &scene.mesh.surface]);
        rec.bind_index_buffer(&scene.mesh.indices);
        let set = self.slots[slot].set;
        let o = &scene.style.outline;
        if o.enabled {
            match (o.method, &self.outline) {
                (OutlineMethod::Lines, Some(outline)) => {
                    let (width, _, _) = outline_widths(
                        &scene.camera,
                        scene.style,
                        &scene.mesh.bounds,
                        [views.extent.width, views.extent.height],
                    );
                    rec.bind_pipeline(outline);
                    rec.bind_descriptor_set(&self.layout, 0, set);
                    passes::outline::record(rec, scene.mesh, o, width);
                }
                _ => {
                    // The hull also serves where the device cannot draw lines.
                    rec.bind_pipeline(&self.hull);
                    rec.bind_descriptor_set(&self.layout, 0, set);
                    passes::outline::record_hull(rec, scene.mesh);
                }
            }
        }
        if scene.style.passes.model {
            rec.bind_pipeline(&self.model);
            rec.bind_descriptor_set(&self.layout, 0, set);
            passes::model::record(rec, &self.layout, scene.mesh, scene.style, extracted);
        }
        if extracted {
            passes::lines::draw(
                rec,
                &self.segments,
                scene.style.lines.hidden.then_some(&self.segments_hidden),
                &self.line_layout,
                set,
                scene.mesh,
            );
        }
        rec.end_rendering();
    }

    /// The device.
    pub fn device(&self) -> &Arc<Device> {
        &self.device
    }
}

impl Drop for Renderer {
    fn drop(&mut self) {
        // The slots' buffers may still be read by a frame in flight.
        let _ = self.device.wait_idle();
    }
}
