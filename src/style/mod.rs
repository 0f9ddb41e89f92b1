//! A style: every shading, texture and outline parameter of a picture, as a TOML file.
//!
//! Every key has a default (the `report` style's value), so a style file only lists what it
//! changes. Unknown keys, wrong types and out-of-range values are errors that name the key
//! and what is allowed. `builtin.rs` holds the built-in styles; `overrides.rs` applies
//! `--set key=value`.

mod bands;
mod builtin;
mod check;
pub mod color;
mod lighting;
mod line_kind;
mod lines;
mod models;
mod outline;
mod shading;
mod texture;

pub use color::{linear_to_srgb, srgb_to_linear};
mod overrides;
pub mod schema;

use serde::{Deserialize, Serialize};

pub use bands::{BandMode, Bands};
pub use builtin::{builtin, BUILTIN_STYLES};
pub use lighting::{Lighting, Terminator, MAX_LIGHTS};
pub use line_kind::{LineKind, LINE_KINDS};
pub use lines::{LineMethod, Lines};
pub use models::{Gooch, Mtoon, RampStop, Rim, Tf2, MAX_RAMP_STOPS};
pub use outline::{LineRasterization, Outline, OutlineMethod, WidthMode};
pub use overrides::{apply_set, load_style};
pub use shading::{Interpolation, ProvokingVertex, Shading, ShadingModel};
pub use texture::{PaletteMode, TextureStyle, MAX_PALETTE};

/// Which passes run (for the report's figure 13: outline only, model only, both).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Passes {
    /// The model pass (default true).
    pub model: bool,
    /// Samples per pixel of the passes' target, 1 to 64 (a power of two the device
    /// supports); 0 (the default) takes the device's default: 4 on GPUs, 1 on CPU devices.
    pub msaa: u32,
}

/// All parameters of a picture apart from the camera.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Style {
    /// Name (for labels).
    pub name: String,
    /// Model and interpolation.
    pub shading: Shading,
    /// Light terms, clamp and lights.
    pub lighting: Lighting,
    /// The report's terminator rim.
    pub terminator: Terminator,
    /// Cel bands.
    pub bands: Bands,
    /// View rim.
    pub rim: Rim,
    /// Gooch parameters.
    pub gooch: Gooch,
    /// TF2 parameters.
    pub tf2: Tf2,
    /// MToon parameters.
    pub mtoon: Mtoon,
    /// Textures.
    pub texture: TextureStyle,
    /// The outline pass.
    pub outline: Outline,
    /// Contours and suggestive contours.
    pub lines: Lines,
    /// Which passes run.
    pub passes: Passes,
    /// Background colour, linear RGB (default white).
    #[serde(deserialize_with = "color::rgb")]
    pub background: [f32; 3],
    /// Clear the background to alpha 0 (`--transparent`): outside the model and its lines
    /// the picture is transparent, edges keep their coverage as alpha (default false).
    pub transparent: bool,
}

impl Default for Passes {
    fn default() -> Self {
        Self {
            model: true,
            msaa: 0,
        }
    }
}

impl Default for Style {
    fn default() -> Self {
        Self {
            name: "report".into(),
            shading: Shading::default(),
            lighting: Lighting::default(),
            terminator: Terminator::default(),
            bands: Bands::default(),
            rim: Rim::default(),
            gooch: Gooch::default(),
            tf2: Tf2::default(),
            mtoon: Mtoon::default(),
            texture: TextureStyle::default(),
            outline: Outline::default(),
            lines: Lines::default(),
            passes: Passes::default(),
            background: [1.0; 3],
            transparent: false,
        }
    }
}

impl Style {
    /// The report's look: Phong + terminator rim + 4 bands + 5-px outlines.
    pub fn report() -> Self {
        Self::default()
    }

    /// Whether its frame needs a stencil buffer (the stencil outline).
    pub fn needs_stencil(&self) -> bool {
        self.outline.enabled && self.outline.method == OutlineMethod::Stencil
    }

    /// Checks ranges, section by section; the message names the key and what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        if self.passes.msaa != 0 && !(self.passes.msaa.is_power_of_two() && self.passes.msaa <= 64)
        {
            return Err(format!(
                "passes.msaa = {}: allowed 0 (the device's default), 1, 2, 4, 8, 16, 32, 64",
                self.passes.msaa
            ));
        }
        self.bands.check()?;
        self.shading.check()?;
        self.lighting.check()?;
        self.terminator.check()?;
        self.rim.check()?;
        self.gooch.check()?;
        self.tf2.check()?;
        self.mtoon.check()?;
        self.texture.check()?;
        self.outline.check()?;
        check::color("background", &self.background)?;
        self.lines.check()
    }
}
