//! The per-frame uniform block (`glsl/frame.glsl`'s `Frame`) and the per-draw material
//! push constants, laid out byte for byte as std140 / std430 expect.

use glam::Mat4;

use crate::camera::Camera;
use crate::light::Light;
use crate::style::Style;

/// CPU copy of `Frame`. Every member is a mat4 or vec4, so std140 adds no padding.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct FrameUniforms {
    /// World → view.
    pub view: [f32; 16],
    /// View → clip.
    pub proj: [f32; 16],
    /// Object → world.
    pub model: [f32; 16],
    /// Object → view for normals.
    pub normal_matrix: [f32; 16],
    /// Light vector (w = 0 direction, 1 position), view space.
    pub light: [f32; 4],
    /// Light colour × intensity.
    pub light_color: [f32; 4],
    /// Ambient light.
    pub ambient: [f32; 4],
    /// Specular colour, w = shininess.
    pub specular: [f32; 4],
    /// Terminator rim: low, high, amount, on.
    pub terminator: [f32; 4],
    /// Bands: count, clamp low, clamp high, 0.
    pub bands: [f32; 4],
    /// Outline colour.
    pub outline_color: [f32; 4],
    /// Viewport: width, height, 1/width, 1/height.
    pub viewport: [f32; 4],
}

/// Size of the uniform block in bytes.
pub const FRAME_UNIFORMS_SIZE: usize = std::mem::size_of::<FrameUniforms>();

impl FrameUniforms {
    /// Fills the block for one picture.
    pub fn new(
        camera: &Camera,
        light: &Light,
        style: &Style,
        bounds: &mesh::Bounds,
        size: [u32; 2],
    ) -> Self {
        let aspect = size[0] as f32 / size[1].max(1) as f32;
        let (view, proj) = camera.matrices(bounds, aspect);
        let model = Mat4::IDENTITY;
        let normal_matrix = (view * model).inverse().transpose();
        let c = light.color * light.intensity;
        let t = &style.terminator;
        let v3 = |v: [f32; 3], w: f32| [v[0], v[1], v[2], w];
        Self {
            view: view.to_cols_array(),
            proj: proj.to_cols_array(),
            model: model.to_cols_array(),
            normal_matrix: normal_matrix.to_cols_array(),
            light: light.as_vec4(),
            light_color: [c.x, c.y, c.z, 1.0],
            ambient: v3(style.ambient, 1.0),
            specular: v3(style.specular, style.shininess),
            terminator: [t.low, t.high, t.amount, if t.enabled { 1.0 } else { 0.0 }],
            bands: [style.bands as f32, style.clamp[0], style.clamp[1], 0.0],
            outline_color: style.outline.color,
            viewport: [
                size[0] as f32,
                size[1] as f32,
                1.0 / size[0].max(1) as f32,
                1.0 / size[1].max(1) as f32,
            ],
        }
    }

    /// The bytes to copy into the uniform buffer.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(FRAME_UNIFORMS_SIZE);
        let groups: [&[f32]; 12] = [
            &self.view,
            &self.proj,
            &self.model,
            &self.normal_matrix,
            &self.light,
            &self.light_color,
            &self.ambient,
            &self.specular,
            &self.terminator,
            &self.bands,
            &self.outline_color,
            &self.viewport,
        ];
        for g in groups {
            for f in g {
                out.extend_from_slice(&f.to_le_bytes());
            }
        }
        out
    }
}

/// CPU copy of the `Material` push constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialConstants {
    /// Kd, 1.
    pub diffuse: [f32; 4],
    /// Ks, Ns (negative: the style's shininess).
    pub specular: [f32; 4],
}

impl MaterialConstants {
    /// From an MTL material: Kd (or the fallback), Ks (or white: the style decides).
    pub fn from_material(m: &mesh::Material) -> Self {
        let d = m.diffuse_or_fallback();
        let s = m.specular.unwrap_or([1.0; 3]);
        Self {
            diffuse: [d[0], d[1], d[2], 1.0],
            specular: [s[0], s[1], s[2], -1.0],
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
