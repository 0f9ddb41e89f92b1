// The line types a segment can be (its `kind`), in the order of `LineKind` in
// src/style/lines.rs and of `frame.line_kinds` (colour and width per type).
#define KIND_CONTOUR 0u
#define KIND_SUGGESTIVE 1u
#define KIND_RIDGE 2u
#define KIND_VALLEY 3u
#define KIND_APPARENT_RIDGE 4u
#define KIND_PRINCIPAL_HIGHLIGHT 5u
#define KIND_SUGGESTIVE_HIGHLIGHT 6u
#define KIND_CREASE 7u
#define KIND_BOUNDARY 8u
#define KIND_MATERIAL_BOUNDARY 9u
// Not a line type of the style: silhouette edges for `outline.method = "edges"`, drawn in
// the outline's colour as a band outside the silhouette.
#define KIND_OUTLINE 10u
