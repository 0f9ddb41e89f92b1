//! The options of `view`, and how its frames reach the window.

use clap::Args;

use super::SceneArgs;
use crate::parse;

/// Options of `view`.
#[derive(Args, Debug, Clone)]
pub struct ViewArgs {
    /// Model file (OBJ, PLY, STL, glTF, GLB) or builtin:NAME[:TRIANGLES]; drop another on
    /// the window to load it.
    #[arg(default_value = mesh::DEFAULT_MODEL)]
    pub model: String,

    /// Window size in pixels.
    #[arg(long, default_value = "1280x720", value_name = "WxH", value_parser = parse::parse_size)]
    pub size: (u32, u32),

    /// Swapchain present mode (FIFO is always available; others fall back to it).
    #[arg(long, value_enum, default_value = "fifo")]
    pub present_mode: PresentMode,

    /// How frames reach the window: `software` copies each frame out and puts it in the
    /// window through shared memory (softbuffer: MIT-SHM on X11, wl_shm on Wayland; no
    /// vsync, --present-mode does not apply), `swapchain` presents with Vulkan WSI, `auto`
    /// takes software on CPU devices (lavapipe's X11 swapchain sends each frame down the
    /// X socket) and the swapchain on GPUs.
    #[arg(long, value_enum, default_value = "auto")]
    pub present_path: PresentPath,

    /// Render N frames, then exit (for tests and benchmarks).
    #[arg(long, value_name = "N")]
    pub frames: Option<u64>,

    /// With --frames: write the window's Vulkan calls as this run makes them (swapchain,
    /// frames in flight, acquire, submit, present, a recreation after one resize), beside
    /// LWJGL's GLFW calls, as Markdown to FILE (docs/window.md). Presents through the
    /// swapchain.
    #[arg(long, value_name = "FILE.md", requires = "frames")]
    pub explain_window: Option<std::path::PathBuf>,

    /// With --frames: save the last frame (the exact swapchain image) as a PNG.
    #[arg(long, value_name = "FILE", requires = "frames")]
    pub screenshot: Option<std::path::PathBuf>,

    /// Turn the camera this many degrees about the model each frame, as glmark2 turns its
    /// model (so view-dependent work such as line extraction runs every frame when measured).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub spin: f32,

    /// Where the K key saves the camera (a file `render --camera-file` reads).
    #[arg(long, value_name = "FILE", default_value = "toonvk-camera.toml")]
    pub save_camera: std::path::PathBuf,

    /// After the first frame, load FILE as if it had been dropped on the window (for
    /// scripted tests of the drop path).
    #[arg(long, value_name = "FILE")]
    pub drop: Option<std::path::PathBuf>,

    /// Start with the control panel shown (F1 shows and hides it).
    #[arg(long)]
    pub panel: bool,

    /// Model, style, camera and light; a style file given with --style is reloaded when it
    /// changes on disk.
    #[command(flatten)]
    pub scene: SceneArgs,
}

/// `--present-mode` values.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum PresentMode {
    /// Vsync, never tears (always available).
    Fifo,
    /// Vsync, latest frame wins.
    Mailbox,
    /// No vsync, may tear.
    Immediate,
}

/// How the viewer's frames reach the window (`--present-path`).
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum PresentPath {
    /// Software on CPU devices, the swapchain on GPUs.
    Auto,
    /// Vulkan WSI.
    Swapchain,
    /// Copied out and put in the window with shared memory (softbuffer).
    Software,
}

impl From<PresentMode> for vk_core::vk::PresentModeKHR {
    fn from(p: PresentMode) -> Self {
        match p {
            PresentMode::Fifo => vk_core::vk::PresentModeKHR::FIFO,
            PresentMode::Mailbox => vk_core::vk::PresentModeKHR::MAILBOX,
            PresentMode::Immediate => vk_core::vk::PresentModeKHR::IMMEDIATE,
        }
    }
}
