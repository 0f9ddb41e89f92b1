//! The options of `render`, `sheet`, `style`, `devices` and `passes`.

use clap::Args;

use super::SceneArgs;
use crate::parse;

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
        #[derive(clap::Parser)]
        struct Wrapper {
            #[command(flatten)]
            args: RenderArgs,
        }
        <Wrapper as clap::Parser>::parse_from(["toonvk"]).args
    }
}
