//! The options of the commands that look into a frame: `explain`, `bench`, `twin`, `diff`.

use clap::Args;

use super::SceneArgs;
use crate::parse;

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
