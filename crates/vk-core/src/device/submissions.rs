//! Which submissions are still pending: what makes every object's `Drop` safe while frames
//! are in flight (GL deleted objects "when no longer in use" by itself; Vulkan leaves it to
//! the application: `vkDestroy*` requires that "all submitted commands that refer to it
//! have completed").

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::MutexGuard;

use ash::vk;

use super::Device;
use crate::error::{Check, Result};

/// Serials of the queue's submissions: how many were made, and up to which one they are
/// known complete.
#[derive(Default)]
pub(super) struct Submissions {
    /// How many submissions were made to the queue (each gets the next serial).
    submitted: AtomicU64,
    /// The highest serial known to be complete: a fence of it was waited on (a fence's
    /// signal covers every submission before it on the queue), or the device idled.
    completed: AtomicU64,
}

impl Device {
    /// Waits until the device is idle.
    pub fn wait_idle(&self) -> Result<()> {
        let _queue = self.queue();
        let submitted = self.submissions.submitted.load(Ordering::Acquire);
        // SAFETY: valid device; the queue lock keeps other threads from submitting meanwhile.
        unsafe { self.raw().device_wait_idle() }.check("vkDeviceWaitIdle")?;
        self.completed_up_to(submitted);
        Ok(())
    }

    /// The serial of a submission about to be made on `queue` (the locked queue: serials
    /// follow submission order).
    pub(crate) fn next_serial(&self, _queue: &MutexGuard<'_, vk::Queue>) -> u64 {
        self.submissions.submitted.fetch_add(1, Ordering::AcqRel) + 1
    }

    /// Notes that the submission `serial`, and so every one before it, is complete.
    pub(crate) fn completed_up_to(&self, serial: u64) {
        self.submissions
            .completed
            .fetch_max(serial, Ordering::AcqRel);
    }

    /// Waits for every submission not yet known complete: what every object's `Drop` calls
    /// before destroying it, so that no submission still pending can use a destroyed
    /// object. Free when nothing is pending (a headless render waited on its fence); while
    /// the viewer has frames in flight it is a `vkDeviceWaitIdle`.
    pub fn wait_for_submissions(&self) {
        let s = &self.submissions;
        if s.completed.load(Ordering::Acquire) >= s.submitted.load(Ordering::Acquire) {
            return;
        }
        if let Err(e) = self.wait_idle() {
            log::error!("waiting for the device before destroying an object: {e}");
        }
    }
}
