//! Command pools, fences, semaphores, one-shot submissions and the one submit every
//! command buffer goes through (image barriers: `barrier.rs`).
//!
//! GL equivalent: GL records nothing; every call executes "now" on an implicit queue, and
//! the driver inserts the hazards' barriers itself. Here commands are recorded into a
//! command buffer, submitted, and waited on with a fence, and layout transitions and memory
//! dependencies are written out as barriers (synchronization2).

use std::sync::atomic::{AtomicU64, Ordering};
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
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none of the pool's buffers is.
        unsafe { self.device.raw().destroy_command_pool(self.pool, None) };
    }
}

/// A fence (GL: `glFenceSync`/`glClientWaitSync`).
pub struct Fence {
    device: Arc<Device>,
    fence: vk::Fence,
    /// The serial of the submission that signals it (0: none yet); once a wait sees the
    /// fence signalled, the device knows that submission and all before it are complete.
    serial: AtomicU64,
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
            serial: AtomicU64::new(0),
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
        .check("vkWaitForFences")?;
        self.device
            .completed_up_to(self.serial.load(Ordering::Acquire));
        Ok(())
    }

    /// Resets to unsignalled.
    pub fn reset(&self) -> Result<()> {
        // SAFETY: valid fence, not in use by a pending submission (callers wait first).
        unsafe { self.device.raw().reset_fences(&[self.fence]) }.check("vkResetFences")
    }
}

impl Drop for Fence {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none will signal the fence.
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
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none waits on or signals it.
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
    let fence = Fence::new(device, false)?;
    // SAFETY: the caller's contract; the fence was just made unsignalled.
    unsafe { submit(device, cmd, None, &fence) }?;
    fence.wait()
}

/// Semaphores a frame's submission waits on and signals (the swapchain's acquire and
/// present; GL has no counterpart: its swap waits implicitly).
#[derive(Clone, Copy)]
pub struct FrameSemaphores<'s> {
    /// Signalled when the image is acquired.
    pub wait: &'s Semaphore,
    /// The stage that waits for it.
    pub wait_stage: vk::PipelineStageFlags2,
    /// Signalled when the frame's commands finish (the present waits on it).
    pub signal: &'s Semaphore,
}

/// Ends `cmd` and submits it alone, with `semaphores` if given and `fence` signalled at
/// completion; the fence remembers the submission's serial (see
/// [`Device::wait_for_submissions`]).
///
/// # Safety
///
/// `cmd` was allocated from a pool of `device`, is recording, and is ours alone; everything
/// recorded into it is alive; `fence` is unsignalled.
pub(crate) unsafe fn submit(
    device: &Device,
    cmd: vk::CommandBuffer,
    semaphores: Option<FrameSemaphores<'_>>,
    fence: &Fence,
) -> Result<()> {
    let raw = device.raw();
    // SAFETY: the caller's contract: `cmd` is recording and ours alone.
    unsafe { raw.end_command_buffer(cmd) }.check("vkEndCommandBuffer")?;
    let waits: Vec<_> = semaphores
        .iter()
        .map(|s| {
            vk::SemaphoreSubmitInfo::default()
                .semaphore(s.wait.raw())
                .stage_mask(s.wait_stage)
        })
        .collect();
    let signals: Vec<_> = semaphores
        .iter()
        .map(|s| {
            vk::SemaphoreSubmitInfo::default()
                .semaphore(s.signal.raw())
                .stage_mask(vk::PipelineStageFlags2::ALL_COMMANDS)
        })
        .collect();
    let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(cmd)];
    let info = vk::SubmitInfo2::default()
        .wait_semaphore_infos(&waits)
        .command_buffer_infos(&cmds)
        .signal_semaphore_infos(&signals);
    let queue = device.queue();
    let serial = device.next_serial(&queue);
    // SAFETY: the queue is locked; `cmd` is executable; the fence is unsignalled (caller).
    unsafe { raw.queue_submit2(*queue, &[info], fence.raw()) }.check("vkQueueSubmit2")?;
    fence.serial.store(serial, Ordering::Release);
    Ok(())
}

pub(crate) use crate::barrier::{copy_image_to_buffer, image_barrier};
pub use crate::barrier::{ImageBarrier, COPY_TO_HOST};
