//! The faces the outline needs: a compute pass that keeps, for the current view, the back
//! faces within [`RINGS`] faces of a front face (`glsl/silhouette.comp`). The outline pass
//! then draws the report's wide back-face lines for these faces only — on a dense mesh a
//! small part of its back faces — so the report's picture costs one small draw instead of
//! a wide line for every back-face edge.
//!
//! GL 3 had no way to do this on the GPU (the report drew every back face); with GL 4.3 it
//! is a compute shader writing an index buffer for `glDrawElementsIndirect`.

use vk_core::compute::ComputePipeline;
use vk_core::descriptors::DescriptorPool;
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::vk;

use crate::gpu_mesh::GpuMesh;
use crate::passes::append::{grown, AppendBuffer, AppendDesc};
use crate::passes::PassContext;
use crate::shaders;

/// How many rings of back faces around the silhouette are drawn. The report's outline is
/// the union of the wide lines of every back face whose lines reach past the front surface:
/// the faces up to a few rings behind the silhouette, which project within half a line
/// width of it. FLIP mean against every back face (640×480, 4× MSAA, no bias clamp), one,
/// two, three rings: skull 0.0092, 0.0025, 0.00014; cat 0.0048, 0.0020, 0.00054.
pub const RINGS: u32 = 3;

/// The first capacity (faces) for a mesh: silhouettes are curves, so about √faces faces
/// lie on one; 64 √faces leaves room for noisy meshes, and the list grows when a view
/// needs more.
pub fn initial_capacity(faces: u32) -> u32 {
    let estimate = (64.0 * (faces as f64).sqrt()) as u32;
    estimate.max(1024).min(faces.max(1))
}

struct Buffers {
    mesh: u64,
    faces: u32,
    /// Face indices; the header is a `VkDrawIndexedIndirectCommand`, the face count, the
    /// capacity, and the count of faces found (offset 28).
    list: AppendBuffer,
    extracted: Option<[f32; 3]>,
    set: vk::DescriptorSet,
    _pool: DescriptorPool,
}

/// The per-view silhouette faces of the current mesh.
pub struct SilhouetteFaces {
    /// Overrides [`initial_capacity`] (tests of the growth path).
    pub first_capacity: Option<u32>,
    pipeline: Option<ComputePipeline>,
    buffers: Option<Buffers>,
    frames: usize,
    shader: ShaderModule,
}

impl SilhouetteFaces {
    /// Loads the shader, for `frames` frames in flight.
    pub fn new(
        device: &std::sync::Arc<vk_core::device::Device>,
        frames: usize,
    ) -> crate::Result<Self> {
        Ok(Self {
            first_capacity: None,
            pipeline: None,
            buffers: None,
            frames,
            shader: ShaderModule::new(device, shaders::SILHOUETTE_COMP)?,
        })
    }

    /// Makes sure the pipeline and `mesh`'s buffers exist (growing the list if frame
    /// `slot`'s last pass found more faces than fit) and returns whether this frame must
    /// find the faces again (the mesh or the eye, in object space, changed).
    pub fn prepare(
        &mut self,
        cx: &PassContext<'_>,
        slot: usize,
        mesh: &GpuMesh,
        eye: [f32; 3],
    ) -> crate::Result<bool> {
        if self.pipeline.is_none() {
            self.pipeline = Some(ComputePipeline::new(
                cx.device,
                &cx.layouts.lines,
                &self.shader,
                &[vk_core::pipeline::SpecConstant {
                    id: 0,
                    name: "RINGS",
                    value: RINGS,
                }],
            )?);
        }
        let wanted = self.buffers.as_mut().and_then(|b| b.list.take_count(slot));
        let stale = self.buffers.as_ref().map(|b| b.mesh) != Some(mesh.uid);
        let capacity = self.buffers.as_ref().map_or(0, |b| b.list.capacity);
        if stale || wanted.is_some_and(|n| n > capacity) {
            cx.device.wait_idle()?;
            let faces = mesh.triangles as u32;
            let capacity = match wanted {
                Some(n) if !stale => grown(n, faces.max(1)),
                _ => self
                    .first_capacity
                    .unwrap_or_else(|| initial_capacity(faces)),
            };
            self.buffers = None;
            let list = AppendBuffer::new(
                cx.device,
                &AppendDesc {
                    name: "silhouette faces",
                    capacity,
                    item_bytes: 12,
                    usage: vk::BufferUsageFlags::INDEX_BUFFER,
                    header_bytes: 32,
                    count_offset: 28,
                },
                self.frames,
            )?;
            let (pool, set) = crate::passes::mesh_set(cx, mesh, [&list.items, &list.header])?;
            self.buffers = Some(Buffers {
                mesh: mesh.uid,
                faces,
                list,
                extracted: None,
                set,
                _pool: pool,
            });
        }
        let b = self.buffers.as_mut().expect("made above");
        // A face list that overflowed is found again (into the larger list).
        let extract = b.extracted != Some(eye) || wanted.is_some_and(|n| n > capacity);
        if extract {
            b.extracted = Some(eye);
            b.list.will_count(slot);
        }
        Ok(extract)
    }

    /// After frame `slot` completed: whether it drew an incomplete outline (the next
    /// `prepare` grows the list and finds the faces again).
    pub fn overflowed(&mut self, slot: usize) -> bool {
        let Some(b) = self.buffers.as_mut() else {
            return false;
        };
        match b.list.take_count(slot) {
            Some(n) if n > b.list.capacity => {
                b.extracted = None;
                b.list.will_count(slot);
                true
            }
            _ => false,
        }
    }

    /// Faces the list holds (0 before the first search).
    pub fn capacity(&self) -> u32 {
        self.buffers.as_ref().map_or(0, |b| b.list.capacity)
    }

    /// The pipeline, once built.
    pub fn pipeline(&self) -> Option<&ComputePipeline> {
        self.pipeline.as_ref()
    }

    /// Records the search (outside rendering).
    pub fn record(
        &self,
        rec: &Recorder<'_>,
        slot: usize,
        frame_set: vk::DescriptorSet,
        layouts: &crate::passes::Layouts,
    ) {
        let b = self.buffers.as_ref().expect("prepared");
        b.list
            .record_reset(rec, &[0, 1, 0, 0, 0, b.faces, b.list.capacity, 0]);
        rec.bind_compute_pipeline(self.pipeline.as_ref().expect("prepared"));
        rec.bind_compute_descriptor_set(&layouts.lines, 0, frame_set);
        rec.bind_compute_descriptor_set(&layouts.lines, 1, b.set);
        rec.dispatch(b.faces.div_ceil(64));
        b.list.record_done(
            rec,
            slot,
            vk::PipelineStageFlags2::INDEX_INPUT,
            vk::AccessFlags2::INDEX_READ,
        );
    }

    /// Draws the faces found with the bound (outline) pipeline, then binds the mesh's
    /// index buffer again for the passes after it.
    pub fn draw(&self, rec: &Recorder<'_>, mesh: &GpuMesh) {
        let b = self.buffers.as_ref().expect("prepared");
        rec.bind_index_buffer(&b.list.items);
        rec.draw_indexed_indirect(&b.list.header);
        rec.bind_index_buffer(&mesh.indices);
    }
}
