//! The Vulkan loader, the instance, and the validation layer's messenger.
//!
//! GL equivalent: creating a GL context does all of this implicitly; `KHR_debug`'s
//! `glDebugMessageCallback` is the counterpart of the debug-utils messenger.

use std::ffi::{c_char, CStr};
use std::sync::Arc;

use ash::vk;

use crate::error::{Check, Result, VkError};
use crate::validation::{debug_callback, ValidationSink};

/// Name of the Khronos validation layer.
pub const VALIDATION_LAYER: &CStr = c"VK_LAYER_KHRONOS_validation";

/// What to create the instance with.
#[derive(Clone, Debug, Default)]
pub struct InstanceDesc {
    /// Enable `VK_LAYER_KHRONOS_validation` and route its messages to the sink.
    pub validation: bool,
    /// Extra instance extensions (surface extensions for a window).
    pub extensions: Vec<&'static CStr>,
}

/// The loaded Vulkan library, an instance, and (with validation) its messenger.
pub struct Instance {
    entry: ash::Entry,
    instance: ash::Instance,
    debug: Option<(ash::ext::debug_utils::Instance, vk::DebugUtilsMessengerEXT)>,
    debug_utils: bool,
    api_version: u32,
    sink: Arc<ValidationSink>,
}

impl Instance {
    /// Loads the Vulkan library and creates a Vulkan 1.3 instance (1.2 where the loader
    /// offers no more: devices then need the extensions 1.3 took its commands from).
    pub fn new(desc: &InstanceDesc) -> Result<Arc<Self>> {
        // SAFETY: loading the system loader library runs its initialisers; the Entry keeps
        // the library loaded for as long as this Instance lives.
        let entry = unsafe { ash::Entry::load() }.map_err(|e| VkError::Loader(e.to_string()))?;

        // SAFETY: plain query on a loaded entry.
        let version = unsafe { entry.try_enumerate_instance_version() }
            .check("vkEnumerateInstanceVersion")?
            .unwrap_or(vk::API_VERSION_1_0);
        if version < vk::API_VERSION_1_2 {
            return Err(VkError::Unsupported(format!(
                "the Vulkan loader offers version {}.{}, toonvk needs 1.3 (or 1.2 with VK_KHR_dynamic_rendering and VK_KHR_synchronization2)",
                vk::api_version_major(version),
                vk::api_version_minor(version)
            )));
        }
        // TOONVK_VULKAN_API=1.2 asks for 1.2 where 1.3 is offered: the path RenderDoc 1.24
        // takes (it reports lavapipe as 1.2), so that tests run it without RenderDoc.
        let forced_12 = std::env::var("TOONVK_VULKAN_API").is_ok_and(|v| v.trim() == "1.2");
        let api_version = if version >= vk::API_VERSION_1_3 && !forced_12 {
            vk::API_VERSION_1_3
        } else {
            vk::API_VERSION_1_2
        };

        let mut layers: Vec<*const c_char> = Vec::new();
        let mut extensions: Vec<*const c_char> =
            desc.extensions.iter().map(|e| e.as_ptr()).collect();
        // VK_EXT_debug_utils whenever the loader (or a layer: RenderDoc, gfxreconstruct)
        // offers it: objects get names and passes labels that validation messages and
        // frame debuggers show (GL: KHR_debug's glObjectLabel and glPushDebugGroup). Without
        // it nothing is named and nothing else changes.
        // SAFETY: plain query on a loaded entry.
        let offered = unsafe { entry.enumerate_instance_extension_properties(None) }
            .check("vkEnumerateInstanceExtensionProperties")?;
        let debug_utils = desc.validation
            || offered
                .iter()
                .any(|e| e.extension_name_as_c_str().ok() == Some(ash::ext::debug_utils::NAME));
        if debug_utils && !desc.validation {
            extensions.push(ash::ext::debug_utils::NAME.as_ptr());
        }
        if desc.validation {
            // SAFETY: plain query on a loaded entry.
            let available = unsafe { entry.enumerate_instance_layer_properties() }
                .check("vkEnumerateInstanceLayerProperties")?;
            let found = available
                .iter()
                .any(|l| l.layer_name_as_c_str().ok() == Some(VALIDATION_LAYER));
            if !found {
                return Err(VkError::NoValidationLayer);
            }
            layers.push(VALIDATION_LAYER.as_ptr());
            extensions.push(ash::ext::debug_utils::NAME.as_ptr());
            // The layer's own extension: it turns on synchronization validation below.
            extensions.push(ash::ext::validation_features::NAME.as_ptr());
            log::info!(
                "validation layer {} on, synchronization validation included",
                VALIDATION_LAYER.to_string_lossy()
            );
        }

        let sink = Arc::new(ValidationSink::default());
        let mut messenger_info = vk::DebugUtilsMessengerCreateInfoEXT::default()
            .message_severity(
                vk::DebugUtilsMessageSeverityFlagsEXT::WARNING
                    | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR,
            )
            .message_type(
                vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
                    | vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                    | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE,
            )
            .pfn_user_callback(Some(debug_callback))
            .user_data(Arc::as_ptr(&sink) as *mut _);

        let app = vk::ApplicationInfo::default()
            .application_name(c"toonvk")
            .application_version(1)
            .engine_name(c"toonvk")
            .api_version(api_version);
        let mut info = vk::InstanceCreateInfo::default()
            .application_info(&app)
            .enabled_layer_names(&layers)
            .enabled_extension_names(&extensions);
        // Synchronization validation: hazards between commands that a missing or too weak
        // barrier leaves (read-after-write, write-after-read, layout transitions), which
        // the core checks do not see. GL has no counterpart: its driver orders everything.
        let enables = [vk::ValidationFeatureEnableEXT::SYNCHRONIZATION_VALIDATION];
        let mut features =
            vk::ValidationFeaturesEXT::default().enabled_validation_features(&enables);
        if desc.validation {
            // Chained so that messages from vkCreateInstance/vkDestroyInstance are caught too.
            info = info.push_next(&mut messenger_info).push_next(&mut features);
        }
        // SAFETY: every pointer in `info` refers to locals that outlive this call.
        let instance = unsafe { entry.create_instance(&info, None) }.map_err(|result| match result {
            vk::Result::ERROR_INCOMPATIBLE_DRIVER => VkError::NoDevice(
                "no Vulkan device found: the loader found no driver (vkCreateInstance: ERROR_INCOMPATIBLE_DRIVER); install one, e.g. Debian's mesa-vulkan-drivers for lavapipe".into(),
            ),
            result => VkError::Call {
                call: "vkCreateInstance",
                result,
            },
        })?;

        let debug = if desc.validation {
            let loader = ash::ext::debug_utils::Instance::new(&entry, &instance);
            // SAFETY: valid instance; the sink pointer stays valid because `Self` owns the Arc
            // and destroys the messenger before dropping it.
            let messenger = unsafe { loader.create_debug_utils_messenger(&messenger_info, None) }
                .check("vkCreateDebugUtilsMessengerEXT")?;
            Some((loader, messenger))
        } else {
            None
        };
        Ok(Arc::new(Self {
            entry,
            instance,
            debug,
            debug_utils,
            api_version,
            sink,
        }))
    }

    /// The raw ash instance (for loaders of instance-level extensions).
    pub fn raw(&self) -> &ash::Instance {
        &self.instance
    }

    /// The loaded entry points.
    pub fn entry(&self) -> &ash::Entry {
        &self.entry
    }

    /// Whether the validation layer is on.
    pub fn validation_enabled(&self) -> bool {
        self.debug.is_some()
    }

    /// The Vulkan version the instance was created for (1.3, or 1.2 on an older loader).
    pub fn api_version(&self) -> u32 {
        self.api_version
    }

    /// Whether VK_EXT_debug_utils is enabled (object names and command labels).
    pub fn debug_utils_enabled(&self) -> bool {
        self.debug_utils
    }

    /// The messages the validation layer has reported so far.
    pub fn sink(&self) -> &Arc<ValidationSink> {
        &self.sink
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: every child object holds an Arc to this instance (through Device), so none
        // is alive now; the messenger goes first, then the instance.
        unsafe {
            if let Some((loader, messenger)) = self.debug.take() {
                loader.destroy_debug_utils_messenger(messenger, None);
            }
            self.instance.destroy_instance(None);
        }
    }
}
