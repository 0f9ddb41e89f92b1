//! The command line.
//!
//! Length: every subcommand's options, one struct each with its help text, side by side.

use clap::{Args, Parser, Subcommand};

use crate::parse;
pub use crate::scene_args::SceneArgs;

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
    Conformance(crate::conformance::args::ConformanceArgs),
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

/// Options of `bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// OBJ file or builtin:NAME[:TRIANGLES].
    #[arg(default_value = mesh::DEFAULT_MODEL)]
    pub model: String,

    /// Image size in pixels.
    #[arg(long, default_value = "1280x720", value_name = "WxH", value_parser = parse::parse_size)]
    pub size: (u32, u32),

    /// Frames measured per configuration (after 2 warm-up frames); at least 1.
    #[arg(long, default_value_t = 15, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub frames: u64,

    /// The style the configurations start from (a built-in name or a TOML file).
    #[arg(long, default_value = "report", value_name = "NAME|FILE")]
    pub style: String,

    /// MSAA samples [default: the style's, else the device's: 4 on GPUs, 1 on CPU devices].
    #[arg(long, allow_negative_numbers = true, value_name = "N", value_parser = parse::parse_samples)]
    pub msaa: Option<u32>,

    /// Also time the floor: one depth-only draw of the same mesh, and print every
    /// configuration as a multiple of it.
    #[arg(long)]
    pub floor: bool,

    /// Also run the style's frame and the floor on generated models of 1k, 10k, 100k and
    /// 1M triangles.
    #[arg(long)]
    pub scale: bool,

    /// Extract lines in face order (count, scan, write), as pictures written to files are,
    /// instead of the window's one atomic pass.
    #[arg(long)]
    pub ordered_lines: bool,

    /// Write every result as JSON here too (the path is checked before measuring).
    #[arg(long, value_name = "FILE")]
    pub json: Option<std::path::PathBuf>,

    /// Use the first device whose name contains NAME, or `driver:lavapipe`.
    #[arg(long, value_name = "NAME")]
    pub device: Option<String>,
}

/// How `explain` prints.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExplainFormat {
    /// Plain text.
    Text,
    /// Markdown tables (docs/gl-to-vulkan.md is this for the report style).
    Markdown,
    /// JSON, for tools.
    Json,
    /// The passes, rendering scopes and barriers as a diagram (docs/frame.svg).
    Svg,
    /// One self-contained page: each pass with its state, commands, barriers and pictures of
    /// its attachments after it (write it with -o).
    Html,
}

/// Options of `explain`.
#[derive(Args, Debug)]
pub struct ExplainArgs {
    /// Only this pass: frame, extraction, model, outline, lines, readback.
    pub pass: Option<String>,

    /// The style whose frame is explained (a built-in name or a TOML file).
    #[arg(long, default_value = "report", value_name = "NAME|FILE")]
    pub style: String,

    /// Override one style key (repeatable), as for `render`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: ExplainFormat,

    /// Write to FILE instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<std::path::PathBuf>,

    /// The model drawn (its own state hardly matters: a closed or open mesh changes the
    /// model pass's cull modes).
    #[arg(long, default_value = mesh::DEFAULT_MODEL, value_name = "MODEL")]
    pub model: String,

    /// Use the first device whose name contains NAME, or `driver:lavapipe`.
    #[arg(long, value_name = "NAME")]
    pub device: Option<String>,
}

/// A difference between GL's defaults and Vulkan's that the twin can leave in or remove.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Difference {
    /// `flat` inputs from the last vertex (GL) or the first (Vulkan).
    ProvokingVertex,
    /// Clip-space depth from −w to w (GL) or 0 to w (Vulkan).
    ClipDepth,
    /// GL's 24-bit fixed-point depth against D32_SFLOAT (the polygon offset's unit).
    DepthFormat,
    /// Linear values in an 8-bit buffer (the report) against an sRGB attachment.
    Srgb,
    /// GL's wide lines (runs of pixels) against Vulkan's (rectangles where strictLines).
    WideLines,
}

impl Difference {
    /// The name on the command line and of its folder.
    pub fn name(self) -> &'static str {
        match self {
            Difference::ProvokingVertex => "provoking-vertex",
            Difference::ClipDepth => "clip-depth",
            Difference::DepthFormat => "depth-format",
            Difference::Srgb => "srgb",
            Difference::WideLines => "wide-lines",
        }
    }
}

/// Options of `twin`.
#[derive(Args, Debug)]
pub struct TwinArgs {
    /// Model file or builtin:NAME[:TRIANGLES].
    #[arg(default_value = mesh::DEFAULT_MODEL, value_name = "MODEL")]
    pub model: String,

    /// Folder for gl.png, vulkan.png, flip.png (and the demonstrations).
    #[arg(long, value_name = "DIR")]
    pub out: std::path::PathBuf,

    /// Image size in pixels (one sample per pixel on both sides).
    #[arg(long, default_value = "640x480", value_name = "WxH", value_parser = parse::parse_size)]
    pub size: (u32, u32),

    /// Leave these differences at GL's default instead of matching Vulkan (comma-separated).
    #[arg(long, value_delimiter = ',', value_name = "DIFFERENCE,...")]
    pub native: Vec<Difference>,

    /// Draw each known difference both ways into DIR/<difference>/ and print the figures.
    #[arg(long)]
    pub differences: bool,

    /// Model, style, camera and light.
    #[command(flatten)]
    pub scene: SceneArgs,
}

/// Options of `diff`.
#[derive(Args, Debug)]
pub struct DiffArgs {
    /// The reference image (PNG, JPEG, GIF).
    pub reference: std::path::PathBuf,

    /// The image compared with it (the same size).
    pub test: std::path::PathBuf,

    /// Largest FLIP mean that passes, 0 to 1.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.02, value_name = "T", value_parser = |s: &str| parse::number_in(s, 0.0, 1.0))]
    pub threshold: f32,

    /// Write FLIP's heat map (PNG) here.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<std::path::PathBuf>,

    /// Most pixels in either picture [default: 100000000].
    #[arg(long, value_name = "N")]
    pub max_image_pixels: Option<u64>,
}

/// Options of `devices` and `passes`.
#[derive(Args, Debug, Default)]
pub struct DeviceArgs {
    /// Use the first device whose name contains NAME (case-insensitive); default: the
    /// TOONVK_DEVICE variable, else discrete GPU, integrated GPU, then CPU.
    #[arg(long, value_name = "NAME")]
    pub device: Option<String>,
}

/// Options of `render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Model files (OBJ, PLY, STL, glTF, GLB; the format is read from the content), or
    /// builtin:NAME[:TRIANGLES] with NAME one of blob, sphere, torus, bump, cube. Several
    /// render one after another, one output each: name them with {name} in --output.
    #[arg(default_value = mesh::DEFAULT_MODEL, num_args = 1.., value_name = "MODEL")]
    pub models: Vec<String>,

    /// All the models as one scene: one picture, one bounding box, each file's materials
    /// (a model shipped in parts; f3d's --multi-file-mode=all). {name} is the first's.
    #[arg(long = "scene")]
    pub one_scene: bool,

    /// Output file: .png (RGBA), .jpg, .gif (with --turntable, one animation) or .svg (the
    /// visible lines as vector paths, no shading); `-` writes PNG to standard output.
    /// {name} is replaced by the model's file name without its extension, {frame} by the
    /// turntable frame number (zero-padded).
    #[arg(short, long, default_value = "toon.png", value_name = "FILE")]
    pub output: std::path::PathBuf,

    /// Also write the visible lines as SVG: the outline's silhouette and every line type
    /// the style draws, hidden parts removed, one group per type ({name} and {frame} as in
    /// --output).
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<std::path::PathBuf>,

    /// Image size in pixels.
    #[arg(long, default_value = "1280x720", value_name = "WxH", value_parser = parse::parse_size)]
    pub size: (u32, u32),

    /// Transparent background: alpha 0 outside the model and its lines (PNG, GIF; JPEG has
    /// no alpha).
    #[arg(long)]
    pub transparent: bool,

    /// Render N frames, the camera turned 360/N degrees about the model's up axis each time,
    /// the first the plain view: N files with {frame} in --output, or one animated .gif.
    #[arg(long, allow_negative_numbers = true, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=3600))]
    pub turntable: Option<u32>,

    /// Frames per second of an animated GIF, 1 to 100.
    #[arg(long, allow_negative_numbers = true, default_value_t = 25, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100))]
    pub fps: u32,

    /// JPEG quality, 1 to 100.
    #[arg(long, allow_negative_numbers = true, default_value_t = 90, value_name = "Q", value_parser = clap::value_parser!(u8).range(1..=100))]
    pub quality: u8,

    /// Compare the picture with this image (FLIP; f3d's --reference): print the figures,
    /// write the heat map beside the output (NAME.diff.png), exit 1 above
    /// --reference-threshold. One model, one frame.
    #[arg(long, value_name = "FILE")]
    pub reference: Option<std::path::PathBuf>,

    /// Largest FLIP mean --reference passes, 0 to 1.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.02, value_name = "T", requires = "reference", value_parser = |s: &str| parse::number_in(s, 0.0, 1.0))]
    pub reference_threshold: f32,

    /// Model, style, camera and light.
    #[command(flatten)]
    pub scene: SceneArgs,
}

/// Options of `sheet`.
#[derive(Args, Debug)]
pub struct SheetArgs {
    /// What to compare.
    #[arg(value_parser = parse::sheet_kind())]
    pub kind: toonvk::sheet::SheetKind,

    /// OBJ file or builtin:NAME[:TRIANGLES].
    #[arg(default_value = mesh::DEFAULT_MODEL)]
    pub model: String,

    /// Output PNG file.
    #[arg(short, long, default_value = "sheet.png", value_name = "FILE")]
    pub output: std::path::PathBuf,

    /// Size of each tile in pixels (the label is added below).
    #[arg(long, default_value = "480x360", value_name = "WxH", value_parser = parse::parse_size)]
    pub tile: (u32, u32),

    /// Model, style, camera and light of every tile (each tile then varies one thing).
    #[command(flatten)]
    pub scene: SceneArgs,
}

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

    /// Model, style, camera and light; a style file given with --style is reloaded when it
    /// changes on disk.
    #[command(flatten)]
    pub scene: SceneArgs,
}

/// Options of `style`.
#[derive(Args, Debug)]
pub struct StyleArgs {
    /// A built-in style or a TOML file.
    #[arg(default_value = "report")]
    pub style: String,

    /// Overrides, as for `render`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

impl RenderArgs {
    /// `render` with every option at its default.
    pub fn default_args() -> Self {
        #[derive(Parser)]
        struct Wrapper {
            #[command(flatten)]
            args: RenderArgs,
        }
        Wrapper::parse_from(["toonvk"]).args
    }
}

/// Whether `TOONVK_VALIDATE` asks for the validation layer.
pub fn validation_requested() -> bool {
    std::env::var("TOONVK_VALIDATE")
        .map(|v| !v.is_empty() && v != "0")
        .unwrap_or(false)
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
