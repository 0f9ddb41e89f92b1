//! The outer silhouette from the depth buffer: marching squares on the covered pixels
//! (depth below 1), with the cell corners at pixel centres, so the boundary runs half way
//! between a covered pixel and an uncovered one (diagonal steps cut at 45°).

use glam::Vec3;

use super::chain::Piece;

/// The boundary of the covered pixels as pieces (to be chained).
pub fn trace(depth: &[f32], width: u32, height: u32) -> Vec<Piece> {
    let (w, h) = (width as i64, height as i64);
    let covered =
        |x: i64, y: i64| x >= 0 && y >= 0 && x < w && y < h && depth[(y * w + x) as usize] < 1.0;
    let mut out = Vec::new();
    // Cell (x, y) has corners at the centres of pixels (x, y), (x+1, y), (x+1, y+1), (x, y+1).
    for y in -1..h {
        for x in -1..w {
            let c = [
                covered(x, y),
                covered(x + 1, y),
                covered(x + 1, y + 1),
                covered(x, y + 1),
            ];
            let case = c
                .iter()
                .enumerate()
                .fold(0, |m, (i, &b)| m | (b as u8) << i);
            if case == 0 || case == 15 {
                continue;
            }
            // Edge midpoints: top, right, bottom, left.
            let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
            let mid = [
                [cx + 0.5, cy],
                [cx + 1.0, cy + 0.5],
                [cx + 0.5, cy + 1.0],
                [cx, cy + 0.5],
            ];
            let pairs: &[(usize, usize)] = match case {
                1 | 14 => &[(3, 0)],
                2 | 13 => &[(0, 1)],
                3 | 12 => &[(3, 1)],
                4 | 11 => &[(1, 2)],
                6 | 9 => &[(0, 2)],
                7 | 8 => &[(3, 2)],
                // Saddles: the covered corners kept apart.
                5 => &[(3, 0), (1, 2)],
                10 => &[(0, 1), (2, 3)],
                _ => &[],
            };
            for &(a, b) in pairs {
                let p = |m: [f32; 2]| (Vec3::new(m[0], m[1], 0.0), 1.0);
                out.push(Piece::new(p(mid[a]), p(mid[b])));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A covered square of 4×4 pixels gives a closed loop around it, half a pixel outside
    /// the pixel centres.
    #[test]
    fn a_square_gives_one_closed_loop() {
        let (w, h) = (8u32, 8u32);
        let mut depth = vec![1.0f32; 64];
        for y in 2..6 {
            for x in 2..6 {
                depth[y * 8 + x] = 0.5;
            }
        }
        let lines = super::super::chain::chain(&trace(&depth, w, h));
        assert_eq!(lines.len(), 1);
        let l = &lines[0];
        assert_eq!(l.points.first(), l.points.last(), "closed");
        for p in &l.points {
            assert!(
                p[0] >= 2.0 && p[0] <= 6.0 && p[1] >= 2.0 && p[1] <= 6.0,
                "{p:?}"
            );
        }
    }
}
