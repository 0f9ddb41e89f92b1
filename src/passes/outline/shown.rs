//! Which back faces' outline lines show in the final picture: what the outline culling
//! (`cull.rs`) is measured against (`toonvk bench`: faces kept, faces shown).
//!
//! The frame's depth is drawn again (the sides the model pass draws), then every back
//! face's lines with the outline's own state — `polygonMode` LINE, front faces culled, the
//! outline's width and depth bias, depth test LESS — into an `R32_UINT` target, each line
//! writing its face's number (`glsl/outline_faces.vert`: the corners pulled from the index
//! buffer, so that the number is the face's). A face shows when its number is left in at
//! least one pixel. GL has no direct counterpart: it would take an integer FBO
//! (`GL_R32UI`) and `glVertexAttribIPointer` of a per-corner face number.
//!
//! Before those lines, the same lines are drawn with depth writes off, tested against the
//! model's depth alone, and each fragment that passes marks its face in a storage buffer
//! (`glsl/outline_faces_unoccluded.frag`, where the device has `fragmentStoresAndAtomics`):
//! the faces whose lines are in front of the model somewhere. No culling by the model's
//! depth that keeps the picture can keep fewer; a face among them that does not show is
//! hidden by other faces' lines, which only a test against the lines themselves could
//! find.

use std::sync::Arc;

use vk_core::buffer::Buffer;
use vk_core::descriptors::{DescriptorPool, DescriptorSet, DescriptorSetLayout, Write};
use vk_core::device::Device;
use vk_core::frame_slot::FrameSlot;
use vk_core::pipeline::{BlendState, DepthBias, DepthState, Pipeline, PipelineLayout, VertexInput};
use vk_core::shader::ShaderModule;
use vk_core::target::OffscreenTarget;
use vk_core::{vk, MemoryLocation};

use crate::gpu_mesh::GpuMesh;
use crate::passes::{Layouts, TargetFormat};
use crate::shaders;

/// The face-number target's colour format.
pub const FACE_FORMAT: vk::Format = vk::Format::R32_UINT;

/// The measurement's target, pipelines and the mesh's buffers as storage.
pub struct ShownFaces {
    target: OffscreenTarget,
    slot: FrameSlot,
    layout: Arc<PipelineLayout>,
    set_layout: Arc<DescriptorSetLayout>,
    depth: Pipeline,
    lines: Pipeline,
    /// The lines with depth writes off, marking the faces that pass (None without
    /// `fragmentStoresAndAtomics`).
    unoccluded: Option<Pipeline>,
    /// The set of the mesh last measured, by its upload's id, and its face marks.
    set: Option<(u64, DescriptorSet, Buffer)>,
    device: Arc<Device>,
}

/// The faces of one measure, sorted face numbers in index order.
#[derive(Clone, Debug, Default)]
pub struct Shown {
    /// The back faces whose lines are left in at least one pixel.
    pub shown: Vec<u32>,
    /// Those whose lines pass the model's depth test at some pixel (None without
    /// `fragmentStoresAndAtomics`): a superset of `shown`, the fewest a culling by the
    /// model's depth can keep.
    pub unoccluded: Option<Vec<u32>>,
}

/// What the outline of one frame draws: its line width in pixels and its depth bias.
#[derive(Clone, Copy, Debug)]
pub struct OutlineLines {
    /// Line width in pixels.
    pub width: f32,
    /// The outline's depth bias.
    pub bias: DepthBias,
    /// The sides the model pass draws (both for an open mesh drawn two-sided).
    pub cull_mode: vk::CullModeFlags,
}

impl ShownFaces {
    /// The target (`extent`, one sample, `D32_SFLOAT` depth as the culled frame) and the
    /// two pipelines.
    pub fn new(
        device: &Arc<Device>,
        layouts: &Layouts,
        extent: vk::Extent2D,
    ) -> crate::Result<Self> {
        let target = OffscreenTarget::with_formats(
            device,
            extent,
            vk::SampleCountFlags::TYPE_1,
            FACE_FORMAT,
            &[vk::Format::D32_SFLOAT],
        )?;
        let format = TargetFormat {
            color: FACE_FORMAT,
            depth: vk::Format::D32_SFLOAT,
            samples: vk::SampleCountFlags::TYPE_1,
        };
        let storage = |b: u32, stage: vk::ShaderStageFlags| {
            vk::DescriptorSetLayoutBinding::default()
                .binding(b)
                .descriptor_type(vk::DescriptorType::STORAGE_BUFFER)
                .descriptor_count(1)
                .stage_flags(stage)
        };
        let set_layout = Arc::new(DescriptorSetLayout::new(
            device,
            "set 1: shown faces (vertices, indices, face marks)",
            &[
                storage(0, vk::ShaderStageFlags::VERTEX),
                storage(1, vk::ShaderStageFlags::VERTEX),
                storage(2, vk::ShaderStageFlags::FRAGMENT),
            ],
        )?);
        let layout = PipelineLayout::new(
            device,
            "layout: shown faces (frame, vertices and indices)",
            &[&layouts.frame_set, &set_layout],
            &[],
        )?;
        let floor = ShaderModule::new(device, shaders::OUTLINE_VERT)?;
        let depth = Pipeline::new(
            device,
            &layouts.model,
            &super::super::floor::pipeline_desc(format),
            &floor,
            None,
        )?;
        let mut desc = super::pipeline_desc(format);
        desc.name = "outline (face numbers, for the culling's measure)".into();
        desc.vertex_input = VertexInput::none();
        desc.blend = BlendState::OPAQUE;
        let faces_vert = ShaderModule::new(device, shaders::OUTLINE_FACES_VERT)?;
        let lines = Pipeline::new(
            device,
            &layout,
            &desc,
            &faces_vert,
            Some(&ShaderModule::new(device, shaders::OUTLINE_FACES_FRAG)?),
        )?;
        let unoccluded = if device.features().fragment_stores {
            desc.name = "outline (faces in front of the model, for the culling's measure)".into();
            desc.depth = DepthState {
                write: false,
                ..DepthState::LESS
            };
            Some(Pipeline::new(
                device,
                &layout,
                &desc,
                &faces_vert,
                Some(&ShaderModule::new(
                    device,
                    shaders::OUTLINE_FACES_UNOCCLUDED_FRAG,
                )?),
            )?)
        } else {
            None
        };
        Ok(Self {
            target,
            slot: FrameSlot::new(device, "shown faces")?,
            layout,
            set_layout,
            depth,
            lines,
            unoccluded,
            set: None,
            device: device.clone(),
        })
    }

    /// The target's size.
    pub fn extent(&self) -> vk::Extent2D {
        self.target.views().extent
    }

    /// The back faces (numbers in `mesh`'s index order) whose outline lines are left in at
    /// least one pixel, and those whose lines pass the model's depth test; `frame_set`
    /// holds the frame's uniforms (its camera).
    pub fn faces(
        &mut self,
        mesh: &GpuMesh,
        frame_set: &DescriptorSet,
        layouts: &Layouts,
        outline: OutlineLines,
    ) -> crate::Result<Shown> {
        let faces = mesh.triangles as u32;
        if self.set.as_ref().map(|(uid, _, _)| *uid) != Some(mesh.uid) {
            // Host-visible and coherent: zeroed by the host before each measure, read by it
            // after.
            let marks = Buffer::new(
                &self.device,
                "shown faces: marks of the faces in front of the model",
                4 * faces.max(1) as u64,
                vk::BufferUsageFlags::STORAGE_BUFFER,
                MemoryLocation::CpuToGpu,
            )?;
            let pool = DescriptorPool::new(
                &self.device,
                1,
                &[vk::DescriptorPoolSize {
                    ty: vk::DescriptorType::STORAGE_BUFFER,
                    descriptor_count: 3,
                }],
            )?;
            let set = pool.allocate(
                "shown faces set",
                &self.set_layout,
                &[
                    (0, Write::Storage(&mesh.vertices)),
                    (1, Write::Storage(&mesh.indices)),
                    (2, Write::Storage(&marks)),
                ],
            )?;
            self.set = None;
            self.set = Some((mesh.uid, set, marks));
        }
        let Self {
            target,
            slot,
            layout,
            depth,
            lines,
            unoccluded,
            set,
            ..
        } = self;
        let Some((_, mesh_set, marks)) = set.as_mut() else {
            unreachable!("made above")
        };
        marks.mapped_mut()?.fill(0);
        let marks = &*marks;
        let views = target.views();
        let corners = 3 * mesh.triangles as u32;
        slot.record_and_wait(None, |rec| {
            rec.section("shown faces");
            rec.begin_rendering(&views, Some([0.0; 4]), true);
            rec.set_viewport_gl(views.extent);
            rec.bind_vertex_buffers(&[&mesh.vertices, &mesh.surface]);
            rec.bind_index_buffer(&mesh.indices);
            rec.bind_descriptor_set(&layouts.model, 0, frame_set);
            rec.bind_pipeline(depth);
            rec.set_cull_mode(outline.cull_mode);
            rec.draw_indexed(corners, 0);
            // Every back face's lines with the outline's state: first marking the faces
            // in front of the model (depth writes off), then writing face numbers.
            for pipeline in unoccluded.iter().chain([&*lines]) {
                rec.bind_pipeline(pipeline);
                rec.bind_descriptor_set(layout, 0, frame_set);
                rec.bind_descriptor_set(layout, 1, mesh_set);
                rec.set_line_width(outline.width);
                rec.set_depth_bias(outline.bias);
                rec.draw(corners);
            }
            rec.end_rendering();
            rec.memory_barrier(
                vk::PipelineStageFlags2::FRAGMENT_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_WRITE,
                vk::PipelineStageFlags2::HOST,
                vk::AccessFlags2::HOST_READ,
                "the face marks (fragment shader writes) before the host reads them",
            );
        })?;
        let bytes = target.read_back()?;
        let mut faces: Vec<u32> = bytes
            .chunks_exact(4)
            .map(|p| u32::from_le_bytes([p[0], p[1], p[2], p[3]]))
            .filter(|&n| n != 0)
            .map(|n| n - 1)
            .collect();
        faces.sort_unstable();
        faces.dedup();
        let unoccluded = unoccluded.as_ref().map(|_| -> crate::Result<Vec<u32>> {
            Ok(marks
                .mapped()?
                .chunks_exact(4)
                .enumerate()
                .filter(|(_, m)| m.iter().any(|&b| b != 0))
                .map(|(f, _)| f as u32)
                .collect())
        });
        Ok(Shown {
            shown: faces,
            unoccluded: unoccluded.transpose()?,
        })
    }
}
