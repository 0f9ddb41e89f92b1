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

/// The corners of a triangle list around each welded position, as compressed rows:
/// `corners[start[w]..start[w + 1]]` are the corners (indices into the index list) at
/// position `w`, in corner order. 4 bytes per corner, no hash map.
#[derive(Clone, Debug)]
pub struct Rings {
    /// Row starts, `count + 1` of them.
    pub start: Vec<u32>,
    /// Corner indices, row by row.
    pub corners: Vec<u32>,
}

impl Rings {
    /// The rings of the corners whose welded positions are `corner_pos` (one per corner),
    /// with `count` positions.
    pub fn new(corner_pos: &[u32], count: usize) -> Self {
        let mut start = vec![0u32; count + 1];
        for &w in corner_pos {
            start[w as usize + 1] += 1;
        }
        for w in 0..count {
            start[w + 1] += start[w];
        }
        let mut fill = start.clone();
        let mut corners = vec![0u32; corner_pos.len()];
        for (c, &w) in corner_pos.iter().enumerate() {
            corners[fill[w as usize] as usize] = c as u32;
            fill[w as usize] += 1;
        }
        Self { start, corners }
    }

    /// The corners at position `w`.
    pub fn at(&self, w: usize) -> &[u32] {
        &self.corners[self.start[w] as usize..self.start[w + 1] as usize]
    }

    /// The most corners at one position.
    pub fn largest(&self) -> usize {
        self.start
            .windows(2)
            .map(|p| (p[1] - p[0]) as usize)
            .max()
            .unwrap_or(0)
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

    #[test]
    fn rings_list_the_corners_at_each_position() {
        let r = Rings::new(&[0, 1, 2, 2, 1, 3], 4);
        assert_eq!(r.at(0), &[0]);
        assert_eq!(r.at(1), &[1, 4]);
        assert_eq!(r.at(2), &[2, 3]);
        assert_eq!(r.at(3), &[5]);
        assert_eq!(r.largest(), 2);
    }
}
