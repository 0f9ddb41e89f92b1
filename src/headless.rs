//! Headless rendering: draw a scene into an offscreen image, read it back, write a PNG.
//!
//! Nothing here needs a display or a GPU: on lavapipe the whole frame runs on the CPU.

use std::sync::Arc;

use vk_core::device::Device;
use vk_core::frame_slot::FrameSlot;
use vk_core::target::{OffscreenTarget, COLOR_FORMAT, DEPTH_FORMATS, DEPTH_STENCIL_FORMATS};
use vk_core::vk;

use crate::passes::TargetFormat;
use crate::renderer::{Renderer, Scene};
use crate::{Error, Result};

pub use crate::images::RgbaImage;

/// Checks an image size against the device's limits.
pub fn check_size(device: &Device, width: u32, height: u32) -> Result<vk::Extent2D> {
    let info = device.info();
    let max = info
        .max_image_dimension_2d
        .min(info.max_framebuffer[0])
        .min(info.max_framebuffer[1]);
    if width == 0 || height == 0 || width > max || height > max {
        return Err(Error::Invalid(format!(
            "image size {width}x{height}: width and height must be 1 to {max} on {} (maxImageDimension2D / maxFramebufferWidth)",
            info.name
        )));
    }
    Ok(vk::Extent2D { width, height })
}

/// Checks a sample count against the device: a power of two it supports for colour and
/// depth attachments together.
pub fn check_samples(device: &Device, samples: vk::SampleCountFlags) -> Result<()> {
    if device.supports_samples(samples) {
        return Ok(());
    }
    let supported: Vec<String> = (0..7)
        .map(|i| 1u32 << i)
        .filter(|&n| {
            device
                .info()
                .sample_counts
                .contains(vk::SampleCountFlags::from_raw(n))
        })
        .map(|n| n.to_string())
        .collect();
    Err(Error::Invalid(format!(
        "{} MSAA samples: '{}' supports {}",
        samples.as_raw(),
        device.info().name,
        supported.join(", ")
    )))
}

/// The sample count to render with: `requested` (from `--msaa` or the style's
/// `passes.msaa`) if non-zero and supported, else the device's default.
pub fn sample_count(device: &Device, requested: u32) -> Result<vk::SampleCountFlags> {
    if requested == 0 {
        return Ok(device.info().msaa_samples);
    }
    let samples = samples_flag(requested)?;
    check_samples(device, samples)?;
    Ok(samples)
}

/// The sample-count flag for `n` samples (1, 2, 4, 8, 16, 32, 64), or an error.
pub fn samples_flag(n: u32) -> Result<vk::SampleCountFlags> {
    if n.is_power_of_two() && n <= 64 {
        Ok(vk::SampleCountFlags::from_raw(n))
    } else {
        Err(Error::Invalid(format!(
            "{n} MSAA samples: the sample count must be 1, 2, 4, 8, 16, 32 or 64"
        )))
    }
}

/// A renderer bound to one offscreen target, for rendering many pictures of one size.
pub struct Headless {
    device: Arc<Device>,
    renderer: Renderer,
    target: OffscreenTarget,
    slot: FrameSlot,
    /// The outline culling's measure (made the first time it is asked for).
    shown: Option<crate::passes::outline::shown::ShownFaces>,
    extent: vk::Extent2D,
}

impl Headless {
    /// Creates the target with the device's default sample count (4 on GPUs, 1 on CPU
    /// devices: see `PhysicalDeviceInfo::msaa_samples`).
    pub fn new(device: &Arc<Device>, width: u32, height: u32) -> Result<Self> {
        Self::with_samples(device, width, height, device.info().msaa_samples)
    }

    /// Like [`Headless::new`] with a chosen sample count (1 = no MSAA: every pixel is one
    /// fragment's colour, which exact colour-counting tests need). Fails with a clear
    /// message if the device cannot render with that many samples.
    pub fn with_samples(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        samples: vk::SampleCountFlags,
    ) -> Result<Self> {
        Self::with_depth_formats(device, width, height, samples, &DEPTH_FORMATS)
    }

    /// Like [`Headless::with_samples`] with a stencil buffer (the depth format a
    /// depth/stencil one): what `outline.method = "stencil"` draws into. Fails with a clear
    /// message where the device has no depth/stencil format.
    pub fn with_stencil(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        samples: vk::SampleCountFlags,
    ) -> Result<Self> {
        Self::with_depth_formats(device, width, height, samples, &DEPTH_STENCIL_FORMATS)
    }

    /// Makes the target again with a stencil buffer when `scene`'s style needs one and it
    /// has none (the renderer too: its pipelines name the depth format). Once per
    /// `Headless`: a stencil target serves every style.
    fn fit_stencil(&mut self, scene: &Scene<'_>) -> Result<()> {
        if !scene.style.needs_stencil() || self.has_stencil() {
            return Ok(());
        }
        let samples = self.samples();
        *self = Self::with_stencil(&self.device, self.extent.width, self.extent.height, samples)?;
        Ok(())
    }

    /// Whether the target has a stencil buffer.
    pub fn has_stencil(&self) -> bool {
        vk_core::target::has_stencil(self.target.views().depth_format)
    }

    fn with_depth_formats(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        samples: vk::SampleCountFlags,
        depth_formats: &[vk::Format],
    ) -> Result<Self> {
        let extent = check_size(device, width, height)?;
        check_samples(device, samples)?;
        let target = OffscreenTarget::with_depth_formats(device, extent, samples, depth_formats)?;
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
        Ok(Self {
            device: device.clone(),
            renderer,
            target,
            slot: FrameSlot::new(device, "headless frame")?,
            shown: None,
            extent,
        })
    }

    /// The renderer (for printing its pipelines).
    pub fn renderer(&self) -> &Renderer {
        &self.renderer
    }

    /// The renderer (for its pipelines and plans).
    pub fn renderer_mut(&mut self) -> &mut Renderer {
        &mut self.renderer
    }

    /// Draws `scene` once and waits for it; with `timer`, writes its timestamps. Draws again
    /// if the line buffer turned out too small for the view (it grows in between). Returns
    /// the CPU time of the last attempt's `prepare` and `record`.
    pub fn draw(
        &mut self,
        scene: &Scene<'_>,
        timer: Option<crate::renderer::Timing<'_>>,
    ) -> Result<std::time::Duration> {
        self.draw_plan(scene, timer, false, None)
    }

    /// Draws `scene` once and returns the commands recorded, pass by pass (what
    /// `toonvk explain` reads the recorded dynamic state from).
    pub fn trace(&mut self, scene: &Scene<'_>) -> Result<Vec<vk_core::record::Traced>> {
        let mut trace = Vec::new();
        self.draw_plan(scene, None, false, Some(&mut trace))?;
        Ok(trace)
    }

    /// Draws the benchmark floor of `scene` (one depth-only draw of its mesh) and waits.
    pub fn draw_floor(
        &mut self,
        scene: &Scene<'_>,
        timer: Option<crate::renderer::Timing<'_>>,
    ) -> Result<std::time::Duration> {
        self.draw_plan(scene, timer, true, None)
    }

    fn draw_plan(
        &mut self,
        scene: &Scene<'_>,
        timer: Option<crate::renderer::Timing<'_>>,
        floor: bool,
        mut trace: Option<&mut Vec<vk_core::record::Traced>>,
    ) -> Result<std::time::Duration> {
        self.fit_stencil(scene)?;
        let mut cpu = std::time::Duration::ZERO;
        // The buffer grows to the most any view can need, so a second draw always fits.
        for _ in 0..3 {
            let start = std::time::Instant::now();
            let Self {
                slot,
                renderer,
                target,
                extent,
                ..
            } = &mut *self;
            let frame = if floor {
                renderer.prepare_floor(0, scene, *extent)?
            } else {
                renderer.prepare(0, scene, *extent)?
            };
            let views = target.views();
            slot.record_and_wait(trace.as_deref_mut(), |rec| {
                if let Some(t) = timer {
                    t.queries.reset(rec);
                }
                frame.record(rec, &views, scene, timer);
                cpu = start.elapsed();
            })?;
            if !self.renderer.frame_incomplete(0) {
                break;
            }
        }
        Ok(cpu)
    }

    /// The back faces whose outline lines show in `scene`'s final picture, and those whose
    /// lines pass the model's depth test (sorted face numbers; `passes::outline::shown`),
    /// what the outline culling is measured against; None when the style draws no line
    /// outline. Draws nothing into the target.
    pub fn outline_faces_shown(
        &mut self,
        scene: &Scene<'_>,
    ) -> Result<Option<crate::passes::outline::shown::Shown>> {
        use crate::passes::outline::shown::{OutlineLines, ShownFaces};
        let o = &scene.style.outline;
        if !o.enabled || o.method != crate::style::OutlineMethod::Lines {
            return Ok(None);
        }
        let extent = self.extent;
        let device = self.device.clone();
        let (frame_set, layouts, params) = self.renderer.write_frame(0, scene, extent)?;
        let shown = crate::passes::built(&mut self.shown, || {
            ShownFaces::new(&device, layouts, extent)
        })?;
        let two_sided = scene.style.shading.two_sided && !scene.mesh.closed;
        let outline = OutlineLines {
            width: params.line_px,
            bias: vk_core::pipeline::DepthBias {
                constant: o.depth_bias_constant,
                slope: o.depth_bias_slope,
                clamp: 0.0,
            },
            cull_mode: if two_sided {
                vk::CullModeFlags::NONE
            } else {
                vk::CullModeFlags::BACK
            },
        };
        Ok(Some(shown.faces(scene.mesh, frame_set, layouts, outline)?))
    }

    /// Renders `scene` and reads the picture back.
    pub fn render(&mut self, scene: &Scene<'_>) -> Result<RgbaImage> {
        self.draw(scene, None)?;
        let pixels = self.target.read_back()?;
        let mut image = RgbaImage {
            width: self.extent.width,
            height: self.extent.height,
            pixels,
        };
        if scene.style.transparent {
            image.unpremultiply();
        }
        Ok(image)
    }
}

impl Headless {
    /// Renders `scene` and captures what its SVG needs: the picture, the segments the
    /// frame extracted and its depth buffer (the target must have 1 sample: the depth of
    /// a multisampled target cannot be copied).
    pub fn render_capture(
        &mut self,
        scene: &Scene<'_>,
    ) -> Result<(RgbaImage, crate::svg::FrameCapture)> {
        self.renderer.set_keep_depth(true);
        let image = self.render(scene);
        self.renderer.set_keep_depth(false);
        let image = image?;
        let depth = self.target.read_back_depth()?;
        // The line buffers outlive a style without lines: only this frame's count.
        let segments = if crate::passes::lines::uses_segments(scene.style) {
            self.renderer.read_segments()?
        } else {
            Vec::new()
        };
        let (w, h) = (self.extent.width, self.extent.height);
        let (view, proj) = scene
            .camera
            .matrices(&scene.mesh.bounds, w as f32 / h.max(1) as f32);
        Ok((
            image,
            crate::svg::FrameCapture {
                segments,
                depth,
                width: w,
                height: h,
                mvp: proj * view,
            },
        ))
    }

    /// The target's size.
    pub fn extent(&self) -> vk::Extent2D {
        self.extent
    }

    /// The target's sample count.
    pub fn samples(&self) -> vk::SampleCountFlags {
        self.renderer.target().samples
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
