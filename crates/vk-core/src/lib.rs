//! `vk-core`: the Vulkan layer of toonvk.
//!
//! Every Vulkan object the renderer uses is owned by a Rust value from this crate whose
//! `Drop` destroys it, and every `unsafe` block of the project lives here, each with a
//! `// SAFETY:` line. Objects hold an `Arc<Device>`, so the device (and the instance behind
//! it) outlive everything created from them; destruction order follows from ownership.
//!
//! One concept per file:
//! - [`instance`]: loader, instance, validation layer and its debug-utils messenger
//! - [`validation`]: where validation messages go (log, and a sink tests check)
//! - [`device`]: physical-device listing and choice, logical device, queue, features
//! - [`buffer`], [`image`]: memory-backed resources through gpu-allocator
//! - [`commands`]: command pool, fences, semaphores, one-shot submissions, the submit
//! - [`barrier`]: image layout transitions and the host read-back barrier
//! - [`descriptors`]: descriptor set layouts, pools and sets
//! - [`shader`]: shader modules from SPIR-V
//! - [`surface`], [`swapchain`]: presenting to a window
//! - [`compute`]: compute pipelines
//! - [`pipeline`]: graphics pipelines described as plain, printable data
//! - [`texture`]: sampled textures with mipmaps, and samplers
//! - [`depth`]: depth and depth/stencil formats, their aspects and layouts
//! - [`target`]: the offscreen colour + depth target with MSAA resolve, and read-back
//! - [`attachments`]: the window's multisampled colour and depth, resolved into its image
//! - [`frame_slot`]: a command buffer with its pool and fence, the one way to record and submit
//! - [`record`]: the safe wrapper for recording draw commands (`vkCmd*`)
//! - [`query`]: GPU timestamp queries
//! - [`reflect`]: block layouts read back from SPIR-V (member names and offsets)

// `[workspace.lints]` denies `unsafe_code`; this crate is where it lives: all the Vulkan calls,
// each block with its `// SAFETY:` line.
#![allow(unsafe_code)]

pub mod attachments;
pub mod barrier;
pub mod buffer;
pub mod commands;
pub mod compute;
pub mod depth;
pub mod descriptors;
pub mod device;
pub mod error;
pub mod frame_slot;
pub mod image;
pub mod instance;
pub mod pipeline;
pub mod query;
pub mod record;
pub mod reflect;
pub mod shader;
pub mod surface;
pub mod swapchain;
pub mod target;
pub mod texture;
pub mod validation;

pub use ash;
pub use ash::vk;
pub use error::{Result, VkError};
pub use gpu_allocator::MemoryLocation;
