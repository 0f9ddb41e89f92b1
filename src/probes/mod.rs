//! Driver probes: small scenes that isolate one Vulkan feature the report's GL pipeline
//! depends on and check the driver's output against the rule of the Vulkan specification,
//! with no reference image: wide lines (`wideLines`, and `strictLines` rectangles against
//! parallelograms), `polygonMode = LINE`, MSAA coverage and its resolve, sRGB encoding, and
//! timestamps. Each says what the specification demands, what the driver did, and whether
//! that is within tolerance; a device without the feature reports "not supported".
//!
//! Each probe takes what it asks the driver for and what it expects separately, so that a
//! negative control (asking for a 4-px line and expecting 5) shows the probe can fail.

use std::sync::Arc;

use serde::Serialize;
use vk_core::device::Device;
use vk_core::frame_slot::FrameSlot;
use vk_core::pipeline::{
    BlendState, DepthState, Pipeline, PipelineDesc, PipelineLayout, RasterState, VertexInput,
};
use vk_core::query::TimestampQueries;
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::target::{OffscreenTarget, COLOR_FORMAT};
use vk_core::vk;

use crate::images::RgbaImage;
use crate::Result;

mod checks;
mod srgb_store;

pub use checks::{depth_bias, msaa_resolve, polygon_line, srgb, timestamps, wide_lines};
#[cfg(target_arch = "x86_64")]
pub use srgb_store::llvmpipe_model;
pub use srgb_store::{cpu_model, exact_levels, ramp_values, srgb_store};

/// Side of the probes' square target in pixels.
pub const SIZE: u32 = 64;

/// A probe's outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ProbeResult {
    /// Test name (`wide_lines`).
    pub name: String,
    /// Whether the device has what the probe needs.
    pub supported: bool,
    /// What the specification demands.
    pub demanded: String,
    /// What the driver did.
    pub observed: String,
    /// Within the specification's tolerance.
    pub pass: bool,
}

/// One draw for a probe: up to three clip-space points, the topology, the polygon mode,
/// the line width (dynamic), the sample count; cleared to `clear` (linear).
#[derive(Clone, Copy, Debug)]
pub struct Draw {
    /// Clip-space x, y of up to three vertices.
    pub points: [[f32; 2]; 3],
    /// Vertices drawn (2 for a line, 3 for a triangle, 0 for a clear only).
    pub count: u32,
    /// LINE_LIST or TRIANGLE_LIST.
    pub topology: vk::PrimitiveTopology,
    /// FILL or LINE.
    pub polygon_mode: vk::PolygonMode,
    /// `vkCmdSetLineWidth`.
    pub line_width: f32,
    /// MSAA samples.
    pub samples: vk::SampleCountFlags,
    /// Clear colour (linear).
    pub clear: [f32; 4],
}

impl Default for Draw {
    fn default() -> Self {
        Self {
            points: [[0.0; 2]; 3],
            count: 0,
            topology: vk::PrimitiveTopology::TRIANGLE_LIST,
            polygon_mode: vk::PolygonMode::FILL,
            line_width: 1.0,
            samples: vk::SampleCountFlags::TYPE_1,
            clear: [0.0, 0.0, 0.0, 1.0],
        }
    }
}

/// What the probes draw with.
pub struct Prober {
    device: Arc<Device>,
    layout: Arc<PipelineLayout>,
    vertex: ShaderModule,
    fragment: ShaderModule,
    ramp: ShaderModule,
}

impl Prober {
    /// Loads the probe shaders on `device`.
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let layout = PipelineLayout::new(
            device,
            "layout: probes (3 points as push constants)",
            &[],
            &[vk::PushConstantRange {
                stage_flags: vk::ShaderStageFlags::VERTEX,
                offset: 0,
                size: 48,
            }],
        )?;
        Ok(Self {
            device: device.clone(),
            layout,
            vertex: ShaderModule::new(device, crate::shaders::PROBE_VERT)?,
            fragment: ShaderModule::new(device, crate::shaders::PROBE_FRAG)?,
            ramp: ShaderModule::new(device, crate::shaders::PROBE_RAMP_FRAG)?,
        })
    }

    /// The device probed.
    pub fn device(&self) -> &Arc<Device> {
        &self.device
    }

    /// A probe pipeline: no vertex buffers, no depth test, opaque, into the probes'
    /// target at `samples`; callers change what their probe is about.
    fn desc(&self, name: &str, samples: vk::SampleCountFlags) -> Result<PipelineDesc> {
        Ok(PipelineDesc {
            name: name.into(),
            topology: vk::PrimitiveTopology::TRIANGLE_LIST,
            vertex_input: VertexInput::none(),
            raster: RasterState::FILL,
            depth: DepthState {
                test: false,
                write: false,
                compare: vk::CompareOp::ALWAYS,
            },
            stencil: None,
            blend: BlendState::OPAQUE,
            dynamic: vec![],
            samples,
            color_format: COLOR_FORMAT,
            depth_format: self
                .device
                .find_depth_format(&vk_core::target::DEPTH_FORMATS)?,
            specialization: vec![],
        })
    }

    fn pipeline(&self, desc: &PipelineDesc) -> Result<Pipeline> {
        Ok(Pipeline::new(
            &self.device,
            &self.layout,
            desc,
            &self.vertex,
            Some(&self.fragment),
        )?)
    }

    /// Draws `d` into a fresh `SIZE`×`SIZE` sRGB target and reads it back; with `timer`,
    /// timestamps before and after the draw are written into it.
    pub fn draw(&self, d: &Draw, timer: Option<&TimestampQueries>) -> Result<RgbaImage> {
        let pipeline = self.pipeline(&PipelineDesc {
            topology: d.topology,
            raster: RasterState {
                polygon_mode: d.polygon_mode,
                ..RasterState::FILL
            },
            dynamic: vec![vk::DynamicState::LINE_WIDTH],
            ..self.desc("probe", d.samples)?
        })?;
        let mut canvas = Canvas::new(&self.device, d.samples)?;
        canvas.record(d.clear, timer, |rec| {
            if d.count > 0 {
                rec.bind_pipeline(&pipeline);
                rec.set_line_width(d.line_width);
                let points = d.points.map(|[x, y]| [x, y, 0.5]);
                rec.push_constants(
                    &self.layout,
                    vk::ShaderStageFlags::VERTEX,
                    &point_bytes(&points),
                );
                rec.draw(d.count);
            }
        })
    }
}

impl Prober {
    /// Draws `glsl/probe_ramp.frag` over the whole one-sample target: each pixel stores
    /// its own linear value ([`ramp_values`]) through the sRGB attachment.
    pub fn ramp(&self) -> Result<RgbaImage> {
        let one = vk::SampleCountFlags::TYPE_1;
        let pipeline = Pipeline::new(
            &self.device,
            &self.layout,
            &self.desc("probe sRGB ramp", one)?,
            &self.vertex,
            Some(&self.ramp),
        )?;
        let mut canvas = Canvas::new(&self.device, one)?;
        canvas.record([0.0, 0.0, 0.0, 1.0], None, |rec| {
            rec.bind_pipeline(&pipeline);
            let points = [[-1.0, -1.0, 0.5], [3.0, -1.0, 0.5], [-1.0, 3.0, 0.5]];
            rec.push_constants(
                &self.layout,
                vk::ShaderStageFlags::VERTEX,
                &point_bytes(&points),
            );
            rec.draw(3);
        })
    }
}

/// A fresh `SIZE`×`SIZE` sRGB target at some sample count and the slot that records into
/// it: made before a probe records, so that the probe's pipelines outlive the recording.
struct Canvas {
    target: OffscreenTarget,
    slot: FrameSlot,
}

impl Canvas {
    fn new(device: &Arc<Device>, samples: vk::SampleCountFlags) -> Result<Self> {
        let extent = vk::Extent2D {
            width: SIZE,
            height: SIZE,
        };
        Ok(Self {
            target: OffscreenTarget::new(device, extent, samples)?,
            slot: FrameSlot::new(device, "probe")?,
        })
    }

    /// Records `draw` inside a rendering scope cleared to `clear` (with `timer`,
    /// timestamps before and after), submits, waits and reads the picture back.
    fn record<'a>(
        &'a mut self,
        clear: [f32; 4],
        timer: Option<&'a TimestampQueries>,
        draw: impl FnOnce(&Recorder<'a>),
    ) -> Result<RgbaImage> {
        let Self { target, slot } = self;
        let views = target.views();
        slot.record_and_wait(None, |rec| {
            if let Some(t) = timer {
                t.reset(rec);
                t.write(rec, vk::PipelineStageFlags2::ALL_COMMANDS, 0);
            }
            rec.begin_rendering(&views, Some(clear), false);
            rec.set_viewport_gl(views.extent);
            draw(rec);
            rec.end_rendering();
            if let Some(t) = timer {
                t.write(rec, vk::PipelineStageFlags2::ALL_COMMANDS, 1);
            }
        })?;
        Ok(RgbaImage {
            width: SIZE,
            height: SIZE,
            pixels: target.read_back()?,
        })
    }
}

/// Three clip-space points (x, y, depth) as the probe shader's push constants.
fn point_bytes(points: &[[f32; 3]; 3]) -> [u8; 48] {
    let mut bytes = [0u8; 48];
    for (i, p) in points.iter().enumerate() {
        for (k, c) in p.iter().enumerate() {
            bytes[16 * i + 4 * k..16 * i + 4 * k + 4].copy_from_slice(&c.to_le_bytes());
        }
    }
    bytes
}

/// Depth bias as `vkCmdSetDepthBias` takes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bias {
    /// depthBiasConstantFactor.
    pub constant: f32,
    /// depthBiasClamp.
    pub clamp: f32,
    /// depthBiasSlopeFactor.
    pub slope: f32,
}

impl Prober {
    /// Draws triangle `a` depth-only (LESS, depth written), then triangle `b` in white with
    /// `bias` (LESS): whether `b` shows at the centre pixel, i.e. whether its biased depth
    /// came out in front of `a`'s.
    pub fn biased_in_front(&self, a: [[f32; 3]; 3], b: [[f32; 3]; 3], bias: Bias) -> Result<bool> {
        let one = vk::SampleCountFlags::TYPE_1;
        let first = self.pipeline(&PipelineDesc {
            depth: DepthState::LESS,
            blend: BlendState::NO_COLOR,
            ..self.desc("probe depth", one)?
        })?;
        let second = self.pipeline(&PipelineDesc {
            raster: RasterState {
                depth_bias: Some(vk_core::pipeline::DepthBias {
                    constant: 0.0,
                    slope: 0.0,
                    clamp: 0.0,
                }),
                ..RasterState::FILL
            },
            depth: DepthState::LESS,
            dynamic: vec![vk::DynamicState::DEPTH_BIAS],
            ..self.desc("probe biased", one)?
        })?;
        let mut canvas = Canvas::new(&self.device, one)?;
        let img = canvas.record([0.0, 0.0, 0.0, 1.0], None, |rec| {
            rec.bind_pipeline(&first);
            rec.push_constants(&self.layout, vk::ShaderStageFlags::VERTEX, &point_bytes(&a));
            rec.draw(3);
            rec.bind_pipeline(&second);
            rec.set_depth_bias(vk_core::pipeline::DepthBias {
                constant: bias.constant,
                clamp: bias.clamp,
                slope: bias.slope,
            });
            rec.push_constants(&self.layout, vk::ShaderStageFlags::VERTEX, &point_bytes(&b));
            rec.draw(3);
        })?;
        Ok(lit(&img, SIZE / 2, SIZE / 2))
    }
}

/// Pixel x, y (framebuffer coordinates, +y down) to clip space with the GL viewport.
pub(crate) fn clip(x: f32, y: f32) -> [f32; 2] {
    [2.0 * x / SIZE as f32 - 1.0, 1.0 - 2.0 * y / SIZE as f32]
}

pub(crate) fn lit(img: &RgbaImage, x: u32, y: u32) -> bool {
    img.pixel(x, y)[0] > 127
}

/// The probes' names, in the order [`all`] runs them.
pub const NAMES: [&str; 8] = [
    "wide_lines",
    "polygon_mode_line",
    "depth_bias",
    "srgb_encoding",
    "srgb_store",
    "msaa_resolve_1",
    "msaa_resolve_4",
    "timestamps",
];

/// The probes as the conformance run makes them: each with the values the specification
/// demands.
pub fn all(p: &Prober) -> Vec<(String, Result<ProbeResult>)> {
    let widths: Vec<(f32, f32)> = [1.0, 2.0, 3.0, 5.0, 8.0, 16.0]
        .into_iter()
        .map(|w| (w, w))
        .collect();
    vec![
        ("wide_lines".into(), wide_lines(p, &widths)),
        (
            "polygon_mode_line".into(),
            polygon_line(p, vk::PolygonMode::LINE),
        ),
        ("depth_bias".into(), depth_bias(p, 0.0)),
        (
            "srgb_encoding".into(),
            srgb(p, &crate::style::linear_to_srgb),
        ),
        (
            "srgb_store".into(),
            srgb_store(p, p.device.info().driver_id == vk::DriverId::MESA_LLVMPIPE),
        ),
        (
            "msaa_resolve_1".into(),
            msaa_resolve(p, vk::SampleCountFlags::TYPE_1, 1),
        ),
        (
            "msaa_resolve_4".into(),
            msaa_resolve(p, vk::SampleCountFlags::TYPE_4, 4),
        ),
        ("timestamps".into(), timestamps(p, 10e9)),
    ]
}
