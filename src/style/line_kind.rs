//! The line types the extraction finds: every segment carries one (`glsl/line_kinds.glsl`
//! numbers them in this order), and each has its switch, colour and width.

/// A type of line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum LineKind {
    /// Occluding contours: n·v = 0 (where κ_r > 0).
    Contour,
    /// Suggestive contours (DeCarlo et al. 2003): κ_r = 0 with D_w κ_r > 0.
    Suggestive,
    /// Ridges: maxima of the larger principal curvature along its direction, k1 > 0.
    Ridge,
    /// Valleys: the same with k1 < 0.
    Valley,
    /// Apparent ridges (Judd, Durand and Adelson 2007): maxima of the view-dependent
    /// curvature of the surface as projected on the screen.
    ApparentRidge,
    /// Principal highlights (DeCarlo and Rusinkiewicz 2007): where the view lies in the
    /// plane of the normal and the second principal direction, with strong curvature.
    PrincipalHighlight,
    /// Suggestive highlights: κ_r = 0 with D_w κ_r < 0.
    SuggestiveHighlight,
    /// Creases: edges whose faces meet at more than `lines.crease_angle`.
    Crease,
    /// Boundaries: edges with one face (open meshes).
    Boundary,
    /// Material boundaries: edges between faces of different materials.
    MaterialBoundary,
}

/// How many line types there are (`frame.line_kinds` has one entry each).
pub const LINE_KINDS: usize = 10;

impl LineKind {
    /// Every type, in segment-kind order.
    pub const ALL: [LineKind; LINE_KINDS] = [
        LineKind::Contour,
        LineKind::Suggestive,
        LineKind::Ridge,
        LineKind::Valley,
        LineKind::ApparentRidge,
        LineKind::PrincipalHighlight,
        LineKind::SuggestiveHighlight,
        LineKind::Crease,
        LineKind::Boundary,
        LineKind::MaterialBoundary,
    ];

    /// The name in `--lines`, in SVG group ids and in messages.
    pub fn name(self) -> &'static str {
        match self {
            LineKind::Contour => "contours",
            LineKind::Suggestive => "suggestive",
            LineKind::Ridge => "ridges",
            LineKind::Valley => "valleys",
            LineKind::ApparentRidge => "apparent-ridges",
            LineKind::PrincipalHighlight => "principal-highlights",
            LineKind::SuggestiveHighlight => "suggestive-highlights",
            LineKind::Crease => "creases",
            LineKind::Boundary => "boundaries",
            LineKind::MaterialBoundary => "material-boundaries",
        }
    }

    /// The type named `name` (see [`LineKind::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The number segments of this type carry.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Whether the type depends on the view (else one extraction serves every view).
    pub fn view_dependent(self) -> bool {
        matches!(
            self,
            LineKind::Contour
                | LineKind::Suggestive
                | LineKind::ApparentRidge
                | LineKind::PrincipalHighlight
                | LineKind::SuggestiveHighlight
        )
    }

    /// The type's colour in `lines.colored` mode (linear RGB; rtsc's colour mode for
    /// contours and suggestive contours, distinct hues for the rest).
    pub fn color(self) -> [f32; 3] {
        match self {
            LineKind::Contour => [0.0, 0.32, 0.0],
            LineKind::Suggestive => [0.0, 0.0, 0.6],
            LineKind::Ridge => [0.6, 0.0, 0.0],
            LineKind::Valley => [0.45, 0.0, 0.45],
            LineKind::ApparentRidge => [0.6, 0.25, 0.0],
            LineKind::PrincipalHighlight => [0.0, 0.45, 0.45],
            LineKind::SuggestiveHighlight => [0.25, 0.5, 0.8],
            LineKind::Crease => [0.2, 0.2, 0.2],
            LineKind::Boundary => [0.5, 0.35, 0.0],
            LineKind::MaterialBoundary => [0.35, 0.0, 0.6],
        }
    }

    /// rtsc's width of the type relative to contours (ridges, valleys and principal
    /// highlights 2 px where contours are 2.5).
    pub fn relative_width(self) -> f32 {
        match self {
            LineKind::Ridge | LineKind::Valley | LineKind::PrincipalHighlight => 0.8,
            _ => 1.0,
        }
    }

    /// rtsc's strength of the type's ink in one colour: suggestive highlights are drawn in
    /// 0.3 grey (ink at 0.7 over white paper), every other type in black.
    pub fn relative_ink(self) -> f32 {
        match self {
            LineKind::SuggestiveHighlight => 0.7,
            _ => 1.0,
        }
    }
}

impl std::fmt::Display for LineKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
