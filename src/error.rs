//! The renderer's errors: from the Vulkan layer, the mesh loader, image files, outputs and
//! parameters out of range.

/// Errors of the renderer.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// From the Vulkan layer.
    #[error(transparent)]
    Vulkan(#[from] vk_core::VkError),
    /// From loading a mesh.
    #[error(transparent)]
    Mesh(#[from] mesh::MeshError),
    /// Writing or reading an image file.
    #[error("{path}: {message}")]
    Image {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// An output file cannot be written there (checked before rendering).
    #[error("output {path}: {message}")]
    Output {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A parameter is out of range.
    #[error("{0}")]
    Invalid(String),
}

/// Result with an [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
