//! The value parsers of the command line: each turns a typed value into what the renderer
//! takes or a message naming what is wrong (clap adds the option and exits 2).

/// `WxH`: a width and a height from 1 to 16384.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("'{s}': expected WIDTHxHEIGHT, e.g. 1280x720"))?;
    let w: u32 = w
        .trim()
        .parse()
        .map_err(|_| format!("'{s}': width '{w}' is not a whole number"))?;
    let h: u32 = h
        .trim()
        .parse()
        .map_err(|_| format!("'{s}': height '{h}' is not a whole number"))?;
    if w == 0 || h == 0 || w > 16384 || h > 16384 {
        return Err(format!("'{s}': width and height must be 1 to 16384"));
    }
    Ok((w, h))
}

/// A finite number from `lo` to `hi`.
pub fn number_in(s: &str, lo: f32, hi: f32) -> Result<f32, String> {
    s.trim()
        .parse::<f32>()
        .ok()
        .filter(|x| (lo..=hi).contains(x))
        .ok_or_else(|| format!("'{s}': allowed {lo} to {hi}"))
}

/// `--msaa`: a power of two up to 64 (the device's own limits are checked when it is open).
pub fn parse_samples(s: &str) -> Result<u32, String> {
    let n: u32 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}': expected 1, 2, 4, 8, 16, 32 or 64"))?;
    toonvk::headless::samples_flag(n).map_err(|e| e.to_string())?;
    Ok(n)
}

/// `--lines`: line types (`contours`, `suggestive`, `ridges`, …, comma-separated; `all`
/// for every type) or `none`.
pub fn check_lines(s: &str) -> Result<String, String> {
    for kind in s.split(',').map(str::trim) {
        if !(matches!(kind, "none" | "all") || toonvk::style::LineKind::from_name(kind).is_some()) {
            return Err(format!(
                "unknown line type '{kind}'; allowed: {}, all, none",
                line_kind_names()
            ));
        }
    }
    Ok(s.to_owned())
}

/// The line types' names, comma-separated.
pub fn line_kind_names() -> String {
    toonvk::style::LineKind::ALL
        .iter()
        .map(|k| k.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// A `--light` value, checked when the command line is read.
pub fn check_light(s: &str) -> Result<String, String> {
    toonvk::Light::parse(s).map(|_| s.to_owned())
}

/// `1048576`, `512K`, `64M`, `2G` (binary multiples).
pub fn parse_bytes(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let (digits, shift) = match t.char_indices().last() {
        Some((i, 'k' | 'K')) => (&t[..i], 10),
        Some((i, 'm' | 'M')) => (&t[..i], 20),
        Some((i, 'g' | 'G')) => (&t[..i], 30),
        _ => (t, 0),
    };
    digits
        .parse::<u64>()
        .ok()
        .filter(|&n| n > 0)
        .and_then(|n| n.checked_mul(1 << shift))
        .ok_or_else(|| format!("'{s}': expected a size such as 512M or 4G"))
}

/// An sRGB colour (`#rrggbb` or `R,G,B` from 0 to 1), returned linear (what the
/// renderer computes in).
pub fn parse_rgb(s: &str) -> Result<[f32; 3], String> {
    if s.trim().starts_with('#') {
        let [r, g, b, _] = toonvk::style::color::parse_hex(s)?;
        return Ok([r, g, b]);
    }
    let srgb: [f32; 3] = {
        let v: Vec<f32> = s
            .split(',')
            .map(|c| {
                c.trim()
                    .parse::<f32>()
                    .ok()
                    .filter(|x| (0.0..=1.0).contains(x))
            })
            .collect::<Option<_>>()
            .ok_or_else(|| format!("'{s}': expected #rrggbb or R,G,B with each from 0 to 1"))?;
        <[f32; 3]>::try_from(v).map_err(|_| format!("'{s}': expected three components R,G,B"))?
    };
    Ok(srgb.map(toonvk::style::srgb_to_linear))
}

/// The sheet kinds as the command line takes them, each with its help: the names and
/// texts are `toonvk::sheet::SheetKind`'s own (one definition).
pub fn sheet_kind() -> impl clap::builder::TypedValueParser<Value = toonvk::sheet::SheetKind> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    use toonvk::sheet::SheetKind;
    PossibleValuesParser::new(SheetKind::ALL.map(|k| PossibleValue::new(k.name()).help(k.about())))
        .map(|s| s.parse::<SheetKind>().expect("one of the listed names"))
}
