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
//! | CPU loop over faces, `glBegin(GL_LINES)`            | `segments.comp`: one invocation per face, writing into a segment buffer |
//! | `glDrawArrays(GL_LINES, 0, n)` with n from the CPU  | `vkCmdDrawIndirect`: the GPU wrote the count (`draw.rs`) |

mod draw;
mod extract;
mod sizes;
mod variant;

pub use draw::{
    outline_edges, pipeline_desc, segment_kinds, uses_segments, InkGroups, SegmentPaint,
};
pub use extract::PreparedLines;
pub use variant::{ExtractVariant, KindSet, Phase};

use sizes::max_segments;
pub use sizes::{initial_capacity, LineHeader, SegmentData, SEGMENT_BYTES};

use std::collections::HashMap;
use std::sync::Arc;

use vk_core::compute::ComputePipeline;
use vk_core::device::Device;
use vk_core::pipeline::{DepthBias, Pipeline};
use vk_core::shader::ShaderModule;
use vk_core::vk;

use super::append::{grown, AppendBuffer, AppendDesc};
use super::PassContext;
use crate::gpu_mesh::GpuMesh;
use crate::shaders;
use crate::style::{LineMethod, Style};
use draw::SegmentPipelines;

/// The model pass's depth bias while extracted lines are drawn (rtsc: glPolygonOffset(5, 30)).
pub const SURFACE_BIAS: DepthBias = DepthBias {
    constant: 30.0,
    slope: 5.0,
    clamp: 0.0,
};

/// What extraction depends on: when it is unchanged, the segments already in the buffer
/// are right for this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ExtractKey {
    variant: ExtractVariant,
    eye: [f32; 3],
    tests: [f32; 8],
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
    /// Whether the visible lines are drawn as ink (else blended "over": transparent
    /// pictures).
    pub ink: bool,
    /// The ink steps: the line types of each colour.
    pub groups: InkGroups,
    /// Where the ink composite runs: x, y, width, height in pixels (the model's projected
    /// bounds and the lines' width, set by [`LinePlan::limit_to`]).
    pub area: [u32; 4],
    /// The target's size (the scissor goes back to it after the composite).
    pub extent: vk::Extent2D,
}

/// The buffers of GPU line extraction for one mesh.
struct LineBuffers {
    mesh: u64,
    faces: u32,
    /// Segments; the header is a `VkDrawIndirectCommand` (one instance, 6 vertices per
    /// segment), then the face count and the capacity.
    list: AppendBuffer,
    /// Per face: its segment count, then (after the scan) where its segments start.
    _offsets: vk_core::buffer::Buffer,
    /// Per face its facing, per vertex its view quantities (`glsl/line_view.comp`).
    _view: vk_core::buffer::Buffer,
    /// Vertices of the mesh (the view pass covers faces and vertices).
    vertices: u32,
    extracted: Option<ExtractKey>,
    set: vk_core::descriptors::DescriptorSet,
}

impl LineBuffers {
    fn new(
        cx: &PassContext<'_>,
        mesh: &GpuMesh,
        frames: usize,
        capacity: u32,
    ) -> crate::Result<Self> {
        // vertex_count (offset 0) counts 6 for every segment found, kept or not.
        let list = AppendBuffer::new(
            cx.device,
            &AppendDesc {
                name: "segments",
                capacity,
                item_bytes: SEGMENT_BYTES,
                // TRANSFER_SRC: read back for the SVG output.
                usage: vk::BufferUsageFlags::TRANSFER_SRC,
                header_bytes: std::mem::size_of::<LineHeader>() as u64,
                count_offset: std::mem::offset_of!(LineHeader, vertex_count) as u64,
                count_per_item: sizes::VERTICES_PER_SEGMENT,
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
        // Per face its facing, then per vertex n.v, kr and num (line_view.comp).
        let view = vk_core::buffer::Buffer::new(
            cx.device,
            "view data",
            4 * (mesh.triangles as u64 + 3 * mesh.vertex_count as u64).max(1),
            vk::BufferUsageFlags::STORAGE_BUFFER,
            vk_core::MemoryLocation::GpuOnly,
        )?;
        let set = super::mesh_set(cx, mesh, [&list.items, &list.header, &offsets, &view])?;
        log::info!(
            "feature size of '{}': {:.6} (thresholds are divided by it, as rtsc's)",
            mesh.name,
            mesh.feature_size
        );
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
            _view: view,
            vertices: mesh.vertex_count as u32,
            extracted: None,
            set,
        })
    }
}

/// The line pass: extraction and drawing pipelines, and the current mesh's line buffers.
pub struct LinePass {
    /// Overrides [`initial_capacity`] (tests of the growth path).
    pub first_capacity: Option<u32>,
    compute: HashMap<ExtractVariant, ComputePipeline>,
    /// The view pass before extraction (`line_view.comp`), per variant (phase `Append`).
    view: HashMap<ExtractVariant, ComputePipeline>,
    pipelines: SegmentPipelines,
    buffers: Option<LineBuffers>,
    frames: usize,
    segments_shader: ShaderModule,
    report_shader: ShaderModule,
    scan_shader: ShaderModule,
    view_shader: ShaderModule,
    /// Extract in face order (count, scan, write) rather than with one atomic append.
    ordered: bool,
    scan: Option<ComputePipeline>,
}

impl LinePass {
    /// Loads the shaders, for `frames` frames in flight.
    pub fn new(device: &Arc<Device>, frames: usize) -> crate::Result<Self> {
        Ok(Self {
            first_capacity: None,
            compute: HashMap::new(),
            view: HashMap::new(),
            pipelines: SegmentPipelines::new(device)?,
            buffers: None,
            frames,
            segments_shader: ShaderModule::new(device, shaders::SEGMENTS_COMP)?,
            report_shader: ShaderModule::new(device, shaders::REPORT_LINES_COMP)?,
            scan_shader: ShaderModule::new(device, shaders::LINE_SCAN_COMP)?,
            view_shader: ShaderModule::new(device, shaders::LINE_VIEW_COMP)?,
            ordered: true,
            scan: None,
        })
    }

    /// Plans frame `slot`: builds the pipelines and buffers the style needs, grows the
    /// segment buffer if the slot's last extraction ran out of room, and decides whether to
    /// extract. The caller has waited for the slot's previous frame. `eye` is the camera in
    /// object space, `tests` the threshold uniforms (`frame.line_tests`, `frame.feature_tests`).
    pub fn prepare(
        &mut self,
        cx: &PassContext<'_>,
        slot: usize,
        mesh: &GpuMesh,
        style: &Style,
        eye: [f32; 3],
        tests: [f32; 8],
    ) -> crate::Result<Option<PreparedLines<'_>>> {
        if !uses_segments(style) {
            return Ok(None);
        }
        let variant = ExtractVariant {
            report: style.lines.method == LineMethod::Report,
            kinds: segment_kinds(style),
            outline: outline_edges(style),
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
        let view_variant = variant.view_pass();
        if variant.needs_view_pass() && !self.view.contains_key(&view_variant) {
            let pipeline = ComputePipeline::new(
                cx.device,
                "lines extraction (the view pass: facing per face, n·v, kr, num per vertex)",
                &cx.layouts.lines,
                &self.view_shader,
                &view_variant.constants(),
            )?;
            self.view.insert(view_variant, pipeline);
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
        let ink = style.lines.ink && !style.transparent;
        let mut drawn = variant.kinds;
        if variant.outline {
            drawn.0 |= KindSet::OUTLINE;
        }
        let groups = InkGroups::of(style, drawn);
        let plan_shape = LinePlan {
            variant,
            extract: false,
            hidden,
            ink,
            groups,
            area: [0, 0, 0, 0],
            extent: vk::Extent2D::default(),
        };
        self.pipelines.build(cx, &plan_shape)?;
        let wanted = self.buffers.as_mut().and_then(|b| b.list.take_count(slot));
        let stale_mesh = self.buffers.as_ref().map(|b| b.mesh) != Some(mesh.uid);
        let capacity = self.capacity();
        if stale_mesh || wanted.is_some_and(|n| n > capacity) {
            let per_face = variant.face_segments();
            let most = max_segments(cx.device, mesh.triangles, per_face);
            let capacity = match wanted {
                Some(n) if !stale_mesh => {
                    log::info!("{n} segments did not fit in {capacity}: growing the line buffer");
                    grown(n, most)
                }
                _ => self
                    .first_capacity
                    .unwrap_or_else(|| initial_capacity(mesh.triangles as u32, per_face))
                    .min(most),
            };
            // The old ones go first (their Drop waits for frames in flight that read them).
            self.buffers = None;
            self.buffers = Some(LineBuffers::new(cx, mesh, self.frames, capacity)?);
        }
        let key = ExtractKey {
            variant,
            eye,
            tests,
        };
        let extract = match self.buffers.as_mut() {
            Some(b) if b.extracted == Some(key) => false,
            Some(b) => {
                b.extracted = Some(key);
                b.list.will_count(slot);
                true
            }
            None => unreachable!("the buffers were made above"),
        };
        let plan = LinePlan {
            extract,
            ..plan_shape
        };
        let this = &*self;
        let Some(buffers) = &this.buffers else {
            unreachable!("the buffers were made above")
        };
        Ok(Some(PreparedLines {
            plan,
            buffers,
            view: variant.needs_view_pass().then(|| &this.view[&view_variant]),
            count_and_scan: if variant.phase == Phase::Append {
                None
            } else {
                let count = ExtractVariant {
                    phase: Phase::Count,
                    ..variant
                };
                Some((
                    &this.compute[&count],
                    this.scan.as_ref().expect("made above"),
                ))
            },
            extract: &this.compute[&variant],
            paints: this.pipelines.paints(&plan),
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

    /// The segments frame `slot`'s extraction found (after it completed), at most the
    /// capacity; None before the first.
    pub fn segments(&self, slot: usize) -> Option<u32> {
        let b = self.buffers.as_ref()?;
        b.list.peek_count(slot).map(|n| n.min(b.list.capacity))
    }

    /// Segment capacity of the current buffers (0 before the first extraction).
    pub fn capacity(&self) -> u32 {
        self.buffers.as_ref().map_or(0, |b| b.list.capacity)
    }

    /// The drawing pipelines built so far.
    pub fn pipelines(&self) -> impl Iterator<Item = &Pipeline> {
        self.pipelines.iter()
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

    /// The segments of the last extraction, read back (the frame that extracted them has
    /// completed).
    pub fn read_segments(&self) -> crate::Result<Vec<SegmentData>> {
        let Some(b) = self.buffers.as_ref() else {
            return Ok(Vec::new());
        };
        let bytes = b
            .list
            .header
            .read_back(std::mem::size_of::<LineHeader>() as u64)?;
        let header: LineHeader = bytemuck::pod_read_unaligned(&bytes);
        let n = (header.vertex_count / sizes::VERTICES_PER_SEGMENT).min(b.list.capacity) as u64;
        let bytes = b.list.items.read_back(n * SEGMENT_BYTES)?;
        Ok(bytemuck::pod_collect_to_vec(&bytes))
    }
}
