//! `mesh`: triangle meshes for toonvk, without any Vulkan.
//!
//! - [`vertex`]: the interleaved 9-float vertex (position 3, normal 3, texture coordinate 3)
//! - [`format`]: which reader a file needs (by content, then extension)
//! - [`obj`]: Wavefront OBJ + MTL loading, with errors and warnings that name file and line
//! - [`ply`], [`stl`], [`gltf`]: PLY, STL and glTF 2.0 / GLB, converted to OBJ's parsed form so
//!   that every format gets the same vertices, normals and material ranges (`assemble`)
//! - [`orient`]: the model's up axis (`--up +Z`)
//! - [`files`]: reading only regular files under a size cap; [`Limits`]
//! - [`material`]: what an MTL material gives the renderer
//! - [`weld`]: grouping vertices that share a position (UV seams, hard edges)
//! - [`normals`]: smooth, angle-weighted normals across welded positions
//! - [`curvature`]: principal curvatures, directions and their derivative (Rusinkiewicz 2004)
//! - [`feature_size`]: rtsc's feature size, from the same 500 vertices rtsc draws
//! - [`bounds`]: axis-aligned bounds and the bounding sphere the camera frames
//! - [`shapes`]: generated models (`builtin:NAME[:TRIANGLES]`)

#![forbid(unsafe_code)]

pub mod adjacency;
mod assemble;
pub mod bounds;
pub mod curvature;
pub mod error;
pub mod feature_size;
pub mod files;
pub mod format;
mod frames;
pub mod gltf;
mod gltf_bounds;
pub mod hash;
pub mod material;
pub mod normals;
pub mod obj;
pub mod orient;
pub mod ply;
mod runs;
pub mod shapes;
pub mod stl;
pub mod surface;
pub mod vertex;
pub mod weld;

pub use bounds::Bounds;
pub use error::MeshError;
pub use files::Limits;
pub use format::Format;
pub use material::Material;
pub use orient::Up;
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
    /// Where rtsc's feature-size draw lands ([`feature_size`]): for each vertex it draws from
    /// the file's vertex list, the index of a vertex in `vertices` at that position, or
    /// [`feature_size::UNUSED`] where no face uses it. Empty for a mesh with no file (the
    /// draw is then over `vertices`).
    pub feature_sample: Vec<u32>,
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
            feature_sample: Vec::new(),
        }
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// `parts` as one mesh: their vertices, faces and materials side by side (each part's
    /// material ranges kept), one bounding box; at most `max_triangles` in all.
    pub fn merge(parts: Vec<Mesh>, max_triangles: usize) -> Result<Mesh, MeshError> {
        let total: usize = parts.iter().map(Mesh::triangle_count).sum();
        if total > max_triangles {
            return Err(MeshError::Builtin(format!(
                "the scene's {} parts have {total} triangles: more than toonvk's limit of {max_triangles} (raise it with --max-triangles)",
                parts.len()
            )));
        }
        let mut out = Mesh {
            name: parts
                .iter()
                .map(|p| p.name.as_str())
                .collect::<Vec<_>>()
                .join(" + "),
            vertices: Vec::new(),
            indices: Vec::with_capacity(3 * total),
            materials: Vec::new(),
            ranges: Vec::new(),
            bounds: Bounds::of(std::iter::empty()),
            feature_sample: Vec::new(),
        };
        for p in parts {
            let vbase = out.vertices.len() as u32;
            let ibase = out.indices.len() as u32;
            let mbase = out.materials.len();
            out.indices.extend(p.indices.iter().map(|i| i + vbase));
            out.ranges.extend(p.ranges.iter().map(|r| MaterialRange {
                material: r.material + mbase,
                first: r.first + ibase,
                count: r.count,
            }));
            out.feature_sample.extend(p.feature_sample.iter().map(|&s| {
                if s == feature_size::UNUSED {
                    s
                } else {
                    s + vbase
                }
            }));
            out.vertices.extend(p.vertices);
            out.materials.extend(p.materials);
        }
        out.bounds = Bounds::of(
            out.indices
                .iter()
                .map(|&i| out.vertices[i as usize].position),
        );
        Ok(out)
    }

    /// Loads `source` with the default [`LoadOptions`]; warnings go to the log.
    pub fn load(source: &str) -> Result<Self, MeshError> {
        Self::load_with(source, &LoadOptions::default())
    }

    /// Loads `source`: a model file (OBJ, PLY, STL, glTF, GLB; [`format::detect`]), or
    /// `builtin:NAME[:TRIANGLES]`, turned so that `options.up` is +Y. Warnings about the
    /// files (bad MTL lines, dropped faces, missing textures) go to the log.
    pub fn load_with(source: &str, options: &LoadOptions) -> Result<Self, MeshError> {
        let mut mesh = match source.strip_prefix("builtin:") {
            Some(spec) => shapes::builtin(spec)?,
            None => {
                let loaded = load_file(std::path::Path::new(source), options)?;
                for w in &loaded.warnings {
                    log::warn!("{w}");
                }
                loaded.mesh
            }
        };
        mesh.reorient(options.up);
        Ok(mesh)
    }
}

/// Reads a model file in whichever format its content (then extension) says, with the
/// warnings about it. Not turned by [`LoadOptions::up`] ([`Mesh::load_with`] does that).
pub fn load_file(path: &std::path::Path, options: &LoadOptions) -> Result<obj::Loaded, MeshError> {
    let bytes = files::read_file(path, "model", options.limits.file_bytes)?;
    match format::detect(path, &bytes)? {
        Format::Obj => obj::load_bytes(path, bytes, options),
        Format::Ply => ply::load(path, &bytes, options),
        Format::Stl => stl::load(path, &bytes, options),
        Format::Gltf | Format::Glb => gltf::load(path, &bytes, options),
    }
}

/// How a model file is read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadOptions {
    /// Limits on file sizes, polygon sizes and triangle counts.
    pub limits: Limits,
    /// Where the file has neither normals nor smoothing groups: faces meeting at more than
    /// this angle (degrees) get separate normals (a hard edge); 180 smooths everything.
    pub crease_degrees: f32,
    /// The model's up axis, turned to +Y.
    pub up: Up,
}

/// Default [`LoadOptions::crease_degrees`].
pub const DEFAULT_CREASE_DEGREES: f32 = 60.0;

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            limits: Limits::default(),
            crease_degrees: DEFAULT_CREASE_DEGREES,
            up: Up::PosY,
        }
    }
}

/// The model rendered when none is given.
pub const DEFAULT_MODEL: &str = "builtin:blob";
