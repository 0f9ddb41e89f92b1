//! Buffers backed by gpu-allocator memory, and staging uploads.
//!
//! GL equivalent: `glGenBuffers` + `glBufferData`. In Vulkan the buffer, its memory and the
//! copy into device-local memory are three explicit steps.

use std::sync::Arc;

use ash::vk;
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme};
use gpu_allocator::MemoryLocation;

use crate::commands::OneShot;
use crate::device::Device;
use crate::error::{Check, Result, VkError};

/// A `VkBuffer` with its memory.
pub struct Buffer {
    device: Arc<Device>,
    buffer: vk::Buffer,
    allocation: Option<Allocation>,
    size: u64,
    usage: vk::BufferUsageFlags,
}

impl Buffer {
    /// Creates a buffer of `size` bytes in `location` (GpuOnly, CpuToGpu, GpuToCpu).
    pub fn new(
        device: &Arc<Device>,
        name: &str,
        size: u64,
        usage: vk::BufferUsageFlags,
        location: MemoryLocation,
    ) -> Result<Self> {
        let size = size.max(4);
        let info = vk::BufferCreateInfo::default()
            .size(size)
            .usage(usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE);
        let raw = device.raw();
        // SAFETY: `device` is alive (we hold its Arc); the create info is a local with a
        // non-zero size.
        let buffer = unsafe { raw.create_buffer(&info, None) }.check("vkCreateBuffer")?;
        // SAFETY: `buffer` was just created on this device.
        let requirements = unsafe { raw.get_buffer_memory_requirements(buffer) };
        let allocation = device.allocator().allocate(&AllocationCreateDesc {
            name,
            requirements,
            location,
            linear: true,
            allocation_scheme: AllocationScheme::GpuAllocatorManaged,
        });
        let allocation = match allocation {
            Ok(a) => a,
            Err(e) => {
                // SAFETY: the buffer is unused and not bound.
                unsafe { raw.destroy_buffer(buffer, None) };
                return Err(e.into());
            }
        };
        // SAFETY: `buffer` was just created on this device and is ours alone.
        unsafe { device.set_name(buffer, name) };
        let this = Self {
            device: device.clone(),
            buffer,
            allocation: Some(allocation),
            size,
            usage,
        };
        let a = this.allocation.as_ref().expect("set above");
        // SAFETY: the allocation satisfies `requirements` and is bound to nothing else; on
        // failure `this` is dropped, which frees both.
        unsafe { raw.bind_buffer_memory(buffer, a.memory(), a.offset()) }
            .check("vkBindBufferMemory")?;
        Ok(this)
    }

    /// Creates a buffer holding `data` for the GPU to read. On a device whose memory is
    /// the host's (CPU devices such as lavapipe, integrated GPUs) the data is written into
    /// it directly; elsewhere it goes into device-local memory through a staging buffer.
    pub fn with_data(
        device: &Arc<Device>,
        name: &str,
        data: &[u8],
        usage: vk::BufferUsageFlags,
    ) -> Result<Self> {
        if device.unified_memory() {
            let mut buffer = Self::new(
                device,
                name,
                data.len() as u64,
                usage,
                MemoryLocation::CpuToGpu,
            )?;
            buffer.write(0, data)?;
            return Ok(buffer);
        }
        let buffer = Self::new(
            device,
            name,
            data.len() as u64,
            usage | vk::BufferUsageFlags::TRANSFER_DST,
            MemoryLocation::GpuOnly,
        )?;
        let mut staging = Self::new(
            device,
            "staging",
            data.len() as u64,
            vk::BufferUsageFlags::TRANSFER_SRC,
            MemoryLocation::CpuToGpu,
        )?;
        staging.write(0, data)?;
        let once = OneShot::begin(device)?;
        let region = vk::BufferCopy::default().size(data.len() as u64);
        // SAFETY: both buffers are alive until the submission below has completed.
        unsafe {
            device
                .raw()
                .cmd_copy_buffer(once.cmd(), staging.raw(), buffer.raw(), &[region])
        };
        // The host's writes to `staging` are visible to the copy: vkQueueSubmit makes
        // earlier host writes to host-coherent memory available to the device.
        once.submit_and_wait()?;
        Ok(buffer)
    }

    /// Copies `bytes` bytes from the start of this buffer (a `TRANSFER_SRC` buffer the GPU
    /// has finished writing: the caller waited for the work that wrote it) to the host
    /// (GL: `glGetBufferSubData`).
    pub fn read_back(&self, bytes: u64) -> Result<Vec<u8>> {
        let bytes = bytes.min(self.size);
        if bytes == 0 {
            return Ok(Vec::new());
        }
        let host = Self::new(
            &self.device,
            "read-back",
            bytes,
            vk::BufferUsageFlags::TRANSFER_DST,
            MemoryLocation::GpuToCpu,
        )?;
        let once = OneShot::begin(&self.device)?;
        let region = vk::BufferCopy::default().size(bytes);
        // SAFETY: `once.cmd()` is recording and ours; both buffers are live, `self` has
        // TRANSFER_SRC usage (the caller's side of the contract; validation names it if not)
        // and both hold `bytes`; they outlive the submission waited for below.
        unsafe {
            self.device
                .raw()
                .cmd_copy_buffer(once.cmd(), self.buffer, host.raw(), &[region])
        };
        once.submit_and_wait_for_host()?;
        Ok(host.mapped()?[..bytes as usize].to_vec())
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Buffer {
        self.buffer
    }

    /// What it was created for (the recorder checks it where the buffer is bound or
    /// copied).
    pub fn usage(&self) -> vk::BufferUsageFlags {
        self.usage
    }

    /// Size in bytes.
    pub fn size(&self) -> u64 {
        self.size
    }

    /// Copies `data` into a host-visible buffer at `offset`.
    pub fn write(&mut self, offset: usize, data: &[u8]) -> Result<()> {
        let slice = self.mapped_mut()?;
        let end = offset + data.len();
        if end > slice.len() {
            return Err(VkError::Unsupported(format!(
                "write of {} bytes at {offset} past a {}-byte buffer",
                data.len(),
                slice.len()
            )));
        }
        slice[offset..end].copy_from_slice(data);
        Ok(())
    }

    /// The mapped bytes of a host-visible buffer.
    pub fn mapped(&self) -> Result<&[u8]> {
        self.allocation
            .as_ref()
            .and_then(|a| a.mapped_slice())
            .ok_or_else(|| VkError::Unsupported("buffer is not host visible".into()))
    }

    /// The mapped bytes of a host-visible buffer, writable.
    pub fn mapped_mut(&mut self) -> Result<&mut [u8]> {
        self.allocation
            .as_mut()
            .and_then(|a| a.mapped_slice_mut())
            .ok_or_else(|| VkError::Unsupported("buffer is not host visible".into()))
    }
}

impl Drop for Buffer {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        if let Some(allocation) = self.allocation.take() {
            let _ = self.device.allocator().free(allocation);
        }
        // SAFETY: `wait_for_submissions` above: no pending submission can use the buffer.
        unsafe { self.device.raw().destroy_buffer(self.buffer, None) };
    }
}
