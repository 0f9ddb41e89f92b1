//! The command line: every subcommand and its options (one struct each, with its help
//! text): `render.rs` (render, sheet, style, devices), `view.rs`, `inspect.rs` (explain,
//! bench, twin, diff), `conformance.rs`; the scene options they share are `SceneArgs`
//! (`scene_args.rs`, with what they build).

use clap::{Parser, Subcommand};

mod conformance;
mod inspect;
mod render;
mod view;

pub use crate::scene_args::SceneArgs;
pub use conformance::{ConformanceArgs, ConformanceCommand};
pub use inspect::{BenchArgs, DiffArgs, Difference, ExplainArgs, ExplainFormat, TwinArgs};
pub use render::{DeviceArgs, RenderArgs, SheetArgs, StyleArgs};
pub use view::{PresentPath, ViewArgs};

/// Vulkan non-photorealistic renderer: cel bands, rims, outlines, contours and suggestive
/// contours for OBJ, PLY, STL and glTF models, headless or in a window, on any Vulkan device (lavapipe too).
///
/// Exit status: 0 success, 1 error, 2 usage error, 3 validation messages (with --validate).
/// --validate (or TOONVK_VALIDATE=1) runs the Khronos validation layer; TOONVK_DEVICE=NAME
/// picks a device like --device; -v / -vv (or RUST_LOG=info) shows what the renderer does.
#[derive(Parser, Debug)]
#[command(name = "toonvk", version = VERSION, about)]
pub struct Cli {
    /// What to do (default: `render` with default options).
    #[command(subcommand)]
    pub command: Option<Command>,

    /// Run with the Khronos validation layer; exit 3 if it reports anything (also
    /// TOONVK_VALIDATE=1).
    #[arg(long, global = true)]
    pub validate: bool,

    /// Print errors only (no warnings).
    #[arg(short, long, global = true, conflicts_with = "verbose")]
    pub quiet: bool,

    /// More messages: -v what the renderer does, -vv debugging detail (RUST_LOG, when set,
    /// decides instead).
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    pub verbose: u8,
}

/// `toonvk --version`: the package version and the git revision it was built from.
pub const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (",
    env!("TOONVK_GIT_REVISION"),
    ")"
);

impl Cli {
    /// The log filter the flags ask for.
    pub fn log_level(&self) -> &'static str {
        match (self.quiet, self.verbose) {
            (true, _) => "error",
            (false, 0) => "warn",
            (false, 1) => "info",
            (false, _) => "debug",
        }
    }
}

/// Subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Render models to PNG, JPEG or GIF files (or standard output), headless.
    Render(RenderArgs),
    /// List the Vulkan devices, the features this renderer uses, and which one is picked.
    Devices(DeviceArgs),
    /// Print the pipeline state of every pass (the Vulkan state that replaces each GL call).
    Passes(DeviceArgs),
    /// Explain each pass of a style's frame: the GL 3 calls it replaces, the Vulkan state or
    /// command that does the job with its value on this device, and the differences that bite.
    Explain(ExplainArgs),
    /// Write a labelled comparison sheet (bands, stages, lights, styles, textures).
    Sheet(SheetArgs),
    /// Print a style as TOML: every key with its value (the defaults, for `report`).
    Style(StyleArgs),
    /// Examine a model in a window: orbit camera, every effect on a key (H lists them).
    View(ViewArgs),
    /// Measure what a frame costs: GPU time per pass (timestamps), CPU time, frame rate and
    /// memory of the model pass alone, each outline and each line method, medians, 95th
    /// percentiles and ratios from one run; `--floor` and `--scale` for context.
    Bench(BenchArgs),
    /// Run a conformance suite: each scene drawn, compared with this driver's references
    /// (FLIP), judged against the expected results (<driver>-fails/-flakes/-skips.txt);
    /// JUnit XML, JSON and HTML reports in --out. Exit 0 all as expected, 1 unexpected
    /// results, 2 usage or setup errors. Runs under deqp-runner's gtest-runner too.
    Conformance(ConformanceArgs),
    /// Draw one scene through Vulkan and through the GL twin (the report's OpenGL 3.3 calls
    /// on EGL, from the same shaders and uniforms): DIR/gl.png, vulkan.png, the FLIP heat
    /// map, and per pass the FLIP mean, p99 and share of differing pixels; both drivers
    /// named. `--differences`: each known difference between the APIs, both ways.
    Twin(TwinArgs),
    /// Compare two images with FLIP: mean, median, 95th and 99th percentiles, maximum; the
    /// heat map with -o; exit 1 when the mean is above --threshold.
    Diff(DiffArgs),
    /// Print a shell completion script: `toonvk completions bash > /etc/bash_completion.d/toonvk`.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff): `toonvk man | man -l -`.
    Man,
}

impl Command {
    /// The scene options of the commands that load a scene.
    pub fn scene_args(&self) -> Option<&SceneArgs> {
        match self {
            Command::Render(a) => Some(&a.scene),
            Command::Sheet(a) => Some(&a.scene),
            Command::View(a) => Some(&a.scene),
            Command::Twin(a) => Some(&a.scene),
            _ => None,
        }
    }
}

/// Whether `TOONVK_VALIDATE` asks for the validation layer.
pub fn validation_requested() -> bool {
    std::env::var("TOONVK_VALIDATE")
        .map(|v| !v.is_empty() && v != "0")
        .unwrap_or(false)
}

/// `--device NAME` if given, else `TOONVK_DEVICE`, else automatic. `driver:NAME` picks by
/// driver id instead of device name (`DeviceChoice::parse`).
pub fn device_choice(name: Option<&str>) -> vk_core::device::DeviceChoice {
    use vk_core::device::DeviceChoice;
    match name.map(str::to_owned).or_else(|| {
        std::env::var("TOONVK_DEVICE")
            .ok()
            .filter(|s| !s.is_empty())
    }) {
        Some(n) => DeviceChoice::parse(&n),
        None => DeviceChoice::Auto,
    }
}
