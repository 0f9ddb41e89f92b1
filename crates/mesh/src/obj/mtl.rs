//! A tolerant MTL reader: each line that cannot be understood is a warning naming the
//! file, line and key, and every other value and material is kept (a single typo must not
//! turn a 38-material model grey).

use super::text::{lines, split_key, Repeated};

/// One `newmtl` block: what toonvk uses of it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MtlMaterial {
    /// `newmtl` name.
    pub name: String,
    /// 1-based line of `newmtl`.
    pub line: usize,
    /// `Kd`.
    pub diffuse: Option<[f32; 3]>,
    /// `Ks`.
    pub specular: Option<[f32; 3]>,
    /// `Ns`.
    pub shininess: Option<f32>,
    /// `map_Kd` file name as written (options removed), with its line.
    pub diffuse_map: Option<(String, usize)>,
}

/// The materials of an MTL file and the warnings about its lines ("line N: …").
pub fn parse(bytes: &[u8]) -> (Vec<MtlMaterial>, Vec<String>) {
    let mut out: Vec<MtlMaterial> = Vec::new();
    let mut warnings = Vec::new();
    let mut orphan_warned = false;
    let mut unknown = Repeated::default();
    let mut binary = Repeated::default();
    let mut bad_values = Repeated::default();
    for line in lines(bytes) {
        let line = match line {
            Ok(l) => l,
            Err((n, what)) => {
                binary.add(n, format!("{what}; line ignored"));
                continue;
            }
        };
        let n = line.number;
        let text: &str = &line.text;
        let (key, rest) = split_key(text);
        if key == "newmtl" {
            if rest.is_empty() {
                warnings.push(format!("line {n}: newmtl without a name; named 'unnamed'"));
            }
            let name = if rest.is_empty() { "unnamed" } else { rest };
            if out.iter().any(|m| m.name == name) {
                warnings.push(format!(
                    "line {n}: material '{name}' is defined again; the first definition is used"
                ));
            }
            out.push(MtlMaterial {
                name: name.to_owned(),
                line: n,
                ..Default::default()
            });
            continue;
        }
        let Some(m) = out.last_mut() else {
            if !orphan_warned {
                warnings.push(format!("line {n}: '{key}' before any newmtl; ignored"));
                orphan_warned = true;
            }
            continue;
        };
        let mut bad = |why: String| {
            bad_values.add(
                n,
                format!(
                    "{key}: {why}; line ignored (material '{}' keeps its other values)",
                    m.name
                ),
            )
        };
        match key {
            "Kd" | "Ks" => match colour(rest) {
                Ok(c) if key == "Kd" => m.diffuse = Some(c),
                Ok(c) => m.specular = Some(c),
                Err(why) => bad(why),
            },
            "Ns" => match number(rest) {
                Ok(x) if x >= 0.0 => m.shininess = Some(x),
                Ok(x) => bad(format!("shininess {x} is negative")),
                Err(why) => bad(why),
            },
            "map_Kd" => match map_file(rest) {
                Some(f) => m.diffuse_map = Some((f, n)),
                None => bad("no file name".into()),
            },
            // Checked for form, not used: a bad value is still worth a warning.
            "Ka" | "Ke" | "Tf" => {
                if let Err(why) = colour(rest) {
                    bad(why)
                }
            }
            "d" | "Tr" | "Ni" | "illum" | "sharpness" | "Pr" | "Pm" | "Ps" | "Pc" | "Pcr"
            | "aniso" | "anisor" => {
                let value = rest.strip_prefix("-halo").unwrap_or(rest).trim();
                if let Err(why) = number(value) {
                    bad(why)
                }
            }
            k if k.starts_with("map_")
                || matches!(k, "bump" | "disp" | "decal" | "refl" | "norm") => {}
            other => unknown.add(n, format!("unknown key '{other}'; ignored")),
        }
    }
    bad_values.flush(&mut warnings, "lines with bad values ignored");
    binary.flush(&mut warnings, "lines with binary data ignored");
    unknown.flush(&mut warnings, "unknown keys ignored");
    (out, warnings)
}

/// One finite number.
fn number(rest: &str) -> Result<f32, String> {
    let mut words = rest.split_ascii_whitespace();
    let w = words.next().ok_or("no value")?;
    let x: f32 = w.parse().map_err(|_| format!("'{w}' is not a number"))?;
    if !x.is_finite() {
        return Err(format!("'{w}' is not finite"));
    }
    Ok(x)
}

/// `r g b` or a single grey value, finite.
fn colour(rest: &str) -> Result<[f32; 3], String> {
    let words: Vec<&str> = rest.split_ascii_whitespace().collect();
    if matches!(words.first(), Some(&"spectral") | Some(&"xyz")) {
        return Err(format!("'{}' colours are not supported", words[0]));
    }
    let values = words
        .iter()
        .map(|w| match w.parse::<f32>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(format!("'{w}' is not finite")),
            Err(_) => Err(format!("'{w}' is not a number")),
        })
        .collect::<Result<Vec<f32>, String>>()?;
    match values[..] {
        [g] => Ok([g; 3]),
        [r, g, b] => Ok([r, g, b]),
        [] => Err("no value".into()),
        _ => Err(format!("expected 1 or 3 numbers, found {}", values.len())),
    }
}

/// The file of a `map_*` statement: options (`-bm 1`, `-o u v w`, `-clamp on` …) removed,
/// the remaining words joined (file names may hold spaces).
fn map_file(rest: &str) -> Option<String> {
    let words: Vec<&str> = rest.split_ascii_whitespace().collect();
    let mut i = 0;
    while i < words.len() && words[i].starts_with('-') && words[i].len() > 1 {
        let takes = match words[i] {
            "-mm" => 2,
            "-o" | "-s" | "-t" => {
                // 1 to 3 numbers
                let mut k = 0;
                while k < 3
                    && words
                        .get(i + 1 + k)
                        .is_some_and(|w| w.parse::<f32>().is_ok())
                {
                    k += 1;
                }
                k
            }
            _ => 1,
        };
        i += 1 + takes;
    }
    let file = words.get(i..)?.join(" ");
    (!file.is_empty()).then_some(file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_line_keeps_everything_else() {
        let text = b"newmtl a\n\tKa 0.0000 0.0000 0.0000c\n\tKd 1 0 0\nnewmtl b\nKd abc\nKs 0.5\nNs 10\n# caf\xE9\nmap_Kd -bm 1 -o 0 0 my tex.png\n";
        let (m, w) = parse(text);
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].diffuse, Some([1.0, 0.0, 0.0]));
        assert_eq!(m[1].diffuse, None);
        assert_eq!(m[1].specular, Some([0.5; 3]));
        assert_eq!(m[1].shininess, Some(10.0));
        assert_eq!(m[1].diffuse_map, Some(("my tex.png".into(), 9)));
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(
            w[0].starts_with("line 2: Ka: '0.0000c' is not a number"),
            "{w:?}"
        );
        assert!(
            w[1].starts_with("line 5: Kd: 'abc' is not a number"),
            "{w:?}"
        );
    }
}
