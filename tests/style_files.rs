//! Style files: every built-in style prints as TOML that loads back to itself; unknown
//! keys, wrong types and out-of-range values are errors naming the key.

use std::path::PathBuf;

use toonvk::style::{builtin, BUILTIN_STYLES};
use toonvk::{load_style, Style};

fn write(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("toonvk-style-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn builtin_styles_load_from_their_own_toml() {
    for name in BUILTIN_STYLES {
        let style = builtin(name).unwrap();
        let p = write(
            &format!("{name}.toml"),
            &toml::to_string_pretty(&style).unwrap(),
        );
        let back = load_style(p.to_str().unwrap()).unwrap();
        assert_eq!(back, style, "{name}");
    }
}

#[test]
fn a_partial_file_keeps_the_defaults() {
    let p = write(
        "partial.toml",
        "[bands]\ncount = 3\n\n[shading]\nmodel = \"gooch\"\n",
    );
    let s = load_style(p.to_str().unwrap()).unwrap();
    assert_eq!(s.bands.count, 3);
    assert_eq!(s.lighting, Style::report().lighting);
}

#[test]
fn unknown_key_is_named_with_the_allowed_keys() {
    let p = write("unknown.toml", "[bands]\ncount = 3\nsoftness = 2\n");
    let e = load_style(p.to_str().unwrap()).unwrap_err();
    assert!(
        e.contains("unknown.toml:3") && e.contains("softness") && e.contains("antialias"),
        "{e}"
    );
}

#[test]
fn wrong_type_is_named() {
    let p = write("type.toml", "[outline]\nwidth = \"thick\"\n");
    let e = load_style(p.to_str().unwrap()).unwrap_err();
    assert!(e.contains("type.toml:2") && e.contains("width"), "{e}");
}

#[test]
fn bad_enum_value_lists_the_choices() {
    let p = write("enum.toml", "[shading]\nmodel = \"cartoon\"\n");
    let e = load_style(p.to_str().unwrap()).unwrap_err();
    assert!(
        e.contains("cartoon") && e.contains("phong") && e.contains("mtoon"),
        "{e}"
    );
}

#[test]
fn out_of_range_value_is_named_with_the_range() {
    let p = write("range.toml", "[rim]\npower = -3\n");
    let e = load_style(p.to_str().unwrap()).unwrap_err();
    assert!(e.contains("rim.power") && e.contains("allowed"), "{e}");
    let p = write("range2.toml", "[lighting]\nclamp = [0.9, 0.1]\n");
    let e = load_style(p.to_str().unwrap()).unwrap_err();
    assert!(e.contains("lighting.clamp"), "{e}");
}

#[test]
fn unknown_style_name_lists_the_builtins() {
    let e = load_style("no-such-style").unwrap_err();
    assert!(e.contains("report") && e.contains("gooch"), "{e}");
}

#[test]
fn a_ramp_image_becomes_eight_linear_stops() {
    // A 16×4 ramp: black on the left half, sRGB 188 (linear ≈ 0.5) on the right half.
    let mut pixels = Vec::new();
    for _y in 0..4 {
        for x in 0..16 {
            let v = if x < 8 { 0u8 } else { 188 };
            pixels.extend_from_slice(&[v, v, v, 255]);
        }
    }
    let dir = write("ramp-dummy.txt", "").parent().unwrap().to_owned();
    image::save_buffer(
        dir.join("ramp.png"),
        &pixels,
        16,
        4,
        image::ColorType::Rgba8,
    )
    .unwrap();
    let p = write(
        "ramp.toml",
        "[shading]\nmodel = \"tf2\"\n\n[tf2]\nramp_image = \"ramp.png\"\n",
    );
    let mut s = load_style(p.to_str().unwrap()).unwrap();
    toonvk::style_files::resolve_files(&mut s).unwrap();
    assert_eq!(s.tf2.ramp.len(), 8);
    assert_eq!(s.tf2.ramp[0].color, [0.0; 3]);
    assert!(
        (s.tf2.ramp[7].color[0] - 0.5).abs() < 0.01,
        "{:?}",
        s.tf2.ramp[7]
    );
    assert_eq!(s.tf2.ramp[7].at, 1.0);
}

/// The style table (docs/styles.md) lists every key of every section, and where it states a
/// number or a boolean right after a key, `key` (VALUE…), that is the key's default.
#[test]
fn the_readme_style_table_matches_the_schema() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/styles.md")).unwrap();
    let table: toml::Table = toml::Value::try_from(toonvk::Style::report())
        .unwrap()
        .try_into()
        .unwrap();
    let row = |section: &str| -> String {
        let head = if section.is_empty() {
            "| top level |".to_owned()
        } else {
            format!("| `[{section}]` |")
        };
        readme
            .lines()
            .find(|l| l.starts_with(&head))
            .unwrap_or_else(|| panic!("docs/styles.md's style table has no row {head}"))
            .to_owned()
    };
    let mut checked = 0;
    let mut check = |section: &str, key: &str, value: &toml::Value| {
        let r = row(section);
        let named = format!("`{key}`");
        assert!(
            r.contains(&named),
            "docs/styles.md's [{section}] row does not list `{key}`: {r}"
        );
        // A stated default must be the schema's.
        if let Some(rest) = r.split(&format!("{named} (")).nth(1) {
            let stated: String = rest
                .chars()
                .take_while(|c| !matches!(c, ')' | ',' | ';' | ':'))
                .collect();
            let stated = stated.trim();
            let same = match value {
                toml::Value::Float(f) => stated
                    .parse::<f64>()
                    .map(|s| (s - f).abs() < 1e-6)
                    .unwrap_or(true),
                toml::Value::Integer(i) => stated.parse::<i64>().map(|s| s == *i).unwrap_or(true),
                toml::Value::Boolean(b) => stated.parse::<bool>().map(|s| s == *b).unwrap_or(true),
                _ => true,
            };
            assert!(
                same,
                "docs/styles.md says [{section}] `{key}` ({stated}); the default is {value}"
            );
        }
        checked += 1;
    };
    for (k, v) in &table {
        match v {
            toml::Value::Table(t) => {
                for (key, value) in t {
                    let key = if k == "lighting" && key == "lights" {
                        "[[lighting.lights]]"
                    } else {
                        key
                    };
                    if key == "[[lighting.lights]]" {
                        assert!(row("lighting").contains("`[[lighting.lights]]`"));
                        continue;
                    }
                    check(k, key, value);
                }
            }
            _ => check("", k, v),
        }
    }
    assert!(checked > 50, "{checked} keys checked");
}
