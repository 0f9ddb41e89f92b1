//! toonvk: a Vulkan-native non-photorealistic renderer.
//!
//! The renderer proper: what is drawn, in which passes, with which state.
//! - [`error`]: the renderer's errors
//! - [`gpu`]: creating the instance and device the renderer runs on
//! - [`camera`], [`light`], [`style`]: what a picture is made of
//! - [`frame`]: the per-frame uniform block shared by all passes
//! - [`gpu_mesh`]: a mesh's vertex and index buffers on the GPU
//! - [`palette`]: texture palettes (median cut, k-means)
//! - [`passes`]: one folder per pass, each naming the GL 3 calls it replaces
//! - [`explain`]: `toonvk explain`: each pass's GL calls, Vulkan state and live values
//! - [`renderer`]: the one `record` that serves the headless path and the window
//! - [`headless`]: render to an offscreen image and read it back, write PNGs
//! - [`sheet`]: labelled comparison sheets
//! - [`shaders`]: the SPIR-V that `build.rs` compiled from `glsl/`

pub mod camera;
pub mod camera_file;
pub mod compare;
pub mod error;
pub mod explain;
pub mod frame;
pub mod gpu;
pub mod gpu_mesh;
pub mod headless;
pub mod images;
pub mod light;
pub mod overlay;
pub mod palette;
pub mod passes;
pub mod probes;
pub mod renderer;
pub mod safe_write;
pub mod shaders;
pub mod sheet;
pub mod style;
pub mod style_files;
pub mod svg;

pub use camera::{Camera, ViewPreset};
pub use camera_file::CameraFile;
pub use gpu::{Gpu, GpuOptions};
pub use headless::{render_image, RgbaImage};
pub use light::Light;
pub use renderer::{Renderer, Scene};
pub use style::{load_style, Style};

pub use error::{Error, Result};
