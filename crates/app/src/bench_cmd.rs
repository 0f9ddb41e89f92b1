//! `toonvk bench`: GPU frame times (timestamp queries) of the model pass alone, the
//! report's outline, and each line method, on one model, in one run.

use anyhow::Result;
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::Headless;
use toonvk::style::{builtin, LineMethod, Style};
use toonvk::{Camera, Gpu, GpuOptions, Scene};
use vk_core::device::DeviceChoice;
use vk_core::validation::ValidationMessage;

use crate::cli::BenchArgs;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Runs the benchmark; returns the validation messages.
pub fn run(args: &BenchArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    let mesh = mesh::Mesh::load(&args.model)?;
    let gpu = Gpu::new(&GpuOptions {
        validation: validate,
        device: DeviceChoice::from_name_or_env(args.device.as_deref()),
        ..Default::default()
    })?;
    let sink = gpu.device.instance().sink().clone();
    {
        let report = builtin("report").expect("built-in");
        let model_only = Style {
            outline: toonvk::style::Outline {
                enabled: false,
                ..report.outline.clone()
            },
            ..report.clone()
        };
        let with_lines = |method: LineMethod| {
            let mut s = report.clone();
            s.lines.contours = true;
            s.lines.suggestive = true;
            s.lines.method = method;
            s
        };
        let configs: Vec<(&str, Style)> = vec![
            ("model pass only", model_only),
            ("model + outline (report)", report.clone()),
            ("model + outline + band lines", with_lines(LineMethod::Band)),
            (
                "model + outline + segment lines",
                with_lines(LineMethod::Segments),
            ),
            (
                "model + outline + report lines",
                with_lines(LineMethod::Report),
            ),
        ];
        let texture = report.texture.clone();
        let gpu_mesh = GpuMesh::upload(&gpu.device, &mesh, &texture)?;
        let (w, h) = args.size;
        let mut headless = Headless::new(&gpu.device, w, h)?;
        println!(
            "toonvk bench: {} ({} triangles) at {w}x{h} on {}, {} frames each (GPU time, timestamps)",
            mesh.name,
            mesh.triangle_count(),
            gpu.device.info().name,
            args.frames
        );
        let (allocated, reserved) = gpu.device.memory_in_use();
        println!(
            "  GPU memory: {:.1} MiB allocated in {:.1} MiB of blocks (mesh, curvature, line buffers, targets)",
            allocated as f64 / 1048576.0,
            reserved as f64 / 1048576.0
        );
        let mut results = Vec::new();
        let mut base = None;
        for (name, style) in &configs {
            let scene = Scene {
                mesh: &gpu_mesh,
                camera: Camera::default(),
                style,
            };
            headless.time_frames(&scene, 2)?;
            let mut times = headless.time_frames(&scene, args.frames.max(1))?;
            let m = median(&mut times);
            let b = *base.get_or_insert(m);
            println!(
                "  {name:<34} median {m:9.2} ms   x{:.2} of the model pass",
                m / b
            );
            results.push(format!(
                "{{\"config\":\"{name}\",\"median_ms\":{m:.4},\"ratio\":{:.4}}}",
                m / b
            ));
        }
        if let Some(path) = &args.json {
            std::fs::write(
                path,
                format!(
                    "{{\"model\":\"{}\",\"triangles\":{},\"size\":[{w},{h}],\"device\":\"{}\",\"gpu_allocated_bytes\":{allocated},\"results\":[{}]}}\n",
                    mesh.name.replace('\\', "/").replace('"', "'"),
                    mesh.triangle_count(),
                    gpu.device.info().name,
                    results.join(",")
                ),
            )?;
        }
    }
    drop(gpu);
    Ok(sink.take())
}
