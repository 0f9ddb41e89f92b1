//! The validation sink catches real mistakes: a deliberately invalid call must land in it.
//! (Every other Vulkan test asserts the sink stays empty; this one proves it can fill.)

// A deliberately invalid raw call: the one unsafe block of the tests.
#![allow(unsafe_code)]

use ash::vk;
use vk_core::device::{Device, DeviceChoice, DeviceDesc};
use vk_core::instance::{Instance, InstanceDesc};

#[test]
fn an_invalid_call_is_reported() {
    let instance = Instance::new(&InstanceDesc {
        validation: true,
        extensions: vec![],
    })
    .expect("instance with validation (is vulkan-validationlayers installed?)");
    let device = Device::new(
        instance,
        &DeviceDesc {
            choice: DeviceChoice::Driver(vk::DriverId::MESA_LLVMPIPE),
            extensions: vec![],
            present_to: None,
            pipeline_cache: Vec::new(),
        },
    )
    .expect("lavapipe (is mesa-vulkan-drivers installed?)");
    assert!(device.instance().sink().messages().is_empty());
    // A buffer of size 0 breaks VUID-VkBufferCreateInfo-size-00912.
    let info = vk::BufferCreateInfo::default()
        .size(0)
        .usage(vk::BufferUsageFlags::UNIFORM_BUFFER);
    // SAFETY: deliberately invalid parameters (the point of the test); the layer reports
    // them. The buffer, if created, is destroyed right away.
    unsafe {
        if let Ok(b) = device.raw().create_buffer(&info, None) {
            device.raw().destroy_buffer(b, None);
        }
    }
    let messages = device.instance().sink().take();
    assert!(
        messages
            .iter()
            .any(|m| m.id.contains("VUID-VkBufferCreateInfo-size-00912")),
        "expected the size-0 error, got {messages:?}"
    );
}
