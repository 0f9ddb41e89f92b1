//! Chaining: pieces whose ends meet (within a twentieth of a pixel: neighbouring faces
//! compute the shared crossing with different rounding) become one polyline, so the SVG
//! has long paths with proper joins instead of thousands of two-point strokes.

use std::collections::HashMap;

use glam::Vec3;

use super::Polyline;

/// One straight visible piece, in pixels, with the fade at its ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// The ends.
    pub ends: [[f32; 2]; 2],
    /// The fade at each end.
    pub alpha: [f32; 2],
}

impl Piece {
    /// From two (pixel position + depth, fade) ends.
    pub fn new(a: (Vec3, f32), b: (Vec3, f32)) -> Self {
        Self {
            ends: [[a.0.x, a.0.y], [b.0.x, b.0.y]],
            alpha: [a.1, b.1],
        }
    }
}

/// How close two ends must be to join, in pixels.
const JOIN: f32 = 0.05;
/// The grid cell of the end-point index, in pixels.
const CELL: f32 = 0.25;

fn cell(p: [f32; 2]) -> (i64, i64) {
    ((p[0] / CELL).floor() as i64, (p[1] / CELL).floor() as i64)
}

/// Chains `pieces` into polylines: each walks from a piece along unused pieces that share
/// its end, both ways.
pub fn chain(pieces: &[Piece]) -> Vec<Polyline> {
    let mut index: HashMap<(i64, i64), Vec<(usize, usize)>> = HashMap::new();
    for (i, p) in pieces.iter().enumerate() {
        for (e, &end) in p.ends.iter().enumerate() {
            index.entry(cell(end)).or_default().push((i, e));
        }
    }
    let mut used = vec![false; pieces.len()];
    // The unused piece end nearest to `p` within JOIN, if any.
    let next = |p: [f32; 2], used: &[bool]| -> Option<(usize, usize)> {
        let (cx, cy) = cell(p);
        let mut best: Option<((usize, usize), f32)> = None;
        for dy in -1..=1 {
            for dx in -1..=1 {
                for &(i, e) in index.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    if used[i] {
                        continue;
                    }
                    let q = pieces[i].ends[e];
                    let d = (q[0] - p[0]).hypot(q[1] - p[1]);
                    if d <= JOIN && best.is_none_or(|(_, bd)| d < bd) {
                        best = Some(((i, e), d));
                    }
                }
            }
        }
        best.map(|(k, _)| k)
    };
    let mut out = Vec::new();
    for start in 0..pieces.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let p = pieces[start];
        let mut forward = vec![(p.ends[1], p.alpha[1])];
        let mut backward = vec![(p.ends[0], p.alpha[0])];
        for (list, _) in [(&mut forward, 1), (&mut backward, 0)] {
            loop {
                let tip = list.last().expect("one point").0;
                let Some((i, e)) = next(tip, &used) else {
                    break;
                };
                used[i] = true;
                let q = pieces[i];
                let far = 1 - e;
                // The shared end takes the larger fade (both pieces reach it).
                let shared = list.last_mut().expect("one point");
                shared.1 = shared.1.max(q.alpha[e]);
                list.push((q.ends[far], q.alpha[far]));
            }
        }
        backward.reverse();
        backward.extend(forward);
        out.push(Polyline {
            points: backward.iter().map(|x| x.0).collect(),
            alpha: backward.iter().map(|x| x.1).collect(),
        });
    }
    out
}

/// Drops points of `line` that lie within `tolerance` pixels of the line through their
/// neighbours and change the fade by less than 1/32 (Douglas–Peucker).
pub fn simplify(line: &Polyline, tolerance: f32) -> Polyline {
    let n = line.points.len();
    if n <= 2 {
        return line.clone();
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0usize, n - 1)];
    while let Some((a, b)) = stack.pop() {
        let (pa, pb) = (line.points[a], line.points[b]);
        let (dx, dy) = (pb[0] - pa[0], pb[1] - pa[1]);
        let len = dx.hypot(dy);
        let mut worst = (0.0f32, 0usize);
        for i in a + 1..b {
            let p = line.points[i];
            let d = if len > 1e-9 {
                ((p[0] - pa[0]) * dy - (p[1] - pa[1]) * dx).abs() / len
            } else {
                (p[0] - pa[0]).hypot(p[1] - pa[1])
            };
            let t = i as f32 - a as f32;
            let expected = line.alpha[a] + (line.alpha[b] - line.alpha[a]) * t / (b - a) as f32;
            let fade_off = (line.alpha[i] - expected).abs() * 32.0 * tolerance;
            let d = d.max(fade_off);
            if d > worst.0 {
                worst = (d, i);
            }
        }
        if worst.0 > tolerance {
            keep[worst.1] = true;
            stack.push((a, worst.1));
            stack.push((worst.1, b));
        }
    }
    fn pick<T: Copy>(v: &[T], keep: &[bool]) -> Vec<T> {
        v.iter()
            .zip(keep)
            .filter(|(_, &k)| k)
            .map(|(x, _)| *x)
            .collect()
    }
    Polyline {
        points: pick(&line.points, &keep),
        alpha: pick(&line.alpha, &keep),
    }
}

/// Smooths the staircase of a traced pixel boundary: `rounds` times, every inner point (and
/// every point of a closed loop) moves to the mean of itself and its neighbours.
pub fn smooth(line: &mut Polyline, rounds: usize) {
    let n = line.points.len();
    if n < 3 {
        return;
    }
    let closed = line.points[0] == line.points[n - 1];
    for _ in 0..rounds {
        let p = line.points.clone();
        for i in 0..n {
            let end = i == 0 || i == n - 1;
            let (prev, next) = match (end, closed) {
                // The loop's first and last points are one point.
                (true, true) => (p[n - 2], p[1]),
                (true, false) => continue,
                (false, _) => (p[i - 1], p[i + 1]),
            };
            line.points[i] = [
                (prev[0] + 2.0 * p[i][0] + next[0]) / 4.0,
                (prev[1] + 2.0 * p[i][1] + next[1]) / 4.0,
            ];
        }
    }
}

/// [`simplify`] on every line.
pub fn simplify_all(lines: Vec<Polyline>, tolerance: f32) -> Vec<Polyline> {
    lines.iter().map(|l| simplify(l, tolerance)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn piece(a: [f32; 2], b: [f32; 2]) -> Piece {
        Piece {
            ends: [a, b],
            alpha: [1.0, 1.0],
        }
    }

    /// Pieces given in any order and direction, with ends off by rounding, make one line.
    #[test]
    fn pieces_that_share_ends_make_one_polyline() {
        let pieces = [
            piece([2.0, 0.0], [1.00001, 0.0]),
            piece([0.0, 0.0], [1.0, 0.0]),
            piece([2.0, 0.0], [3.0, 1.0]),
            piece([10.0, 10.0], [11.0, 10.0]),
        ];
        let lines = chain(&pieces);
        assert_eq!(lines.len(), 2);
        let long = lines
            .iter()
            .find(|l| l.points.len() == 4)
            .expect("a 4-point line");
        let xs: Vec<f32> = long.points.iter().map(|p| p[0].round()).collect();
        assert!(
            xs == [0.0, 1.0, 2.0, 3.0] || xs == [3.0, 2.0, 1.0, 0.0],
            "{xs:?}"
        );
    }

    #[test]
    fn simplify_keeps_corners_and_drops_collinear_points() {
        let line = Polyline {
            points: vec![[0.0, 0.0], [1.0, 0.01], [2.0, 0.0], [2.0, 2.0]],
            alpha: vec![1.0; 4],
        };
        let s = simplify(&line, 0.1);
        assert_eq!(s.points, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]]);
    }
}
