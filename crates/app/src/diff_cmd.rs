//! `toonvk diff A B` and `render --reference`: FLIP between two pictures, the heat map, and
//! exit 1 above the threshold (f3d's `--reference` for one render; this takes any two).

use anyhow::{bail, Result};
use toonvk::compare::flip;
use toonvk::RgbaImage;
use vk_core::validation::ValidationMessage;

use crate::cli::DiffArgs;

/// Compares `test` with the reference image (read from `reference`), hands the heat map to
/// `keep_heat_map` with its path when `heat_map` is given, prints the figures, and fails
/// above `threshold`.
pub fn check(
    reference: &std::path::Path,
    r: &RgbaImage,
    test: &RgbaImage,
    threshold: f32,
    heat_map: Option<&std::path::Path>,
    keep_heat_map: &mut dyn FnMut(&std::path::Path, &RgbaImage) -> Result<()>,
) -> Result<()> {
    let c = flip(r, test).map_err(|e| anyhow::anyhow!("{}: {e}", reference.display()))?;
    if let Some(p) = heat_map {
        keep_heat_map(p, &c.heat_map)?;
    }
    println!("{c} against {}", reference.display());
    if c.mean > threshold {
        bail!(
            "FLIP mean {:.4} is above the threshold {threshold} (against {}{})",
            c.mean,
            reference.display(),
            heat_map
                .map(|p| format!("; heat map {}", p.display()))
                .unwrap_or_default()
        );
    }
    Ok(())
}

/// `toonvk diff`.
pub fn run(args: &DiffArgs) -> Result<Vec<ValidationMessage>> {
    if let Some(out) = &args.output {
        toonvk::safe_write::check(out, &["png"]).map_err(|e| crate::usage::Usage(e.to_string()))?;
    }
    if let Some(n) = args.max_image_pixels {
        mesh::files::set_image_pixel_limit(n);
    }
    let reference = RgbaImage::load_png(&args.reference)?;
    let test = RgbaImage::load_png(&args.test)?;
    if let Some(out) = &args.output {
        // Not over either picture compared (a heat map written over its reference).
        toonvk::safe_write::refuse_input(out).map_err(|e| crate::usage::Usage(e.to_string()))?;
    }
    check(
        &args.reference,
        &reference,
        &test,
        args.threshold,
        args.output.as_deref(),
        &mut |p, heat| Ok(heat.save_png(p)?),
    )?;
    Ok(Vec::new())
}
