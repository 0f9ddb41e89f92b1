//! The panel's content, as a function of its state and egui's input: the frame's timing,
//! the scene (built-in style, model, saving), then every style section. No window and no
//! Vulkan: the tests drive it with egui's own input events.

use std::path::PathBuf;

use egui::{Color32, RichText};
use toonvk::style::BUILTIN_STYLES;
use toonvk::Style;

use super::style_form::{self, Form};
use super::timing::{self, FrameTimes, GpuTimes};

/// What the user asked for this frame.
#[derive(Debug, PartialEq)]
pub enum PanelAction {
    /// The style, changed by a widget (already validated).
    Style(Box<Style>),
    /// A built-in style chosen from the list.
    Builtin(&'static str),
    /// A model chosen from the list.
    Model(String),
    /// Save the current style as TOML there.
    SaveStyle(PathBuf),
    /// Save the camera (the viewer's `--save-camera` file) and show its render options.
    SaveCamera,
}

/// Upload counters, to show that a change re-uploads only what it needs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Uploads {
    /// Geometry uploads (vertex and index buffers) so far.
    pub geometry: u64,
    /// Material uploads (textures and palettes) so far.
    pub materials: u64,
    /// The panel's own texture uploads (egui's font atlas).
    pub panel: u64,
}

/// The panel's state between frames.
pub struct PanelState {
    /// The style shown, as its TOML tree (edited in place; applied when valid).
    pub tree: toml::Value,
    /// The style last given by the viewer, and its tree (an edit not yet valid is kept
    /// until the viewer's style changes).
    given_style: Style,
    given: toml::Value,
    /// The report style's tree: each key's default.
    defaults: toml::Value,
    /// Why the last edit was not applied.
    pub error: Option<String>,
    /// The style widgets and where they are.
    pub form: Form,
    /// Where "save style" writes.
    pub style_path: String,
    /// Models to choose from: built-ins, then files beside the current model.
    pub models: Vec<String>,
    /// The model shown.
    pub model: String,
    /// A line for the user: what was saved, and the command line that renders the view.
    pub message: Option<String>,
    /// Frame times on the CPU.
    pub frames: FrameTimes,
    /// What the renderer measured.
    pub gpu: GpuTimes,
    /// Upload counters.
    pub uploads: Uploads,
    /// Every style section opened (true) or closed (false) on the next frame.
    pub open_all: Option<bool>,
}

impl PanelState {
    /// The panel for `style` on `model`.
    pub fn new(style: &Style, model: &str) -> Self {
        let tree = toml::Value::try_from(style).expect("a style is TOML");
        Self {
            given_style: style.clone(),
            given: tree.clone(),
            tree,
            defaults: toml::Value::try_from(Style::report()).expect("a style is TOML"),
            error: None,
            form: Form::default(),
            style_path: "toonvk-style.toml".into(),
            models: model_choices(model),
            model: model.to_owned(),
            message: None,
            frames: FrameTimes::default(),
            gpu: GpuTimes::default(),
            uploads: Uploads::default(),
            open_all: None,
        }
    }

    /// Shows `style` (changed elsewhere: a key, a reload, a built-in), unless it is what
    /// the panel holds already.
    pub fn show_style(&mut self, style: &Style) {
        // Every frame: compared as a struct, made a tree only when it changed.
        if *style == self.given_style {
            return;
        }
        self.given_style = style.clone();
        let tree = toml::Value::try_from(style).expect("a style is TOML");
        if tree != self.given {
            self.tree = tree.clone();
            self.given = tree;
            self.error = None;
        }
    }

    /// Shows `model` as the one chosen.
    pub fn show_model(&mut self, model: &str) {
        if self.model != model {
            self.model = model.to_owned();
            self.models = model_choices(model);
        }
    }
}

/// The built-in models, then model files in the directory of `current` (a file).
pub fn model_choices(current: &str) -> Vec<String> {
    let mut out: Vec<String> = mesh::shapes::BUILTINS
        .iter()
        .map(|(name, _)| format!("builtin:{name}"))
        .collect();
    let path = std::path::Path::new(current);
    if path.is_file() {
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
        let dir = dir.unwrap_or(std::path::Path::new("."));
        if let Ok(entries) = std::fs::read_dir(dir) {
            let mut files: Vec<String> = entries
                .filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| mesh::format::Format::from_extension(p).is_some())
                .map(|p| p.to_string_lossy().into_owned())
                .collect();
            files.sort();
            out.extend(files);
        }
    }
    if !out.iter().any(|m| m == current) {
        out.push(current.to_owned());
    }
    out
}

/// Lays out the panel for one frame; returns what the user asked for.
pub fn show(ctx: &egui::Context, state: &mut PanelState) -> Vec<PanelAction> {
    let mut actions = Vec::new();
    egui::SidePanel::left("toonvk panel")
        .resizable(true)
        .default_width(330.0)
        .show(ctx, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.heading("toonvk");
                ui.label(RichText::new("F1 hides this panel").weak());
                frame_section(ui, state);
                scene_section(ui, state, &mut actions);
                if let Some(e) = &state.error {
                    ui.colored_label(Color32::from_rgb(230, 80, 60), format!("not applied: {e}"));
                }
                ui.horizontal(|ui| {
                    ui.label("style");
                    for (text, open) in [("expand all", true), ("collapse all", false)] {
                        let r = ui.small_button(text);
                        state.form.rects.insert(format!("button:{text}"), r.rect);
                        if r.clicked() {
                            state.open_all = Some(open);
                        }
                    }
                });
                let mut changed = false;
                let open_all = state.open_all.take();
                for section in style_form::sections() {
                    let header = egui::CollapsingHeader::new(section)
                        .id_salt(("section", section))
                        .default_open(section == "lines")
                        .open(open_all);
                    let r = header.show(ui, |ui| {
                        let defaults = &state.defaults;
                        state.form.section(ui, section, &mut state.tree, defaults)
                    });
                    state
                        .form
                        .rects
                        .insert(format!("section:{section}"), r.header_response.rect);
                    changed |= r.body_returned.unwrap_or(false);
                }
                if changed {
                    match style_of(&state.tree) {
                        Ok(s) => {
                            for c in style_form::changes(&state.given, &state.tree) {
                                log::info!(target: "toonvk::panel", "set {c}");
                            }
                            state.error = None;
                            actions.push(PanelAction::Style(Box::new(s)));
                        }
                        Err(e) => state.error = Some(e),
                    }
                }
            });
        });
    actions
}

/// The style a tree describes, validated (the message names the key).
pub fn style_of(tree: &toml::Value) -> Result<Style, String> {
    let style: Style = tree
        .clone()
        .try_into()
        .map_err(|e: toml::de::Error| e.message().to_owned())?;
    style.validate()?;
    Ok(style)
}

fn frame_section(ui: &mut egui::Ui, state: &mut PanelState) {
    egui::CollapsingHeader::new("frame timing")
        .default_open(true)
        .show(ui, |ui| {
            state.frames.graph(ui);
            egui::Grid::new("timing").num_columns(2).show(ui, |ui| {
                for (label, value) in timing::rows(&state.frames, &state.gpu) {
                    ui.label(label);
                    ui.label(value);
                    ui.end_row();
                }
                let u = state.uploads;
                ui.label("uploads");
                ui.label(format!(
                    "geometry {}, materials {}, panel {}",
                    u.geometry, u.materials, u.panel
                ));
                ui.end_row();
            });
        });
}

fn scene_section(ui: &mut egui::Ui, state: &mut PanelState, actions: &mut Vec<PanelAction>) {
    egui::CollapsingHeader::new("scene")
        .default_open(true)
        .show(ui, |ui| {
            let name = state
                .tree
                .get("name")
                .and_then(|n| n.as_str())
                .unwrap_or("")
                .to_owned();
            ui.horizontal(|ui| {
                ui.label("built-in style");
                egui::ComboBox::from_id_salt("builtin style")
                    .selected_text(&name)
                    .show_ui(ui, |ui| {
                        for &s in BUILTIN_STYLES {
                            if ui.selectable_label(s == name, s).clicked() {
                                actions.push(PanelAction::Builtin(s));
                            }
                        }
                    });
            });
            ui.horizontal(|ui| {
                ui.label("model");
                egui::ComboBox::from_id_salt("model")
                    .selected_text(short(&state.model))
                    .width(220.0)
                    .show_ui(ui, |ui| {
                        for m in &state.models {
                            if ui.selectable_label(*m == state.model, short(m)).clicked() {
                                actions.push(PanelAction::Model(m.clone()));
                            }
                        }
                    });
            });
            ui.horizontal(|ui| {
                let r = ui.button("save style");
                state.form.rects.insert("button:save style".into(), r.rect);
                if r.clicked() {
                    actions.push(PanelAction::SaveStyle(PathBuf::from(&state.style_path)));
                }
                ui.add(egui::TextEdit::singleline(&mut state.style_path).desired_width(160.0));
            });
            let r = ui.button("save camera");
            state.form.rects.insert("button:save camera".into(), r.rect);
            if r.clicked() {
                actions.push(PanelAction::SaveCamera);
            }
            if let Some(m) = &state.message {
                ui.label(RichText::new(m).monospace().small());
            }
        });
}

/// The file name of a model path (built-ins as they are).
fn short(model: &str) -> &str {
    model.rsplit('/').next().unwrap_or(model)
}
