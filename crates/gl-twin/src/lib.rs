//! The GL twin: the report's frame drawn with the report's own OpenGL 3.3 calls, headless
//! (EGL, Mesa's llvmpipe), from the same shaders, uniforms and geometry as the Vulkan frame,
//! so that `toonvk twin` can put the two pictures side by side and measure each difference.
//!
//! Nothing here knows toonvk's types: the caller hands over plain data ([`Scene`]) made
//! from the Vulkan frame's own values (the uniform block's bytes, the push constants'
//! bytes, the pipeline's specialization constants, the mesh's 9-float vertices).
//!
//! - [`context`]: EGL display and GL 3.3 core context, no window
//! - [`translate`]: `glsl/`'s Vulkan GLSL rewritten as GLSL 330 core
//! - [`scene`]: what a frame draws, as data
//! - `setup`: the frame's objects (programs, framebuffer object, VAO/VBO, uniform
//!   buffers, textures), deleted on drop
//! - [`draw`]: the frame: framebuffer object, VAO/VBO, programs, uniforms, the passes,
//!   `glReadPixels`

// `[workspace.lints]` denies `unsafe_code`; this crate is where it lives: the GL calls (glow's API is unsafe),
// each block with its `// SAFETY:` line.
#![allow(unsafe_code)]

pub mod context;
pub mod draw;
pub mod scene;
mod setup;
pub mod translate;

pub use context::Context;
pub use draw::draw;
pub use scene::{DepthBits, Draw, GlImage, Options, OutlineLines, Picture, Programs, Scene};

/// What can go wrong on the GL side.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// No EGL or no GL context (the message says which call and how to get it).
    #[error("GL twin: {0}")]
    Context(String),
    /// A shader that did not translate, compile or link (with the driver's log).
    #[error("GL twin: {0}")]
    Shader(String),
    /// A GL call failed or an object could not be made.
    #[error("GL twin: {0}")]
    Gl(String),
}
