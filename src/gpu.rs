//! The instance and device the renderer runs on.

use std::sync::Arc;

use vk_core::device::{Device, DeviceChoice, DeviceDesc};
use vk_core::instance::{Instance, InstanceDesc};
use vk_core::validation::ValidationMessage;

/// How to set up Vulkan.
#[derive(Clone, Debug, Default)]
pub struct GpuOptions {
    /// Validation layer on (any message it reports is collected).
    pub validation: bool,
    /// Which device.
    pub device: DeviceChoice,
    /// Extra instance extensions (window surfaces).
    pub instance_extensions: Vec<&'static std::ffi::CStr>,
    /// Extra device extensions (swapchain).
    pub device_extensions: Vec<&'static std::ffi::CStr>,
    /// A saved pipeline cache to start from (empty: cold).
    pub pipeline_cache: Vec<u8>,
}

/// An instance and a device.
#[derive(Clone)]
pub struct Gpu {
    /// The device (holds the instance).
    pub device: Arc<Device>,
}

impl Gpu {
    /// Creates the instance and device.
    pub fn new(options: &GpuOptions) -> crate::Result<Self> {
        let instance = Instance::new(&InstanceDesc {
            validation: options.validation,
            extensions: options.instance_extensions.clone(),
        })?;
        let device = Device::new(
            instance,
            &DeviceDesc {
                choice: options.device.clone(),
                extensions: options.device_extensions.clone(),
                present_to: None,
                pipeline_cache: options.pipeline_cache.clone(),
            },
        )?;
        Ok(Self { device })
    }

    /// Validation messages reported so far (empty when validation is off).
    pub fn validation_messages(&self) -> Vec<ValidationMessage> {
        self.device.instance().sink().messages()
    }
}
