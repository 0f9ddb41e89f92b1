//! An OBJ file parsed on every core: cut into pieces at line ends, each piece read on its
//! own (`parse::read`), and the pieces joined in file order into exactly what one pass over
//! the file gives. What a piece cannot know alone (negative indices that count back into
//! earlier pieces, the material and smoothing group in force at its start, the polygon
//! count) is settled in the join. A file with any error is read again in one pass, so the
//! first error in file order is the one reported.

use std::collections::HashMap;

use rayon::prelude::*;

use super::parse::{read, Corner, ObjData, ParseError, Piece, NONE, REL_BIAS, REL_BIT};
use super::text::{continues, without_bom};
use crate::files::Limits;

/// Smallest piece of a file parsed on its own core: below this, one piece.
const PIECE_BYTES: usize = 256 * 1024;

/// At most this many pieces, whatever the number of cores (the result does not depend on
/// it: pieces are joined in file order into what one pass over the file gives).
const MAX_PIECES: usize = 16;

/// Parses OBJ `bytes`. Files over [`PIECE_BYTES`] are cut at line ends into pieces parsed
/// on every core and joined in order; a file with any error, or a reference the join finds
/// out of range, is parsed again in one pass for the first error in file order.
pub fn parse(bytes: &[u8], limits: &Limits) -> Result<ObjData, ParseError> {
    parse_in_pieces(bytes, limits, PIECE_BYTES)
}

/// [`parse`] with pieces of about `piece_bytes`.
fn parse_in_pieces(
    bytes: &[u8],
    limits: &Limits,
    piece_bytes: usize,
) -> Result<ObjData, ParseError> {
    let body = without_bom(bytes);
    let cuts = cut(body, piece_bytes);
    if cuts.len() > 1 {
        let pieces: Vec<Result<Piece, ParseError>> = cuts
            .par_iter()
            .map(|(range, line)| read(&body[range.clone()], *line, limits, true))
            .collect();
        if let Some(whole) = join(pieces, limits) {
            return whole.finish();
        }
    }
    read(body, 1, limits, false)?.finish()
}

/// Byte ranges of about `piece_bytes` each, cut after a line end (not inside a `\`
/// continuation), with the number of each one's first line.
fn cut(body: &[u8], piece_bytes: usize) -> Vec<(std::ops::Range<usize>, usize)> {
    let pieces = (body.len() / piece_bytes.max(1)).clamp(1, MAX_PIECES);
    let mut out = Vec::with_capacity(pieces);
    let (mut start, mut line) = (0, 1);
    for k in 1..pieces {
        let mut end = (body.len() * k / pieces).max(start);
        // To the end of the line, and past any line it continues on.
        loop {
            match memchr::memchr(b'\n', &body[end..]) {
                Some(i) => end += i + 1,
                None => end = body.len(),
            }
            let last_start = memchr::memrchr(b'\n', &body[..end - 1]).map_or(0, |i| i + 1);
            if end == body.len() || !continues(&body[last_start..end - 1]) {
                break;
            }
        }
        if end >= body.len() {
            break;
        }
        out.push((start..end, line));
        line += memchr::memchr_iter(b'\n', &body[start..end]).count();
        start = end;
    }
    out.push((start..body.len(), line));
    out
}

/// The pieces of a file joined in order into what one pass gives, or `None` where a piece
/// has an error or a reference falls outside the file (one pass then names the error).
fn join(pieces: Vec<Result<Piece, ParseError>>, limits: &Limits) -> Option<Piece> {
    let mut pieces = pieces
        .into_iter()
        .collect::<Result<Vec<_>, _>>()
        .ok()?
        .into_iter();
    let mut whole = pieces.next()?;
    if whole.relative && !resolve(&mut whole.d.corners, [0; 3]) {
        return None;
    }
    // The first piece's material indices are already the file's.
    let mut names: HashMap<String, u32> = whole
        .d
        .material_names
        .iter()
        .enumerate()
        .map(|(k, (n, _))| (n.clone(), k as u32))
        .collect();
    let mut material = whole.last_material.unwrap_or(NONE);
    let mut group = whole.last_group.unwrap_or(0);
    for mut p in pieces {
        let base = [
            whole.d.positions.len() as i64,
            whole.d.texcoords.len() as i64,
            whole.d.normals.len() as i64,
        ];
        if p.relative && !resolve(&mut p.d.corners, base) {
            return None;
        }
        // Local material numbers to the file's, in order of first use.
        let remap: Vec<u32> =
            p.d.material_names
                .drain(..)
                .map(|(name, line)| {
                    let next = names.len() as u32;
                    *names.entry(name.clone()).or_insert_with(|| {
                        whole.d.material_names.push((name, line));
                        next
                    })
                })
                .collect();
        for (t, m) in p.d.tri_material.iter_mut().enumerate() {
            *m = if t < p.lead_material {
                material
            } else {
                remap[*m as usize]
            };
        }
        for g in &mut p.d.tri_group[..p.lead_group] {
            *g = group;
        }
        if let Some(m) = p.last_material {
            material = remap[m as usize];
        }
        if let Some(g) = p.last_group {
            group = g;
        }
        for k in &mut p.d.tri_polygon {
            *k += whole.polygons;
        }
        for slot in 0..3 {
            if p.largest[slot].0 > whole.largest[slot].0 {
                whole.largest[slot] = p.largest[slot];
            }
        }
        let w = &mut whole.d;
        w.positions.append(&mut p.d.positions);
        w.texcoords.append(&mut p.d.texcoords);
        w.normals.append(&mut p.d.normals);
        w.corners.append(&mut p.d.corners);
        w.tri_material.append(&mut p.d.tri_material);
        w.tri_group.append(&mut p.d.tri_group);
        w.tri_polygon.append(&mut p.d.tri_polygon);
        w.groups_used |= p.d.groups_used;
        w.libraries.append(&mut p.d.libraries);
        whole.polygons += p.polygons;
        whole.dropped.extend(p.dropped);
        whole.unknown.extend(p.unknown);
        whole.bad_s.extend(p.bad_s);
        whole.freeform = whole.freeform.or(p.freeform);
    }
    let d = &whole.d;
    let have = [d.positions.len(), d.texcoords.len(), d.normals.len()];
    if d.tri_material.len() > limits.triangles
        || (0..3).any(|slot| whole.largest[slot].0 as usize > have[slot])
    {
        return None;
    }
    Some(whole)
}

/// Resolves the corners that count back from their piece's end ([`REL_BIT`]) with the
/// counts of the pieces before (`base`: positions, texture coordinates, normals). False
/// where one points before the file's start.
fn resolve(corners: &mut [Corner], base: [i64; 3]) -> bool {
    let fix = |x: &mut u32, base: i64| {
        if *x != NONE && *x & REL_BIT != 0 {
            let r = base + (*x & !REL_BIT) as i64 - REL_BIAS;
            if r < 0 {
                return false;
            }
            *x = r as u32;
        }
        true
    };
    corners
        .iter_mut()
        .all(|c| fix(&mut c.v, base[0]) && fix(&mut c.vt, base[1]) && fix(&mut c.vn, base[2]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Everything a parse gives, comparable.
    fn summary(r: Result<ObjData, ParseError>) -> String {
        match r {
            Ok(d) => format!(
                "{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{}|{:?}|{:?}|{:?}",
                d.positions,
                d.texcoords,
                d.normals,
                d.corners,
                d.tri_material,
                d.tri_group,
                d.tri_polygon,
                d.groups_used,
                d.material_names,
                d.libraries,
                d.warnings
            ),
            Err(e) => format!("error {e:?}"),
        }
    }

    /// A file that exercises what crosses a cut: relative and forward indices, materials
    /// and smoothing groups set in one piece and used in the next, continuations, warnings.
    fn tricky(rows: usize) -> String {
        let mut s = String::from("\u{feff}mtllib a.mtl\n");
        for i in 0..rows {
            s += &format!("v {i} {} 0\nvt 0.{i} 0.5\nvn 0 0 1\n", i % 7);
            if i % 5 == 0 {
                s += &format!("usemtl m{}\n", i % 3);
            }
            if i % 7 == 0 {
                s += &format!("s {}\n", i % 4);
            }
            if i % 11 == 0 {
                s += "bogus statement\nf 1 2\n";
            }
            if i % 13 == 0 {
                s += "s maybe\n"; // a bad group: the one in force stays
            }
            if i >= 3 {
                s += "f -1/-1/-1 -2/-2/-2 \\\n -3/-3/-3 # a comment\n";
                s += &format!("f {} {}//1 {}/1\n", i + 1, i, i - 1);
            }
            if i == rows / 2 {
                s += &format!("f {} 1 2\n", rows); // forward: the last vertex
            }
        }
        s
    }

    #[test]
    fn pieces_join_into_the_one_pass_result() {
        let limits = Limits::default();
        let text = tricky(400);
        let one = summary(parse_in_pieces(text.as_bytes(), &limits, usize::MAX));
        assert!(!one.starts_with("error"), "{one}");
        for piece in [40, 97, 256, 1000, 5000] {
            let pieces = cut(without_bom(text.as_bytes()), piece).len();
            assert!(
                piece > 1000 || pieces == MAX_PIECES,
                "{pieces} pieces of {piece} bytes"
            );
            let got = summary(parse_in_pieces(text.as_bytes(), &limits, piece));
            assert!(got == one, "pieces of {piece} bytes differ from one pass");
        }
    }

    #[test]
    fn errors_in_pieces_are_the_one_pass_errors() {
        let limits = Limits::default();
        let base = tricky(300);
        let cases = [
            // A negative index before the file's start, late in the file.
            format!("{base}f -100000 1 2\n"),
            // A forward index past the end.
            format!("{base}f 1 2 99999\n"),
            // Two errors: the earlier one is named.
            base.replacen("vt 0.200 0.5", "vt x 0.5", 1) + "f 0 1 2\n",
            // Binary data.
            format!("{base}\u{1}\u{2}\n"),
        ];
        for text in &cases {
            let one = summary(parse_in_pieces(text.as_bytes(), &limits, usize::MAX));
            assert!(one.starts_with("error"), "{one}");
            let got = summary(parse_in_pieces(text.as_bytes(), &limits, 100));
            assert!(got == one, "pieces: {:.200}\none pass: {one}", got);
        }
        let small = Limits {
            triangles: 500,
            ..Limits::default()
        };
        let one = summary(parse_in_pieces(base.as_bytes(), &small, usize::MAX));
        assert!(one.contains("more than 500 triangles"), "{one}");
        let got = summary(parse_in_pieces(base.as_bytes(), &small, 100));
        assert!(got == one, "pieces: {:.200}\none pass: {one}", got);
    }
}
