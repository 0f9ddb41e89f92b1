//! Image layout transitions with their memory dependencies, the host read-back barrier,
//! and the raw image-to-buffer copy (GL did layout changes itself, and `glReadPixels` copied
//! and waited in one call).

use ash::vk;

use crate::device::Device;

/// One image layout transition with its memory dependency (synchronization2).
#[derive(Clone, Copy, Debug)]
pub struct ImageBarrier {
    /// Layout before.
    pub old_layout: vk::ImageLayout,
    /// Layout after.
    pub new_layout: vk::ImageLayout,
    /// Stages that must finish first.
    pub src_stage: vk::PipelineStageFlags2,
    /// Writes that must be made available.
    pub src_access: vk::AccessFlags2,
    /// Stages that wait.
    pub dst_stage: vk::PipelineStageFlags2,
    /// Accesses that must see the writes.
    pub dst_access: vk::AccessFlags2,
}

/// The memory barrier before the host reads what a copy wrote (source stage and access,
/// destination stage and access): a fence wait alone does not make device writes visible
/// to the host.
pub const COPY_TO_HOST: (
    vk::PipelineStageFlags2,
    vk::AccessFlags2,
    vk::PipelineStageFlags2,
    vk::AccessFlags2,
) = (
    vk::PipelineStageFlags2::COPY,
    vk::AccessFlags2::TRANSFER_WRITE,
    vk::PipelineStageFlags2::HOST,
    vk::AccessFlags2::HOST_READ,
);

impl ImageBarrier {
    /// A depth attachment rendered to becomes a copy source (its read-back).
    pub const DEPTH_TO_TRANSFER_SRC: Self = Self {
        old_layout: vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
        new_layout: vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
        src_stage: vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS,
        src_access: vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE,
        dst_stage: vk::PipelineStageFlags2::COPY,
        dst_access: vk::AccessFlags2::TRANSFER_READ,
    };

    /// A depth attachment copied out (the outline's occlusion culling) goes back to being
    /// drawn into: its copy must finish before the fragment tests read and write it again.
    pub const TRANSFER_SRC_TO_DEPTH: Self = Self {
        old_layout: vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
        new_layout: vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
        src_stage: vk::PipelineStageFlags2::COPY,
        src_access: vk::AccessFlags2::NONE,
        dst_stage: vk::PipelineStageFlags2::from_raw(
            vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS.as_raw()
                | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS.as_raw(),
        ),
        dst_access: vk::AccessFlags2::from_raw(
            vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ.as_raw()
                | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE.as_raw(),
        ),
    };

    /// A rendered colour image becomes a copy source (screenshots, read-back).
    pub const RENDERED_TO_TRANSFER_SRC: Self = Self {
        old_layout: vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
        new_layout: vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
        src_stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
        src_access: vk::AccessFlags2::COLOR_ATTACHMENT_WRITE,
        dst_stage: vk::PipelineStageFlags2::COPY,
        dst_access: vk::AccessFlags2::TRANSFER_READ,
    };

    /// An image in `old` layout, last used by `src_stage`/`src_access`, goes to the
    /// presentation engine.
    pub fn to_present(
        old: vk::ImageLayout,
        src_stage: vk::PipelineStageFlags2,
        src_access: vk::AccessFlags2,
    ) -> Self {
        Self {
            old_layout: old,
            new_layout: vk::ImageLayout::PRESENT_SRC_KHR,
            src_stage,
            src_access,
            dst_stage: vk::PipelineStageFlags2::NONE,
            dst_access: vk::AccessFlags2::NONE,
        }
    }
}

/// Records `barrier` for all mips and layers of `image` with `aspect`.
///
/// # Safety
///
/// `cmd` is recording (from a pool of `device`, ours alone), `image` is a live image of
/// `device` that stays alive until the command buffer completes, and its layout when the
/// barrier executes is `barrier.old_layout` (or the barrier's old layout is UNDEFINED).
pub(crate) unsafe fn image_barrier(
    device: &Device,
    cmd: vk::CommandBuffer,
    image: vk::Image,
    aspect: vk::ImageAspectFlags,
    barrier: ImageBarrier,
) {
    let b = [vk::ImageMemoryBarrier2::default()
        .src_stage_mask(barrier.src_stage)
        .src_access_mask(barrier.src_access)
        .dst_stage_mask(barrier.dst_stage)
        .dst_access_mask(barrier.dst_access)
        .old_layout(barrier.old_layout)
        .new_layout(barrier.new_layout)
        .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .image(image)
        .subresource_range(
            vk::ImageSubresourceRange::default()
                .aspect_mask(aspect)
                .level_count(vk::REMAINING_MIP_LEVELS)
                .layer_count(vk::REMAINING_ARRAY_LAYERS),
        )];
    let dep = vk::DependencyInfo::default().image_memory_barriers(&b);
    // SAFETY: the caller's contract: `cmd` is recording, `image` is live, the layouts match.
    unsafe { device.raw().cmd_pipeline_barrier2(cmd, &dep) };
}

/// Records a copy of one aspect (colour, or depth) of an image in `TRANSFER_SRC_OPTIMAL` into `buffer`, rows of
/// `row_length` texels (GL: `glReadPixels` with `GL_PACK_ROW_LENGTH`).
///
/// # Safety
///
/// `cmd` is recording (from a pool of `device`, ours alone); `image` is a live colour image
/// of `device` in `TRANSFER_SRC_OPTIMAL` when the copy executes, at least `extent` large;
/// `buffer` is a live buffer of `device` holding `row_length * extent.height` texels; both
/// outlive the command buffer's completion.
pub(crate) unsafe fn copy_image_to_buffer(
    device: &Device,
    cmd: vk::CommandBuffer,
    image: vk::Image,
    aspect: vk::ImageAspectFlags,
    buffer: vk::Buffer,
    extent: vk::Extent2D,
    row_length: u32,
) {
    let region = vk::BufferImageCopy::default()
        .buffer_row_length(row_length)
        .image_subresource(
            vk::ImageSubresourceLayers::default()
                .aspect_mask(aspect)
                .layer_count(1),
        )
        .image_extent(vk::Extent3D {
            width: extent.width,
            height: extent.height,
            depth: 1,
        });
    // SAFETY: the caller's contract: `cmd` recording, `image` live in TRANSFER_SRC_OPTIMAL,
    // `buffer` large enough.
    unsafe {
        device.raw().cmd_copy_image_to_buffer(
            cmd,
            image,
            vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
            buffer,
            &[region],
        )
    };
}
