//! Where `toonvk render` writes: the output name's `{name}` and `{frame}`, the format its
//! extension names (PNG, JPEG, animated GIF, SVG; `-` is PNG on standard output), the
//! `--svg` file beside it, and every combination checked before any model is read.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Result;
use toonvk::output::{check, ImageFormat, IMAGE_EXTENSIONS};
use toonvk::RgbaImage;

use crate::cli::RenderArgs;
use crate::usage::usage;

/// What `render` writes, decided from the options.
pub struct OutputPlan {
    template: String,
    /// `--svg`'s name template.
    svg: Option<String>,
    /// The format of every file.
    pub format: ImageFormat,
    /// Frames per model (1 without --turntable).
    pub frames: u32,
}

/// The `{name}` of a model: its file name without the extension (`builtin:torus:800` →
/// `torus`).
pub fn model_name(source: &str) -> String {
    match source.strip_prefix("builtin:") {
        Some(spec) => spec.split(':').next().unwrap_or(spec).to_owned(),
        None => Path::new(source)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| source.to_owned()),
    }
}

/// Checks the output options against each other and the file system, before any work.
pub fn plan(args: &RenderArgs) -> Result<OutputPlan> {
    let template = args.output.to_string_lossy().into_owned();
    let stdout = args.output == Path::new("-");
    let frames = args.turntable.unwrap_or(1);
    let Some(format) = ImageFormat::of(&args.output) else {
        // Names the extension and the supported ones.
        check(&args.output, IMAGE_EXTENSIONS)?;
        anyhow::bail!(
            "{}: not an image format toonvk writes",
            args.output.display()
        );
    };
    let several = args.models.len() > 1;
    if several && !template.contains("{name}") {
        return usage(format!(
            "--output {template}: {} models need {{name}} in the output name (e.g. -o out/{{name}}.png), one file each",
            args.models.len()
        ));
    }
    if stdout && (several || frames > 1) {
        return usage("--output -: standard output takes one picture (one model, no --turntable)");
    }
    if frames > 1
        && !matches!(format, ImageFormat::Gif | ImageFormat::Svg)
        && !template.contains("{frame}")
    {
        return usage(format!(
            "--turntable {frames}: put {{frame}} in the output name (e.g. -o turn-{{frame}}.png), or write one animated .gif"
        ));
    }
    if format == ImageFormat::Svg && args.reference.is_some() {
        return usage("--reference compares pictures: write .png (and --svg FILE for the lines)");
    }
    if format == ImageFormat::Svg && args.svg.is_some() {
        return usage("--svg: the output is already SVG (-o FILE.svg)");
    }
    let svg = args.svg.as_ref().map(|p| p.to_string_lossy().into_owned());
    if let Some(t) = &svg {
        if several && !t.contains("{name}") {
            return usage(format!(
                "--svg {t}: several models need {{name}} in the name"
            ));
        }
        if frames > 1 && !t.contains("{frame}") {
            return usage(format!(
                "--svg {t}: --turntable {frames} needs {{frame}} in the name (one SVG per frame)"
            ));
        }
    }
    if frames > 1 && format == ImageFormat::Svg && !template.contains("{frame}") {
        return usage(format!(
            "--turntable {frames}: put {{frame}} in the output name (one SVG per frame)"
        ));
    }
    if args.transparent && format == ImageFormat::Jpeg {
        return usage("--transparent: JPEG has no alpha; write .png (or .gif)");
    }
    let mut names: Vec<String> = args.models.iter().map(|m| model_name(m)).collect();
    names.sort();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return usage(format!(
            "two models are named '{}': their outputs ({{name}}) would overwrite each other",
            w[0]
        ));
    }
    let plan = OutputPlan {
        template,
        svg,
        format,
        frames,
    };
    for m in &args.models {
        if !stdout {
            check(&plan.path(&model_name(m), 0), IMAGE_EXTENSIONS)?;
        }
        if let Some(p) = plan.svg_path(&model_name(m), 0) {
            check(&p, &["svg"])?;
        }
    }
    Ok(plan)
}

impl OutputPlan {
    /// Whether the pictures go to standard output.
    pub fn stdout(&self) -> bool {
        self.template == "-"
    }

    /// The file for frame `frame` of the model named `name`.
    pub fn path(&self, name: &str, frame: u32) -> PathBuf {
        let width = (self.frames.max(2) - 1).to_string().len();
        PathBuf::from(
            self.template
                .replace("{name}", name)
                .replace("{frame}", &format!("{frame:0width$}")),
        )
    }

    /// Whether each frame needs its lines captured for an SVG.
    pub fn wants_svg(&self) -> bool {
        self.format == ImageFormat::Svg || self.svg.is_some()
    }

    /// The `--svg` file for frame `frame` of the model named `name`, if asked for.
    pub fn svg_path(&self, name: &str, frame: u32) -> Option<PathBuf> {
        let width = (self.frames.max(2) - 1).to_string().len();
        self.svg.as_ref().map(|t| {
            PathBuf::from(
                t.replace("{name}", name)
                    .replace("{frame}", &format!("{frame:0width$}")),
            )
        })
    }

    /// Writes one picture to `path` (PNG or JPEG), or to standard output.
    pub fn write(&self, path: &Path, image: &RgbaImage, quality: u8) -> Result<()> {
        let bytes = match self.format {
            ImageFormat::Jpeg => image.jpeg_bytes(quality)?,
            ImageFormat::Gif => toonvk::output::gif_bytes(std::slice::from_ref(image), 1)?,
            ImageFormat::Png => image.png_bytes()?,
            ImageFormat::Svg => anyhow::bail!("an SVG is written from its line drawing"),
        };
        self.put(path, &bytes)
    }

    /// Writes encoded bytes to `path`, or to standard output.
    pub fn put(&self, path: &Path, bytes: &[u8]) -> Result<()> {
        if self.stdout() {
            let mut out = std::io::stdout().lock();
            out.write_all(bytes)?;
            out.flush()?;
        } else {
            toonvk::output::write_atomic(path, bytes)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_frames_fill_the_template() {
        assert_eq!(model_name("builtin:torus:800"), "torus");
        assert_eq!(model_name("/m/bunny.ply"), "bunny");
        let p = OutputPlan {
            template: "out/{name}-{frame}.png".into(),
            svg: None,
            format: ImageFormat::Png,
            frames: 12,
        };
        assert_eq!(p.path("bunny", 3), PathBuf::from("out/bunny-03.png"));
        let p = OutputPlan { frames: 1, ..p };
        assert_eq!(p.path("x", 0), PathBuf::from("out/x-0.png"));
    }
}
