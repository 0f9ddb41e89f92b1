//! What the mouse and keys do in the viewer: the orbit camera and the effect toggles.

use glam::Vec3;
use toonvk::light::{Light, LightKind};
use toonvk::style::{Interpolation, LineKind, Style, LINE_KINDS};
use toonvk::Camera;
use winit::event::MouseButton;
use winit::keyboard::{Key, NamedKey};

/// The key map, printed by `H` and in the README.
pub const KEYMAP: &[(&str, &str)] = &[
    ("left drag", "rotate about the model"),
    ("right / middle drag", "pan"),
    ("wheel / two-finger scroll", "zoom"),
    ("F", "frame the model (fit distance, no pan)"),
    ("R", "reset the camera"),
    ("O", "outline on/off"),
    ("I", "terminator rim (the report's) on/off"),
    ("V", "view rim (Fresnel) on/off"),
    ("P", "specular on/off"),
    ("B", "cel bands on/off"),
    ("+ / -", "more / fewer bands"),
    ("A", "band anti-aliasing (fwidth) on/off"),
    ("X", "texture on/off"),
    ("M", "flat / smooth interpolation"),
    ("C", "contours on/off"),
    ("G", "suggestive contours on/off"),
    ("1", "ridges on/off"),
    ("2", "valleys on/off"),
    ("3", "apparent ridges on/off"),
    ("4", "principal highlights on/off"),
    ("5", "suggestive highlights on/off"),
    ("6", "creases on/off"),
    ("7", "boundaries on/off"),
    ("8", "material boundaries on/off"),
    ("arrow keys", "move the light"),
    ("L", "directional / point light"),
    ("Tab", "next built-in style"),
    ("S", "save a screenshot (PNG of the swapchain image)"),
    (
        "K",
        "save the camera (--save-camera file) and print it as render options",
    ),
    (
        "F1",
        "control panel on/off: every style key, the lists, saving, frame timing",
    ),
    ("H or ?", "print this key map"),
    ("Esc / Q", "quit"),
];

/// Prints the key map.
pub fn print_keymap() {
    println!("toonvk view keys:");
    for (k, what) in KEYMAP {
        println!("  {k:<26} {what}");
    }
}

/// The orbit camera driven by the mouse.
pub struct Orbit {
    /// The camera now.
    pub camera: Camera,
    initial: Camera,
    button: Option<MouseButton>,
    last: Option<(f64, f64)>,
}

impl Orbit {
    /// Starts at `camera`.
    pub fn new(camera: Camera) -> Self {
        Self {
            camera,
            initial: camera,
            button: None,
            last: None,
        }
    }

    /// A button went down or up.
    pub fn button(&mut self, button: MouseButton, pressed: bool) {
        self.button = if pressed { Some(button) } else { None };
    }

    /// The cursor moved to (x, y); `fit` is the current distance, `height` the window's.
    pub fn moved(&mut self, x: f64, y: f64, distance: f32, height: u32) -> bool {
        let Some((lx, ly)) = self.last.replace((x, y)) else {
            return false;
        };
        let (dx, dy) = ((x - lx) as f32, (y - ly) as f32);
        match self.button {
            Some(MouseButton::Left) => {
                self.camera.yaw_deg -= dx * 0.4;
                self.camera.pitch_deg = (self.camera.pitch_deg + dy * 0.4).clamp(-89.0, 89.0);
                true
            }
            Some(MouseButton::Right | MouseButton::Middle) => {
                // Pan in the view plane, scaled so the model follows the cursor.
                let dir = self.camera.direction();
                let right = Vec3::Y.cross(dir).normalize_or(Vec3::X);
                let up = dir.cross(right);
                let per_pixel = 2.0 * distance * (self.camera.fov_y_deg.to_radians() / 2.0).tan()
                    / height.max(1) as f32;
                self.camera.pan += (-right * dx + up * dy) * per_pixel;
                true
            }
            _ => false,
        }
    }

    /// Zooms by `steps` wheel notches (positive: closer).
    pub fn zoom(&mut self, steps: f32, distance: f32) {
        self.camera.distance = Some((distance * 0.9f32.powf(steps)).max(1e-4));
    }

    /// `F`: fit distance, no pan.
    pub fn frame(&mut self) {
        self.camera.distance = None;
        self.camera.pan = Vec3::ZERO;
    }

    /// `R`: back to the start.
    pub fn reset(&mut self) {
        self.camera = self.initial;
    }
}

/// The light as angles in view space, so the arrow keys move it around the model.
#[derive(Clone, Copy, Debug)]
pub struct LightControl {
    /// Degrees to the right of the view axis.
    pub azimuth: f32,
    /// Degrees above it.
    pub elevation: f32,
    /// Directional or point.
    pub kind: LightKind,
}

impl LightControl {
    /// From a style's first light.
    pub fn from_light(l: &Light) -> Self {
        // The direction toward the light.
        let t = -l.vector.normalize_or(Vec3::NEG_Z);
        Self {
            azimuth: t.x.atan2(t.z).to_degrees(),
            elevation: t.y.clamp(-1.0, 1.0).asin().to_degrees(),
            kind: l.kind,
        }
    }

    /// The light for a model `distance` away.
    pub fn light(&self, base: &Light, distance: f32) -> Light {
        let (a, e) = (self.azimuth.to_radians(), self.elevation.to_radians());
        let toward = Vec3::new(e.cos() * a.sin(), e.sin(), e.cos() * a.cos());
        let vector = match self.kind {
            LightKind::Directional => -toward,
            // A point light on the same side, as far from the model as the camera.
            LightKind::Point => Vec3::new(0.0, 0.0, -distance) + toward * distance,
        };
        Light {
            kind: self.kind,
            vector,
            ..*base
        }
    }
}

/// A key's effect.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Action {
    /// Quit.
    Quit,
    /// Fit.
    Frame,
    /// Reset camera.
    Reset,
    /// Toggle the outline pass.
    Outline,
    /// Toggle the terminator rim.
    Terminator,
    /// Toggle the Fresnel rim.
    Rim,
    /// Toggle specular.
    Specular,
    /// Toggle bands.
    Bands,
    /// One more band.
    MoreBands,
    /// One fewer band.
    FewerBands,
    /// Toggle band anti-aliasing.
    BandAa,
    /// Toggle textures.
    Texture,
    /// Flat / smooth.
    Flat,
    /// Toggle one line type.
    Lines(LineKind),
    /// Move the light.
    Light(f32, f32),
    /// Directional / point.
    LightKind,
    /// Next style.
    NextStyle,
    /// Screenshot.
    Screenshot,
    /// Save the camera to a file and print it as options.
    SaveCamera,
    /// Key map.
    Help,
    /// Show / hide the control panel.
    Panel,
}

impl Action {
    /// Whether holding the key repeats the action (the light and the band count move in
    /// steps); toggles, the style cycle and screenshots act once per press, so a key the
    /// system auto-repeats (a held key, or a slow machine between press and release) does
    /// not flip them back and forth.
    pub fn repeats(&self) -> bool {
        matches!(
            self,
            Action::Light(..) | Action::MoreBands | Action::FewerBands
        )
    }
}

/// The action bound to `key`, if any.
pub fn action(key: &Key) -> Option<Action> {
    Some(match key {
        Key::Named(NamedKey::Escape) => Action::Quit,
        Key::Named(NamedKey::F1) => Action::Panel,
        Key::Named(NamedKey::Tab) => Action::NextStyle,
        Key::Named(NamedKey::ArrowLeft) => Action::Light(-10.0, 0.0),
        Key::Named(NamedKey::ArrowRight) => Action::Light(10.0, 0.0),
        Key::Named(NamedKey::ArrowUp) => Action::Light(0.0, 10.0),
        Key::Named(NamedKey::ArrowDown) => Action::Light(0.0, -10.0),
        Key::Character(c) => match c.to_lowercase().as_str() {
            "q" => Action::Quit,
            "f" => Action::Frame,
            "r" => Action::Reset,
            "o" => Action::Outline,
            "i" => Action::Terminator,
            "v" => Action::Rim,
            "p" => Action::Specular,
            "b" => Action::Bands,
            "+" | "=" => Action::MoreBands,
            "-" | "_" => Action::FewerBands,
            "a" => Action::BandAa,
            "x" => Action::Texture,
            "m" => Action::Flat,
            "c" => Action::Lines(LineKind::Contour),
            "g" => Action::Lines(LineKind::Suggestive),
            "1" => Action::Lines(LineKind::Ridge),
            "2" => Action::Lines(LineKind::Valley),
            "3" => Action::Lines(LineKind::ApparentRidge),
            "4" => Action::Lines(LineKind::PrincipalHighlight),
            "5" => Action::Lines(LineKind::SuggestiveHighlight),
            "6" => Action::Lines(LineKind::Crease),
            "7" => Action::Lines(LineKind::Boundary),
            "8" => Action::Lines(LineKind::MaterialBoundary),
            "l" => Action::LightKind,
            "s" => Action::Screenshot,
            "k" => Action::SaveCamera,
            "h" | "?" => Action::Help,
            _ => return None,
        },
        _ => return None,
    })
}

/// The switchable effects, applied on top of the style each frame.
#[derive(Clone, Copy, Debug)]
pub struct Toggles {
    /// Outline pass.
    pub outline: bool,
    /// Terminator rim.
    pub terminator: bool,
    /// Fresnel rim.
    pub rim: bool,
    /// Specular.
    pub specular: bool,
    /// Bands.
    pub bands: bool,
    /// Band count when on.
    pub band_count: u32,
    /// Band anti-aliasing.
    pub band_aa: bool,
    /// Texture.
    pub texture: bool,
    /// Flat interpolation.
    pub flat: bool,
    /// Each line type on or off ([`LineKind`] order).
    pub lines: [bool; LINE_KINDS],
}

impl Toggles {
    /// The style's own settings.
    pub fn from_style(s: &Style) -> Self {
        Self {
            outline: s.outline.enabled,
            terminator: s.terminator.enabled,
            rim: s.rim.enabled,
            specular: s.lighting.specular.iter().any(|&c| c > 0.0),
            bands: s.bands.count > 0,
            band_count: if s.bands.count > 0 { s.bands.count } else { 4 },
            band_aa: s.bands.antialias,
            texture: s.texture.enabled,
            flat: s.shading.interpolation == Interpolation::Flat,
            lines: LineKind::ALL.map(|k| s.lines.enabled(k)),
        }
    }

    /// `style` with the toggles applied.
    pub fn apply(&self, style: &Style) -> Style {
        let mut s = style.clone();
        s.outline.enabled = self.outline;
        s.terminator.enabled = self.terminator;
        s.rim.enabled = self.rim;
        if !self.specular {
            s.lighting.specular = [0.0; 3];
        }
        s.bands.count = if self.bands { self.band_count } else { 0 };
        s.bands.antialias = self.band_aa;
        s.texture.enabled = self.texture;
        for kind in LineKind::ALL {
            s.lines.set(kind, self.lines[kind.index()]);
        }
        s.shading.interpolation = if self.flat {
            Interpolation::Flat
        } else {
            Interpolation::Smooth
        };
        s
    }

    /// A short summary for the window title.
    pub fn summary(&self) -> String {
        let bands = format!(
            "{} bands{}",
            self.band_count,
            if self.band_aa { " aa" } else { "" }
        );
        [
            (self.outline, "outline"),
            (self.terminator, "terminator"),
            (self.rim, "rim"),
            (self.specular, "specular"),
            (self.bands, bands.as_str()),
            (self.texture, "texture"),
            (self.flat, "flat"),
        ]
        .into_iter()
        .chain(LineKind::ALL.map(|k| (self.lines[k.index()], k.name())))
        .filter(|(on, _)| *on)
        .map(|(_, name)| name)
        .collect::<Vec<_>>()
        .join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_stepping_actions_repeat() {
        assert!(Action::Light(10.0, 0.0).repeats());
        assert!(Action::MoreBands.repeats());
        assert!(!Action::NextStyle.repeats());
        assert!(!Action::Outline.repeats());
        assert!(!Action::Screenshot.repeats());
    }
}
