//! Compute pipelines.
//!
//! GL equivalent: a compute program (`glDispatchCompute`, GL 4.3 — beyond GL 3, where the
//! report had no way to extract lines on the GPU).

use std::ffi::CStr;
use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{Result, VkError};
use crate::pipeline::{PipelineLayout, SpecConstant, SpecializationData};
use crate::shader::ShaderModule;

/// A compute `VkPipeline`.
pub struct ComputePipeline {
    device: Arc<Device>,
    pipeline: vk::Pipeline,
    /// Its layout, held: it outlives the pipeline.
    layout: Arc<PipelineLayout>,
    name: String,
    specialization: Vec<SpecConstant>,
}

const ENTRY: &CStr = c"main";

impl ComputePipeline {
    /// Builds a compute pipeline called `name` from one shader with `specialization`
    /// constants.
    pub fn new(
        device: &Arc<Device>,
        name: &str,
        layout: &Arc<PipelineLayout>,
        shader: &ShaderModule,
        specialization: &[SpecConstant],
    ) -> Result<Self> {
        let spec = SpecializationData::new(specialization);
        let spec_info = spec.info();
        let stage = vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::COMPUTE)
            .module(shader.raw())
            .name(ENTRY)
            .specialization_info(&spec_info);
        let info = vk::ComputePipelineCreateInfo::default()
            .stage(stage)
            .layout(layout.raw());
        // SAFETY: the device (which owns the pipeline cache), layout and module are alive;
        // the pointers in `info` refer to locals that outlive the call.
        let pipelines = unsafe {
            device
                .raw()
                .create_compute_pipelines(device.pipeline_cache(), &[info], None)
        }
        .map_err(|(_, result)| VkError::Call {
            call: "vkCreateComputePipelines",
            result,
        })?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(pipelines[0], &format!("compute: {name}")) };
        Ok(Self {
            device: device.clone(),
            pipeline: pipelines[0],
            layout: layout.clone(),
            name: name.to_owned(),
            specialization: specialization.to_vec(),
        })
    }

    /// The layout it was built with.
    pub fn layout(&self) -> &PipelineLayout {
        &self.layout
    }

    /// Its name, for messages and printing.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The specialization constants it was built with.
    pub fn specialization(&self) -> &[SpecConstant] {
        &self.specialization
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::Pipeline {
        self.pipeline
    }
}

impl Drop for ComputePipeline {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none uses the pipeline.
        unsafe { self.device.raw().destroy_pipeline(self.pipeline, None) };
    }
}
