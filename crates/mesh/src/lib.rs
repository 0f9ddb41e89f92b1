//! `mesh`: triangle meshes for toonvk, without any Vulkan.
//!
//! - [`vertex`]: the interleaved 9-float vertex (position 3, normal 3, texture coordinate 3)
//! - [`obj`]: Wavefront OBJ + MTL loading through tobj, with errors that name file and line
//! - [`material`]: what an MTL material gives the renderer
//! - [`weld`]: grouping vertices that share a position (UV seams, hard edges)
//! - [`normals`]: smooth, angle-weighted normals across welded positions
//! - [`curvature`]: principal curvatures, directions and their derivative (Rusinkiewicz 2004)
//! - [`bounds`]: axis-aligned bounds and the bounding sphere the camera frames
//! - [`shapes`]: generated models (`builtin:NAME[:TRIANGLES]`)

pub mod bounds;
pub mod curvature;
pub mod error;
pub mod material;
pub mod normals;
pub mod obj;
pub mod shapes;
pub mod vertex;
pub mod weld;

pub use bounds::Bounds;
pub use error::MeshError;
pub use material::Material;
pub use vertex::Vertex;

/// A run of indices drawn with one material.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MaterialRange {
    /// Index into [`Mesh::materials`].
    pub material: usize,
    /// First index in [`Mesh::indices`].
    pub first: u32,
    /// Number of indices (a multiple of 3).
    pub count: u32,
}

/// An indexed triangle mesh with per-material index ranges.
#[derive(Clone, Debug)]
pub struct Mesh {
    /// Where it came from (file path or `builtin:…`).
    pub name: String,
    /// Interleaved vertices.
    pub vertices: Vec<Vertex>,
    /// Triangle list, three indices per triangle, grouped by material.
    pub indices: Vec<u32>,
    /// Materials referenced by `ranges`.
    pub materials: Vec<Material>,
    /// Index ranges, one per material that has faces, in index order.
    pub ranges: Vec<MaterialRange>,
    /// Bounds of the vertices.
    pub bounds: Bounds,
}

impl Mesh {
    /// Builds a mesh with one material from vertices and indices.
    pub fn single(
        name: impl Into<String>,
        vertices: Vec<Vertex>,
        indices: Vec<u32>,
        material: Material,
    ) -> Self {
        let count = indices.len() as u32;
        let bounds = Bounds::of(vertices.iter().map(|v| v.position));
        Self {
            name: name.into(),
            vertices,
            indices,
            materials: vec![material],
            ranges: vec![MaterialRange {
                material: 0,
                first: 0,
                count,
            }],
            bounds,
        }
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Loads `source`: a path to an OBJ file, or `builtin:NAME[:TRIANGLES]`.
    pub fn load(source: &str) -> Result<Self, MeshError> {
        match source.strip_prefix("builtin:") {
            Some(spec) => shapes::builtin(spec),
            None => obj::load_obj(std::path::Path::new(source)),
        }
    }
}

/// The model rendered when none is given.
pub const DEFAULT_MODEL: &str = "builtin:blob";
