//! The viewer's control panel (F1, or `--panel` to start with it): every style key, line
//! type and threshold, the scene's lists and saving, and live frame timing.
//!
//! egui lays it out ([`ui`], [`style_form`], [`timing`]) from winit's events (egui-winit);
//! its tessellated triangles go to toonvk's own overlay pass (`toonvk::overlay`), drawn in
//! the frame's rendering scope through vk-core's recorder, on both present paths. Hidden,
//! the panel runs nothing: no egui frame, no draw, no timestamp queries.

pub mod style_form;
pub mod timing;
pub mod ui;

#[cfg(test)]
mod tests;

use std::collections::BTreeMap;

use toonvk::overlay::OverlayVertex;
use winit::event::WindowEvent;
use winit::window::Window;

use ui::{PanelAction, PanelState};

/// Frames after which the panel's debug log says its layout has settled.
const SETTLED: u64 = 10;

/// One frame of the panel for the renderer: its triangles and texture changes.
#[derive(Default)]
pub struct PanelPaint {
    /// egui's scale: pixels per point.
    pub pixels_per_point: f32,
    /// Meshes in drawing order.
    pub meshes: Vec<PanelMesh>,
    /// Textures to set before drawing.
    pub set: Vec<TextureSet>,
    /// Textures to forget after drawing.
    pub free: Vec<u64>,
}

/// One mesh of the panel (egui's, its vertices as the overlay's).
pub struct PanelMesh {
    /// Clip rectangle in points: min x, min y, max x, max y.
    pub clip: [f32; 4],
    /// Its texture.
    pub texture: u64,
    /// Its vertices.
    pub vertices: Vec<OverlayVertex>,
    /// Its triangles.
    pub indices: Vec<u32>,
}

/// A texture's new pixels (egui's delta).
pub struct TextureSet {
    /// Which texture.
    pub id: u64,
    /// Where in it (None: the whole texture).
    pub at: Option<[u32; 2]>,
    /// Size of the pixels.
    pub size: [u32; 2],
    /// sRGB-encoded, premultiplied RGBA bytes.
    pub rgba: Vec<u8>,
}

/// The panel: egui's context and winit glue, and what it shows.
pub struct Panel {
    ctx: egui::Context,
    winit: egui_winit::State,
    /// Shown (F1 switches).
    pub shown: bool,
    /// Its content's state.
    pub state: PanelState,
    logged: BTreeMap<String, (i32, i32)>,
    frames: u64,
}

/// egui's texture ids as the overlay's: managed ones even, user ones odd.
fn texture_id(id: egui::TextureId) -> u64 {
    match id {
        egui::TextureId::Managed(n) => n * 2,
        egui::TextureId::User(n) => n * 2 + 1,
    }
}

impl Panel {
    /// A panel for `window`, hidden unless `shown`.
    pub fn new(window: &Window, state: PanelState, shown: bool) -> Self {
        let ctx = egui::Context::default();
        let winit = egui_winit::State::new(
            ctx.clone(),
            egui::ViewportId::ROOT,
            window,
            Some(window.scale_factor() as f32),
            None,
            None,
        );
        Self {
            ctx,
            winit,
            shown,
            state,
            logged: BTreeMap::new(),
            frames: 0,
        }
    }

    /// Gives `event` to egui; true if egui used it (a click or key on the panel), so the
    /// camera and the key map do not see it.
    pub fn on_event(&mut self, window: &Window, event: &WindowEvent) -> bool {
        if !self.shown {
            return false;
        }
        let response = self.winit.on_window_event(window, event);
        let pointer = matches!(
            event,
            WindowEvent::MouseInput { .. }
                | WindowEvent::MouseWheel { .. }
                | WindowEvent::CursorMoved { .. }
        ) && (self.ctx.is_pointer_over_area() || self.ctx.is_using_pointer());
        let keys =
            matches!(event, WindowEvent::KeyboardInput { .. }) && self.ctx.wants_keyboard_input();
        response.consumed || pointer || keys
    }

    /// Runs one egui frame: the user's actions, and what to draw.
    pub fn frame(&mut self, window: &Window) -> (Vec<PanelAction>, PanelPaint) {
        let input = self.winit.take_egui_input(window);
        let mut actions = Vec::new();
        let state = &mut self.state;
        let output = self.ctx.run(input, |ctx| actions = ui::show(ctx, state));
        self.winit
            .handle_platform_output(window, output.platform_output);
        self.log_widgets();
        let ppp = output.pixels_per_point;
        let mut paint = PanelPaint {
            pixels_per_point: ppp,
            ..Default::default()
        };
        for (id, delta) in &output.textures_delta.set {
            let (size, rgba) = image_bytes(&delta.image);
            paint.set.push(TextureSet {
                id: texture_id(*id),
                at: delta.pos.map(|[x, y]| [x as u32, y as u32]),
                size,
                rgba,
            });
        }
        paint.free = output
            .textures_delta
            .free
            .iter()
            .map(|&id| texture_id(id))
            .collect();
        for p in self.ctx.tessellate(output.shapes, ppp) {
            if let egui::epaint::Primitive::Mesh(mesh) = p.primitive {
                let c = p.clip_rect;
                paint.meshes.push(PanelMesh {
                    clip: [c.min.x, c.min.y, c.max.x, c.max.y],
                    texture: texture_id(mesh.texture_id),
                    vertices: bytemuck::cast_slice(&mesh.vertices).to_vec(),
                    indices: mesh.indices,
                });
            }
        }
        (actions, paint)
    }

    /// Logs where each widget is, when it moves (`RUST_LOG=toonvk::panel=debug`): the
    /// end-to-end test clicks by these lines.
    fn log_widgets(&mut self) {
        self.frames += 1;
        if !log::log_enabled!(target: "toonvk::panel", log::Level::Debug) {
            return;
        }
        let ppp = self.ctx.pixels_per_point();
        for (key, rect) in &self.state.form.rects {
            let c = rect.center();
            let at = ((c.x * ppp) as i32, (c.y * ppp) as i32);
            if self.logged.get(key) != Some(&at) {
                log::debug!(target: "toonvk::panel", "widget {key} at {},{}", at.0, at.1);
                self.logged.insert(key.clone(), at);
            }
        }
        if self.frames == SETTLED {
            // egui sizes some widgets from the frame before: by now the layout holds.
            log::debug!(target: "toonvk::panel", "panel: {SETTLED} frames laid out");
        }
    }
}

/// An egui image as RGBA bytes (sRGB-encoded, premultiplied) and its size.
fn image_bytes(image: &egui::ImageData) -> ([u32; 2], Vec<u8>) {
    match image {
        egui::ImageData::Color(c) => (
            [c.size[0] as u32, c.size[1] as u32],
            bytemuck::cast_slice(&c.pixels).to_vec(),
        ),
    }
}
