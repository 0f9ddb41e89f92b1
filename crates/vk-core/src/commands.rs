//! Command pools, one-shot submissions, fences, semaphores and image barriers.
//!
//! GL equivalent: GL records nothing; every call executes "now" on an implicit queue, and
//! the driver inserts the hazards' barriers itself. Here commands are recorded into a
//! command buffer, submitted, and waited on with a fence, and layout transitions and memory
//! dependencies are written out as barriers (synchronization2).

use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{Check, Result};

/// A command pool on the device's queue family.
pub struct CommandPool {
    device: Arc<Device>,
    pool: vk::CommandPool,
}

impl CommandPool {
    /// Creates a pool whose buffers can be reset one by one.
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let info = vk::CommandPoolCreateInfo::default()
            .flags(vk::CommandPoolCreateFlags::RESET_COMMAND_BUFFER)
            .queue_family_index(device.queue_family());
        // SAFETY: `device` is alive (we hold its Arc); the create info is a local with no
        // pointers.
        let pool = unsafe { device.raw().create_command_pool(&info, None) }
            .check("vkCreateCommandPool")?;
        Ok(Self {
            device: device.clone(),
            pool,
        })
    }

    /// Allocates `count` primary command buffers called `name` (freed with the pool).
    pub fn allocate(&self, name: &str, count: u32) -> Result<Vec<vk::CommandBuffer>> {
        let info = vk::CommandBufferAllocateInfo::default()
            .command_pool(self.pool)
            .level(vk::CommandBufferLevel::PRIMARY)
            .command_buffer_count(count);
        // SAFETY: valid pool; external sync: the pool is used from one thread at a time (&self
        // is not Sync-shared across threads by the renderer).
        let cmds = unsafe { self.device.raw().allocate_command_buffers(&info) }
            .check("vkAllocateCommandBuffers")?;
        for (i, &c) in cmds.iter().enumerate() {
            let name = if count > 1 {
                format!("{name} {i}")
            } else {
                name.to_owned()
            };
            // SAFETY: just allocated from this pool, ours alone.
            unsafe { self.device.set_name(c, &name) };
        }
        Ok(cmds)
    }
}

impl Drop for CommandPool {
    fn drop(&mut self) {
        // SAFETY: owners wait for their submissions before dropping the pool.
        unsafe { self.device.raw().destroy_command_pool(self.pool, None) };
    }
}

/// A fence (GL: `glFenceSync`/`glClientWaitSync`).
pub struct Fence {
    device: Arc<Device>,
    fence: vk::Fence,
}

impl Fence {
    /// Creates a fence, optionally already signalled.
    pub fn new(device: &Arc<Device>, signaled: bool) -> Result<Self> {
        let flags = if signaled {
            vk::FenceCreateFlags::SIGNALED
        } else {
            vk::FenceCreateFlags::empty()
        };
        // SAFETY: `device` is alive (we hold its Arc) and the create info is a local.
        let fence = unsafe {
            device
                .raw()
                .create_fence(&vk::FenceCreateInfo::default().flags(flags), None)
        }
        .check("vkCreateFence")?;
        Ok(Self {
            device: device.clone(),
            fence,
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Fence {
        self.fence
    }

    /// Waits without a timeout (lavapipe can be slow; a short timeout is a false failure).
    pub fn wait(&self) -> Result<()> {
        // SAFETY: valid fence of this device.
        unsafe {
            self.device
                .raw()
                .wait_for_fences(&[self.fence], true, u64::MAX)
        }
        .check("vkWaitForFences")
    }

    /// Resets to unsignalled.
    pub fn reset(&self) -> Result<()> {
        // SAFETY: valid fence, not in use by a pending submission (callers wait first).
        unsafe { self.device.raw().reset_fences(&[self.fence]) }.check("vkResetFences")
    }
}

impl Drop for Fence {
    fn drop(&mut self) {
        // SAFETY: owners wait for the fence's submission before dropping it.
        unsafe { self.device.raw().destroy_fence(self.fence, None) };
    }
}

/// A binary semaphore (GPU-to-GPU ordering; no GL counterpart).
pub struct Semaphore {
    device: Arc<Device>,
    semaphore: vk::Semaphore,
}

impl Semaphore {
    /// Creates a binary semaphore.
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        // SAFETY: `device` is alive (we hold its Arc) and the create info is a local.
        let semaphore = unsafe {
            device
                .raw()
                .create_semaphore(&vk::SemaphoreCreateInfo::default(), None)
        }
        .check("vkCreateSemaphore")?;
        Ok(Self {
            device: device.clone(),
            semaphore,
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Semaphore {
        self.semaphore
    }
}

impl Drop for Semaphore {
    fn drop(&mut self) {
        // SAFETY: owners wait for the device before dropping semaphores.
        unsafe { self.device.raw().destroy_semaphore(self.semaphore, None) };
    }
}

/// Records into a fresh command buffer, submits it and waits: for uploads and read-backs.
pub struct OneShot {
    device: Arc<Device>,
    pool: CommandPool,
    cmd: vk::CommandBuffer,
}

impl OneShot {
    /// Begins recording.
    pub fn begin(device: &Arc<Device>) -> Result<Self> {
        let pool = CommandPool::new(device)?;
        let cmd = pool.allocate("one-shot (upload or read-back)", 1)?[0];
        let begin = vk::CommandBufferBeginInfo::default()
            .flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT);
        // SAFETY: freshly allocated command buffer.
        unsafe { device.raw().begin_command_buffer(cmd, &begin) }.check("vkBeginCommandBuffer")?;
        Ok(Self {
            device: device.clone(),
            pool,
            cmd,
        })
    }

    /// The command buffer being recorded.
    pub(crate) fn cmd(&self) -> vk::CommandBuffer {
        self.cmd
    }

    /// Makes the transfer writes recorded so far visible to the host, then ends, submits
    /// and waits: for read-backs. A fence wait alone makes nothing visible ("Signaling a
    /// fence and waiting on the host does not guarantee that the results of memory
    /// accesses will be visible to the host", the specification's synchronization
    /// chapter): the copy's writes need a COPY → HOST dependency (GL: `glReadPixels`
    /// returns once the pixels are in client memory; `glFinish` and mapping a pixel-pack
    /// buffer with `GL_MAP_READ_BIT` do this implicitly).
    pub fn submit_and_wait_for_host(self) -> Result<()> {
        let (src_stage, src_access, dst_stage, dst_access) = COPY_TO_HOST;
        let b = [vk::MemoryBarrier2::default()
            .src_stage_mask(src_stage)
            .src_access_mask(src_access)
            .dst_stage_mask(dst_stage)
            .dst_access_mask(dst_access)];
        let dep = vk::DependencyInfo::default().memory_barriers(&b);
        // SAFETY: `self.cmd` is recording and ours alone (OneShot::begin); a global memory
        // barrier names no object.
        unsafe { self.device.raw().cmd_pipeline_barrier2(self.cmd, &dep) };
        self.submit_and_wait()
    }

    /// Ends, submits and waits for completion.
    pub fn submit_and_wait(self) -> Result<()> {
        // SAFETY: `self.cmd` was allocated from our pool, began recording in `begin`, and
        // is ours alone (OneShot is not shared); what was recorded is alive in the caller.
        unsafe { submit_and_wait(&self.device, self.cmd) }?;
        drop(self.pool);
        Ok(())
    }
}

/// Ends `cmd`, submits it alone, and waits for it with a fence.
///
/// # Safety
///
/// `cmd` was allocated from a pool of `device`, is in the recording state, and is used by
/// no other thread; everything recorded into it is alive.
pub(crate) unsafe fn submit_and_wait(device: &Arc<Device>, cmd: vk::CommandBuffer) -> Result<()> {
    let raw = device.raw();
    // SAFETY: the caller's contract: `cmd` is recording and ours alone.
    unsafe { raw.end_command_buffer(cmd) }.check("vkEndCommandBuffer")?;
    let fence = Fence::new(device, false)?;
    let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(cmd)];
    let submit = vk::SubmitInfo2::default().command_buffer_infos(&cmds);
    {
        let queue = device.queue();
        // SAFETY: the queue is locked; `cmd` is executable; the fence is unsignalled.
        unsafe { raw.queue_submit2(*queue, &[submit], fence.raw()) }.check("vkQueueSubmit2")?;
    }
    fence.wait()
}

/// Submits `cmd` (ended here) alone, with `fence` signalled at completion and no
/// semaphores (a frame that no presentation engine waits for).
///
/// # Safety
///
/// `cmd` was allocated from a pool of `device`, is recording, and is ours alone; everything
/// recorded into it stays alive until `fence` signals; `fence` is unsignalled.
pub(crate) unsafe fn submit_with_fence(
    device: &Device,
    cmd: vk::CommandBuffer,
    fence: &Fence,
) -> Result<()> {
    let raw = device.raw();
    // SAFETY: the caller's contract: `cmd` is recording and ours alone.
    unsafe { raw.end_command_buffer(cmd) }.check("vkEndCommandBuffer")?;
    let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(cmd)];
    let submit = vk::SubmitInfo2::default().command_buffer_infos(&cmds);
    let queue = device.queue();
    // SAFETY: the queue is locked; `cmd` is executable; the fence is unsignalled (caller).
    unsafe { raw.queue_submit2(*queue, &[submit], fence.raw()) }.check("vkQueueSubmit2")
}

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
