//! Descriptor set layouts, pools and sets: how shaders find buffers and textures.
//!
//! GL equivalent: `glBindBufferBase(GL_UNIFORM_BUFFER, binding, ubo)` and
//! `glActiveTexture`/`glBindTexture`. Vulkan groups the bindings into a set whose layout is
//! part of the pipeline layout, allocated from a pool and written once.

use std::sync::Arc;

use ash::vk;

use crate::buffer::Buffer;
use crate::device::Device;
use crate::error::{Check, Result};
use crate::texture::{Sampler, Texture};

/// A `VkDescriptorSetLayout`.
pub struct DescriptorSetLayout {
    device: Arc<Device>,
    layout: vk::DescriptorSetLayout,
    description: String,
    bindings: Vec<LayoutBinding>,
}

/// One binding of a set layout as data: two layouts with the same list are "identically
/// defined" (the specification's compatibility), so a set of one binds where the other
/// is expected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LayoutBinding {
    /// Binding number.
    pub binding: u32,
    /// Descriptor type.
    pub ty: vk::DescriptorType,
    /// Array size.
    pub count: u32,
    /// Stages that see it.
    pub stages: vk::ShaderStageFlags,
}

impl DescriptorSetLayout {
    /// Creates a layout called `name` from its bindings.
    pub fn new(
        device: &Arc<Device>,
        name: &str,
        bindings: &[vk::DescriptorSetLayoutBinding<'_>],
    ) -> Result<Self> {
        let info = vk::DescriptorSetLayoutCreateInfo::default().bindings(bindings);
        // SAFETY: `device` is alive (we hold its Arc); the create info points at locals that
        // outlive the call.
        let layout = unsafe { device.raw().create_descriptor_set_layout(&info, None) }
            .check("vkCreateDescriptorSetLayout")?;
        // SAFETY: just created on this device, ours alone.
        unsafe { device.set_name(layout, name) };
        // Runs of bindings of one kind read as one: "bindings 0-8 STORAGE_BUFFER (…)".
        let mut runs: Vec<(u32, u32, String)> = Vec::new();
        for b in bindings {
            let kind = format!(
                "{:?}{} ({:?})",
                b.descriptor_type,
                if b.descriptor_count > 1 {
                    format!(" x{}", b.descriptor_count)
                } else {
                    String::new()
                },
                b.stage_flags
            );
            match runs.last_mut() {
                Some((_, last, k)) if *k == kind && *last + 1 == b.binding => *last = b.binding,
                _ => runs.push((b.binding, b.binding, kind)),
            }
        }
        let description = format!(
            "{name}: {}",
            runs.iter()
                .map(|(a, b, k)| if a == b {
                    format!("binding {a} {k}")
                } else {
                    format!("bindings {a}-{b} {k}")
                })
                .collect::<Vec<_>>()
                .join(", ")
        );
        Ok(Self {
            device: device.clone(),
            layout,
            description,
            bindings: bindings
                .iter()
                .map(|b| LayoutBinding {
                    binding: b.binding,
                    ty: b.descriptor_type,
                    count: b.descriptor_count,
                    stages: b.stage_flags,
                })
                .collect(),
        })
    }

    /// Its bindings, as data.
    pub fn bindings(&self) -> &[LayoutBinding] {
        &self.bindings
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::DescriptorSetLayout {
        self.layout
    }

    /// Its name and bindings, as `toonvk explain` prints them.
    pub fn description(&self) -> &str {
        &self.description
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
    /// Creates a pool for up to `max_sets` sets with the given totals (shared: each set
    /// allocated from it holds it).
    pub fn new(
        device: &Arc<Device>,
        max_sets: u32,
        sizes: &[vk::DescriptorPoolSize],
    ) -> Result<Arc<Self>> {
        let info = vk::DescriptorPoolCreateInfo::default()
            .max_sets(max_sets)
            .pool_sizes(sizes);
        // SAFETY: `device` is alive (we hold its Arc); the create info points at locals that
        // outlive the call.
        let pool = unsafe { device.raw().create_descriptor_pool(&info, None) }
            .check("vkCreateDescriptorPool")?;
        Ok(Arc::new(Self {
            device: device.clone(),
            pool,
        }))
    }

    /// Allocates one set of `layout` with every binding written: the set never exists
    /// unwritten, and nothing can have recorded it before its writes (GL: the
    /// `glBindBufferBase` / `glBindTexture` state a draw reads, fixed here once).
    pub fn allocate(
        self: &Arc<Self>,
        name: &str,
        layout: &DescriptorSetLayout,
        writes: &[(u32, Write<'_>)],
    ) -> Result<DescriptorSet> {
        let layouts = [layout.raw()];
        let info = vk::DescriptorSetAllocateInfo::default()
            .descriptor_pool(self.pool)
            .set_layouts(&layouts);
        // SAFETY: the pool and layout are alive; the pool is used by this thread only
        // (`&self` of a value that is not shared across threads while allocating).
        let sets = unsafe { self.device.raw().allocate_descriptor_sets(&info) }
            .check("vkAllocateDescriptorSets")?;
        let set = sets[0];
        // SAFETY: just allocated from this pool, ours alone.
        unsafe { self.device.set_name(set, name) };
        for (binding, w) in writes {
            let buffer_info;
            let image_info;
            let mut write = vk::WriteDescriptorSet::default()
                .dst_set(set)
                .dst_binding(*binding);
            match w {
                Write::Uniform(buffer, size) => {
                    buffer_info = [vk::DescriptorBufferInfo::default()
                        .buffer(buffer.raw())
                        .offset(0)
                        .range(*size)];
                    write = write
                        .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                        .buffer_info(&buffer_info);
                }
                Write::Storage(buffer) => {
                    buffer_info = [vk::DescriptorBufferInfo::default()
                        .buffer(buffer.raw())
                        .offset(0)
                        .range(vk::WHOLE_SIZE)];
                    write = write
                        .descriptor_type(vk::DescriptorType::STORAGE_BUFFER)
                        .buffer_info(&buffer_info);
                }
                Write::ImageSampler(texture, sampler) => {
                    image_info = [vk::DescriptorImageInfo::default()
                        .image_view(texture.view())
                        .sampler(sampler.raw())
                        .image_layout(vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL)];
                    write = write
                        .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                        .image_info(&image_info);
                }
            }
            // SAFETY: `set` was allocated just above from this pool, so no command buffer
            // has recorded it; the buffer, texture and sampler are alive (their owners keep
            // them as long as the set is used).
            unsafe { self.device.raw().update_descriptor_sets(&[write], &[]) };
        }
        Ok(DescriptorSet {
            set,
            bindings: layout.bindings().to_vec(),
            _pool: self.clone(),
        })
    }
}

/// What one binding of a new set points at.
pub enum Write<'a> {
    /// A uniform buffer's first `u64` bytes.
    Uniform(&'a Buffer, u64),
    /// A whole storage buffer.
    Storage(&'a Buffer),
    /// A combined image sampler.
    ImageSampler(&'a Texture, &'a Sampler),
}

/// A descriptor set allocated and written by [`DescriptorPool::allocate`]: the only way to
/// get one, so a bound set is always a complete one. It holds its pool (as vulkano's sets
/// do), so the pool outlives every set made from it whatever order their owners drop in.
#[derive(Clone)]
pub struct DescriptorSet {
    set: vk::DescriptorSet,
    /// The bindings of the layout it was allocated with (the recorder checks them against
    /// the pipeline layout's set where it is bound).
    bindings: Vec<LayoutBinding>,
    _pool: Arc<DescriptorPool>,
}

impl std::fmt::Debug for DescriptorSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "DescriptorSet({:?})", self.set)
    }
}

impl DescriptorSet {
    /// The raw handle.
    pub fn raw(&self) -> vk::DescriptorSet {
        self.set
    }

    /// The bindings of the layout it was allocated with.
    pub fn bindings(&self) -> &[LayoutBinding] {
        &self.bindings
    }
}

impl Drop for DescriptorPool {
    fn drop(&mut self) {
        self.device.wait_for_submissions();
        // SAFETY: no submission is pending (just waited for), so none uses a set of the pool;
        // each `DescriptorSet` holds this pool's Arc, so none is alive either.
        unsafe { self.device.raw().destroy_descriptor_pool(self.pool, None) };
    }
}
