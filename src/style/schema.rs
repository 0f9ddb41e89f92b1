//! The style's keys as data: each key's kind, its allowed range or choices, and a line of
//! documentation. The viewer's panel builds its widgets from this table and the style's
//! own TOML tree.
//!
//! Length: the table is data, one entry per key of every section.
//!
//! The table cannot drift from the code: the tests below check that every key of every
//! built-in style has an entry, and that each entry's range and choices are exactly what
//! [`super::Style::validate`] and the TOML parser accept (the ends pass, just past them
//! fails; every choice parses, an unknown word fails with exactly these choices listed).

/// What a key holds, with what is allowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KeyKind {
    /// `true` / `false`.
    Bool,
    /// An integer in `min..=max`.
    Int {
        /// Lowest allowed.
        min: i64,
        /// Highest allowed.
        max: i64,
    },
    /// One of these integers.
    IntChoice(&'static [i64]),
    /// A number in `min..=max`.
    Float {
        /// Lowest allowed.
        min: f32,
        /// Highest allowed.
        max: f32,
    },
    /// `len` numbers, each in `min..=max`.
    Floats {
        /// How many.
        len: usize,
        /// Lowest allowed.
        min: f32,
        /// Highest allowed.
        max: f32,
    },
    /// A word from this list.
    Choice(&'static [&'static str]),
    /// A linear RGB colour, each component `0..=max` (lights and light terms may pass 1).
    Rgb {
        /// Highest component allowed.
        max: f32,
    },
    /// A linear RGBA colour, each component 0 to 1.
    Rgba,
    /// Free text.
    Text,
    /// A file (relative to the style file).
    File,
    /// A list of tables (its keys are `KEY.sub`), `min..=max` long.
    Tables {
        /// Fewest entries.
        min: usize,
        /// Most entries.
        max: usize,
    },
    /// A list of linear RGB colours, `0..=max` long.
    Colors {
        /// Most entries.
        max: usize,
    },
}

/// One key of a style.
#[derive(Clone, Copy, Debug)]
pub struct Key {
    /// Its TOML path, `section.key` (entries of a list of tables: `section.list.key`).
    pub path: &'static str,
    /// What it holds.
    pub kind: KeyKind,
    /// Absent unless set (`Option` in the style: a file, a colour that overrides one).
    pub optional: bool,
    /// What it does, in one line.
    pub doc: &'static str,
}

use super::{MAX_LIGHTS, MAX_PALETTE, MAX_RAMP_STOPS};

const fn key(path: &'static str, kind: KeyKind, doc: &'static str) -> Key {
    Key {
        path,
        kind,
        optional: false,
        doc,
    }
}

const fn optional(path: &'static str, kind: KeyKind, doc: &'static str) -> Key {
    Key {
        path,
        kind,
        optional: true,
        doc,
    }
}

const fn float(min: f32, max: f32) -> KeyKind {
    KeyKind::Float { min, max }
}

/// A linear colour of a light term, a surface or the background: 0 to 16 per component.
const COLOR: KeyKind = KeyKind::Rgb { max: 16.0 };
const LINES: KeyKind = float(0.0, 10.0);

/// Every key, section by section, in the order of `toonvk style`'s TOML.
pub const KEYS: &[Key] = &[
    key("name", KeyKind::Text, "the style's name (for labels)"),
    key("background", COLOR, "background colour"),
    key(
        "transparent",
        KeyKind::Bool,
        "clear the background to alpha 0 (edges keep their coverage)",
    ),
    key(
        "shading.model",
        KeyKind::Choice(&["phong", "gooch", "tf2", "mtoon", "unlit", "normals"]),
        "the lighting model",
    ),
    key(
        "shading.interpolation",
        KeyKind::Choice(&["smooth", "flat"]),
        "normals interpolated per pixel, or one per face",
    ),
    optional(
        "shading.base_color",
        COLOR,
        "a colour for every face instead of the materials'",
    ),
    key(
        "shading.crease_angle",
        float(0.0, 180.0),
        "degrees between faces above which normals are not smoothed (the model is read again)",
    ),
    key(
        "shading.two_sided",
        KeyKind::Bool,
        "light back faces with the flipped normal",
    ),
    key(
        "shading.provoking_vertex",
        KeyKind::Choice(&["first", "last"]),
        "which corner's values a flat face takes",
    ),
    key("lighting.ambient", COLOR, "ambient light term"),
    key("lighting.specular", COLOR, "specular term"),
    key(
        "lighting.shininess",
        float(0.0, 10_000.0),
        "specular exponent",
    ),
    key(
        "lighting.material_shininess",
        KeyKind::Bool,
        "take the exponent from the material (Ns)",
    ),
    key(
        "lighting.clamp",
        KeyKind::Floats {
            len: 2,
            min: 0.0,
            max: 16.0,
        },
        "the lit colour clamped to [low, high] (low below high)",
    ),
    key(
        "lighting.lights",
        KeyKind::Tables {
            min: 1,
            max: MAX_LIGHTS,
        },
        "the lights",
    ),
    key(
        "lighting.lights.kind",
        KeyKind::Choice(&["dir", "point"]),
        "directional or point light",
    ),
    key(
        "lighting.lights.vector",
        KeyKind::Floats {
            len: 3,
            min: -crate::light::MAX_COORDINATE,
            max: crate::light::MAX_COORDINATE,
        },
        "view space: the direction the light travels, or its position",
    ),
    key("lighting.lights.color", COLOR, "the light's colour"),
    key(
        "lighting.lights.intensity",
        float(0.0, 100.0),
        "multiplies the colour",
    ),
    key(
        "terminator.enabled",
        KeyKind::Bool,
        "the report's terminator rim",
    ),
    key(
        "terminator.low",
        float(-1.0, 1.0),
        "N·L where the rim starts",
    ),
    key("terminator.high", float(-1.0, 1.0), "N·L where it ends"),
    key("terminator.amount", float(0.0, 4.0), "how much it darkens"),
    key(
        "bands.count",
        KeyKind::Int { min: 0, max: 64 },
        "cel bands (0 = smooth)",
    ),
    key(
        "bands.mode",
        KeyKind::Choice(&["even", "report"]),
        "bands spread over the clamp, or the report's floor(c·n)/n",
    ),
    key(
        "bands.antialias",
        KeyKind::Bool,
        "smooth band edges over one pixel (fwidth)",
    ),
    key("rim.enabled", KeyKind::Bool, "the view (Fresnel) rim"),
    key("rim.color", COLOR, "rim colour"),
    key("rim.power", float(0.01, 64.0), "rim exponent"),
    key(
        "rim.lift",
        float(-1.0, 1.0),
        "widens (+) or narrows (−) the rim",
    ),
    key(
        "rim.light_mask",
        float(0.0, 1.0),
        "how much the rim is limited to the lit side",
    ),
    key(
        "rim.up_bias",
        float(0.0, 1.0),
        "how much the rim favours faces turned up",
    ),
    key("gooch.blue", float(0.0, 1.0), "the cool tone's blue"),
    key("gooch.yellow", float(0.0, 1.0), "the warm tone's yellow"),
    key(
        "gooch.alpha",
        float(0.0, 1.0),
        "how much of the object colour the cool tone takes",
    ),
    key(
        "gooch.beta",
        float(0.0, 1.0),
        "how much of the object colour the warm tone takes",
    ),
    key("tf2.alpha", float(0.0, 1.0), "half-Lambert scale"),
    key("tf2.beta", float(0.0, 1.0), "half-Lambert offset"),
    key("tf2.gamma", float(0.1, 8.0), "half-Lambert exponent"),
    key(
        "tf2.ramp",
        KeyKind::Tables {
            min: 2,
            max: MAX_RAMP_STOPS,
        },
        "the warped-diffuse ramp's stops",
    ),
    key("tf2.ramp.at", float(0.0, 1.0), "where the stop is"),
    key("tf2.ramp.color", COLOR, "its colour"),
    optional(
        "tf2.ramp_image",
        KeyKind::File,
        "a ramp image instead of the stops",
    ),
    key("mtoon.shade_color", COLOR, "the shade side's colour"),
    key("mtoon.shift", float(-1.0, 1.0), "moves the shade boundary"),
    key(
        "mtoon.toony",
        float(0.0, 1.0),
        "how sharp the boundary is (1 = a step)",
    ),
    key(
        "texture.enabled",
        KeyKind::Bool,
        "use the materials' textures",
    ),
    optional(
        "texture.file",
        KeyKind::File,
        "a texture for every face instead of the materials'",
    ),
    key(
        "texture.levels",
        KeyKind::Int { min: 0, max: 64 },
        "cel-shaded texture: levels per channel (0 = off)",
    ),
    key(
        "texture.palette",
        KeyKind::Choice(&["none", "kmeans", "median-cut", "list"]),
        "the texture's colours snapped to a palette",
    ),
    key(
        "texture.palette_size",
        KeyKind::Int {
            min: 2,
            max: MAX_PALETTE as i64,
        },
        "colours of a k-means or median-cut palette",
    ),
    key(
        "texture.colors",
        KeyKind::Colors { max: MAX_PALETTE },
        "the palette's colours (palette = list)",
    ),
    key("outline.enabled", KeyKind::Bool, "the outline pass"),
    key(
        "outline.method",
        KeyKind::Choice(&["lines", "hull", "edges", "stencil"]),
        "back-face wide lines (the report's), inverted hull, silhouette edges, or stencil",
    ),
    key(
        "outline.width_mode",
        KeyKind::Choice(&["px", "world"]),
        "width in pixels, or in model units",
    ),
    key("outline.width", float(0.0, 255.0), "line width in pixels"),
    key("outline.color", KeyKind::Rgba, "outline colour"),
    key(
        "outline.depth_bias_constant",
        float(-1e4, 1e4),
        "depth bias constant factor",
    ),
    key(
        "outline.depth_bias_slope",
        float(-1e4, 1e4),
        "depth bias slope factor",
    ),
    key(
        "outline.cull",
        KeyKind::Bool,
        "draw only the back faces whose lines can show",
    ),
    key(
        "outline.cull_min_faces",
        KeyKind::Int {
            min: 0,
            max: u32::MAX as i64,
        },
        "the fewest faces a mesh has for the occlusion test (below: back faces by facing)",
    ),
    key(
        "outline.each_edge_once",
        KeyKind::Bool,
        "with the culling: each back-face edge drawn once, with the nearer offset",
    ),
    key(
        "outline.line_rasterization",
        KeyKind::Choice(&["default", "bresenham"]),
        "the device's wide lines, or GL's Bresenham runs",
    ),
    key("lines.contours", KeyKind::Bool, LINE_DOC),
    key("lines.suggestive", KeyKind::Bool, LINE_DOC),
    key("lines.ridges", KeyKind::Bool, LINE_DOC),
    key("lines.valleys", KeyKind::Bool, LINE_DOC),
    key("lines.apparent_ridges", KeyKind::Bool, LINE_DOC),
    key("lines.principal_highlights", KeyKind::Bool, LINE_DOC),
    key("lines.suggestive_highlights", KeyKind::Bool, LINE_DOC),
    key("lines.creases", KeyKind::Bool, LINE_DOC),
    key("lines.boundaries", KeyKind::Bool, LINE_DOC),
    key("lines.material_boundaries", KeyKind::Bool, LINE_DOC),
    key(
        "lines.method",
        KeyKind::Choice(&["band", "segments", "report"]),
        "lines as a band in the model pass, extracted segments, or the report's",
    ),
    key("lines.width", float(0.5, 64.0), "line width in pixels"),
    key("lines.color", COLOR, "line colour"),
    key(
        "lines.threshold",
        LINES,
        "suggestive contours: the least curvature derivative drawn",
    ),
    key("lines.fade", LINES, "suggestive contours: fade-in width"),
    key(
        "lines.highlight_threshold",
        LINES,
        "suggestive highlights' threshold",
    ),
    key(
        "lines.principal_threshold",
        LINES,
        "principal highlights' threshold",
    ),
    key(
        "lines.ridge_threshold",
        LINES,
        "ridges' and valleys' threshold",
    ),
    key(
        "lines.apparent_threshold",
        LINES,
        "apparent ridges' threshold",
    ),
    key(
        "lines.crease_angle",
        float(0.0, 180.0),
        "creases: the least dihedral angle, degrees",
    ),
    key(
        "lines.colored",
        KeyKind::Bool,
        "each line type in its own colour",
    ),
    key(
        "lines.ink",
        KeyKind::Bool,
        "segments: tapered, overlapping ink strokes",
    ),
    key(
        "lines.report_ratio",
        float(0.0, 1.0),
        "the report's contours: the share of the band drawn",
    ),
    key(
        "lines.hidden",
        KeyKind::Bool,
        "hidden lines drawn too, in their colour",
    ),
    key("lines.hidden_color", COLOR, "hidden lines' colour"),
    key("passes.model", KeyKind::Bool, "the model pass"),
    key(
        "passes.msaa",
        KeyKind::IntChoice(&[0, 1, 2, 4, 8, 16, 32, 64]),
        "samples per pixel (0 = the device's default)",
    ),
];

const LINE_DOC: &str = "draw this line type";

/// Every key path of a style's TOML tree, sorted, each once: sections' keys as
/// `section.key`, a list of tables as its own path and its entries' keys as `list.key`
/// (the paths [`find`] looks up).
pub fn key_paths(tree: &toml::Value) -> Vec<String> {
    fn walk(prefix: &str, v: &toml::Value, out: &mut Vec<String>) {
        let Some(t) = v.as_table() else { return };
        for (k, v) in t {
            let path = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                toml::Value::Table(_) => walk(&path, v, out),
                toml::Value::Array(items) if items.first().is_some_and(|i| i.is_table()) => {
                    out.push(path.clone());
                    for item in items {
                        walk(&path, item, out);
                    }
                }
                _ => out.push(path),
            }
        }
    }
    let mut out = Vec::new();
    walk("", tree, &mut out);
    out.sort();
    out.dedup();
    out
}

/// The entry of `path` (list entries' keys without an index: `lighting.lights.kind`).
pub fn find(path: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.path == path)
}

#[cfg(test)]
mod tests;
