//! `toonvk render` and `toonvk passes`.

use anyhow::{bail, Context, Result};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::Headless;
use toonvk::{Camera, Gpu, GpuOptions, Light, Scene, Style};
use vk_core::device::DeviceChoice;
use vk_core::validation::ValidationMessage;

use crate::cli::{DeviceArgs, RenderArgs};

/// Renders the model to a PNG; returns the validation messages (empty when all is well).
pub fn run(args: &RenderArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    let mut camera = match &args.camera {
        Some(spec) => Camera::parse(spec).map_err(anyhow::Error::msg)?,
        None => Camera::default(),
    };
    if !(1.0..=179.0).contains(&args.fov) {
        bail!("--fov {}: allowed 1 to 179 degrees", args.fov);
    }
    camera.fov_y_deg = args.fov;
    let light = Light::parse(&args.light).map_err(anyhow::Error::msg)?;
    let mut style = Style::report();
    style.bands = args.bands;
    style.outline.width_px = args.outline_width;
    style.outline.enabled = !args.no_outline;
    style.background = args.background;
    style
        .validate()
        .map_err(|e| anyhow::anyhow!("invalid option: {e}"))?;

    // Load the model before touching Vulkan: bad input fails fast and clearly.
    let mesh = mesh::Mesh::load(&args.model)?;
    let gpu = Gpu::new(&GpuOptions {
        validation: validate,
        device: DeviceChoice::from_name_or_env(args.device.as_deref()),
        ..Default::default()
    })?;
    let sink = gpu.device.instance().sink().clone();
    {
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh)?;
        let scene = Scene {
            mesh: &gpu_mesh,
            camera,
            light,
            style,
        };
        let (w, h) = args.size;
        let image = Headless::new(&gpu.device, w, h)?.render(&scene)?;
        image
            .save_png(&args.output)
            .with_context(|| format!("rendering {}", args.model))?;
        println!(
            "wrote {} ({w}x{h}, {} triangles of {}, on {})",
            args.output.display(),
            mesh.triangle_count(),
            mesh.name,
            gpu.device.info().name
        );
    }
    // Every Vulkan object is gone after this: destruction-time messages are caught too.
    drop(gpu);
    Ok(sink.take())
}

/// Prints every pass's pipeline state.
pub fn print_passes(args: &DeviceArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    let gpu = Gpu::new(&GpuOptions {
        validation: validate,
        device: DeviceChoice::from_name_or_env(args.device.as_deref()),
        ..Default::default()
    })?;
    let sink = gpu.device.instance().sink().clone();
    {
        let headless = Headless::new(&gpu.device, 64, 64)?;
        println!("device: {}", gpu.device.info().name);
        for desc in headless.renderer().pipeline_descs() {
            println!("{desc}");
        }
    }
    drop(gpu);
    Ok(sink.take())
}
