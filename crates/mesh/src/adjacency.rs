//! Which faces share an edge (on welded positions, so UV seams are not borders), and each
//! face's material range: what the report's line method and the material boundaries read.

/// For each face, the faces across its edges (corner k to k+1), −1 on a border or a
/// non-manifold edge; computed on welded positions so UV seams are not borders. Uses the
/// corners around each welded vertex ([`crate::weld::Rings`]), no hash map.
pub fn face_adjacency(mesh: &crate::Mesh) -> Vec<i32> {
    let welded = crate::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
    let corner = |c: usize| welded.id[mesh.indices[c] as usize] as usize;
    let faces = mesh.indices.len() / 3;
    let corner_pos: Vec<u32> = mesh
        .indices
        .iter()
        .map(|&i| welded.id[i as usize])
        .collect();
    let rings = crate::weld::Rings::new(&corner_pos, welded.count);
    // Scanning the faces around a vertex per edge is quadratic in the vertex's valence:
    // where one vertex has hundreds of faces (a fan's centre, a hostile file), sort the
    // edges instead.
    if rings.largest() > crate::normals::MAX_RING {
        return adjacency_by_sorting(faces, corner);
    }
    let mut adjacency = vec![-1i32; 3 * faces];
    for f in 0..faces {
        for k in 0..3 {
            let (a, b) = (corner(3 * f + k), corner(3 * f + (k + 1) % 3));
            // The other faces around `a` that also have `b`: exactly one is a manifold edge.
            let mut found = None;
            let mut count = 0;
            for &o in rings.at(a) {
                let g = o as usize / 3;
                if g != f && (0..3).any(|l| corner(3 * g + l) == b) {
                    found = Some(g);
                    count += 1;
                }
            }
            if let (Some(g), 1) = (found, count) {
                adjacency[3 * f + k] = g as i32;
            }
        }
    }
    adjacency
}

/// For each face, the index of the material range it is drawn in (at least one entry).
pub fn face_materials(mesh: &crate::Mesh) -> Vec<u32> {
    let mut out = vec![0u32; mesh.triangle_count().max(1)];
    let n = out.len();
    for range in &mesh.ranges {
        let first = (range.first / 3) as usize;
        let last = ((range.first + range.count) / 3) as usize;
        for m in &mut out[first.min(n)..last.min(n)] {
            *m = range.material as u32;
        }
    }
    out
}

/// [`face_adjacency`] by sorting all edges by their welded end points: O(n log n) whatever
/// the valences.
fn adjacency_by_sorting(faces: usize, corner: impl Fn(usize) -> usize) -> Vec<i32> {
    let mut edges: Vec<(u32, u32, u32)> = (0..3 * faces)
        .map(|c| {
            let (a, b) = (corner(c), corner(c - c % 3 + (c + 1) % 3));
            (a.min(b) as u32, a.max(b) as u32, c as u32)
        })
        .collect();
    edges.sort_unstable();
    let mut adjacency = vec![-1i32; 3 * faces];
    let mut i = 0;
    while i < edges.len() {
        let mut j = i + 1;
        while j < edges.len() && edges[j].0 == edges[i].0 && edges[j].1 == edges[i].1 {
            j += 1;
        }
        // Exactly two corners on this edge, of different faces: a manifold edge.
        if j - i == 2 && edges[i].0 != edges[i].1 {
            let (c, d) = (edges[i].2 as usize, edges[i + 1].2 as usize);
            if c / 3 != d / 3 {
                adjacency[c] = (d / 3) as i32;
                adjacency[d] = (c / 3) as i32;
            }
        }
        i = j;
    }
    adjacency
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sorting fallback (for high valences) gives the same neighbours as the
    /// compressed-row scan, also on a mesh with borders (a torus cut open is not needed:
    /// the report-style cube of 24 vertices has welded seams).
    #[test]
    fn both_adjacency_methods_agree() {
        for source in ["builtin:blob:5000", "builtin:cube", "builtin:torus:2000"] {
            let mesh = crate::Mesh::load(source).unwrap();
            let welded = crate::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
            let corner = |c: usize| welded.id[mesh.indices[c] as usize] as usize;
            assert_eq!(
                face_adjacency(&mesh),
                adjacency_by_sorting(mesh.triangle_count(), corner),
                "{source}"
            );
        }
    }

    /// Each neighbour shares the edge's two welded end points, and the relation is
    /// symmetric; a closed generated model has no border.
    #[test]
    fn adjacency_is_symmetric_and_shares_edges() {
        let mesh = crate::Mesh::load("builtin:blob:5000").unwrap();
        let adj = face_adjacency(&mesh);
        let welded = crate::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
        let corners = |f: usize| -> Vec<u32> {
            (0..3)
                .map(|k| welded.id[mesh.indices[3 * f + k] as usize])
                .collect()
        };
        for f in 0..mesh.triangle_count() {
            for k in 0..3 {
                let g = adj[3 * f + k];
                assert!(g >= 0, "face {f} edge {k} has no neighbour");
                let g = g as usize;
                assert!(adj[3 * g..3 * g + 3].contains(&(f as i32)));
                let (a, b) = (corners(f)[k], corners(f)[(k + 1) % 3]);
                assert!(corners(g).contains(&a) && corners(g).contains(&b));
            }
        }
    }
}
