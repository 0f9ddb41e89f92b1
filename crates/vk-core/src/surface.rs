//! A window surface: where presented images go.
//!
//! GL equivalent: the window system binding (GLX/EGL) that a GL context draws into; Vulkan
//! makes it an object of its own, created from the window's raw handles (ash-window).

use std::ffi::CStr;
use std::sync::Arc;

use ash::vk;
use raw_window_handle::{RawDisplayHandle, RawWindowHandle};

use crate::error::{Check, Result};
use crate::instance::Instance;

/// The instance extensions a surface for `display` needs.
pub fn required_extensions(display: RawDisplayHandle) -> Result<Vec<&'static CStr>> {
    let names = ash_window::enumerate_required_extensions(display)
        .check("ash_window::enumerate_required_extensions")?;
    Ok(names
        .iter()
        // SAFETY: ash-window returns pointers to its own 'static NUL-terminated names.
        .map(|&p| unsafe { CStr::from_ptr(p) })
        .collect())
}

/// A `VkSurfaceKHR` with its loader.
pub struct Surface {
    instance: Arc<Instance>,
    loader: ash::khr::surface::Instance,
    surface: vk::SurfaceKHR,
}

impl Surface {
    /// Creates a surface for a window.
    ///
    /// The window must outlive the surface; the viewer owns both and drops the surface
    /// (through the swapchain and device that reference it) first.
    pub fn new(
        instance: &Arc<Instance>,
        display: RawDisplayHandle,
        window: RawWindowHandle,
    ) -> Result<Arc<Self>> {
        // SAFETY: the handles come from a live winit window that outlives this surface, and
        // the instance was created with `required_extensions(display)`.
        let surface = unsafe {
            ash_window::create_surface(instance.entry(), instance.raw(), display, window, None)
        }
        .check("vkCreate*SurfaceKHR")?;
        let loader = ash::khr::surface::Instance::new(instance.entry(), instance.raw());
        Ok(Arc::new(Self {
            instance: instance.clone(),
            loader,
            surface,
        }))
    }

    /// The raw handle.
    pub fn raw(&self) -> vk::SurfaceKHR {
        self.surface
    }

    /// Whether `family` of `device` can present to this surface.
    pub fn supports(&self, device: vk::PhysicalDevice, family: u32) -> bool {
        // SAFETY: valid handles of this instance.
        unsafe {
            self.loader
                .get_physical_device_surface_support(device, family, self.surface)
        }
        .unwrap_or(false)
    }

    /// Capabilities, formats and present modes for `device`.
    pub fn query(
        &self,
        device: vk::PhysicalDevice,
    ) -> Result<(
        vk::SurfaceCapabilitiesKHR,
        Vec<vk::SurfaceFormatKHR>,
        Vec<vk::PresentModeKHR>,
    )> {
        // SAFETY: valid handles of this instance.
        unsafe {
            Ok((
                self.loader
                    .get_physical_device_surface_capabilities(device, self.surface)
                    .check("vkGetPhysicalDeviceSurfaceCapabilitiesKHR")?,
                self.loader
                    .get_physical_device_surface_formats(device, self.surface)
                    .check("vkGetPhysicalDeviceSurfaceFormatsKHR")?,
                self.loader
                    .get_physical_device_surface_present_modes(device, self.surface)
                    .check("vkGetPhysicalDeviceSurfacePresentModesKHR")?,
            ))
        }
    }

    /// The instance.
    pub fn instance(&self) -> &Arc<Instance> {
        &self.instance
    }
}

impl Drop for Surface {
    fn drop(&mut self) {
        // SAFETY: swapchains hold an Arc to the surface, so none is alive now.
        unsafe { self.loader.destroy_surface(self.surface, None) };
    }
}
