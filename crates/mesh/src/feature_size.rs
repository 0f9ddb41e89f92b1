//! rtsc's feature size, the length its line thresholds are divided by (a threshold t
//! becomes t / fs or t / fs², so one setting suits a model of any scale).
//!
//! rtsc computes it from the curvatures at 500 of the model's vertices: 0.01 over the 10th
//! percentile of their |k1| and |k2| (1000 values), at most 5 % of the bounding sphere's
//! radius. It draws the vertices with a fixed linear congruential generator, x ← 1664525 x +
//! 1013904223 (mod 2³²) from x = 0, taking vertex x mod n of the file's n vertices. The draw
//! is the same on every run, so the same file always gets the same value, and toonvk takes
//! the same vertices: [`draws`] over the file's vertex list (`Mesh::feature_sample` records
//! which of the mesh's vertices each draw lands on), so its thresholds are rtsc's to the
//! digit for the same file. A file vertex no face uses has no curvature in trimesh2 (zero),
//! and it counts as zero here too: the Stanford bunny's 472 unused vertices lower rtsc's
//! 10th percentile enough to move its feature size from 0.00141 to 0.00214.

/// How many vertices rtsc draws.
pub const DRAWS: usize = 500;

/// Marks a draw that landed on a vertex no face uses (it counts as flat).
pub const UNUSED: u32 = u32::MAX;

/// The vertex indices rtsc's sampler draws from a list of `count` vertices, in order:
/// `min(count, DRAWS)` of them (with repeats, as rtsc's).
pub fn draws(count: usize) -> impl Iterator<Item = usize> {
    let mut x: u32 = 0;
    (0..count.min(DRAWS)).map(move |_| {
        x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (x as u64 % count as u64) as usize
    })
}

/// The feature size from the drawn curvatures (`|k1|` and `|k2|` of each drawn vertex, in
/// any order) and the bounding radius: `min(0.01 / κ₁₀, 0.05 r)`, κ₁₀ the value at rank
/// ⌊0.1 · len⌋; the cap alone where κ₁₀ is zero (a flat model).
pub fn from_samples(mut samples: Vec<f32>, radius: f32) -> f32 {
    let cap = 0.05 * radius;
    let rank = samples.len() / 10;
    if samples.is_empty() {
        return cap;
    }
    samples.select_nth_unstable_by(rank, f32::total_cmp);
    let k10 = samples[rank];
    if k10 > 0.0 {
        (0.01 / k10).min(cap)
    } else {
        cap
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_draws_follow_rtscs_generator() {
        // x1 = 1013904223, x2 = 1664525 x1 + 1013904223 mod 2^32 = 1196435762.
        let d: Vec<usize> = draws(1_000_000).take(2).collect();
        assert_eq!(d, vec![1013904223 % 1_000_000, 1196435762 % 1_000_000]);
        assert_eq!(draws(7).count(), 7);
        assert_eq!(draws(100_000).count(), DRAWS);
        assert!(draws(3).all(|i| i < 3));
    }

    #[test]
    fn the_tenth_percentile_sets_the_size() {
        // 1000 values 1, 2, ..., 1000: rank 100 holds 101.
        let samples: Vec<f32> = (1..=1000).map(|i| i as f32).collect();
        assert_eq!(from_samples(samples, 1e9), 0.01 / 101.0);
        // Capped at 5 % of the radius; flat or empty: the cap.
        assert_eq!(from_samples(vec![1e-9; 10], 2.0), 0.1);
        assert_eq!(from_samples(vec![0.0; 10], 2.0), 0.1);
        assert_eq!(from_samples(Vec::new(), 2.0), 0.1);
    }
}
