//! Drawing into the window: the swapchain (or the software output), two frames in
//! flight, recreation, screenshots.
//!
//! Length: both present paths share the frames in flight, the panel's painter and its
//! timestamps; splitting them apart would pass all of it between files.
//!
//! Per frame in flight: a command buffer, a fence and an "image acquired" semaphore. Per
//! swapchain image: a "render finished" semaphore (indexed by the acquired image, as
//! current validation layers require). The same `Renderer::record` as the headless path
//! draws the scene; only the target differs. On CPU devices the picture goes to the
//! window through [`super::software_output`] instead of a swapchain.

use std::path::Path;
use std::sync::Arc;

use anyhow::Result;
use toonvk::overlay::{OverlayMesh, OverlayPass, PreparedOverlay};
use toonvk::passes::TargetFormat;
use toonvk::renderer::{Timing, PASS_NAMES};
use toonvk::{Renderer, Scene};
use vk_core::attachments::Attachments;
use vk_core::commands::{FrameSemaphores, ImageBarrier, Semaphore};
use vk_core::device::Device;
use vk_core::frame_slot::FrameSlot;
use vk_core::query::TimestampQueries;
use vk_core::surface::Surface;
use vk_core::swapchain::{Acquired, Swapchain};
use vk_core::vk;

use super::panel::timing::GpuTimes;
use super::panel::PanelPaint;
use super::screenshot;
use super::software_output::{self, SoftwareOutput};
use super::window_log::WindowLog;

/// Frames the CPU may record ahead of the GPU.
pub const FRAMES_IN_FLIGHT: usize = 2;

/// With the panel shown, one frame in this many is split between passes for their GPU
/// times (a split frame stores and loads its attachments at each pass: on lavapipe a
/// rendering scope runs its draws only when it ends, so timestamps inside one read alike).
const SPLIT_EVERY: u64 = 10;

/// Timestamps of a frame with the panel: before the first pass, after each, after the panel.
const TIMESTAMPS: u32 = PASS_NAMES.len() as u32 + 2;

/// One frame in flight: its command buffer with pool and fence, and the semaphore its
/// swapchain image is acquired with.
struct Frame {
    slot: FrameSlot,
    acquired: Semaphore,
}

/// What a call to [`WindowRenderer::draw`] did.
#[derive(Debug, PartialEq, Eq)]
pub enum Drawn {
    /// A frame was presented.
    Presented,
    /// Nothing to draw into (minimised, or the swapchain was just recreated).
    Skipped,
}

/// Where the window's frames go.
pub enum WindowTarget {
    /// A Vulkan swapchain on the window's surface (WSI), with its present mode.
    Swapchain(Arc<Surface>, vk::PresentModeKHR),
    /// Copied out and put in the window by the CPU ([`SoftwareOutput`]).
    Software(SoftwareOutput),
}

/// The swapchain and what is made with it.
struct SwapchainOutput {
    attachments: Option<Attachments>,
    render_finished: Vec<Semaphore>,
    swapchain: Option<Swapchain>,
    present_mode: vk::PresentModeKHR,
    surface: Arc<Surface>,
}

enum Output {
    Swapchain(Box<SwapchainOutput>),
    Software {
        out: SoftwareOutput,
        /// The slot of the frame submitted last and not yet put in the window.
        pending: Option<usize>,
    },
}

/// The window's frames in flight, its output and everything that depends on its size and
/// format.
pub struct WindowRenderer {
    renderer: Option<Renderer>,
    output: Output,
    frames: Vec<Frame>,
    frame: usize,
    samples: vk::SampleCountFlags,
    stale: bool,
    /// The attachments have a stencil buffer (made so the first time a style needs one).
    stencil: bool,
    /// The window's calls, when `--explain-window` asked for them.
    log: Option<WindowLog>,
    /// The panel's painter (made when the panel is first shown).
    overlay: Option<OverlayPass>,
    /// Per frame in flight: its timestamp queries (made when the panel is first shown)
    /// and, once recorded, whether that frame was split between passes.
    timers: Vec<(Option<TimestampQueries>, Option<bool>)>,
    /// What the last timed frames measured (shown on the panel).
    pub gpu: GpuTimes,
    device: Arc<Device>,
}

impl WindowRenderer {
    /// Sets up frames in flight for `target`; the swapchain or the software targets are
    /// made on the first draw, with `samples` MSAA samples (checked by the caller).
    pub fn new(
        device: &Arc<Device>,
        target: WindowTarget,
        samples: vk::SampleCountFlags,
    ) -> Result<Self> {
        let frames = (0..FRAMES_IN_FLIGHT)
            .map(|i| {
                Ok(Frame {
                    slot: FrameSlot::new(device, &format!("window frame {i}"))?,
                    acquired: Semaphore::new(device)?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let output = match target {
            WindowTarget::Swapchain(surface, present_mode) => {
                Output::Swapchain(Box::new(SwapchainOutput {
                    attachments: None,
                    render_finished: Vec::new(),
                    swapchain: None,
                    present_mode,
                    surface,
                }))
            }
            WindowTarget::Software(out) => Output::Software { out, pending: None },
        };
        Ok(Self {
            renderer: None,
            output,
            frames,
            frame: 0,
            samples,
            stale: true,
            stencil: false,
            log: None,
            overlay: None,
            timers: (0..FRAMES_IN_FLIGHT).map(|_| (None, None)).collect(),
            gpu: GpuTimes::default(),
            device: device.clone(),
        })
    }

    /// Logs the window's calls from now on (`--explain-window`).
    pub fn explain(&mut self) {
        self.log = Some(WindowLog::new(FRAMES_IN_FLIGHT));
    }

    /// The window's calls logged so far.
    pub fn window_log(&self) -> Option<&WindowLog> {
        self.log.as_ref()
    }

    /// Which output frames go to, in words (for the viewer's start line).
    pub fn output_name(&self) -> &'static str {
        match self.output {
            Output::Swapchain(_) => "swapchain",
            Output::Software { .. } => "software present (softbuffer)",
        }
    }

    /// Marks the swapchain for recreation (the window was resized).
    pub fn resized(&mut self) {
        self.stale = true;
    }

    /// Changes the sample count (a style asked for another): the attachments and
    /// pipelines are made again before the next frame.
    pub fn set_samples(&mut self, samples: vk::SampleCountFlags) {
        if samples != self.samples {
            self.samples = samples;
            self.stale = true;
        }
    }

    /// Keeps the renderer if it draws `format`, else makes one that does.
    fn renderer_for(&mut self, format: TargetFormat) -> Result<()> {
        if self.renderer.as_ref().map(Renderer::target) != Some(format) {
            let mut renderer = Renderer::new(&self.device, format, FRAMES_IN_FLIGHT)?;
            // A window redraws as the view moves: the one-pass atomic extraction, about
            // half the time; its segment order is not needed for pixels nobody compares.
            renderer.set_ordered_lines(false);
            self.renderer = Some(renderer);
        }
        Ok(())
    }

    fn recreate(&mut self, size: (u32, u32)) -> Result<bool> {
        self.device.wait_idle()?;
        let samples = self.samples;
        let format = match &mut self.output {
            Output::Software { out, pending } => {
                *pending = None;
                let extent = vk::Extent2D {
                    width: size.0,
                    height: size.1,
                };
                let depth = out.resize(
                    &self.device,
                    extent,
                    samples,
                    FRAMES_IN_FLIGHT,
                    self.stencil,
                )?;
                TargetFormat {
                    color: software_output::FORMAT,
                    depth,
                    samples,
                }
            }
            Output::Swapchain(sc) => {
                sc.attachments = None;
                let new = Swapchain::new(
                    &self.device,
                    &sc.surface,
                    size,
                    sc.present_mode,
                    sc.swapchain.as_ref(),
                )?;
                sc.swapchain = None;
                let Some(swapchain) = new else {
                    return Ok(false); // zero area: minimised
                };
                let attachments = Attachments::new(
                    &self.device,
                    swapchain.extent(),
                    swapchain.format(),
                    samples,
                    self.stencil,
                )?;
                while sc.render_finished.len() < swapchain.images().len() {
                    sc.render_finished.push(Semaphore::new(&self.device)?);
                }
                let format = TargetFormat {
                    color: swapchain.format(),
                    depth: attachments.depth_format(),
                    samples,
                };
                if let Some(log) = &mut self.log {
                    log.swapchain_made(
                        &swapchain,
                        attachments.depth_format(),
                        samples,
                        sc.render_finished.len(),
                    );
                }
                sc.attachments = Some(attachments);
                sc.swapchain = Some(swapchain);
                format
            }
        };
        self.renderer_for(format)?;
        self.stale = false;
        Ok(true)
    }

    /// The panel's texture uploads so far.
    pub fn panel_uploads(&self) -> u64 {
        self.overlay
            .as_ref()
            .map_or(0, OverlayPass::texture_uploads)
    }

    /// After frame `slot`'s fence: reads what it measured (its timestamps, the faces the
    /// outline kept, the segments extracted) into [`Self::gpu`].
    fn collect(&mut self, slot: usize) {
        let (queries, split) = &mut self.timers[slot];
        let Some(split) = split.take() else { return };
        if let Some(t) = queries.as_ref().and_then(|q| q.results_ns().ok()) {
            let last = t.len() - 1;
            self.gpu.frame_ms = Some((t[last] - t[0]) / 1e6);
            if split {
                self.gpu.passes = PASS_NAMES
                    .iter()
                    .copied()
                    .chain(["panel"])
                    .enumerate()
                    .map(|(i, name)| (name, (t[i + 1] - t[i]) / 1e6))
                    .collect();
            }
        }
        if let Some(renderer) = &self.renderer {
            // The culling's count is one buffer for both frames in flight: the other
            // frame may be writing it; a u32 read torn is impossible, a frame old is fine.
            self.gpu.kept_faces = renderer.outline_kept_faces().ok().flatten();
            self.gpu.outline_lines = renderer.outline_drawn_edges().ok().flatten();
            self.gpu.segments = renderer.segments_extracted(slot);
        }
    }

    /// Frame `slot`'s timing for this frame, with the panel shown (None hidden, or without
    /// timestamps on the device).
    fn timing_for(&mut self, slot: usize, panel: bool) -> Result<Option<(usize, bool)>> {
        if !panel || !self.device.info().timestamps {
            return Ok(None);
        }
        if self.timers[slot].0.is_none() {
            self.timers[slot].0 = Some(TimestampQueries::new(&self.device, TIMESTAMPS)?);
        }
        let split = (self.frame as u64).is_multiple_of(SPLIT_EVERY);
        self.timers[slot].1 = Some(split);
        Ok(Some((slot, split)))
    }

    /// Draws and presents one frame of `scene` for a window of `size`, with the panel's
    /// `panel` drawn over it. With `screenshot`, the presented image is also copied out
    /// and written there as a PNG.
    pub fn draw(
        &mut self,
        scene: &Scene<'_>,
        size: (u32, u32),
        screenshot: Option<&Path>,
        panel: Option<&PanelPaint>,
    ) -> Result<Drawn> {
        if size.0 == 0 || size.1 == 0 {
            return Ok(Drawn::Skipped);
        }
        let missing = match &self.output {
            Output::Swapchain(sc) => sc.swapchain.is_none(),
            Output::Software { out, .. } => {
                !out.ready() || out.extent() != vk::Extent2D::default().width(size.0).height(size.1)
            }
        };
        if scene.style.needs_stencil() && !self.stencil {
            // The stencil outline: attachments with a stencil buffer from now on.
            self.stencil = true;
            self.stale = true;
        }
        if (self.stale || missing) && !self.recreate(size)? {
            return Ok(Drawn::Skipped);
        }
        let drawn = if matches!(self.output, Output::Software { .. }) {
            self.draw_software(scene, screenshot, panel)
        } else {
            self.draw_swapchain(scene, screenshot, panel)
        };
        if let (Some(overlay), Some(panel)) = (&mut self.overlay, panel) {
            for &id in &panel.free {
                overlay.free_texture(id);
            }
        }
        drawn
    }

    /// A frame into slot `frame % FRAMES_IN_FLIGHT`'s target, copied out; then the frame
    /// before it (done by now, or finishing while this one waits its turn on the queue) is
    /// put in the window, so that the CPU's copy overlaps the device's next frame.
    fn draw_software(
        &mut self,
        scene: &Scene<'_>,
        screenshot: Option<&Path>,
        panel: Option<&PanelPaint>,
    ) -> Result<Drawn> {
        let slot_index = self.frame % FRAMES_IN_FLIGHT;
        self.frames[slot_index].slot.wait()?;
        self.collect(slot_index);
        let timed = self.timing_for(slot_index, panel.is_some())?;
        let Output::Software { out, pending } = &mut self.output else {
            unreachable!("draw_software is called for the software output")
        };
        let extent = out.extent();
        let frame = &mut self.frames[slot_index];
        let renderer = self.renderer.as_mut().expect("made with the targets");
        let target = renderer.target();
        let prepared = renderer.prepare(slot_index, scene, extent)?;
        let overlay = panel
            .map(|p| {
                prepare_overlay(
                    &mut self.overlay,
                    &self.device,
                    slot_index,
                    target,
                    extent,
                    p,
                )
            })
            .transpose()?;
        let timing = timing(&self.timers, timed);
        let out_ref = &*out;
        let views = out_ref.views(slot_index);
        frame.slot.record(None, None, |rec| {
            if let Some(t) = timing {
                t.queries.reset(rec);
            }
            prepared.record_with_overlay(rec, &views, scene, timing, overlay.as_ref());
            out_ref.record_copy(rec, slot_index);
        })?;
        self.frame += 1;
        if let Some(previous) = pending.replace(slot_index) {
            self.frames[previous].slot.wait()?;
            out.present(previous)?;
        }
        if let Some(path) = screenshot {
            self.frames[slot_index].slot.wait()?;
            screenshot::save_picture(out.picture(slot_index)?, path)?;
        }
        Ok(Drawn::Presented)
    }

    /// Puts the last frame drawn in the window (the software output shows each frame
    /// when the next is submitted); a no-op for the swapchain.
    pub fn finish(&mut self) -> Result<()> {
        if let Output::Software { out, pending } = &mut self.output {
            if let Some(slot) = pending.take() {
                self.frames[slot].slot.wait()?;
                out.present(slot)?;
            }
        }
        Ok(())
    }

    fn draw_swapchain(
        &mut self,
        scene: &Scene<'_>,
        screenshot: Option<&Path>,
        panel: Option<&PanelPaint>,
    ) -> Result<Drawn> {
        let slot_index = self.frame % FRAMES_IN_FLIGHT;
        self.frames[slot_index].slot.wait()?;
        self.collect(slot_index);
        let timed = self.timing_for(slot_index, panel.is_some())?;
        let Output::Swapchain(sc) = &mut self.output else {
            unreachable!("draw_swapchain is called for the swapchain output")
        };
        let frame = &mut self.frames[slot_index];
        let swapchain = sc.swapchain.as_ref().expect("made above");
        let logged = self.log.as_ref().is_some_and(|l| l.logs_frame());
        let when = self
            .log
            .as_ref()
            .map_or(String::new(), |l| l.frame_label(slot_index));
        if logged {
            self.log.as_mut().expect("logged").frame_start(&when);
        }
        let (index, suboptimal) = match swapchain.acquire(&frame.acquired)? {
            Acquired::Image { index, suboptimal } => (index, suboptimal),
            Acquired::OutOfDate => {
                self.stale = true;
                return Ok(Drawn::Skipped);
            }
        };
        let extent = swapchain.extent();
        let views = sc
            .attachments
            .as_ref()
            .expect("made with the swapchain")
            .views_of_swapchain(swapchain, index);
        let renderer = self.renderer.as_mut().expect("made with the swapchain");
        let target = renderer.target();
        let prepared = renderer.prepare(slot_index, scene, extent)?;
        let overlay = panel
            .map(|p| {
                prepare_overlay(
                    &mut self.overlay,
                    &self.device,
                    slot_index,
                    target,
                    extent,
                    p,
                )
            })
            .transpose()?;
        let timing = timing(&self.timers, timed);
        let readback = match screenshot {
            Some(_) => Some(screenshot::buffer(&self.device, extent)?),
            None => None,
        };
        let image = swapchain.image(index);
        let finished = &sc.render_finished[index as usize];
        let semaphores = FrameSemaphores {
            wait: &frame.acquired,
            wait_stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
            signal: finished,
        };
        frame.slot.record(Some(semaphores), None, |rec| {
            if let Some(t) = timing {
                t.queries.reset(rec);
            }
            prepared.record_with_overlay(rec, &views, scene, timing, overlay.as_ref());
            if let Some(buffer) = &readback {
                screenshot::record_copy(rec, image, buffer, extent);
            }
            // To the presentation engine, from wherever the image is now.
            let present = if readback.is_some() {
                ImageBarrier::to_present(
                    vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                    vk::PipelineStageFlags2::COPY,
                    vk::AccessFlags2::NONE,
                )
            } else {
                ImageBarrier::to_present(
                    vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
                    vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
                    vk::AccessFlags2::COLOR_ATTACHMENT_WRITE,
                )
            };
            rec.image_barrier(image, vk::ImageAspectFlags::COLOR, present, "the last writes (drawing or the screenshot copy) finish, and the image goes to PRESENT_SRC, before the presentation engine reads it");
        })?;
        let recreate = swapchain.present(index, finished)?;
        if logged {
            self.log.as_mut().expect("logged").frame_end(&when);
        }
        self.stale |= recreate || suboptimal;
        self.frame += 1;
        if let (Some(buffer), Some(path)) = (readback, screenshot) {
            self.frames[slot_index].slot.wait()?;
            screenshot::save(&buffer, swapchain.format(), extent, path)?;
        }
        Ok(Drawn::Presented)
    }
}

/// The timing of a frame `timed` says is timed, with its slot's queries.
fn timing(
    timers: &[(Option<TimestampQueries>, Option<bool>)],
    timed: Option<(usize, bool)>,
) -> Option<Timing<'_>> {
    let (slot, per_pass) = timed?;
    Some(Timing {
        queries: timers[slot].0.as_ref()?,
        per_pass,
    })
}

/// The panel's textures set and its triangles written for frame `slot` (the painter is
/// made on first use).
fn prepare_overlay<'o>(
    pass: &'o mut Option<OverlayPass>,
    device: &Arc<Device>,
    slot: usize,
    target: TargetFormat,
    extent: vk::Extent2D,
    paint: &PanelPaint,
) -> Result<PreparedOverlay<'o>> {
    if pass.is_none() {
        *pass = Some(OverlayPass::new(device, FRAMES_IN_FLIGHT)?);
    }
    let pass = pass.as_mut().expect("made above");
    for t in &paint.set {
        pass.set_texture(t.id, t.at, t.size, &t.rgba)
            .map_err(anyhow::Error::msg)?;
    }
    let meshes: Vec<OverlayMesh<'_>> = paint
        .meshes
        .iter()
        .map(|m| OverlayMesh {
            clip: m.clip,
            texture: m.texture,
            vertices: &m.vertices,
            indices: &m.indices,
        })
        .collect();
    Ok(pass.prepare(slot, target, extent, paint.pixels_per_point, &meshes)?)
}

impl Drop for WindowRenderer {
    fn drop(&mut self) {
        // Everything below may still be used by frames in flight.
        let _ = self.device.wait_idle();
    }
}
