//! Drawing into the window: the swapchain (or the software output), two frames in
//! flight, recreation, screenshots.
//!
//! Per frame in flight: a command buffer, a fence and an "image acquired" semaphore. Per
//! swapchain image: a "render finished" semaphore (indexed by the acquired image, as
//! current validation layers require). The same `Renderer::record` as the headless path
//! draws the scene; only the target differs. On CPU devices the picture goes to the
//! window through [`super::software_output`] instead of a swapchain.

use std::path::Path;
use std::sync::Arc;

use anyhow::Result;
use toonvk::passes::TargetFormat;
use toonvk::{Renderer, Scene};
use vk_core::attachments::Attachments;
use vk_core::commands::{FrameSemaphores, ImageBarrier, Semaphore};
use vk_core::device::Device;
use vk_core::frame_slot::FrameSlot;
use vk_core::surface::Surface;
use vk_core::swapchain::{Acquired, Swapchain};
use vk_core::vk;

use super::screenshot;
use super::software_output::{self, SoftwareOutput};
use super::window_log::WindowLog;

/// Frames the CPU may record ahead of the GPU.
pub const FRAMES_IN_FLIGHT: usize = 2;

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

    /// Draws and presents one frame of `scene` for a window of `size`. With `screenshot`,
    /// the presented image is also copied out and written there as a PNG.
    pub fn draw(
        &mut self,
        scene: &Scene<'_>,
        size: (u32, u32),
        screenshot: Option<&Path>,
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
        if matches!(self.output, Output::Software { .. }) {
            self.draw_software(scene, screenshot)
        } else {
            self.draw_swapchain(scene, screenshot)
        }
    }

    /// A frame into slot `frame % FRAMES_IN_FLIGHT`'s target, copied out; then the frame
    /// before it (done by now, or finishing while this one waits its turn on the queue) is
    /// put in the window, so that the CPU's copy overlaps the device's next frame.
    fn draw_software(&mut self, scene: &Scene<'_>, screenshot: Option<&Path>) -> Result<Drawn> {
        let slot_index = self.frame % FRAMES_IN_FLIGHT;
        let Output::Software { out, pending } = &mut self.output else {
            unreachable!("draw_software is called for the software output")
        };
        let extent = out.extent();
        let frame = &mut self.frames[slot_index];
        frame.slot.wait()?;
        let renderer = self.renderer.as_mut().expect("made with the targets");
        let prepared = renderer.prepare(slot_index, scene, extent)?;
        let out_ref = &*out;
        let views = out_ref.views(slot_index);
        frame.slot.record(None, None, |rec| {
            prepared.record(rec, &views, scene, None);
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

    fn draw_swapchain(&mut self, scene: &Scene<'_>, screenshot: Option<&Path>) -> Result<Drawn> {
        let Output::Swapchain(sc) = &mut self.output else {
            unreachable!("draw_swapchain is called for the swapchain output")
        };
        let slot_index = self.frame % FRAMES_IN_FLIGHT;
        let frame = &mut self.frames[slot_index];
        frame.slot.wait()?;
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
        let prepared = renderer.prepare(slot_index, scene, extent)?;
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
            prepared.record(rec, &views, scene, None);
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

impl Drop for WindowRenderer {
    fn drop(&mut self) {
        // Everything below may still be used by frames in flight.
        let _ = self.device.wait_idle();
    }
}
