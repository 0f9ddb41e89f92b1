//! A mesh's vertex and index buffers on the GPU, with its per-material draw ranges.
//!
//! GL equivalent: a VAO with `GL_ARRAY_BUFFER` and `GL_ELEMENT_ARRAY_BUFFER` filled once by
//! `glBufferData` (the report: "the buffer only ever has to be calculated once per model").

use std::sync::Arc;

use vk_core::buffer::Buffer;
use vk_core::device::Device;
use vk_core::vk;

use crate::frame::MaterialConstants;

/// One `vkCmdDrawIndexed` with its material.
#[derive(Clone, Copy, Debug)]
pub struct DrawRange {
    /// First index.
    pub first: u32,
    /// Index count.
    pub count: u32,
    /// Push constants for the material.
    pub material: MaterialConstants,
}

/// Buffers and draw ranges of one mesh.
pub struct GpuMesh {
    /// Interleaved 9-float vertices.
    pub vertices: Buffer,
    /// 32-bit indices.
    pub indices: Buffer,
    /// Draws, one per material.
    pub ranges: Vec<DrawRange>,
    /// Bounds, for the camera.
    pub bounds: mesh::Bounds,
    /// Triangles in total.
    pub triangles: usize,
    /// Where it came from.
    pub name: String,
}

impl GpuMesh {
    /// Uploads `mesh` through staging buffers into device-local memory.
    pub fn upload(device: &Arc<Device>, mesh: &mesh::Mesh) -> crate::Result<Self> {
        let vertices = Buffer::with_data(
            device,
            "vertices",
            &mesh::vertex::as_bytes(&mesh.vertices),
            vk::BufferUsageFlags::VERTEX_BUFFER,
        )?;
        let index_bytes: Vec<u8> = mesh.indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        let indices = Buffer::with_data(
            device,
            "indices",
            &index_bytes,
            vk::BufferUsageFlags::INDEX_BUFFER,
        )?;
        let ranges = mesh
            .ranges
            .iter()
            .map(|r| DrawRange {
                first: r.first,
                count: r.count,
                material: MaterialConstants::from_material(&mesh.materials[r.material]),
            })
            .collect();
        Ok(Self {
            vertices,
            indices,
            ranges,
            bounds: mesh.bounds,
            triangles: mesh.triangle_count(),
            name: mesh.name.clone(),
        })
    }
}
