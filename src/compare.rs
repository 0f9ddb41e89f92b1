//! Two pictures compared with NVIDIA's FLIP (Andersson et al. 2020): a per-pixel perceptual
//! error from 0 (the same) to 1, its mean and percentiles, and the error as a heat map.
//! `toonvk diff`, `render --reference` and the tests use it; [`levels`] judges a picture
//! against its reference in 8-bit levels first, the verdict that holds across CPUs.

pub mod levels;

pub use levels::{judge, level_stats, Judgement, LevelStats, Tolerance};

use crate::images::RgbaImage;
use crate::{Error, Result};

/// What FLIP found between a reference and a test picture.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Mean error.
    pub mean: f32,
    /// Median error.
    pub p50: f32,
    /// 95th percentile.
    pub p95: f32,
    /// 99th percentile.
    pub p99: f32,
    /// Largest error.
    pub max: f32,
    /// The error per pixel as FLIP's magma heat map (black: the same).
    pub heat_map: RgbaImage,
}

impl std::fmt::Display for Comparison {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "FLIP mean {:.4}, median {:.4}, p95 {:.4}, p99 {:.4}, max {:.4}",
            self.mean, self.p50, self.p95, self.p99, self.max
        )
    }
}

fn rgb(img: &RgbaImage) -> Vec<u8> {
    img.pixels
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect()
}

/// FLIP between `reference` and `test` (alpha ignored); they must be the same size.
pub fn flip(reference: &RgbaImage, test: &RgbaImage) -> Result<Comparison> {
    if (reference.width, reference.height) != (test.width, test.height) {
        return Err(Error::Invalid(format!(
            "the images differ in size: {}x{} and {}x{}",
            reference.width, reference.height, test.width, test.height
        )));
    }
    let (w, h) = (reference.width, reference.height);
    let a = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(reference));
    let b = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(test));
    let err = nv_flip::flip(a, b, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    let mut pool = nv_flip::FlipPool::from_image(&err);
    let heat = err.apply_color_lut(&nv_flip::magma_lut()).to_vec();
    Ok(Comparison {
        mean: pool.mean(),
        p50: pool.get_percentile(0.5, false),
        p95: pool.get_percentile(0.95, false),
        p99: pool.get_percentile(0.99, false),
        max: pool.max_value(),
        heat_map: RgbaImage {
            width: w,
            height: h,
            pixels: heat
                .chunks_exact(3)
                .flat_map(|p| [p[0], p[1], p[2], 255])
                .collect(),
        },
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A `w`×`h` picture with pixel (x, y) = `f(x, y)`.
    pub(crate) fn image(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> RgbaImage {
        let mut pixels = Vec::new();
        for y in 0..h {
            for x in 0..w {
                pixels.extend(f(x, y));
            }
        }
        RgbaImage {
            width: w,
            height: h,
            pixels,
        }
    }

    #[test]
    fn the_same_picture_is_zero_and_a_changed_one_is_not() {
        let a = image(32, 32, |x, y| [(x * 8) as u8, (y * 8) as u8, 128, 255]);
        let same = flip(&a, &a).unwrap();
        assert_eq!(same.mean, 0.0);
        let b = image(32, 32, |x, y| {
            if x < 16 {
                [(x * 8) as u8, (y * 8) as u8, 128, 255]
            } else {
                [255, 255, 255, 255]
            }
        });
        let d = flip(&a, &b).unwrap();
        assert!(d.mean > 0.05 && d.max > d.p50, "{d}");
        assert_eq!(
            d.heat_map.pixel(0, 0),
            [0, 0, 4, 255],
            "unchanged pixels are magma's darkest"
        );
        assert!(flip(&a, &image(8, 8, |_, _| [0; 4])).is_err());
    }
}
