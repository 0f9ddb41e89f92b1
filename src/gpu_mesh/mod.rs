//! A mesh on the GPU, split by what changes together: [`geometry`] (buffers, curvature,
//! adjacency: the model) and [`materials`] (textures, palette, descriptor sets: the style).
//! Line buffers, sized from the mesh, belong to the lines pass.

pub mod geometry;
pub mod materials;

use std::sync::Arc;

use vk_core::device::Device;

pub use geometry::{face_adjacency, surface_stream, GpuGeometry, SurfaceVertex, SURFACE_STRIDE};
pub use materials::GpuMaterials;

use crate::style::TextureStyle;
use crate::Result;

/// One `vkCmdDrawIndexed` with its material.
#[derive(Clone, Debug)]
pub struct DrawRange {
    /// First index.
    pub first: u32,
    /// Index count.
    pub count: u32,
    /// Index into [`GpuMaterials::materials`].
    pub material: usize,
    /// Whether the material has a texture.
    pub textured: bool,
    /// Set 1 for this draw.
    pub set: vk_core::descriptors::DescriptorSet,
}

/// A mesh on the GPU: its geometry (shared, uploaded once per model) and its materials
/// (made for one texture style). Its geometry's fields read through it (`Deref`):
/// `mesh.vertices`, `mesh.bounds`.
pub struct GpuMesh {
    /// Buffers that change with the model only.
    pub geometry: Arc<GpuGeometry>,
    /// Textures, palette and sets that change with the style.
    pub materials: GpuMaterials,
}

impl std::ops::Deref for GpuMesh {
    type Target = GpuGeometry;
    fn deref(&self) -> &GpuGeometry {
        &self.geometry
    }
}

impl GpuMesh {
    /// Uploads `mesh`: its geometry, and its materials for `style`.
    pub fn upload(device: &Arc<Device>, mesh: &mesh::Mesh, style: &TextureStyle) -> Result<Self> {
        Ok(Self {
            geometry: GpuGeometry::upload(device, mesh)?,
            materials: GpuMaterials::upload(device, mesh, style)?,
        })
    }

    /// The same geometry with materials for `style` (textures and palette made again only
    /// when the texture style changed): what a style change, a sheet tile or another
    /// style's frame needs.
    pub fn restyle(
        &self,
        device: &Arc<Device>,
        mesh: &mesh::Mesh,
        style: &TextureStyle,
    ) -> Result<Self> {
        Ok(Self {
            geometry: self.geometry.clone(),
            materials: GpuMaterials::upload(device, mesh, style)?,
        })
    }

    /// Draws, one per material.
    pub fn ranges(&self) -> &[DrawRange] {
        &self.materials.ranges
    }

    /// The texture palette (sRGB), empty when off.
    pub fn palette(&self) -> &[[f32; 3]] {
        &self.materials.palette
    }

    /// The mesh's materials.
    pub fn mesh_materials(&self) -> &[mesh::Material] {
        &self.materials.materials
    }
}
