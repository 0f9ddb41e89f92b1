//! Drawing into the window: the swapchain, two frames in flight, recreation, screenshots.
//!
//! Per frame in flight: a command buffer, a fence and an "image acquired" semaphore. Per
//! swapchain image: a "render finished" semaphore (indexed by the acquired image, as
//! current validation layers require). The same `Renderer::record` as the headless path
//! draws the scene; only the target differs.

use std::path::Path;
use std::sync::Arc;

use anyhow::{Context, Result};
use toonvk::passes::TargetFormat;
use toonvk::{Renderer, RgbaImage, Scene};
use vk_core::buffer::Buffer;
use vk_core::commands::{CommandPool, Fence, ImageBarrier, Semaphore};
use vk_core::device::Device;
use vk_core::record::Recorder;
use vk_core::surface::Surface;
use vk_core::swapchain::{Acquired, Swapchain};
use vk_core::target::Attachments;
use vk_core::{vk, MemoryLocation};

/// Frames the CPU may record ahead of the GPU.
pub const FRAMES_IN_FLIGHT: usize = 2;

struct FrameSlot {
    cmd: vk::CommandBuffer,
    fence: Fence,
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

/// The window's swapchain and everything that depends on its size and format.
pub struct WindowRenderer {
    // Field order is drop order (after `Drop::drop` waits for the device).
    renderer: Option<Renderer>,
    attachments: Option<Attachments>,
    render_finished: Vec<Semaphore>,
    swapchain: Option<Swapchain>,
    slots: Vec<FrameSlot>,
    _pool: CommandPool,
    frame: usize,
    present_mode: vk::PresentModeKHR,
    samples: vk::SampleCountFlags,
    stale: bool,
    surface: Arc<Surface>,
    device: Arc<Device>,
}

impl WindowRenderer {
    /// Sets up frames in flight; the swapchain is made on the first draw, with `samples`
    /// MSAA samples (checked by the caller).
    pub fn new(
        device: &Arc<Device>,
        surface: &Arc<Surface>,
        present_mode: vk::PresentModeKHR,
        samples: vk::SampleCountFlags,
    ) -> Result<Self> {
        let pool = CommandPool::new(device)?;
        let cmds = pool.allocate(FRAMES_IN_FLIGHT as u32)?;
        let slots = cmds
            .into_iter()
            .map(|cmd| {
                Ok(FrameSlot {
                    cmd,
                    fence: Fence::new(device, true)?,
                    acquired: Semaphore::new(device)?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            renderer: None,
            attachments: None,
            render_finished: Vec::new(),
            swapchain: None,
            slots,
            _pool: pool,
            frame: 0,
            present_mode,
            samples,
            stale: true,
            surface: surface.clone(),
            device: device.clone(),
        })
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

    fn recreate(&mut self, size: (u32, u32)) -> Result<bool> {
        self.device.wait_idle()?;
        self.attachments = None;
        let new = Swapchain::new(
            &self.device,
            &self.surface,
            size,
            self.present_mode,
            self.swapchain.as_ref(),
        )?;
        self.swapchain = None;
        let Some(swapchain) = new else {
            return Ok(false); // zero area: minimised
        };
        let samples = self.samples;
        let attachments = Attachments::new(
            &self.device,
            swapchain.extent(),
            swapchain.format(),
            samples,
        )?;
        let format = TargetFormat {
            color: swapchain.format(),
            depth: attachments.depth_format(),
            samples,
        };
        if self.renderer.as_ref().map(Renderer::target) != Some(format) {
            let mut renderer = Renderer::new(&self.device, format, FRAMES_IN_FLIGHT)?;
            // A window redraws as the view moves: the one-pass atomic extraction, about
            // half the time; its segment order is not needed for pixels nobody compares.
            renderer.set_ordered_lines(false);
            self.renderer = Some(renderer);
        }
        while self.render_finished.len() < swapchain.images().len() {
            self.render_finished.push(Semaphore::new(&self.device)?);
        }
        self.attachments = Some(attachments);
        self.swapchain = Some(swapchain);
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
        if (self.stale || self.swapchain.is_none()) && !self.recreate(size)? {
            return Ok(Drawn::Skipped);
        }
        let slot_index = self.frame % FRAMES_IN_FLIGHT;
        let slot = &self.slots[slot_index];
        slot.fence.wait()?;
        let swapchain = self.swapchain.as_ref().expect("made above");
        let (index, suboptimal) = match swapchain.acquire(&slot.acquired)? {
            Acquired::Image { index, suboptimal } => (index, suboptimal),
            Acquired::OutOfDate => {
                self.stale = true;
                return Ok(Drawn::Skipped);
            }
        };
        slot.fence.reset()?;
        let extent = swapchain.extent();
        let image = swapchain.images()[index as usize];
        let views = self
            .attachments
            .as_ref()
            .expect("made with the swapchain")
            .views(image, swapchain.views()[index as usize]);
        let renderer = self.renderer.as_mut().expect("made with the swapchain");
        let plan = renderer.prepare(slot_index, scene, extent)?;
        // SAFETY: `slot.cmd` belongs to this frame slot's pool, its fence was waited for
        // above, and the mesh, target and pipelines recorded outlive the frame in flight
        // (the renderer waits for the device before dropping any of them).
        let rec = unsafe { Recorder::new(&self.device, slot.cmd) };
        rec.begin()?;
        renderer.record(&rec, &plan, &views, scene, None);

        let to_present = ImageBarrier::to_present;
        let mut readback = None;
        if screenshot.is_some() {
            rec.image_barrier(
                image,
                vk::ImageAspectFlags::COLOR,
                ImageBarrier::RENDERED_TO_TRANSFER_SRC,
            );
            let buffer = Buffer::new(
                &self.device,
                "screenshot",
                extent.width as u64 * extent.height as u64 * 4,
                vk::BufferUsageFlags::TRANSFER_DST,
                MemoryLocation::GpuToCpu,
            )?;
            rec.copy_image_to_buffer(image, &buffer, extent, extent.width);
            readback = Some(buffer);
        }
        // To the presentation engine, from wherever the image is now.
        let present = if readback.is_some() {
            to_present(
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                vk::PipelineStageFlags2::COPY,
                vk::AccessFlags2::NONE,
            )
        } else {
            to_present(
                vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
                vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
                vk::AccessFlags2::COLOR_ATTACHMENT_WRITE,
            )
        };
        rec.image_barrier(image, vk::ImageAspectFlags::COLOR, present);
        let finished = &self.render_finished[index as usize];
        rec.submit_frame(
            &slot.acquired,
            vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
            finished,
            &slot.fence,
        )?;
        let recreate = swapchain.present(index, finished)?;
        self.stale |= recreate || suboptimal;
        self.frame += 1;
        if let (Some(buffer), Some(path)) = (readback, screenshot) {
            slot.fence.wait()?;
            let bgra = matches!(
                swapchain.format(),
                vk::Format::B8G8R8A8_SRGB | vk::Format::B8G8R8A8_UNORM
            );
            let mut pixels = buffer.mapped()?.to_vec();
            if bgra {
                for p in pixels.chunks_exact_mut(4) {
                    p.swap(0, 2);
                }
            }
            for p in pixels.chunks_exact_mut(4) {
                p[3] = 255; // the swapchain's alpha is not meaningful (opaque composite)
            }
            RgbaImage {
                width: extent.width,
                height: extent.height,
                pixels,
            }
            .save_png(path)
            .with_context(|| "saving the screenshot".to_string())?;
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
