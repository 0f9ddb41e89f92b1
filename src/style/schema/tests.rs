//! The schema against the code: every key has an entry, every entry's range and choices are
//! exactly what validation and parsing accept.

use super::{find, key_paths, KeyKind, KEYS};
use crate::style::{builtin, Style, BUILTIN_STYLES};

fn tree(style: &Style) -> toml::Value {
    toml::Value::try_from(style).expect("a style is TOML")
}

/// The style with `value` at `path` (a list of tables' key: set in its first entry).
fn with(style: &Style, path: &str, value: toml::Value) -> Result<Style, String> {
    with_in(style, path, value, false)
}

/// As [`with`]; `last`: a list of tables' key is set in its last entry (ordered lists:
/// the highest value goes last).
fn with_in(style: &Style, path: &str, value: toml::Value, last: bool) -> Result<Style, String> {
    let mut root = tree(style);
    let mut node = &mut root;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        let table = node.as_table_mut().expect("a section");
        if i + 1 == parts.len() {
            table.insert((*part).into(), value);
            break;
        }
        node = table
            .entry(*part)
            .or_insert_with(|| toml::Value::Table(Default::default()));
        if let toml::Value::Array(items) = node {
            node = if last {
                items.last_mut()
            } else {
                items.first_mut()
            }
            .expect("a list with an entry");
        }
    }
    let s: Style = root
        .try_into()
        .map_err(|e: toml::de::Error| e.to_string())?;
    s.validate()?;
    Ok(s)
}

fn num(v: f64) -> toml::Value {
    toml::Value::Float(v)
}

fn nums(v: &[f64]) -> toml::Value {
    toml::Value::Array(v.iter().map(|&x| num(x)).collect())
}

fn past(v: f32, up: bool) -> f64 {
    let step = (v.abs() as f64 * 1e-3).max(1e-3);
    if up {
        v as f64 + step
    } else {
        v as f64 - step
    }
}

#[test]
fn every_key_of_every_builtin_style_has_an_entry() {
    let mut seen = Vec::new();
    for name in BUILTIN_STYLES {
        for path in key_paths(&tree(&builtin(name).unwrap())) {
            assert!(
                find(&path).is_some(),
                "style {name}: key {path} has no entry in style/schema.rs's KEYS"
            );
            seen.push(path);
        }
    }
    for k in KEYS {
        assert!(
            k.optional || seen.iter().any(|p| p == k.path),
            "KEYS lists {} but no style has it",
            k.path
        );
    }
}

#[test]
fn every_range_is_what_validation_allows() {
    // The report style with a listed palette: the colours are checked only with one (and
    // `palette = "list"` needs one).
    let listed = with(&Style::report(), "texture.colors", nums_list(1, 0.5))
        .and_then(|s| with(&s, "texture.palette", "list".into()))
        .unwrap();
    let base = &listed;
    // Some keys are checked only where they apply (the palette's size with a computed
    // palette): a value is out of range if some base style rejects it.
    let computed = with(&Style::report(), "texture.palette", "kmeans".into()).unwrap();
    let bases = [base, &computed];
    for k in KEYS {
        let ok = |v: toml::Value| {
            with(base, k.path, v.clone())
                .unwrap_or_else(|e| panic!("{} = {v}: rejected ({e})", k.path));
        };
        let ok_last = |v: toml::Value| {
            with_in(base, k.path, v.clone(), true)
                .unwrap_or_else(|e| panic!("{} = {v}: rejected ({e})", k.path));
        };
        let bad = |v: toml::Value| {
            assert!(
                bases.iter().any(|b| with(b, k.path, v.clone()).is_err()),
                "{} = {v}: accepted, outside the schema's range",
                k.path
            );
        };
        match k.kind {
            KeyKind::Bool => {
                ok(true.into());
                ok(false.into());
            }
            KeyKind::Int { min, max } => {
                ok(min.into());
                ok(max.into());
                bad((min - 1).into());
                bad((max + 1).into());
            }
            KeyKind::IntChoice(choices) => {
                for &c in choices {
                    ok(c.into());
                }
                bad(3.into());
            }
            KeyKind::Float { min, max } => {
                ok(num(min as f64));
                ok_last(num(max as f64));
                bad(num(past(min, false)));
                bad(num(past(max, true)));
            }
            KeyKind::Floats { len, min, max } => {
                let default = tree_value(base, k.path);
                let arr: Vec<f64> = default
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_float().unwrap())
                    .collect();
                assert_eq!(arr.len(), len, "{}", k.path);
                let mut lo = arr.clone();
                lo[0] = min as f64;
                ok(nums(&lo));
                let mut hi = arr.clone();
                hi[len - 1] = max as f64;
                ok(nums(&hi));
                for i in 0..len {
                    let mut v = arr.clone();
                    v[i] = past(min, false);
                    bad(nums(&v));
                    v[i] = past(max, true);
                    bad(nums(&v));
                }
            }
            KeyKind::Rgb { max } => {
                ok(nums(&[0.0; 3]));
                ok(nums(&[max as f64; 3]));
                bad(nums(&[-0.01, 0.0, 0.0]));
                bad(nums(&[0.0, 0.0, past(max, true)]));
            }
            KeyKind::Rgba => {
                ok(nums(&[0.0; 4]));
                ok(nums(&[1.0; 4]));
                bad(nums(&[-0.01, 0.0, 0.0, 1.0]));
                bad(nums(&[0.0, 0.0, 0.0, 1.01]));
            }
            KeyKind::Choice(choices) => {
                for &c in choices {
                    ok(c.into());
                }
                let e = with(base, k.path, "no-such-choice".into()).unwrap_err();
                let message = e.lines().next().unwrap_or_default();
                let listed: Vec<&str> = message.split('`').skip(3).step_by(2).collect();
                assert_eq!(listed, choices, "{}: the parser's choices ({e})", k.path);
            }
            KeyKind::Text | KeyKind::File => ok("a".into()),
            KeyKind::Tables { min, max } => {
                let first = tree_value(base, k.path).as_array().unwrap()[0].clone();
                let n = |n: usize| toml::Value::Array(vec![first.clone(); n]);
                ok(n(min));
                ok(n(max));
                if min > 0 {
                    bad(n(min - 1));
                }
                bad(n(max + 1));
            }
            KeyKind::Colors { max } => {
                with(&listed, k.path, nums_list(max, 0.5)).unwrap();
                assert!(with(&listed, k.path, nums_list(max + 1, 0.5)).is_err());
                assert!(with(&listed, k.path, nums_list(1, 1.01)).is_err());
            }
        }
    }
}

fn nums_list(n: usize, v: f64) -> toml::Value {
    toml::Value::Array(vec![nums(&[v; 3]); n])
}

/// The value at `path` in `style`'s tree (a list of tables' key: its first entry's).
fn tree_value(style: &Style, path: &str) -> toml::Value {
    let mut node = tree(style);
    for part in path.split('.') {
        if let toml::Value::Array(items) = node {
            node = items[0].clone();
        }
        node = node.as_table().unwrap()[part].clone();
    }
    node
}
