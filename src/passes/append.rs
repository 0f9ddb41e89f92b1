//! A list the GPU appends to: a storage buffer of `capacity` items that a compute shader
//! fills with `atomicAdd` on a counter in a small header buffer (which doubles as the
//! indirect draw command), and a host-visible copy of that counter per frame in flight, so
//! the host learns, once a frame is done, whether the list was long enough.
//!
//! GL 3 had no equivalent: the report's lines and outlines were drawn from fixed buffers.
//! With GL 4.3 this would be an SSBO with an atomic counter and `glDrawArraysIndirect`.

use std::sync::Arc;

use vk_core::buffer::Buffer;
use vk_core::device::Device;
use vk_core::record::Recorder;
use vk_core::{vk, MemoryLocation};

/// The items, the header and the per-slot counter copies.
pub struct AppendBuffer {
    /// The items (storage buffer, plus `usage`).
    pub items: Buffer,
    /// The header: the indirect command the shader fills, then its limits.
    pub header: Buffer,
    /// How many items fit.
    pub capacity: u32,
    count_offset: u64,
    count_per_item: u32,
    counts: Vec<Buffer>,
    counted: Vec<bool>,
}

/// The shape of an [`AppendBuffer`].
#[derive(Clone, Copy, Debug)]
pub struct AppendDesc<'a> {
    /// For messages and the allocator's report.
    pub name: &'a str,
    /// How many items fit.
    pub capacity: u32,
    /// Bytes per item.
    pub item_bytes: u64,
    /// Usage of the items besides storage (`INDEX_BUFFER`, …).
    pub usage: vk::BufferUsageFlags,
    /// Bytes of the header.
    pub header_bytes: u64,
    /// Where in the header the u32 counter the host reads back is.
    pub count_offset: u64,
    /// How much the counter grows per item (the vertices of one item, where the counter
    /// is an indirect draw's vertex count).
    pub count_per_item: u32,
}

impl AppendBuffer {
    /// A list shaped by `desc`, for `frames` frames in flight.
    pub fn new(device: &Arc<Device>, desc: &AppendDesc<'_>, frames: usize) -> crate::Result<Self> {
        let AppendDesc {
            name,
            capacity,
            item_bytes,
            usage,
            header_bytes,
            count_offset,
            count_per_item,
        } = *desc;
        let items = Buffer::new(
            device,
            name,
            capacity as u64 * item_bytes,
            vk::BufferUsageFlags::STORAGE_BUFFER | usage,
            MemoryLocation::GpuOnly,
        )?;
        let header = Buffer::new(
            device,
            &format!("{name} header"),
            header_bytes,
            vk::BufferUsageFlags::STORAGE_BUFFER
                | vk::BufferUsageFlags::INDIRECT_BUFFER
                | vk::BufferUsageFlags::TRANSFER_DST
                | vk::BufferUsageFlags::TRANSFER_SRC,
            MemoryLocation::GpuOnly,
        )?;
        let counts = (0..frames)
            .map(|_| {
                Buffer::new(
                    device,
                    &format!("{name} count"),
                    4,
                    vk::BufferUsageFlags::TRANSFER_DST,
                    MemoryLocation::GpuToCpu,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            items,
            header,
            capacity,
            count_offset,
            count_per_item: count_per_item.max(1),
            counts,
            counted: vec![false; frames],
        })
    }

    /// Records the header's reset to `bytes` (at most 64, a multiple of 4; outside
    /// rendering), made visible to the compute shader that appends. The previous frame's
    /// draw may still read the list (write-after-read), which the first barrier orders.
    pub fn record_reset<'a>(&'a self, rec: &Recorder<'a>, bytes: &[u8]) {
        rec.memory_barrier(
            vk::PipelineStageFlags2::VERTEX_INPUT
                | vk::PipelineStageFlags2::VERTEX_SHADER
                | vk::PipelineStageFlags2::DRAW_INDIRECT,
            vk::AccessFlags2::NONE,
            vk::PipelineStageFlags2::COPY | vk::PipelineStageFlags2::COMPUTE_SHADER,
            vk::AccessFlags2::NONE,
            "write-after-read: the previous frame's draw finishes reading the list before the reset and this frame's appends overwrite it",
        );
        rec.update_buffer(&self.header, 0, bytes);
        rec.memory_barrier(
            vk::PipelineStageFlags2::COPY,
            vk::AccessFlags2::TRANSFER_WRITE,
            vk::PipelineStageFlags2::COMPUTE_SHADER,
            vk::AccessFlags2::SHADER_STORAGE_READ | vk::AccessFlags2::SHADER_STORAGE_WRITE,
            "the header reset (vkCmdUpdateBuffer) lands before the compute shader's atomics read and add to it",
        );
    }

    /// Notes that frame `slot` appends (its counter copy is read after the frame).
    pub fn will_count(&mut self, slot: usize) {
        self.counted[slot] = true;
    }

    /// After the appending dispatch of frame `slot`: makes the list visible to the draw
    /// (`consumers`) and copies the counter for the host.
    pub fn record_done<'a>(
        &'a self,
        rec: &Recorder<'a>,
        slot: usize,
        consumers: vk::PipelineStageFlags2,
        access: vk::AccessFlags2,
    ) {
        rec.memory_barrier(
            vk::PipelineStageFlags2::COMPUTE_SHADER,
            vk::AccessFlags2::SHADER_STORAGE_WRITE,
            consumers | vk::PipelineStageFlags2::DRAW_INDIRECT | vk::PipelineStageFlags2::COPY,
            access | vk::AccessFlags2::INDIRECT_COMMAND_READ | vk::AccessFlags2::TRANSFER_READ,
            "the appended segments and their count (compute writes) before the vertex shader, the indirect draw and the count copy read them",
        );
        rec.copy_buffer(&self.header, self.count_offset, &self.counts[slot], 0, 4);
        rec.memory_barrier(
            vk::PipelineStageFlags2::COPY,
            vk::AccessFlags2::TRANSFER_WRITE,
            vk::PipelineStageFlags2::HOST,
            vk::AccessFlags2::HOST_READ,
            "the count copy's write made visible to the host, which reads it after the fence",
        );
    }

    /// The items the last append of slot `slot` reached, without taking the count (after
    /// that frame completed; a frame that did not append leaves the one before's).
    pub fn peek_count(&self, slot: usize) -> Option<u32> {
        let bytes = self.counts[slot].mapped().ok()?;
        Some(u32::from_ne_bytes(bytes[..4].try_into().ok()?) / self.count_per_item)
    }

    /// The items slot `slot`'s last append reached (its counter over `count_per_item`),
    /// once, after that frame completed.
    pub fn take_count(&mut self, slot: usize) -> Option<u32> {
        if !std::mem::take(&mut self.counted[slot]) {
            return None;
        }
        let bytes = self.counts[slot].mapped().ok()?;
        Some(u32::from_ne_bytes(bytes[..4].try_into().ok()?) / self.count_per_item)
    }
}

/// The capacity to grow to when `wanted` items did not fit (at most `most`).
pub fn grown(wanted: u32, most: u32) -> u32 {
    ((wanted as u64 * 5 / 4).next_power_of_two().min(most as u64)) as u32
}
