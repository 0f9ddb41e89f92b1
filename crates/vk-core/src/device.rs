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

/// How to choose the physical device.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum DeviceChoice {
    /// Discrete GPU first, then integrated, virtual, CPU (lavapipe), other.
    #[default]
    Auto,
    /// The first device (in the order of `Auto`) whose name contains this, ignoring case.
    NameContains(String),
    /// The first device with this driver, e.g. `vk::DriverId::MESA_LLVMPIPE` for lavapipe.
    Driver(vk::DriverId),
}

impl DeviceChoice {
    /// `--device NAME` if given, else `TOONVK_DEVICE`, else automatic. `driver:NAME`
    /// selects by driver id instead of device name (see [`DeviceChoice::parse`]).
    pub fn from_name_or_env(name: Option<&str>) -> Self {
        match name.map(str::to_owned).or_else(|| {
            std::env::var("TOONVK_DEVICE")
                .ok()
                .filter(|s| !s.is_empty())
        }) {
            Some(n) => Self::parse(&n),
            None => DeviceChoice::Auto,
        }
    }

    /// `driver:lavapipe` (or `llvmpipe`, `radv`, `anv`, `nvidia`, `amd`) picks by driver id;
    /// anything else is a device-name substring.
    pub fn parse(spec: &str) -> Self {
        if let Some(driver) = spec.strip_prefix("driver:") {
            let id = match driver.to_lowercase().as_str() {
                "lavapipe" | "llvmpipe" => Some(vk::DriverId::MESA_LLVMPIPE),
                "radv" => Some(vk::DriverId::MESA_RADV),
                "anv" | "intel" => Some(vk::DriverId::INTEL_OPEN_SOURCE_MESA),
                "nvidia" => Some(vk::DriverId::NVIDIA_PROPRIETARY),
                "amd" => Some(vk::DriverId::AMD_PROPRIETARY),
                _ => None,
            };
            if let Some(id) = id {
                return DeviceChoice::Driver(id);
            }
        }
        DeviceChoice::NameContains(spec.to_owned())
    }
}

/// The optional features the renderer uses, as the device reports them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RendererFeatures {
    /// Lines wider than one pixel (`glLineWidth` > 1).
    pub wide_lines: bool,
    /// `polygonMode` LINE and POINT (`glPolygonMode`).
    pub fill_mode_non_solid: bool,
    /// A non-zero depth-bias clamp.
    pub depth_bias_clamp: bool,
    /// Anisotropic texture filtering.
    pub sampler_anisotropy: bool,
}

/// What the renderer needs to know about one physical device.
#[derive(Clone, Debug)]
pub struct PhysicalDeviceInfo {
    /// The handle (valid while the instance lives).
    pub handle: vk::PhysicalDevice,
    /// `deviceName`.
    pub name: String,
    /// Discrete, integrated, CPU, ...
    pub device_type: vk::PhysicalDeviceType,
    /// The driver id (e.g. `MESA_LLVMPIPE`).
    pub driver_id: vk::DriverId,
    /// Driver name and info strings.
    pub driver: String,
    /// The device's Vulkan version.
    pub api_version: u32,
    /// The optional features present.
    pub features: RendererFeatures,
    /// Whether dynamic rendering and synchronization2 are present (required).
    pub has_core_13_features: bool,
    /// `lineWidthRange`.
    pub line_width_range: [f32; 2],
    /// `lineWidthGranularity`.
    pub line_width_granularity: f32,
    /// `strictLines`: wide lines are rasterized as rectangles (else parallelograms).
    pub strict_lines: bool,
    /// Nanoseconds per timestamp tick.
    pub timestamp_period: f32,
    /// Whether the graphics queue supports timestamps.
    pub timestamps: bool,
    /// The sample counts usable for colour and depth attachments together.
    pub sample_counts: vk::SampleCountFlags,
    /// The default sample count: 4 on GPUs (where it is cheap), 1 on CPU devices such as
    /// lavapipe, where every sample is rasterized and resolved in software (see the README's
    /// performance section for the measured cost and the FLIP difference).
    pub msaa_samples: vk::SampleCountFlags,
    /// Maximum sampler anisotropy.
    pub max_anisotropy: f32,
    /// `optimalBufferCopyRowPitchAlignment`.
    pub row_pitch_alignment: u64,
    /// `maxStorageBufferRange`: the most bytes one storage-buffer descriptor may cover.
    pub max_storage_buffer_range: u32,
    /// `maxImageDimension2D`: the largest width or height of a 2D image.
    pub max_image_dimension_2d: u32,
    /// `maxFramebufferWidth` and `maxFramebufferHeight`.
    pub max_framebuffer: [u32; 2],
    /// A queue family with graphics and compute, if any.
    pub graphics_family: Option<u32>,
}

impl PhysicalDeviceInfo {
    /// Whether the renderer can run on this device at all.
    pub fn usable(&self) -> bool {
        self.api_version >= vk::API_VERSION_1_3
            && self.has_core_13_features
            && self.graphics_family.is_some()
    }

    /// The order of automatic choice: lower is preferred.
    fn rank(&self) -> u32 {
        match self.device_type {
            vk::PhysicalDeviceType::DISCRETE_GPU => 0,
            vk::PhysicalDeviceType::INTEGRATED_GPU => 1,
            vk::PhysicalDeviceType::VIRTUAL_GPU => 2,
            vk::PhysicalDeviceType::CPU => 3,
            _ => 4,
        }
    }

    /// `major.minor.patch` of the device's API version.
    pub fn api_version_string(&self) -> String {
        format!(
            "{}.{}.{}",
            vk::api_version_major(self.api_version),
            vk::api_version_minor(self.api_version),
            vk::api_version_patch(self.api_version)
        )
    }
}

/// Lists every physical device with the facts the renderer cares about.
pub fn enumerate(instance: &Instance) -> Result<Vec<PhysicalDeviceInfo>> {
    let raw = instance.raw();
    // SAFETY: valid instance.
    let handles =
        unsafe { raw.enumerate_physical_devices() }.check("vkEnumeratePhysicalDevices")?;
    let mut out = Vec::new();
    for handle in handles {
        let mut driver = vk::PhysicalDeviceDriverProperties::default();
        let mut props2 = vk::PhysicalDeviceProperties2::default().push_next(&mut driver);
        // SAFETY: valid handle; the chain points to locals.
        unsafe { raw.get_physical_device_properties2(handle, &mut props2) };
        let props = props2.properties;
        let mut f13 = vk::PhysicalDeviceVulkan13Features::default();
        let mut features2 = vk::PhysicalDeviceFeatures2::default().push_next(&mut f13);
        // SAFETY: valid handle; the chain points to locals.
        unsafe { raw.get_physical_device_features2(handle, &mut features2) };
        let f = features2.features;
        let has_core_13_features =
            f13.dynamic_rendering == vk::TRUE && f13.synchronization2 == vk::TRUE;
        // SAFETY: valid handle.
        let families = unsafe { raw.get_physical_device_queue_family_properties(handle) };
        let wanted = vk::QueueFlags::GRAPHICS | vk::QueueFlags::COMPUTE;
        let graphics_family = families
            .iter()
            .position(|q| q.queue_flags.contains(wanted))
            .map(|i| i as u32);
        let timestamps = graphics_family
            .map(|i| families[i as usize].timestamp_valid_bits > 0)
            .unwrap_or(false);
        let counts = props.limits.framebuffer_color_sample_counts
            & props.limits.framebuffer_depth_sample_counts;
        let msaa_samples = if counts.contains(vk::SampleCountFlags::TYPE_4)
            && props.device_type != vk::PhysicalDeviceType::CPU
        {
            vk::SampleCountFlags::TYPE_4
        } else {
            vk::SampleCountFlags::TYPE_1
        };
        let name = text(props.device_name_as_c_str());
        let driver_name = format!(
            "{} {}",
            text(driver.driver_name_as_c_str()),
            text(driver.driver_info_as_c_str())
        );
        out.push(PhysicalDeviceInfo {
            handle,
            name,
            device_type: props.device_type,
            driver_id: driver.driver_id,
            driver: driver_name.trim().to_owned(),
            api_version: props.api_version,
            features: RendererFeatures {
                wide_lines: f.wide_lines == vk::TRUE,
                fill_mode_non_solid: f.fill_mode_non_solid == vk::TRUE,
                depth_bias_clamp: f.depth_bias_clamp == vk::TRUE,
                sampler_anisotropy: f.sampler_anisotropy == vk::TRUE,
            },
            has_core_13_features,
            line_width_range: props.limits.line_width_range,
            line_width_granularity: props.limits.line_width_granularity,
            strict_lines: props.limits.strict_lines == vk::TRUE,
            timestamp_period: props.limits.timestamp_period,
            timestamps: timestamps && props.limits.timestamp_compute_and_graphics == vk::TRUE,
            sample_counts: counts,
            msaa_samples,
            max_anisotropy: props.limits.max_sampler_anisotropy,
            row_pitch_alignment: props.limits.optimal_buffer_copy_row_pitch_alignment.max(1),
            max_storage_buffer_range: props.limits.max_storage_buffer_range,
            max_image_dimension_2d: props.limits.max_image_dimension2_d,
            max_framebuffer: [
                props.limits.max_framebuffer_width,
                props.limits.max_framebuffer_height,
            ],
            graphics_family,
        });
    }
    Ok(out)
}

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

/// A fixed-size string field of a Vulkan struct, as text.
fn text<E>(field: std::result::Result<&CStr, E>) -> String {
    field
        .map(|c| c.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Picks a device from `list` (as returned by [`enumerate`]); returns its index.
pub fn choose(list: &[PhysicalDeviceInfo], choice: &DeviceChoice) -> Result<usize> {
    let mut order: Vec<usize> = (0..list.len()).filter(|&i| list[i].usable()).collect();
    order.sort_by_key(|&i| list[i].rank());
    let names = || {
        list.iter()
            .map(|d| {
                let note = if d.usable() {
                    ""
                } else {
                    " (not usable: needs Vulkan 1.3)"
                };
                format!("'{}'{}", d.name, note)
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    if list.is_empty() {
        return Err(VkError::NoDevice(
            "no Vulkan device found; install a driver (Debian: apt install mesa-vulkan-drivers for lavapipe)".into(),
        ));
    }
    let found = match choice {
        DeviceChoice::Auto => order.first().copied(),
        DeviceChoice::NameContains(s) => {
            let s = s.to_lowercase();
            order
                .iter()
                .copied()
                .find(|&i| list[i].name.to_lowercase().contains(&s))
        }
        DeviceChoice::Driver(id) => order.iter().copied().find(|&i| list[i].driver_id == *id),
    };
    found.ok_or_else(|| {
        let what = match choice {
            DeviceChoice::Auto => "no usable Vulkan device".to_owned(),
            DeviceChoice::NameContains(s) => format!("no usable Vulkan device name contains '{s}'"),
            DeviceChoice::Driver(id) => format!("no usable Vulkan device has driver {id:?}"),
        };
        VkError::NoDevice(format!("{what}; devices: {}", names()))
    })
}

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
            .sampler_anisotropy(enabled.sampler_anisotropy);
        // maintenance4 is required by Vulkan 1.3; SPIR-V 1.6 compute shaders (LocalSizeId)
        // need it enabled.
        let mut f13 = vk::PhysicalDeviceVulkan13Features::default()
            .dynamic_rendering(true)
            .synchronization2(true)
            .maintenance4(true);
        let priorities = [1.0f32];
        let queues = [vk::DeviceQueueCreateInfo::default()
            .queue_family_index(queue_family)
            .queue_priorities(&priorities)];
        let extensions: Vec<_> = desc.extensions.iter().map(|e| e.as_ptr()).collect();
        let create = vk::DeviceCreateInfo::default()
            .queue_create_infos(&queues)
            .enabled_extension_names(&extensions)
            .enabled_features(&features)
            .push_next(&mut f13);
        // SAFETY: valid physical device; all pointers refer to locals that outlive the call.
        let device = unsafe { instance.raw().create_device(info.handle, &create, None) }
            .check("vkCreateDevice")?;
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
        Ok(Arc::new(Self {
            instance,
            info,
            device,
            queue: Mutex::new(queue),
            queue_family,
            enabled,
            pipeline_cache,
            allocator: ManuallyDrop::new(Mutex::new(allocator)),
        }))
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

    /// Waits until the device is idle.
    pub fn wait_idle(&self) -> Result<()> {
        let _queue = self.queue();
        // SAFETY: valid device; the queue lock keeps other threads from submitting meanwhile.
        unsafe { self.device.device_wait_idle() }.check("vkDeviceWaitIdle")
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
