//! `[shading]`: the shading model, normal interpolation, base colour, crease angle.

use serde::{Deserialize, Serialize};

use super::check::{color, range};
use super::color;

/// How the lit colour is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShadingModel {
    /// The report: ambient + diffuse + Blinn-Phong specular (+ terminator rim), banded.
    Phong,
    /// Gooch et al. 1998: cool-to-warm tones from n·l.
    Gooch,
    /// Mitchell et al. 2007 (Team Fortress 2): half-Lambert through a warp ramp.
    Tf2,
    /// MToon: a lit and a shade colour blended by a shifted, softened n·l.
    Mtoon,
    /// No lighting: the base colour (white for `ink`).
    Unlit,
    /// A debugging view: the view-space normal as a colour (x right → red, y up → green,
    /// z toward the eye → blue), unlit.
    Normals,
}

/// How normals are interpolated across a triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Interpolation {
    /// Per fragment (smooth).
    Smooth,
    /// One normal per face, the provoking vertex's (GL: `glShadeModel(GL_FLAT)`): the
    /// report's jagged low-poly look.
    Flat,
}

/// Which vertex of a triangle gives its `flat` inputs (the flat normal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ProvokingVertex {
    /// The first: Vulkan's rule.
    First,
    /// The last: GL's default (`GL_LAST_VERTEX_CONVENTION`), through VK_EXT_provoking_vertex.
    Last,
}

/// Model and interpolation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Shading {
    /// `phong` | `gooch` | `tf2` | `mtoon` | `unlit` (default `phong`).
    pub model: ShadingModel,
    /// `smooth` | `flat` (default `smooth`).
    pub interpolation: Interpolation,
    /// Base colour for `unlit` and for models without material colours; `None` uses Kd.
    #[serde(deserialize_with = "color::opt_rgb")]
    pub base_color: Option<[f32; 3]>,
    /// Where a model file has neither normals nor smoothing groups, faces meeting at more
    /// than this angle (degrees) get a hard edge; 180 smooths everything (default 60).
    /// The inverted hull and the lines keep fully smoothed normals.
    pub crease_angle: f32,
    /// Draw and light both sides of open meshes, so that their inside shows (default
    /// true; GL: `glDisable(GL_CULL_FACE)`). `false` draws front faces only
    /// (`glEnable(GL_CULL_FACE); glCullFace(GL_BACK)`, as glmark2 and most viewers do):
    /// cheaper where a model is open, but what shows through its holes is gone.
    pub two_sided: bool,
    /// `first` | `last`: the vertex whose normal a `flat` face takes (default `first`,
    /// Vulkan's; `last` is GL's, on devices with VK_EXT_provoking_vertex).
    pub provoking_vertex: ProvokingVertex,
}

impl Default for Shading {
    fn default() -> Self {
        Self {
            model: ShadingModel::Phong,
            interpolation: Interpolation::Smooth,
            base_color: None,
            crease_angle: mesh::DEFAULT_CREASE_DEGREES,
            two_sided: true,
            provoking_vertex: ProvokingVertex::First,
        }
    }
}

impl Shading {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        range("shading.crease_angle", self.crease_angle, 0.0, 180.0)?;
        if let Some(c) = &self.base_color {
            color("shading.base_color", c)?;
        }
        Ok(())
    }
}
