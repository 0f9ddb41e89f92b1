//! Shared test harness: a lavapipe device with validation on, rendering helpers, and
//! reference-image comparison with NVIDIA FLIP.
//!
//! - Every test that touches Vulkan goes through [`with_gpu`], which creates the instance
//!   with the validation layer, picks lavapipe by driver id, and fails the test if the
//!   layer reported anything by the time every Vulkan object is destroyed.
//! - [`compare_with_reference`] compares against `tests/reference/NAME.png`. On failure it
//!   writes `NAME-actual.png` and `NAME-difference.png` beside it. A missing reference fails
//!   the test; `TOONVK_BLESS=1` (re)writes references on purpose.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

use toonvk::gpu_mesh::GpuMesh;
use toonvk::headless::Headless;
use toonvk::{Camera, Gpu, GpuOptions, Light, RgbaImage, Scene, Style};
use vk_core::device::DeviceChoice;
use vk_core::vk;

/// Runs `f` with a validated lavapipe device; panics if validation reported anything.
pub fn with_gpu<T>(f: impl FnOnce(&Gpu) -> T) -> T {
    let gpu = Gpu::new(&GpuOptions {
        validation: true,
        device: DeviceChoice::Driver(vk::DriverId::MESA_LLVMPIPE),
        ..Default::default()
    })
    .expect("lavapipe with the validation layer (scripts/setup.sh installs both)");
    assert_eq!(gpu.device.info().driver_id, vk::DriverId::MESA_LLVMPIPE);
    let sink = gpu.device.instance().sink().clone();
    let out = f(&gpu);
    drop(gpu);
    let messages = sink.take();
    assert!(
        messages.is_empty(),
        "validation layer reported {} message(s):\n{}",
        messages.len(),
        messages
            .iter()
            .map(|m| m.to_string())
            .collect::<Vec<_>>()
            .join("\n")
    );
    out
}

/// Renders `mesh` headless with 4× MSAA (the quality the reference images keep, whatever
/// the device's default).
pub fn render(
    gpu: &Gpu,
    mesh: &mesh::Mesh,
    camera: Camera,
    style: &Style,
    size: (u32, u32),
) -> RgbaImage {
    render_samples(gpu, mesh, camera, style, size, vk::SampleCountFlags::TYPE_4)
}

/// Renders `mesh` headless with the given MSAA sample count.
pub fn render_samples(
    gpu: &Gpu,
    mesh: &mesh::Mesh,
    camera: Camera,
    style: &Style,
    size: (u32, u32),
    samples: vk::SampleCountFlags,
) -> RgbaImage {
    let gpu_mesh = GpuMesh::upload(&gpu.device, mesh, &style.texture).expect("upload");
    let scene = Scene {
        mesh: &gpu_mesh,
        camera,
        style,
    };
    Headless::with_samples(&gpu.device, size.0, size.1, samples)
        .expect("headless target")
        .render(&scene)
        .expect("render")
}

/// The sample counts the analytic tests run at: 1 and 4, where the device supports them.
pub fn sample_counts(gpu: &Gpu) -> Vec<vk::SampleCountFlags> {
    [vk::SampleCountFlags::TYPE_1, vk::SampleCountFlags::TYPE_4]
        .into_iter()
        .filter(|s| gpu.device.supports_samples(*s))
        .collect()
}

/// `style` with its lights replaced by one light.
pub fn lit(mut style: Style, light: &str) -> Style {
    style.lighting.lights = vec![Light::parse(light).unwrap()];
    style
}

/// `TOONVK_MODELS`, else `../shared/models` beside the repository; `None` (with a printed
/// reason) when absent, or a failure when `TOONVK_REQUIRE_MODELS` is set (CI sets it, so
/// that model tests cannot pass by skipping).
pub fn models_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("TOONVK_MODELS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/models"));
    if dir.is_dir() {
        Some(dir)
    } else if std::env::var_os("TOONVK_REQUIRE_MODELS").is_some() {
        panic!(
            "TOONVK_REQUIRE_MODELS is set but the model folder {} is absent",
            dir.display()
        );
    } else {
        println!("skipped: model folder {} is absent", dir.display());
        None
    }
}

/// Loads a model from the shared folder, or `None` when the folder is absent.
pub fn shared_model(rel: &str) -> Option<mesh::Mesh> {
    let path = models_dir()?.join(rel);
    Some(mesh::Mesh::load(path.to_str().unwrap()).unwrap_or_else(|e| panic!("{e}")))
}

pub use toonvk::compare::Tolerance;

/// Where reference images live.
pub fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference")
}

/// FLIP statistics of `test` against `reference`, and the error map as a colour image.
pub fn flip(reference: &RgbaImage, test: &RgbaImage) -> (f32, f32, Vec<u8>) {
    let rgb = |img: &RgbaImage| -> Vec<u8> {
        img.pixels
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect()
    };
    let r = nv_flip::FlipImageRgb8::with_data(reference.width, reference.height, &rgb(reference));
    let t = nv_flip::FlipImageRgb8::with_data(test.width, test.height, &rgb(test));
    let error = nv_flip::flip(r, t, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    let mut pool = nv_flip::FlipPool::from_image(&error);
    let mean = pool.mean();
    let p99 = pool.get_percentile(0.99, true);
    let diff = error.apply_color_lut(&nv_flip::magma_lut()).to_vec();
    (mean, p99, diff)
}

/// Compares `image` with `tests/reference/{name}.png` within `tol` (levels first, then
/// FLIP on what is beyond them: `toonvk::compare::levels`); on failure writes the actual
/// picture and the heat map of what the verdict counts beside the reference.
pub fn compare_with_reference(name: &str, image: &RgbaImage, tol: Tolerance) {
    let dir = reference_dir();
    let reference_path = dir.join(format!("{name}.png"));
    let actual_path = dir.join(format!("{name}-actual.png"));
    let diff_path = dir.join(format!("{name}-difference.png"));
    if std::env::var("TOONVK_BLESS").is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(&dir).unwrap();
        image.save_png(&reference_path).unwrap();
        println!("blessed {}", reference_path.display());
        return;
    }
    if !reference_path.exists() {
        image.save_png(&actual_path).unwrap();
        panic!(
            "no reference image {}; the render is in {}. Check it, then create the reference with TOONVK_BLESS=1",
            reference_path.display(),
            actual_path.display()
        );
    }
    let reference = RgbaImage::load_png(&reference_path).unwrap();
    assert_eq!(
        (reference.width, reference.height),
        (image.width, image.height),
        "{name}: size differs from the reference"
    );
    let j = toonvk::compare::judge(&reference, image, tol).unwrap();
    println!("{name}: {j}");
    if !j.pass() {
        image.save_png(&actual_path).unwrap();
        j.flip.heat_map.save_png(&diff_path).unwrap();
        panic!(
            "{name}: {j}; wrote {} and {}",
            actual_path.display(),
            diff_path.display()
        );
    } else {
        let _ = std::fs::remove_file(&actual_path);
        let _ = std::fs::remove_file(&diff_path);
    }
}

/// Pixel classes of a picture with a white background and black outlines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Class {
    /// Near white.
    Background,
    /// Near black.
    Line,
    /// Anything else.
    Surface,
}

/// Classifies a pixel.
pub fn classify(p: [u8; 4]) -> Class {
    let lum = 0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32;
    if p.iter().take(3).all(|&c| c >= 235) {
        Class::Background
    } else if lum < 50.0 {
        Class::Line
    } else {
        Class::Surface
    }
}

/// Path helper for temporary outputs.
pub fn temp_path(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("toonvk-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// True if `path` exists.
pub fn exists(path: &Path) -> bool {
    path.exists()
}
