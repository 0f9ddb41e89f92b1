//! `toonvk diff A B` and `render --reference`: FLIP between two pictures, the heat map, and
//! exit 1 above the threshold (f3d's `--reference` for one render; this takes any two).

use anyhow::{bail, Result};
use toonvk::compare::flip;
use toonvk::RgbaImage;
use vk_core::validation::ValidationMessage;

use crate::cli::DiffArgs;

/// Compares `test` with the reference image file, writes the heat map to `heat_map` if
/// given, prints the figures, and fails above `threshold`.
pub fn check(
    reference: &std::path::Path,
    test: &RgbaImage,
    threshold: f32,
    heat_map: Option<&std::path::Path>,
) -> Result<()> {
    let r = RgbaImage::load_png(reference)?;
    let c = flip(&r, test).map_err(|e| anyhow::anyhow!("{}: {e}", reference.display()))?;
    if let Some(p) = heat_map {
        c.heat_map.save_png(p)?;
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
        toonvk::output::check(out, &["png"])?;
    }
    let test = RgbaImage::load_png(&args.test)?;
    check(
        &args.reference,
        &test,
        args.threshold,
        args.output.as_deref(),
    )?;
    Ok(Vec::new())
}
