//! Stanford PLY (ASCII, binary little- and big-endian), through the `ply-rs-bw` reader.
//!
//! The `vertex` element gives positions (`x y z`), normals (`nx ny nz`) and texture
//! coordinates (`u v`, `s t`, `texture_u texture_v`); `face` polygons (`vertex_indices` or
//! `vertex_index`) are triangulated as fans, `tristrips` strips (−1 restarts) as triangles.
//! MeshLab's `comment TextureFile NAME` names the texture. Vertex colours are not drawn
//! (toonvk colours by material): a warning says so.

use std::path::Path;

use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{DefaultElement, Property};

use crate::assemble::{build, triangles};
use crate::error::MeshError;
use crate::files::{count, outside, quietly};
use crate::material::Material;
use crate::obj::parse::MAX_COORDINATE;
use crate::obj::Loaded;
use crate::LoadOptions;

/// A scalar property as a number.
fn scalar(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v as f64,
        Property::UChar(v) => v as f64,
        Property::Short(v) => v as f64,
        Property::UShort(v) => v as f64,
        Property::Int(v) => v as f64,
        Property::UInt(v) => v as f64,
        Property::Float(v) => v as f64,
        Property::Double(v) => v,
        _ => return None,
    })
}

/// A list property as integers (vertex indices); `None` for scalars and float lists.
fn index_list(p: &Property) -> Option<Vec<i64>> {
    Some(match p {
        Property::ListChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListInt(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUInt(v) => v.iter().map(|&x| x as i64).collect(),
        _ => return None,
    })
}

/// In an ASCII PLY every element is one line: the data must have as many lines as the
/// header's elements count. One vertex line too many is otherwise read as the first face
/// and every face after it is off by one line (the reader does not notice).
fn ascii_lines_match_header(bytes: &[u8]) -> Result<(), (Option<usize>, String)> {
    let text = String::from_utf8_lossy(bytes);
    let mut lines = text.lines().enumerate();
    let mut declared: u64 = 0;
    let mut ascii = false;
    let mut end = None;
    for (i, l) in lines.by_ref() {
        let mut w = l.split_whitespace();
        match (w.next(), w.next(), w.next()) {
            (Some("format"), Some("ascii"), _) => ascii = true,
            (Some("element"), Some(_), Some(n)) => {
                declared = declared.saturating_add(n.parse::<u64>().unwrap_or(0))
            }
            (Some("end_header"), _, _) => {
                end = Some(i);
                break;
            }
            _ => {}
        }
    }
    if !ascii || end.is_none() {
        return Ok(());
    }
    let data: Vec<usize> = lines
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, _)| i + 1)
        .collect();
    match (data.len() as u64).cmp(&declared) {
        std::cmp::Ordering::Greater => Err((
            Some(data[declared as usize]),
            format!(
                "bad PLY: {} lines of data, the header declares {declared} elements (one line each): this line is one too many",
                data.len()
            ),
        )),
        std::cmp::Ordering::Less => Err((
            None,
            format!(
                "bad PLY: {} lines of data, the header declares {declared} elements (one line each)",
                data.len()
            ),
        )),
        std::cmp::Ordering::Equal => Ok(()),
    }
}

/// Loads a PLY file already read from `path`.
pub fn load(path: &Path, bytes: &[u8], options: &LoadOptions) -> Result<Loaded, MeshError> {
    let err = |line: Option<usize>, what: String| MeshError::Parse {
        path: path.to_owned(),
        line,
        what,
    };
    if let Err((line, what)) = ascii_lines_match_header(bytes) {
        return Err(err(line, what));
    }
    let parser = Parser::<DefaultElement>::new();
    let ply = quietly(|| parser.read_ply(&mut &bytes[..]))
        .map_err(|why| err(None, format!("the PLY reader failed on this file ({why})")))?
        .map_err(|e| {
            // Its message starts "Line N: " and may go on over several lines (the grammar's
            // expectations): the line goes where every error puts it, the message is
            // its first line, with the text that failed.
            let text = e.to_string();
            let text = match e.line() {
                Some(l) => text.strip_prefix(&format!("Line {l}: ")).unwrap_or(&text),
                None => &text,
            };
            let mut lines = text.lines();
            let first = lines.next().unwrap_or("").trim().trim_end_matches('.');
            let what = match lines.find_map(|l| l.trim().strip_prefix("String: ")) {
                Some(s) => format!("{first} '{}'", s.trim_matches('\'')),
                None => first.to_owned(),
            };
            err(e.line(), format!("bad PLY: {what}"))
        })?;
    let mut warnings = Vec::new();
    let empty = Vec::new();
    let vertex = ply.payload.get("vertex").unwrap_or(&empty);

    // Positions, and normals / texture coordinates where every vertex has them.
    let get = |e: &DefaultElement, k: &str| e.get(k).and_then(scalar);
    let mut positions = Vec::with_capacity(vertex.len());
    for (i, v) in vertex.iter().enumerate() {
        let p = [get(v, "x"), get(v, "y"), get(v, "z")];
        let [Some(x), Some(y), Some(z)] = p else {
            return Err(err(
                None,
                format!("vertex {i} has no numeric x, y and z properties"),
            ));
        };
        if [x, y, z]
            .iter()
            .any(|c| !c.is_finite() || c.abs() > MAX_COORDINATE)
        {
            return Err(err(
                None,
                format!("vertex {i}: coordinate ({x}, {y}, {z}) is not finite or beyond ±{MAX_COORDINATE:e}"),
            ));
        }
        positions.push([x as f32, y as f32, z as f32]);
    }
    let all = |keys: [&str; 3]| -> Vec<[f32; 3]> {
        let n: Option<Vec<[f32; 3]>> = vertex
            .iter()
            .map(|v| {
                let c = keys.map(|k| get(v, k));
                match c {
                    [Some(a), Some(b), Some(c)]
                        if a.is_finite() && b.is_finite() && c.is_finite() =>
                    {
                        Some([a as f32, b as f32, c as f32])
                    }
                    _ => None,
                }
            })
            .collect();
        n.unwrap_or_default()
    };
    let normals = all(["nx", "ny", "nz"]);
    let mut texcoords = Vec::new();
    for (u, v) in [
        ("u", "v"),
        ("s", "t"),
        ("texture_u", "texture_v"),
        ("texture_s", "texture_t"),
    ] {
        let uv: Option<Vec<[f32; 2]>> = vertex
            .iter()
            .map(|e| match (get(e, u), get(e, v)) {
                (Some(a), Some(b)) if a.is_finite() && b.is_finite() => Some([a as f32, b as f32]),
                _ => None,
            })
            .collect();
        if let Some(uv) = uv.filter(|t| !t.is_empty()) {
            texcoords = uv;
            break;
        }
    }
    if vertex
        .first()
        .is_some_and(|v| v.contains_key("red") || v.contains_key("diffuse_red"))
    {
        warnings.push(format!(
            "{}: vertex colours are not drawn (toonvk colours by material)",
            path.display()
        ));
    }

    // Faces (fans) and triangle strips.
    let n = positions.len() as i64;
    let mut tris: Vec<[u32; 3]> = Vec::new();
    let mut dropped = 0usize;
    let limit = options.limits.polygon_vertices;
    let index = |k: i64, what: &str, i: usize| {
        if (0..n).contains(&k) {
            Ok(k as u32)
        } else {
            Err(err(
                None,
                format!(
                    "{what} {i}: vertex index {k} is out of range (the file has {})",
                    count(n as usize, "vertex", "vertices")
                ),
            ))
        }
    };
    for (i, f) in ply.payload.get("face").unwrap_or(&empty).iter().enumerate() {
        let Some(list) = ["vertex_indices", "vertex_index"]
            .iter()
            .find_map(|k| f.get(*k).and_then(index_list))
        else {
            return Err(err(
                None,
                format!("face {i} has no integer list property vertex_indices"),
            ));
        };
        if list.len() > limit {
            return Err(err(
                None,
                format!(
                    "face {i} has {} vertices; the limit is {limit} (raise it with --max-polygon)",
                    list.len()
                ),
            ));
        }
        if list.len() < 3 {
            dropped += 1;
            continue;
        }
        let first = index(list[0], "face", i)?;
        for k in 1..list.len() - 1 {
            tris.push([
                first,
                index(list[k], "face", i)?,
                index(list[k + 1], "face", i)?,
            ]);
        }
        if tris.len() > options.limits.triangles {
            return Err(crate::assemble::too_many(
                path,
                tris.len(),
                options.limits.triangles,
            ));
        }
    }
    for (i, s) in ply
        .payload
        .get("tristrips")
        .unwrap_or(&empty)
        .iter()
        .enumerate()
    {
        let Some(list) = s.get("vertex_indices").and_then(index_list) else {
            continue;
        };
        for run in list.split(|&k| k < 0) {
            for k in 2..run.len() {
                let (a, b, c) = (run[k - 2], run[k - 1], run[k]);
                // Every other triangle of a strip is wound the other way.
                let t = if k % 2 == 0 { [a, b, c] } else { [b, a, c] };
                tris.push([
                    index(t[0], "strip", i)?,
                    index(t[1], "strip", i)?,
                    index(t[2], "strip", i)?,
                ]);
            }
        }
    }
    if dropped > 0 {
        warnings.push(format!(
            "{}: {} with fewer than 3 vertices dropped",
            path.display(),
            count(dropped, "face", "faces")
        ));
    }

    // MeshLab writes the texture as a comment.
    let dir = path.parent().map(Path::to_owned).unwrap_or_default();
    let texture = ply.header.comments.iter().find_map(|c| {
        let name = c.trim().strip_prefix("TextureFile")?.trim();
        (!name.is_empty()).then(|| name.to_owned())
    });
    let mut material = Material::none();
    if let Some(name) = texture {
        let full = dir.join(&name);
        if texcoords.is_empty() {
            warnings.push(format!(
                "{}: texture {name} named but the vertices have no texture coordinates",
                path.display()
            ));
        } else if !full.is_file() {
            warnings.push(format!(
                "{}: texture {} not found; using the diffuse colour",
                path.display(),
                full.display()
            ));
        } else {
            if outside(&dir, Path::new(&name)) {
                warnings.push(format!(
                    "{}: texture {} is outside the model's folder",
                    path.display(),
                    full.display()
                ));
            }
            material.name = name;
            // The texture is the colour, as an MTL's Kd 1 1 1 with map_Kd.
            material.diffuse = Some([1.0; 3]);
            material.diffuse_texture = Some(full);
        }
    }
    let tri_material = vec![0; tris.len()];
    let data = triangles(positions, normals, texcoords, &tris);
    let mesh = build(path, &data, &tri_material, vec![material], options)?;
    Ok(Loaded { mesh, warnings })
}
