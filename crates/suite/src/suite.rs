//! A conformance suite: a TOML file of scenes, each a model, a style with overrides, a
//! camera, a light, a size, a sample count and how to compare the picture. Unknown keys are
//! errors naming the line.

use std::path::Path;

use anyhow::{bail, Context, Result};
use serde::Deserialize;
use toonvk::compare::Tolerance;
use toonvk::style::apply_set;
use toonvk::{load_style, Camera, Light, Style};

/// The suite that ships with toonvk: every style, shading model, outline method and width
/// mode, line method, band mode, texture mode and interpolation on generated models.
pub const DEFAULT: &str = include_str!("../../../conformance/default.toml");

/// The repository's `conformance/` folder (suites, references, baselines), as built.
pub const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../conformance");

/// [`DIR`] without its `..` steps, for messages.
pub fn dir() -> std::path::PathBuf {
    Path::new(DIR)
        .canonicalize()
        .unwrap_or_else(|_| Path::new(DIR).to_owned())
}

/// Values every scene takes unless it says otherwise.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Defaults {
    /// Image size in pixels.
    pub size: [u32; 2],
    /// MSAA samples.
    pub samples: u32,
    /// A channel this many 8-bit levels from the reference counts as equal (1: Vulkan lets
    /// a float become either of the two nearest values; see `toonvk::compare::levels`).
    pub levels: u8,
    /// Pixels allowed beyond `levels`.
    pub outliers: u32,
    /// Largest FLIP mean of the pixels beyond `levels` that passes.
    pub flip_mean: f32,
    /// Largest 99th-percentile FLIP error, likewise (1: no check).
    pub flip_p99: f32,
}

impl Default for Defaults {
    fn default() -> Self {
        Self {
            size: [192, 144],
            samples: 1,
            levels: 1,
            outliers: 0,
            flip_mean: 0.002,
            flip_p99: 1.0,
        }
    }
}

/// One scene as the file gives it.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// Test name: letters, digits and `_` (it becomes `SUITE.name` for gtest and baselines).
    pub name: String,
    /// A model file (relative to the suite file) or `builtin:NAME[:TRIANGLES]`.
    pub model: String,
    /// A built-in style or a TOML file (relative to the suite file).
    #[serde(default = "report")]
    pub style: String,
    /// `--set` overrides, in order.
    #[serde(default)]
    pub set: Vec<String>,
    /// Orbit camera `YAW,PITCH[,DIST]`.
    pub camera: Option<String>,
    /// A standard view (front, back, left, right, top, bottom, iso).
    pub view: Option<String>,
    /// Lights replacing the style's (`dir:X,Y,Z`, `point:X,Y,Z`).
    #[serde(default)]
    pub light: Vec<String>,
    /// Size, samples and thresholds, when not the defaults.
    pub size: Option<[u32; 2]>,
    /// MSAA samples.
    pub samples: Option<u32>,
    /// Levels a channel may be off.
    pub levels: Option<u8>,
    /// Pixels allowed beyond `levels`.
    pub outliers: Option<u32>,
    /// Largest FLIP mean.
    pub flip_mean: Option<f32>,
    /// Largest 99th percentile.
    pub flip_p99: Option<f32>,
}

fn report() -> String {
    "report".into()
}

/// A scene's tolerance: its own values, else the suite's defaults; each checked.
fn tolerance(here: &str, spec: &SceneSpec, d: &Defaults) -> Result<Tolerance> {
    let t = Tolerance {
        levels: spec.levels.unwrap_or(d.levels),
        outliers: spec.outliers.unwrap_or(d.outliers),
        flip_mean: spec.flip_mean.unwrap_or(d.flip_mean),
        flip_p99: spec.flip_p99.unwrap_or(d.flip_p99),
    };
    for (key, v) in [("flip_mean", t.flip_mean), ("flip_p99", t.flip_p99)] {
        if !(0.0..=1.0).contains(&v) {
            bail!("{here}: {key} = {v}: a FLIP error is a number from 0 to 1");
        }
    }
    Ok(t)
}

/// The file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SuiteFile {
    name: String,
    #[serde(default)]
    defaults: Defaults,
    scene: Vec<SceneSpec>,
}

/// A scene ready to draw.
#[derive(Clone, Debug)]
pub struct Scene {
    /// `name` in the file.
    pub name: String,
    /// `SUITE.name`.
    pub full_name: String,
    /// The model source.
    pub model: String,
    /// The style with its overrides applied.
    pub style: Style,
    /// The camera.
    pub camera: Camera,
    /// The camera as the file gave it (`YAW,PITCH[,DIST]`), for the viewer's `--camera`.
    pub camera_spec: Option<String>,
    /// The standard view the file named, for the viewer's `--view`.
    pub view_spec: Option<String>,
    /// Size in pixels.
    pub size: [u32; 2],
    /// MSAA samples.
    pub samples: u32,
    /// What counts as the reference's picture.
    pub tolerance: Tolerance,
}

/// A suite ready to run.
#[derive(Clone, Debug)]
pub struct Suite {
    /// Its name (the gtest group).
    pub name: String,
    /// Its scenes, in file order.
    pub scenes: Vec<Scene>,
}

impl Suite {
    /// Reads the suite at `path`, or the default one when `None`.
    pub fn load(path: Option<&Path>) -> Result<Self> {
        let (text, label, dir) = match path {
            Some(p) => {
                let bytes = mesh::files::read_file(p, "suite", mesh::files::file_limit())?;
                let text = String::from_utf8(bytes).map_err(|_| {
                    anyhow::anyhow!("{}: a suite is TOML text (UTF-8)", p.display())
                })?;
                (
                    text,
                    p.display().to_string(),
                    p.parent().map(Path::to_owned),
                )
            }
            // The default suite from the checkout when it is there (its texture lies beside
            // it), else the copy built in.
            None if dir().join("default.toml").is_file() => {
                return Self::load(Some(&dir().join("default.toml")));
            }
            None => (DEFAULT.to_owned(), "the default suite".to_owned(), None),
        };
        let file: SuiteFile = toml::from_str(&text).map_err(|e| {
            // The line of the key an "unknown field" names, else where the error starts.
            let start = e.span().map(|s| s.start).unwrap_or(0);
            let key = e
                .message()
                .split('`')
                .nth(1)
                .filter(|_| e.message().starts_with("unknown field"));
            let line = key
                .and_then(|k| {
                    let before = text[..start].lines().count().max(1);
                    text.lines()
                        .enumerate()
                        .skip(before.saturating_sub(1))
                        .find(|(_, l)| {
                            l.trim_start()
                                .strip_prefix(k)
                                .is_some_and(|r| r.trim_start().starts_with('='))
                        })
                        .map(|(i, _)| i + 1)
                })
                .or_else(|| e.span().map(|s| text[..s.start].lines().count().max(1)))
                .map(|l| format!(":{l}"))
                .unwrap_or_default();
            anyhow::anyhow!("{label}{line}: {}", e.message())
        })?;
        let good =
            |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !good(&file.name) {
            bail!(
                "{label}: suite name '{}': use letters, digits and _",
                file.name
            );
        }
        let mut seen = std::collections::HashSet::new();
        let mut scenes = Vec::new();
        let rel = |s: &str| -> String {
            match (
                &dir,
                s.starts_with("builtin:") || Path::new(s).is_absolute(),
            ) {
                (Some(d), false) if !s.is_empty() => d.join(s).display().to_string(),
                _ => s.to_owned(),
            }
        };
        for spec in &file.scene {
            let here = format!("{label}: scene '{}'", spec.name);
            if !good(&spec.name) {
                bail!("{here}: use letters, digits and _ in scene names");
            }
            if !seen.insert(spec.name.clone()) {
                bail!("{here}: two scenes have this name");
            }
            let style_src = if load_style(&spec.style).is_ok() {
                spec.style.clone()
            } else {
                rel(&spec.style)
            };
            let mut style = load_style(&style_src).map_err(|e| anyhow::anyhow!("{here}: {e}"))?;
            for s in &spec.set {
                style = apply_set(&style, s).map_err(|e| anyhow::anyhow!("{here}: {e}"))?;
            }
            if !spec.light.is_empty() {
                style.lighting.lights = spec
                    .light
                    .iter()
                    .map(|l| Light::parse(l))
                    .collect::<std::result::Result<_, _>>()
                    .map_err(|e| anyhow::anyhow!("{here}: {e}"))?;
            }
            // Files a `set` names are relative to the suite, as the model is.
            for f in [&mut style.texture.file, &mut style.tf2.ramp_image]
                .into_iter()
                .flatten()
            {
                if f.is_relative() {
                    *f = std::path::PathBuf::from(rel(&f.to_string_lossy()));
                }
            }
            toonvk::style_files::resolve_files(&mut style)
                .map_err(|e| anyhow::anyhow!("{here}: {e}"))?;
            let camera = match (&spec.camera, &spec.view) {
                (Some(_), Some(_)) => bail!("{here}: give camera or view, not both"),
                (Some(c), None) => Camera::parse(c).map_err(|e| anyhow::anyhow!("{here}: {e}"))?,
                (None, Some(v)) => Camera::preset(
                    v.parse()
                        .map_err(|e: String| anyhow::anyhow!("{here}: {e}"))?,
                ),
                (None, None) => Camera::default(),
            };
            let size = spec.size.unwrap_or(file.defaults.size);
            if size[0] == 0 || size[1] == 0 || size[0] > 16384 || size[1] > 16384 {
                bail!(
                    "{here}: size {}x{}: each side from 1 to 16384 pixels",
                    size[0],
                    size[1]
                );
            }
            let model = rel(&spec.model);
            if !model.starts_with("builtin:") {
                let meta = std::fs::metadata(&model)
                    .map_err(|e| anyhow::anyhow!("{here}: model {model}: {e}"))?;
                if !meta.is_file() {
                    bail!("{here}: model {model}: not a regular file");
                }
            }
            let samples = spec.samples.unwrap_or(file.defaults.samples);
            toonvk::headless::samples_flag(samples).with_context(|| here.clone())?;
            scenes.push(Scene {
                name: spec.name.clone(),
                full_name: format!("{}.{}", file.name, spec.name),
                model,
                style,
                camera,
                camera_spec: spec.camera.clone(),
                view_spec: spec.view.clone(),
                size,
                samples,
                tolerance: tolerance(&here, spec, &file.defaults)?,
            });
        }
        if scenes.is_empty() {
            bail!("{label}: no scenes");
        }
        Ok(Suite {
            name: file.name,
            scenes,
        })
    }
}

impl Suite {
    /// Applies `sets` (`KEY=VALUE`, as `render --set`) to every scene's style, after the
    /// scene's own overrides.
    pub fn set_all(&mut self, sets: &[String]) -> Result<()> {
        for scene in &mut self.scenes {
            for s in sets {
                scene.style =
                    apply_set(&scene.style, s).map_err(|e| anyhow::anyhow!("--set {s}: {e}"))?;
            }
            if !sets.is_empty() {
                toonvk::style_files::resolve_files(&mut scene.style)
                    .map_err(|e| anyhow::anyhow!("--set: {e}"))?;
            }
        }
        Ok(())
    }
}
