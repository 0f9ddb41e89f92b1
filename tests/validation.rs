//! The validation layer as every Vulkan test runs it: synchronization validation is on (a
//! missing barrier is reported, not only a wrong layout), and the messages name the objects
//! and command buffers involved (VK_EXT_debug_utils names), so a failing test says "outline
//! culling depth", not a handle.

use toonvk::{Gpu, GpuOptions};
use vk_core::buffer::Buffer;
use vk_core::commands::CommandPool;
use vk_core::device::DeviceChoice;
use vk_core::record::Recorder;
use vk_core::{vk, MemoryLocation};

/// Writes a buffer, then copies from it, with or without the barrier between; returns the
/// messages the layer reported.
fn write_then_copy(gpu: &Gpu, barrier: bool) -> Vec<String> {
    let device = &gpu.device;
    let usage = vk::BufferUsageFlags::TRANSFER_SRC | vk::BufferUsageFlags::TRANSFER_DST;
    let src = Buffer::new(device, "hazard source", 256, usage, MemoryLocation::GpuOnly).unwrap();
    let dst = Buffer::new(
        device,
        "hazard destination",
        256,
        usage,
        MemoryLocation::GpuOnly,
    )
    .unwrap();
    let pool = CommandPool::new(device).unwrap();
    let cmd = pool.allocate("hazard test commands", 1).unwrap()[0];
    // SAFETY: `cmd` was just allocated from `pool` on this device and is used only here;
    // both buffers outlive `submit_and_wait`.
    let rec = unsafe { Recorder::new(device, cmd) };
    rec.begin().unwrap();
    rec.section("write then copy");
    rec.update_buffer(&src, 0, &[7u8; 64]);
    if barrier {
        rec.memory_barrier(
            vk::PipelineStageFlags2::COPY,
            vk::AccessFlags2::TRANSFER_WRITE,
            vk::PipelineStageFlags2::COPY,
            vk::AccessFlags2::TRANSFER_READ,
            "the update's write before the copy reads the source",
        );
    }
    rec.copy_buffer(&src, 0, &dst, 0, 64);
    rec.end_sections();
    rec.submit_and_wait(device).unwrap();
    device
        .instance()
        .sink()
        .take()
        .iter()
        .map(|m| m.to_string())
        .collect()
}

#[test]
fn a_missing_barrier_is_reported_naming_the_buffer() {
    let gpu = Gpu::new(&GpuOptions {
        validation: true,
        device: DeviceChoice::Driver(vk::DriverId::MESA_LLVMPIPE),
        ..Default::default()
    })
    .expect("lavapipe with the validation layer (scripts/setup.sh installs both)");
    assert!(gpu.device.instance().debug_utils_enabled());
    let clean = write_then_copy(&gpu, true);
    assert!(clean.is_empty(), "with the barrier: {clean:?}");
    let hazard = write_then_copy(&gpu, false);
    assert!(
        hazard
            .iter()
            .any(|m| m.contains("SYNC-HAZARD-READ-AFTER-WRITE")
                && m.contains("name = hazard source")
                && m.contains("[hazard source]")),
        "without the barrier: {hazard:?}"
    );
}
