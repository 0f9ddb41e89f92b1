//! GPU timestamp queries, for `toonvk bench`.
//!
//! GL equivalent: `glQueryCounter(GL_TIMESTAMP)` + `glGetQueryObjectui64v`.

use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{Check, Result, VkError};
use crate::record::Recorder;

/// A pool of timestamp queries.
pub struct TimestampQueries {
    device: Arc<Device>,
    pool: vk::QueryPool,
    count: u32,
}

impl TimestampQueries {
    /// Creates `count` timestamp queries; fails if the queue has no timestamps.
    pub fn new(device: &Arc<Device>, count: u32) -> Result<Self> {
        if !device.info().timestamps {
            return Err(VkError::Unsupported(
                "the graphics queue has no timestamps".into(),
            ));
        }
        let info = vk::QueryPoolCreateInfo::default()
            .query_type(vk::QueryType::TIMESTAMP)
            .query_count(count);
        // SAFETY: `device` is alive (we hold its Arc); the create info is a local.
        let pool =
            unsafe { device.raw().create_query_pool(&info, None) }.check("vkCreateQueryPool")?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(pool, "pass timestamps") };
        Ok(Self {
            device: device.clone(),
            pool,
            count,
        })
    }

    /// Records a reset of all queries into `rec` (outside rendering; must precede writes
    /// in each use).
    pub fn reset<'a>(&'a self, rec: &Recorder<'a>) {
        // SAFETY: `rec` records into a live command buffer of this device (its contract);
        // the pool is alive and resets are recorded outside rendering by the callers.
        unsafe {
            self.device
                .raw()
                .cmd_reset_query_pool(rec.cmd(), self.pool, 0, self.count)
        };
    }

    /// Records a timestamp into `rec` after all previous commands reach `stage`.
    pub fn write<'a>(&'a self, rec: &Recorder<'a>, stage: vk::PipelineStageFlags2, index: u32) {
        assert!(index < self.count, "timestamp {index} of {}", self.count);
        // SAFETY: `rec` records into a live command buffer of this device; `index` is in
        // the pool (asserted above).
        unsafe {
            self.device
                .raw()
                .cmd_write_timestamp2(rec.cmd(), stage, self.pool, index)
        };
    }

    /// Waits for and returns the results, in nanoseconds since an arbitrary origin.
    pub fn results_ns(&self) -> Result<Vec<f64>> {
        let mut ticks = vec![0u64; self.count as usize];
        // SAFETY: valid pool; the buffer holds `count` u64 values.
        unsafe {
            self.device.raw().get_query_pool_results(
                self.pool,
                0,
                &mut ticks,
                vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT,
            )
        }
        .check("vkGetQueryPoolResults")?;
        let period = self.device.info().timestamp_period as f64;
        Ok(ticks.iter().map(|&t| t as f64 * period).collect())
    }
}

impl Drop for TimestampQueries {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none writes the queries.
        unsafe { self.device.raw().destroy_query_pool(self.pool, None) };
    }
}
