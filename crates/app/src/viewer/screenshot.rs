//! Screenshots of the window: the presented swapchain image copied out (its own barriers,
//! the copy, the host barrier), its bytes turned into RGBA, and the PNG written.

use std::path::Path;

use anyhow::{Context, Result};
use toonvk::RgbaImage;
use vk_core::buffer::Buffer;
use vk_core::device::Device;
use vk_core::image::ImageRef;
use vk_core::record::Recorder;
use vk_core::{vk, MemoryLocation};

/// The host buffer a screenshot of `extent` is copied into (made before the frame records
/// its copy: what a recording uses outlives it).
pub fn buffer(device: &std::sync::Arc<Device>, extent: vk::Extent2D) -> Result<Buffer> {
    Ok(Buffer::new(
        device,
        "screenshot",
        extent.width as u64 * extent.height as u64 * 4,
        vk::BufferUsageFlags::TRANSFER_DST,
        MemoryLocation::GpuToCpu,
    )?)
}

/// Records the copy of the rendered swapchain `image` into `buffer` (read after the
/// frame's fence); the image is left in TRANSFER_SRC_OPTIMAL.
pub fn record_copy<'a>(
    rec: &Recorder<'a>,
    image: ImageRef<'a>,
    buffer: &'a Buffer,
    extent: vk::Extent2D,
) {
    rec.read_back_rendered(image, buffer, extent, "the screenshot");
}

/// Writes the copied image (of `format`, its frame's fence waited for) to `path` as PNG.
pub fn save(buffer: &Buffer, format: vk::Format, extent: vk::Extent2D, path: &Path) -> Result<()> {
    let bgra = matches!(
        format,
        vk::Format::B8G8R8A8_SRGB | vk::Format::B8G8R8A8_UNORM
    );
    let mut pixels = buffer.mapped()?.to_vec();
    for p in pixels.chunks_exact_mut(4) {
        if bgra {
            p.swap(0, 2);
        }
        p[3] = 255; // the swapchain's alpha is not meaningful (opaque composite)
    }
    save_picture(
        RgbaImage {
            width: extent.width,
            height: extent.height,
            pixels,
        },
        path,
    )
}

/// Writes `picture` to `path` as PNG.
pub fn save_picture(picture: RgbaImage, path: &Path) -> Result<()> {
    picture
        .save_png(path)
        .with_context(|| "saving the screenshot".to_string())
}
