//! The offscreen render target: a multisampled colour image, a depth image, a
//! single-sample resolve image, and read-back of the result into host memory.
//!
//! GL equivalent: a framebuffer object with `glRenderbufferStorageMultisample` colour and
//! depth attachments, `glBlitFramebuffer` to resolve, and `glReadPixels`.

use std::sync::Arc;

use ash::vk;

use crate::buffer::Buffer;
use crate::commands::{image_barrier, ImageBarrier, OneShot};
use crate::device::Device;
use crate::error::Result;
use crate::image::{Image, ImageDesc, ImageRef};
use crate::MemoryLocation;

/// Colour format of offscreen targets: 8-bit sRGB, so shading happens in linear light and
/// the stored bytes are display-ready (as on an sRGB swapchain).
pub const COLOR_FORMAT: vk::Format = vk::Format::R8G8B8A8_SRGB;

pub use crate::depth::{
    depth_aspects, depth_layout, has_stencil, DEPTH_FORMATS, DEPTH_STENCIL_FORMATS,
};

/// A depth attachment (GL: `glRenderbufferStorageMultisample(GL_DEPTH_COMPONENT32F)`).
pub(crate) fn depth_image(
    device: &Arc<Device>,
    name: &str,
    extent: vk::Extent2D,
    format: vk::Format,
    samples: vk::SampleCountFlags,
) -> Result<Image> {
    Image::new(
        device,
        name,
        ImageDesc {
            extent,
            format,
            // TRANSFER_SRC: single-sample depth can be read back (SVG hidden-line removal).
            usage: vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT
                | if samples == vk::SampleCountFlags::TYPE_1 {
                    vk::ImageUsageFlags::TRANSFER_SRC
                } else {
                    vk::ImageUsageFlags::empty()
                },
            samples,
            aspect: depth_aspects(format),
            mip_levels: 1,
        },
    )
}

/// The image views and formats a frame is rendered into, whatever owns them (an
/// [`OffscreenTarget`] or a swapchain): borrowed from the owner for `'a`, so the recorder
/// can hold a frame's images to outlive its recording. Made only by their owners here.
#[derive(Clone, Copy, Debug)]
pub struct TargetViews<'a> {
    /// Where the rasterizer writes (multisampled, or the final image if samples = 1).
    pub color: vk::ImageView,
    /// The single-sample image that receives the resolve (None when samples = 1).
    pub resolve: Option<vk::ImageView>,
    /// Depth attachment.
    pub depth: vk::ImageView,
    /// The image that ends up holding the picture (resolve image or colour image).
    pub final_image: ImageRef<'a>,
    /// The multisampled colour image (for layout transitions).
    pub color_image: ImageRef<'a>,
    /// The depth image (for layout transitions).
    pub depth_image: ImageRef<'a>,
    /// Size in pixels.
    pub extent: vk::Extent2D,
    /// Colour format.
    pub color_format: vk::Format,
    /// Depth format.
    pub depth_format: vk::Format,
    /// MSAA samples.
    pub samples: vk::SampleCountFlags,
    pub(crate) _owner: std::marker::PhantomData<&'a ()>,
}

/// An offscreen colour + depth target with optional MSAA resolve.
pub struct OffscreenTarget {
    device: Arc<Device>,
    color: Image,
    depth: Image,
    resolve: Option<Image>,
}

impl OffscreenTarget {
    /// Creates a target of `extent` with `samples` (1 or the device's MSAA count).
    pub fn new(
        device: &Arc<Device>,
        extent: vk::Extent2D,
        samples: vk::SampleCountFlags,
    ) -> Result<Self> {
        Self::with_depth_formats(device, extent, samples, &DEPTH_FORMATS)
    }

    /// Like [`OffscreenTarget::new`] with the first of `depth_formats` the device has
    /// ([`DEPTH_STENCIL_FORMATS`] for a stencil buffer).
    pub fn with_depth_formats(
        device: &Arc<Device>,
        extent: vk::Extent2D,
        samples: vk::SampleCountFlags,
        depth_formats: &[vk::Format],
    ) -> Result<Self> {
        Self::with_formats(device, extent, samples, COLOR_FORMAT, depth_formats)
    }

    /// Like [`OffscreenTarget::with_depth_formats`] with a colour format of 4 bytes per
    /// pixel other than [`COLOR_FORMAT`] (`R32_UINT`: face numbers).
    pub fn with_formats(
        device: &Arc<Device>,
        extent: vk::Extent2D,
        samples: vk::SampleCountFlags,
        color_format: vk::Format,
        depth_formats: &[vk::Format],
    ) -> Result<Self> {
        let depth_format = device.find_depth_format(depth_formats)?;
        let msaa = samples != vk::SampleCountFlags::TYPE_1;
        let final_usage = vk::ImageUsageFlags::COLOR_ATTACHMENT
            | vk::ImageUsageFlags::TRANSFER_SRC
            | vk::ImageUsageFlags::SAMPLED;
        let color = Image::new(
            device,
            "offscreen colour",
            ImageDesc {
                extent,
                format: color_format,
                usage: if msaa {
                    vk::ImageUsageFlags::COLOR_ATTACHMENT
                        | vk::ImageUsageFlags::TRANSIENT_ATTACHMENT
                } else {
                    final_usage
                },
                samples,
                aspect: vk::ImageAspectFlags::COLOR,
                mip_levels: 1,
            },
        )?;
        let depth = depth_image(device, "offscreen depth", extent, depth_format, samples)?;
        let resolve = if msaa {
            Some(Image::new(
                device,
                "offscreen resolve",
                ImageDesc {
                    extent,
                    format: color_format,
                    usage: final_usage,
                    samples: vk::SampleCountFlags::TYPE_1,
                    aspect: vk::ImageAspectFlags::COLOR,
                    mip_levels: 1,
                },
            )?)
        } else {
            None
        };
        Ok(Self {
            device: device.clone(),
            color,
            depth,
            resolve,
        })
    }

    /// The views to render into.
    pub fn views(&self) -> TargetViews<'_> {
        let final_image = self.resolve.as_ref().unwrap_or(&self.color);
        TargetViews {
            color: self.color.view(),
            resolve: self.resolve.as_ref().map(|r| r.view()),
            depth: self.depth.view(),
            final_image: final_image.image_ref(),
            color_image: self.color.image_ref(),
            depth_image: self.depth.image_ref(),
            extent: self.color.desc().extent,
            color_format: self.color.desc().format,
            depth_format: self.depth.desc().format,
            samples: self.color.desc().samples,
            _owner: std::marker::PhantomData,
        }
    }

    /// Copies the final image (in `COLOR_ATTACHMENT_OPTIMAL` layout, as rendering leaves
    /// it) to host memory as tightly packed RGBA8 rows, top row first.
    pub fn read_back(&self) -> Result<Vec<u8>> {
        let views = self.views();
        read_back_image(&self.device, views.final_image.raw(), views.extent)
    }
}

impl OffscreenTarget {
    /// Copies the depth image (single-sample, in `DEPTH_ATTACHMENT_OPTIMAL` with its
    /// contents stored by the frame that finished) to host memory as one depth value in
    /// 0..1 per pixel, top row first (GL: `glReadPixels(GL_DEPTH_COMPONENT, GL_FLOAT)`).
    pub fn read_back_depth(&self) -> Result<Vec<f32>> {
        let desc = self.depth.desc();
        if desc.samples != vk::SampleCountFlags::TYPE_1 {
            return Err(crate::error::VkError::Unsupported(
                "the depth of a multisampled target cannot be read back; render with 1 sample"
                    .into(),
            ));
        }
        let extent = desc.extent;
        let texel: u64 = if desc.format == vk::Format::D16_UNORM {
            2
        } else {
            4
        };
        let buffer = Buffer::new(
            &self.device,
            "depth read-back",
            texel * extent.width as u64 * extent.height as u64,
            vk::BufferUsageFlags::TRANSFER_DST,
            MemoryLocation::GpuToCpu,
        )?;
        let once = OneShot::begin(&self.device)?;
        let cmd = once.cmd();
        // SAFETY: `cmd` is the one-shot buffer, recording and ours; the depth image is this
        // target's, alive, left in its depth layout by the frame it finished.
        unsafe {
            image_barrier(
                &self.device,
                cmd,
                self.depth.raw(),
                depth_aspects(desc.format),
                ImageBarrier {
                    old_layout: depth_layout(desc.format),
                    ..ImageBarrier::DEPTH_TO_TRANSFER_SRC
                },
            )
        };
        // SAFETY: as above; the image is now in TRANSFER_SRC_OPTIMAL, the buffer holds one
        // texel per pixel in tight rows, and both outlive `submit_and_wait` below.
        unsafe {
            crate::commands::copy_image_to_buffer(
                &self.device,
                cmd,
                self.depth.raw(),
                vk::ImageAspectFlags::DEPTH,
                buffer.raw(),
                extent,
                extent.width,
            )
        };
        once.submit_and_wait_for_host()?;
        let bytes = buffer.mapped()?;
        Ok(match desc.format {
            vk::Format::D16_UNORM => bytes
                .chunks_exact(2)
                .map(|b| u16::from_le_bytes([b[0], b[1]]) as f32 / 65535.0)
                .collect(),
            // The depth aspect of D24_UNORM_S8_UINT copies as 24 bits in a 32-bit word.
            vk::Format::D24_UNORM_S8_UINT | vk::Format::X8_D24_UNORM_PACK32 => bytes
                .chunks_exact(4)
                .map(|b| {
                    (u32::from_le_bytes([b[0], b[1], b[2], b[3]]) & 0xff_ffff) as f32 / 16_777_215.0
                })
                .collect(),
            _ => bytes
                .chunks_exact(4)
                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                .collect(),
        })
    }
}

/// Reads an RGBA8 image in `COLOR_ATTACHMENT_OPTIMAL` layout back to host memory.
///
/// The copy uses the device's optimal row pitch (`optimalBufferCopyRowPitchAlignment`), and
/// the rows are repacked tightly on the host, so the result does not depend on it.
/// The commands [`read_back_image`] records for a picture of `extent` on `device`, as
/// `toonvk explain` prints them (`call(args) — why` for the barriers): formatted from the same
/// constants the read-back uses.
pub fn read_back_steps(device: &Device, extent: vk::Extent2D) -> Vec<String> {
    let b = ImageBarrier::RENDERED_TO_TRANSFER_SRC;
    let (ss, sa, ds, da) = crate::commands::COPY_TO_HOST;
    let align = device.info().row_pitch_alignment.max(4);
    let pitch = (extent.width as u64 * 4).div_ceil(align) * align;
    vec![
        format!(
            "vkCmdPipelineBarrier2({:?} -> {:?}, {:?} {:?} -> {:?} {:?}) — the frame's colour writes finish, and the image becomes a copy source, before the copy reads it",
            b.old_layout, b.new_layout, b.src_stage, b.src_access, b.dst_stage, b.dst_access
        ),
        format!(
            "vkCmdCopyImageToBuffer(COLOR, {}x{} texels, rows of {} texels: {pitch} bytes, optimalBufferCopyRowPitchAlignment {align})",
            extent.width,
            extent.height,
            pitch / 4
        ),
        format!("vkCmdPipelineBarrier2({ss:?} {sa:?} -> {ds:?} {da:?}) — the copy's writes made visible to the host, which reads the mapped memory after the fence (a fence wait alone does not)"),
        "vkEndCommandBuffer; vkQueueSubmit2 with a fence; vkWaitForFences; the mapped memory".into(),
    ]
}

pub fn read_back_image(
    device: &Arc<Device>,
    image: vk::Image,
    extent: vk::Extent2D,
) -> Result<Vec<u8>> {
    let tight = extent.width as u64 * 4;
    let align = device.info().row_pitch_alignment.max(4);
    let pitch = tight.div_ceil(align) * align;
    let buffer = Buffer::new(
        device,
        "read-back",
        pitch * extent.height as u64,
        vk::BufferUsageFlags::TRANSFER_DST,
        MemoryLocation::GpuToCpu,
    )?;
    let once = OneShot::begin(device)?;
    let cmd = once.cmd();
    // SAFETY: `cmd` is the one-shot buffer, recording and ours; `image` is the target's
    // live colour image, left in COLOR_ATTACHMENT_OPTIMAL by the frame it finished.
    unsafe {
        image_barrier(
            device,
            cmd,
            image,
            vk::ImageAspectFlags::COLOR,
            ImageBarrier::RENDERED_TO_TRANSFER_SRC,
        )
    };
    // SAFETY: `cmd` is the one-shot buffer of `device`, recording, used only here; the image
    // was just transitioned to TRANSFER_SRC_OPTIMAL and the buffer holds `pitch * height`
    // bytes; both outlive `submit_and_wait` below (GL: glReadPixels).
    unsafe {
        crate::commands::copy_image_to_buffer(
            device,
            cmd,
            image,
            vk::ImageAspectFlags::COLOR,
            buffer.raw(),
            extent,
            (pitch / 4) as u32,
        )
    };
    once.submit_and_wait_for_host()?;
    let mapped = buffer.mapped()?;
    let mut out = Vec::with_capacity((tight * extent.height as u64) as usize);
    for row in 0..extent.height as u64 {
        let start = (row * pitch) as usize;
        out.extend_from_slice(&mapped[start..start + tight as usize]);
    }
    Ok(out)
}
