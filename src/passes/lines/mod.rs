//! Extracted lines: a compute pass before rendering finds each face's contour and
//! suggestive-contour segment (or the report's per-face test), and a draw after the model
//! pass expands every segment into a screen-aligned quad, depth-tested against the surface
//! (which the model pass pushes back with a depth bias, as rtsc does).
//!
//! Extraction runs only when what it depends on changes (the mesh, the eye in object space,
//! the line switches and thresholds); a frame that only moves the light, or redraws the same
//! view, draws the segments already extracted. The segment buffer is sized from the mesh
//! and grows when a view needs more (the shader counts past the end; the count is read
//! back once the frame is done and the view is extracted again into a larger buffer).
//!
//! | GL (rtsc, the report)                               | Vulkan (this file)                              |
//! |-----------------------------------------------------|-------------------------------------------------|
//! | CPU loop over faces, `glBegin(GL_LINES)`            | `segments.comp`: one invocation per face, `atomicAdd` into a segment buffer |
//! | `glLineWidth(2.5)` + `GL_LINE_SMOOTH`               | `segments.vert`: a quad per segment, any width, square caps; MSAA |
//! | `glDepthFunc(GL_LEQUAL); glDepthMask(GL_FALSE)`     | `depthCompareOp = LESS_OR_EQUAL`, `depthWriteEnable = false` |
//! | `glEnable(GL_BLEND)` (faded lines)                  | alpha blending, rtsc's fade in the vertex alpha |
//! | `glDisable(GL_DEPTH_TEST)` (hidden lines pass)      | a second pipeline with the depth test off       |
//! | `glDrawArrays(GL_LINES, 0, n)` with n from the CPU  | `vkCmdDrawIndirect`: the GPU wrote the count    |

mod describe;
mod extract;
mod sizes;
mod variant;

pub use variant::{ExtractVariant, Phase};

use sizes::max_segments;
pub use sizes::{initial_capacity, LineHeader, SEGMENT_BYTES};

pub use describe::{describe_draw, describe_extraction};

use std::collections::HashMap;
use std::sync::Arc;

use vk_core::compute::ComputePipeline;
use vk_core::descriptors::DescriptorPool;
use vk_core::device::Device;
use vk_core::pipeline::{
    BlendState, DepthBias, DepthState, Pipeline, PipelineDesc, RasterState, VertexInput,
};
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::vk;

use super::append::{grown, AppendBuffer, AppendDesc};
use super::{PassContext, TargetFormat};
use crate::gpu_mesh::GpuMesh;
use crate::shaders;
use crate::style::{LineMethod, Style};

/// The model pass's depth bias while extracted lines are drawn (rtsc: glPolygonOffset(5, 30)).
pub const SURFACE_BIAS: DepthBias = DepthBias {
    constant: 30.0,
    slope: 5.0,
    clamp: 0.0,
};

/// Whether `style` draws extracted segments (not the fragment band).
pub fn uses_segments(style: &Style) -> bool {
    (style.lines.contours || style.lines.suggestive) && style.lines.method != LineMethod::Band
}

/// The segment pipeline's state; `hidden` draws through the surface.
pub fn pipeline_desc(target: TargetFormat, hidden: bool) -> PipelineDesc {
    PipelineDesc {
        name: if hidden {
            "lines (hidden)"
        } else {
            "lines (segments)"
        }
        .into(),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        vertex_input: VertexInput {
            strides: vec![],
            attributes: vec![],
        },
        raster: RasterState::FILL,
        depth: DepthState {
            test: !hidden,
            write: false,
            compare: vk::CompareOp::LESS_OR_EQUAL,
        },
        blend: BlendState {
            alpha_blend: true,
            color_writes: true,
        },
        dynamic: vec![],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
        specialization: vec![],
    }
}

/// What extraction depends on: when it is unchanged, the segments already in the buffer
/// are right for this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ExtractKey {
    variant: ExtractVariant,
    eye: [f32; 3],
    tests: [f32; 3],
}

/// The line pass's plan for one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinePlan {
    /// The extraction pipeline.
    pub variant: ExtractVariant,
    /// Whether this frame extracts (else it draws what an earlier frame extracted).
    pub extract: bool,
    /// Whether hidden lines are drawn too.
    pub hidden: bool,
}

/// The buffers of GPU line extraction for one mesh.
struct LineBuffers {
    mesh: u64,
    faces: u32,
    /// Segments; the header is a `VkDrawIndirectCommand` (6 vertices, one instance per
    /// segment), then the face count and the capacity.
    list: AppendBuffer,
    /// Per face: its segment count, then (after the scan) where its segments start.
    _offsets: vk_core::buffer::Buffer,
    extracted: Option<ExtractKey>,
    set: vk_core::descriptors::DescriptorSet,
    // After `set`: the pool frees it.
    _pool: DescriptorPool,
}

impl LineBuffers {
    fn new(
        cx: &PassContext<'_>,
        mesh: &GpuMesh,
        frames: usize,
        capacity: u32,
    ) -> crate::Result<Self> {
        // instance_count (offset 4) counts every segment found, kept or not.
        let list = AppendBuffer::new(
            cx.device,
            &AppendDesc {
                name: "segments",
                capacity,
                item_bytes: SEGMENT_BYTES,
                usage: vk::BufferUsageFlags::empty(),
                header_bytes: std::mem::size_of::<LineHeader>() as u64,
                count_offset: std::mem::offset_of!(LineHeader, instance_count) as u64,
            },
            frames,
        )?;
        let offsets = vk_core::buffer::Buffer::new(
            cx.device,
            "segment offsets",
            4 * (mesh.triangles as u64).max(1),
            vk::BufferUsageFlags::STORAGE_BUFFER,
            vk_core::MemoryLocation::GpuOnly,
        )?;
        let (pool, set) = super::mesh_set(cx, mesh, [&list.items, &list.header, &offsets])?;
        log::info!(
            "line buffers for '{}': {capacity} segments ({:.1} KiB)",
            mesh.name,
            (capacity as u64 * SEGMENT_BYTES) as f64 / 1024.0
        );
        Ok(Self {
            mesh: mesh.uid,
            faces: mesh.triangles as u32,
            list,
            _offsets: offsets,
            extracted: None,
            set,
            _pool: pool,
        })
    }
}

/// The line pass: extraction and drawing pipelines, and the current mesh's line buffers.
pub struct LinePass {
    /// Overrides [`initial_capacity`] (tests of the growth path).
    pub first_capacity: Option<u32>,
    compute: HashMap<ExtractVariant, ComputePipeline>,
    visible: Option<Pipeline>,
    hidden: Option<Pipeline>,
    buffers: Option<LineBuffers>,
    frames: usize,
    segments_shader: ShaderModule,
    report_shader: ShaderModule,
    scan_shader: ShaderModule,
    /// Extract in face order (count, scan, write) rather than with one atomic append.
    ordered: bool,
    scan: Option<ComputePipeline>,
    vertex: ShaderModule,
    fragment: ShaderModule,
    hidden_fragment: ShaderModule,
    device: Arc<Device>,
}

impl LinePass {
    /// Loads the shaders, for `frames` frames in flight.
    pub fn new(device: &Arc<Device>, frames: usize) -> crate::Result<Self> {
        Ok(Self {
            first_capacity: None,
            compute: HashMap::new(),
            visible: None,
            hidden: None,
            buffers: None,
            frames,
            segments_shader: ShaderModule::new(device, shaders::SEGMENTS_COMP)?,
            report_shader: ShaderModule::new(device, shaders::REPORT_LINES_COMP)?,
            scan_shader: ShaderModule::new(device, shaders::LINE_SCAN_COMP)?,
            ordered: true,
            scan: None,
            vertex: ShaderModule::new(device, shaders::SEGMENTS_VERT)?,
            fragment: ShaderModule::new(device, shaders::SEGMENTS_FRAG)?,
            hidden_fragment: ShaderModule::new(device, shaders::SEGMENTS_HIDDEN_FRAG)?,
            device: device.clone(),
        })
    }

    /// Plans frame `slot`: builds the pipelines and buffers the style needs, grows the
    /// segment buffer if the slot's last extraction ran out of room, and decides whether to
    /// extract. The caller has waited for the slot's previous frame. `eye` is the camera in
    /// object space, `tests` the threshold uniforms (`frame.line_tests`).
    pub fn prepare(
        &mut self,
        cx: &PassContext<'_>,
        slot: usize,
        mesh: &GpuMesh,
        style: &Style,
        eye: [f32; 3],
        tests: [f32; 3],
    ) -> crate::Result<Option<LinePlan>> {
        if !uses_segments(style) {
            return Ok(None);
        }
        let variant = ExtractVariant {
            report: style.lines.method == LineMethod::Report,
            contours: style.lines.contours,
            suggestive: style.lines.suggestive,
            phase: if self.ordered {
                Phase::Write
            } else {
                Phase::Append
            },
        };
        let phases: &[Phase] = if self.ordered {
            &[Phase::Count, Phase::Write]
        } else {
            &[Phase::Append]
        };
        for &phase in phases {
            let v = ExtractVariant { phase, ..variant };
            if self.compute.contains_key(&v) {
                continue;
            }
            let shader = if v.report {
                &self.report_shader
            } else {
                &self.segments_shader
            };
            let what = if v.report {
                "report: per-face n·v against the neighbours"
            } else {
                "segments: zero crossings per face"
            };
            let name = format!("lines extraction ({what}; {phase:?})");
            let name = name.as_str();
            let pipeline =
                ComputePipeline::new(cx.device, name, &cx.layouts.lines, shader, &v.constants())?;
            self.compute.insert(v, pipeline);
        }
        if self.scan.is_none() {
            self.scan = Some(ComputePipeline::new(
                cx.device,
                "lines extraction (the scan: segment offsets in face order)",
                &cx.layouts.lines,
                &self.scan_shader,
                &[],
            )?);
        }
        let hidden = style.lines.hidden;
        for (built, is_hidden, fragment) in [
            (&mut self.visible, false, &self.fragment),
            (&mut self.hidden, true, &self.hidden_fragment),
        ] {
            if built.is_none() && (!is_hidden || hidden) {
                *built = Some(Pipeline::new(
                    cx.device,
                    &cx.layouts.lines,
                    &pipeline_desc(cx.target, is_hidden),
                    &self.vertex,
                    Some(fragment),
                )?);
            }
        }
        let wanted = self.buffers.as_mut().and_then(|b| b.list.take_count(slot));
        let stale_mesh = self.buffers.as_ref().map(|b| b.mesh) != Some(mesh.uid);
        let capacity = self.capacity();
        if stale_mesh || wanted.is_some_and(|n| n > capacity) {
            // Frames in flight may still read the old buffers.
            self.device.wait_idle()?;
            let capacity = match wanted {
                Some(n) if !stale_mesh => {
                    log::info!("{n} segments did not fit in {capacity}: growing the line buffer");
                    grown(n, max_segments(cx.device, mesh.triangles))
                }
                _ => self
                    .first_capacity
                    .unwrap_or_else(|| initial_capacity(mesh.triangles as u32))
                    .min(max_segments(cx.device, mesh.triangles)),
            };
            self.buffers = None;
            self.buffers = Some(LineBuffers::new(cx, mesh, self.frames, capacity)?);
        }
        let buffers = self.buffers.as_mut().expect("made above");
        let key = ExtractKey {
            variant,
            eye,
            tests,
        };
        let extract = buffers.extracted != Some(key);
        if extract {
            buffers.extracted = Some(key);
            buffers.list.will_count(slot);
        }
        Ok(Some(LinePlan {
            variant,
            extract,
            hidden,
        }))
    }

    /// After frame `slot` has completed: whether its extraction ran out of room (the next
    /// [`LinePass::prepare`] grows the buffer and extracts again).
    pub fn overflowed(&mut self, slot: usize) -> bool {
        let Some(b) = self.buffers.as_mut() else {
            return false;
        };
        match b.list.take_count(slot) {
            Some(n) if n > b.list.capacity => {
                b.extracted = None;
                // Kept for the next prepare, which grows the buffer.
                b.list.will_count(slot);
                true
            }
            _ => false,
        }
    }

    /// Segment capacity of the current buffers (0 before the first extraction).
    pub fn capacity(&self) -> u32 {
        self.buffers.as_ref().map_or(0, |b| b.list.capacity)
    }

    /// The drawing pipelines built so far.
    pub fn pipelines(&self) -> impl Iterator<Item = &Pipeline> {
        self.hidden.iter().chain(self.visible.iter())
    }

    /// Whether extraction keeps the segments in face order (count, scan, write: the same
    /// bytes whatever the thread timing) or appends them in one pass (faster; the order,
    /// and where faded segments overlap the last bit of their blending, depends on timing).
    pub fn set_ordered(&mut self, ordered: bool) {
        self.ordered = ordered;
    }

    /// How many extraction pipelines were built.
    pub fn compute_pipelines(&self) -> usize {
        self.compute.len()
    }

    /// The extraction pipelines built so far.
    pub fn compute(&self) -> impl Iterator<Item = &ComputePipeline> {
        self.compute.values()
    }

    /// Draws the extracted segments (inside rendering, after the model pass): hidden ones
    /// first if asked for, then the visible ones.
    pub fn draw(
        &self,
        rec: &Recorder<'_>,
        plan: &LinePlan,
        frame_set: vk_core::descriptors::DescriptorSet,
        layouts: &super::Layouts,
    ) {
        let b = self.buffers.as_ref().expect("prepared");
        let hidden = if plan.hidden {
            self.hidden.as_ref()
        } else {
            None
        };
        let visible = self.visible.as_ref().expect("prepared");
        for pipeline in hidden.into_iter().chain(std::iter::once(visible)) {
            rec.bind_pipeline(pipeline);
            rec.bind_descriptor_set(&layouts.lines, 0, frame_set);
            rec.bind_descriptor_set(&layouts.lines, 1, b.set);
            rec.draw_indirect(&b.list.header);
        }
    }
}
