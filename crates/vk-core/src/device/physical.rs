//! The physical devices: listing them with what the renderer needs to know (features,
//! limits, driver), and choosing one by type, name or driver id. Reading `--device` or
//! `TOONVK_DEVICE` is the application's business; this takes a [`DeviceChoice`].

use std::ffi::CStr;

use ash::vk;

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
    /// Storage-buffer writes from fragment shaders (`toonvk bench`'s count of the faces
    /// whose outline lines pass the model's depth test).
    pub fragment_stores: bool,
    /// VK_EXT_line_rasterization's `bresenhamLines`: wide lines as GL draws its
    /// non-antialiased ones (runs of pixels along the minor axis).
    pub bresenham_lines: bool,
    /// VK_EXT_provoking_vertex's `provokingVertexLast`: `flat` inputs from a primitive's last
    /// vertex, as GL's default (`GL_LAST_VERTEX_CONVENTION`).
    pub provoking_vertex_last: bool,
}

/// The optional extension features the renderer uses: (bresenhamLines, provokingVertexLast).
fn extension_features(raw: &ash::Instance, handle: vk::PhysicalDevice) -> (bool, bool) {
    // SAFETY: valid handle; a query only.
    let Ok(offered) = (unsafe { raw.enumerate_device_extension_properties(handle) }) else {
        return (false, false);
    };
    let has = |n: &CStr| {
        offered
            .iter()
            .any(|e| e.extension_name_as_c_str().ok() == Some(n))
    };
    let mut lines = vk::PhysicalDeviceLineRasterizationFeaturesEXT::default();
    let mut provoking = vk::PhysicalDeviceProvokingVertexFeaturesEXT::default();
    let mut features2 = vk::PhysicalDeviceFeatures2::default();
    let has_lines = has(ash::ext::line_rasterization::NAME);
    let has_provoking = has(ash::ext::provoking_vertex::NAME);
    if has_lines {
        features2 = features2.push_next(&mut lines);
    }
    if has_provoking {
        features2 = features2.push_next(&mut provoking);
    }
    // SAFETY: valid handle; the chain holds only structures of extensions the device offers
    // and points to locals.
    unsafe { raw.get_physical_device_features2(handle, &mut features2) };
    (
        has_lines && lines.bresenham_lines == vk::TRUE,
        has_provoking && provoking.provoking_vertex_last == vk::TRUE,
    )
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
    /// How the device gives what the renderer needs of Vulkan 1.3 (none: not usable).
    pub level: Option<ApiLevel>,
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
        self.level.is_some() && self.graphics_family.is_some()
    }

    /// Why the device is not usable (empty when it is).
    pub fn unusable_reason(&self) -> &'static str {
        match (self.level, self.graphics_family) {
            (None, _) => "needs Vulkan 1.3, or 1.2 with VK_KHR_dynamic_rendering, VK_KHR_synchronization2, VK_EXT_extended_dynamic_state and VK_KHR_maintenance4",
            (_, None) => "no queue with graphics and compute",
            _ => "",
        }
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

/// How a device provides dynamic rendering, synchronization2 and the dynamic cull mode,
/// the Vulkan 1.3 commands the renderer records.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ApiLevel {
    /// Vulkan 1.3: core commands and features.
    Core13,
    /// Vulkan 1.2 with the extensions 1.3 took them from (VK_KHR_dynamic_rendering,
    /// VK_KHR_synchronization2, VK_EXT_extended_dynamic_state, VK_KHR_maintenance4): the
    /// same commands under their KHR/EXT names. RenderDoc 1.24 reports lavapipe so.
    Extensions12,
}

/// The device extensions [`ApiLevel::Extensions12`] enables. maintenance4 lets a vertex
/// stage write outputs the fragment stage does not read (the model pass's interface
/// variants share vertex code), as Vulkan 1.3 does.
pub const EXTENSIONS_12: [&CStr; 4] = [
    ash::khr::dynamic_rendering::NAME,
    ash::khr::synchronization2::NAME,
    ash::ext::extended_dynamic_state::NAME,
    ash::khr::maintenance4::NAME,
];

/// The level `handle` supports, if any.
fn api_level(raw: &ash::Instance, handle: vk::PhysicalDevice, api: u32) -> Option<ApiLevel> {
    if api >= vk::API_VERSION_1_3 {
        let mut f13 = vk::PhysicalDeviceVulkan13Features::default();
        let mut features2 = vk::PhysicalDeviceFeatures2::default().push_next(&mut f13);
        // SAFETY: valid handle; the chain points to locals.
        unsafe { raw.get_physical_device_features2(handle, &mut features2) };
        if f13.dynamic_rendering == vk::TRUE
            && f13.synchronization2 == vk::TRUE
            && f13.maintenance4 == vk::TRUE
        {
            return Some(ApiLevel::Core13);
        }
    }
    if api < vk::API_VERSION_1_2 {
        return None;
    }
    // SAFETY: valid handle; a query only.
    let offered = unsafe { raw.enumerate_device_extension_properties(handle) }.ok()?;
    let has = |n: &CStr| {
        offered
            .iter()
            .any(|e| e.extension_name_as_c_str().ok() == Some(n))
    };
    if !EXTENSIONS_12.iter().all(|n| has(n)) {
        return None;
    }
    let mut dr = vk::PhysicalDeviceDynamicRenderingFeaturesKHR::default();
    let mut s2 = vk::PhysicalDeviceSynchronization2FeaturesKHR::default();
    let mut eds = vk::PhysicalDeviceExtendedDynamicStateFeaturesEXT::default();
    let mut m4 = vk::PhysicalDeviceMaintenance4FeaturesKHR::default();
    let mut features2 = vk::PhysicalDeviceFeatures2::default()
        .push_next(&mut dr)
        .push_next(&mut s2)
        .push_next(&mut eds)
        .push_next(&mut m4);
    // SAFETY: valid handle; the chain points to locals of extensions the device offers.
    unsafe { raw.get_physical_device_features2(handle, &mut features2) };
    (dr.dynamic_rendering == vk::TRUE
        && s2.synchronization2 == vk::TRUE
        && eds.extended_dynamic_state == vk::TRUE
        && m4.maintenance4 == vk::TRUE)
        .then_some(ApiLevel::Extensions12)
}

/// Lists every physical device with the facts the renderer cares about.
pub fn enumerate(instance: &Instance) -> Result<Vec<PhysicalDeviceInfo>> {
    let raw = instance.raw();
    // SAFETY: `instance` is alive for the call (borrowed); the result is owned data.
    let handles =
        unsafe { raw.enumerate_physical_devices() }.check("vkEnumeratePhysicalDevices")?;
    let mut out = Vec::new();
    for handle in handles {
        let mut driver = vk::PhysicalDeviceDriverProperties::default();
        let mut props2 = vk::PhysicalDeviceProperties2::default().push_next(&mut driver);
        // SAFETY: valid handle; the chain points to locals.
        unsafe { raw.get_physical_device_properties2(handle, &mut props2) };
        let props = props2.properties;
        // SAFETY: valid handle; a query only.
        let f = unsafe { raw.get_physical_device_features(handle) };
        // The instance asks for at most its own version: a 1.3 device on a 1.2 loader is 1.2.
        let api = props.api_version.min(instance.api_version());
        let level = api_level(raw, handle, api);
        let ext_features = extension_features(raw, handle);
        // SAFETY: `handle` came from this instance's enumeration just above; a query only.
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
                fragment_stores: f.fragment_stores_and_atomics == vk::TRUE,
                bresenham_lines: ext_features.0,
                provoking_vertex_last: ext_features.1,
            },
            level,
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

/// A driver string field as text (empty when the driver gave none).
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
                    String::new()
                } else {
                    format!(" (not usable: {})", d.unusable_reason())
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
