//! `toonvk bench`: what a frame costs, pass by pass, in one run: GPU time per pass
//! (timestamps), CPU time to plan and record, wall-clock frame time and frame rate, medians
//! and 95th percentiles, host and device memory; `--floor` adds the cheapest frame of the
//! same mesh (one depth-only draw) and prints every configuration as a multiple of it;
//! `--scale` repeats the report's frame on generated models from 1k to 1M triangles.
//!
//! Length: one command, its measurement loop and the report it prints; split, the
//! configurations and the columns they fill would live apart.

use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use serde_json::{json, Value};
use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::{sample_count, Headless};
use toonvk::renderer::{Timing, PASS_NAMES};
use toonvk::style::{LineMethod, Style};
use toonvk::{Camera, Scene};
use vk_core::device::Device;
use vk_core::query::TimestampQueries;
use vk_core::validation::ValidationMessage;

use crate::cli::BenchArgs;
use crate::process::heap;

/// Median and 95th percentile of a sample.
#[derive(Clone, Copy, Debug)]
struct Stats {
    median: f64,
    p95: f64,
}

impl Stats {
    fn of(v: &[f64]) -> Self {
        let mut s = v.to_vec();
        s.sort_by(f64::total_cmp);
        let at = |q: f64| s[((q * s.len() as f64).ceil() as usize).clamp(1, s.len()) - 1];
        Self {
            median: at(0.5),
            p95: at(0.95),
        }
    }

    fn json(&self) -> Value {
        json!({ "median": self.median, "p95": self.p95 })
    }
}

/// One configuration's measurements.
struct Measured {
    name: String,
    /// The first frame's wall time: it builds the configuration's pipelines (what
    /// switching to this style costs once in the viewer).
    first_ms: f64,
    gpu: Stats,
    cpu: Stats,
    wall: Stats,
    passes: Vec<(&'static str, f64)>,
    /// Faces the outline culling kept in the last frame, of all faces.
    kept: Option<(u32, u32)>,
    /// Back faces whose outline lines show in the last frame's picture (what the culling
    /// is measured against: `Headless::outline_faces_shown`).
    shown: Option<usize>,
    /// Back faces whose lines pass the model's depth test at some pixel: the fewest a
    /// culling by the model's depth could keep (None without fragment stores).
    unoccluded: Option<usize>,
    /// Lines the outline drew for its kept faces in the last frame when it drew each
    /// edge once (`outline.each_edge_once`), else None.
    edges: Option<u32>,
}

impl Measured {
    fn fps(&self) -> f64 {
        1000.0 / self.wall.median
    }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

const MIB: f64 = 1024.0 * 1024.0;

/// Draws `scene` `frames` times after two warm-up frames (which also build the pipelines),
/// timing whole frames; then `frames` more with rendering split between passes, for the
/// time of each pass. The camera turns 1° about the model every frame, as while orbiting
/// in the viewer, so view-dependent work (line extraction) runs every frame.
fn measure(
    headless: &mut Headless,
    queries: &TimestampQueries,
    scene: &Scene<'_>,
    name: &str,
    frames: usize,
    floor: bool,
) -> Result<Measured> {
    let mut gpu = Vec::with_capacity(frames);
    let mut cpu = Vec::with_capacity(frames);
    let mut wall = Vec::with_capacity(frames);
    let mut passes = vec![Vec::with_capacity(frames); PASS_NAMES.len()];
    let mut first_ms = 0.0;
    let draw = |headless: &mut Headless, per_pass, i: usize| {
        let timing = Some(Timing { queries, per_pass });
        let mut scene = *scene;
        scene.camera.yaw_deg += i as f32;
        if floor {
            headless.draw_floor(&scene, timing)
        } else {
            headless.draw(&scene, timing)
        }
    };
    for i in 0..frames + 2 {
        let start = Instant::now();
        let recorded = draw(headless, false, i)?;
        let elapsed = start.elapsed();
        let t = queries.results_ns()?;
        if i == 0 {
            first_ms = ms(elapsed);
        }
        if i < 2 {
            continue;
        }
        gpu.push((t[PASS_NAMES.len()] - t[0]) / 1e6);
        cpu.push(ms(recorded));
        wall.push(ms(elapsed));
    }
    for i in 0..frames {
        draw(headless, true, i)?;
        let t = queries.results_ns()?;
        for (p, times) in passes.iter_mut().enumerate() {
            times.push((t[p + 1] - t[p]) / 1e6);
        }
    }
    let (kept, shown, edges) = if floor {
        (None, None, None)
    } else {
        // The last frame's view: the faces kept then, and those whose lines show in it.
        let mut last = *scene;
        last.camera.yaw_deg += frames.saturating_sub(1) as f32;
        let kept = headless.renderer().outline_kept_faces()?;
        let edges = headless.renderer().outline_drawn_edges()?;
        (kept, headless.outline_faces_shown(&last)?, edges)
    };
    let unoccluded = shown
        .as_ref()
        .and_then(|s| s.unoccluded.as_ref())
        .map(Vec::len);
    let shown = shown.map(|s| s.shown.len());
    Ok(Measured {
        kept,
        shown,
        unoccluded,
        edges,
        name: name.to_owned(),
        first_ms,
        gpu: Stats::of(&gpu),
        cpu: Stats::of(&cpu),
        wall: Stats::of(&wall),
        passes: PASS_NAMES
            .iter()
            .zip(&passes)
            .map(|(n, t)| (*n, Stats::of(t).median))
            .collect(),
    })
}

/// The configurations measured, from the base style.
fn configurations(base: &Style) -> Vec<(String, Style)> {
    let model_only = {
        let mut s = base.clone();
        s.outline.enabled = false;
        s.lines.contours = false;
        s.lines.suggestive = false;
        s
    };
    let outline = |method| {
        let mut s = model_only.clone();
        s.outline.enabled = true;
        s.outline.method = method;
        s
    };
    let with_lines = |method: LineMethod| {
        let mut s = outline(base.outline.method);
        s.lines.contours = true;
        s.lines.suggestive = true;
        s.lines.method = method;
        s
    };
    use toonvk::style::OutlineMethod::{Edges, Hull, Lines};
    vec![
        ("model pass only".into(), model_only.clone()),
        ("model + outline (back-face lines)".into(), outline(Lines)),
        ("model + outline (back-face lines, all faces)".into(), {
            let mut s = outline(Lines);
            s.outline.cull = false;
            s
        }),
        ("model + outline (inverted hull)".into(), outline(Hull)),
        ("model + outline (silhouette edges)".into(), outline(Edges)),
        (
            "model + outline + band lines".into(),
            with_lines(LineMethod::Band),
        ),
        (
            "model + outline + segment lines".into(),
            with_lines(LineMethod::Segments),
        ),
        (
            "model + outline + report lines".into(),
            with_lines(LineMethod::Report),
        ),
    ]
}

fn print_row(m: &Measured, base: f64, floor: Option<f64>) {
    let passes: Vec<String> = m
        .passes
        .iter()
        .filter(|(_, t)| *t >= 0.005)
        .map(|(n, t)| format!("{n} {t:.2}"))
        .collect();
    let vs_floor = floor
        .map(|f| format!("  x{:.2} of the floor", m.gpu.median / f))
        .unwrap_or_default();
    println!(
        "  {:<38} GPU {:8.2} ms (p95 {:8.2})  CPU {:6.3} ms (p95 {:6.3})  {:7.1} fps  x{:.2} of the model pass{vs_floor}",
        m.name,
        m.gpu.median,
        m.gpu.p95,
        m.cpu.median,
        m.cpu.p95,
        m.fps(),
        m.gpu.median / base
    );
    let unoccluded = match (m.unoccluded, m.shown) {
        (Some(u), Some(s)) => format!(
            "; in front of the model for {u} (the fewest a depth test can keep: {s} show of them, {:.0} %)",
            100.0 * s as f64 / u.max(1) as f64
        ),
        _ => String::new(),
    };
    let kept = match (m.kept, m.shown) {
        (Some((k, n)), Some(s)) => format!(
            "; outline culling kept {k} of {n} faces, whose lines show for {s} ({:.0} % of those kept){unoccluded}",
            100.0 * s as f64 / k.max(1) as f64
        ),
        (Some((k, n)), None) => format!("; outline culling kept {k} of {n} faces"),
        (None, Some(s)) => {
            format!("; the outline's lines show for {s} faces (no culling){unoccluded}")
        }
        (None, None) => String::new(),
    };
    let kept = match (m.edges, m.kept) {
        (Some(e), Some((k, _))) => format!(
            "{kept}, drawn as {e} lines (each edge once: {:.0} % of their {} edges)",
            100.0 * e as f64 / (3 * k).max(1) as f64,
            3 * k
        ),
        _ => kept,
    };
    println!(
        "  {:<38} per pass (split rendering, ms): {}; first frame {:.1} ms{kept}",
        "",
        passes.join(", "),
        m.first_ms
    );
}

fn measured_json(m: &Measured, base: f64, floor: Option<f64>) -> Value {
    json!({
        "config": m.name,
        "gpu_ms": m.gpu.json(),
        "cpu_ms": m.cpu.json(),
        "wall_ms": m.wall.json(),
        "fps": m.fps(),
        "first_frame_ms": m.first_ms,
        "passes_split_ms": m.passes.iter().map(|(n, t)| (n.to_string(), json!(t))).collect::<serde_json::Map<_, _>>(),
        "ratio_to_model_pass": m.gpu.median / base,
        "ratio_to_floor": floor.map(|f| m.gpu.median / f),
        "outline_faces_kept": m.kept.map(|(k, n)| json!({ "kept": k, "faces": n })),
        "outline_faces_shown": m.shown,
        "outline_cull_efficiency": m.kept.zip(m.shown).map(|((k, _), s)| s as f64 / k.max(1) as f64),
        "outline_faces_unoccluded": m.unoccluded,
        "outline_cull_efficiency_bound": m.unoccluded.zip(m.shown).map(|(u, s)| s as f64 / u.max(1) as f64),
        "outline_lines_drawn": m.edges,
    })
}

/// GPU memory now, and the allocations of at least 1 MiB by name.
fn device_memory(device: &Device) -> (u64, u64, Vec<(String, u64)>) {
    let (allocated, reserved) = device.memory_in_use();
    let mut big = device.big_allocations(1 << 20);
    big.sort_by_key(|(_, size)| std::cmp::Reverse(*size));
    (allocated, reserved, big)
}

/// Loads `model` and uploads it, timing both and the heap they used.
fn load(
    device: &std::sync::Arc<Device>,
    model: &str,
    style: &Style,
) -> Result<(mesh::Mesh, GpuMesh, Value)> {
    heap::reset_peak();
    let before = heap::current();
    let t = Instant::now();
    let options = mesh::LoadOptions {
        crease_degrees: style.shading.crease_angle,
        ..Default::default()
    };
    let mesh = mesh::Mesh::load_with(model, &options)?;
    let load_ms = ms(t.elapsed());
    let load_peak = heap::peak().saturating_sub(before);
    heap::reset_peak();
    let before = heap::current();
    let t = Instant::now();
    let gpu_mesh = GpuMesh::upload(device, &mesh, &style.texture)?;
    let upload_ms = ms(t.elapsed());
    let upload_peak = heap::peak().saturating_sub(before);
    Ok((
        mesh,
        gpu_mesh,
        json!({
            "load_ms": load_ms,
            "load_heap_peak_bytes": load_peak,
            "upload_ms": upload_ms,
            "upload_heap_peak_bytes": upload_peak,
        }),
    ))
}

/// Runs the benchmark; returns the validation messages.
pub fn run(args: &BenchArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    let base_style = toonvk::load_style(&args.style).map_err(anyhow::Error::msg)?;
    if let Some(path) = &args.json {
        // Fail before measuring, not after.
        toonvk::safe_write::check(path, &["json"])
            .map_err(|e| crate::usage::Usage(format!("--json: {e}")))?;
    }
    let gpu = crate::render_cmd::gpu(args.device.as_deref(), validate)?;
    let sink = gpu.device.instance().sink().clone();
    {
        let device = &gpu.device;
        let samples = sample_count(device, args.msaa.unwrap_or(base_style.passes.msaa))?;
        let frames = args.frames.max(1) as usize;
        let (w, h) = args.size;
        let (mesh, gpu_mesh, load) = load(device, &args.model, &base_style)?;
        println!(
            "toonvk bench: {} ({}) at {w}x{h}, {} sample(s), on {} ({}); {frames} frames per configuration after 2 warm-up frames",
            mesh.name,
            mesh::files::count(mesh.triangle_count(), "triangle", "triangles"),
            samples.as_raw(),
            device.info().name,
            device.info().driver,
        );
        println!(
            "  load {:.1} ms (heap peak {:.1} MiB), upload with curvature {:.1} ms (heap peak {:.1} MiB)",
            load["load_ms"].as_f64().unwrap_or(0.0),
            load["load_heap_peak_bytes"].as_f64().unwrap_or(0.0) / MIB,
            load["upload_ms"].as_f64().unwrap_or(0.0),
            load["upload_heap_peak_bytes"].as_f64().unwrap_or(0.0) / MIB,
        );
        let mut headless = Headless::with_samples(device, w, h, samples)?;
        // Lines extracted as the window does (one atomic pass), unless asked for the
        // ordered extraction pictures written to files use.
        headless
            .renderer_mut()
            .set_ordered_lines(args.ordered_lines);
        let queries = TimestampQueries::new(device, PASS_NAMES.len() as u32 + 1)?;
        let camera = Camera::default();
        let floor = if args.floor {
            Some(measure(
                &mut headless,
                &queries,
                &Scene {
                    mesh: &gpu_mesh,
                    camera,
                    style: &base_style,
                },
                "floor (depth only, one pass)",
                frames,
                true,
            )?)
        } else {
            None
        };
        let mut results = Vec::new();
        for (name, style) in configurations(&base_style) {
            let scene = Scene {
                mesh: &gpu_mesh,
                camera,
                style: &style,
            };
            results.push(measure(
                &mut headless,
                &queries,
                &scene,
                &name,
                frames,
                false,
            )?);
        }
        let base = results[0].gpu.median;
        let floor_ms = floor.as_ref().map(|f| f.gpu.median);
        for m in floor.iter().chain(&results) {
            print_row(m, base, floor_ms);
        }
        let (allocated, reserved, big) = device_memory(device);
        let peak_heap = heap::peak();
        let resident = heap::peak_resident();
        println!(
            "  memory: GPU {:.1} MiB allocated in {:.1} MiB of blocks; host heap peak {:.1} MiB; peak resident {}",
            allocated as f64 / MIB,
            reserved as f64 / MIB,
            peak_heap as f64 / MIB,
            resident
                .map(|r| format!("{:.1} MiB", r as f64 / MIB))
                .unwrap_or_else(|| "unknown".into())
        );
        if !big.is_empty() {
            let list: Vec<String> = big
                .iter()
                .map(|(n, s)| format!("{n} {:.1} MiB", *s as f64 / MIB))
                .collect();
            println!("  GPU allocations of 1 MiB or more: {}", list.join(", "));
        }
        let scale = if args.scale {
            scale(device, &base_style, args, samples, frames)?
        } else {
            Vec::new()
        };
        if let Some(path) = &args.json {
            let out = json!({
                "model": mesh.name,
                "triangles": mesh.triangle_count(),
                "size": [w, h],
                "samples": samples.as_raw(),
                "device": device.info().name,
                "driver": device.info().driver,
                "frames": frames,
                "load": load,
                "floor": floor.as_ref().map(|f| measured_json(f, base, floor_ms)),
                "results": results.iter().map(|m| measured_json(m, base, floor_ms)).collect::<Vec<_>>(),
                "memory": {
                    "gpu_allocated_bytes": allocated,
                    "gpu_reserved_bytes": reserved,
                    "gpu_big_allocations": big.iter().map(|(n, s)| json!({"name": n, "bytes": s})).collect::<Vec<_>>(),
                    "host_heap_peak_bytes": peak_heap,
                    "peak_resident_bytes": resident,
                },
                "scale": scale,
            });
            toonvk::safe_write::write_atomic(
                path,
                (serde_json::to_string_pretty(&out)? + "\n").as_bytes(),
            )
            .with_context(|| format!("writing {}", path.display()))?;
            println!("  wrote {}", path.display());
        }
    }
    drop(gpu);
    Ok(sink.take())
}

/// The report's frame and the floor on generated models of 1k to 1M triangles.
fn scale(
    device: &std::sync::Arc<Device>,
    style: &Style,
    args: &BenchArgs,
    samples: vk_core::vk::SampleCountFlags,
    frames: usize,
) -> Result<Vec<Value>> {
    let (w, h) = args.size;
    println!("  scale (builtin:blob, the style's frame against the floor):");
    let mut out = Vec::new();
    for n in [1_000u32, 10_000, 100_000, 1_000_000] {
        let model = format!("builtin:blob:{n}");
        let (mesh, gpu_mesh, load) = load(device, &model, style)?;
        let mut headless = Headless::with_samples(device, w, h, samples)?;
        headless
            .renderer_mut()
            .set_ordered_lines(args.ordered_lines);
        let queries = TimestampQueries::new(device, PASS_NAMES.len() as u32 + 1)?;
        let scene = Scene {
            mesh: &gpu_mesh,
            camera: Camera::default(),
            style,
        };
        let floor = measure(&mut headless, &queries, &scene, "floor", frames, true)?;
        let frame = measure(&mut headless, &queries, &scene, "frame", frames, false)?;
        println!(
            "    {:>8} triangles: load {:7.1} ms, upload {:7.1} ms; floor {:8.2} ms, frame {:8.2} ms (x{:.2}), {:7.1} fps",
            mesh.triangle_count(),
            load["load_ms"].as_f64().unwrap_or(0.0),
            load["upload_ms"].as_f64().unwrap_or(0.0),
            floor.gpu.median,
            frame.gpu.median,
            frame.gpu.median / floor.gpu.median,
            frame.fps()
        );
        out.push(json!({
            "model": model,
            "triangles": mesh.triangle_count(),
            "load": load,
            "floor_gpu_ms": floor.gpu.json(),
            "frame_gpu_ms": frame.gpu.json(),
            "frame_cpu_ms": frame.cpu.json(),
            "fps": frame.fps(),
            "ratio_to_floor": frame.gpu.median / floor.gpu.median,
        }));
    }
    Ok(out)
}
