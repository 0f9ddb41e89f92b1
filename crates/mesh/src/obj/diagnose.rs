//! Finds the line behind a tobj error.
//!
//! tobj reports what went wrong but not where. On failure the file is scanned again with
//! the same rules, and the first line that breaks the rule named by the error is reported.

/// Returns the 1-based line (if found) and a one-line description for `err` in `text`.
pub fn locate(text: &[u8], err: tobj::LoadError) -> (Option<usize>, String) {
    use tobj::LoadError as E;
    let text = String::from_utf8_lossy(text);
    let (mut nv, mut nvt, mut nvn) = (0usize, 0usize, 0usize);
    let totals = count(&text);
    for (k, raw) in text.lines().enumerate() {
        let line = raw.trim();
        let line_no = Some(k + 1);
        let mut words = line.split_whitespace();
        let Some(key) = words.next() else { continue };
        let args: Vec<&str> = words.collect();
        let floats_ok =
            |n: usize| args.len() >= n && args.iter().take(n).all(|a| a.parse::<f32>().is_ok());
        match (key, err) {
            ("v", E::PositionParseError) if !floats_ok(3) => {
                return (
                    line_no,
                    format!("bad vertex position '{line}' (expected 3 numbers)"),
                )
            }
            ("vn", E::NormalParseError) if !floats_ok(3) => {
                return (line_no, format!("bad normal '{line}' (expected 3 numbers)"))
            }
            ("vt", E::TexcoordParseError) if !floats_ok(1) => {
                return (line_no, format!("bad texture coordinate '{line}'"))
            }
            ("f", E::FaceParseError | E::InvalidPolygon) => {
                if args.len() < 3 {
                    return (line_no, format!("face '{line}' has fewer than 3 vertices"));
                }
                if args.iter().any(|a| {
                    a.split('/')
                        .any(|p| !p.is_empty() && p.parse::<i64>().is_err())
                }) {
                    return (
                        line_no,
                        format!("bad face '{line}' (indices must be integers)"),
                    );
                }
            }
            (
                "f",
                E::FaceVertexOutOfBounds | E::FaceTexCoordOutOfBounds | E::FaceNormalOutOfBounds,
            ) => {
                let (slot, name, so_far, total) = match err {
                    E::FaceVertexOutOfBounds => (0, "vertex", nv, totals.0),
                    E::FaceTexCoordOutOfBounds => (1, "texture coordinate", nvt, totals.1),
                    _ => (2, "normal", nvn, totals.2),
                };
                for a in &args {
                    let Some(Ok(i)) = a
                        .split('/')
                        .nth(slot)
                        .filter(|p| !p.is_empty())
                        .map(str::parse::<i64>)
                    else {
                        continue;
                    };
                    let resolved = if i < 0 { so_far as i64 + i + 1 } else { i };
                    if resolved < 1 || resolved > total as i64 {
                        return (
                            line_no,
                            format!("face refers to {name} {i}, but the file has {total} {name}s"),
                        );
                    }
                }
            }
            _ => {}
        }
        match key {
            "v" => nv += 1,
            "vt" => nvt += 1,
            "vn" => nvn += 1,
            _ => {}
        }
    }
    (None, format!("not a valid OBJ file: {err}"))
}

fn count(text: &str) -> (usize, usize, usize) {
    let mut c = (0, 0, 0);
    for line in text.lines() {
        match line.split_whitespace().next() {
            Some("v") => c.0 += 1,
            Some("vt") => c.1 += 1,
            Some("vn") => c.2 += 1,
            _ => {}
        }
    }
    c
}
