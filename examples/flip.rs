//! Compares two PNG images with NVIDIA FLIP (the metric of the reference-image tests):
//! `cargo run --release --example flip -- REFERENCE.png TEST.png [DIFF.png]` prints the
//! mean, the 99th percentile and the largest error, and writes the error map if asked.

use toonvk::RgbaImage;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        return Err("usage: flip REFERENCE.png TEST.png [DIFF.png]".into());
    }
    let reference = RgbaImage::load_png(args[0].as_ref())?;
    let test = RgbaImage::load_png(args[1].as_ref())?;
    if (reference.width, reference.height) != (test.width, test.height) {
        return Err(format!(
            "sizes differ: {}x{} and {}x{}",
            reference.width, reference.height, test.width, test.height
        )
        .into());
    }
    let rgb = |img: &RgbaImage| -> Vec<u8> {
        img.pixels
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect()
    };
    let r = nv_flip::FlipImageRgb8::with_data(reference.width, reference.height, &rgb(&reference));
    let t = nv_flip::FlipImageRgb8::with_data(test.width, test.height, &rgb(&test));
    let error = nv_flip::flip(r, t, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    let mut pool = nv_flip::FlipPool::from_image(&error);
    println!(
        "FLIP mean {:.5}  p99 {:.5}  max {:.5}",
        pool.mean(),
        pool.get_percentile(0.99, true),
        pool.max_value()
    );
    if let Some(out) = args.get(2) {
        let diff = error.apply_color_lut(&nv_flip::magma_lut()).to_vec();
        image::save_buffer(out, &diff, test.width, test.height, image::ColorType::Rgb8)?;
    }
    Ok(())
}
