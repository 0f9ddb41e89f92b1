//! Reference images: every built-in style on the default model and on `spot`, and the
//! report style on the Cornell box, judged as the conformance suite judges
//! (`toonvk::compare::levels`): a channel within 1 level of the reference is the same (the
//! rounding Vulkan allows, and what another CPU changes in lavapipe's sRGB store), at most 6
//! pixels beyond it (measured: at most 3, on lavapipe's 4-wide SSE path; 0 to 1 on the
//! default path of an AMD EPYC against references made on another CPU), FLIP of those under
//! 0.002. A changed band, outline, texture or colour moves hundreds of pixels.
//!
//! Regenerate on purpose with `TOONVK_BLESS=1 cargo test -p toonvk --test reference_images`.

mod common;

use common::{
    compare_with_reference, lit, render, render_samples, shared_model, with_gpu, Tolerance,
};
use toonvk::style::{builtin, BUILTIN_STYLES};
use toonvk::Camera;

const TOL: Tolerance = Tolerance {
    levels: 1,
    outliers: 6,
    flip_mean: 0.002,
    flip_p99: 1.0,
};
const SIZE: (u32, u32) = (320, 240);

#[test]
fn default_model_in_every_style() {
    let mesh = mesh::Mesh::load(mesh::DEFAULT_MODEL).unwrap();
    let images = with_gpu(|gpu| {
        BUILTIN_STYLES
            .iter()
            .map(|&name| {
                (
                    name,
                    render(gpu, &mesh, Camera::default(), &builtin(name).unwrap(), SIZE),
                )
            })
            .collect::<Vec<_>>()
    });
    for (name, img) in images {
        compare_with_reference(&format!("default_model-{name}"), &img, TOL);
    }
}

#[test]
fn spot_in_every_style() {
    let Some(mesh) = shared_model("spot/spot.obj") else {
        return;
    };
    // Spot faces −Z: look at her from the front left.
    let camera = Camera::parse("210,10").unwrap();
    let images = with_gpu(|gpu| {
        BUILTIN_STYLES
            .iter()
            .map(|&name| {
                (
                    name,
                    render(gpu, &mesh, camera, &builtin(name).unwrap(), SIZE),
                )
            })
            .collect::<Vec<_>>()
    });
    for (name, img) in images {
        compare_with_reference(&format!("spot-{name}"), &img, TOL);
    }
}

#[test]
fn cornell_box() {
    let Some(mesh) = shared_model("cornell_box/CornellBox-Original.obj") else {
        return;
    };
    let camera = Camera::parse("0,0").unwrap();
    let style = lit(builtin("report").unwrap(), "dir:0,0,-1");
    let img = with_gpu(|gpu| render(gpu, &mesh, camera, &style, SIZE));
    compare_with_reference("cornell_box", &img, TOL);
}

/// Contours and suggestive contours (the `ink` style: segments, rtsc's method) on the real
/// models; the skull also with the band method.
#[test]
fn line_drawings_of_real_models() {
    let cases = [
        ("skull", "skull/skull.obj", "25,15"),
        ("demosthenes", "demosthenes/demosthenes-low-res.obj", "20,5"),
        ("bunny", "bunny/stanford-bunny.obj", "20,10"),
    ];
    for (name, path, cam) in cases {
        let Some(mesh) = shared_model(path) else {
            return;
        };
        let camera = Camera::parse(cam).unwrap();
        let img = with_gpu(|gpu| render(gpu, &mesh, camera, &builtin("ink").unwrap(), (400, 400)));
        compare_with_reference(&format!("lines-{name}"), &img, TOL);
        if name == "skull" {
            let mut band = builtin("ink").unwrap();
            band.lines.method = toonvk::style::LineMethod::Band;
            let img = with_gpu(|gpu| render(gpu, &mesh, camera, &band, (400, 400)));
            compare_with_reference("lines-skull-band", &img, TOL);
        }
    }
}

/// Every built-in style at the device's default sample count (1 on CPU devices such as
/// lavapipe, 4 on GPUs), against references made at that count; the FLIP difference from
/// the 4× references is printed: what the CPU default gives up for its speed.
#[test]
fn default_model_at_the_default_sample_count() {
    let mesh = mesh::Mesh::load(mesh::DEFAULT_MODEL).unwrap();
    let (samples, images) = with_gpu(|gpu| {
        let samples = gpu.device.info().msaa_samples;
        let images: Vec<_> = BUILTIN_STYLES
            .iter()
            .map(|&name| {
                let style = builtin(name).unwrap();
                let img = render_samples(gpu, &mesh, Camera::default(), &style, SIZE, samples);
                (name, img)
            })
            .collect();
        (samples.as_raw(), images)
    });
    for (name, img) in images {
        let four = format!("default_model-{name}");
        if samples == 4 {
            compare_with_reference(&four, &img, TOL);
            continue;
        }
        let reference = common::reference_dir().join(format!("{four}.png"));
        if let Ok(r) = toonvk::RgbaImage::load_png(&reference) {
            let (mean, p99, _) = common::flip(&r, &img);
            println!(
                "{name}: {samples} sample(s) against 4 samples: FLIP mean {mean:.5}, p99 {p99:.5}"
            );
        }
        compare_with_reference(&format!("{four}-msaa{samples}"), &img, TOL);
    }
}
