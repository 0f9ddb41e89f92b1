//! Shader modules from SPIR-V.
//!
//! GL equivalent: `glCreateShader` + `glShaderSource` + `glCompileShader`. Vulkan takes
//! SPIR-V compiled ahead of time (here by `build.rs` through shaderc), so a GLSL error is a
//! build error, never a run-time surprise.

use std::io::Cursor;
use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{Check, Result, VkError};

/// A `VkShaderModule`.
pub struct ShaderModule {
    device: Arc<Device>,
    module: vk::ShaderModule,
}

impl ShaderModule {
    /// Creates a module from SPIR-V bytes (any alignment).
    pub fn new(device: &Arc<Device>, spirv: &[u8]) -> Result<Self> {
        let words = ash::util::read_spv(&mut Cursor::new(spirv))
            .map_err(|e| VkError::Unsupported(format!("invalid SPIR-V: {e}")))?;
        let info = vk::ShaderModuleCreateInfo::default().code(&words);
        // SAFETY: valid device; `words` is well-formed SPIR-V produced by shaderc at build time.
        let module = unsafe { device.raw().create_shader_module(&info, None) }
            .check("vkCreateShaderModule")?;
        Ok(Self {
            device: device.clone(),
            module,
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::ShaderModule {
        self.module
    }
}

impl Drop for ShaderModule {
    fn drop(&mut self) {
        // SAFETY: modules are only needed while pipelines are created; no pending use.
        unsafe { self.device.raw().destroy_shader_module(self.module, None) };
    }
}
