//! A frame slot: a command pool, its one command buffer and a fence — the one way to
//! record and submit commands (GL: the implicit command stream of a context, and
//! `glFenceSync` after a frame).
//!
//! [`FrameSlot::record`] waits for the slot's last submission, begins the command buffer,
//! hands the closure a [`Recorder`] and submits what it recorded when it returns.
//! Headless renders use one slot and [`FrameSlot::record_and_wait`]; the viewer keeps one
//! per frame in flight and submits with the swapchain's semaphores.
//!
//! What is recorded must outlive the recording, and the compiler holds it: this does not
//! compile, because `buffer` dies inside the closure while the recorder's `'a` outlives
//! the `record_and_wait` call:
//!
//! ```compile_fail
//! # use vk_core::{buffer::Buffer, device::Device, frame_slot::FrameSlot, vk, MemoryLocation};
//! # fn f(slot: &mut FrameSlot, device: &std::sync::Arc<Device>) {
//! slot.record_and_wait(None, |rec| {
//!     let usage = vk::BufferUsageFlags::TRANSFER_DST;
//!     let buffer = Buffer::new(device, "local", 64, usage, MemoryLocation::GpuOnly).unwrap();
//!     rec.update_buffer(&buffer, 0, &[0; 4]); // error: `buffer` does not live long enough
//! });
//! # }
//! ```
//!
//! and the same with the buffer made before the recording does:
//!
//! ```no_run
//! # use vk_core::{buffer::Buffer, device::Device, frame_slot::FrameSlot, vk, MemoryLocation};
//! # fn f(slot: &mut FrameSlot, device: &std::sync::Arc<Device>) {
//! let usage = vk::BufferUsageFlags::TRANSFER_DST;
//! let buffer = Buffer::new(device, "local", 64, usage, MemoryLocation::GpuOnly).unwrap();
//! slot.record_and_wait(None, |rec| {
//!     rec.update_buffer(&buffer, 0, &[0; 4]);
//! });
//! # }
//! ```

use std::sync::Arc;

use ash::vk;

use crate::commands::{CommandPool, Fence, FrameSemaphores};
use crate::device::Device;
use crate::error::Result;
use crate::record::{Recorder, Traced};

/// A command buffer with its own pool and fence.
pub struct FrameSlot {
    // Declared first: `Drop` of the pool and fence wait for pending submissions anyway.
    cmd: vk::CommandBuffer,
    fence: Fence,
    /// A recording began and was not submitted (its closure panicked, or it failed): the
    /// buffer must be reset before it begins again.
    unfinished: std::cell::Cell<bool>,
    _pool: CommandPool,
    device: Arc<Device>,
}

impl FrameSlot {
    /// A slot whose command buffer is called `name` (RenderDoc and validation show it).
    pub fn new(device: &Arc<Device>, name: &str) -> Result<Self> {
        let pool = CommandPool::new(device)?;
        let cmd = pool.allocate(name, 1)?[0];
        Ok(Self {
            cmd,
            fence: Fence::new(device, true)?,
            unfinished: std::cell::Cell::new(false),
            _pool: pool,
            device: device.clone(),
        })
    }

    /// Waits until the slot's last submission has completed (at once if there is none).
    pub fn wait(&self) -> Result<()> {
        self.fence.wait()
    }

    /// Waits for the last submission, records `f` and submits it (with `semaphores`, for
    /// a frame the presentation engine shows), returning as soon as it is submitted. With
    /// `trace`, what was recorded is written there ([`Recorder::traced`]).
    ///
    /// What `f` records is borrowed for `'a`, which outlives this call (so nothing made
    /// inside `f` can be recorded); objects dropped after it wait for the submission
    /// ([`Device::wait_for_submissions`]).
    pub fn record<'a, R>(
        &'a mut self,
        semaphores: Option<FrameSemaphores<'_>>,
        trace: Option<&mut Vec<Traced>>,
        f: impl FnOnce(&Recorder<'a>) -> R,
    ) -> Result<R> {
        let this: &'a Self = self;
        this.record_exclusive(semaphores, trace, f)
    }

    /// [`FrameSlot::record`] with no semaphores, then waits for the submission (GL:
    /// `glFinish`).
    pub fn record_and_wait<'a, R>(
        &'a mut self,
        trace: Option<&mut Vec<Traced>>,
        f: impl FnOnce(&Recorder<'a>) -> R,
    ) -> Result<R> {
        let this: &'a Self = self;
        let r = this.record_exclusive(None, trace, f)?;
        this.wait()?;
        Ok(r)
    }

    /// What [`FrameSlot::record`] does, on a slot its caller holds exclusively (`&mut`).
    fn record_exclusive<'a, R>(
        &'a self,
        semaphores: Option<FrameSemaphores<'_>>,
        trace: Option<&mut Vec<Traced>>,
        f: impl FnOnce(&Recorder<'a>) -> R,
    ) -> Result<R> {
        self.fence.wait()?;
        if self.unfinished.get() {
            // SAFETY: not pending (the fence wait above), ours alone; its pool lets buffers
            // be reset one by one.
            unsafe {
                self.device
                    .raw()
                    .reset_command_buffer(self.cmd, vk::CommandBufferResetFlags::empty())
            }
            .map_err(|result| crate::VkError::Call {
                call: "vkResetCommandBuffer",
                result,
            })?;
            self.unfinished.set(false);
        }
        // SAFETY: `self.cmd` was allocated from this slot's pool of `self.device`; its last
        // submission completed (the fence wait above); the caller's `&mut` keeps every other
        // use away while the recorder lives, and it is submitted only below, after `f`.
        let mut rec = unsafe { Recorder::new(&self.device, self.cmd) };
        if trace.is_some() {
            rec = rec.traced();
        }
        rec.begin()?;
        self.unfinished.set(true);
        let r = f(&rec);
        rec.finish();
        if let Some(t) = trace {
            *t = rec.take_trace();
        }
        drop(rec);
        // The fence stays signalled until the submission replaces it: a recording that
        // fails or panics leaves a slot the next `record` does not wait on forever.
        self.fence.reset()?;
        // SAFETY: the buffer is recording (begun above) and ours alone; everything `f`
        // recorded is borrowed for `'a` and so alive now, and its owners' `Drop` waits for
        // this submission; the fence was reset just above.
        let submitted =
            unsafe { crate::commands::submit(&self.device, self.cmd, semaphores, &self.fence) };
        if let Err(e) = submitted {
            // Nothing will signal the reset fence: signal it, so that no wait hangs.
            self.signal_unused()?;
            return Err(e);
        }
        self.unfinished.set(false);
        Ok(r)
    }

    /// Submits nothing but a signal of the fence (after a failed submission).
    fn signal_unused(&self) -> Result<()> {
        let queue = self.device.queue();
        // SAFETY: the queue is locked; an empty submission with an unsignalled fence.
        unsafe {
            self.device
                .raw()
                .queue_submit2(*queue, &[], self.fence.raw())
        }
        .map_err(|result| crate::VkError::Call {
            call: "vkQueueSubmit2",
            result,
        })
    }
}
