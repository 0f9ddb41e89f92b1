//! The swapchain: the images a window shows, acquired, rendered and presented in turn.
//!
//! GL equivalent: the default framebuffer and `SwapBuffers`. In Vulkan the application
//! picks the image count, format and present mode (FIFO is vsync), acquires an image,
//! renders, and presents it, and must recreate the swapchain when the window changes
//! (`ERROR_OUT_OF_DATE_KHR`, `SUBOPTIMAL_KHR`, a resize).

use std::sync::Arc;

use ash::vk;

use crate::commands::Semaphore;
use crate::device::Device;
use crate::error::{Check, Result, VkError};
use crate::surface::Surface;

/// The result of [`Swapchain::acquire`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Acquired {
    /// An image to render into; `suboptimal` asks for a recreation after this frame.
    Image {
        /// Index into [`Swapchain::images`].
        index: u32,
        /// The swapchain still works but no longer matches the surface exactly.
        suboptimal: bool,
    },
    /// The swapchain no longer matches the surface: recreate it.
    OutOfDate,
}

/// A `VkSwapchainKHR`, its images and their views.
pub struct Swapchain {
    device: Arc<Device>,
    _surface: Arc<Surface>,
    loader: ash::khr::swapchain::Device,
    swapchain: vk::SwapchainKHR,
    images: Vec<vk::Image>,
    views: Vec<vk::ImageView>,
    format: vk::Format,
    extent: vk::Extent2D,
    present_mode: vk::PresentModeKHR,
    description: String,
}

/// The device extension a swapchain needs.
pub const EXTENSION: &std::ffi::CStr = ash::khr::swapchain::NAME;

impl Swapchain {
    /// Creates a swapchain of `size` (clamped to what the surface allows), or `None` when
    /// the surface has zero area (a minimised window). `old` is retired in the process.
    pub fn new(
        device: &Arc<Device>,
        surface: &Arc<Surface>,
        size: (u32, u32),
        present_mode: vk::PresentModeKHR,
        old: Option<&Swapchain>,
    ) -> Result<Option<Self>> {
        let (caps, formats, modes) = surface.query(device.info().handle)?;
        let extent = if caps.current_extent.width != u32::MAX {
            caps.current_extent
        } else {
            vk::Extent2D {
                width: size
                    .0
                    .clamp(caps.min_image_extent.width, caps.max_image_extent.width),
                height: size
                    .1
                    .clamp(caps.min_image_extent.height, caps.max_image_extent.height),
            }
        };
        if extent.width == 0 || extent.height == 0 {
            return Ok(None);
        }
        // sRGB so shading stays in linear light, as in the offscreen target.
        let format = formats
            .iter()
            .find(|f| {
                matches!(
                    f.format,
                    vk::Format::B8G8R8A8_SRGB | vk::Format::R8G8B8A8_SRGB
                ) && f.color_space == vk::ColorSpaceKHR::SRGB_NONLINEAR
            })
            .or(formats.first())
            .copied()
            .ok_or_else(|| VkError::Unsupported("the surface offers no formats".into()))?;
        let present_mode = if modes.contains(&present_mode) {
            present_mode
        } else {
            log::warn!("present mode {present_mode:?} is not offered; using FIFO");
            vk::PresentModeKHR::FIFO
        };
        let mut count = caps.min_image_count + 1;
        if caps.max_image_count > 0 {
            count = count.min(caps.max_image_count);
        }
        let info = vk::SwapchainCreateInfoKHR::default()
            .surface(surface.raw())
            .min_image_count(count)
            .image_format(format.format)
            .image_color_space(format.color_space)
            .image_extent(extent)
            .image_array_layers(1)
            // TRANSFER_SRC: screenshots copy the exact presented image.
            .image_usage(vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC)
            .image_sharing_mode(vk::SharingMode::EXCLUSIVE)
            .pre_transform(caps.current_transform)
            .composite_alpha(vk::CompositeAlphaFlagsKHR::OPAQUE)
            .present_mode(present_mode)
            .clipped(true)
            .old_swapchain(old.map(|o| o.swapchain).unwrap_or_default());
        let loader = ash::khr::swapchain::Device::new(device.instance().raw(), device.raw());
        // SAFETY: valid device and surface; the old swapchain (if any) is not used again for
        // acquiring once this returns.
        let swapchain =
            unsafe { loader.create_swapchain(&info, None) }.check("vkCreateSwapchainKHR")?;
        // SAFETY: the swapchain was just created.
        let images =
            unsafe { loader.get_swapchain_images(swapchain) }.check("vkGetSwapchainImagesKHR")?;
        let mut this = Self {
            device: device.clone(),
            _surface: surface.clone(),
            loader,
            swapchain,
            images,
            views: Vec::new(),
            format: format.format,
            extent,
            present_mode,
            description: String::new(),
        };
        for &image in &this.images {
            let view_info = vk::ImageViewCreateInfo::default()
                .image(image)
                .view_type(vk::ImageViewType::TYPE_2D)
                .format(format.format)
                .subresource_range(
                    vk::ImageSubresourceRange::default()
                        .aspect_mask(vk::ImageAspectFlags::COLOR)
                        .level_count(1)
                        .layer_count(1),
                );
            // SAFETY: the image belongs to this swapchain; on failure `this` cleans up.
            let view = unsafe { device.raw().create_image_view(&view_info, None) }
                .check("vkCreateImageView")?;
            // SAFETY: the image is this swapchain's and the view was just created; both ours.
            unsafe {
                let i = this.views.len();
                device.set_name(image, &format!("swapchain image {i}"));
                device.set_name(view, &format!("swapchain image {i} (view)"));
            }
            this.views.push(view);
        }
        this.description = format!(
            "{}x{}, {:?} {:?}, minImageCount {} (the surface's minimum {} + 1) gave {} images, presentMode {present_mode:?}, usage COLOR_ATTACHMENT | TRANSFER_SRC, compositeAlpha OPAQUE, {}",
            extent.width,
            extent.height,
            format.format,
            format.color_space,
            count,
            caps.min_image_count,
            this.images.len(),
            if old.is_some() {
                "oldSwapchain = the previous one (retired: its images may finish presenting)"
            } else {
                "no old swapchain"
            }
        );
        log::info!(
            "swapchain {}x{} {:?} {:?}, {} images",
            extent.width,
            extent.height,
            format.format,
            present_mode,
            this.images.len()
        );
        Ok(Some(this))
    }

    /// Acquires the next image; `signal` is signalled when it may be written.
    pub fn acquire(&self, signal: &Semaphore) -> Result<Acquired> {
        // SAFETY: valid swapchain; the semaphore is unsignalled (its last wait completed:
        // the frame slot's fence was waited on).
        match unsafe {
            self.loader.acquire_next_image(
                self.swapchain,
                u64::MAX,
                signal.raw(),
                vk::Fence::null(),
            )
        } {
            Ok((index, suboptimal)) => Ok(Acquired::Image { index, suboptimal }),
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(Acquired::OutOfDate),
            Err(result) => Err(VkError::Call {
                call: "vkAcquireNextImageKHR",
                result,
            }),
        }
    }

    /// Presents image `index` after `wait`; returns true if the swapchain should be
    /// recreated (out of date or suboptimal).
    pub fn present(&self, index: u32, wait: &Semaphore) -> Result<bool> {
        let swapchains = [self.swapchain];
        let indices = [index];
        let waits = [wait.raw()];
        let info = vk::PresentInfoKHR::default()
            .wait_semaphores(&waits)
            .swapchains(&swapchains)
            .image_indices(&indices);
        let queue = self.device.queue();
        // SAFETY: the queue is locked; the image was acquired and rendered into.
        match unsafe { self.loader.queue_present(*queue, &info) } {
            Ok(suboptimal) => Ok(suboptimal),
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(true),
            Err(result) => Err(VkError::Call {
                call: "vkQueuePresentKHR",
                result,
            }),
        }
    }

    /// The images.
    pub fn images(&self) -> &[vk::Image] {
        &self.images
    }

    /// Image `index`, borrowed for recording.
    pub fn image(&self, index: u32) -> crate::image::ImageRef<'_> {
        crate::image::ImageRef::new(self.images[index as usize])
    }

    /// The image views.
    pub fn views(&self) -> &[vk::ImageView] {
        &self.views
    }

    /// Pixel format.
    pub fn format(&self) -> vk::Format {
        self.format
    }

    /// Size in pixels.
    pub fn extent(&self) -> vk::Extent2D {
        self.extent
    }

    /// How it was made (extent, format, image count, present mode, old swapchain), as the
    /// window's explanation prints it.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// The present mode in use.
    pub fn present_mode(&self) -> vk::PresentModeKHR {
        self.present_mode
    }
}

impl Drop for Swapchain {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so no image or view is in use
        // by our commands; the viewer also waits for the device before recreating.
        unsafe {
            for &v in &self.views {
                self.device.raw().destroy_image_view(v, None);
            }
            self.loader.destroy_swapchain(self.swapchain, None);
        }
    }
}
