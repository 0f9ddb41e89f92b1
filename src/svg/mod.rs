//! Line drawings as SVG: the segments the GPU extracted, with their hidden parts removed
//! against the depth buffer of the same frame, chained into polylines, one group per line
//! type, plus the outline: the boundary of the depth buffer's coverage, its band clipped to
//! the side the picture shows it on ([`Clip`]).
//!
//! - [`visibility`]: each segment projected and cut where the depth buffer is nearer
//! - [`chain`]: pieces that share end points joined into polylines
//! - [`silhouette`]: the boundary of the covered pixels (marching squares)
//! - [`write`]: the SVG text (paths, widths, colours, the fade as stroke opacity)
//!
//! GL 3 had nothing to replace here: the report's lines only ever went to the framebuffer
//! (its nearest relative is `glFeedbackBuffer`/`GL_FEEDBACK` of GL 1, gone from core GL 3).

pub mod chain;
pub mod silhouette;
pub mod visibility;
pub mod write;

use glam::Mat4;

use crate::passes::lines::SegmentData;
use crate::style::{LineKind, Style};

/// What one frame leaves for its SVG: the extracted segments, the depth buffer and the
/// matrices that drew them.
#[derive(Clone, Debug)]
pub struct FrameCapture {
    /// Segments in object space.
    pub segments: Vec<SegmentData>,
    /// Depth per pixel (0..1, top row first), as the model pass left it.
    pub depth: Vec<f32>,
    /// Picture size.
    pub width: u32,
    /// Picture size.
    pub height: u32,
    /// Object to clip space (proj · view · model).
    pub mvp: Mat4,
}

/// A polyline in pixels (x right, y down), with the fade at each point.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    /// The points.
    pub points: Vec<[f32; 2]>,
    /// Opacity at each point (rtsc's fade; 1 = full).
    pub alpha: Vec<f32>,
}

/// One group of the drawing: a line type, or the outline.
#[derive(Clone, Debug)]
pub struct Group {
    /// The SVG id: the line type's name, or `outline`.
    pub id: String,
    /// Stroke colour, linear RGB.
    pub color: [f32; 3],
    /// Stroke width in pixels.
    pub width: f32,
    /// The polylines.
    pub lines: Vec<Polyline>,
    /// Clip the strokes to one side of the group's own closed polylines (even-odd).
    pub clip: Clip,
}

/// Which side of a group's closed polylines its strokes keep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clip {
    /// No clipping.
    None,
    /// Inside: the back-face lines and the hull write depth, so the coverage boundary is
    /// where their band ends, half a width outside the model, and the band lies inside it.
    Inside,
    /// Outside: the silhouette-edge band writes no depth, so the coverage boundary is the
    /// model's own and the band lies outside it.
    Outside,
}

/// A frame's lines as vector paths.
#[derive(Clone, Debug)]
pub struct LineDrawing {
    /// Size in pixels (the SVG's user units).
    pub width: u32,
    /// Size in pixels.
    pub height: u32,
    /// The background (None: transparent).
    pub background: Option<[f32; 3]>,
    /// Outline first, then the line types in [`LineKind`] order.
    pub groups: Vec<Group>,
    /// A title (model and style).
    pub title: String,
}

impl LineDrawing {
    /// The drawing of `frame` under `style`: the outline (when the style draws one) and
    /// every line type it extracts, hidden parts removed.
    pub fn build(frame: &FrameCapture, style: &Style, title: &str) -> Self {
        let view = visibility::Screen {
            mvp: frame.mvp,
            width: frame.width,
            height: frame.height,
            depth: &frame.depth,
        };
        let mut groups = Vec::new();
        if style.outline.enabled {
            let pieces = silhouette::trace(&frame.depth, frame.width, frame.height);
            let mut lines = chain::chain(&pieces);
            for l in &mut lines {
                chain::smooth(l, 4);
            }
            let lines = chain::simplify_all(lines, 0.2);
            groups.push(Group {
                id: "outline".into(),
                color: [
                    style.outline.color[0],
                    style.outline.color[1],
                    style.outline.color[2],
                ],
                width: style.outline.width,
                lines,
                clip: if style.outline.method == crate::style::OutlineMethod::Edges {
                    Clip::Outside
                } else {
                    Clip::Inside
                },
            });
        }
        for kind in LineKind::ALL {
            let pieces: Vec<chain::Piece> = frame
                .segments
                .iter()
                .filter(|s| s.line_kind() == Some(kind))
                .flat_map(|s| view.visible_pieces(s))
                .collect();
            if pieces.is_empty() && !style.lines.segment_kinds().any(|k| k == kind) {
                continue;
            }
            groups.push(Group {
                id: kind.name().into(),
                color: style.lines.color_of(kind),
                width: style.lines.width_of(kind),
                lines: chain::simplify_all(chain::chain(&pieces), 0.05),
                clip: Clip::None,
            });
        }
        Self {
            width: frame.width,
            height: frame.height,
            background: (!style.transparent).then_some(style.background),
            groups,
            title: title.to_owned(),
        }
    }

    /// The SVG document.
    pub fn to_svg(&self) -> String {
        write::svg(self)
    }
}
