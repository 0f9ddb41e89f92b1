//! The window's picture without a swapchain, for CPU devices: each frame is rendered into
//! an image of our own, copied into host memory by the device, and handed to softbuffer,
//! which puts it in the window through shared memory (MIT-SHM on X11, `wl_shm` on
//! Wayland).
//!
//! Why: lavapipe 22.3's X11 swapchain sends every frame through the X socket as an
//! `xcb_put_image` (this Mesa has no MIT-SHM path for software devices), 4.4 ms of a
//! frame at 800×600 and about twice that at 1280×720, while GL on llvmpipe presents the
//! same frame through shared memory almost for free. The device's memory is host memory
//! here, so the copy out is a `memcpy`; what reaches the window is the same bytes a
//! B8G8R8A8 sRGB swapchain image would hold.
//!
//! GL equivalent: `glReadPixels` into client memory and `XShmPutImage`, which is what
//! Mesa's software GLX does behind `glXSwapBuffers`.

use std::num::NonZeroU32;
use std::sync::Arc;

use anyhow::{anyhow, Result};
use toonvk::RgbaImage;
use vk_core::attachments::Attachments;
use vk_core::buffer::Buffer;
use vk_core::device::Device;
use vk_core::image::{Image, ImageDesc};
use vk_core::record::Recorder;
use vk_core::target::TargetViews;
use vk_core::{vk, MemoryLocation};
use winit::window::Window;

/// The colour format frames are rendered in: its bytes (B, G, R, A) are softbuffer's
/// `0RGB` words on a little-endian machine once the alpha byte is cleared.
pub const FORMAT: vk::Format = vk::Format::B8G8R8A8_SRGB;

/// One frame slot's target: the final image, the attachments that resolve into it and
/// the host-visible buffer it is copied to.
struct Slot {
    attachments: Attachments,
    image: Image,
    pixels: Buffer,
}

/// softbuffer's surface on the window and a target per frame in flight.
pub struct SoftwareOutput {
    // Field order is drop order: the slots (GPU objects) before the window's surface.
    slots: Vec<Slot>,
    extent: vk::Extent2D,
    surface: softbuffer::Surface<Arc<Window>, Arc<Window>>,
    _context: softbuffer::Context<Arc<Window>>,
}

fn sb_error(what: &str, e: softbuffer::SoftBufferError) -> anyhow::Error {
    anyhow!("software present: {what}: {e}")
}

impl SoftwareOutput {
    /// Connects softbuffer to `window` (the X11 or Wayland connection winit opened).
    pub fn new(window: &Arc<Window>) -> Result<Self> {
        let context = softbuffer::Context::new(window.clone())
            .map_err(|e| sb_error("connecting to the display", e))?;
        let surface = softbuffer::Surface::new(&context, window.clone())
            .map_err(|e| sb_error("the window's surface", e))?;
        Ok(Self {
            slots: Vec::new(),
            extent: vk::Extent2D::default(),
            surface,
            _context: context,
        })
    }

    /// Makes `count` targets of `extent` with `samples` (the device must be idle: the old
    /// targets are destroyed) and sizes softbuffer's buffer to match. Returns the depth
    /// format.
    pub fn resize(
        &mut self,
        device: &Arc<Device>,
        extent: vk::Extent2D,
        samples: vk::SampleCountFlags,
        count: usize,
        stencil: bool,
    ) -> Result<vk::Format> {
        self.slots.clear();
        let (Some(w), Some(h)) = (
            NonZeroU32::new(extent.width),
            NonZeroU32::new(extent.height),
        ) else {
            return Err(anyhow!("software present: a window of zero area"));
        };
        self.surface
            .resize(w, h)
            .map_err(|e| sb_error("resizing", e))?;
        for _ in 0..count {
            let attachments = Attachments::new(device, extent, FORMAT, samples, stencil)?;
            let image = Image::new(
                device,
                "window colour (software present)",
                ImageDesc {
                    extent,
                    format: FORMAT,
                    usage: vk::ImageUsageFlags::COLOR_ATTACHMENT
                        | vk::ImageUsageFlags::TRANSFER_SRC,
                    samples: vk::SampleCountFlags::TYPE_1,
                    aspect: vk::ImageAspectFlags::COLOR,
                    mip_levels: 1,
                },
            )?;
            let pixels = Buffer::new(
                device,
                "window pixels (software present)",
                extent.width as u64 * extent.height as u64 * 4,
                vk::BufferUsageFlags::TRANSFER_DST,
                MemoryLocation::GpuToCpu,
            )?;
            self.slots.push(Slot {
                attachments,
                image,
                pixels,
            });
        }
        self.extent = extent;
        Ok(self.slots[0].attachments.depth_format())
    }

    /// The size of the targets.
    pub fn extent(&self) -> vk::Extent2D {
        self.extent
    }

    /// Whether targets exist.
    pub fn ready(&self) -> bool {
        !self.slots.is_empty()
    }

    /// The views slot `slot` renders into.
    pub fn views(&self, slot: usize) -> TargetViews<'_> {
        let s = &self.slots[slot];
        s.attachments.views_of(&s.image)
    }

    /// Records the copy of slot `slot`'s rendered image into its host buffer, after the
    /// frame's passes.
    pub fn record_copy<'a>(&'a self, rec: &Recorder<'a>, slot: usize) {
        let s = &self.slots[slot];
        rec.read_back_rendered(s.image.image_ref(), &s.pixels, self.extent, "the window");
    }

    /// Puts slot `slot`'s pixels (its frame's fence waited for) in the window.
    pub fn present(&mut self, slot: usize) -> Result<()> {
        let bytes = self.slots[slot].pixels.mapped()?;
        let mut buffer = self
            .surface
            .buffer_mut()
            .map_err(|e| sb_error("the window's buffer", e))?;
        for (out, p) in buffer.iter_mut().zip(bytes.chunks_exact(4)) {
            // B, G, R, A in memory: 0x00RRGGBB with the alpha byte cleared.
            *out = u32::from_le_bytes([p[0], p[1], p[2], 0]);
        }
        buffer.present().map_err(|e| sb_error("presenting", e))
    }

    /// Slot `slot`'s pixels (its frame's fence waited for) as an RGBA picture.
    pub fn picture(&self, slot: usize) -> Result<RgbaImage> {
        let mut pixels = self.slots[slot].pixels.mapped()?.to_vec();
        for p in pixels.chunks_exact_mut(4) {
            p.swap(0, 2);
            p[3] = 255; // the window is opaque
        }
        Ok(RgbaImage {
            width: self.extent.width,
            height: self.extent.height,
            pixels,
        })
    }
}
