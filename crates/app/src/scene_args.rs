//! The options that make a picture (model limits, style, camera, light), shared by
//! `render`, `sheet` and `view`, and the style they build.

use anyhow::{bail, Result};
use clap::Args;
use toonvk::style::apply_set;
use toonvk::{load_style, Light, Style};

use crate::parse;

/// Options that make a picture: model, style, camera, light (shared by `render` and `sheet`).
#[derive(Args, Debug, Clone)]
pub struct SceneArgs {
    /// Style: a built-in name (report, gooch, tf2, mtoon, ink) or a TOML file; `toonvk style
    /// NAME` prints every key with its value.
    #[arg(long, default_value = "report", value_name = "NAME|FILE")]
    pub style: String,

    /// Override one style key, e.g. `--set bands.count=3 --set shading.model=gooch`
    /// (repeatable; applied in order, after --style).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

    /// Number of cel bands, 0 = smooth, up to 64 [default: the style's, 4 for report].
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(0..=64))]
    pub bands: Option<u32>,

    /// Outline line width in pixels, 0 to 255 [default: the style's, 5 for report].
    #[arg(long, value_name = "PX", allow_negative_numbers = true, value_parser = |s: &str| parse::number_in(s, 0.0, 255.0))]
    pub outline_width: Option<f32>,

    /// Do not draw the outline pass.
    #[arg(long)]
    pub no_outline: bool,

    /// Outline method: `lines` (the report's back-face wide lines), `hull` (inverted hull on
    /// smoothed normals), `edges` (silhouette edges found on the GPU, drawn as a band
    /// outside them) or `stencil` (the report's stencil method: the back-face lines only
    /// outside the model's pixels) [default: the style's, lines].
    #[arg(long, value_name = "lines|hull|edges|stencil", value_parser = ["lines", "hull", "edges", "stencil"])]
    pub outline_method: Option<String>,

    /// Outline width in pixels (`px`, constant on screen) or model units (`world`: the width
    /// holds at the fitting distance and scales as 1/distance) [default: px].
    #[arg(long, value_name = "px|world", value_parser = ["px", "world"])]
    pub outline_width_mode: Option<String>,

    /// Line types, comma-separated: contours, suggestive, ridges, valleys, apparent-ridges,
    /// principal-highlights, suggestive-highlights, creases, boundaries,
    /// material-boundaries; `all`, or `none` [default: the style's; ink draws contours and
    /// suggestive contours].
    #[arg(long, value_name = "TYPE,...|all|none", value_parser = parse::check_lines)]
    pub lines: Option<String>,

    /// How contours and suggestive contours are drawn: `segments` (compute-shader extraction
    /// drawn as quads, rtsc's lines), `band` (fwidth band in the model pass) or `report`
    /// (per-face n·v against the neighbours) [default: the style's, segments].
    #[arg(long, value_name = "band|segments|report", value_parser = ["band", "segments", "report"])]
    pub line_method: Option<String>,

    /// Line width in pixels, 0.5 to 64 [default: the style's, 2.5].
    #[arg(long, value_name = "PX", allow_negative_numbers = true, value_parser = |s: &str| parse::number_in(s, 0.5, 64.0))]
    pub line_width: Option<f32>,

    /// Where the camera is.
    #[command(flatten)]
    pub view: crate::camera_args::CameraArgs,

    /// A light, in view space (it follows the camera): dir:X,Y,Z is the direction the light
    /// travels (dir:0,0,-1 lights the model head-on), point:X,Y,Z a position with the camera
    /// at the origin looking down −Z. Repeat for up to 4 lights; replaces the style's lights
    /// [default: the style's, dir:0.45,-0.55,-1 at intensity 0.85].
    #[arg(long, value_name = "dir:X,Y,Z|point:X,Y,Z", value_parser = parse::check_light)]
    pub light: Vec<String>,

    /// Background colour as colour pickers give it: sRGB `#rrggbb`, or R,G,B from 0 to 1
    /// (sRGB; `--background 0.5,0.5,0.5` is pixel value 127.5). The style key `background`
    /// stays linear [default: the style's, white].
    #[arg(long, value_name = "#RRGGBB|R,G,B", value_parser = parse::parse_rgb)]
    pub background: Option<[f32; 3]>,

    /// Replace every material's texture with this image.
    #[arg(long, value_name = "FILE")]
    pub texture: Option<std::path::PathBuf>,

    /// MSAA samples per pixel: 1, 2, 4, 8 (what the device supports; `toonvk devices` lists
    /// them) [default: the style's passes.msaa, else 4 on GPUs and 1 on CPU devices such
    /// as lavapipe].
    #[arg(long, value_name = "N", value_parser = parse::parse_samples)]
    pub msaa: Option<u32>,

    /// Use the first device whose name contains NAME, or `driver:lavapipe` (see `toonvk devices`).
    #[arg(long, value_name = "NAME")]
    pub device: Option<String>,

    /// Where the model has neither normals nor smoothing groups, faces meeting at more
    /// than DEG degrees get a hard edge; 180 smooths everything [default: the style's
    /// shading.crease_angle, 60].
    #[arg(long, value_name = "DEG", value_parser = |s: &str| parse::number_in(s, 0.0, 180.0))]
    pub crease: Option<f32>,

    /// Largest file toonvk reads (model, material library, texture, style), e.g. 512M or
    /// 4G [default: 2G].
    #[arg(long, value_name = "SIZE", value_parser = parse::parse_bytes)]
    pub max_file_size: Option<u64>,

    /// Most vertices in one OBJ polygon [default: 65536].
    #[arg(long, value_name = "N")]
    pub max_polygon: Option<usize>,

    /// Most triangles in one model [default: 100000000].
    #[arg(long, value_name = "N")]
    pub max_triangles: Option<usize>,

    /// Most node instances in a glTF scene (a node shared by two parents counts twice)
    /// [default: 1000000].
    #[arg(long, value_name = "N")]
    pub max_instances: Option<usize>,

    /// Most pixels in an image toonvk decodes (textures, glTF images) [default: 100000000].
    #[arg(long, value_name = "N")]
    pub max_image_pixels: Option<u64>,
}

impl SceneArgs {
    /// How the model is read: limits from the flags, the crease angle from `style`, the
    /// up axis from the camera options.
    pub fn load_options(&self, style: &toonvk::Style, up: mesh::Up) -> mesh::LoadOptions {
        let d = mesh::Limits::default();
        mesh::LoadOptions {
            limits: mesh::Limits {
                file_bytes: self.max_file_size.unwrap_or(mesh::files::file_limit()),
                polygon_vertices: self.max_polygon.unwrap_or(d.polygon_vertices),
                triangles: self.max_triangles.unwrap_or(d.triangles),
                node_instances: self.max_instances.unwrap_or(d.node_instances),
            },
            crease_degrees: style.shading.crease_angle,
            up,
        }
    }
}

impl SceneArgs {
    /// Sets the process's read limits from `--max-file-size` and `--max-image-pixels`:
    /// they cover style files, textures and ramp images, read far from the model loader
    /// (which gets the file size limit through `LoadOptions` too). Called once, by `main`.
    pub fn apply_read_limits(&self) {
        if let Some(n) = self.max_file_size {
            mesh::files::set_file_limit(n);
        }
        if let Some(n) = self.max_image_pixels {
            mesh::files::set_image_pixel_limit(n);
        }
    }
}

/// The style: `--style`, then each `--set`, then the shorthand flags.
pub fn build_style(args: &SceneArgs) -> Result<Style> {
    let mut style = load_style(&args.style).map_err(anyhow::Error::msg)?;
    // A wrong `--set` is a usage error (exit 2), as the parser's own are.
    for s in &args.set {
        style = apply_set(&style, s).map_err(crate::usage::Usage)?;
    }
    if let Some(b) = args.bands {
        style.bands.count = b;
    }
    if let Some(w) = args.outline_width {
        style.outline.width = w;
    }
    if args.no_outline {
        style.outline.enabled = false;
    }
    // The line and outline flags are shorthands for style keys: same parsing, same errors.
    let set = |style: &Style, key: &str, value: &str| {
        apply_set(style, &format!("{key}=\"{value}\"")).map_err(crate::usage::Usage)
    };
    if let Some(m) = &args.outline_method {
        style = set(&style, "outline.method", m)?;
    }
    if let Some(m) = &args.outline_width_mode {
        style = set(&style, "outline.width_mode", m)?;
    }
    if let Some(m) = &args.line_method {
        style = set(&style, "lines.method", m)?;
    }
    if let Some(w) = args.line_width {
        style.lines.width = w;
    }
    if let Some(lines) = &args.lines {
        for kind in toonvk::style::LineKind::ALL {
            style.lines.set(kind, false);
        }
        for name in lines.split(',').map(str::trim) {
            match (name, toonvk::style::LineKind::from_name(name)) {
                (_, Some(kind)) => style.lines.set(kind, true),
                ("all", None) => {
                    for kind in toonvk::style::LineKind::ALL {
                        style.lines.set(kind, true);
                    }
                }
                ("none", None) => {}
                (other, None) => bail!(
                    "--lines: unknown line type '{other}'; allowed: {}, all, none",
                    parse::line_kind_names()
                ),
            }
        }
    }
    if !args.light.is_empty() {
        style.lighting.lights = args
            .light
            .iter()
            .map(|l| Light::parse(l))
            .collect::<std::result::Result<_, _>>()
            .map_err(anyhow::Error::msg)?;
    }
    if let Some(bg) = args.background {
        style.background = bg;
    }
    if let Some(t) = &args.texture {
        style.texture.file = Some(t.clone());
        style.texture.enabled = true;
    }
    if let Some(c) = args.crease {
        style.shading.crease_angle = c;
    }
    if let Some(n) = args.msaa {
        toonvk::headless::samples_flag(n).map_err(|e| anyhow::anyhow!("--msaa: {e}"))?;
        style.passes.msaa = n;
    }
    toonvk::style_files::resolve_files(&mut style).map_err(anyhow::Error::msg)?;
    style
        .validate()
        .map_err(|e| anyhow::anyhow!("invalid option: {e}"))?;
    Ok(style)
}
