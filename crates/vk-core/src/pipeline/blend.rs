//! Colour blending as plain data (GL: `glEnable(GL_BLEND)`, `glBlendFuncSeparate`,
//! `glBlendEquationSeparate`, `glColorMask`), mapped onto
//! `VkPipelineColorBlendAttachmentState` when a pipeline is built.

use ash::vk;

/// One half of a blend equation: `result = src · srcFactor (op) dst · dstFactor`
/// (GL: one pair of `glBlendFuncSeparate` and one of `glBlendEquationSeparate`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendFactors {
    /// The factor of the fragment's value.
    pub src: vk::BlendFactor,
    /// The factor of the value already in the attachment.
    pub dst: vk::BlendFactor,
    /// How the two are combined (`MIN` and `MAX` ignore the factors).
    pub op: vk::BlendOp,
}

/// A blend equation for the colour channels and one for alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendEquation {
    /// RGB.
    pub color: BlendFactors,
    /// A.
    pub alpha: BlendFactors,
}

impl BlendEquation {
    /// Straight-alpha "over" (GL: `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)`, with
    /// the destination's alpha kept as coverage: `ONE, ONE_MINUS_SRC_ALPHA`).
    pub const OVER: Self = Self {
        color: BlendFactors {
            src: vk::BlendFactor::SRC_ALPHA,
            dst: vk::BlendFactor::ONE_MINUS_SRC_ALPHA,
            op: vk::BlendOp::ADD,
        },
        alpha: BlendFactors {
            src: vk::BlendFactor::ONE,
            dst: vk::BlendFactor::ONE_MINUS_SRC_ALPHA,
            op: vk::BlendOp::ADD,
        },
    };
}

/// Colour blending of the one colour attachment (GL: `glEnable(GL_BLEND)`, `glBlendFunc*`,
/// `glBlendEquation*`, `glColorMask`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendState {
    /// The blend equation, or `None` to write the fragment as it is (GL: `glDisable(GL_BLEND)`).
    pub equation: Option<BlendEquation>,
    /// The channels written (GL: `glColorMask`); empty for depth-only passes.
    pub write_mask: vk::ColorComponentFlags,
}

impl BlendState {
    /// Colour written as it is (GL: `glDisable(GL_BLEND)`).
    pub const OPAQUE: Self = Self {
        equation: None,
        write_mask: vk::ColorComponentFlags::RGBA,
    };
    /// No colour written (GL: `glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)`).
    pub const NO_COLOR: Self = Self {
        equation: None,
        write_mask: vk::ColorComponentFlags::empty(),
    };
    /// Straight-alpha "over" blending of all four channels.
    pub const OVER: Self = Self {
        equation: Some(BlendEquation::OVER),
        write_mask: vk::ColorComponentFlags::RGBA,
    };
}
