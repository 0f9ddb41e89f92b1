//! What one GL frame draws, as plain data: the caller fills it from the Vulkan frame's own
//! values, [`crate::draw::draw`] turns it into GL calls.

/// An RGBA8 image, rows top first (sRGB-encoded texels).
pub struct GlImage<'a> {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 4` bytes.
    pub pixels: &'a [u8],
}

/// One `glDrawElements` with its material.
#[derive(Clone, Debug)]
pub struct Draw {
    /// First index.
    pub first: u32,
    /// Index count.
    pub count: u32,
    /// The `Material` block's 32 bytes (the Vulkan frame's push constants).
    pub material: [u8; 32],
    /// Which of [`Scene::images`] it samples.
    pub image: usize,
}

/// The outline as the report draws it.
#[derive(Clone, Copy, Debug)]
pub struct OutlineLines {
    /// `glLineWidth`.
    pub width: f32,
    /// `glPolygonOffset(factor, units)`: the slope factor.
    pub factor: f32,
    /// `glPolygonOffset(factor, units)`: the units.
    pub units: f32,
    /// The report's stencil method: lines only outside the model's pixels.
    pub stencil: bool,
}

/// The depth buffer's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthBits {
    /// `GL_DEPTH_COMPONENT32F`: Vulkan's D32_SFLOAT.
    Float32,
    /// `GL_DEPTH_COMPONENT24`: fixed point, what a GL window's default framebuffer has.
    Fixed24,
}

/// Where GL's defaults and Vulkan's differ, each one either way.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// `glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)`: `flat` inputs from the first
    /// vertex, as Vulkan (GL's default is the last).
    pub provoking_first: bool,
    /// `glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)` (GL 4.5, ARB_clip_control): clip z
    /// from 0 to w as Vulkan; GL's default is −w to w (the caller passes matrices to match).
    pub clip_zero_to_one: bool,
    /// The depth format.
    pub depth: DepthBits,
    /// An sRGB colour buffer with `glEnable(GL_FRAMEBUFFER_SRGB)` (toonvk's; the report
    /// wrote linear values into an 8-bit buffer).
    pub srgb: bool,
}

/// The shader sources, as Vulkan GLSL (`glsl/`), with what the rewrite needs.
pub struct Programs<'a> {
    /// `glsl/` by file name (the includes too).
    pub source: fn(&str) -> Option<&'static str>,
    /// The model stages' interface switches (`HAS_*`).
    pub defines: &'a [(&'a str, bool)],
    /// The model pipeline's specialization constants (id, value).
    pub constants: &'a [(u32, u32)],
}

/// Everything one frame draws.
pub struct Scene<'a> {
    /// Pixels.
    pub size: [u32; 2],
    /// The shaders.
    pub programs: Programs<'a>,
    /// The `Frame` uniform block's bytes (std140).
    pub frame: &'a [u8],
    /// Interleaved 9-float vertices: position, normal, texture coordinate.
    pub vertices: &'a [f32],
    /// Bytes per vertex, and the byte offsets of position, normal and texture coordinate
    /// (attributes 0, 1, 2): the mesh's own layout (`mesh::vertex`).
    pub vertex_layout: (u32, [u32; 3]),
    /// Triangle indices.
    pub indices: &'a [u32],
    /// One per material.
    pub draws: Vec<Draw>,
    /// The textures (index 0: a white texel for untextured materials).
    pub images: Vec<GlImage<'a>>,
    /// `GL_TEXTURE_MAX_ANISOTROPY` (1: off), as the Vulkan sampler has it.
    pub max_anisotropy: f32,
    /// Draw back faces too (after the front faces).
    pub two_sided: bool,
    /// Linear clear colour.
    pub clear: [f32; 4],
    /// The outline (None: off).
    pub outline: Option<OutlineLines>,
    /// The choices where the APIs differ.
    pub options: Options,
}

/// A picture read back, with the strings that say which driver drew it.
pub struct Picture {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGBA8, rows top first.
    pub pixels: Vec<u8>,
    /// `GL_RENDERER`.
    pub renderer: String,
    /// `GL_VERSION`.
    pub version: String,
}
