//! Welding: grouping vertices that share a position.
//!
//! An OBJ loaded with one index per vertex (position, normal and texture coordinate
//! together) splits a surface point into several vertices wherever the texture coordinate
//! or the normal changes: along UV seams and hard edges. Quantities that belong to the
//! surface (smooth normals, curvature) are computed per welded position so that these
//! splits do not show.

use crate::hash::FastMap;

/// A welded view of a vertex array: `id[i]` is the position group of vertex `i`.
#[derive(Clone, Debug)]
pub struct Welded {
    /// Group of each vertex, in `0..count`.
    pub id: Vec<u32>,
    /// Number of distinct positions.
    pub count: usize,
}

/// Bit pattern of a coordinate with -0.0 folded into +0.0.
fn key(x: f32) -> u32 {
    if x == 0.0 {
        0
    } else {
        x.to_bits()
    }
}

/// Groups vertices whose positions are bit-for-bit equal (OBJ vertices that came from the
/// same `v` line always are).
pub fn weld_positions(positions: impl IntoIterator<Item = [f32; 3]>) -> Welded {
    let mut map: FastMap<[u32; 3], u32> = FastMap::default();
    let mut id = Vec::new();
    for p in positions {
        let k = [key(p[0]), key(p[1]), key(p[2])];
        let next = map.len() as u32;
        id.push(*map.entry(k).or_insert(next));
    }
    Welded {
        id,
        count: map.len(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_positions_share_an_id() {
        let w = weld_positions([
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [-0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
        ]);
        assert_eq!(w.count, 2);
        assert_eq!(w.id, vec![0, 1, 0, 1]);
    }
}
