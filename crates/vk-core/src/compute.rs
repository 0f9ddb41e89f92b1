//! Compute pipelines.
//!
//! GL equivalent: a compute program (`glDispatchCompute`, GL 4.3 — beyond GL 3, where the
//! report had no way to extract lines on the GPU).

use std::ffi::CStr;
use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{Result, VkError};
use crate::pipeline::PipelineLayout;
use crate::shader::ShaderModule;

/// A compute `VkPipeline`.
pub struct ComputePipeline {
    device: Arc<Device>,
    pipeline: vk::Pipeline,
}

const ENTRY: &CStr = c"main";

impl ComputePipeline {
    /// Builds a compute pipeline from one shader.
    pub fn new(
        device: &Arc<Device>,
        layout: &PipelineLayout,
        shader: &ShaderModule,
    ) -> Result<Self> {
        let stage = vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::COMPUTE)
            .module(shader.raw())
            .name(ENTRY);
        let info = vk::ComputePipelineCreateInfo::default()
            .stage(stage)
            .layout(layout.raw());
        // SAFETY: valid device, layout and module; pointers refer to locals.
        let pipelines = unsafe {
            device
                .raw()
                .create_compute_pipelines(vk::PipelineCache::null(), &[info], None)
        }
        .map_err(|(_, result)| VkError::Call {
            call: "vkCreateComputePipelines",
            result,
        })?;
        Ok(Self {
            device: device.clone(),
            pipeline: pipelines[0],
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Pipeline {
        self.pipeline
    }
}

impl Drop for ComputePipeline {
    fn drop(&mut self) {
        // SAFETY: owners wait for the device before dropping pipelines.
        unsafe { self.device.raw().destroy_pipeline(self.pipeline, None) };
    }
}
