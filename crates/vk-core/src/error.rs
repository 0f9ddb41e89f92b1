//! Errors of the Vulkan layer, each saying which call failed and why.

use ash::vk;

/// An error from the Vulkan layer.
#[derive(Debug, thiserror::Error)]
pub enum VkError {
    /// The Vulkan loader library could not be opened.
    #[error("no Vulkan loader found ({0}); install libvulkan1 and a driver (e.g. Debian's mesa-vulkan-drivers for lavapipe)")]
    Loader(String),
    /// A Vulkan call returned an error code.
    #[error("{call} failed: {result:?}")]
    Call {
        /// The Vulkan function that failed.
        call: &'static str,
        /// What it returned.
        result: vk::Result,
    },
    /// No physical device fits the request.
    #[error("{0}")]
    NoDevice(String),
    /// The validation layer was asked for but is not installed.
    #[error("the validation layer VK_LAYER_KHRONOS_validation is not installed (Debian: apt install vulkan-validationlayers)")]
    NoValidationLayer,
    /// gpu-allocator could not provide memory.
    #[error("GPU memory allocation failed: {0}")]
    Alloc(#[from] gpu_allocator::AllocationError),
    /// The device lacks something the renderer cannot do without.
    #[error("unsupported: {0}")]
    Unsupported(String),
}

/// Result with a [`VkError`].
pub type Result<T> = std::result::Result<T, VkError>;

/// Turns a raw `VkResult` into a [`VkError`] naming the call.
pub(crate) trait Check<T> {
    fn check(self, call: &'static str) -> Result<T>;
}

impl<T> Check<T> for std::result::Result<T, vk::Result> {
    fn check(self, call: &'static str) -> Result<T> {
        self.map_err(|result| VkError::Call { call, result })
    }
}
