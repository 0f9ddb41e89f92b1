//! The per-frame uniform block (`glsl/frame.glsl`'s `Frame`) and the per-draw material
//! push constants, as `#[repr(C)]` structs in the order and layout (std140 / std430) the
//! shaders declare. Every member is a mat4 or vec4, so std140 adds no padding.

use glam::{Mat4, Vec3};

use crate::camera::Camera;
use crate::style::{
    LineKind, Style, WidthMode, LINE_KINDS, MAX_LIGHTS, MAX_PALETTE, MAX_RAMP_STOPS,
};

/// `glsl/frame.glsl`'s `Frame` block, member for member. Every member is a mat4 or a
/// vec4 (or an array of them), so the std140 layout is the C layout of this struct: no
/// padding anywhere. What a style switches on or off is not here: it is fixed per pipeline
/// by specialization constants (`passes::model::ModelVariant`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct FrameUniforms {
    /// World to view.
    pub view: [[f32; 4]; 4],
    /// View to clip (depth 0..1, +Y up; the viewport flips it).
    pub proj: [[f32; 4]; 4],
    /// Object to world.
    pub model: [[f32; 4]; 4],
    /// Object to view for normals (inverse transpose of view · model).
    pub normal_matrix: [[f32; 4]; 4],
    /// Object to view (view · model), multiplied once here instead of in every vertex.
    pub model_view: [[f32; 4]; 4],
    /// Object to clip (proj · view · model): the position every vertex stage computes.
    pub mvp: [[f32; 4]; 4],
    /// Size in pixels, then 1 / size.
    pub viewport: [f32; 4],
    /// Ambient light (rgb).
    pub ambient: [f32; 4],
    /// Specular light colour (rgb) and shininess.
    pub specular: [f32; 4],
    /// The report's rim: n·l range (low, high) and the grey added.
    pub terminator: [f32; 4],
    /// Band count, lighting clamp low and high.
    pub bands: [f32; 4],
    /// The outline's colour.
    pub outline_color: [f32; 4],
    /// The Fresnel rim's colour (rgb).
    pub rim_color: [f32; 4],
    /// Rim power, lift, light mask, up bias.
    pub rim: [f32; 4],
    /// World up in view space.
    pub up: [f32; 4],
    /// Gooch b, y, alpha, beta.
    pub gooch: [f32; 4],
    /// TF2 half-Lambert alpha, beta, gamma.
    pub tf2: [f32; 4],
    /// TF2 warp ramp: rgb colour and position per stop.
    pub ramp: [[f32; 4]; MAX_RAMP_STOPS],
    /// MToon shift and toony.
    pub mtoon: [f32; 4],
    /// MToon shade colour (rgb).
    pub mtoon_shade: [f32; 4],
    /// Per-channel cel levels of texels.
    pub texture_levels: [f32; 4],
    /// Texture palette, sRGB.
    pub palette: [[f32; 4]; MAX_PALETTE],
    /// Lights: view-space vector, then colour × intensity.
    pub lights: [[[f32; 4]; 2]; MAX_LIGHTS],
    /// The camera position in object space.
    pub eye: [f32; 4],
    /// Line width in pixels; 1 where segments are drawn as GL's smooth lines (butt ends,
    /// each blended on its own: `lines.ink = false`), else 0; the suggestive highlights'
    /// ink strength (rtsc's 0.3 grey: 0.7).
    pub lines: [f32; 4],
    /// Suggestive-contour threshold / fs², fade / fs², the report method's ratio,
    /// suggestive-highlight threshold / fs².
    pub line_tests: [f32; 4],
    /// Line colour (rgb).
    pub line_color: [f32; 4],
    /// Hidden-line colour (rgb).
    pub hidden_color: [f32; 4],
    /// Hull offset in pixels, hull offset in model units, the edges outline's width in
    /// pixels and how far behind the surface it lies (model units).
    pub outline: [f32; 4],
    /// Ridge threshold / fs, principal-highlight threshold / fs², apparent-ridge threshold
    /// / fs², cosine of the crease angle.
    pub feature_tests: [f32; 4],
    /// Per line type ([`LineKind`] order): colour (rgb) and width in pixels.
    pub line_kinds: [[f32; 4]; LINE_KINDS],
}

/// Size of the uniform block in bytes.
pub const FRAME_UNIFORMS_SIZE: usize = std::mem::size_of::<FrameUniforms>();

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

fn v3(v: [f32; 3], w: f32) -> [f32; 4] {
    [v[0], v[1], v[2], w]
}

/// What one frame computes from its camera, style and size, once: the uniform block is
/// built from it, and the passes take their inputs from it (the outline's width, the
/// lines' eye and thresholds) instead of reading them back out of the block.
#[derive(Clone, Copy, Debug)]
pub struct FrameParams {
    /// World to view.
    pub view: Mat4,
    /// View to clip (depth 0..1, +Y up).
    pub proj: Mat4,
    /// Object to world.
    pub model: Mat4,
    /// The camera position in object space.
    pub eye: Vec3,
    /// The back-face lines' width in pixels.
    pub line_px: f32,
    /// The inverted hull's offset in pixels.
    pub hull_px: f32,
    /// The inverted hull's offset in model units.
    pub hull_world: f32,
    /// Suggestive-contour threshold / fs², fade / fs², the report method's ratio,
    /// suggestive-highlight threshold / fs².
    pub line_tests: [f32; 4],
    /// Ridge threshold / fs, principal-highlight threshold / fs², apparent-ridge threshold
    /// / fs², cosine of the crease angle.
    pub feature_tests: [f32; 4],
}

impl FrameParams {
    /// The frame of `style` seen by `camera` at `size` pixels, for a mesh with `bounds`
    /// and rtsc's `feature_size`.
    pub fn new(
        camera: &Camera,
        style: &Style,
        bounds: &mesh::Bounds,
        size: [u32; 2],
        feature_size: f32,
    ) -> Self {
        let aspect = size[0] as f32 / size[1].max(1) as f32;
        let (view, proj) = camera.matrices(bounds, aspect);
        let li = &style.lines;
        let fs2 = (feature_size * feature_size).max(f32::MIN_POSITIVE);
        let fs = feature_size.max(f32::MIN_POSITIVE);
        let (line_px, hull_px, hull_world) = outline_widths(camera, style, bounds, size);
        Self {
            view,
            proj,
            model: Mat4::IDENTITY,
            eye: camera.eye(bounds, aspect),
            line_px,
            hull_px,
            hull_world,
            line_tests: [
                li.threshold / fs2,
                li.fade / fs2,
                li.report_ratio,
                li.highlight_threshold / fs2,
            ],
            feature_tests: [
                li.ridge_threshold / fs,
                li.principal_threshold / fs2,
                li.apparent_threshold / fs2,
                li.crease_angle.to_radians().cos(),
            ],
        }
    }

    /// Object to clip: the product every vertex stage computes.
    pub fn mvp(&self) -> Mat4 {
        self.proj * self.view * self.model
    }
}

impl FrameUniforms {
    /// The block for one picture of `size` pixels. `palette` holds the texture palette
    /// (sRGB, at most 16 colours; empty = off). Allocates nothing.
    pub fn new(
        camera: &Camera,
        style: &Style,
        bounds: &mesh::Bounds,
        size: [u32; 2],
        palette: &[[f32; 3]],
        feature_size: f32,
    ) -> Self {
        let params = FrameParams::new(camera, style, bounds, size, feature_size);
        Self::from_params(&params, style, bounds, size, palette)
    }

    /// The block of the frame `p` (computed once for the frame), of `style`, for a mesh with
    /// `bounds` at `size` pixels.
    pub fn from_params(
        p: &FrameParams,
        style: &Style,
        bounds: &mesh::Bounds,
        size: [u32; 2],
        palette: &[[f32; 3]],
    ) -> Self {
        let (view, proj, model) = (p.view, p.proj, p.model);
        let normal_matrix = (view * model).inverse().transpose();
        let l = &style.lighting;
        let t = &style.terminator;
        let r = &style.rim;
        let g = &style.gooch;
        let tf = &style.tf2;
        let li = &style.lines;
        let up = view.transform_vector3(Vec3::Y).normalize_or(Vec3::Y);
        let mut u = Self {
            view: view.to_cols_array_2d(),
            proj: proj.to_cols_array_2d(),
            model: model.to_cols_array_2d(),
            normal_matrix: normal_matrix.to_cols_array_2d(),
            model_view: (view * model).to_cols_array_2d(),
            mvp: (proj * view * model).to_cols_array_2d(),
            viewport: [
                size[0] as f32,
                size[1] as f32,
                1.0 / size[0].max(1) as f32,
                1.0 / size[1].max(1) as f32,
            ],
            ambient: v3(l.ambient, 0.0),
            specular: v3(l.specular, l.shininess),
            terminator: [t.low, t.high, t.amount, 0.0],
            bands: [style.bands.count as f32, l.clamp[0], l.clamp[1], 0.0],
            // Opaque pictures keep alpha 1 everywhere: the line pass's ink uses the alpha
            // channel (passes/lines/draw.rs).
            outline_color: if style.transparent {
                style.outline.color
            } else {
                [
                    style.outline.color[0],
                    style.outline.color[1],
                    style.outline.color[2],
                    1.0,
                ]
            },
            rim_color: v3(r.color, 0.0),
            rim: [r.power, r.lift, r.light_mask, r.up_bias],
            up: [up.x, up.y, up.z, 0.0],
            gooch: [g.blue, g.yellow, g.alpha, g.beta],
            tf2: [tf.alpha, tf.beta, tf.gamma, 0.0],
            mtoon: [style.mtoon.shift, style.mtoon.toony, 0.0, 0.0],
            mtoon_shade: v3(style.mtoon.shade_color, 0.0),
            texture_levels: [style.texture.levels as f32, 0.0, 0.0, 0.0],
            line_color: v3(li.color, 1.0),
            hidden_color: v3(li.hidden_color, 1.0),
            ..Self::default()
        };
        for (slot, stop) in u.ramp.iter_mut().zip(&tf.ramp) {
            *slot = v3(stop.color, stop.at);
        }
        for (slot, &c) in u.palette.iter_mut().zip(palette) {
            *slot = v3(c, 1.0);
        }
        for (slot, light) in u.lights.iter_mut().zip(&l.lights) {
            let c = light.color * light.intensity;
            *slot = [light.as_vec4(), [c.x, c.y, c.z, 1.0]];
        }
        u.eye = [p.eye.x, p.eye.y, p.eye.z, 1.0];
        let gl_lines = !li.ink && !style.transparent;
        u.lines = [
            li.width,
            if gl_lines { 1.0 } else { 0.0 },
            li.ink_of(LineKind::SuggestiveHighlight),
            0.0,
        ];
        u.line_tests = p.line_tests;
        u.feature_tests = p.feature_tests;
        for kind in LineKind::ALL {
            u.line_kinds[kind.index()] = v3(li.color_of(kind), li.width_of(kind));
        }
        u.outline = [p.hull_px, p.hull_world, p.line_px, 0.02 * bounds.radius()];
        u
    }

    /// The bytes as the shaders read them.
    pub fn as_bytes(&self) -> &[u8] {
        bytemuck::bytes_of(self)
    }
}

/// CPU copy of the `Material` push constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialConstants {
    /// Kd; w = 1 when the material has a texture.
    pub diffuse: [f32; 4],
    /// Ks; w = Ns (negative: the style's shininess).
    pub specular: [f32; 4],
}

fn on(b: bool) -> f32 {
    if b {
        1.0
    } else {
        0.0
    }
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
        // 6 mat4, 21 vec4, 8 ramp stops, 16 palette colours, 2 vec4 per light, one vec4
        // per line type.
        assert_eq!(
            FRAME_UNIFORMS_SIZE,
            6 * 64 + (21 + 8 + 16 + 2 * 4 + LINE_KINDS) * 16
        );
        let u = FrameUniforms::new(
            &Camera::default(),
            &Style::report(),
            &mesh::Bounds::of([[0.0; 3], [1.0; 3]]),
            [64, 64],
            &[[1.0, 0.0, 0.0]],
            0.01,
        );
        assert_eq!(u.as_bytes().len(), FRAME_UNIFORMS_SIZE);
        assert_eq!(u.palette[0], [1.0, 0.0, 0.0, 1.0]);
    }

    /// `lines.y`: GL lines only for `lines.ink = false` in an opaque picture; `lines.z`:
    /// suggestive highlights in rtsc's 0.3 grey (ink 0.7) in one colour, full in colours.
    #[test]
    fn line_drawing_flags_follow_the_style() {
        let of = |style: &Style| {
            FrameUniforms::new(
                &Camera::default(),
                style,
                &mesh::Bounds::of([[0.0; 3], [1.0; 3]]),
                [64, 64],
                &[],
                0.01,
            )
            .lines
        };
        let mut style = crate::style::builtin("ink").unwrap();
        assert_eq!(of(&style)[1..3], [0.0, 0.7]);
        style.lines.ink = false;
        assert_eq!(of(&style)[1], 1.0);
        style.transparent = true;
        assert_eq!(of(&style)[1], 0.0);
        style.lines.colored = true;
        assert_eq!(of(&style)[2], 1.0);
    }
}
