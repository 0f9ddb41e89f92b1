//! `[outline]`: the outline pass (the report's back-face lines, or the inverted hull).

use serde::{Deserialize, Serialize};

use super::check::range;
use super::color;

/// How the outline is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OutlineMethod {
    /// The report's: every back face as wide lines.
    Lines,
    /// An inverted hull: back faces pushed out along smoothed normals, filled.
    Hull,
    /// Silhouette edges (between a face turned to the eye and one turned away), found by
    /// the line extraction and drawn as a band just outside them, behind the surface by a
    /// fiftieth of the model's radius: the look of `lines` for the cost of the few
    /// edges on the silhouette.
    Edges,
    /// The report's stencil method: the model pass writes 1 into the stencil buffer, then
    /// the back faces' wide lines are drawn only where it is not 1, outside the model's
    /// pixels: the silhouette alone, no interior lines, no depth bias to tune.
    Stencil,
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

/// How the outline's wide lines are rasterized.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LineRasterization {
    /// The device's lines: rectangles where `strictLines` (lavapipe), else parallelograms.
    Default,
    /// Bresenham (VK_EXT_line_rasterization): runs of `width` pixels along the minor axis,
    /// as GL draws non-antialiased wide lines.
    Bresenham,
}

/// The outline pass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Outline {
    /// On (default true).
    pub enabled: bool,
    /// `lines` (the report's back-face wide lines) | `hull` (inverted hull) | `edges`
    /// (silhouette edges) | `stencil` (the back-face lines outside the model's pixels,
    /// through the stencil buffer) (default `lines`).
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
    /// `lines` only: draw only the back faces whose lines can show, found from the model
    /// pass's depth (default true; the picture is the same, `outline/cull.rs`).
    pub cull: bool,
    /// The fewest faces a mesh has for the culling's occlusion test to run (default 5000):
    /// below it the test's fixed cost (the depth copy, its tiles and blocks: about 3 ms at
    /// 1280×720 on lavapipe) is more than the lines it saves (docs/performance.md); with
    /// `each_edge_once` the back faces' edges are still drawn once each, found by facing
    /// alone before the frame.
    pub cull_min_faces: u32,
    /// With the culling: each kept back face's edges drawn once, a shared edge with the
    /// nearer of its two faces' depth offsets (computed per face as the rasterizer's depth
    /// bias), instead of every face's three lines (default true; the picture is the same
    /// with about half the lines, `outline/cull.rs`).
    pub each_edge_once: bool,
    /// `default` | `bresenham`: how the back-face lines are rasterized (default `default`;
    /// `bresenham` draws them as GL does, on devices with VK_EXT_line_rasterization).
    pub line_rasterization: LineRasterization,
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
            cull: true,
            cull_min_faces: 5000,
            each_edge_once: true,
            line_rasterization: LineRasterization::Default,
        }
    }
}

impl Outline {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        range("outline.width", self.width, 0.0, 255.0)?;
        for &v in &self.color {
            range("outline.color", v, 0.0, 1.0)?;
        }
        range(
            "outline.depth_bias_constant",
            self.depth_bias_constant,
            -1e4,
            1e4,
        )?;
        range("outline.depth_bias_slope", self.depth_bias_slope, -1e4, 1e4)
    }
}
