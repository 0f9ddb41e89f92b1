//! Where `toonvk render` writes: the output name's `{name}` and `{frame}`, the format its
//! extension names (PNG, JPEG, animated GIF, SVG; `-` is PNG on standard output), the
//! `--svg` file beside it, and every combination checked before any model is read.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Result;
use toonvk::safe_write::{check, ImageFormat, IMAGE_EXTENSIONS};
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
    /// Files written but not in place: [`OutputPlan::commit`] puts them there once the
    /// whole run succeeded; dropped, they vanish (a failed run leaves nothing).
    staged: std::cell::RefCell<Vec<toonvk::safe_write::Staged>>,
}

/// An animated GIF being written as its frames come ([`OutputPlan::gif`]).
pub enum GifOut {
    /// Into a staged file (a second handle on it syncs it at the end).
    File(
        toonvk::safe_write::Staged,
        toonvk::safe_write::GifStream<std::fs::File>,
        std::fs::File,
    ),
    /// Onto standard output.
    Stdout(toonvk::safe_write::GifStream<std::io::Stdout>),
}

impl GifOut {
    /// Encodes one frame.
    pub fn push(&mut self, frame: &RgbaImage) -> Result<()> {
        match self {
            GifOut::File(_, g, _) => g.push(frame)?,
            GifOut::Stdout(g) => g.push(frame)?,
        }
        Ok(())
    }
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
        // Names the extension and the supported ones (a usage error: the option is wrong).
        check(&args.output, IMAGE_EXTENSIONS).map_err(|e| crate::usage::Usage(e.to_string()))?;
        return usage(format!(
            "{}: not an image format toonvk writes",
            args.output.display()
        ));
    };
    let several = args.models.len() > 1 && !args.one_scene;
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
    let models = if args.one_scene {
        &args.models[..1]
    } else {
        &args.models[..]
    };
    let mut names: Vec<String> = models.iter().map(|m| model_name(m)).collect();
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
        staged: Default::default(),
    };
    let wrong = |e: toonvk::Error| crate::usage::Usage(e.to_string());
    for m in models {
        if !stdout {
            check(&plan.path(&model_name(m), 0), IMAGE_EXTENSIONS).map_err(wrong)?;
        }
        if let Some(p) = plan.svg_path(&model_name(m), 0) {
            check(&p, &["svg"]).map_err(wrong)?;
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
            ImageFormat::Gif => toonvk::safe_write::gif_bytes(std::slice::from_ref(image), 1)?,
            ImageFormat::Png => image.png_bytes()?,
            ImageFormat::Svg => anyhow::bail!("an SVG is written from its line drawing"),
        };
        self.put(path, &bytes)
    }

    /// Writes encoded bytes for `path` (staged: in place at [`OutputPlan::commit`]), or to
    /// standard output.
    pub fn put(&self, path: &Path, bytes: &[u8]) -> Result<()> {
        if self.stdout() {
            let mut out = std::io::stdout().lock();
            out.write_all(bytes)?;
            out.flush()?;
        } else {
            let s = toonvk::safe_write::stage(path, bytes)?;
            self.staged.borrow_mut().push(s);
        }
        Ok(())
    }

    /// Starts the animated GIF for `path` at `fps`, written frame by frame.
    pub fn gif(&self, path: &Path, fps: u32) -> Result<GifOut> {
        if self.stdout() {
            return Ok(GifOut::Stdout(toonvk::safe_write::GifStream::new(
                std::io::stdout(),
                fps,
            )?));
        }
        let (staged, file) = toonvk::safe_write::Staged::create(path)?;
        let sync = file.try_clone()?;
        let stream = toonvk::safe_write::GifStream::new(file, fps)?;
        Ok(GifOut::File(staged, stream, sync))
    }

    /// Finishes a GIF (its trailer written, the file staged with the others).
    pub fn finish_gif(&self, gif: GifOut) -> Result<()> {
        match gif {
            GifOut::File(staged, stream, sync) => {
                stream.finish();
                sync.sync_all().map_err(|e| {
                    anyhow::anyhow!("{}: cannot write: {e}", staged.path().display())
                })?;
                self.staged.borrow_mut().push(staged);
            }
            GifOut::Stdout(stream) => {
                stream.finish();
                std::io::stdout().flush()?;
            }
        }
        Ok(())
    }

    /// Puts every staged file in place, in the order written.
    pub fn commit(&self) -> Result<()> {
        for s in self.staged.borrow_mut().drain(..) {
            s.commit()?;
        }
        Ok(())
    }
}

/// Counts the files `args` names as inputs of this run (models, texture, style, camera
/// file, reference), so that no output may be written over them.
pub fn note_inputs(args: &RenderArgs) {
    use mesh::files::note_input;
    for m in &args.models {
        if !m.starts_with("builtin:") {
            note_input(Path::new(m), "model");
        }
    }
    if let Some(t) = &args.scene.texture {
        note_input(t, "texture");
    }
    let style = Path::new(&args.scene.style);
    if style.is_file() {
        note_input(style, "style file");
    }
    if let Some(c) = &args.scene.view.camera_file {
        note_input(c, "camera file");
    }
    if let Some(r) = &args.reference {
        note_input(r, "reference");
    }
}

/// Counts the textures `mesh`'s materials name as inputs (its material libraries were
/// counted when they were read).
pub fn note_mesh_inputs(mesh: &mesh::Mesh) {
    for m in &mesh.materials {
        if let Some(t) = &m.diffuse_texture {
            mesh::files::note_input(t, "texture");
        }
    }
}

impl OutputPlan {
    /// Every file the plan would write for the model named `name` (pictures, SVGs, the
    /// heat map of `--reference`).
    pub fn files(&self, name: &str, reference: bool) -> Vec<PathBuf> {
        let mut v = Vec::new();
        if self.stdout() {
            return v;
        }
        for f in 0..self.frames {
            let p = self.path(name, f);
            if reference {
                v.push(p.with_extension("diff.png"));
            }
            if self.format != ImageFormat::Gif || f == 0 {
                v.push(p);
            }
            v.extend(self.svg_path(name, f));
        }
        v
    }

    /// A usage error if an output of the model named `name` is (through any link) one of
    /// the run's inputs, naming both.
    pub fn refuse_inputs(&self, name: &str, reference: bool) -> Result<()> {
        for p in self.files(name, reference) {
            if let Some((input, what)) = mesh::files::input_at(&p) {
                return usage(format!(
                    "the output {} is the {what} {}: toonvk never writes over its input; choose another -o",
                    p.display(),
                    input.display()
                ));
            }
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
            staged: Default::default(),
        };
        assert_eq!(p.path("bunny", 3), PathBuf::from("out/bunny-03.png"));
        let p = OutputPlan { frames: 1, ..p };
        assert_eq!(p.path("x", 0), PathBuf::from("out/x-0.png"));
    }
}
