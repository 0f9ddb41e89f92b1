//! Sampled textures: upload, mipmap generation, and samplers.
//!
//! GL equivalent: `glTexImage2D` + `glGenerateMipmap` + `glTexParameteri` (filters, wrap,
//! `GL_TEXTURE_MAX_ANISOTROPY`). Vulkan has no `glGenerateMipmap`: each level is blitted
//! from the one above, with a layout transition per level.

use std::sync::Arc;

use ash::vk;

use crate::buffer::Buffer;
use crate::commands::{image_barrier, ImageBarrier, OneShot};
use crate::device::Device;
use crate::error::{Check, Result, VkError};
use crate::image::{Image, ImageDesc};
use crate::MemoryLocation;

/// A `VkSampler`.
pub struct Sampler {
    device: Arc<Device>,
    sampler: vk::Sampler,
}

impl Sampler {
    /// Trilinear, repeating, with up to `max_anisotropy` (used only where the device has
    /// `samplerAnisotropy`).
    pub fn new(device: &Arc<Device>, max_anisotropy: f32) -> Result<Self> {
        let aniso = device.features().sampler_anisotropy && max_anisotropy > 1.0;
        let info = vk::SamplerCreateInfo::default()
            .mag_filter(vk::Filter::LINEAR)
            .min_filter(vk::Filter::LINEAR)
            .mipmap_mode(vk::SamplerMipmapMode::LINEAR)
            .address_mode_u(vk::SamplerAddressMode::REPEAT)
            .address_mode_v(vk::SamplerAddressMode::REPEAT)
            .address_mode_w(vk::SamplerAddressMode::REPEAT)
            .anisotropy_enable(aniso)
            .max_anisotropy(if aniso {
                max_anisotropy.min(device.info().max_anisotropy)
            } else {
                1.0
            })
            .max_lod(vk::LOD_CLAMP_NONE);
        // SAFETY: valid device; anisotropy is only enabled when the feature was enabled.
        let sampler =
            unsafe { device.raw().create_sampler(&info, None) }.check("vkCreateSampler")?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(sampler, "material texture sampler (trilinear, repeat)") };
        Ok(Self {
            device: device.clone(),
            sampler,
        })
    }

    /// Bilinear, clamped to the edge, one level (GL: `GL_LINEAR` with
    /// `GL_CLAMP_TO_EDGE`): a user interface's textures.
    pub fn clamped_linear(device: &Arc<Device>, name: &str) -> Result<Self> {
        let info = vk::SamplerCreateInfo::default()
            .mag_filter(vk::Filter::LINEAR)
            .min_filter(vk::Filter::LINEAR)
            .mipmap_mode(vk::SamplerMipmapMode::NEAREST)
            .address_mode_u(vk::SamplerAddressMode::CLAMP_TO_EDGE)
            .address_mode_v(vk::SamplerAddressMode::CLAMP_TO_EDGE)
            .address_mode_w(vk::SamplerAddressMode::CLAMP_TO_EDGE)
            .max_lod(0.0);
        // SAFETY: valid device; the create info is a local and enables no feature.
        let sampler =
            unsafe { device.raw().create_sampler(&info, None) }.check("vkCreateSampler")?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(sampler, name) };
        Ok(Self {
            device: device.clone(),
            sampler,
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Sampler {
        self.sampler
    }
}

impl Drop for Sampler {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none samples with it.
        unsafe { self.device.raw().destroy_sampler(self.sampler, None) };
    }
}

/// A 2-D RGBA8 texture with a full mip chain, ready for sampling.
pub struct Texture {
    image: Image,
}

impl Texture {
    /// Uploads `pixels` (`width * height * 4` bytes, rows top first) and generates mips.
    /// `srgb` picks `R8G8B8A8_SRGB` (colour textures) over `UNORM` (data).
    pub fn from_rgba8(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        pixels: &[u8],
        srgb: bool,
    ) -> Result<Self> {
        if width == 0 || height == 0 || pixels.len() != (width * height * 4) as usize {
            return Err(VkError::Unsupported(format!(
                "texture {width}x{height} with {} bytes",
                pixels.len()
            )));
        }
        let format = if srgb {
            vk::Format::R8G8B8A8_SRGB
        } else {
            vk::Format::R8G8B8A8_UNORM
        };
        let mip_levels = mip_levels(device, format, width, height);
        Self::upload(device, width, height, pixels, format, mip_levels)
    }

    /// Uploads `pixels` as one `R8G8B8A8_UNORM` level: the bytes sampled as they are, no
    /// mips (a user interface's glyphs and images, drawn at their size).
    pub fn single_level_rgba8(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        pixels: &[u8],
    ) -> Result<Self> {
        if width == 0 || height == 0 || pixels.len() != (width * height * 4) as usize {
            return Err(VkError::Unsupported(format!(
                "texture {width}x{height} with {} bytes",
                pixels.len()
            )));
        }
        Self::upload(device, width, height, pixels, vk::Format::R8G8B8A8_UNORM, 1)
    }

    fn upload(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        pixels: &[u8],
        format: vk::Format,
        mip_levels: u32,
    ) -> Result<Self> {
        let image = Image::new(
            device,
            "texture",
            ImageDesc {
                extent: vk::Extent2D { width, height },
                format,
                usage: vk::ImageUsageFlags::SAMPLED
                    | vk::ImageUsageFlags::TRANSFER_DST
                    | vk::ImageUsageFlags::TRANSFER_SRC,
                samples: vk::SampleCountFlags::TYPE_1,
                aspect: vk::ImageAspectFlags::COLOR,
                mip_levels,
            },
        )?;
        let mut staging = Buffer::new(
            device,
            "texture staging",
            pixels.len() as u64,
            vk::BufferUsageFlags::TRANSFER_SRC,
            MemoryLocation::CpuToGpu,
        )?;
        staging.write(0, pixels)?;
        let once = OneShot::begin(device)?;
        // SAFETY: `once.cmd()` is this one-shot buffer, recording and ours; `image` was
        // created just above (UNDEFINED, `mip_levels` levels of `width`×`height`) and
        // `staging` holds its pixels; both outlive `submit_and_wait` below.
        unsafe {
            record_upload(device, once.cmd(), &image, &staging);
            record_mip_chain(device, once.cmd(), &image, mip_levels);
        }
        once.submit_and_wait()?;
        drop(staging);
        Ok(Self { image })
    }

    /// The view of all mips.
    pub fn view(&self) -> vk::ImageView {
        self.image.view()
    }

    /// Mip levels.
    pub fn mip_levels(&self) -> u32 {
        self.image.desc().mip_levels
    }
}

/// How many mip levels a `width`×`height` texture of `format` gets: the full chain where
/// the device can blit the format with linear filtering (GL: `glGenerateMipmap`), else 1.
fn mip_levels(device: &Device, format: vk::Format, width: u32, height: u32) -> u32 {
    // SAFETY: valid physical device of a live instance.
    let props = unsafe {
        device
            .instance()
            .raw()
            .get_physical_device_format_properties(device.info().handle, format)
    };
    let can_blit = props.optimal_tiling_features.contains(
        vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR
            | vk::FormatFeatureFlags::BLIT_SRC
            | vk::FormatFeatureFlags::BLIT_DST,
    );
    if can_blit {
        32 - width.max(height).leading_zeros()
    } else {
        log::warn!("{format:?} cannot be blitted with linear filtering: texture without mipmaps");
        1
    }
}

fn layers(mip: u32) -> vk::ImageSubresourceLayers {
    vk::ImageSubresourceLayers::default()
        .aspect_mask(vk::ImageAspectFlags::COLOR)
        .mip_level(mip)
        .layer_count(1)
}

/// Records every level of `image` to TRANSFER_DST and the copy of `staging` into level 0
/// (GL: `glTexImage2D`).
///
/// # Safety
///
/// `cmd` is recording, from a pool of `device`, ours alone; `image` is UNDEFINED and
/// `staging` holds its level 0's pixels; both outlive the submission's completion.
unsafe fn record_upload(device: &Device, cmd: vk::CommandBuffer, image: &Image, staging: &Buffer) {
    let extent = image.desc().extent;
    // SAFETY: the caller's contract: `cmd` recording, `image` live and UNDEFINED.
    unsafe {
        image_barrier(
            device,
            cmd,
            image.raw(),
            vk::ImageAspectFlags::COLOR,
            ImageBarrier {
                old_layout: vk::ImageLayout::UNDEFINED,
                new_layout: vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                src_stage: vk::PipelineStageFlags2::NONE,
                src_access: vk::AccessFlags2::NONE,
                dst_stage: vk::PipelineStageFlags2::ALL_TRANSFER,
                dst_access: vk::AccessFlags2::TRANSFER_WRITE,
            },
        );
    }
    let region = vk::BufferImageCopy::default()
        .image_subresource(layers(0))
        .image_extent(vk::Extent3D {
            width: extent.width,
            height: extent.height,
            depth: 1,
        });
    // SAFETY: recording; the image is in TRANSFER_DST layout; staging holds the pixels.
    unsafe {
        device.raw().cmd_copy_buffer_to_image(
            cmd,
            staging.raw(),
            image.raw(),
            vk::ImageLayout::TRANSFER_DST_OPTIMAL,
            &[region],
        )
    };
}

/// Records the mip chain: each level blitted, halved, from the one above, and every
/// level left in SHADER_READ_ONLY (GL: `glGenerateMipmap`).
///
/// # Safety
///
/// `cmd` is recording, from a pool of `device`, ours alone; every level of `image` is in
/// TRANSFER_DST with level 0 written before (as [`record_upload`] leaves it); `image`
/// outlives the submission's completion.
unsafe fn record_mip_chain(
    device: &Device,
    cmd: vk::CommandBuffer,
    image: &Image,
    mip_levels: u32,
) {
    let raw = device.raw();
    let level_barrier = |mip: u32, old, new, src_access, dst_access| {
        let b = [vk::ImageMemoryBarrier2::default()
            .src_stage_mask(vk::PipelineStageFlags2::ALL_TRANSFER)
            .src_access_mask(src_access)
            .dst_stage_mask(
                vk::PipelineStageFlags2::ALL_TRANSFER | vk::PipelineStageFlags2::FRAGMENT_SHADER,
            )
            .dst_access_mask(dst_access)
            .old_layout(old)
            .new_layout(new)
            .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
            .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
            .image(image.raw())
            .subresource_range(
                vk::ImageSubresourceRange::default()
                    .aspect_mask(vk::ImageAspectFlags::COLOR)
                    .base_mip_level(mip)
                    .level_count(1)
                    .layer_count(1),
            )];
        // SAFETY: recording (the caller's contract); the level is in `old` layout as
        // tracked by the loop below.
        unsafe {
            raw.cmd_pipeline_barrier2(
                cmd,
                &vk::DependencyInfo::default().image_memory_barriers(&b),
            )
        };
    };
    let extent = image.desc().extent;
    let (mut w, mut h) = (extent.width as i32, extent.height as i32);
    for mip in 1..mip_levels {
        // Level mip-1 becomes a blit source; level mip is still TRANSFER_DST.
        level_barrier(
            mip - 1,
            vk::ImageLayout::TRANSFER_DST_OPTIMAL,
            vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
            vk::AccessFlags2::TRANSFER_WRITE,
            vk::AccessFlags2::TRANSFER_READ,
        );
        let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
        let blit = vk::ImageBlit::default()
            .src_subresource(layers(mip - 1))
            .src_offsets([vk::Offset3D::default(), vk::Offset3D { x: w, y: h, z: 1 }])
            .dst_subresource(layers(mip))
            .dst_offsets([vk::Offset3D::default(), vk::Offset3D { x: nw, y: nh, z: 1 }]);
        // SAFETY: recording; source and destination levels are in the right layouts.
        unsafe {
            raw.cmd_blit_image(
                cmd,
                image.raw(),
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                image.raw(),
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[blit],
                vk::Filter::LINEAR,
            )
        };
        level_barrier(
            mip - 1,
            vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
            vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
            vk::AccessFlags2::TRANSFER_READ,
            vk::AccessFlags2::SHADER_SAMPLED_READ,
        );
        (w, h) = (nw, nh);
    }
    level_barrier(
        mip_levels - 1,
        vk::ImageLayout::TRANSFER_DST_OPTIMAL,
        vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
        vk::AccessFlags2::TRANSFER_WRITE,
        vk::AccessFlags2::SHADER_SAMPLED_READ,
    );
}
