//! `[lines]`: contours and suggestive contours (rtsc's thresholds and fade).

use serde::{Deserialize, Serialize};

use super::check::{color, range};
use super::color;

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

impl Lines {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        range("lines.width", self.width, 0.5, 64.0)?;
        color("lines.color", &self.color)?;
        color("lines.hidden_color", &self.hidden_color)?;
        range("lines.threshold", self.threshold, 0.0, 10.0)?;
        range("lines.fade", self.fade, 0.0, 10.0)?;
        range("lines.report_ratio", self.report_ratio, 0.0, 1.0)
    }
}
