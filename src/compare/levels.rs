//! A picture judged against its reference pixel by pixel, in 8-bit levels, with FLIP on what
//! is left: the verdict the conformance suite and the reference-image tests give.
//!
//! Why levels first. Vulkan lets a float become either of the two nearest 8-bit values
//! ("convertFloatToUint … returns one of the two unsigned binary integer values … closest";
//! round to nearest is a *should*), and lavapipe's sRGB encoding is an estimate that depends
//! on the CPU: `a·x^0.375 + b·x^0.5 + c`, with x^0.5 and x^0.375 from the CPU's `rsqrtps`
//! estimate without a Newton step, and that estimate's table is the CPU vendor's
//! (docs/conformance.md). So a colour whose exact encoding is near k + 0.5 stores as k on one
//! CPU and k + 1 on another: one level, over every pixel of that colour. FLIP sees a whole
//! band one level off as a real error (mean 0.004 on the 192×144 band scene), so FLIP alone
//! cannot tell another CPU from a regression. A channel within `levels` of the reference
//! counts as the same; the pixels beyond it are counted (edges whose coverage flips), and
//! FLIP measures how visible they are. This is VK-GL-CTS's `intThresholdCompare` (a
//! per-channel threshold) with a count of pixels allowed past it, as Mesa CI's fuzzy checks
//! allow, and FLIP for the size of what is left.

use crate::compare::{flip, Comparison};
use crate::images::RgbaImage;
use crate::{Error, Result};

/// What counts as the same picture. Values come from measured spread (the suite's
/// `conformance/spread/`), not from what happens to pass.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tolerance {
    /// A channel (R, G, B or A) at most this many levels from the reference's counts as equal.
    pub levels: u8,
    /// How many pixels may have a channel more than `levels` off.
    pub outliers: u32,
    /// Largest FLIP mean over the picture with the equal pixels taken as the reference's.
    pub flip_mean: f32,
    /// Largest 99th-percentile FLIP error, likewise (1: no check).
    pub flip_p99: f32,
}

impl Tolerance {
    /// Exactly the same bytes.
    pub const EXACT: Self = Self {
        levels: 0,
        outliers: 0,
        flip_mean: 0.0,
        flip_p99: 0.0,
    };
}

/// How two pictures differ, in levels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct LevelStats {
    /// Pixels compared.
    pub pixels: u32,
    /// Pixels with any channel different.
    pub differ: u32,
    /// Pixels with a channel more than the tolerance's `levels` off.
    pub beyond: u32,
    /// The largest difference of any channel, in levels.
    pub max: u8,
}

impl std::fmt::Display for LevelStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} of {} px differ, {} beyond the level tolerance, max {} levels",
            self.differ, self.pixels, self.beyond, self.max
        )
    }
}

/// A judged comparison.
#[derive(Clone, Debug)]
pub struct Judgement {
    /// The pixel counts.
    pub levels: LevelStats,
    /// FLIP of the pixels beyond the tolerance (the others taken as the reference's); its
    /// heat map shows only what the verdict counts.
    pub flip: Comparison,
    /// The tolerance judged against.
    pub tolerance: Tolerance,
}

impl Judgement {
    /// Within every limit of the tolerance.
    pub fn pass(&self) -> bool {
        self.levels.beyond <= self.tolerance.outliers
            && self.flip.mean <= self.tolerance.flip_mean
            && self.flip.p99 <= self.tolerance.flip_p99
    }
}

impl std::fmt::Display for Judgement {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = &self.tolerance;
        write!(
            f,
            "{}; beyond it: {} (allowed: ±{} levels, {} px beyond, FLIP mean {}, p99 {})",
            self.levels, self.flip, t.levels, t.outliers, t.flip_mean, t.flip_p99
        )
    }
}

/// Counts the pixels of `test` that differ from `reference`, in levels, against `levels`.
pub fn level_stats(reference: &RgbaImage, test: &RgbaImage, levels: u8) -> Result<LevelStats> {
    same_size(reference, test)?;
    let mut s = LevelStats {
        pixels: reference.width * reference.height,
        ..Default::default()
    };
    for (a, b) in reference
        .pixels
        .chunks_exact(4)
        .zip(test.pixels.chunks_exact(4))
    {
        let d = a
            .iter()
            .zip(b)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        s.differ += u32::from(d > 0);
        s.beyond += u32::from(d > levels);
        s.max = s.max.max(d);
    }
    Ok(s)
}

/// Judges `test` against `reference` within `tolerance`.
pub fn judge(reference: &RgbaImage, test: &RgbaImage, tolerance: Tolerance) -> Result<Judgement> {
    let levels = level_stats(reference, test, tolerance.levels)?;
    // The pixels within the tolerance are the reference's: FLIP sees only the others.
    let mut kept = test.clone();
    for (a, b) in reference
        .pixels
        .chunks_exact(4)
        .zip(kept.pixels.chunks_exact_mut(4))
    {
        if a.iter()
            .zip(b.iter())
            .all(|(x, y)| x.abs_diff(*y) <= tolerance.levels)
        {
            b.copy_from_slice(a);
        }
    }
    Ok(Judgement {
        levels,
        flip: flip(reference, &kept)?,
        tolerance,
    })
}

fn same_size(a: &RgbaImage, b: &RgbaImage) -> Result<()> {
    if (a.width, a.height) != (b.width, b.height) {
        return Err(Error::Invalid(format!(
            "the images differ in size: {}x{} and {}x{}",
            a.width, a.height, b.width, b.height
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compare::tests::image;

    const ONE: Tolerance = Tolerance {
        levels: 1,
        outliers: 4,
        flip_mean: 0.002,
        flip_p99: 1.0,
    };

    fn shaded(x: u32, y: u32) -> [u8; 4] {
        [(x * 7 % 250) as u8 + 2, (y * 5 % 250) as u8 + 2, 120, 255]
    }

    #[test]
    fn one_level_everywhere_passes_and_two_levels_do_not() {
        let a = image(64, 48, shaded);
        let lighter = image(64, 48, |x, y| shaded(x, y).map(|c| c.saturating_add(1)));
        let j = judge(&a, &lighter, ONE).unwrap();
        assert!(j.pass(), "{j}");
        assert_eq!(j.levels.beyond, 0);
        assert_eq!(j.flip.mean, 0.0, "FLIP sees nothing within the tolerance");
        // FLIP alone would fail it.
        assert!(flip(&a, &lighter).unwrap().mean > ONE.flip_mean);
        let darker2 = image(64, 48, |x, y| shaded(x, y).map(|c| c.saturating_sub(2)));
        let j = judge(&a, &darker2, ONE).unwrap();
        assert!(!j.pass(), "{j}");
        assert_eq!(j.levels.beyond, 64 * 48);
        assert_eq!(j.levels.max, 2);
    }

    #[test]
    fn a_few_outliers_pass_and_one_more_fails() {
        let a = image(64, 48, shaded);
        let with = |n: u32| {
            image(64, 48, |x, y| {
                if y == 10 && x < n {
                    [0, 0, 0, 255]
                } else {
                    shaded(x, y)
                }
            })
        };
        assert!(judge(&a, &with(4), ONE).unwrap().pass());
        let j = judge(&a, &with(5), ONE).unwrap();
        assert!(!j.pass(), "{j}");
        assert_eq!(j.levels.beyond, 5);
        assert!(j.to_string().contains("5 beyond"), "{j}");
    }

    #[test]
    fn alpha_counts_and_sizes_must_match() {
        let a = image(8, 8, |_, _| [10, 10, 10, 255]);
        let b = image(8, 8, |_, _| [10, 10, 10, 0]);
        assert_eq!(judge(&a, &b, ONE).unwrap().levels.beyond, 64);
        assert!(judge(&a, &image(4, 4, |_, _| [0; 4]), ONE).is_err());
        assert!(judge(&a, &a, Tolerance::EXACT).unwrap().pass());
    }
}
