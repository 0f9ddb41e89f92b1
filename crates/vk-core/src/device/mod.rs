//! Physical-device listing and choice, the logical device, its queue and its allocator.
//!
//! GL equivalent: none; a GL context comes with one implicit device. Here the renderer
//! picks one explicitly and enables, one by one, the features its passes rely on:
//! `wideLines` (what makes `glLineWidth(5)` legal), `fillModeNonSolid`
//! (`glPolygonMode(GL_LINE)`), `depthBiasClamp` and `samplerAnisotropy`.

use std::ffi::CStr;
use std::mem::ManuallyDrop;
use std::sync::{Arc, Mutex, MutexGuard};

use ash::vk;
use gpu_allocator::vulkan::{Allocator, AllocatorCreateDesc};

use crate::error::{Check, Result, VkError};
use crate::instance::Instance;

mod physical;
mod submissions;

pub use physical::{
    choose, enumerate, ApiLevel, DeviceChoice, PhysicalDeviceInfo, RendererFeatures, EXTENSIONS_12,
};

/// Creates the pipeline cache, seeded with `data` when the driver accepts it.
fn create_pipeline_cache(device: &ash::Device, data: &[u8]) -> Result<vk::PipelineCache> {
    let info = vk::PipelineCacheCreateInfo::default().initial_data(data);
    // SAFETY: valid device; `data` outlives the call. The driver validates the header
    // (vendor, device, cache UUID) and starts empty on a mismatch.
    match unsafe { device.create_pipeline_cache(&info, None) } {
        Ok(cache) => Ok(cache),
        Err(e) if !data.is_empty() => {
            log::warn!("the saved pipeline cache was refused ({e}); starting cold");
            // SAFETY: as above, with no initial data.
            unsafe { device.create_pipeline_cache(&vk::PipelineCacheCreateInfo::default(), None) }
                .check("vkCreatePipelineCache")
        }
        Err(e) => Err(e).check("vkCreatePipelineCache"),
    }
}

/// `device` with its Vulkan 1.3 entry points taken from the extensions they were promoted
/// from: `vkCmdBeginRendering` is `vkCmdBeginRenderingKHR`, `vkCmdSetCullMode` is
/// `vkCmdSetCullModeEXT`, and so on (same signatures). A layer that reports Vulkan 1.2, such
/// as RenderDoc 1.24, may offer the extension names only.
///
/// # Safety
///
/// `device` was created from `instance` with VK_KHR_dynamic_rendering,
/// VK_KHR_synchronization2 and VK_EXT_extended_dynamic_state enabled.
unsafe fn with_extension_names(instance: &Instance, device: ash::Device) -> ash::Device {
    let gdpa = instance.raw().fp_v1_0().get_device_proc_addr;
    let handle = device.handle();
    let mut aliased = |name: &CStr| -> *const std::ffi::c_void {
        for suffix in ["KHR", "EXT"] {
            let Ok(n) = std::ffi::CString::new([name.to_bytes(), suffix.as_bytes()].concat())
            else {
                continue;
            };
            // SAFETY: a valid device of this instance and a NUL-terminated name.
            if let Some(f) = unsafe { gdpa(handle, n.as_ptr()) } {
                return f as *const _;
            }
        }
        // SAFETY: as above; the core name, for a command no extension renamed.
        unsafe { gdpa(handle, name.as_ptr()) }.map_or(std::ptr::null(), |f| f as *const _)
    };
    ash::Device::from_parts_1_3(
        handle,
        device.fp_v1_0().clone(),
        device.fp_v1_1().clone(),
        device.fp_v1_2().clone(),
        ash::DeviceFnV1_3::load(&mut aliased),
    )
}

/// A fixed-size string field of a Vulkan struct, as text.
/// What to create the logical device with.
#[derive(Clone, Default)]
pub struct DeviceDesc {
    /// Which physical device.
    pub choice: DeviceChoice,
    /// Extra device extensions (`VK_KHR_swapchain` for a window).
    pub extensions: Vec<&'static CStr>,
    /// A surface the device must be able to present to (devices that cannot are skipped).
    pub present_to: Option<Arc<crate::surface::Surface>>,
    /// What an earlier run's [`Device::pipeline_cache_data`] returned, to seed the pipeline
    /// cache (empty: start cold). The driver checks the header and ignores data from another
    /// device or driver version.
    pub pipeline_cache: Vec<u8>,
}

/// The logical device with one graphics+compute queue and the memory allocator.
pub struct Device {
    instance: Arc<Instance>,
    info: PhysicalDeviceInfo,
    device: ash::Device,
    queue: Mutex<vk::Queue>,
    queue_family: u32,
    enabled: RendererFeatures,
    pipeline_cache: vk::PipelineCache,
    allocator: ManuallyDrop<Mutex<Allocator>>,
    debug_utils: Option<ash::ext::debug_utils::Device>,
    /// Which submissions are made and which are known complete.
    submissions: submissions::Submissions,
}

impl Device {
    /// Chooses a physical device and creates the logical device on it.
    pub fn new(instance: Arc<Instance>, desc: &DeviceDesc) -> Result<Arc<Self>> {
        let mut list = enumerate(&instance)?;
        if let Some(surface) = &desc.present_to {
            // A device whose graphics queue cannot present to the window is not usable here.
            for d in &mut list {
                if let Some(f) = d.graphics_family {
                    if !surface.supports(d.handle, f) {
                        log::info!("'{}' cannot present to this window", d.name);
                        d.graphics_family = None;
                    }
                }
            }
        }
        let info = list[choose(&list, &desc.choice)?].clone();
        let queue_family = info
            .graphics_family
            .expect("usable devices have a graphics queue");
        let enabled = info.features;
        if !enabled.wide_lines {
            log::warn!(
                "'{}' has no wideLines: outlines and lines are drawn 1 px wide",
                info.name
            );
        }
        if !enabled.fill_mode_non_solid {
            log::warn!(
                "'{}' has no fillModeNonSolid: the back-face line outline is unavailable",
                info.name
            );
        }
        let features = vk::PhysicalDeviceFeatures::default()
            .wide_lines(enabled.wide_lines)
            .fill_mode_non_solid(enabled.fill_mode_non_solid)
            .depth_bias_clamp(enabled.depth_bias_clamp)
            .sampler_anisotropy(enabled.sampler_anisotropy)
            .fragment_stores_and_atomics(enabled.fragment_stores);
        // Dynamic rendering, synchronization2, the dynamic cull mode and maintenance4's
        // relaxed interface matching: core in Vulkan 1.3, or on 1.2 the extensions they came
        // from (shaders are SPIR-V 1.5, which both take).
        let level = info.level.expect("usable devices have an API level");
        let mut f13 = vk::PhysicalDeviceVulkan13Features::default()
            .dynamic_rendering(true)
            .synchronization2(true)
            .maintenance4(true);
        let mut m4 = vk::PhysicalDeviceMaintenance4FeaturesKHR::default().maintenance4(true);
        let mut dr =
            vk::PhysicalDeviceDynamicRenderingFeaturesKHR::default().dynamic_rendering(true);
        let mut s2 =
            vk::PhysicalDeviceSynchronization2FeaturesKHR::default().synchronization2(true);
        let mut eds = vk::PhysicalDeviceExtendedDynamicStateFeaturesEXT::default()
            .extended_dynamic_state(true);
        let priorities = [1.0f32];
        let queues = [vk::DeviceQueueCreateInfo::default()
            .queue_family_index(queue_family)
            .queue_priorities(&priorities)];
        let mut extensions: Vec<_> = desc.extensions.iter().map(|e| e.as_ptr()).collect();
        // Optional: GL's line and provoking-vertex rules, where the device has them (the GL
        // twin's matched pictures; `outline.line_rasterization`, `shading.provoking_vertex`).
        let mut line_features =
            vk::PhysicalDeviceLineRasterizationFeaturesEXT::default().bresenham_lines(true);
        let mut provoking_features =
            vk::PhysicalDeviceProvokingVertexFeaturesEXT::default().provoking_vertex_last(true);
        if enabled.bresenham_lines {
            extensions.push(ash::ext::line_rasterization::NAME.as_ptr());
        }
        if enabled.provoking_vertex_last {
            extensions.push(ash::ext::provoking_vertex::NAME.as_ptr());
        }
        if level == ApiLevel::Extensions12 {
            extensions.extend(EXTENSIONS_12.iter().map(|e| e.as_ptr()));
            log::info!(
                "'{}' used as Vulkan 1.2 (it reports {}, the instance asked for {}.{}): the 1.3 commands through VK_KHR_dynamic_rendering, VK_KHR_synchronization2, VK_EXT_extended_dynamic_state and VK_KHR_maintenance4",
                info.name,
                info.api_version_string(),
                vk::api_version_major(instance.api_version()),
                vk::api_version_minor(instance.api_version())
            );
        }
        let mut create = vk::DeviceCreateInfo::default()
            .queue_create_infos(&queues)
            .enabled_extension_names(&extensions)
            .enabled_features(&features);
        if enabled.bresenham_lines {
            create = create.push_next(&mut line_features);
        }
        if enabled.provoking_vertex_last {
            create = create.push_next(&mut provoking_features);
        }
        create = match level {
            ApiLevel::Core13 => create.push_next(&mut f13),
            ApiLevel::Extensions12 => create
                .push_next(&mut dr)
                .push_next(&mut s2)
                .push_next(&mut eds)
                .push_next(&mut m4),
        };
        // SAFETY: valid physical device; all pointers refer to locals that outlive the call.
        let device = unsafe { instance.raw().create_device(info.handle, &create, None) }
            .check("vkCreateDevice")?;
        let device = match level {
            ApiLevel::Core13 => device,
            // SAFETY: `device` was just created with the three extensions enabled.
            ApiLevel::Extensions12 => unsafe { with_extension_names(&instance, device) },
        };
        // SAFETY: the family and index were requested in `create`.
        let queue = unsafe { device.get_device_queue(queue_family, 0) };
        let allocator = Allocator::new(&AllocatorCreateDesc {
            instance: instance.raw().clone(),
            device: device.clone(),
            physical_device: info.handle,
            debug_settings: Default::default(),
            buffer_device_address: false,
            allocation_sizes: Default::default(),
        })?;
        let pipeline_cache = create_pipeline_cache(&device, &desc.pipeline_cache)?;
        log::info!("device: {} ({})", info.name, info.driver);
        let debug_utils = instance
            .debug_utils_enabled()
            .then(|| ash::ext::debug_utils::Device::new(instance.raw(), &device));
        Ok(Arc::new(Self {
            instance,
            info,
            device,
            queue: Mutex::new(queue),
            queue_family,
            enabled,
            pipeline_cache,
            allocator: ManuallyDrop::new(Mutex::new(allocator)),
            debug_utils,
            submissions: submissions::Submissions::default(),
        }))
    }

    /// Gives `handle` a name that validation messages, RenderDoc and gfxreconstruct show
    /// (`vkSetDebugUtilsObjectNameEXT`; GL: `glObjectLabel`). Does nothing without
    /// VK_EXT_debug_utils.
    ///
    /// # Safety
    ///
    /// `handle` is a live object of this device (or the device itself), not being named or
    /// destroyed by another thread at the same time.
    pub unsafe fn set_name<H: vk::Handle>(&self, handle: H, name: &str) {
        let Some(d) = &self.debug_utils else { return };
        // A NUL inside the name would end it early: drop such bytes.
        let Ok(name) = std::ffi::CString::new(name.replace('\0', "")) else {
            return;
        };
        let info = vk::DebugUtilsObjectNameInfoEXT::default()
            .object_handle(handle)
            .object_name(&name);
        // SAFETY: the caller's contract: a live object of this device; `name` outlives the
        // call. A failure (out of host memory) leaves the object unnamed, which is harmless.
        let _ = unsafe { d.set_debug_utils_object_name(&info) };
    }

    /// The debug-utils entry points, when the extension is on (command labels).
    pub(crate) fn debug_utils(&self) -> Option<&ash::ext::debug_utils::Device> {
        self.debug_utils.as_ref()
    }

    /// The ash device (function table and handle).
    pub fn raw(&self) -> &ash::Device {
        &self.device
    }

    /// The instance this device was created from.
    pub fn instance(&self) -> &Arc<Instance> {
        &self.instance
    }

    /// Facts about the physical device.
    pub fn info(&self) -> &PhysicalDeviceInfo {
        &self.info
    }

    /// The device's pipeline cache (GL has none in the API: drivers cache compiled programs
    /// behind the application's back). Every pipeline of this crate is created through it.
    pub fn pipeline_cache(&self) -> vk::PipelineCache {
        self.pipeline_cache
    }

    /// The pipeline cache's contents, to save and pass back as
    /// [`DeviceDesc::pipeline_cache`] in a later run.
    pub fn pipeline_cache_data(&self) -> Result<Vec<u8>> {
        // SAFETY: the cache belongs to this device and is internally synchronized.
        unsafe { self.device.get_pipeline_cache_data(self.pipeline_cache) }
            .check("vkGetPipelineCacheData")
    }

    /// Whether the device's memory is the host's: a CPU device (lavapipe) or an integrated
    /// GPU, where a staging copy only doubles the memory an upload needs.
    pub fn unified_memory(&self) -> bool {
        matches!(
            self.info.device_type,
            vk::PhysicalDeviceType::CPU | vk::PhysicalDeviceType::INTEGRATED_GPU
        )
    }

    /// Whether `samples` can be used for a colour + depth target on this device.
    pub fn supports_samples(&self, samples: vk::SampleCountFlags) -> bool {
        samples.as_raw().is_power_of_two() && self.info.sample_counts.contains(samples)
    }

    /// The optional features that were enabled.
    pub fn features(&self) -> RendererFeatures {
        self.enabled
    }

    /// The queue family of [`Device::queue`].
    pub fn queue_family(&self) -> u32 {
        self.queue_family
    }

    /// The graphics queue; hold the guard while submitting (queues need external sync).
    pub fn queue(&self) -> MutexGuard<'_, vk::Queue> {
        self.queue.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The memory allocator.
    pub fn allocator(&self) -> MutexGuard<'_, Allocator> {
        self.allocator.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// A line width the device can draw: clamped to the range, rounded to the granularity,
    /// and 1 when `wideLines` is absent.
    pub fn clamp_line_width(&self, width: f32) -> f32 {
        if !self.enabled.wide_lines {
            return 1.0;
        }
        let [lo, hi] = self.info.line_width_range;
        let g = self.info.line_width_granularity.max(f32::EPSILON);
        let w = width.clamp(lo, hi);
        (lo + ((w - lo) / g).round() * g).clamp(lo, hi)
    }

    /// GPU memory in use: (bytes allocated, bytes reserved in memory blocks), from
    /// gpu-allocator's report.
    pub fn memory_in_use(&self) -> (u64, u64) {
        let r = self.allocator().generate_report();
        (r.total_allocated_bytes, r.total_capacity_bytes)
    }

    /// The allocations of at least `min_bytes`, by the name they were made with.
    pub fn big_allocations(&self, min_bytes: u64) -> Vec<(String, u64)> {
        self.allocator()
            .generate_report()
            .allocations
            .into_iter()
            .filter(|a| a.size >= min_bytes)
            .map(|a| (a.name, a.size))
            .collect()
    }

    /// Formats from `candidates` usable as a depth attachment, first match wins.
    pub fn find_depth_format(&self, candidates: &[vk::Format]) -> Result<vk::Format> {
        for &format in candidates {
            // SAFETY: valid physical device.
            let props = unsafe {
                self.instance
                    .raw()
                    .get_physical_device_format_properties(self.info.handle, format)
            };
            if props
                .optimal_tiling_features
                .contains(vk::FormatFeatureFlags::DEPTH_STENCIL_ATTACHMENT)
            {
                return Ok(format);
            }
        }
        Err(VkError::Unsupported("no depth attachment format".into()))
    }
}

impl Drop for Device {
    fn drop(&mut self) {
        // SAFETY: every object created from this device holds an Arc to it, so none is alive;
        // waiting for idle makes sure no submitted work still uses them. The allocator frees
        // its memory blocks before the device is destroyed.
        unsafe {
            let _ = self.device.device_wait_idle();
            self.device
                .destroy_pipeline_cache(self.pipeline_cache, None);
            ManuallyDrop::drop(&mut self.allocator);
            self.device.destroy_device(None);
        }
    }
}
