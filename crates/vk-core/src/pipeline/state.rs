//! The fixed-function state of a [`super::PipelineDesc`], piece by piece, each with the GL
//! calls that set the same thing: rasterization, depth bias, depth and stencil tests, vertex
//! input, specialization constants.

use ash::vk;

/// Depth bias (GL: `glEnable(GL_POLYGON_OFFSET_*)` + `glPolygonOffset(slope, constant)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthBias {
    /// `depthBiasConstantFactor`: multiples of the depth format's minimum resolvable step.
    pub constant: f32,
    /// `depthBiasSlopeFactor`: multiples of the polygon's maximum depth slope.
    pub slope: f32,
    /// `depthBiasClamp` (0 = no clamp; non-zero needs the `depthBiasClamp` feature).
    pub clamp: f32,
}

/// Rasterization state (GL: `glPolygonMode`, `glCullFace`, `glFrontFace`, `glLineWidth`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterState {
    /// FILL, LINE (needs `fillModeNonSolid`) or POINT.
    pub polygon_mode: vk::PolygonMode,
    /// Which faces are discarded.
    pub cull_mode: vk::CullModeFlags,
    /// Which winding is front-facing.
    pub front_face: vk::FrontFace,
    /// Line width when LINE_WIDTH is not dynamic (> 1 needs `wideLines`).
    pub line_width: f32,
    /// Depth bias, if enabled.
    pub depth_bias: Option<DepthBias>,
    /// How wide lines are rasterized.
    pub line_mode: LineMode,
    /// `flat` inputs from the last vertex (VK_EXT_provoking_vertex; GL's default) instead
    /// of Vulkan's first.
    pub provoking_last: bool,
}

/// How lines are rasterized (VK_EXT_line_rasterization).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum LineMode {
    /// The device's default: rectangles where `strictLines`, else parallelograms.
    #[default]
    Default,
    /// Bresenham: runs of `width` pixels along the minor axis, as GL's non-antialiased
    /// wide lines (needs `bresenhamLines`).
    Bresenham,
}

/// Depth test state (GL: `glEnable(GL_DEPTH_TEST)`, `glDepthFunc`, `glDepthMask`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthState {
    /// Depth test on.
    pub test: bool,
    /// Depth writes on.
    pub write: bool,
    /// The comparison.
    pub compare: vk::CompareOp,
}

impl DepthState {
    /// GL's `glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); glDepthMask(GL_TRUE)`.
    pub const LESS: Self = Self {
        test: true,
        write: true,
        compare: vk::CompareOp::LESS,
    };
}

/// The stencil test, the same for front and back faces (GL: `glEnable(GL_STENCIL_TEST)`,
/// `glStencilFunc(compare, reference, compare_mask)`, `glStencilOp(KEEP, KEEP, pass)`,
/// `glStencilMask(write_mask)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilTest {
    /// The comparison of `reference & compare_mask` with the stored value.
    pub compare: vk::CompareOp,
    /// What a fragment that passes both tests writes (`passOp`; fail and depth-fail keep).
    pub pass: vk::StencilOp,
    /// The reference value.
    pub reference: u32,
    /// Bits compared.
    pub compare_mask: u32,
    /// Bits written (0: the stencil buffer is read only).
    pub write_mask: u32,
}

impl StencilTest {
    /// Writes 1 wherever a fragment is drawn: `glStencilFunc(GL_ALWAYS, 1, 0xFF)`,
    /// `glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)`, `glStencilMask(0xFF)`.
    pub const WRITE_ONE: Self = Self {
        compare: vk::CompareOp::ALWAYS,
        pass: vk::StencilOp::REPLACE,
        reference: 1,
        compare_mask: 0xFF,
        write_mask: 0xFF,
    };

    /// Passes only where the stored value is not 1, writing nothing:
    /// `glStencilFunc(GL_NOTEQUAL, 1, 0xFF)`, `glStencilMask(0x00)`.
    pub const OUTSIDE_ONE: Self = Self {
        compare: vk::CompareOp::NOT_EQUAL,
        pass: vk::StencilOp::KEEP,
        reference: 1,
        compare_mask: 0xFF,
        write_mask: 0x00,
    };
}

impl RasterState {
    /// Filled triangles, no culling, counter-clockwise front faces, 1-px lines, no depth
    /// bias: GL's defaults after `glFrontFace(GL_CCW)`.
    pub const FILL: Self = Self {
        polygon_mode: vk::PolygonMode::FILL,
        cull_mode: vk::CullModeFlags::NONE,
        front_face: vk::FrontFace::COUNTER_CLOCKWISE,
        line_width: 1.0,
        depth_bias: None,
        line_mode: LineMode::Default,
        provoking_last: false,
    };
}

/// One vertex attribute (GL: `glVertexAttribPointer(location, …, offset)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VertexAttribute {
    /// Which vertex buffer binding it reads.
    pub binding: u32,
    /// Shader input location.
    pub location: u32,
    /// Data format.
    pub format: vk::Format,
    /// Byte offset in the vertex.
    pub offset: u32,
}

/// Vertex input: interleaved bindings (GL: the VAO's layout).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexInput {
    /// Bytes per vertex of each binding, in binding order (0, 1, ...).
    pub strides: Vec<u32>,
    /// The attributes the vertex shader consumes.
    pub attributes: Vec<VertexAttribute>,
}

impl VertexInput {
    /// No vertex buffers: the vertex shader builds its vertices from `gl_VertexIndex` and
    /// storage buffers (GL: a draw with an empty VAO bound).
    pub fn none() -> Self {
        Self {
            strides: vec![],
            attributes: vec![],
        }
    }
}

/// One specialization constant: a value fixed when the pipeline is built
/// (`layout(constant_id = ID) const ...` in GLSL).
///
/// GL 3 has no equivalent: a GL program keeps every branch and a uniform picks one per draw
/// (`glUniform1i(u_model, ...)`). A Vulkan pipeline can fix such values at creation, and the
/// driver's compiler then drops the code the value turns off: a style's pipeline runs only
/// the code that style uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SpecConstant {
    /// `constant_id` in the shader.
    pub id: u32,
    /// The GLSL name, for printing.
    pub name: &'static str,
    /// The value: a 32-bit int, uint or bool (`VkBool32`: 0 or 1).
    pub value: u32,
}
