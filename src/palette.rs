//! Texture palettes: K colours extracted from a texture at load (median cut, or k-means
//! seeded by median cut), and nearest-colour mapping. The report named this as future work:
//! "defining a specific discrete range of colors to map the initial colours to".
//!
//! Colours are sRGB-encoded values in 0..1, the space the model shader maps in.

/// Most texels looked at (a deterministic, evenly spaced sample of larger images).
const MAX_SAMPLES: usize = 1 << 16;

/// An evenly spaced sample of the RGB values of RGBA8 `pixels`, as 0..1 floats.
pub fn sample_texels(pixels: &[u8]) -> Vec<[f32; 3]> {
    let n = pixels.len() / 4;
    let stride = n.div_ceil(MAX_SAMPLES).max(1);
    (0..n)
        .step_by(stride)
        .map(|i| {
            let p = &pixels[4 * i..4 * i + 3];
            [
                p[0] as f32 / 255.0,
                p[1] as f32 / 255.0,
                p[2] as f32 / 255.0,
            ]
        })
        .collect()
}

fn mean(colors: &[[f32; 3]]) -> [f32; 3] {
    let mut m = [0.0f64; 3];
    for c in colors {
        for k in 0..3 {
            m[k] += c[k] as f64;
        }
    }
    let n = colors.len().max(1) as f64;
    [(m[0] / n) as f32, (m[1] / n) as f32, (m[2] / n) as f32]
}

/// Median cut (Heckbert 1982): split the box with the widest channel range at its median
/// until there are `k` boxes; each box's mean is a palette colour.
pub fn median_cut(colors: &[[f32; 3]], k: usize) -> Vec<[f32; 3]> {
    if colors.is_empty() || k == 0 {
        return Vec::new();
    }
    let mut boxes: Vec<Vec<[f32; 3]>> = vec![colors.to_vec()];
    while boxes.len() < k {
        // The box with the widest range on any channel.
        let (index, channel, range) = boxes
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let mut best = (0, -1.0f32);
                for ch in 0..3 {
                    let (lo, hi) = b.iter().fold((f32::MAX, f32::MIN), |(lo, hi), c| {
                        (lo.min(c[ch]), hi.max(c[ch]))
                    });
                    if hi - lo > best.1 {
                        best = (ch, hi - lo);
                    }
                }
                (i, best.0, best.1)
            })
            .max_by(|a, b| a.2.total_cmp(&b.2))
            .expect("at least one box");
        if range <= 0.0 {
            break; // every box is a single colour
        }
        let mut b = boxes.swap_remove(index);
        b.sort_by(|x, y| x[channel].total_cmp(&y[channel]));
        let upper = b.split_off(b.len() / 2);
        boxes.push(b);
        boxes.push(upper);
    }
    boxes.iter().map(|b| mean(b)).collect()
}

/// The palette colour nearest to `c` (squared distance).
pub fn nearest(palette: &[[f32; 3]], c: [f32; 3]) -> usize {
    let d = |p: &[f32; 3]| (0..3).map(|k| (p[k] - c[k]).powi(2)).sum::<f32>();
    (0..palette.len())
        .min_by(|&a, &b| d(&palette[a]).total_cmp(&d(&palette[b])))
        .unwrap_or(0)
}

/// k-means (Lloyd's iterations) seeded with the median-cut palette: deterministic.
pub fn kmeans(colors: &[[f32; 3]], k: usize, iterations: usize) -> Vec<[f32; 3]> {
    let mut centers = median_cut(colors, k);
    for _ in 0..iterations {
        let mut sums = vec![[0.0f64; 4]; centers.len()];
        for &c in colors {
            let i = nearest(&centers, c);
            for ch in 0..3 {
                sums[i][ch] += c[ch] as f64;
            }
            sums[i][3] += 1.0;
        }
        let mut moved = 0.0f32;
        // An empty cluster is re-seeded at the colour worst served by the others (the
        // usual remedy; left alone it would stay where median cut put it, unused).
        for i in 0..centers.len() {
            if sums[i][3] == 0.0 {
                let worst = colors
                    .iter()
                    .max_by(|a, b| distance(&centers, a).total_cmp(&distance(&centers, b)))
                    .copied();
                if let Some(w) = worst {
                    centers[i] = w;
                    moved = f32::INFINITY;
                }
            }
        }
        for (center, s) in centers.iter_mut().zip(&sums) {
            if s[3] > 0.0 {
                let new = [
                    (s[0] / s[3]) as f32,
                    (s[1] / s[3]) as f32,
                    (s[2] / s[3]) as f32,
                ];
                moved = moved.max(
                    (0..3)
                        .map(|k| (new[k] - center[k]).abs())
                        .fold(0.0, f32::max),
                );
                *center = new;
            }
        }
        if moved < 1e-4 {
            break;
        }
    }
    centers
}

/// Squared distance from `c` to its nearest centre.
fn distance(centers: &[[f32; 3]], c: &[f32; 3]) -> f32 {
    centers
        .iter()
        .map(|q| (0..3).map(|k| (q[k] - c[k]).powi(2)).sum::<f32>())
        .fold(f32::INFINITY, f32::min)
}

/// Maps every pixel of RGBA8 `pixels` to its nearest palette colour (alpha kept).
pub fn map_image(pixels: &[u8], palette: &[[f32; 3]]) -> Vec<u8> {
    let mut out = pixels.to_vec();
    for p in out.chunks_exact_mut(4) {
        let c = [
            p[0] as f32 / 255.0,
            p[1] as f32 / 255.0,
            p[2] as f32 / 255.0,
        ];
        let q = palette[nearest(palette, c)];
        for k in 0..3 {
            p[k] = (q[k] * 255.0).round() as u8;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_cut_finds_well_separated_clusters() {
        let mut colors = Vec::new();
        for &(r, g, b) in &[(0.1, 0.1, 0.1), (0.9, 0.2, 0.2), (0.2, 0.8, 0.3)] {
            for i in 0..100 {
                let e = (i % 5) as f32 * 0.002;
                colors.push([r + e, g - e, b]);
            }
        }
        let p = kmeans(&colors, 3, 10);
        assert_eq!(p.len(), 3);
        for target in [[0.1, 0.1, 0.1], [0.9, 0.2, 0.2], [0.2, 0.8, 0.3]] {
            let q = p[nearest(&p, target)];
            assert!((0..3).all(|k| (q[k] - target[k]).abs() < 0.02), "{p:?}");
        }
    }
}
