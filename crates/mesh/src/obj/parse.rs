//! The OBJ statements toonvk uses, read line by line (`pieces.rs` runs this on pieces of
//! the file on every core) with errors and warnings that name
//! the line: `v`, `vt`, `vn`, `f` (triangulated as a fan, indices resolved, negative ones
//! relative), `s` (smoothing groups), `usemtl` and `mtllib`. Lines and points (`l`, `p`),
//! groups and object names are skipped; free-form geometry is skipped with a warning.

use std::collections::HashMap;

use super::text::{lines_at, split_key, Repeated};
use crate::files::{count, Limits};

/// Marks a corner without a texture coordinate or normal.
pub const NONE: u32 = u32::MAX;

/// Largest coordinate magnitude accepted: beyond it the f32 camera, bounds and depth
/// arithmetic lose the model (a model at 1e19 draws nothing). Real models in metres or
/// millimetres are many orders of magnitude below.
pub const MAX_COORDINATE: f64 = 1e12;

/// One triangle corner: 0-based position, texture coordinate and normal ([`NONE`] if absent).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Corner {
    /// Index into [`ObjData::positions`].
    pub v: u32,
    /// Index into [`ObjData::texcoords`] or [`NONE`].
    pub vt: u32,
    /// Index into [`ObjData::normals`] or [`NONE`].
    pub vn: u32,
}

/// What an OBJ file holds, triangulated.
#[derive(Default)]
pub struct ObjData {
    /// `v` lines.
    pub positions: Vec<[f32; 3]>,
    /// `vt` lines (u, v).
    pub texcoords: Vec<[f32; 2]>,
    /// `vn` lines.
    pub normals: Vec<[f32; 3]>,
    /// Three corners per triangle.
    pub corners: Vec<Corner>,
    /// Per triangle: index into [`ObjData::material_names`], or [`NONE`] before any `usemtl`.
    pub tri_material: Vec<u32>,
    /// Per triangle: its smoothing group (0: none).
    pub tri_group: Vec<u32>,
    /// Per triangle: the polygon it came from (triangles of one polygon share it).
    pub tri_polygon: Vec<u32>,
    /// Whether any `s` line names a group other than 0 / `off`.
    pub groups_used: bool,
    /// `usemtl` names, with the line of their first use.
    pub material_names: Vec<(String, usize)>,
    /// `mtllib` names, with their line.
    pub libraries: Vec<(String, usize)>,
    /// Warnings, each starting with "line N: ".
    pub warnings: Vec<String>,
}

/// A parse error: the line and what is wrong.
pub type ParseError = (Option<usize>, String);

/// A number of a `v`, `vt` or `vn` line: finite and within [`MAX_COORDINATE`].
fn coordinate(word: &str, line: &str) -> Result<f32, String> {
    let x: f64 = word
        .parse()
        .map_err(|_| format!("'{line}': '{word}' is not a number"))?;
    if !x.is_finite() {
        return Err(format!("'{line}': coordinate '{word}' is not finite"));
    }
    if x.abs() > MAX_COORDINATE {
        return Err(format!(
            "'{line}': coordinate {word} is beyond ±{MAX_COORDINATE:e} (toonvk's limit: f32 camera and depth arithmetic lose such a model); scale the model down"
        ));
    }
    Ok(x as f32)
}

/// Reads `n` required and up to `extra` optional coordinates of a statement.
fn numbers<const N: usize>(rest: &str, line: &str, required: usize) -> Result<[f32; N], String> {
    let mut out = [0.0; N];
    let mut words = rest.split_ascii_whitespace();
    for (k, slot) in out.iter_mut().enumerate() {
        match words.next() {
            Some(w) => *slot = coordinate(w, line)?,
            None if k < required => {
                return Err(format!(
                    "'{line}': expected {} numbers, found {k}",
                    required
                ))
            }
            None => break,
        }
    }
    Ok(out)
}

/// A corner index that counts back from the end of its piece (a negative OBJ index in a
/// piece after the first, `pieces.rs`): the piece's count plus the index, biased by
/// [`REL_BIAS`].
pub(super) const REL_BIT: u32 = 1 << 31;
pub(super) const REL_BIAS: i64 = 1 << 30;

/// One piece of a file as read on its own, or the whole file.
pub(super) struct Piece {
    pub(super) d: ObjData,
    /// Positive indices past the vertices read so far: checked against the totals at the
    /// end (one pass over the whole file only).
    pub(super) forward: Vec<(usize, u8, i64)>,
    /// Pieces: the largest positive index of each kind and its line.
    pub(super) largest: [(i64, usize); 3],
    /// Pieces: whether some corner counts back from the piece's end ([`REL_BIT`]).
    pub(super) relative: bool,
    /// Pieces: triangles before the first `usemtl` and `s` (they take the previous
    /// piece's), and the material and group the piece ends with (`None`: unchanged).
    pub(super) lead_material: usize,
    pub(super) lead_group: usize,
    pub(super) last_material: Option<u32>,
    pub(super) last_group: Option<u32>,
    pub(super) polygons: u32,
    pub(super) dropped: Repeated,
    pub(super) unknown: Repeated,
    pub(super) bad_s: Repeated,
    pub(super) freeform: Option<usize>,
}

/// Reads the lines of `bytes`, the first of which is line `first_line`. A `piece` leaves
/// what depends on earlier pieces (negative indices, the material and smoothing group in
/// force, the polygon count) for `pieces::join`.
pub(super) fn read(
    bytes: &[u8],
    first_line: usize,
    limits: &Limits,
    piece: bool,
) -> Result<Piece, ParseError> {
    let mut d = ObjData::default();
    let mut material = NONE;
    let mut group = 0u32;
    let mut polygons = 0u32;
    let mut names: HashMap<String, u32> = HashMap::new();
    let mut forward: Vec<(usize, u8, i64)> = Vec::new();
    let mut largest = [(0i64, 0usize); 3];
    let mut relative = false;
    let (mut lead_material, mut lead_group) = (None, None);
    let mut dropped = Repeated::default();
    let mut unknown = Repeated::default();
    let mut bad_s = Repeated::default();
    let mut freeform: Option<usize> = None;
    let mut polygon = Vec::new();
    for line in lines_at(bytes, first_line) {
        let line = line.map_err(|(n, what)| (Some(n), what))?;
        let number = line.number;
        let err = |what: String| (Some(number), what);
        let text: &str = &line.text;
        let (key, rest) = split_key(text);
        match key {
            "v" => {
                let p: [f32; 3] =
                    numbers(rest, text, 3).map_err(|w| err(format!("bad vertex position {w}")))?;
                d.positions.push(p);
            }
            "vt" => {
                let t: [f32; 2] = numbers(rest, text, 1)
                    .map_err(|w| err(format!("bad texture coordinate {w}")))?;
                d.texcoords.push(t);
            }
            "vn" => {
                let n: [f32; 3] =
                    numbers(rest, text, 3).map_err(|w| err(format!("bad normal {w}")))?;
                d.normals.push(n);
            }
            "f" | "fo" => {
                let words = rest.split_ascii_whitespace().count();
                if words < 3 {
                    dropped.add(
                        number,
                        format!(
                            "face '{text}' has {} (at least 3 needed); dropped",
                            count(words, "vertex", "vertices")
                        ),
                    );
                    continue;
                }
                if words > limits.polygon_vertices {
                    return Err(err(format!(
                        "a face with {words} vertices; the limit is {} (raise it with --max-polygon)",
                        limits.polygon_vertices
                    )));
                }
                polygon.clear();
                for word in rest.split_ascii_whitespace() {
                    let mut corner = [NONE; 3];
                    if word.bytes().filter(|&b| b == b'/').count() > 2 || word.starts_with('/') {
                        return Err(err(format!(
                            "bad face '{text}': '{word}' is not v, v/vt, v//vn or v/vt/vn"
                        )));
                    }
                    for (slot, part) in word.split('/').enumerate() {
                        if part.is_empty() {
                            continue;
                        }
                        let i: i64 = part.parse().map_err(|_| {
                            err(format!(
                                "bad face '{text}': '{part}' is not an integer index"
                            ))
                        })?;
                        let (have, name) = match slot {
                            0 => (d.positions.len(), "vertex"),
                            1 => (d.texcoords.len(), "texture coordinate"),
                            _ => (d.normals.len(), "normal"),
                        };
                        if i == 0 {
                            return Err(err(format!(
                                "face '{text}' refers to {name} 0 (OBJ indices start at 1)"
                            )));
                        }
                        if piece {
                            // Counted back from this piece's end, or absolute: resolved by
                            // `pieces::join` (anything out of its range sends the file to one pass).
                            let code = if i < 0 {
                                let r = have as i64 + i;
                                if !(-REL_BIAS..REL_BIAS - 1).contains(&r) {
                                    return Err(err("index out of range".into()));
                                }
                                relative = true;
                                REL_BIT | (r + REL_BIAS) as u32
                            } else {
                                if i > REL_BIT as i64 {
                                    return Err(err("index out of range".into()));
                                }
                                if i > largest[slot].0 {
                                    largest[slot] = (i, number);
                                }
                                (i - 1) as u32
                            };
                            corner[slot] = code;
                            continue;
                        }
                        let resolved = if i < 0 { have as i64 + i } else { i - 1 };
                        if resolved < 0 {
                            return Err(err(format!(
                                "face refers to {name} {i}, but only {} come before this line",
                                count(have, name, &plural(name))
                            )));
                        }
                        if resolved >= have as i64 {
                            forward.push((number, slot as u8, i));
                        }
                        corner[slot] = resolved.min(u32::MAX as i64 - 1) as u32;
                    }
                    polygon.push(Corner {
                        v: corner[0],
                        vt: corner[1],
                        vn: corner[2],
                    });
                }
                for k in 1..polygon.len() - 1 {
                    d.corners
                        .extend_from_slice(&[polygon[0], polygon[k], polygon[k + 1]]);
                    d.tri_material.push(material);
                    d.tri_group.push(group);
                    d.tri_polygon.push(polygons);
                }
                polygons += 1;
                if d.tri_material.len() > limits.triangles {
                    return Err(err(format!(
                        "more than {} triangles (toonvk's limit; raise it with --max-triangles)",
                        limits.triangles
                    )));
                }
            }
            "s" => {
                // A bad group changes nothing: the one in force (maybe a previous piece's)
                // stays, so only a valid line ends a piece's lead.
                let set = match rest {
                    "off" | "0" => Some(0),
                    r => r.parse::<u32>().ok().inspect(|_| d.groups_used = true),
                };
                match set {
                    Some(g) => {
                        lead_group.get_or_insert(d.tri_group.len());
                        group = g;
                    }
                    None => bad_s.add(
                        number,
                        format!("'{text}': smoothing group must be a number or 'off'; ignored"),
                    ),
                }
            }
            "usemtl" => {
                lead_material.get_or_insert(d.tri_material.len());
                let next = names.len() as u32;
                material = *names.entry(rest.to_owned()).or_insert_with(|| {
                    d.material_names.push((rest.to_owned(), number));
                    next
                });
            }
            "mtllib" => d.libraries.push((rest.to_owned(), number)),
            // Lines, points, names and groups are not drawn; the rest are attributes of
            // free-form geometry, rendering and display that toonvk has no use for.
            "l" | "p" | "o" | "g" | "mg" | "usemap" | "maplib" | "lod" | "bevel" | "c_interp"
            | "d_interp" | "shadow_obj" | "trace_obj" | "call" | "csh" => {}
            "vp" | "cstype" | "deg" | "bmat" | "step" | "curv" | "curv2" | "surf" | "parm"
            | "trim" | "hole" | "scrv" | "sp" | "end" | "con" | "ctech" | "stech" => {
                freeform.get_or_insert(number);
            }
            other => unknown.add(number, format!("unknown statement '{other}'; ignored")),
        }
    }
    let triangles = d.tri_material.len();
    Ok(Piece {
        forward,
        largest,
        relative,
        lead_material: lead_material.unwrap_or(triangles),
        lead_group: lead_group.unwrap_or(triangles),
        last_material: lead_material.map(|_| material),
        last_group: lead_group.map(|_| group),
        polygons,
        dropped,
        unknown,
        bad_s,
        freeform,
        d,
    })
}

impl Piece {
    /// The end of a parse: forward references checked, warnings listed, the file's faces
    /// counted.
    pub(super) fn finish(self) -> Result<ObjData, ParseError> {
        let mut d = self.d;
        for (number, slot, i) in self.forward {
            let (have, name) = match slot {
                0 => (d.positions.len(), "vertex"),
                1 => (d.texcoords.len(), "texture coordinate"),
                _ => (d.normals.len(), "normal"),
            };
            if i as usize > have {
                return Err((
                    Some(number),
                    format!(
                        "face refers to {name} {i}, but the file has {}",
                        count(have, name, &plural(name))
                    ),
                ));
            }
        }
        let none = d.tri_material.is_empty();
        let first_dropped = self.dropped.first.first().cloned();
        self.dropped
            .flush(&mut d.warnings, "faces with fewer than 3 vertices dropped");
        self.unknown
            .flush(&mut d.warnings, "unknown statements ignored");
        self.bad_s
            .flush(&mut d.warnings, "bad smoothing groups ignored");
        if let Some(line) = self.freeform {
            d.warnings.push(format!(
                "line {line}: free-form curves and surfaces are not supported; ignored"
            ));
        }
        if none {
            if let Some(first) = first_dropped {
                return Err((
                    None,
                    format!(
                        "contains no faces: every face has fewer than 3 vertices (first: {first})"
                    ),
                ));
            }
        }
        Ok(d)
    }
}

fn plural(name: &str) -> String {
    if name == "vertex" {
        "vertices".into()
    } else {
        format!("{name}s")
    }
}
