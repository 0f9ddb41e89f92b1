//! The renderer: the passes in order, the frame's uniform block, and the one `record` that
//! draws a scene into any target — an offscreen image (headless, tests) or a swapchain
//! image (window).
//!
//! Length: the renderer's state and `prepare`, which asks each pass in turn; the
//! recording is `renderer/record.rs`.
//!
//! A frame is two calls: [`Renderer::prepare`] writes the uniforms and makes sure every
//! pipeline and buffer the style needs exists (building a style's pipelines the first time
//! it is drawn), and returns a [`PreparedFrame`] holding exactly what the frame records;
//! [`PreparedFrame::record`] (`renderer/record.rs`) records it. Nothing is looked up, or
//! `expect`ed to exist, while recording.

mod record;

use std::sync::Arc;

use vk_core::buffer::Buffer;
use vk_core::descriptors::DescriptorPool;
use vk_core::descriptors::{DescriptorSet, Write};
use vk_core::device::Device;
use vk_core::pipeline::PipelineDesc;
use vk_core::query::TimestampQueries;
use vk_core::{vk, MemoryLocation};

use crate::camera::Camera;
use crate::frame::{FrameParams, FrameUniforms, FRAME_UNIFORMS_SIZE};
use crate::gpu_mesh::GpuMesh;
use crate::passes::floor::{FloorPass, PreparedFloor};
use crate::passes::lines::{LinePass, LinePlan, PreparedLines};
use crate::passes::model::{ModelPass, ModelVariant, PreparedModel};
use crate::passes::outline::{OutlineDraw, OutlinePass, PreparedOutline};
use crate::passes::{Layouts, PassContext, TargetFormat};
use crate::style::Style;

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

/// The passes a frame records, as timed by [`Renderer::record`]'s timestamps (query i + 1
/// is written after pass i; query 0 before the first).
pub const PASS_NAMES: [&str; 5] = [
    "line extraction",
    "model",
    "outline culling",
    "outline",
    "line drawing",
];

/// How [`Renderer::record`] times a frame with timestamps (query i + 1 after pass i of
/// [`PASS_NAMES`], query 0 before the first; with the viewer's panel, one more after it;
/// the caller resets the queries).
#[derive(Clone, Copy)]
pub struct Timing<'a> {
    /// At least `PASS_NAMES.len() + 1` timestamp queries (+ 1 with a panel).
    pub queries: &'a TimestampQueries,
    /// Ends and resumes rendering between passes so that each pass's timestamp is taken
    /// when its drawing is done. A tiled or deferred rasterizer (lavapipe included) runs a
    /// render pass's draws only when the pass ends, so timestamps inside one pass all read
    /// the same; split, each pass pays a store and a load of the attachments.
    pub per_pass: bool,
}

/// What a frame draws, as data (from [`PreparedFrame::plan`]).
#[derive(Clone, Copy, Debug)]
pub struct FramePlan {
    /// The frame-in-flight slot whose uniforms were written.
    pub slot: usize,
    /// The model pass's pipeline (None: the pass is off).
    pub model: Option<ModelVariant>,
    /// The outline (None: off).
    pub outline: Option<OutlineDraw>,
    /// Extracted lines (None: no extracted lines).
    pub lines: Option<LinePlan>,
    /// Only the benchmark floor: one depth-only draw (nothing else is drawn).
    pub floor: bool,
}

/// One frame as prepared: every pipeline, buffer and set it records, borrowed from the
/// renderer (which stays borrowed until the frame is recorded).
pub struct PreparedFrame<'r> {
    slot: usize,
    frame_set: &'r DescriptorSet,
    layouts: &'r Layouts,
    samples: vk::SampleCountFlags,
    keep_depth: bool,
    model: Option<PreparedModel<'r>>,
    outline: Option<PreparedOutline<'r>>,
    lines: Option<PreparedLines<'r>>,
    floor: Option<PreparedFloor<'r>>,
}

impl PreparedFrame<'_> {
    /// What the frame draws, as data.
    pub fn plan(&self) -> FramePlan {
        FramePlan {
            slot: self.slot,
            model: self.model.as_ref().map(|m| m.variant),
            outline: self.outline.as_ref().map(|o| o.draw),
            lines: self.lines.as_ref().map(|l| l.plan),
            floor: self.floor.is_some(),
        }
    }
}

/// Per-frame-in-flight resources: a uniform buffer and the descriptor set pointing at it.
struct FrameSlot {
    ubo: Buffer,
    set: DescriptorSet,
}

/// The passes and per-frame resources for one target format.
pub struct Renderer {
    device: Arc<Device>,
    target: TargetFormat,
    model: ModelPass,
    outline: OutlinePass,
    lines: LinePass,
    floor: FloorPass,
    slots: Vec<FrameSlot>,
    /// Store the depth attachment at the end of rendering (for its read-back).
    keep_depth: bool,
    /// Whether the last frame prepared culls the outline against the model's depth.
    culls: bool,
    /// Whether it draws the kept faces' edges once each.
    edges_once: bool,
    layouts: Layouts,
}

impl Renderer {
    /// Sets up the passes for `target` and `frames` frames in flight. No pipeline is built
    /// yet: each is built the first time a frame needs it.
    pub fn new(device: &Arc<Device>, target: TargetFormat, frames: usize) -> crate::Result<Self> {
        let layouts = Layouts::new(device)?;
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
            let set = pool.allocate(
                &format!("frame set {}", slots.len()),
                &layouts.frame_set,
                &[(0, Write::Uniform(&ubo, FRAME_UNIFORMS_SIZE as u64))],
            )?;
            slots.push(FrameSlot { ubo, set });
        }
        Ok(Self {
            device: device.clone(),
            target,
            model: ModelPass::new(device)?,
            outline: OutlinePass::new(device)?,
            lines: LinePass::new(device, frames)?,
            floor: FloorPass::new(device)?,
            slots,
            keep_depth: false,
            culls: false,
            edges_once: false,
            layouts,
        })
    }

    /// The target format the pipelines are built for.
    pub fn target(&self) -> TargetFormat {
        self.target
    }

    /// The descriptor set layouts, as `toonvk explain` prints them.
    pub fn set_layouts(&self) -> Vec<&str> {
        let l = &self.layouts;
        [&l.frame_set, &l.material_set, &l.line_set, &l.cull_set]
            .iter()
            .map(|s| s.description())
            .collect()
    }

    /// Each graphics pipeline built so far with the time its creation took.
    pub fn pipeline_times(&self) -> Vec<(&str, std::time::Duration)> {
        let mut out: Vec<(&str, std::time::Duration)> = self
            .model
            .pipelines()
            .map(|(_, p)| (p.desc().name.as_str(), p.created_in()))
            .collect();
        out.extend(
            self.outline
                .pipelines()
                .map(|p| (p.desc().name.as_str(), p.created_in())),
        );
        out.extend(
            self.lines
                .pipelines()
                .map(|p| (p.desc().name.as_str(), p.created_in())),
        );
        out
    }

    /// The state of every pipeline built so far, in drawing order (model variants in no
    /// particular order).
    pub fn pipeline_descs(&self) -> Vec<&PipelineDesc> {
        let mut out: Vec<&PipelineDesc> = self.model.pipelines().map(|(_, p)| p.desc()).collect();
        out.extend(self.outline.pipelines().map(|p| p.desc()));
        out.extend(self.lines.pipelines().map(|p| p.desc()));
        out.extend(self.floor.pipeline().map(|p| p.desc()));
        out
    }

    /// The model pipelines built so far: how many shader variants the styles drawn needed.
    pub fn model_variants(&self) -> Vec<ModelVariant> {
        self.model.pipelines().map(|(v, _)| *v).collect()
    }

    /// The compute pipelines (line extraction, outline culling) built so far.
    pub fn compute_descs(&self) -> Vec<&vk_core::compute::ComputePipeline> {
        let mut out: Vec<_> = self.lines.compute().collect();
        out.extend(
            self.outline
                .culling()
                .into_iter()
                .flat_map(|c| c.pipelines()),
        );
        out.sort_by(|a, b| a.name().cmp(b.name()));
        out
    }

    /// How many compute pipelines (line extraction) were built.
    pub fn compute_pipelines(&self) -> usize {
        self.lines.compute_pipelines()
    }

    /// Segment capacity of the line buffers (0 before lines were first extracted).
    pub fn line_capacity(&self) -> u32 {
        self.lines.capacity()
    }

    /// Whether line extraction keeps segments in face order (the default: the same bytes
    /// whatever the thread timing, for pictures written to files and compared) or appends
    /// them in one faster pass (the window: about half the extraction time on lavapipe).
    pub fn set_ordered_lines(&mut self, ordered: bool) {
        self.lines.set_ordered(ordered);
    }

    /// Whether rendering stores the depth attachment (so that it can be read back: the SVG
    /// output's hidden-line removal) instead of discarding it.
    pub fn set_keep_depth(&mut self, keep: bool) {
        self.keep_depth = keep;
    }

    /// The segments the last extraction found (object space), for the SVG output. Call it
    /// once the frame that extracted them has completed.
    pub fn read_segments(&self) -> crate::Result<Vec<crate::passes::lines::SegmentData>> {
        self.lines.read_segments()
    }

    /// Starts the line segment list at `n` segments instead of the size estimated from
    /// the mesh, for tests of its growth; applies to buffers made from now on.
    pub fn set_first_list_capacity(&mut self, n: Option<u32>) {
        self.lines.first_capacity = n;
    }

    /// Writes the uniform block of frame `slot` for `scene` at `extent`, builds whatever
    /// pipeline or buffer the frame needs, and returns what it records. The caller makes
    /// sure the GPU no longer uses that slot (a fence per frame in flight).
    pub fn prepare(
        &mut self,
        slot: usize,
        scene: &Scene<'_>,
        extent: vk::Extent2D,
    ) -> crate::Result<PreparedFrame<'_>> {
        let size = [extent.width, extent.height];
        let mesh = scene.mesh;
        let style = scene.style;
        // Computed once: the uniform block is made from it, and so are the passes' inputs.
        let params = FrameParams::new(&scene.camera, style, &mesh.bounds, size, mesh.feature_size);
        self.write_uniforms(slot, scene, &params, extent)?;
        if style.needs_stencil() && !vk_core::target::has_stencil(self.target.depth) {
            return Err(crate::Error::Invalid(format!(
                "outline.method = \"stencil\" needs a stencil buffer, and this target's depth format {:?} has none (headless renders and the viewer make one by themselves)",
                self.target.depth
            )));
        }
        let cx = PassContext {
            device: &self.device,
            layouts: &self.layouts,
            target: self.target,
        };
        let model = if style.passes.model {
            Some(self.model.prepare(&cx, &ModelVariant::of(style, mesh))?)
        } else {
            None
        };
        let outline = OutlineDraw::of(
            &style.outline,
            &self.device,
            self.target,
            params.line_px,
            mesh.triangles,
        );
        let outline = match outline {
            Some(draw) => Some(self.outline.prepare(&cx, draw, mesh, extent)?),
            None => None,
        };
        self.culls = outline
            .as_ref()
            .is_some_and(PreparedOutline::culls_after_model);
        self.edges_once = outline.as_ref().is_some_and(|o| {
            matches!(
                o.draw,
                crate::passes::outline::OutlineDraw::Lines { once: true, .. }
            )
        });
        let (t, f) = (params.line_tests, params.feature_tests);
        let mut lines = self.lines.prepare(
            &cx,
            slot,
            mesh,
            style,
            params.eye.to_array(),
            [t[0], t[1], t[2], t[3], f[0], f[1], f[2], f[3]],
        )?;
        if let Some(l) = &mut lines {
            let widest = crate::style::LineKind::ALL
                .iter()
                .map(|&k| style.lines.width_of(k))
                .fold(0.0, f32::max);
            l.plan
                .limit_to(params.mvp(), &mesh.bounds, extent, 0.5 * widest + 2.0);
        }
        Ok(PreparedFrame {
            slot,
            frame_set: &self.slots[slot].set,
            layouts: &self.layouts,
            samples: self.target.samples,
            keep_depth: self.keep_depth,
            model,
            outline,
            lines,
            floor: None,
        })
    }

    /// Like [`Renderer::prepare`], for the benchmark floor: one depth-only draw of the mesh.
    pub fn prepare_floor(
        &mut self,
        slot: usize,
        scene: &Scene<'_>,
        extent: vk::Extent2D,
    ) -> crate::Result<PreparedFrame<'_>> {
        let size = [extent.width, extent.height];
        let m = scene.mesh;
        let params = FrameParams::new(&scene.camera, scene.style, &m.bounds, size, m.feature_size);
        self.write_uniforms(slot, scene, &params, extent)?;
        self.culls = false;
        self.edges_once = false;
        let cx = PassContext {
            device: &self.device,
            layouts: &self.layouts,
            target: self.target,
        };
        let floor = self.floor.prepare(&cx)?;
        Ok(PreparedFrame {
            slot,
            frame_set: &self.slots[slot].set,
            layouts: &self.layouts,
            samples: self.target.samples,
            keep_depth: self.keep_depth,
            model: None,
            outline: None,
            lines: None,
            floor: Some(floor),
        })
    }

    /// Writes frame `slot`'s uniform block for `scene` at `extent`, preparing no pass (for a
    /// measurement with the frame's uniforms: `passes::outline::shown`).
    pub fn write_frame(
        &mut self,
        slot: usize,
        scene: &Scene<'_>,
        extent: vk::Extent2D,
    ) -> crate::Result<(&DescriptorSet, &Layouts, FrameParams)> {
        let m = scene.mesh;
        let size = [extent.width, extent.height];
        let params = FrameParams::new(&scene.camera, scene.style, &m.bounds, size, m.feature_size);
        self.write_uniforms(slot, scene, &params, extent)?;
        Ok((&self.slots[slot].set, &self.layouts, params))
    }

    /// Writes frame `slot`'s uniform block for `scene`, made from `params`, at `extent`.
    fn write_uniforms(
        &mut self,
        slot: usize,
        scene: &Scene<'_>,
        params: &FrameParams,
        extent: vk::Extent2D,
    ) -> crate::Result<()> {
        let mesh = scene.mesh;
        let uniforms = FrameUniforms::from_params(
            params,
            scene.style,
            &mesh.bounds,
            [extent.width, extent.height],
            mesh.palette(),
        );
        self.slots[slot].ubo.write(0, uniforms.as_bytes())?;
        Ok(())
    }

    /// After the frame of `slot` has completed: whether it must be drawn again because the
    /// line buffer was too small for its view (the next `prepare` makes it larger).
    pub fn frame_incomplete(&mut self, slot: usize) -> bool {
        self.lines.overflowed(slot)
    }

    /// The line segments frame `slot` extracted (read after it completed); None without
    /// extracted lines.
    pub fn segments_extracted(&self, slot: usize) -> Option<u32> {
        self.lines.segments(slot)
    }

    /// How many faces the outline culling kept in the last frame (read once it has
    /// completed), of how many; None when that frame did not cull.
    pub fn outline_kept_faces(&self) -> crate::Result<Option<(u32, u32)>> {
        match self.outline.culling() {
            Some(c) if self.culls => c.kept_faces(),
            _ => Ok(None),
        }
    }

    /// How many lines the outline drew for its kept faces in the last frame (read once it
    /// has completed) when it drew each edge once; None when that frame did not.
    pub fn outline_drawn_edges(&self) -> crate::Result<Option<u32>> {
        match self.outline.culling() {
            Some(c) if self.edges_once => c.drawn_edges(),
            _ => Ok(None),
        }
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
