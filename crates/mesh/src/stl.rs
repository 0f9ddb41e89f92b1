//! STL, ASCII and binary, through the `stl_io` reader.
//!
//! STL stores each triangle with its own three corners and a facet normal. Corners at the
//! same position become one vertex; the facet normals are not used (exporters often write
//! zeros): normals are computed with the crease angle, so a CAD part keeps its hard edges
//! and a scan is smooth. STL has no materials, colours or texture coordinates.

use std::path::Path;

use crate::assemble::{build, too_many, triangles};
use crate::error::MeshError;
use crate::files::quietly;
use crate::hash::FastMap;
use crate::material::Material;
use crate::obj::parse::MAX_COORDINATE;
use crate::obj::Loaded;
use crate::LoadOptions;

/// Positions and the triangles' indices into them.
type Triangles = (Vec<[f32; 3]>, Vec<[u32; 3]>);

/// Whether `bytes` has the size of a binary STL: 84 bytes, then 50 per triangle of the
/// count at byte 80 (an ASCII file starting "solid" has a size no such count gives).
fn looks_binary(bytes: &[u8]) -> bool {
    bytes.len() >= 84
        && 84
            + 50 * u64::from(u32::from_le_bytes([
                bytes[80], bytes[81], bytes[82], bytes[83],
            ]))
            == bytes.len() as u64
}

/// Loads an STL file already read from `path`.
pub fn load(path: &Path, bytes: &[u8], options: &LoadOptions) -> Result<Loaded, MeshError> {
    let err = |what: String| MeshError::Parse {
        path: path.to_owned(),
        line: None,
        what,
    };
    // A binary STL may begin its 80-byte header with "solid" (SolidWorks and others
    // write their name there), which readers take for ASCII. Its size says what it is:
    // 84 bytes + 50 per triangle, the count at byte 80. Such a file is read with its first
    // byte blanked (the header is free text nobody reads).
    let renamed;
    let bytes = if looks_binary(bytes) && bytes.starts_with(b"solid") {
        renamed = [b" ", &bytes[1..]].concat();
        &renamed[..]
    } else {
        bytes
    };
    let read = || -> Result<Triangles, MeshError> {
        let mut cursor = std::io::Cursor::new(bytes);
        let reader =
            stl_io::create_stl_reader(&mut cursor).map_err(|e| err(format!("bad STL: {e}")))?;
        let mut positions: Vec<[f32; 3]> = Vec::new();
        let mut ids: FastMap<[u32; 3], u32> = FastMap::default();
        let mut tris = Vec::new();
        for (i, t) in reader.enumerate() {
            let t = t.map_err(|e| err(format!("bad STL: triangle {}: {e}", i + 1)))?;
            if tris.len() == options.limits.triangles {
                return Err(too_many(path, i + 1, options.limits.triangles));
            }
            let mut tri = [0u32; 3];
            for (k, v) in t.vertices.iter().enumerate() {
                let p = v.0;
                if p.iter()
                    .any(|c| !c.is_finite() || c.abs() as f64 > MAX_COORDINATE)
                {
                    return Err(err(format!(
                        "triangle {}: vertex ({}, {}, {}) is not finite or beyond ±{MAX_COORDINATE:e}",
                        i + 1,
                        p[0],
                        p[1],
                        p[2]
                    )));
                }
                // +0.0 and −0.0 are one position.
                let key = p.map(|c| (c + 0.0).to_bits());
                let next = positions.len() as u32;
                tri[k] = *ids.entry(key).or_insert_with(|| {
                    positions.push(p);
                    next
                });
            }
            tris.push(tri);
        }
        Ok((positions, tris))
    };
    let (positions, tris) = quietly(read)
        .map_err(|why| err(format!("the STL reader failed on this file ({why})")))??;
    let tri_material = vec![0; tris.len()];
    let data = triangles(positions, Vec::new(), Vec::new(), &tris);
    let material = Material::none();
    let mesh = build(path, &data, &tri_material, vec![material], options)?;
    Ok(Loaded {
        mesh,
        warnings: Vec::new(),
    })
}
