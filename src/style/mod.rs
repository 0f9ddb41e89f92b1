//! A style: every shading, texture and outline parameter of a picture, as a TOML file.
//!
//! Every key has a default (the `report` style's value), so a style file only lists what it
//! changes. Unknown keys, wrong types and out-of-range values are errors that name the key
//! and what is allowed. `builtin.rs` holds the built-in styles; `overrides.rs` applies
//! `--set key=value`.

mod builtin;
pub mod color;
mod overrides;

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

pub use builtin::{builtin, BUILTIN_STYLES};
pub use overrides::{apply_set, load_style};

use crate::light::Light;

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

/// How lighting is quantised into bands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BandMode {
    /// `count` levels spread evenly from the clamp's low to its high value.
    Even,
    /// The report's formula, per channel: floor(c·n)/n.
    Report,
}

/// Where a texture palette comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PaletteMode {
    /// No palette.
    None,
    /// `size` colours by k-means over the texture's texels.
    Kmeans,
    /// `size` colours by median cut.
    MedianCut,
    /// The colours listed in `colors`.
    List,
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
}

/// Light terms of the Phong model, and the clamp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Lighting {
    /// Ambient light, linear RGB (default 0.2 grey).
    #[serde(deserialize_with = "color::rgb")]
    pub ambient: [f32; 3],
    /// Specular light colour (default 0.15 grey).
    #[serde(deserialize_with = "color::rgb")]
    pub specular: [f32; 3],
    /// Blinn-Phong exponent (default 0.5, the report's).
    pub shininess: f32,
    /// Use the MTL's `Ns` where a material has one (default false: the report used 0.5).
    pub material_shininess: bool,
    /// "Reduce extreme light and dark values": lighting is clamped into [low, high]
    /// before banding (default [0.15, 1.0]).
    pub clamp: [f32; 2],
    /// Lights; `--light` replaces the list (default: one directional light).
    pub lights: Vec<Light>,
}

/// The report's rim: grey added where 0 < n·l < 0.16.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Terminator {
    /// On (default true).
    pub enabled: bool,
    /// Lower n·l bound, exclusive (default 0).
    pub low: f32,
    /// Upper n·l bound, exclusive (default 0.16).
    pub high: f32,
    /// Grey added (default 0.4).
    pub amount: f32,
}

/// Cel bands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Bands {
    /// Number of bands, 0 = smooth (default 4).
    pub count: u32,
    /// `even` | `report` (default `even`).
    pub mode: BandMode,
    /// Smooth band edges over one pixel with `fwidth` (default true).
    pub antialias: bool,
}

/// View rim (Fresnel form), optionally masked by the light and biased upward (TF2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Rim {
    /// On (default false).
    pub enabled: bool,
    /// Colour added, linear RGB (default white).
    #[serde(deserialize_with = "color::rgb")]
    pub color: [f32; 3],
    /// `pow(saturate(1 − n·v + lift), power)`: power (default 4).
    pub power: f32,
    /// Lift (default 0).
    pub lift: f32,
    /// 0..1: how much the rim is limited to the lit side (default 0).
    pub light_mask: f32,
    /// 0..1: how much the rim is limited to upward-facing surfaces, TF2's (n·up) (default 0).
    pub up_bias: f32,
}

/// Gooch cool-to-warm shading: k_cool = (0,0,b) + α·Kd, k_warm = (y,y,0) + β·Kd.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Gooch {
    /// b (default 0.4).
    pub blue: f32,
    /// y (default 0.4).
    pub yellow: f32,
    /// α (default 0.2).
    pub alpha: f32,
    /// β (default 0.6).
    pub beta: f32,
}

/// One stop of a warp ramp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RampStop {
    /// Position on the ramp, 0..1.
    pub at: f32,
    /// Colour there, linear RGB.
    #[serde(deserialize_with = "color::rgb")]
    pub color: [f32; 3],
}

/// TF2: half-Lambert (α·n·l + β)^γ looked up in a warp ramp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Tf2 {
    /// α (default 0.5).
    pub alpha: f32,
    /// β (default 0.5).
    pub beta: f32,
    /// γ (default 1).
    pub gamma: f32,
    /// Ramp stops (2 to 8), used unless `ramp_image` is given.
    pub ramp: Vec<RampStop>,
    /// A ramp image: its middle row, left (dark) to right (lit), sampled into 8 stops.
    pub ramp_image: Option<PathBuf>,
}

/// MToon's lit/shade pair.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Mtoon {
    /// Shade colour, multiplied by the base colour (default (0.55, 0.4, 0.55)).
    #[serde(deserialize_with = "color::rgb")]
    pub shade_color: [f32; 3],
    /// Shift of the shade boundary, −1..1 (default 0).
    pub shift: f32,
    /// Toony: 0 = soft Lambert, 1 = a hard edge (default 0.9).
    pub toony: f32,
}

/// Textures and what happens to their colours.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TextureStyle {
    /// Sample the MTL's `map_Kd` (or `file`) (default true).
    pub enabled: bool,
    /// A replacement image for every material (`--texture`).
    pub file: Option<PathBuf>,
    /// Per-channel cel levels of the texture colour, 0 = off (default 0).
    pub levels: u32,
    /// `none` | `kmeans` | `median-cut` | `list` (default `none`).
    pub palette: PaletteMode,
    /// Colours extracted for `kmeans` and `median-cut`, 2..16 (default 6).
    pub palette_size: u32,
    /// Colours for `list` (sRGB 0..1), 1..16.
    #[serde(deserialize_with = "color::rgb_list")]
    pub colors: Vec<[f32; 3]>,
}

/// The outline pass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Outline {
    /// On (default true).
    pub enabled: bool,
    /// `lines` (the report's back-face wide lines) | `hull` (inverted hull) (default `lines`).
    pub method: OutlineMethod,
    /// `px` | `world` (default `px`). In `world` mode the width is `width` pixels at the
    /// distance that fits the model, and scales as 1/distance from there.
    pub width_mode: WidthMode,
    /// Line width in pixels (default 5).
    pub width: f32,
    /// Colour, linear RGBA (default black).
    #[serde(deserialize_with = "color::rgba")]
    pub color: [f32; 4],
    /// Depth bias constant factor (default 8; with the slope factor this removes the
    /// report's interior z-fighting lines, see `tests/outlines.rs`).
    pub depth_bias_constant: f32,
    /// Depth bias slope factor (default 4).
    pub depth_bias_slope: f32,
}

/// How view-dependent lines are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LineMethod {
    /// A band around each zero set in the model pass's fragment shader, normalised by
    /// `fwidth` so its width is constant in pixels.
    Band,
    /// Segments extracted per face in a compute shader (exact zero crossings and trimming),
    /// drawn as screen-aligned quads against the depth-biased surface, as rtsc draws them.
    Segments,
    /// The report's method: per-face n·v compared with the neighbouring faces.
    Report,
}

/// How the outline is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OutlineMethod {
    /// The report's: every back face as wide lines.
    Lines,
    /// An inverted hull: back faces pushed out along smoothed normals, filled.
    Hull,
}

/// Whether the outline width is in pixels or in model units.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WidthMode {
    /// Constant on screen at any distance.
    Px,
    /// Fixed in model units: a far model gets thinner lines.
    World,
}

/// Contours and suggestive contours (DeCarlo et al. 2003, with rtsc's tests and defaults).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Lines {
    /// Contours, n·v = 0 (default false).
    pub contours: bool,
    /// Suggestive contours, κ_r = 0 with D_w κ_r · tanθ above the threshold (default false).
    pub suggestive: bool,
    /// `band` | `segments` | `report` (default `band`).
    pub method: LineMethod,
    /// Line width in pixels (default 2.5, rtsc's).
    pub width: f32,
    /// Colour, linear RGB (default black).
    #[serde(deserialize_with = "color::rgb")]
    pub color: [f32; 3],
    /// Suggestive-contour threshold on fs²·D_w κ_r·tanθ (default 0.01, rtsc's).
    pub threshold: f32,
    /// Fade: alpha = s / (s + fade·cosθ) with s the amount above the threshold (default
    /// 0.03, rtsc's; 0 = no fade).
    pub fade: f32,
    /// The report's method: a face is a suggestive contour when its n·v is below this
    /// fraction of its neighbours' mean (default 0.5).
    pub report_ratio: f32,
    /// Draw hidden lines faintly, through the surface (default false).
    pub hidden: bool,
    /// Colour of hidden lines (default light grey).
    #[serde(deserialize_with = "color::rgb")]
    pub hidden_color: [f32; 3],
}

impl Default for Lines {
    fn default() -> Self {
        Self {
            contours: false,
            suggestive: false,
            method: LineMethod::Band,
            width: 2.5,
            color: [0.0; 3],
            threshold: 0.01,
            fade: 0.03,
            report_ratio: 0.5,
            hidden: false,
            hidden_color: [0.6; 3],
        }
    }
}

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

impl Default for Shading {
    fn default() -> Self {
        Self {
            model: ShadingModel::Phong,
            interpolation: Interpolation::Smooth,
            base_color: None,
            crease_angle: mesh::DEFAULT_CREASE_DEGREES,
        }
    }
}

impl Default for Lighting {
    fn default() -> Self {
        Self {
            ambient: [0.2; 3],
            specular: [0.15; 3],
            shininess: 0.5,
            material_shininess: false,
            clamp: [0.15, 1.0],
            lights: vec![Light::default()],
        }
    }
}

impl Default for Terminator {
    fn default() -> Self {
        Self {
            enabled: true,
            low: 0.0,
            high: 0.16,
            amount: 0.4,
        }
    }
}

impl Default for Bands {
    fn default() -> Self {
        Self {
            count: 4,
            mode: BandMode::Even,
            antialias: true,
        }
    }
}

impl Default for Rim {
    fn default() -> Self {
        Self {
            enabled: false,
            color: [1.0; 3],
            power: 4.0,
            lift: 0.0,
            light_mask: 0.0,
            up_bias: 0.0,
        }
    }
}

impl Default for Gooch {
    fn default() -> Self {
        Self {
            blue: 0.4,
            yellow: 0.4,
            alpha: 0.2,
            beta: 0.6,
        }
    }
}

impl Default for Tf2 {
    fn default() -> Self {
        Self {
            alpha: 0.5,
            beta: 0.5,
            gamma: 1.0,
            ramp: vec![
                RampStop {
                    at: 0.0,
                    color: [0.18, 0.16, 0.2],
                },
                RampStop {
                    at: 0.45,
                    color: [0.45, 0.33, 0.3],
                },
                RampStop {
                    at: 0.55,
                    color: [0.75, 0.7, 0.68],
                },
                RampStop {
                    at: 1.0,
                    color: [1.0, 1.0, 1.0],
                },
            ],
            ramp_image: None,
        }
    }
}

impl Default for Mtoon {
    fn default() -> Self {
        Self {
            shade_color: [0.55, 0.4, 0.55],
            shift: 0.0,
            toony: 0.9,
        }
    }
}

impl Default for TextureStyle {
    fn default() -> Self {
        Self {
            enabled: true,
            file: None,
            levels: 0,
            palette: PaletteMode::None,
            palette_size: 6,
            colors: Vec::new(),
        }
    }
}

impl Default for Outline {
    fn default() -> Self {
        Self {
            enabled: true,
            method: OutlineMethod::Lines,
            width_mode: WidthMode::Px,
            width: 5.0,
            color: [0.0, 0.0, 0.0, 1.0],
            depth_bias_constant: 8.0,
            depth_bias_slope: 4.0,
        }
    }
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

/// An sRGB-encoded component (0 to 1) as linear light: what colour pickers, images and
/// `--background` give, in the space the shaders compute in.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light (0 to 1) as an sRGB-encoded component: the inverse of [`srgb_to_linear`].
pub fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Most lights a style may have.
pub const MAX_LIGHTS: usize = 4;
/// Most palette colours.
pub const MAX_PALETTE: usize = 16;
/// Most ramp stops.
pub const MAX_RAMP_STOPS: usize = 8;

impl Style {
    /// The report's look: Phong + terminator rim + 4 bands + 5-px outlines.
    pub fn report() -> Self {
        Self::default()
    }

    /// Reads the files the style names that are turned into parameters (the TF2 ramp
    /// image becomes 8 ramp stops).
    pub fn resolve_files(&mut self) -> Result<(), String> {
        if let Some(path) = &self.tf2.ramp_image {
            let img =
                crate::images::load_image(path).map_err(|e| format!("tf2.ramp_image: {e}"))?;
            let row = img.height / 2;
            let n = MAX_RAMP_STOPS as u32;
            self.tf2.ramp = (0..n)
                .map(|i| {
                    let x = ((i as f32 + 0.5) / n as f32 * img.width as f32) as u32;
                    let p =
                        &img.pixels[((row * img.width + x.min(img.width - 1)) * 4) as usize..][..3];
                    // Ramp images are sRGB-encoded; stops are linear.
                    let lin = |c: u8| srgb_to_linear(c as f32 / 255.0);
                    RampStop {
                        at: i as f32 / (n - 1) as f32,
                        color: [lin(p[0]), lin(p[1]), lin(p[2])],
                    }
                })
                .collect();
        }
        Ok(())
    }

    /// Checks ranges; the message names the key and what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        fn range(key: &str, v: f32, lo: f32, hi: f32) -> Result<(), String> {
            if v.is_finite() && (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(format!("{key} = {v}: allowed {lo} to {hi}"))
            }
        }
        fn color(key: &str, c: &[f32]) -> Result<(), String> {
            for &v in c {
                range(key, v, 0.0, 16.0)?;
            }
            Ok(())
        }
        if self.passes.msaa != 0 && !(self.passes.msaa.is_power_of_two() && self.passes.msaa <= 64)
        {
            return Err(format!(
                "passes.msaa = {}: allowed 0 (the device's default), 1, 2, 4, 8, 16, 32, 64",
                self.passes.msaa
            ));
        }
        if self.bands.count > 64 {
            return Err(format!(
                "bands.count = {}: allowed 0 (off) to 64",
                self.bands.count
            ));
        }
        range(
            "shading.crease_angle",
            self.shading.crease_angle,
            0.0,
            180.0,
        )?;
        let [lo, hi] = self.lighting.clamp;
        range("lighting.clamp[0]", lo, 0.0, 16.0)?;
        range("lighting.clamp[1]", hi, 0.0, 16.0)?;
        if lo >= hi {
            return Err(format!(
                "lighting.clamp = [{lo}, {hi}]: low must be below high"
            ));
        }
        color("lighting.ambient", &self.lighting.ambient)?;
        color("lighting.specular", &self.lighting.specular)?;
        range("lighting.shininess", self.lighting.shininess, 0.0, 10_000.0)?;
        if self.lighting.lights.is_empty() || self.lighting.lights.len() > MAX_LIGHTS {
            return Err(format!(
                "lighting.lights: {} lights; allowed 1 to {MAX_LIGHTS}",
                self.lighting.lights.len()
            ));
        }
        for (i, l) in self.lighting.lights.iter().enumerate() {
            l.check()
                .map_err(|e| format!("lighting.lights[{i}].vector = {}: {e}", l.vector))?;
            color(&format!("lighting.lights[{i}].color"), &l.color.to_array())?;
            range(
                &format!("lighting.lights[{i}].intensity"),
                l.intensity,
                0.0,
                100.0,
            )?;
        }
        range("terminator.low", self.terminator.low, -1.0, 1.0)?;
        range("terminator.high", self.terminator.high, -1.0, 1.0)?;
        range("terminator.amount", self.terminator.amount, 0.0, 4.0)?;
        color("rim.color", &self.rim.color)?;
        range("rim.power", self.rim.power, 0.01, 64.0)?;
        range("rim.lift", self.rim.lift, -1.0, 1.0)?;
        range("rim.light_mask", self.rim.light_mask, 0.0, 1.0)?;
        range("rim.up_bias", self.rim.up_bias, 0.0, 1.0)?;
        for (k, v) in [
            ("gooch.blue", self.gooch.blue),
            ("gooch.yellow", self.gooch.yellow),
            ("gooch.alpha", self.gooch.alpha),
            ("gooch.beta", self.gooch.beta),
        ] {
            range(k, v, 0.0, 1.0)?;
        }
        range("tf2.alpha", self.tf2.alpha, 0.0, 1.0)?;
        range("tf2.beta", self.tf2.beta, 0.0, 1.0)?;
        range("tf2.gamma", self.tf2.gamma, 0.1, 8.0)?;
        if self.tf2.ramp_image.is_none() && !(2..=MAX_RAMP_STOPS).contains(&self.tf2.ramp.len()) {
            return Err(format!(
                "tf2.ramp: {} stops; allowed 2 to {MAX_RAMP_STOPS}",
                self.tf2.ramp.len()
            ));
        }
        let mut last = -1.0;
        for (i, s) in self.tf2.ramp.iter().enumerate() {
            range(&format!("tf2.ramp[{i}].at"), s.at, 0.0, 1.0)?;
            if s.at < last {
                return Err(format!(
                    "tf2.ramp[{i}].at = {}: stops must be in increasing order",
                    s.at
                ));
            }
            last = s.at;
            color(&format!("tf2.ramp[{i}].color"), &s.color)?;
        }
        color("mtoon.shade_color", &self.mtoon.shade_color)?;
        range("mtoon.shift", self.mtoon.shift, -1.0, 1.0)?;
        range("mtoon.toony", self.mtoon.toony, 0.0, 1.0)?;
        if self.texture.levels > 64 {
            return Err(format!(
                "texture.levels = {}: allowed 0 (off) to 64",
                self.texture.levels
            ));
        }
        match self.texture.palette {
            PaletteMode::Kmeans | PaletteMode::MedianCut
                if !(2..=MAX_PALETTE as u32).contains(&self.texture.palette_size) =>
            {
                return Err(format!(
                    "texture.palette_size = {}: allowed 2 to {MAX_PALETTE}",
                    self.texture.palette_size
                ))
            }
            PaletteMode::List if !(1..=MAX_PALETTE).contains(&self.texture.colors.len()) => {
                return Err(format!(
                    "texture.colors: {} colours; allowed 1 to {MAX_PALETTE} with palette = \"list\"",
                    self.texture.colors.len()
                ))
            }
            _ => {}
        }
        for c in &self.texture.colors {
            for &v in c {
                range("texture.colors", v, 0.0, 1.0)?;
            }
        }
        range("outline.width", self.outline.width, 0.0, 255.0)?;
        for &v in &self.outline.color {
            range("outline.color", v, 0.0, 1.0)?;
        }
        range(
            "outline.depth_bias_constant",
            self.outline.depth_bias_constant,
            -1e4,
            1e4,
        )?;
        range(
            "outline.depth_bias_slope",
            self.outline.depth_bias_slope,
            -1e4,
            1e4,
        )?;
        color("background", &self.background)?;
        range("lines.width", self.lines.width, 0.5, 64.0)?;
        color("lines.color", &self.lines.color)?;
        color("lines.hidden_color", &self.lines.hidden_color)?;
        range("lines.threshold", self.lines.threshold, 0.0, 10.0)?;
        range("lines.fade", self.lines.fade, 0.0, 10.0)?;
        range("lines.report_ratio", self.lines.report_ratio, 0.0, 1.0)?;
        Ok(())
    }
}
