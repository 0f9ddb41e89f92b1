//! The per-frame uniform block (`glsl/frame.glsl`'s `Frame`) and the per-draw material
//! push constants, written byte for byte in the order and layout (std140 / std430) the
//! shaders declare. Every member is a mat4, vec4 or ivec4, so std140 adds no padding.

use glam::{Mat4, Vec3};

use crate::camera::Camera;
use crate::light::Light;
use crate::style::{
    BandMode, Interpolation, LineMethod, ShadingModel, Style, WidthMode, MAX_LIGHTS, MAX_PALETTE,
    MAX_RAMP_STOPS,
};

/// Size of the uniform block in bytes: 4 mat4, 21 vec4, 8 ramp stops, 16 palette colours,
/// 2 vec4 per light.
pub const FRAME_UNIFORMS_SIZE: usize =
    4 * 64 + (21 + MAX_RAMP_STOPS + MAX_PALETTE + 2 * MAX_LIGHTS) * 16;

/// The outline's widths this frame: (line width px, hull offset px, hull offset in model
/// units). In `world` mode the style's width holds at the distance that fits the model and
/// scales as 1/distance from there.
pub fn outline_widths(
    camera: &Camera,
    style: &Style,
    bounds: &mesh::Bounds,
    size: [u32; 2],
) -> (f32, f32, f32) {
    let aspect = size[0] as f32 / size[1].max(1) as f32;
    let fit = camera.fit_distance(bounds, aspect);
    let distance = camera.distance_for(bounds, aspect);
    let w = style.outline.width;
    // Model units per pixel at the fitting distance.
    let pixel = 2.0 * fit * (camera.fov_y_deg.to_radians() / 2.0).tan() / size[1].max(1) as f32;
    match style.outline.width_mode {
        WidthMode::Px => (w, w / 2.0, w / 2.0 * pixel),
        WidthMode::World => (
            w * fit / distance,
            w / 2.0 * fit / distance,
            w / 2.0 * pixel,
        ),
    }
}

/// Appends std140 members.
#[derive(Default)]
struct Std140(Vec<u8>);

impl Std140 {
    fn mat4(&mut self, m: Mat4) {
        for f in m.to_cols_array() {
            self.0.extend_from_slice(&f.to_le_bytes());
        }
    }
    fn vec4(&mut self, v: [f32; 4]) {
        for f in v {
            self.0.extend_from_slice(&f.to_le_bytes());
        }
    }
    fn ivec4(&mut self, v: [i32; 4]) {
        for i in v {
            self.0.extend_from_slice(&i.to_le_bytes());
        }
    }
}

fn on(b: bool) -> f32 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// The bytes of `Frame` for one picture of `size` pixels. `palette` holds the texture
/// palette (sRGB, at most 16 colours; empty = off).
pub fn frame_bytes(
    camera: &Camera,
    style: &Style,
    bounds: &mesh::Bounds,
    size: [u32; 2],
    palette: &[[f32; 3]],
    feature_size: f32,
) -> Vec<u8> {
    let aspect = size[0] as f32 / size[1].max(1) as f32;
    let (view, proj) = camera.matrices(bounds, aspect);
    let model = Mat4::IDENTITY;
    let normal_matrix = (view * model).inverse().transpose();
    let mut w = Std140::default();
    w.mat4(view);
    w.mat4(proj);
    w.mat4(model);
    w.mat4(normal_matrix);
    w.vec4([
        size[0] as f32,
        size[1] as f32,
        1.0 / size[0].max(1) as f32,
        1.0 / size[1].max(1) as f32,
    ]);
    let lights: Vec<&Light> = style.lighting.lights.iter().take(MAX_LIGHTS).collect();
    w.ivec4([
        match style.shading.model {
            ShadingModel::Phong => 0,
            ShadingModel::Gooch => 1,
            ShadingModel::Tf2 => 2,
            ShadingModel::Mtoon => 3,
            ShadingModel::Unlit => 4,
        },
        (style.shading.interpolation == Interpolation::Flat) as i32,
        lights.len() as i32,
        (style.bands.mode == BandMode::Report) as i32,
    ]);
    let l = &style.lighting;
    let v3 = |v: [f32; 3], x: f32| [v[0], v[1], v[2], x];
    w.vec4(v3(l.ambient, 0.0));
    w.vec4(v3(l.specular, l.shininess));
    let t = &style.terminator;
    w.vec4([t.low, t.high, t.amount, on(t.enabled)]);
    w.vec4([
        style.bands.count as f32,
        l.clamp[0],
        l.clamp[1],
        on(style.bands.antialias),
    ]);
    w.vec4(style.outline.color);
    let r = &style.rim;
    w.vec4(v3(r.color, on(r.enabled)));
    w.vec4([r.power, r.lift, r.light_mask, r.up_bias]);
    let up = view.transform_vector3(Vec3::Y).normalize_or(Vec3::Y);
    w.vec4([up.x, up.y, up.z, 0.0]);
    let g = &style.gooch;
    w.vec4([g.blue, g.yellow, g.alpha, g.beta]);
    let tf = &style.tf2;
    let stops = &tf.ramp[..tf.ramp.len().min(MAX_RAMP_STOPS)];
    w.vec4([tf.alpha, tf.beta, tf.gamma, stops.len() as f32]);
    for i in 0..MAX_RAMP_STOPS {
        match stops.get(i) {
            Some(s) => w.vec4(v3(s.color, s.at)),
            None => w.vec4([0.0; 4]),
        }
    }
    w.vec4([style.mtoon.shift, style.mtoon.toony, 0.0, 0.0]);
    w.vec4(v3(style.mtoon.shade_color, 0.0));
    let palette = &palette[..palette.len().min(MAX_PALETTE)];
    w.vec4([
        on(style.texture.enabled),
        style.texture.levels as f32,
        palette.len() as f32,
        0.0,
    ]);
    for i in 0..MAX_PALETTE {
        w.vec4(palette.get(i).map(|&c| v3(c, 1.0)).unwrap_or([0.0; 4]));
    }
    for i in 0..MAX_LIGHTS {
        match lights.get(i) {
            Some(light) => {
                w.vec4(light.as_vec4());
                let c = light.color * light.intensity;
                w.vec4([c.x, c.y, c.z, 1.0]);
            }
            None => {
                w.vec4([0.0; 4]);
                w.vec4([0.0; 4]);
            }
        }
    }
    let eye = camera.eye(bounds, aspect);
    w.vec4([eye.x, eye.y, eye.z, 1.0]);
    let li = &style.lines;
    let method = match li.method {
        LineMethod::Band => 0.0,
        LineMethod::Segments => 1.0,
        LineMethod::Report => 2.0,
    };
    w.vec4([on(li.contours), on(li.suggestive), li.width, method]);
    let fs2 = (feature_size * feature_size).max(1e-12);
    w.vec4([
        li.threshold / fs2,
        li.fade / fs2,
        li.report_ratio,
        on(li.hidden),
    ]);
    w.vec4(v3(li.color, 1.0));
    w.vec4(v3(li.hidden_color, 1.0));
    let (line_px, hull_px, hull_world) = outline_widths(camera, style, bounds, size);
    w.vec4([
        hull_px,
        hull_world,
        on(style.outline.width_mode == WidthMode::World),
        line_px,
    ]);
    debug_assert_eq!(w.0.len(), FRAME_UNIFORMS_SIZE);
    w.0
}

/// CPU copy of the `Material` push constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialConstants {
    /// Kd; w = 1 when the material has a texture.
    pub diffuse: [f32; 4],
    /// Ks; w = Ns (negative: the style's shininess).
    pub specular: [f32; 4],
}

impl MaterialConstants {
    /// From an MTL material under `style`: Kd (or the style's base colour, or the fallback),
    /// Ks (or white: the style decides), Ns where the style allows it.
    pub fn new(m: &mesh::Material, textured: bool, style: &Style) -> Self {
        let d = style
            .shading
            .base_color
            .unwrap_or_else(|| m.diffuse_or_fallback());
        let s = m.specular.unwrap_or([1.0; 3]);
        let ns = match (style.lighting.material_shininess, m.shininess) {
            (true, Some(ns)) => ns,
            _ => -1.0,
        };
        Self {
            diffuse: [d[0], d[1], d[2], on(textured)],
            specular: [s[0], s[1], s[2], ns],
        }
    }

    /// The 32 push-constant bytes.
    pub fn to_bytes(&self) -> [u8; 32] {
        let mut out = [0u8; 32];
        for (i, f) in self.diffuse.iter().chain(&self.specular).enumerate() {
            out[4 * i..4 * i + 4].copy_from_slice(&f.to_le_bytes());
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_size_matches_the_layout() {
        let bytes = frame_bytes(
            &Camera::default(),
            &Style::report(),
            &mesh::Bounds::of([[0.0; 3], [1.0; 3]]),
            [64, 64],
            &[[1.0, 0.0, 0.0]],
            0.01,
        );
        assert_eq!(bytes.len(), FRAME_UNIFORMS_SIZE);
        assert_eq!(FRAME_UNIFORMS_SIZE, 1104);
    }
}
