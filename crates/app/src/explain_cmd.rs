//! `toonvk explain` and `toonvk passes`: a frame of a style drawn once with its commands
//! traced, then explained pass by pass (`toonvk::explain`) or printed pipeline by pipeline.

use anyhow::Result;
use toonvk::explain::{depth_as_grey, explain, Explanation, Facts, PassPictures};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::{sample_count, Headless};
use toonvk::style::apply_set;
use toonvk::{load_style, Camera, RgbaImage, Scene, Style};
use vk_core::record::Traced;
use vk_core::validation::ValidationMessage;

use crate::cli::{DeviceArgs, ExplainArgs, ExplainFormat};
use crate::usage::usage;

/// Draws one frame of each style in `styles` and gives the traces, with the headless
/// target whose renderer built the pipelines (for their descriptions).
fn traced_frames(
    gpu: &toonvk::Gpu,
    styles: &[&Style],
    model: &str,
) -> Result<(Headless, Vec<Vec<Traced>>)> {
    let mesh = mesh::Mesh::load(model)?;
    let samples = sample_count(&gpu.device, styles[0].passes.msaa)?;
    let mut headless = Headless::with_samples(&gpu.device, 640, 480, samples)?;
    let mut traces = Vec::new();
    for style in styles {
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &style.texture)?;
        let scene = Scene {
            mesh: &gpu_mesh,
            camera: Camera::default(),
            style,
        };
        traces.push(headless.trace(&scene)?);
    }
    Ok((headless, traces))
}

/// The explanation of one frame of `style`.
pub fn explanation(gpu: &toonvk::Gpu, style: &Style, model: &str) -> Result<Explanation> {
    let (headless, traces) = traced_frames(gpu, &[style], model)?;
    let r = headless.renderer();
    let facts = Facts {
        device: &gpu.device,
        target: r.target(),
        extent: headless.extent(),
        trace: &traces[0],
        graphics: r.pipeline_descs(),
        compute: r.compute_descs(),
        style,
        set_layouts: r.set_layouts(),
        pipeline_times: r.pipeline_times(),
    };
    Ok(explain(&facts))
}

/// The attachments after each pass that draws, for the frame page: the frame drawn again
/// with the passes after it turned off (the passes run in order, so that is the state the
/// pass left), colour and depth read back from a one-sample target.
fn pictures(
    gpu: &toonvk::Gpu,
    style: &Style,
    model: &str,
    shown: &Explanation,
) -> Result<Vec<PassPictures>> {
    use toonvk::style::{LineKind, LineMethod};
    let mesh = mesh::Mesh::load(model)?;
    let mut headless =
        Headless::with_samples(&gpu.device, 640, 480, vk_core::vk::SampleCountFlags::TYPE_1)?;
    let extracted = style.lines.method != LineMethod::Band;
    let mut model_only = style.clone();
    model_only.outline.enabled = false;
    if extracted {
        for k in LineKind::ALL {
            model_only.lines.set(k, false);
        }
    }
    let mut with_outline = model_only.clone();
    with_outline.outline = style.outline.clone();
    let mut out = Vec::new();
    for (pass, s) in [
        ("model", &model_only),
        ("outline", &with_outline),
        ("lines", style),
    ] {
        if !shown.names().contains(&pass) {
            continue;
        }
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &s.texture)?;
        let scene = Scene {
            mesh: &gpu_mesh,
            camera: Camera::default(),
            style: s,
        };
        let (color, frame) = headless.render_capture(&scene)?;
        let depth = RgbaImage {
            width: color.width,
            height: color.height,
            pixels: depth_as_grey(&frame.depth),
        };
        out.push(PassPictures {
            pass: pass.into(),
            color_png: color.png_bytes()?,
            depth_png: depth.png_bytes()?,
        });
    }
    Ok(out)
}

/// `toonvk explain`.
pub fn run(args: &ExplainArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    let mut style = load_style(&args.style).map_err(anyhow::Error::msg)?;
    for s in &args.set {
        style = apply_set(&style, s).map_err(crate::usage::Usage)?;
    }
    let gpu = crate::render_cmd::gpu(args.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    {
        let all = explanation(&gpu, &style, &args.model)?;
        let names = all.names().join(", ");
        let shown = match &args.pass {
            Some(p) => match all.only(p) {
                Some(e) => e,
                None => {
                    return usage(format!(
                        "explain {p}: no such pass in this frame of '{}'; its passes: {names}",
                        style.name
                    ))
                }
            },
            None => all,
        };
        let text = match args.format {
            ExplainFormat::Text => shown.text(),
            ExplainFormat::Markdown => shown.markdown(),
            ExplainFormat::Json => serde_json::to_string_pretty(&shown)? + "\n",
            ExplainFormat::Svg => shown.svg(),
            ExplainFormat::Html => shown.html(&pictures(&gpu, &style, &args.model, &shown)?),
        };
        match &args.output {
            Some(path) => toonvk::safe_write::write_atomic(path, text.as_bytes())
                .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?,
            None => print!("{text}"),
        }
    }
    drop(gpu);
    Ok(sink.take())
}

/// `toonvk passes`: every pipeline of the report's frame and of a frame with extracted and
/// hidden lines, each state value (NONE included), the dynamic state as recorded after its
/// `vkCmdBindPipeline`, and the compute pipelines.
pub fn passes(args: &DeviceArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    let gpu = crate::render_cmd::gpu(args.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    {
        let report = toonvk::style::builtin("report").expect("built-in");
        let mut lines = report.clone();
        lines.lines.contours = true;
        lines.lines.suggestive = true;
        lines.lines.method = toonvk::style::LineMethod::Segments;
        lines.lines.hidden = true;
        let (headless, traces) = traced_frames(&gpu, &[&report, &lines], mesh::DEFAULT_MODEL)?;
        println!("device: {}", gpu.device.info().name);
        for desc in headless.renderer().pipeline_descs() {
            println!("{desc}");
            for line in recorded_after(&traces, &format!("GRAPHICS '{}'", desc.name)) {
                println!("  recorded                   = {line}");
            }
        }
        for c in headless.renderer().compute_descs() {
            println!("compute pipeline '{}'", c.name());
            for k in c.specialization() {
                println!(
                    "  specialization[{:>2}]        = {} = {}",
                    k.id, k.name, k.value
                );
            }
            for line in recorded_after(&traces, &format!("COMPUTE '{}'", c.name())) {
                println!("  recorded                   = {line}");
            }
        }
    }
    drop(gpu);
    Ok(sink.take())
}

/// The dynamic state and dispatches recorded after binding `bound`, up to the next bind, in
/// the first frame that bound it.
fn recorded_after(traces: &[Vec<Traced>], bound: &str) -> Vec<String> {
    for t in traces {
        let Some(i) = t
            .iter()
            .position(|c| c.call == "vkCmdBindPipeline" && c.args == bound)
        else {
            continue;
        };
        return t[i + 1..]
            .iter()
            .take_while(|c| c.call != "vkCmdBindPipeline" && c.call != "section")
            .filter(|c| c.call.starts_with("vkCmdSet") || c.call == "vkCmdDispatch")
            .map(|c| format!("{}({})", c.call, c.args))
            .collect();
    }
    Vec::new()
}
