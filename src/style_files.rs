//! The files a style names that become parameters, read after the style is parsed: style
//! parsing (`style/`) reads no file but the style's own, and this is where an image turns
//! into numbers (the TF2 ramp image into its 8 ramp stops). Textures are read with the
//! model's materials (`gpu_mesh/materials.rs`).

use crate::images::load_image;
use crate::style::{srgb_to_linear, RampStop, Style, MAX_RAMP_STOPS};

/// Reads the files `style` names that are turned into parameters: `tf2.ramp_image`
/// becomes `tf2.ramp` (8 stops sampled along the image's middle row, sRGB to linear).
pub fn resolve_files(style: &mut Style) -> Result<(), String> {
    if let Some(path) = &style.tf2.ramp_image {
        let img = load_image(path).map_err(|e| format!("tf2.ramp_image: {e}"))?;
        let row = img.height / 2;
        let n = MAX_RAMP_STOPS as u32;
        style.tf2.ramp = (0..n)
            .map(|i| {
                let x = ((i as f32 + 0.5) / n as f32 * img.width as f32) as u32;
                let p = &img.pixels[((row * img.width + x.min(img.width - 1)) * 4) as usize..][..3];
                // Ramp images are sRGB-encoded; stops are linear.
                let lin = |c: u8| srgb_to_linear(c as f32 / 255.0);
                RampStop {
                    at: i as f32 / (n - 1) as f32,
                    color: [lin(p[0]), lin(p[1]), lin(p[2])],
                }
            })
            .collect();
    }
    Ok(())
}
