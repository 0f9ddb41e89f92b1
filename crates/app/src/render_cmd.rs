//! `toonvk render`, `toonvk sheet`, `toonvk style` and `toonvk passes`.

use anyhow::{bail, Context, Result};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::{sample_count, Headless};
use toonvk::output::ImageFormat;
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
        device: crate::devices_cmd::choice(device),
        pipeline_cache: crate::pipeline_cache::load(),
        ..Default::default()
    })?)
}

/// Renders each model (each turntable frame) to its output; returns the validation
/// messages (empty when all is well).
pub fn run(args: &RenderArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    // Before any work: a wrong name or combination fails now, not after rendering.
    let out = crate::outputs::plan(args)?;
    // Every file named as an input, and no output over one of them (a model saved as
    // x.png rendered to -o x.png; --reference r.png -o r.png).
    crate::outputs::note_inputs(args);
    for m in &args.models {
        out.refuse_inputs(&crate::outputs::model_name(m), args.reference.is_some())?;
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
    let mut wrote_lines = Vec::new();
    let mut mismatch = None;
    {
        let (w, h) = args.size;
        let samples = sample_count(&gpu.device, style.passes.msaa)?;
        let mut headless = Headless::with_samples(&gpu.device, w, h, samples)?;
        // The SVG's hidden-line removal reads the depth buffer back, which needs one
        // sample: a multisampled picture gets a second, single-sample frame for its lines.
        let mut capture = match out.wants_svg() && samples != vk_core::vk::SampleCountFlags::TYPE_1
        {
            true => Some(Headless::with_samples(
                &gpu.device,
                w,
                h,
                vk_core::vk::SampleCountFlags::TYPE_1,
            )?),
            false => None,
        };
        let mut rd = crate::frame_capture::FrameCapture::detect();
        let mut next = Some(first);
        for source in sources {
            let mesh = match next.take() {
                Some(m) => m,
                None => mesh::Mesh::load_with(source, &options)?,
            };
            crate::outputs::note_mesh_inputs(&mesh);
            out.refuse_inputs(
                &crate::outputs::model_name(source),
                args.reference.is_some(),
            )?;
            let camera = plan.camera(&mesh.bounds)?;
            let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &style.texture)?;
            let name = crate::outputs::model_name(source);
            let mut gif = match out.format {
                ImageFormat::Gif => Some(out.gif(&out.path(&name, 0), args.fps)?),
                _ => None,
            };
            for f in 0..out.frames {
                let mut camera = camera;
                camera.yaw_deg += 360.0 * f as f32 / out.frames as f32;
                let scene = Scene {
                    mesh: &gpu_mesh,
                    camera,
                    style: &style,
                };
                let mut image = None;
                if out.wants_svg() {
                    let target = capture.as_mut().unwrap_or(&mut headless);
                    let (picture, frame) = rd
                        .frame(|| target.render_capture(&scene))
                        .with_context(|| format!("rendering {source}"))?;
                    let title = format!("{} (toonvk, style {})", mesh.name, style.name);
                    let drawing = toonvk::svg::LineDrawing::build(&frame, &style, &title);
                    if drawing.groups.iter().all(|g| g.lines.is_empty()) && f == 0 {
                        log::warn!(
                            "{source}: the SVG has no lines: style {} draws no outline or line type that shows here (--lines, --outline-method)",
                            style.name
                        );
                    }
                    let svg = drawing.to_svg();
                    let path = match out.svg_path(&name, f) {
                        Some(p) => p,
                        None => out.path(&name, f),
                    };
                    out.put(&path, svg.as_bytes())?;
                    if capture.is_none() {
                        image = Some(picture);
                    }
                }
                if out.format == ImageFormat::Svg {
                    continue;
                }
                let image = match image {
                    Some(i) => i,
                    None => rd
                        .frame(|| headless.render(&scene))
                        .with_context(|| format!("rendering {source}"))?,
                };
                if let Some(g) = &mut gif {
                    g.push(&image)?;
                } else {
                    out.write(&out.path(&name, f), &image, args.quality)?;
                    if let Some((path, reference)) = &reference {
                        let heat =
                            (!out.stdout()).then(|| out.path(&name, f).with_extension("diff.png"));
                        // Over the threshold: the picture and its heat map are still
                        // written (to look at), and the run fails after.
                        let verdict = crate::diff_cmd::check(
                            path,
                            reference,
                            &image,
                            args.reference_threshold,
                            heat.as_deref(),
                            &mut |p, heat| out.put(p, &heat.png_bytes()?),
                        );
                        if let Err(e) = verdict {
                            mismatch = Some(e);
                        }
                    }
                }
            }
            let path = out.path(&name, 0);
            if let Some(g) = gif {
                out.finish_gif(g)?;
            }
            let mut wrote = match (out.frames, out.format) {
                _ if out.stdout() => "standard output".to_owned(),
                (1, _) | (_, ImageFormat::Gif) => path.display().to_string(),
                (n, _) => format!(
                    "{} ... {} ({n} frames)",
                    path.display(),
                    out.path(&name, n - 1).display()
                ),
            };
            if let Some(svg) = out.svg_path(&name, 0) {
                wrote += &format!(" and {}", svg.display());
            }
            // The picture may be on standard output: the report goes to standard error then.
            let line = format!(
                "wrote {wrote} ({w}x{h}, {} of {}, style {}, on {})",
                mesh::files::count(mesh.triangle_count(), "triangle", "triangles"),
                mesh.name,
                style.name,
                gpu.device.info().name
            );
            wrote_lines.push(line);
        }
    }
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

/// Writes a comparison sheet.
pub fn sheet(args: &SheetArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    toonvk::output::check(&args.output, &["png"])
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
