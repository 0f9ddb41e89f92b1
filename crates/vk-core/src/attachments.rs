//! The window's attachments: multisampled colour and depth for rendering into an image
//! owned elsewhere (a swapchain image, the viewer's software-output images), which receives
//! the resolve (GL: the default framebuffer's multisample and depth buffers, made with the
//! context).

use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::Result;
use crate::image::{Image, ImageDesc, ImageRef};
use crate::target::{depth_image, TargetViews, DEPTH_FORMATS, DEPTH_STENCIL_FORMATS};

/// Multisampled colour and depth attachments for rendering into an image owned elsewhere
/// (a swapchain image): the frame resolves into it.
pub struct Attachments {
    color: Option<Image>,
    depth: Image,
    format: vk::Format,
    samples: vk::SampleCountFlags,
}

impl Attachments {
    /// Creates attachments of `extent` for a final image of `format`; with `stencil`, the
    /// depth image has a stencil aspect ([`DEPTH_STENCIL_FORMATS`]).
    pub fn new(
        device: &Arc<Device>,
        extent: vk::Extent2D,
        format: vk::Format,
        samples: vk::SampleCountFlags,
        stencil: bool,
    ) -> Result<Self> {
        let depth_format = device.find_depth_format(if stencil {
            &DEPTH_STENCIL_FORMATS
        } else {
            &DEPTH_FORMATS
        })?;
        let color = if samples != vk::SampleCountFlags::TYPE_1 {
            Some(Image::new(
                device,
                "window msaa colour",
                ImageDesc {
                    extent,
                    format,
                    usage: vk::ImageUsageFlags::COLOR_ATTACHMENT
                        | vk::ImageUsageFlags::TRANSIENT_ATTACHMENT,
                    samples,
                    aspect: vk::ImageAspectFlags::COLOR,
                    mip_levels: 1,
                },
            )?)
        } else {
            None
        };
        let depth = depth_image(device, "window depth", extent, depth_format, samples)?;
        Ok(Self {
            color,
            depth,
            format,
            samples,
        })
    }

    /// The depth format.
    pub fn depth_format(&self) -> vk::Format {
        self.depth.desc().format
    }

    /// Views for rendering into swapchain image `index` (which receives the resolve).
    pub fn views_of_swapchain<'a>(
        &'a self,
        swapchain: &'a crate::swapchain::Swapchain,
        index: u32,
    ) -> TargetViews<'a> {
        self.views_into(swapchain.image(index), swapchain.views()[index as usize])
    }

    /// Views for rendering into `image` (which receives the resolve).
    pub fn views_of<'a>(&'a self, image: &'a Image) -> TargetViews<'a> {
        self.views_into(image.image_ref(), image.view())
    }

    fn views_into<'a>(&'a self, image: ImageRef<'a>, view: vk::ImageView) -> TargetViews<'a> {
        let extent = self.depth.desc().extent;
        let (color, resolve, color_image) = match &self.color {
            Some(c) => (c.view(), Some(view), c.image_ref()),
            None => (view, None, image),
        };
        TargetViews {
            color,
            resolve,
            depth: self.depth.view(),
            final_image: image,
            color_image,
            depth_image: self.depth.image_ref(),
            extent,
            color_format: self.format,
            depth_format: self.depth.desc().format,
            samples: self.samples,
            _owner: std::marker::PhantomData,
        }
    }
}
