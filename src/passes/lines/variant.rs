//! Which extraction pipeline a frame runs: the shader (rtsc's zero crossings or the
//! report's per-face test), the line types it looks for and the phase (count or write), as
//! specialization constants (`glsl/line_variant.glsl`).

use vk_core::pipeline::SpecConstant;

use crate::style::LineKind;

/// The extraction's phases (`PHASE` in `glsl/line_variant.glsl`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Count each face's segments (then `line_scan.comp` turns counts into offsets).
    Count = 0,
    /// Write each face's segments at its offset: the list in face order.
    Write = 1,
    /// One pass, appending with `atomicAdd`: fastest, in an order that depends on thread
    /// timing (the window uses it; pictures written to files do not).
    Append = 2,
}

/// A set of line types (one bit per [`LineKind`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct KindSet(pub u16);

impl KindSet {
    /// The bit of the outline's silhouette edges (`KIND_OUTLINE` in `glsl/line_kinds.glsl`),
    /// after the line types.
    pub const OUTLINE: u16 = 1 << crate::style::LINE_KINDS;

    /// The set of `kinds`.
    pub fn of(kinds: impl IntoIterator<Item = LineKind>) -> Self {
        Self(kinds.into_iter().fold(0, |m, k| m | 1 << k.index()))
    }

    /// Whether `kind` is in the set.
    pub fn contains(self, kind: LineKind) -> bool {
        self.0 & (1 << kind.index()) != 0
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The types in the set.
    pub fn iter(self) -> impl Iterator<Item = LineKind> {
        LineKind::ALL.into_iter().filter(move |&k| self.contains(k))
    }
}

/// The specialization constant of each line type in `glsl/line_variant.glsl`.
const KIND_CONSTANTS: [(LineKind, u32, &str); 10] = [
    (LineKind::Contour, 0, "CONTOURS"),
    (LineKind::Suggestive, 1, "SUGGESTIVE"),
    (LineKind::Ridge, 3, "RIDGES"),
    (LineKind::Valley, 4, "VALLEYS"),
    (LineKind::ApparentRidge, 5, "APPARENT_RIDGES"),
    (LineKind::PrincipalHighlight, 6, "PRINCIPAL_HIGHLIGHTS"),
    (LineKind::SuggestiveHighlight, 7, "SUGGESTIVE_HIGHLIGHTS"),
    (LineKind::Crease, 8, "CREASES"),
    (LineKind::Boundary, 9, "BOUNDARIES"),
    (LineKind::MaterialBoundary, 10, "MATERIAL_BOUNDARIES"),
];

/// Which extraction shader, and which lines it looks for (its specialization constants).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ExtractVariant {
    /// `report` (per-face n·v against the neighbours) or `segments` (exact zero crossings)
    /// for contours and suggestive contours.
    pub report: bool,
    /// The line types extracted.
    pub kinds: KindSet,
    /// `OUTLINE_EDGES`: the silhouette edges of `outline.method = "edges"` too.
    pub outline: bool,
    /// `PHASE`: what the pipeline does with the segments it finds.
    pub phase: Phase,
}

impl ExtractVariant {
    /// The variant of the view pass that runs before this extraction (`line_view.comp`):
    /// the outline's facing, and the per-vertex quantities for the types the segments
    /// shader reads them for (the report's shader reads only the facing).
    pub fn view_pass(&self) -> Self {
        let reads_quantities = KindSet::of([
            LineKind::Contour,
            LineKind::Suggestive,
            LineKind::SuggestiveHighlight,
            LineKind::PrincipalHighlight,
        ]);
        Self {
            report: false,
            kinds: KindSet(if self.report {
                0
            } else {
                self.kinds.0 & reads_quantities.0
            }),
            outline: self.outline,
            phase: Phase::Append,
        }
    }

    /// Whether this extraction reads anything the view pass writes.
    pub fn needs_view_pass(&self) -> bool {
        let v = self.view_pass();
        v.outline || !v.kinds.is_empty()
    }

    /// The most segments one face can emit in this variant, which bounds the segment list
    /// (`sizes::max_segments`): a type found on edges (creases, boundaries, material
    /// boundaries, the outline's silhouette edges) up to one per edge, ridges, valleys and
    /// apparent ridges up to three (`extremum_lines` in `glsl/feature_lines.glsl`: three
    /// crossings, each to the centroid), the report's contours up to three edges, every
    /// other type one crossing (`glsl/segments.comp`).
    pub fn face_segments(&self) -> u32 {
        let per_face = |kind: LineKind| match kind {
            LineKind::Contour if self.report => 3,
            LineKind::Ridge | LineKind::Valley | LineKind::ApparentRidge => 3,
            LineKind::Crease | LineKind::Boundary | LineKind::MaterialBoundary => 3,
            _ => 1,
        };
        self.kinds.iter().map(per_face).sum::<u32>() + if self.outline { 3 } else { 0 }
    }

    /// The constants of `line_variant.glsl`.
    pub fn constants(&self) -> Vec<SpecConstant> {
        let mut c: Vec<SpecConstant> = KIND_CONSTANTS
            .iter()
            .map(|&(kind, id, name)| SpecConstant {
                id,
                name,
                value: self.kinds.contains(kind) as u32,
            })
            .collect();
        c.insert(
            2,
            SpecConstant {
                id: 2,
                name: "PHASE",
                value: self.phase as u32,
            },
        );
        c.push(SpecConstant {
            id: 11,
            name: "OUTLINE_EDGES",
            value: self.outline as u32,
        });
        c
    }
}
