//! The part of a mesh on the GPU that changes with the model only: vertex, index, surface
//! and adjacency buffers, uploaded once per model (a style change, a sheet tile or a
//! turntable frame reuses them).
//!
//! GL equivalent: a VAO with `GL_ARRAY_BUFFER` and `GL_ELEMENT_ARRAY_BUFFER` filled once by
//! `glBufferData` (the report: "the buffer only ever has to be calculated once per model").

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use vk_core::buffer::Buffer;
use vk_core::device::Device;
use vk_core::vk;

use crate::{Error, Result};

/// Bytes per vertex of the surface stream (binding 1): smoothed normal 3, first principal
/// direction 3, principal curvatures 2, curvature derivative 4 (floats).
pub const SURFACE_STRIDE: u32 = 12 * 4;

/// One vertex of the surface stream (binding 1), as the shaders read it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct SurfaceVertex {
    /// Smoothed normal (welded across hard edges).
    pub normal: [f32; 3],
    /// First principal direction.
    pub pdir1: [f32; 3],
    /// Principal curvatures k1, k2.
    pub k: [f32; 2],
    /// The curvature derivative tensor.
    pub dcurv: [f32; 4],
}

/// The surface stream of `mesh` (binding 1), for lines and the inverted hull, and the
/// feature size.
pub fn surface_stream(mesh: &mesh::Mesh) -> (Vec<SurfaceVertex>, f32) {
    let c = mesh::curvature::compute_with(&mesh.vertices, &mesh.indices, &mesh.feature_sample);
    let out = c
        .vertices
        .iter()
        .map(|v| SurfaceVertex {
            normal: v.normal.to_array(),
            pdir1: v.pdir1.to_array(),
            k: [v.k1, v.k2],
            dcurv: v.dcurv,
        })
        .collect();
    (out, c.feature_size)
}

/// For each face, the faces across its edges (corner k to k+1), −1 on a border or a
/// non-manifold edge; computed on welded positions so UV seams are not borders. Uses the
/// corners around each welded vertex ([`mesh::weld::Rings`]), no hash map.
pub fn face_adjacency(mesh: &mesh::Mesh) -> Vec<i32> {
    let welded = mesh::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
    let corner = |c: usize| welded.id[mesh.indices[c] as usize] as usize;
    let faces = mesh.indices.len() / 3;
    let corner_pos: Vec<u32> = mesh
        .indices
        .iter()
        .map(|&i| welded.id[i as usize])
        .collect();
    let rings = mesh::weld::Rings::new(&corner_pos, welded.count);
    // Scanning the faces around a vertex per edge is quadratic in the vertex's valence:
    // where one vertex has hundreds of faces (a fan's centre, a hostile file), sort the
    // edges instead.
    if rings.largest() > mesh::normals::MAX_RING {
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
pub fn face_materials(mesh: &mesh::Mesh) -> Vec<u32> {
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

/// Refuses a mesh whose storage buffers one descriptor could not cover on `device`
/// (`maxStorageBufferRange`, 128 MiB on lavapipe), naming the buffer and the limit.
fn check_buffer_limits(device: &Device, mesh: &mesh::Mesh) -> Result<()> {
    let limit = device.info().max_storage_buffer_range as u64;
    let faces = mesh.triangle_count() as u64;
    let vertices = mesh.vertices.len() as u64;
    for (name, bytes) in [
        (
            "vertex",
            vertices * std::mem::size_of::<mesh::Vertex>() as u64,
        ),
        ("surface", vertices * SURFACE_STRIDE as u64),
        ("index", faces * 12),
        ("adjacency", faces * 12),
        ("face materials", faces * 4),
    ] {
        if bytes > limit {
            return Err(Error::Invalid(format!(
                "{}: {} triangles and {} vertices need a {bytes}-byte {name} storage buffer, more than {}'s maxStorageBufferRange ({limit} bytes); use a smaller model",
                mesh.name,
                faces,
                vertices,
                device.info().name
            )));
        }
    }
    Ok(())
}

/// Geometry uploads so far in this process (what tests count: a style change must not add
/// one).
pub fn uploads() -> u64 {
    UPLOADS.load(Ordering::Relaxed)
}

static UPLOADS: AtomicU64 = AtomicU64::new(0);

/// The buffers and facts of one model that do not depend on the style.
pub struct GpuGeometry {
    /// Interleaved 9-float vertices.
    pub vertices: Buffer,
    /// 32-bit indices.
    pub indices: Buffer,
    /// Surface stream: smoothed normals, principal directions, curvatures, derivatives.
    pub surface: Buffer,
    /// For each face, the faces across its three edges (−1: none), for the report's line
    /// method.
    pub adjacency: Buffer,
    /// Per face, its material (the index of its draw range): material boundaries.
    pub face_materials: Buffer,
    /// Whether every edge has exactly two faces (no border, manifold): seen from outside,
    /// its back faces never show.
    pub closed: bool,
    /// rtsc's feature size (line thresholds are divided by its square).
    pub feature_size: f32,
    /// Unique in the process: passes that keep per-mesh state (the line buffers) tell
    /// meshes apart by it.
    pub uid: u64,
    /// Bounds, for the camera.
    pub bounds: mesh::Bounds,
    /// Triangles in total.
    pub triangles: usize,
    /// Vertices in total (the vertex and surface streams' length).
    pub vertex_count: usize,
    /// Where it came from.
    pub name: String,
}

impl GpuGeometry {
    /// Uploads `mesh`'s buffers, computing curvature and face adjacency.
    pub fn upload(device: &Arc<Device>, mesh: &mesh::Mesh) -> Result<Arc<Self>> {
        check_buffer_limits(device, mesh)?;
        let vertices = Buffer::with_data(
            device,
            "vertices",
            mesh::vertex::as_bytes(&mesh.vertices),
            vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        let indices = Buffer::with_data(
            device,
            "indices",
            bytemuck::cast_slice(&mesh.indices),
            vk::BufferUsageFlags::INDEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        let (surface_data, feature_size) = surface_stream(mesh);
        let surface = Buffer::with_data(
            device,
            "surface",
            bytemuck::cast_slice(&surface_data),
            vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        let adjacency_faces = face_adjacency(mesh);
        let closed = adjacency_faces.iter().all(|&g| g >= 0);
        let adjacency = Buffer::with_data(
            device,
            "adjacency",
            bytemuck::cast_slice(&adjacency_faces),
            vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        let face_materials = Buffer::with_data(
            device,
            "face materials",
            bytemuck::cast_slice(&face_materials(mesh)),
            vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        static NEXT_UID: AtomicU64 = AtomicU64::new(1);
        UPLOADS.fetch_add(1, Ordering::Relaxed);
        Ok(Arc::new(Self {
            vertices,
            indices,
            surface,
            adjacency,
            face_materials,
            closed,
            feature_size,
            uid: NEXT_UID.fetch_add(1, Ordering::Relaxed),
            bounds: mesh.bounds,
            triangles: mesh.triangle_count(),
            vertex_count: mesh.vertices.len(),
            name: mesh.name.clone(),
        }))
    }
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
            let mesh = mesh::Mesh::load(source).unwrap();
            let welded = mesh::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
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
        let mesh = mesh::Mesh::load("builtin:blob:5000").unwrap();
        let adj = face_adjacency(&mesh);
        let welded = mesh::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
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
