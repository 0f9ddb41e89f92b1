//! The style's widgets, generated: one per key of the style schema
//! (`toonvk::style::schema::KEYS`, with its range, choices and documentation), editing the
//! style's TOML tree. Keys of the tree the schema does not list get a widget by their TOML
//! type, so a new style key is on the panel before anyone writes a widget for it.
//!
//! Length: one widget per kind of key, the lists of tables, and the tree paths they edit.

use std::collections::BTreeMap;

use egui::{Rect, Ui};
use toonvk::style::schema::{find, key_paths, Key, KeyKind, KEYS};

/// The sections in the panel's order: the line types first (as rtsc's panel has them),
/// then the schema's order; a key's section is its first path part (`general` for the
/// top-level keys).
pub fn sections() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = vec!["lines"];
    for k in KEYS {
        let s = section_of(k.path);
        if !out.contains(&s) {
            out.push(s);
        }
    }
    out
}

fn section_of(path: &'static str) -> &'static str {
    match path.split_once('.') {
        Some((s, _)) => s,
        None => "general",
    }
}

/// The form's state across frames: where each widget was laid out (by key path).
#[derive(Default)]
pub struct Form {
    /// Each key's widget rectangle in the last frame (tests and the log find widgets by it).
    pub rects: BTreeMap<String, Rect>,
}

impl Form {
    /// Draws section `section`'s widgets for `tree`; returns whether a value changed.
    /// `defaults`: the report style's tree (shown in each tooltip).
    pub fn section(
        &mut self,
        ui: &mut Ui,
        section: &str,
        tree: &mut toml::Value,
        defaults: &toml::Value,
    ) -> bool {
        let mut changed = false;
        for key in KEYS.iter().filter(|k| section_of(k.path) == section) {
            // Keys of list entries are drawn by their list.
            if is_list_entry(key.path) {
                continue;
            }
            changed |= self.key(ui, key, key.path, tree, defaults);
        }
        // Keys the schema does not know, by their TOML type.
        let prefix = if section == "general" {
            String::new()
        } else {
            format!("{section}.")
        };
        for path in key_paths(tree) {
            let in_section = if prefix.is_empty() {
                !path.contains('.')
            } else {
                path.starts_with(&prefix)
            };
            if in_section && find(&path).is_none() {
                changed |= self.unknown(ui, &path, tree);
            }
        }
        changed
    }

    fn key(
        &mut self,
        ui: &mut Ui,
        key: &Key,
        path: &str,
        tree: &mut toml::Value,
        defaults: &toml::Value,
    ) -> bool {
        let label = path.rsplit('.').next().unwrap_or(path).replace('_', " ");
        let tip = tooltip(key, get(defaults, key.path));
        if let KeyKind::Tables { min, max } = key.kind {
            let r = ui.scope(|ui| self.tables(ui, key, path, tree, defaults, (min, max)));
            self.rects.insert(path.to_owned(), r.response.rect);
            return r.inner;
        }
        let present = get(tree, path).is_some();
        if !present && !key.optional {
            return false;
        }
        let mut changed = false;
        let rect = ui
            .horizontal(|ui| {
                ui.label(&label).on_hover_text(&tip);
                if !present {
                    // An optional key, unset: a button sets it to its kind's start value.
                    let set_button = ui.small_button("set").on_hover_text(&tip);
                    if set_button.clicked() {
                        set(tree, path, start_value(key.kind));
                        changed = true;
                    }
                    return set_button.rect;
                }
                let value = get_mut(tree, path).expect("present");
                let r = ui.scope(|ui| widget(ui, key.kind, path, value, &tip));
                changed |= r.inner;
                if key.optional && ui.small_button("unset").clicked() {
                    remove(tree, path);
                    changed = true;
                }
                r.response.rect
            })
            .inner;
        // The value's widget (a click there operates it).
        self.rects.insert(path.to_owned(), rect);
        changed
    }

    #[allow(clippy::too_many_arguments)]
    fn tables(
        &mut self,
        ui: &mut Ui,
        key: &Key,
        path: &str,
        tree: &mut toml::Value,
        defaults: &toml::Value,
        (min, max): (usize, usize),
    ) -> bool {
        let mut changed = false;
        let entries: Vec<&Key> = KEYS
            .iter()
            .filter(|k| {
                k.path
                    .strip_prefix(key.path)
                    .is_some_and(|rest| rest.starts_with('.') && !rest[1..].contains('.'))
            })
            .collect();
        let Some(toml::Value::Array(items)) = get_mut(tree, path) else {
            return false;
        };
        let n = items.len();
        let mut remove_at = None;
        for (i, item) in items.iter_mut().enumerate() {
            ui.push_id((path, i), |ui| {
                ui.horizontal(|ui| {
                    ui.label(format!(
                        "{} {}",
                        path.rsplit('.').next().unwrap_or(path),
                        i + 1
                    ))
                    .on_hover_text(key.doc);
                    if n > min && ui.small_button("remove").clicked() {
                        remove_at = Some(i);
                    }
                });
                ui.indent("entry", |ui| {
                    for k in &entries {
                        let sub = &k.path[key.path.len() + 1..];
                        if let Some(v) = item.get_mut(sub) {
                            let tip = tooltip(k, None);
                            let label = sub.replace('_', " ");
                            ui.horizontal(|ui| {
                                ui.label(label).on_hover_text(&tip);
                                let id = format!("{path}.{i}.{sub}");
                                let r = ui.scope(|ui| widget(ui, k.kind, &id, v, &tip));
                                changed |= r.inner;
                                if i == 0 {
                                    self.rects.insert(k.path.to_owned(), r.response.rect);
                                }
                            });
                        }
                    }
                });
            });
        }
        if let Some(i) = remove_at {
            items.remove(i);
            changed = true;
        }
        if items.len() < max && ui.small_button(format!("add to {path}")).clicked() {
            let copy = items
                .last()
                .cloned()
                .or_else(|| get(defaults, key.path).and_then(|d| d.as_array()?.first().cloned()));
            if let Some(c) = copy {
                items.push(c);
                changed = true;
            }
        }
        changed
    }

    fn unknown(&mut self, ui: &mut Ui, path: &str, tree: &mut toml::Value) -> bool {
        let mut changed = false;
        let label = path.rsplit('.').next().unwrap_or(path).replace('_', " ");
        let Some(value) = get_mut(tree, path) else {
            return false;
        };
        let response = ui
            .horizontal(|ui| {
                let tip = "not in the style schema (toonvk::style::schema::KEYS)";
                let r = ui.label(format!("{label} (?)")).on_hover_text(tip);
                {
                    let kind = match value {
                        toml::Value::Boolean(_) => KeyKind::Bool,
                        toml::Value::Integer(_) => KeyKind::Int {
                            min: i64::MIN,
                            max: i64::MAX,
                        },
                        toml::Value::Float(_) => KeyKind::Float {
                            min: f32::MIN,
                            max: f32::MAX,
                        },
                        toml::Value::Array(a) => KeyKind::Floats {
                            len: a.len(),
                            min: f32::MIN,
                            max: f32::MAX,
                        },
                        _ => KeyKind::Text,
                    };
                    changed |= widget(ui, kind, path, value, tip);
                }
                r
            })
            .response;
        self.rects.insert(path.to_owned(), response.rect);
        changed
    }
}

/// Whether `path` is a key of a list-of-tables entry in the schema (`lighting.lights.kind`).
fn is_list_entry(path: &str) -> bool {
    KEYS.iter().any(|k| {
        matches!(k.kind, KeyKind::Tables { .. })
            && path
                .strip_prefix(k.path)
                .is_some_and(|rest| rest.starts_with('.'))
    })
}

/// The hover text: the documentation, the default and what is allowed.
fn tooltip(key: &Key, default: Option<&toml::Value>) -> String {
    let allowed = match key.kind {
        KeyKind::Int { min, max } => format!("{min} to {max}"),
        KeyKind::Float { min, max } => format!("{min} to {max}"),
        KeyKind::Floats { len, min, max } => format!("{len} numbers, {min} to {max}"),
        KeyKind::IntChoice(c) => c
            .iter()
            .map(|v| v.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        KeyKind::Choice(c) => c.join(", "),
        KeyKind::Rgb { max } => format!("linear RGB, 0 to {max} each"),
        KeyKind::Rgba => "linear RGBA, 0 to 1 each".into(),
        KeyKind::Tables { min, max } => format!("{min} to {max} entries"),
        KeyKind::Colors { max } => format!("up to {max} colours"),
        KeyKind::Bool => "on or off".into(),
        KeyKind::Text | KeyKind::File => "text".into(),
    };
    let default = match default {
        Some(v) => v.to_string(),
        None if key.optional => "unset".into(),
        None => "-".into(),
    };
    format!(
        "{}: {}\ndefault {default}; allowed {allowed}",
        key.path, key.doc
    )
}

/// One value's widget; returns whether it changed.
fn widget(ui: &mut Ui, kind: KeyKind, id: &str, value: &mut toml::Value, tip: &str) -> bool {
    use egui::{DragValue, Slider};
    let before = value.clone();
    match (kind, &mut *value) {
        (KeyKind::Bool, toml::Value::Boolean(b)) => {
            ui.checkbox(b, "").on_hover_text(tip);
        }
        (KeyKind::Int { min, max }, toml::Value::Integer(i)) => {
            ui.add(DragValue::new(i).range(min..=max))
                .on_hover_text(tip);
        }
        (KeyKind::IntChoice(choices), toml::Value::Integer(i)) => {
            egui::ComboBox::from_id_salt(id)
                .selected_text(i.to_string())
                .show_ui(ui, |ui| {
                    for &c in choices {
                        ui.selectable_value(i, c, c.to_string());
                    }
                });
        }
        (KeyKind::Float { min, max }, v) => {
            if let Some(mut f) = v.as_float().or_else(|| v.as_integer().map(|i| i as f64)) {
                let r = if (max - min) <= 360.0 {
                    ui.add(Slider::new(&mut f, min as f64..=max as f64))
                } else {
                    let speed = (f.abs() * 0.01).max(0.01);
                    ui.add(
                        DragValue::new(&mut f)
                            .range(min as f64..=max as f64)
                            .speed(speed),
                    )
                };
                r.on_hover_text(tip);
                *v = toml::Value::Float(f);
            }
        }
        (KeyKind::Floats { min, max, .. }, toml::Value::Array(items)) => {
            for item in items.iter_mut() {
                if let Some(mut f) = item.as_float() {
                    ui.add(
                        DragValue::new(&mut f)
                            .range(min as f64..=max as f64)
                            .speed(0.01),
                    )
                    .on_hover_text(tip);
                    *item = toml::Value::Float(f);
                }
            }
        }
        (KeyKind::Choice(choices), toml::Value::String(s)) => {
            egui::ComboBox::from_id_salt(id)
                .selected_text(s.as_str())
                .show_ui(ui, |ui| {
                    for &c in choices {
                        ui.selectable_value(s, c.to_owned(), c);
                    }
                });
        }
        (KeyKind::Rgb { max }, v @ toml::Value::Array(_)) => color_rgb(ui, v, max, tip),
        (KeyKind::Rgba, toml::Value::Array(items)) if items.len() == 4 => {
            let [r, g, b, a] = floats::<4>(items);
            // egui's Rgba is linear and premultiplied; the style's colour is straight.
            let mut rgba = egui::Rgba::from_rgba_unmultiplied(r, g, b, a);
            egui::color_picker::color_edit_button_rgba(
                ui,
                &mut rgba,
                egui::color_picker::Alpha::OnlyBlend,
            )
            .on_hover_text(tip);
            let c = rgba.to_rgba_unmultiplied();
            for (item, f) in items.iter_mut().zip(c) {
                *item = toml::Value::Float(f.clamp(0.0, 1.0) as f64);
            }
        }
        (KeyKind::Colors { max }, toml::Value::Array(items)) => {
            let mut remove_at = None;
            for (i, item) in items.iter_mut().enumerate() {
                ui.push_id(i, |ui| {
                    color_rgb(ui, item, 1.0, tip);
                    if ui.small_button("x").clicked() {
                        remove_at = Some(i);
                    }
                });
            }
            if let Some(i) = remove_at {
                items.remove(i);
            }
            if items.len() < max && ui.small_button("+").on_hover_text(tip).clicked() {
                items.push(toml::Value::Array(vec![toml::Value::Float(0.5); 3]));
            }
        }
        (KeyKind::Text | KeyKind::File, toml::Value::String(s)) => {
            ui.add(egui::TextEdit::singleline(s).desired_width(140.0))
                .on_hover_text(tip);
        }
        (_, other) => {
            ui.label(other.to_string()).on_hover_text(tip);
        }
    }
    *value != before
}

/// A colour button (egui's picker: it shows and takes sRGB, holds linear) and its three
/// linear values, which may pass 1 up to `max`.
fn color_rgb(ui: &mut Ui, value: &mut toml::Value, max: f32, tip: &str) {
    let toml::Value::Array(items) = value else {
        return;
    };
    if items.len() != 3 {
        return;
    }
    let mut c = floats::<3>(items);
    let mut shown = c.map(|v| v.clamp(0.0, 1.0));
    if egui::color_picker::color_edit_button_rgb(ui, &mut shown)
        .on_hover_text(tip)
        .changed()
    {
        c = shown;
    }
    if max > 1.0 {
        for v in &mut c {
            ui.add(
                egui::DragValue::new(v)
                    .range(0.0..=max)
                    .speed(0.005)
                    .max_decimals(3),
            );
        }
    }
    for (item, f) in items.iter_mut().zip(c) {
        *item = toml::Value::Float(f as f64);
    }
}

fn floats<const N: usize>(items: &[toml::Value]) -> [f32; N] {
    let mut out = [0.0; N];
    for (o, v) in out.iter_mut().zip(items) {
        *o = v
            .as_float()
            .or_else(|| v.as_integer().map(|i| i as f64))
            .unwrap_or(0.0) as f32;
    }
    out
}

/// The first value an optional key takes when set from the panel.
fn start_value(kind: KeyKind) -> toml::Value {
    match kind {
        KeyKind::Rgb { .. } => toml::Value::Array(vec![toml::Value::Float(0.8); 3]),
        _ => toml::Value::String(String::new()),
    }
}

/// The leaves that differ between two trees, with their new values (`path = value`).
pub fn changes(before: &toml::Value, after: &toml::Value) -> Vec<String> {
    let mut out = Vec::new();
    for path in key_paths(after) {
        let (b, a) = (get(before, &path), get(after, &path));
        if b != a {
            if let Some(a) = a {
                out.push(format!("{path} = {a}"));
            }
        }
    }
    for path in key_paths(before) {
        if get(after, &path).is_none() && get(before, &path).is_some() {
            out.push(format!("{path} unset"));
        }
    }
    out
}

/// The value at `path` (`a.b.c`), if any.
pub fn get<'t>(tree: &'t toml::Value, path: &str) -> Option<&'t toml::Value> {
    path.split('.').try_fold(tree, |node, part| node.get(part))
}

/// The value at `path`, to change.
pub fn get_mut<'t>(tree: &'t mut toml::Value, path: &str) -> Option<&'t mut toml::Value> {
    path.split('.')
        .try_fold(tree, |node, part| node.get_mut(part))
}

/// Sets `path` (making its section if missing).
pub fn set(tree: &mut toml::Value, path: &str, value: toml::Value) {
    let (section, key) = match path.rsplit_once('.') {
        Some((s, k)) => (Some(s), k),
        None => (None, path),
    };
    let node = match section {
        Some(s) => s.split('.').fold(tree, |node, part| {
            node.as_table_mut()
                .expect("a section")
                .entry(part)
                .or_insert_with(|| toml::Value::Table(Default::default()))
        }),
        None => tree,
    };
    if let Some(t) = node.as_table_mut() {
        t.insert(key.to_owned(), value);
    }
}

fn remove(tree: &mut toml::Value, path: &str) {
    if let Some((section, key)) = path.rsplit_once('.') {
        if let Some(t) = get_mut(tree, section).and_then(|s| s.as_table_mut()) {
            t.remove(key);
        }
    } else if let Some(t) = tree.as_table_mut() {
        t.remove(path);
    }
}
