//! The command line.

use clap::{Args, Parser, Subcommand};

/// Vulkan non-photorealistic renderer: cel shading, rim light and outlines for OBJ models.
///
/// Set TOONVK_VALIDATE=1 to run any command with the Khronos validation layer; the process
/// then exits with status 3 if the layer reported anything. TOONVK_DEVICE=NAME picks a
/// device by name like --device. RUST_LOG=info shows what the renderer does.
#[derive(Parser, Debug)]
#[command(name = "toonvk", version, about)]
pub struct Cli {
    /// What to do (default: `render` with default options).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// Subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Render a model to a PNG file, headless.
    Render(RenderArgs),
    /// List the Vulkan devices, the features this renderer uses, and which one is picked.
    Devices(DeviceArgs),
    /// Print the pipeline state of every pass (the Vulkan state that replaces each GL call).
    Passes(DeviceArgs),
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
    /// OBJ file, or builtin:NAME[:TRIANGLES] with NAME one of blob, sphere, torus, bump, cube.
    #[arg(default_value = mesh::DEFAULT_MODEL)]
    pub model: String,

    /// Output PNG file.
    #[arg(short, long, default_value = "toon.png", value_name = "FILE")]
    pub output: std::path::PathBuf,

    /// Image size in pixels.
    #[arg(long, default_value = "1280x720", value_name = "WxH", value_parser = parse_size)]
    pub size: (u32, u32),

    /// Number of cel bands (0 = smooth shading).
    #[arg(long, default_value_t = 4, value_name = "N")]
    pub bands: u32,

    /// Outline line width in pixels.
    #[arg(long, default_value_t = 5.0, value_name = "PX")]
    pub outline_width: f32,

    /// Do not draw the outline pass.
    #[arg(long)]
    pub no_outline: bool,

    /// Camera: yaw and pitch in degrees about the model's centre, and the distance from it
    /// in model units. `0,0,D` looks down −Z from +Z with +Y up; yaw turns about +Y, pitch
    /// raises the camera toward +Y [default: 25,15 at the distance that fits the model].
    #[arg(long, value_name = "YAW,PITCH[,DIST]")]
    pub camera: Option<String>,

    /// Vertical field of view in degrees.
    #[arg(long, default_value_t = 40.0, value_name = "DEG")]
    pub fov: f32,

    /// The light, in view space (it follows the camera): dir:X,Y,Z is the direction the light
    /// travels (dir:0,0,-1 lights the model head-on), point:X,Y,Z a position with the camera at
    /// the origin looking down −Z.
    #[arg(
        long,
        default_value = "dir:0.45,-0.55,-1",
        value_name = "dir:X,Y,Z|point:X,Y,Z"
    )]
    pub light: String,

    /// Background colour, linear RGB components from 0 to 1.
    #[arg(long, default_value = "1,1,1", value_name = "R,G,B", value_parser = parse_rgb)]
    pub background: [f32; 3],

    /// Use the first device whose name contains NAME (see `toonvk devices`).
    #[arg(long, value_name = "NAME")]
    pub device: Option<String>,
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

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("'{s}': expected WIDTHxHEIGHT, e.g. 1280x720"))?;
    let w: u32 = w
        .trim()
        .parse()
        .map_err(|_| format!("'{s}': width '{w}' is not a whole number"))?;
    let h: u32 = h
        .trim()
        .parse()
        .map_err(|_| format!("'{s}': height '{h}' is not a whole number"))?;
    if w == 0 || h == 0 || w > 16384 || h > 16384 {
        return Err(format!("'{s}': width and height must be 1 to 16384"));
    }
    Ok((w, h))
}

fn parse_rgb(s: &str) -> Result<[f32; 3], String> {
    let v: Vec<f32> = s
        .split(',')
        .map(|c| {
            c.trim()
                .parse::<f32>()
                .ok()
                .filter(|x| (0.0..=1.0).contains(x))
        })
        .collect::<Option<_>>()
        .ok_or_else(|| format!("'{s}': expected R,G,B with each from 0 to 1"))?;
    <[f32; 3]>::try_from(v).map_err(|_| format!("'{s}': expected three components R,G,B"))
}
