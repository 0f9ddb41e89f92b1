//! 2-D images with a view, backed by gpu-allocator memory.
//!
//! GL equivalent: `glGenTextures`/`glTexStorage2D` and `glGenRenderbuffers`/
//! `glRenderbufferStorageMultisample`: in Vulkan both are a `VkImage` plus memory plus a
//! `VkImageView`, and the usage flags say up front what the image will be used for.

use std::sync::Arc;

use ash::vk;
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme};
use gpu_allocator::MemoryLocation;

use crate::device::Device;
use crate::error::{Check, Result};

/// How to create an [`Image`].
#[derive(Clone, Copy, Debug)]
pub struct ImageDesc {
    /// Width and height in texels.
    pub extent: vk::Extent2D,
    /// Texel format.
    pub format: vk::Format,
    /// What it will be used for.
    pub usage: vk::ImageUsageFlags,
    /// MSAA samples per texel.
    pub samples: vk::SampleCountFlags,
    /// Colour or depth.
    pub aspect: vk::ImageAspectFlags,
    /// Mip levels.
    pub mip_levels: u32,
}

/// A `VkImage`, its memory and a view of all its mips.
pub struct Image {
    device: Arc<Device>,
    image: vk::Image,
    view: vk::ImageView,
    allocation: Option<Allocation>,
    desc: ImageDesc,
}

impl Image {
    /// Creates the image, binds GPU-only memory and creates a 2-D view.
    pub fn new(device: &Arc<Device>, name: &str, desc: ImageDesc) -> Result<Self> {
        let raw = device.raw();
        let info = vk::ImageCreateInfo::default()
            .image_type(vk::ImageType::TYPE_2D)
            .format(desc.format)
            .extent(vk::Extent3D {
                width: desc.extent.width,
                height: desc.extent.height,
                depth: 1,
            })
            .mip_levels(desc.mip_levels)
            .array_layers(1)
            .samples(desc.samples)
            .tiling(vk::ImageTiling::OPTIMAL)
            .usage(desc.usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE)
            .initial_layout(vk::ImageLayout::UNDEFINED);
        // SAFETY: `device` is alive (we hold its Arc); the create info is a local whose
        // extent and usage were checked against the device's limits by the caller.
        let image = unsafe { raw.create_image(&info, None) }.check("vkCreateImage")?;
        // SAFETY: `image` was just created on this device.
        let requirements = unsafe { raw.get_image_memory_requirements(image) };
        let mut this = Self {
            device: device.clone(),
            image,
            view: vk::ImageView::null(),
            allocation: None,
            desc,
        };
        let allocation = device.allocator().allocate(&AllocationCreateDesc {
            name,
            requirements,
            location: MemoryLocation::GpuOnly,
            linear: false,
            allocation_scheme: AllocationScheme::GpuAllocatorManaged,
        })?;
        // SAFETY: the memory handle is only used to bind this image, which the allocation
        // outlives (both are freed together in Drop).
        let (memory, offset) = (unsafe { allocation.memory() }, allocation.offset());
        this.allocation = Some(allocation);
        // SAFETY: the allocation satisfies `requirements`; on failure `this` frees both.
        unsafe { raw.bind_image_memory(image, memory, offset) }.check("vkBindImageMemory")?;
        let view_info = vk::ImageViewCreateInfo::default()
            .image(image)
            .view_type(vk::ImageViewType::TYPE_2D)
            .format(desc.format)
            .subresource_range(
                vk::ImageSubresourceRange::default()
                    .aspect_mask(desc.aspect)
                    .level_count(desc.mip_levels)
                    .layer_count(1),
            );
        // SAFETY: `image` is bound to memory and the view matches its format and mips.
        this.view =
            unsafe { raw.create_image_view(&view_info, None) }.check("vkCreateImageView")?;
        // SAFETY: the image and its view were just created on this device and are ours.
        unsafe {
            device.set_name(image, name);
            device.set_name(this.view, &format!("{name} (view)"));
        }
        Ok(this)
    }

    /// The raw image.
    pub fn raw(&self) -> vk::Image {
        self.image
    }

    /// The image as a recorder takes it: borrowed, so it outlives the recording.
    pub fn image_ref(&self) -> ImageRef<'_> {
        ImageRef::new(self.image)
    }

    /// The view of all mips.
    pub fn view(&self) -> vk::ImageView {
        self.view
    }

    /// What it was created with.
    pub fn desc(&self) -> &ImageDesc {
        &self.desc
    }
}

/// An image handle borrowed from its owner (an [`Image`], a [`crate::swapchain::Swapchain`],
/// a [`crate::target::TargetViews`]): what the recorder's barriers and copies take, so that
/// a recorded image outlives the recording ([`crate::record::Recorder`]). Made only in
/// this crate, from a live owner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageRef<'a> {
    raw: vk::Image,
    _owner: std::marker::PhantomData<&'a ()>,
}

impl ImageRef<'_> {
    pub(crate) fn new(raw: vk::Image) -> Self {
        Self {
            raw,
            _owner: std::marker::PhantomData,
        }
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Image {
        self.raw
    }
}

impl Drop for Image {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none uses the image or view.
        unsafe {
            if self.view != vk::ImageView::null() {
                self.device.raw().destroy_image_view(self.view, None);
            }
            self.device.raw().destroy_image(self.image, None);
        }
        if let Some(allocation) = self.allocation.take() {
            let _ = self.device.allocator().free(allocation);
        }
    }
}
