//! Which varyings the model pass's two stages carry: the interface variant of a
//! [`ModelVariant`], one of the 16 that `build.rs` compiles of `glsl/model.vert` and
//! `glsl/model.frag`.
//!
//! Specialization constants remove code but not a stage's inputs: a fragment input that
//! no live code reads is still declared, and a CPU rasterizer (lavapipe) sets up and
//! interpolates every declared input of every fragment. The `ink` style's unlit model
//! pass carried 15 floats of varyings and read none; on the skull at 1280×720 that was
//! about a third of its model pass. So the stages come in variants that declare only what
//! the style reads. (GL 3: `glLinkProgram` of one program; which varyings a driver drops
//! is up to the driver.)

use super::ModelVariant;
use crate::style::ShadingModel;

/// The varyings of one interface variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ModelInterface {
    /// `HAS_SURFACE`: the view-space position and normal (lighting, rims, the normals view).
    pub surface: bool,
    /// `HAS_FLAT`: the normal without interpolation (flat shading).
    pub flat: bool,
    /// `HAS_UV`: the texture coordinate.
    pub uv: bool,
    /// `HAS_LINES`: the per-vertex line quantities of the band line method.
    pub lines: bool,
}

impl ModelInterface {
    /// The interface `variant` reads.
    pub fn of(variant: &ModelVariant) -> Self {
        Self {
            surface: variant.shading != ShadingModel::Unlit || variant.rim,
            flat: variant.flat,
            uv: variant.texture,
            lines: variant.band_contours || variant.band_suggestive,
        }
    }

    /// The index of its compiled stages in `shaders::MODEL_*_VARIANTS` (bit k: the k-th
    /// switch of `build.rs`'s `MODEL_INTERFACE`).
    pub fn bits(&self) -> usize {
        self.surface as usize
            | (self.flat as usize) << 1
            | (self.uv as usize) << 2
            | (self.lines as usize) << 3
    }

    /// The varyings by name, for printing.
    pub fn names(&self) -> Vec<&'static str> {
        [
            (self.surface, "position, normal"),
            (self.flat, "flat normal"),
            (self.uv, "uv"),
            (self.lines, "line quantities"),
        ]
        .into_iter()
        .filter_map(|(on, n)| on.then_some(n))
        .collect()
    }

    /// The vertex stage's SPIR-V.
    pub fn vertex_spirv(&self) -> &'static [u8] {
        crate::shaders::MODEL_VERT_VARIANTS[self.bits()]
    }

    /// The fragment stage's SPIR-V.
    pub fn fragment_spirv(&self) -> &'static [u8] {
        crate::shaders::MODEL_FRAG_VARIANTS[self.bits()]
    }
}
