//! Sums over a mesh's faces on every core, with the same result on any number of them:
//! the faces are cut into a fixed number of runs, each adds into its own array, and the
//! arrays are added in run order (`tests/curvature.rs` checks 1, 2, 3 and 7 threads).

use std::ops::Range;

use rayon::prelude::*;

/// The faces are cut into this many runs, whatever the number of cores: the per-vertex
/// sums then add the same numbers in the same order on every machine.
const FACE_RUNS: usize = 4;

/// Adds up per-face contributions to `n` per-vertex values on every core: `scatter` adds a
/// run of faces into its own zeroed array, and the runs' arrays are summed in run order.
/// A vertex whose faces all lie in one run gets exactly the sequential sum.
pub(crate) fn scatter_faces<T, const K: usize>(
    faces: usize,
    n: usize,
    scatter: impl Fn(Range<usize>, &mut [[T; K]]) + Sync,
) -> Vec<[T; K]>
where
    T: Copy + Default + Send + Sync + std::ops::AddAssign,
{
    let run = faces.div_ceil(FACE_RUNS).max(1);
    let mut runs: Vec<Vec<[T; K]>> = (0..FACE_RUNS)
        .into_par_iter()
        .map(|r| {
            let mut acc = vec![[T::default(); K]; n];
            let range = (r * run).min(faces)..((r + 1) * run).min(faces);
            if !range.is_empty() {
                scatter(range, &mut acc);
            }
            acc
        })
        .collect();
    let mut sum = runs.remove(0);
    for acc in runs {
        sum.par_iter_mut().zip(&acc).for_each(|(s, a)| {
            for k in 0..K {
                s[k] += a[k];
            }
        });
    }
    sum
}
