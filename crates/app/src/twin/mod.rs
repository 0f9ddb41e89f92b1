//! `toonvk twin`: one scene drawn by the Vulkan renderer and by the GL twin
//! (`crates/gl-twin`, the report's GL 3.3 calls), from one style, with the measured
//! difference of each pass and of each known difference between the APIs.
//!
//! Both sides get the same numbers: the GL program is `glsl/`'s source rewritten as GLSL
//! 330, its uniform buffer holds the bytes of the Vulkan frame's uniform block, each draw's
//! material block the bytes the model pass pushes, and its constants the model pipeline's
//! specialization constants. What is left is what the APIs themselves do differently.

mod differences;
mod gl_scene;

use std::path::Path;

use anyhow::{Context, Result};
use toonvk::compare::flip;
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::Headless;
use toonvk::style::Style;
use toonvk::{Camera, RgbaImage, Scene};
use toonvk_gl_twin as gl;
use vk_core::validation::ValidationMessage;
use vk_core::vk;

use crate::cli::{Difference, TwinArgs};

pub use differences::demonstrate;

/// How two pictures differ.
#[derive(Clone, Copy, Debug)]
pub struct Figures {
    /// FLIP mean.
    pub mean: f32,
    /// FLIP 99th percentile.
    pub p99: f32,
    /// Share of pixels with any channel different.
    pub differing: f64,
}

impl std::fmt::Display for Figures {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "FLIP mean {:.5}, p99 {:.4}, {:.3} % of pixels differ",
            self.mean,
            self.p99,
            100.0 * self.differing
        )
    }
}

/// The figures of `b` against `a`, and FLIP's heat map.
pub fn figures(a: &RgbaImage, b: &RgbaImage) -> Result<(Figures, RgbaImage)> {
    let c = flip(a, b)?;
    let differing = a
        .pixels
        .chunks_exact(4)
        .zip(b.pixels.chunks_exact(4))
        .filter(|(p, q)| p[..3] != q[..3])
        .count() as f64
        / (a.width as f64 * a.height as f64);
    Ok((
        Figures {
            mean: c.mean,
            p99: c.p99,
            differing,
        },
        c.heat_map,
    ))
}

/// The outline alone: black where the whole frame differs from the model pass alone,
/// white elsewhere.
pub fn outline_only(frame: &RgbaImage, model: &RgbaImage) -> RgbaImage {
    let pixels = frame
        .pixels
        .chunks_exact(4)
        .zip(model.pixels.chunks_exact(4))
        .flat_map(|(f, m)| {
            if f[..3] != m[..3] {
                [0, 0, 0, 255]
            } else {
                [255; 4]
            }
        })
        .collect();
    RgbaImage {
        width: frame.width,
        height: frame.height,
        pixels,
    }
}

/// The two sides of one comparison: a Vulkan device with a one-sample target, and a GL
/// context.
pub struct Twin<'a> {
    gpu: &'a toonvk::Gpu,
    headless: Headless,
    headless_stencil: Option<Headless>,
    gl: gl::Context,
    size: [u32; 2],
}

/// One model as both sides need it.
pub struct Model {
    /// The mesh (GL reads its vertices).
    pub mesh: mesh::Mesh,
    /// The camera.
    pub camera: Camera,
}

impl<'a> Twin<'a> {
    /// Both sides at `size` pixels.
    pub fn new(gpu: &'a toonvk::Gpu, size: [u32; 2]) -> Result<Self> {
        let headless =
            Headless::with_samples(&gpu.device, size[0], size[1], vk::SampleCountFlags::TYPE_1)?;
        let gl = gl::Context::new()?;
        Ok(Self {
            gpu,
            headless,
            headless_stencil: None,
            gl,
            size,
        })
    }

    /// `GL_RENDERER` and `GL_VERSION`, and the Vulkan device with its driver.
    pub fn drivers(&self) -> (String, String) {
        let (r, v) = self.gl.strings();
        let info = self.gpu.device.info();
        (
            format!("{r}, OpenGL {v}"),
            format!(
                "{} ({}, Vulkan {})",
                info.name,
                info.driver,
                info.api_version_string()
            ),
        )
    }

    /// The Vulkan picture of `style` (stencil outlines on a target with a stencil aspect).
    pub fn vulkan(&mut self, model: &Model, style: &Style) -> Result<RgbaImage> {
        let gpu_mesh = GpuMesh::upload(&self.gpu.device, &model.mesh, &style.texture)?;
        let scene = Scene {
            mesh: &gpu_mesh,
            camera: model.camera,
            style,
        };
        let headless = if style.outline.enabled
            && style.outline.method == toonvk::style::OutlineMethod::Stencil
        {
            if self.headless_stencil.is_none() {
                self.headless_stencil = Some(Headless::with_stencil(
                    &self.gpu.device,
                    self.size[0],
                    self.size[1],
                    vk::SampleCountFlags::TYPE_1,
                )?);
            }
            self.headless_stencil.as_mut().expect("just made")
        } else {
            &mut self.headless
        };
        Ok(headless.render(&scene)?)
    }

    /// The GL picture of `style` with `options`.
    pub fn gl(&mut self, model: &Model, style: &Style, options: gl::Options) -> Result<RgbaImage> {
        gl_scene::check_style(style)?;
        let gpu_mesh = GpuMesh::upload(&self.gpu.device, &model.mesh, &style.texture)?;
        let inputs = gl_scene::inputs(
            &model.mesh,
            &gpu_mesh,
            style,
            &model.camera,
            self.size,
            self.gpu.device.info().max_image_dimension_2d,
            !options.clip_zero_to_one,
        )?;
        let anisotropy = if self.gpu.device.features().sampler_anisotropy {
            16.0f32.min(self.gpu.device.info().max_anisotropy)
        } else {
            1.0
        };
        let scene = gl_scene::scene(&inputs, &model.mesh, self.size, anisotropy, options);
        let p = gl::draw(&self.gl, &scene)?;
        Ok(RgbaImage {
            width: p.width,
            height: p.height,
            pixels: p.pixels,
        })
    }
}

/// GL's state matched to Vulkan's, except the differences in `native`.
pub fn options(native: &[Difference]) -> gl::Options {
    gl::Options {
        provoking_first: !native.contains(&Difference::ProvokingVertex),
        clip_zero_to_one: !native.contains(&Difference::ClipDepth),
        depth: if native.contains(&Difference::DepthFormat) {
            gl::DepthBits::Fixed24
        } else {
            gl::DepthBits::Float32
        },
        srgb: !native.contains(&Difference::Srgb),
    }
}

/// The style the Vulkan side draws: `style` with GL's wide lines (Bresenham) unless
/// `wide-lines` is left native.
pub fn vulkan_style(style: &Style, native: &[Difference]) -> Style {
    let mut s = style.clone();
    if !native.contains(&Difference::WideLines) {
        s.outline.line_rasterization = toonvk::style::LineRasterization::Bresenham;
    }
    s
}

/// Both pictures of `style` with the differences in `native` left in: (GL, Vulkan).
pub fn pictures(
    twin: &mut Twin<'_>,
    model: &Model,
    style: &Style,
    native: &[Difference],
) -> Result<(RgbaImage, RgbaImage)> {
    let gl = twin.gl(model, style, options(native))?;
    let vulkan = twin.vulkan(model, &vulkan_style(style, native))?;
    Ok((gl, vulkan))
}

fn save(dir: &Path, name: &str, img: &RgbaImage) -> Result<()> {
    // Never over an input (a texture or style kept in DIR): write_atomic refuses, naming both.
    Ok(toonvk::safe_write::write_atomic(
        &dir.join(name),
        &img.png_bytes()?,
    )?)
}

/// `toonvk twin`.
pub fn run(args: &TwinArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let style = crate::scene_args::build_style(&args.scene)?;
    gl_scene::check_style(&style)?;
    let plan = args.scene.view.plan()?;
    let load = args.scene.load_options(&style, plan.up);
    let mesh = mesh::Mesh::load_with(&args.model, &load)?;
    let camera = plan.camera(&mesh.bounds)?;
    let model = Model { mesh, camera };
    let gpu = crate::render_cmd::gpu(args.scene.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    {
        let size = [args.size.0, args.size.1];
        let mut twin = Twin::new(&gpu, size)?;
        let (gl_driver, vk_driver) = twin.drivers();
        println!("GL:     {gl_driver}");
        println!("Vulkan: {vk_driver}");
        let left: Vec<&str> = args.native.iter().map(|d| d.name()).collect();
        println!(
            "matched: every difference{}",
            if left.is_empty() {
                String::new()
            } else {
                format!(" but {}", left.join(", "))
            }
        );
        if args.differences {
            demonstrate(&mut twin, &model, &style, &args.out)?;
        } else {
            let (gl_frame, vk_frame) = pictures(&mut twin, &model, &style, &args.native)?;
            save(&args.out, "gl.png", &gl_frame)?;
            save(&args.out, "vulkan.png", &vk_frame)?;
            let (whole, heat) = figures(&gl_frame, &vk_frame)?;
            save(&args.out, "flip.png", &heat)?;
            let mut bare = style.clone();
            bare.outline.enabled = false;
            let (gl_model, vk_model) = pictures(&mut twin, &model, &bare, &args.native)?;
            let (model_pass, _) = figures(&gl_model, &vk_model)?;
            println!("{:<14} {model_pass}", "model pass");
            if style.outline.enabled {
                let gl_outline = outline_only(&gl_frame, &gl_model);
                let vk_outline = outline_only(&vk_frame, &vk_model);
                save(&args.out, "gl-outline.png", &gl_outline)?;
                save(&args.out, "vulkan-outline.png", &vk_outline)?;
                let (outline, _) = figures(&gl_outline, &vk_outline)?;
                println!("{:<14} {outline}", "outline");
            }
            println!("{:<14} {whole}", "whole frame");
            println!(
                "wrote {}/gl.png, vulkan.png, flip.png (FLIP heat map, GL as reference)",
                args.out.display()
            );
        }
    }
    drop(gpu);
    Ok(sink.take())
}
