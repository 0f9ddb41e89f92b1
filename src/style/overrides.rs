//! Loading a style by name or file, and `--set key=value` overrides.

use std::path::Path;

use super::{builtin, Style, BUILTIN_STYLES};

/// `NAME` of a built-in style, or a TOML file (keys it omits keep the `report` defaults).
pub fn load_style(spec: &str) -> Result<Style, String> {
    if let Some(s) = builtin(spec) {
        return Ok(s);
    }
    let path = Path::new(spec);
    if !path.exists() {
        return Err(format!(
            "--style {spec}: no such file, and not a built-in style ({})",
            BUILTIN_STYLES.join(", ")
        ));
    }
    let bytes = mesh::files::read_file(path, "style", mesh::files::file_limit())
        .map_err(|e| e.to_string())?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{spec}: not UTF-8 text (byte {} is not valid UTF-8): a style is a TOML file",
            e.utf8_error().valid_up_to()
        )
    })?;
    let mut style: Style = toml::from_str(&text).map_err(|e| {
        // toml's message names the key, the line and what is allowed; keep it on one line.
        let msg = e.message().to_owned();
        match e.span() {
            Some(span) => {
                let line = text[..span.start].matches('\n').count() + 1;
                let source = text.lines().nth(line - 1).unwrap_or("").trim();
                format!("{spec}:{line}: `{source}`: {msg}")
            }
            None => format!("{spec}: {msg}"),
        }
    })?;
    if style.name == "report" {
        style.name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
    }
    // Relative paths in a style file are relative to the file.
    let dir = path.parent().unwrap_or(Path::new("."));
    for p in [&mut style.texture.file, &mut style.tf2.ramp_image]
        .into_iter()
        .flatten()
    {
        if p.is_relative() {
            *p = dir.join(&*p);
        }
    }
    style.validate().map_err(|e| format!("{spec}: {e}"))?;
    Ok(style)
}

/// Applies `key.path=value` (the value in TOML syntax; bare words are strings).
pub fn apply_set(style: &Style, assignment: &str) -> Result<Style, String> {
    let (key, value) = assignment
        .split_once('=')
        .ok_or_else(|| format!("--set {assignment}: expected KEY=VALUE, e.g. bands.count=3"))?;
    let (key, value) = (key.trim(), value.trim());
    let parsed: toml::Value = toml::from_str::<toml::Table>(&format!("v = {value}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(value.to_owned()));
    let mut root = toml::Value::try_from(style).map_err(|e| e.to_string())?;
    let parts: Vec<&str> = key.split('.').collect();
    let mut node = &mut root;
    for (i, part) in parts.iter().enumerate() {
        let table = node.as_table_mut().ok_or_else(|| {
            format!(
                "--set {assignment}: '{}' is not a section",
                parts[..i].join(".")
            )
        })?;
        if i + 1 == parts.len() {
            table.insert((*part).to_owned(), parsed.clone());
            break;
        }
        node = table
            .entry((*part).to_owned())
            .or_insert_with(|| toml::Value::Table(Default::default()));
    }
    let out: Style = root
        .try_into()
        .map_err(|e: toml::de::Error| format!("--set {assignment}: {}", e.message()))?;
    out.validate()
        .map_err(|e| format!("--set {assignment}: {e}"))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_round_trips_through_toml() {
        for name in BUILTIN_STYLES {
            let s = builtin(name).unwrap();
            s.validate().unwrap();
            let text = toml::to_string(&s).unwrap();
            let back: Style = toml::from_str(&text).unwrap();
            assert_eq!(back, s, "{name}");
        }
    }

    #[test]
    fn set_changes_one_key() {
        let s = apply_set(&Style::report(), "bands.count=3").unwrap();
        assert_eq!(s.bands.count, 3);
        let s = apply_set(&s, "shading.model=gooch").unwrap();
        assert_eq!(s.shading.model, crate::style::ShadingModel::Gooch);
        let s = apply_set(&s, "lighting.clamp=[0.1, 0.9]").unwrap();
        assert_eq!(s.lighting.clamp, [0.1, 0.9]);
    }

    #[test]
    fn set_errors_name_the_key_and_the_choices() {
        let e = apply_set(&Style::report(), "bands.cuont=3").unwrap_err();
        assert!(e.contains("cuont") && e.contains("count"), "{e}");
        let e = apply_set(&Style::report(), "shading.model=cartoon").unwrap_err();
        assert!(e.contains("cartoon") && e.contains("gooch"), "{e}");
        let e = apply_set(&Style::report(), "bands.count=lots").unwrap_err();
        assert!(e.contains("bands.count"), "{e}");
        let e = apply_set(&Style::report(), "rim.power=0").unwrap_err();
        assert!(e.contains("rim.power") && e.contains("allowed"), "{e}");
    }
}
