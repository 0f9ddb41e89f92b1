//! Descriptor set layouts, pools and sets: how shaders find buffers and textures.
//!
//! GL equivalent: `glBindBufferBase(GL_UNIFORM_BUFFER, binding, ubo)` and
//! `glActiveTexture`/`glBindTexture`. Vulkan groups the bindings into a set whose layout is
//! part of the pipeline layout, allocated from a pool and written once.

use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{Check, Result};

/// A `VkDescriptorSetLayout`.
pub struct DescriptorSetLayout {
    device: Arc<Device>,
    layout: vk::DescriptorSetLayout,
}

impl DescriptorSetLayout {
    /// Creates a layout from its bindings.
    pub fn new(
        device: &Arc<Device>,
        bindings: &[vk::DescriptorSetLayoutBinding<'_>],
    ) -> Result<Self> {
        let info = vk::DescriptorSetLayoutCreateInfo::default().bindings(bindings);
        // SAFETY: valid device and create info.
        let layout = unsafe { device.raw().create_descriptor_set_layout(&info, None) }
            .check("vkCreateDescriptorSetLayout")?;
        Ok(Self {
            device: device.clone(),
            layout,
        })
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::DescriptorSetLayout {
        self.layout
    }
}

impl Drop for DescriptorSetLayout {
    fn drop(&mut self) {
        // SAFETY: pipelines using it hold their own copy of the layout information.
        unsafe {
            self.device
                .raw()
                .destroy_descriptor_set_layout(self.layout, None)
        };
    }
}

/// A `VkDescriptorPool`; its sets are freed with it.
pub struct DescriptorPool {
    device: Arc<Device>,
    pool: vk::DescriptorPool,
}

impl DescriptorPool {
    /// Creates a pool for up to `max_sets` sets with the given totals.
    pub fn new(
        device: &Arc<Device>,
        max_sets: u32,
        sizes: &[vk::DescriptorPoolSize],
    ) -> Result<Self> {
        let info = vk::DescriptorPoolCreateInfo::default()
            .max_sets(max_sets)
            .pool_sizes(sizes);
        // SAFETY: valid device and create info.
        let pool = unsafe { device.raw().create_descriptor_pool(&info, None) }
            .check("vkCreateDescriptorPool")?;
        Ok(Self {
            device: device.clone(),
            pool,
        })
    }

    /// Allocates one set of `layout`.
    pub fn allocate(&self, layout: &DescriptorSetLayout) -> Result<vk::DescriptorSet> {
        let layouts = [layout.raw()];
        let info = vk::DescriptorSetAllocateInfo::default()
            .descriptor_pool(self.pool)
            .set_layouts(&layouts);
        // SAFETY: valid pool and layout.
        let sets = unsafe { self.device.raw().allocate_descriptor_sets(&info) }
            .check("vkAllocateDescriptorSets")?;
        Ok(sets[0])
    }

    /// Points `binding` of `set` at a uniform buffer range.
    pub fn write_uniform_buffer(
        &self,
        set: vk::DescriptorSet,
        binding: u32,
        buffer: vk::Buffer,
        size: u64,
    ) {
        let info = [vk::DescriptorBufferInfo::default()
            .buffer(buffer)
            .offset(0)
            .range(size)];
        let write = vk::WriteDescriptorSet::default()
            .dst_set(set)
            .dst_binding(binding)
            .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
            .buffer_info(&info);
        // SAFETY: the set was allocated from this pool and is not in use by pending work.
        unsafe { self.device.raw().update_descriptor_sets(&[write], &[]) };
    }

    /// Points `binding` of `set` at a whole storage buffer.
    pub fn write_storage_buffer(&self, set: vk::DescriptorSet, binding: u32, buffer: vk::Buffer) {
        let info = [vk::DescriptorBufferInfo::default()
            .buffer(buffer)
            .offset(0)
            .range(vk::WHOLE_SIZE)];
        let write = vk::WriteDescriptorSet::default()
            .dst_set(set)
            .dst_binding(binding)
            .descriptor_type(vk::DescriptorType::STORAGE_BUFFER)
            .buffer_info(&info);
        // SAFETY: the set was allocated from this pool and is not in use by pending work.
        unsafe { self.device.raw().update_descriptor_sets(&[write], &[]) };
    }

    /// Points `binding` of `set` at a combined image sampler.
    pub fn write_image_sampler(
        &self,
        set: vk::DescriptorSet,
        binding: u32,
        view: vk::ImageView,
        sampler: vk::Sampler,
    ) {
        let info = [vk::DescriptorImageInfo::default()
            .image_view(view)
            .sampler(sampler)
            .image_layout(vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL)];
        let write = vk::WriteDescriptorSet::default()
            .dst_set(set)
            .dst_binding(binding)
            .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
            .image_info(&info);
        // SAFETY: the set was allocated from this pool and is not in use by pending work.
        unsafe { self.device.raw().update_descriptor_sets(&[write], &[]) };
    }
}

impl Drop for DescriptorPool {
    fn drop(&mut self) {
        // SAFETY: owners wait for work using the sets before dropping the pool.
        unsafe { self.device.raw().destroy_descriptor_pool(self.pool, None) };
    }
}
