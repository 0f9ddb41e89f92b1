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

// Mesh processing (no Vulkan), in crates/mesh: what the buffers below are filled with.
pub use mesh::adjacency::{face_adjacency, face_materials};
pub use mesh::surface::{surface_stream, SurfaceVertex, SURFACE_OFFSETS, SURFACE_STRIDE};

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
