//! What an MTL material gives the renderer.

use std::path::PathBuf;
use std::sync::Arc;

/// Diffuse colour used where a model has no material (or its MTL is missing).
pub const FALLBACK_DIFFUSE: [f32; 3] = [0.8, 0.8, 0.8];

/// A material: colours as in the MTL (`None` where the MTL does not say).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// `newmtl` name.
    pub name: String,
    /// `Kd`.
    pub diffuse: Option<[f32; 3]>,
    /// `Ks`.
    pub specular: Option<[f32; 3]>,
    /// `Ns`.
    pub shininess: Option<f32>,
    /// `map_Kd`, resolved against the MTL's folder; `None` if absent or missing on disk.
    /// For a texture inside the model file (glTF, GLB) a name for messages
    /// (`model.glb#image0`), with the bytes in `texture_bytes`.
    pub diffuse_texture: Option<PathBuf>,
    /// The encoded image (PNG, JPEG) when it is stored inside the model file.
    pub texture_bytes: Option<Arc<[u8]>>,
}

impl Material {
    /// A material with only a diffuse colour.
    pub fn colored(name: &str, diffuse: [f32; 3]) -> Self {
        Self {
            name: name.to_owned(),
            diffuse: Some(diffuse),
            specular: None,
            shininess: None,
            diffuse_texture: None,
            texture_bytes: None,
        }
    }

    /// The material of faces that have none: the fallback colour.
    pub fn none() -> Self {
        Self {
            name: "(no material)".to_owned(),
            diffuse: None,
            specular: None,
            shininess: None,
            diffuse_texture: None,
            texture_bytes: None,
        }
    }

    /// The diffuse colour, or the fallback.
    pub fn diffuse_or_fallback(&self) -> [f32; 3] {
        self.diffuse.unwrap_or(FALLBACK_DIFFUSE)
    }
}
