//! What an MTL material gives the renderer.

use std::path::PathBuf;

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
    pub diffuse_texture: Option<PathBuf>,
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
        }
    }

    /// The diffuse colour, or the fallback.
    pub fn diffuse_or_fallback(&self) -> [f32; 3] {
        self.diffuse.unwrap_or(FALLBACK_DIFFUSE)
    }
}
