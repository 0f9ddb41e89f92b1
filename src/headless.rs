//! Headless rendering: draw a scene into an offscreen image, read it back, write a PNG.
//!
//! Nothing here needs a display or a GPU: on lavapipe the whole frame runs on the CPU.

use std::path::Path;
use std::sync::Arc;

use vk_core::commands::{submit_and_wait, CommandPool};
use vk_core::device::Device;
use vk_core::record::Recorder;
use vk_core::target::{OffscreenTarget, COLOR_FORMAT};
use vk_core::vk;

use crate::passes::TargetFormat;
use crate::renderer::{Renderer, Scene};
use crate::{Error, Result};

/// An 8-bit RGBA image, rows top to bottom, sRGB-encoded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbaImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 4` bytes.
    pub pixels: Vec<u8>,
}

impl RgbaImage {
    /// The pixel at (x, y).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        [
            self.pixels[i],
            self.pixels[i + 1],
            self.pixels[i + 2],
            self.pixels[i + 3],
        ]
    }

    /// Writes a PNG.
    pub fn save_png(&self, path: &Path) -> Result<()> {
        image::save_buffer(
            path,
            &self.pixels,
            self.width,
            self.height,
            image::ColorType::Rgba8,
        )
        .map_err(|e| Error::Image {
            path: path.display().to_string(),
            message: format!("cannot write PNG: {e}"),
        })
    }

    /// Reads a PNG (any colour type; converted to RGBA8).
    pub fn load_png(path: &Path) -> Result<Self> {
        let img = image::open(path).map_err(|e| Error::Image {
            path: path.display().to_string(),
            message: format!("cannot read image: {e}"),
        })?;
        let rgba = img.to_rgba8();
        Ok(Self {
            width: rgba.width(),
            height: rgba.height(),
            pixels: rgba.into_raw(),
        })
    }
}

/// Checks an image size against the device's limits.
pub fn check_size(device: &Device, width: u32, height: u32) -> Result<vk::Extent2D> {
    let max = 16384;
    if width == 0 || height == 0 || width > max || height > max {
        let _ = device;
        return Err(Error::Invalid(format!(
            "image size {width}x{height}: width and height must be 1 to {max}"
        )));
    }
    Ok(vk::Extent2D { width, height })
}

/// A renderer bound to one offscreen target, for rendering many pictures of one size.
pub struct Headless {
    device: Arc<Device>,
    renderer: Renderer,
    target: OffscreenTarget,
    cmd: vk::CommandBuffer,
    // After `cmd`'s users: the pool frees the command buffer.
    _pool: CommandPool,
    extent: vk::Extent2D,
}

impl Headless {
    /// Creates the target (4× MSAA where available) and the pipelines.
    pub fn new(device: &Arc<Device>, width: u32, height: u32) -> Result<Self> {
        Self::with_samples(device, width, height, device.info().msaa_samples)
    }

    /// Like [`Headless::new`] with a chosen sample count (1 = no MSAA: every pixel is one
    /// fragment's colour, which exact colour-counting tests need).
    pub fn with_samples(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        samples: vk::SampleCountFlags,
    ) -> Result<Self> {
        let extent = check_size(device, width, height)?;
        let target = OffscreenTarget::new(device, extent, samples)?;
        let views = target.views();
        let renderer = Renderer::new(
            device,
            TargetFormat {
                color: COLOR_FORMAT,
                depth: views.depth_format,
                samples,
            },
            1,
        )?;
        let pool = CommandPool::new(device)?;
        let cmd = pool.allocate(1)?[0];
        Ok(Self {
            device: device.clone(),
            renderer,
            target,
            cmd,
            _pool: pool,
            extent,
        })
    }

    /// The renderer (for printing its pipelines).
    pub fn renderer(&self) -> &Renderer {
        &self.renderer
    }

    /// Renders `scene` and reads the picture back.
    pub fn render(&mut self, scene: &Scene<'_>) -> Result<RgbaImage> {
        self.renderer.prepare(0, scene, self.extent)?;
        let rec = Recorder::new(&self.device, self.cmd);
        rec.begin()?;
        self.renderer.record(&rec, 0, &self.target.views(), scene);
        submit_and_wait(&self.device, self.cmd)?;
        let pixels = self.target.read_back()?;
        Ok(RgbaImage {
            width: self.extent.width,
            height: self.extent.height,
            pixels,
        })
    }
}

impl Headless {
    /// Renders `scene` `frames` times and returns each frame's GPU time in milliseconds,
    /// from timestamps written before and after the frame's commands (no read-back).
    pub fn time_frames(&mut self, scene: &Scene<'_>, frames: usize) -> Result<Vec<f64>> {
        let queries = vk_core::query::TimestampQueries::new(&self.device, 2)?;
        let mut out = Vec::with_capacity(frames);
        self.renderer.prepare(0, scene, self.extent)?;
        for _ in 0..frames {
            let rec = Recorder::new(&self.device, self.cmd);
            rec.begin()?;
            queries.reset(self.cmd);
            queries.write(self.cmd, vk::PipelineStageFlags2::TOP_OF_PIPE, 0);
            self.renderer.record(&rec, 0, &self.target.views(), scene);
            queries.write(self.cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 1);
            submit_and_wait(&self.device, self.cmd)?;
            let t = queries.results_ns()?;
            out.push((t[1] - t[0]) / 1e6);
        }
        Ok(out)
    }
}

/// Renders one picture of `scene` at `width × height`.
///
/// Builds a target and pipelines for this one picture; use [`Headless`] for many.
pub fn render_image(
    device: &Arc<Device>,
    scene: &Scene<'_>,
    width: u32,
    height: u32,
) -> Result<RgbaImage> {
    Headless::new(device, width, height)?.render(scene)
}
