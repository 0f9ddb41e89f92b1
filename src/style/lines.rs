//! `[lines]`: contours, suggestive contours and the other line types (rtsc's thresholds
//! and fade), how they are drawn and in which colours.

use serde::{Deserialize, Serialize};

use super::check::{color, range};
use super::color;
use super::line_kind::LineKind;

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

/// The line types and their tests (DeCarlo et al. 2003 and 2007, Ohtake et al. 2004, Judd
/// et al. 2007, with rtsc's tests and defaults).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Lines {
    /// Contours, n·v = 0 (default false).
    pub contours: bool,
    /// Suggestive contours, κ_r = 0 with D_w κ_r · tanθ above the threshold (default false).
    pub suggestive: bool,
    /// Ridges (default false).
    pub ridges: bool,
    /// Valleys (default false).
    pub valleys: bool,
    /// Apparent ridges (default false).
    pub apparent_ridges: bool,
    /// Principal highlights (default false).
    pub principal_highlights: bool,
    /// Suggestive highlights (default false).
    pub suggestive_highlights: bool,
    /// Creases: edges sharper than `crease_angle` (default false).
    pub creases: bool,
    /// Boundaries: open edges (default false).
    pub boundaries: bool,
    /// Material boundaries (default false).
    pub material_boundaries: bool,
    /// How contours and suggestive contours are found and drawn: `segments` | `band` |
    /// `report` (default `segments`, rtsc's). The other types are always segments.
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
    /// Suggestive-highlight threshold on fs²·(−D_w κ_r)·tanθ (default 0.02, rtsc's).
    pub highlight_threshold: f32,
    /// Principal-highlight threshold on fs²·(k1² − k2²)·cosθ (default 0.04, rtsc's).
    pub principal_threshold: f32,
    /// Ridge and valley threshold on fs·|k1| (default 0.1, rtsc's).
    pub ridge_threshold: f32,
    /// Apparent-ridge threshold on fs²·q1, the squared view-dependent curvature (default
    /// 0.1, rtsc's).
    pub apparent_threshold: f32,
    /// Creases: the angle between two faces' normals above which their edge is drawn, in
    /// degrees (default 45, Freestyle's dihedral 134.43°).
    pub crease_angle: f32,
    /// Each line type in its own colour (rtsc's "draw in color"; default false: `color`).
    pub colored: bool,
    /// Lay the lines down as ink: segments with round ends, where they overlap (at every
    /// join) the darker counts once (default true). False draws them as rtsc's GL lines
    /// were drawn on Mesa (GL_LINE_SMOOTH: butt ends with a one-pixel ramp, each blended
    /// on its own), which dip slightly where two segments meet: rtsc's pictures exactly.
    pub ink: bool,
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
            ridges: false,
            valleys: false,
            apparent_ridges: false,
            principal_highlights: false,
            suggestive_highlights: false,
            creases: false,
            boundaries: false,
            material_boundaries: false,
            method: LineMethod::Segments,
            width: 2.5,
            color: [0.0; 3],
            threshold: 0.01,
            fade: 0.03,
            highlight_threshold: 0.02,
            principal_threshold: 0.04,
            ridge_threshold: 0.1,
            apparent_threshold: 0.1,
            crease_angle: 45.0,
            colored: false,
            ink: true,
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
        range(
            "lines.highlight_threshold",
            self.highlight_threshold,
            0.0,
            10.0,
        )?;
        range(
            "lines.principal_threshold",
            self.principal_threshold,
            0.0,
            10.0,
        )?;
        range("lines.ridge_threshold", self.ridge_threshold, 0.0, 10.0)?;
        range(
            "lines.apparent_threshold",
            self.apparent_threshold,
            0.0,
            10.0,
        )?;
        range("lines.crease_angle", self.crease_angle, 0.0, 180.0)?;
        range("lines.report_ratio", self.report_ratio, 0.0, 1.0)
    }

    /// Whether lines of `kind` are drawn.
    pub fn enabled(&self, kind: LineKind) -> bool {
        match kind {
            LineKind::Contour => self.contours,
            LineKind::Suggestive => self.suggestive,
            LineKind::Ridge => self.ridges,
            LineKind::Valley => self.valleys,
            LineKind::ApparentRidge => self.apparent_ridges,
            LineKind::PrincipalHighlight => self.principal_highlights,
            LineKind::SuggestiveHighlight => self.suggestive_highlights,
            LineKind::Crease => self.creases,
            LineKind::Boundary => self.boundaries,
            LineKind::MaterialBoundary => self.material_boundaries,
        }
    }

    /// Switches lines of `kind` on or off.
    pub fn set(&mut self, kind: LineKind, on: bool) {
        *match kind {
            LineKind::Contour => &mut self.contours,
            LineKind::Suggestive => &mut self.suggestive,
            LineKind::Ridge => &mut self.ridges,
            LineKind::Valley => &mut self.valleys,
            LineKind::ApparentRidge => &mut self.apparent_ridges,
            LineKind::PrincipalHighlight => &mut self.principal_highlights,
            LineKind::SuggestiveHighlight => &mut self.suggestive_highlights,
            LineKind::Crease => &mut self.creases,
            LineKind::Boundary => &mut self.boundaries,
            LineKind::MaterialBoundary => &mut self.material_boundaries,
        } = on;
    }

    /// The line types switched on.
    pub fn kinds(&self) -> impl Iterator<Item = LineKind> + '_ {
        LineKind::ALL.into_iter().filter(|&k| self.enabled(k))
    }

    /// The types drawn as extracted segments: all but contours and suggestive contours
    /// when the `band` method draws those in the model pass.
    pub fn segment_kinds(&self) -> impl Iterator<Item = LineKind> + '_ {
        self.kinds().filter(|&k| {
            self.method != LineMethod::Band
                || !matches!(k, LineKind::Contour | LineKind::Suggestive)
        })
    }

    /// The colour of lines of `kind` (linear RGB).
    pub fn color_of(&self, kind: LineKind) -> [f32; 3] {
        if self.colored {
            kind.color()
        } else {
            self.color
        }
    }

    /// How strong the ink of `kind` is, 0 to 1: rtsc's grey for suggestive highlights in
    /// one colour ([`LineKind::relative_ink`]), full in the colour mode (rtsc's too).
    pub fn ink_of(&self, kind: LineKind) -> f32 {
        if self.colored {
            1.0
        } else {
            kind.relative_ink()
        }
    }

    /// The width of lines of `kind` in pixels.
    pub fn width_of(&self, kind: LineKind) -> f32 {
        self.width * kind.relative_width()
    }
}
