//! `[texture]`: sampling the materials' textures, cel levels of texels, and palettes.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::check::range;
use super::color;

/// Most palette colours.
pub const MAX_PALETTE: usize = 16;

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

impl TextureStyle {
    /// Checks the section's ranges and the palette.
    pub fn check(&self) -> Result<(), String> {
        if self.levels > 64 {
            return Err(format!(
                "texture.levels = {}: allowed 0 (off) to 64",
                self.levels
            ));
        }
        match self.palette {
            PaletteMode::Kmeans | PaletteMode::MedianCut
                if !(2..=MAX_PALETTE as u32).contains(&self.palette_size) =>
            {
                return Err(format!(
                    "texture.palette_size = {}: allowed 2 to {MAX_PALETTE}",
                    self.palette_size
                ))
            }
            PaletteMode::List if !(1..=MAX_PALETTE).contains(&self.colors.len()) => {
                return Err(format!(
                    "texture.colors: {} colours; allowed 1 to {MAX_PALETTE} with palette = \"list\"",
                    self.colors.len()
                ))
            }
            _ => {}
        }
        for c in &self.colors {
            for &v in c {
                range("texture.colors", v, 0.0, 1.0)?;
            }
        }
        Ok(())
    }
}
