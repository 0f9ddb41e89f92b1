//! The validation layer as every Vulkan test runs it: synchronization validation is on (a
//! missing barrier is reported, not only a wrong layout), and the messages name the objects
//! and command buffers involved (VK_EXT_debug_utils names), so a failing test says "outline
//! culling depth", not a handle.

use toonvk::{Gpu, GpuOptions};
use vk_core::buffer::Buffer;
use vk_core::device::DeviceChoice;
use vk_core::frame_slot::FrameSlot;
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
    let mut slot = FrameSlot::new(device, "hazard test commands").unwrap();
    slot.record_and_wait(None, |rec| {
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
    })
    .unwrap();
    taken(gpu)
}

/// The messages the layer reported since the last call, as text.
fn taken(gpu: &Gpu) -> Vec<String> {
    gpu.device
        .instance()
        .sink()
        .take()
        .iter()
        .map(|m| m.to_string())
        .collect()
}

fn lavapipe() -> Gpu {
    Gpu::new(&GpuOptions {
        validation: true,
        device: DeviceChoice::Driver(vk::DriverId::MESA_LLVMPIPE),
        ..Default::default()
    })
    .expect("lavapipe with the validation layer (scripts/setup.sh installs both)")
}

#[test]
fn a_missing_barrier_is_reported_naming_the_buffer() {
    let gpu = lavapipe();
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

/// A buffer dropped while a submission that uses it is still in flight is destroyed only
/// after that submission completes (`Device::wait_for_submissions` in every vk-core
/// `Drop`): the layer reports no "in use" destruction. Without the wait in `Buffer`'s
/// `Drop` this test crashes (lavapipe copies out of freed memory: SIGSEGV).
#[test]
fn an_object_dropped_while_its_frame_is_in_flight_outlives_the_frame() {
    let gpu = lavapipe();
    let device = &gpu.device;
    let usage = vk::BufferUsageFlags::TRANSFER_SRC | vk::BufferUsageFlags::TRANSFER_DST;
    // Big enough that the copy is still running when the buffers are dropped.
    let size = 64 << 20;
    let mut slot = FrameSlot::new(device, "in-flight test commands").unwrap();
    for _ in 0..4 {
        let src = Buffer::new(
            device,
            "in-flight source",
            size,
            usage,
            MemoryLocation::GpuOnly,
        )
        .unwrap();
        let dst = Buffer::new(
            device,
            "in-flight copy",
            size,
            usage,
            MemoryLocation::GpuOnly,
        )
        .unwrap();
        slot.record(None, None, |rec| rec.copy_buffer(&src, 0, &dst, 0, size))
            .unwrap();
        drop(dst);
        drop(src);
    }
    slot.wait().unwrap();
    let messages = taken(&gpu);
    assert!(messages.is_empty(), "{messages:?}");
}

/// The recorder checks what the specification requires of a draw (debug builds, as the
/// tests run): a draw with no rendering scope open panics with what is missing.
#[test]
#[cfg(debug_assertions)]
fn a_draw_outside_rendering_is_caught_by_the_recorder() {
    let gpu = lavapipe();
    let mut slot = FrameSlot::new(&gpu.device, "misuse test commands").unwrap();
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let _ = slot.record_and_wait(None, |rec| rec.draw(3));
    }));
    let message = caught
        .err()
        .and_then(|e| e.downcast_ref::<String>().cloned())
        .expect("a draw outside rendering panics");
    assert!(
        message.contains("vkCmdDraw outside a rendering scope"),
        "{message}"
    );
    // The slot is still usable: its fence was not reset for the recording that panicked
    // (the next one does not wait forever), and the unfinished buffer is reset.
    // On a thread of its own, so that a hang fails the test instead of stopping it.
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(slot.record_and_wait(None, |_| ()).is_ok());
    });
    let done = rx.recv_timeout(std::time::Duration::from_secs(60));
    assert_eq!(done, Ok(true), "a recording after a panicked one completes");
    let messages = taken(&gpu);
    assert!(messages.is_empty(), "{messages:?}");
}
