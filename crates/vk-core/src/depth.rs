//! Depth attachment formats: which ones the targets try, and what a stencil aspect changes
//! (the aspects a layout change covers, the layout drawn in). GL chose the same with the
//! renderbuffer's internal format (`GL_DEPTH_COMPONENT32F`, `GL_DEPTH32F_STENCIL8`).

use ash::vk;

/// Depth formats in order of preference.
pub const DEPTH_FORMATS: [vk::Format; 3] = [
    vk::Format::D32_SFLOAT,
    vk::Format::D24_UNORM_S8_UINT,
    vk::Format::D16_UNORM,
];

/// Depth formats with a stencil aspect, in order of preference (the stencil outline; GL:
/// `GL_DEPTH32F_STENCIL8`, `GL_DEPTH24_STENCIL8`).
pub const DEPTH_STENCIL_FORMATS: [vk::Format; 2] = [
    vk::Format::D32_SFLOAT_S8_UINT,
    vk::Format::D24_UNORM_S8_UINT,
];

/// Whether `format` has a stencil aspect.
pub fn has_stencil(format: vk::Format) -> bool {
    matches!(
        format,
        vk::Format::D32_SFLOAT_S8_UINT
            | vk::Format::D24_UNORM_S8_UINT
            | vk::Format::D16_UNORM_S8_UINT
    )
}

/// The aspects of a depth attachment of `format`: a layout change of a depth/stencil
/// image covers both (without `separateDepthStencilLayouts`).
pub fn depth_aspects(format: vk::Format) -> vk::ImageAspectFlags {
    if has_stencil(format) {
        vk::ImageAspectFlags::DEPTH | vk::ImageAspectFlags::STENCIL
    } else {
        vk::ImageAspectFlags::DEPTH
    }
}

/// The layout a depth attachment of `format` is drawn in.
pub fn depth_layout(format: vk::Format) -> vk::ImageLayout {
    if has_stencil(format) {
        vk::ImageLayout::DEPTH_STENCIL_ATTACHMENT_OPTIMAL
    } else {
        vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL
    }
}
