//! `toonvk render`, `toonvk sheet`, `toonvk style` and `toonvk passes`.

use anyhow::{bail, Context, Result};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::{sample_count, Headless};
use toonvk::safe_write::ImageFormat;
use toonvk::sheet;
use toonvk::style::apply_set;
use toonvk::{load_style, Gpu, GpuOptions, RgbaImage, Scene};
use vk_core::validation::ValidationMessage;

use crate::cli::{RenderArgs, SheetArgs, StyleArgs};
use crate::scene_args::build_style;

/// The instance and device, with the pipeline cache of earlier runs.
pub fn gpu(device: Option<&str>, validate: bool) -> Result<Gpu> {
    Ok(Gpu::new(&GpuOptions {
        validation: validate,
        device: crate::cli::device_choice(device),
        pipeline_cache: crate::pipeline_cache::load(),
        ..Default::default()
    })?)
}

/// Renders each model (each turntable frame) to its output; returns the validation
/// messages (empty when all is well).
pub fn run(args: &RenderArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    // Before any work: a wrong name or combination fails now, not after rendering.
    let out = crate::output_plan::plan(args)?;
    // Every file named as an input, and no output over one of them (a model saved as
    // x.png rendered to -o x.png; --reference r.png -o r.png).
    crate::output_plan::note_inputs(args);
    for m in &args.models {
        out.refuse_inputs(&crate::output_plan::model_name(m), args.reference.is_some())?;
    }
    if args.reference.is_some() && ((args.models.len() > 1 && !args.one_scene) || out.frames > 1) {
        return crate::usage::usage("--reference compares one picture: one model, no --turntable");
    }
    // The reference is read now: a missing or broken one fails before any picture is made.
    let reference = match &args.reference {
        Some(r) => Some((r.as_path(), RgbaImage::load_png(r)?)),
        None => None,
    };
    let mut style = build_style(&args.scene)?;
    style.transparent |= args.transparent;
    let plan = args.scene.view.plan()?;
    let options = args.scene.load_options(&style, plan.up);
    // The first model is read before touching Vulkan: bad input fails fast and clearly.
    let mut first = mesh::Mesh::load_with(&args.models[0], &options)?;
    // --scene: every part read now, and put together as one model.
    let sources = if args.one_scene {
        let mut parts = vec![first];
        for m in &args.models[1..] {
            parts.push(mesh::Mesh::load_with(m, &options)?);
        }
        first = mesh::Mesh::merge(parts, options.limits.triangles)?;
        &args.models[..1]
    } else {
        &args.models[..]
    };
    let gpu = gpu(args.scene.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    let (wrote_lines, mismatch) = {
        let mut renders = Renders::new(&gpu, args, &out, &style, reference)?;
        let mut next = Some(first);
        for source in sources {
            let mesh = match next.take() {
                Some(m) => m,
                None => mesh::Mesh::load_with(source, &options)?,
            };
            let camera = plan.camera(&mesh.bounds)?;
            renders.model(source, &mesh, camera)?;
        }
        (renders.wrote, renders.mismatch)
    };
    // Every picture made: only now do the files go in place (a failure above leaves none).
    out.commit()?;
    for line in wrote_lines {
        if out.stdout() {
            eprintln!("{line}");
        } else {
            println!("{line}");
        }
    }
    if let Some(e) = mismatch {
        return Err(e);
    }
    crate::pipeline_cache::save(&gpu.device);
    // Every Vulkan object is gone after this: destruction-time messages are caught too.
    drop(gpu);
    Ok(sink.take())
}

/// The pictures of one `render` run: the targets, the outputs, and what was written.
struct Renders<'a> {
    gpu: &'a Gpu,
    args: &'a RenderArgs,
    out: &'a crate::output_plan::OutputPlan,
    style: &'a toonvk::Style,
    /// `--reference`: its path and picture.
    reference: Option<(&'a std::path::Path, RgbaImage)>,
    headless: Headless,
    /// The SVG's hidden-line removal reads the depth buffer back, which needs one sample:
    /// a multisampled picture gets a second, single-sample frame for its lines.
    capture: Option<Headless>,
    rd: crate::frame_capture::FrameCapture,
    /// A "wrote …" line per model.
    wrote: Vec<String>,
    /// The first picture over `--reference-threshold` (the run fails after writing all).
    mismatch: Option<anyhow::Error>,
}

impl<'a> Renders<'a> {
    fn new(
        gpu: &'a Gpu,
        args: &'a RenderArgs,
        out: &'a crate::output_plan::OutputPlan,
        style: &'a toonvk::Style,
        reference: Option<(&'a std::path::Path, RgbaImage)>,
    ) -> Result<Self> {
        let (w, h) = args.size;
        let samples = sample_count(&gpu.device, style.passes.msaa)?;
        let one = vk_core::vk::SampleCountFlags::TYPE_1;
        Ok(Self {
            gpu,
            args,
            out,
            style,
            reference,
            headless: Headless::with_samples(&gpu.device, w, h, samples)?,
            capture: match out.wants_svg() && samples != one {
                true => Some(Headless::with_samples(&gpu.device, w, h, one)?),
                false => None,
            },
            rd: crate::frame_capture::FrameCapture::detect(),
            wrote: Vec::new(),
            mismatch: None,
        })
    }

    /// Every frame of the model read from `source`, written.
    fn model(&mut self, source: &str, mesh: &mesh::Mesh, camera: toonvk::Camera) -> Result<()> {
        let out = self.out;
        crate::output_plan::note_mesh_inputs(mesh);
        out.refuse_inputs(
            &crate::output_plan::model_name(source),
            self.reference.is_some(),
        )?;
        let gpu_mesh = GpuMesh::upload(&self.gpu.device, mesh, &self.style.texture)?;
        let name = crate::output_plan::model_name(source);
        let mut gif = match out.format {
            ImageFormat::Gif => Some(out.gif(&out.path(&name, 0), self.args.fps)?),
            _ => None,
        };
        for f in 0..out.frames {
            let mut camera = camera;
            camera.yaw_deg += 360.0 * f as f32 / out.frames as f32;
            let scene = Scene {
                mesh: &gpu_mesh,
                camera,
                style: self.style,
            };
            let mut image = None;
            if out.wants_svg() {
                image = self.svg(source, mesh, &name, f, &scene)?;
            }
            if out.format == ImageFormat::Svg {
                continue;
            }
            let image = match image {
                Some(i) => i,
                None => {
                    let headless = &mut self.headless;
                    self.rd
                        .frame(|| headless.render(&scene))
                        .with_context(|| format!("rendering {source}"))?
                }
            };
            if let Some(g) = &mut gif {
                g.push(&image)?;
            } else {
                out.write(&out.path(&name, f), &image, self.args.quality)?;
                self.compare(&name, f, &image);
            }
        }
        if let Some(g) = gif {
            out.finish_gif(g)?;
        }
        self.wrote.push(self.wrote_line(&name, mesh));
        Ok(())
    }

    /// Frame `f`'s SVG, written; returns the picture drawn with it when it is the one the
    /// raster output wants (one sample).
    fn svg(
        &mut self,
        source: &str,
        mesh: &mesh::Mesh,
        name: &str,
        f: u32,
        scene: &Scene<'_>,
    ) -> Result<Option<RgbaImage>> {
        let (out, style) = (self.out, self.style);
        let target = self.capture.as_mut().unwrap_or(&mut self.headless);
        let (picture, frame) = self
            .rd
            .frame(|| target.render_capture(scene))
            .with_context(|| format!("rendering {source}"))?;
        let title = format!("{} (toonvk, style {})", mesh.name, style.name);
        let drawing = toonvk::svg::LineDrawing::build(&frame, style, &title);
        if drawing.groups.iter().all(|g| g.lines.is_empty()) && f == 0 {
            log::warn!(
                "{source}: the SVG has no lines: style {} draws no outline or line type that shows here (--lines, --outline-method)",
                style.name
            );
        }
        let path = match out.svg_path(name, f) {
            Some(p) => p,
            None => out.path(name, f),
        };
        out.put(&path, drawing.to_svg().as_bytes())?;
        Ok(self.capture.is_none().then_some(picture))
    }

    /// `--reference`: frame `f` compared; over the threshold, the picture and its heat map
    /// are still written (to look at), and the run fails after.
    fn compare(&mut self, name: &str, f: u32, image: &RgbaImage) {
        let out = self.out;
        let Some((path, reference)) = &self.reference else {
            return;
        };
        let heat = (!out.stdout()).then(|| out.path(name, f).with_extension("diff.png"));
        let verdict = crate::diff_cmd::check(
            path,
            reference,
            image,
            self.args.reference_threshold,
            heat.as_deref(),
            &mut |p, heat| out.put(p, &heat.png_bytes()?),
        );
        if let Err(e) = verdict {
            self.mismatch = Some(e);
        }
    }

    /// "wrote x.png (800x600, 1,234 triangles of cat, style report, on llvmpipe)".
    fn wrote_line(&self, name: &str, mesh: &mesh::Mesh) -> String {
        let out = self.out;
        let path = out.path(name, 0);
        let mut wrote = match (out.frames, out.format) {
            _ if out.stdout() => "standard output".to_owned(),
            (1, _) | (_, ImageFormat::Gif) => path.display().to_string(),
            (n, _) => format!(
                "{} ... {} ({n} frames)",
                path.display(),
                out.path(name, n - 1).display()
            ),
        };
        if let Some(svg) = out.svg_path(name, 0) {
            wrote += &format!(" and {}", svg.display());
        }
        let (w, h) = self.args.size;
        format!(
            "wrote {wrote} ({w}x{h}, {} of {}, style {}, on {})",
            mesh::files::count(mesh.triangle_count(), "triangle", "triangles"),
            mesh.name,
            self.style.name,
            self.gpu.device.info().name
        )
    }
}

/// Writes a comparison sheet.
pub fn sheet(args: &SheetArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    toonvk::safe_write::check(&args.output, &["png"])
        .map_err(|e| crate::usage::Usage(e.to_string()))?;
    let base = build_style(&args.scene)?;
    let plan = args.scene.view.plan()?;
    let mesh = mesh::Mesh::load_with(&args.model, &args.scene.load_options(&base, plan.up))?;
    let camera = plan.camera(&mesh.bounds)?;
    let kind = args.kind;
    if kind == sheet::SheetKind::Textures
        && base.texture.file.is_none()
        && mesh.materials.iter().all(|m| m.diffuse_texture.is_none())
    {
        bail!(
            "{}: has no texture; give one with --texture FILE",
            mesh.name
        );
    }
    let gpu = gpu(args.scene.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    {
        let (w, h) = args.tile;
        let samples = sample_count(&gpu.device, base.passes.msaa)?;
        let mut headless = Headless::with_samples(&gpu.device, w, h, samples)?;
        let tiles = sheet::render(&mut headless, &mesh, kind, &base, camera)?;
        let out = sheet::compose(&tiles);
        out.save_png(&args.output)?;
        println!(
            "wrote {} ({} tiles of {})",
            args.output.display(),
            tiles.len(),
            mesh.name
        );
    }
    crate::pipeline_cache::save(&gpu.device);
    drop(gpu);
    Ok(sink.take())
}

/// Prints a style as TOML.
pub fn print_style(args: &StyleArgs) -> Result<Vec<ValidationMessage>> {
    let mut style = load_style(&args.style).map_err(anyhow::Error::msg)?;
    for s in &args.set {
        style = apply_set(&style, s).map_err(anyhow::Error::msg)?;
    }
    print!("{}", toml::to_string_pretty(&style)?);
    Ok(Vec::new())
}
