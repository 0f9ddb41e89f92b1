//! Which reader a model file needs: chosen by its content first (PLY's `ply` line, GLB's
//! `glTF` magic, a JSON object, STL's size or `solid … facet`), then by its extension; a
//! file that is none of them is an error listing what toonvk reads.

use std::path::Path;

use crate::error::MeshError;

/// A model file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Wavefront OBJ (+ MTL).
    Obj,
    /// Stanford PLY, ASCII or binary.
    Ply,
    /// STL, ASCII or binary.
    Stl,
    /// glTF 2.0 JSON (`.gltf`, buffers and images beside it or in `data:` URIs).
    Gltf,
    /// Binary glTF 2.0 (`.glb`).
    Glb,
}

/// The formats, for messages.
pub const SUPPORTED: &str = "OBJ (.obj), PLY (.ply), STL (.stl), glTF 2.0 (.gltf, .glb)";

impl Format {
    /// Its name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Format::Obj => "OBJ",
            Format::Ply => "PLY",
            Format::Stl => "STL",
            Format::Gltf => "glTF",
            Format::Glb => "GLB",
        }
    }

    /// The format an extension names, if any.
    pub fn from_extension(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "obj" => Format::Obj,
            "ply" => Format::Ply,
            "stl" => Format::Stl,
            "gltf" => Format::Gltf,
            "glb" => Format::Glb,
            _ => return None,
        })
    }
}

/// Whether `bytes` is a binary STL: an 80-byte header, a triangle count, 50 bytes each.
fn binary_stl(bytes: &[u8]) -> bool {
    bytes.len() >= 84 && {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        84 + 50 * n == bytes.len() as u64
    }
}

/// The first bytes with a UTF-8 byte-order mark and leading whitespace skipped.
fn text_start(bytes: &[u8]) -> &[u8] {
    let b = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let skip = b.iter().take_while(|c| c.is_ascii_whitespace()).count();
    &b[skip..]
}

/// What `bytes` (the content of `path`) is, by content, then extension.
pub fn detect(path: &Path, bytes: &[u8]) -> Result<Format, MeshError> {
    let start = text_start(bytes);
    if bytes.starts_with(b"ply\n") || bytes.starts_with(b"ply\r\n") {
        return Ok(Format::Ply);
    }
    if bytes.starts_with(b"glTF") {
        return Ok(Format::Glb);
    }
    if start.starts_with(b"{") {
        return Ok(Format::Gltf);
    }
    if binary_stl(bytes) {
        return Ok(Format::Stl);
    }
    let head = &start[..start.len().min(4096)];
    if head.starts_with(b"solid") && head.windows(5).any(|w| w.eq_ignore_ascii_case(b"facet")) {
        return Ok(Format::Stl);
    }
    let bad = |what: String| MeshError::Parse {
        path: path.to_owned(),
        line: None,
        what,
    };
    match Format::from_extension(path) {
        Some(Format::Obj) => Ok(Format::Obj),
        Some(Format::Ply) => Err(bad(
            "not a PLY file: it does not start with the line 'ply'".into()
        )),
        Some(Format::Glb) => Err(bad(
            "not a GLB file: it does not start with the 'glTF' magic".into(),
        )),
        Some(Format::Gltf) => Err(bad("not a glTF file: it is not a JSON object".into())),
        Some(Format::Stl) => {
            let triangles = (bytes.len() >= 84)
                .then(|| u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]));
            Err(bad(format!(
                "not an STL file: not ASCII STL ('solid' … 'facet') and not binary STL ({} bytes{})",
                bytes.len(),
                match triangles {
                    Some(n) => format!(
                        "; a binary STL of {n} triangles has 84 + 50 × {n} = {} bytes",
                        84 + 50 * n as u64
                    ),
                    None => ", under the 84-byte header".into(),
                }
            )))
        }
        None if looks_like_obj(start) => Ok(Format::Obj),
        None => Err(bad(format!(
            "unknown model format{}; toonvk reads {SUPPORTED}",
            match path.extension() {
                Some(e) => format!(" (extension .{})", e.to_string_lossy()),
                None => String::new(),
            }
        ))),
    }
}

/// Whether text starts like an OBJ file (a comment or one of its statements), for files
/// without a known extension.
fn looks_like_obj(start: &[u8]) -> bool {
    if start.is_empty() {
        return true;
    }
    let word: Vec<u8> = start
        .iter()
        .take_while(|c| !c.is_ascii_whitespace())
        .copied()
        .collect();
    word.starts_with(b"#")
        || matches!(
            &word[..],
            b"v" | b"vt" | b"vn" | b"vp" | b"f" | b"o" | b"g" | b"s" | b"mtllib" | b"usemtl" | b"l"
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn content_decides_before_the_extension() {
        let p = Path::new("a.obj");
        assert_eq!(detect(p, b"ply\nformat ascii 1.0\n").unwrap(), Format::Ply);
        assert_eq!(detect(p, b"glTF\x02\0\0\0").unwrap(), Format::Glb);
        assert_eq!(detect(p, b" {\"asset\":{}}").unwrap(), Format::Gltf);
        assert_eq!(
            detect(p, b"solid x\n facet normal 0 0 1\n").unwrap(),
            Format::Stl
        );
        let mut stl = vec![0u8; 84 + 50];
        stl[80] = 1;
        assert_eq!(detect(p, &stl).unwrap(), Format::Stl);
        assert_eq!(detect(p, b"v 0 0 0\n").unwrap(), Format::Obj);
    }

    #[test]
    fn unknown_content_is_judged_by_the_extension() {
        assert_eq!(
            detect(Path::new("model"), b"# a comment\nv 1 2 3").unwrap(),
            Format::Obj
        );
        let e = detect(Path::new("m.xyz"), b"\x00\x01garbage")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("unknown model format (extension .xyz)") && e.contains("PLY (.ply)"),
            "{e}"
        );
        let e = detect(Path::new("m.stl"), &[0u8; 100])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("not an STL file") && e.contains("100 bytes"),
            "{e}"
        );
        let e = detect(Path::new("m.ply"), b"plyx").unwrap_err().to_string();
        assert!(e.contains("not a PLY file"), "{e}");
    }
}
