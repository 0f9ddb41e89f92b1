//! The camera options shared by `render`, `sheet` and `view`: orbit angles, an explicit
//! eye/target/up, a standard view, a camera file, the model's up axis and the field of view.

use anyhow::Result;
use clap::Args;
use glam::Vec3;
use mesh::{Bounds, Up};
use toonvk::{Camera, CameraFile, ViewPreset};

/// Where the camera is.
#[derive(Args, Debug, Clone)]
pub struct CameraArgs {
    /// Camera: yaw and pitch in degrees about the model's centre, and the distance from it
    /// in model units. `0,0,D` looks down −Z from +Z with +Y up; yaw turns about +Y, pitch
    /// raises the camera toward +Y [default: 25,15 at the distance that fits the model].
    #[arg(long, value_name = "YAW,PITCH[,DIST]", allow_hyphen_values = true, value_parser = check_camera,
          conflicts_with_all = ["view", "camera_position", "camera_file"])]
    pub camera: Option<String>,

    /// A standard view of the model (after --up): front (from +Z), back, left, right (from
    /// +X), top, bottom, iso; at the distance that fits the model.
    #[arg(long, value_name = "front|back|left|right|top|bottom|iso", value_parser = parse_view,
          conflicts_with_all = ["camera_position", "camera_file"])]
    pub view: Option<ViewPreset>,

    /// The eye, in the model file's coordinates (before --up turns the model).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = parse_vec3,
          conflicts_with = "camera_file")]
    pub camera_position: Option<Vec3>,

    /// The point at the centre of the picture, in model coordinates [default: the centre of
    /// the model's bounds].
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = parse_vec3,
          requires = "camera_position")]
    pub camera_target: Option<Vec3>,

    /// The direction up on screen, in model coordinates [default: the model's up axis].
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = parse_vec3,
          requires = "camera_position")]
    pub camera_up: Option<Vec3>,

    /// A camera file (TOML: position, target, up, fov, model_up), as `toonvk view` saves
    /// on the K key.
    #[arg(long, value_name = "FILE")]
    pub camera_file: Option<std::path::PathBuf>,

    /// The model's up axis, turned to toonvk's +Y: +Z for CAD, STL and Blender models
    /// [default: +Y, or the camera file's model_up].
    #[arg(long, value_name = "+X|-X|+Y|-Y|+Z|-Z", allow_hyphen_values = true, value_parser = parse_up)]
    pub up: Option<Up>,

    /// Vertical field of view in degrees, 1 to 179 [default: 40, or the camera file's].
    #[arg(long, allow_negative_numbers = true, value_name = "DEG", value_parser = parse_fov)]
    pub fov: Option<f32>,
}

/// The camera options read (a camera file included), waiting for the model's bounds.
#[derive(Clone, Debug)]
pub struct CameraPlan {
    /// The model's up axis.
    pub up: Up,
    file: Option<CameraFile>,
    args: CameraArgs,
}

impl CameraArgs {
    /// Reads the camera file, if any: before the model, so that a bad file fails first.
    pub fn plan(&self) -> Result<CameraPlan> {
        let file = match &self.camera_file {
            Some(p) => Some(CameraFile::load(p).map_err(anyhow::Error::msg)?),
            None => None,
        };
        let up = match (self.up, &file) {
            (Some(u), _) => u,
            (None, Some(f)) => f.model_up().map_err(anyhow::Error::msg)?,
            (None, None) => Up::PosY,
        };
        Ok(CameraPlan {
            up,
            file,
            args: self.clone(),
        })
    }
}

impl CameraPlan {
    /// The camera for a model of `bounds` (already turned by [`CameraPlan::up`]).
    pub fn camera(&self, bounds: &Bounds) -> Result<Camera> {
        let a = &self.args;
        let r = self.up.rotation();
        let mut camera = if let Some(f) = &self.file {
            f.camera(bounds, self.up).map_err(anyhow::Error::msg)?
        } else if let Some(eye) = a.camera_position {
            Camera::look_at(
                r * eye,
                a.camera_target.map(|t| r * t),
                a.camera_up.map(|u| r * u).unwrap_or(Vec3::Y),
                bounds,
            )
            .map_err(anyhow::Error::msg)?
        } else if let Some(v) = a.view {
            Camera::preset(v)
        } else if let Some(spec) = &a.camera {
            Camera::parse(spec).map_err(anyhow::Error::msg)?
        } else {
            Camera::default()
        };
        if let Some(fov) = a.fov {
            camera.fov_y_deg = fov;
        }
        Ok(camera)
    }
}

/// A `--camera` value, checked when the command line is read (a usage error, exit 2).
fn check_camera(s: &str) -> Result<String, String> {
    toonvk::Camera::parse(s).map(|_| s.to_owned())
}

fn parse_view(s: &str) -> Result<ViewPreset, String> {
    s.parse()
}

fn parse_up(s: &str) -> Result<Up, String> {
    s.parse()
}

/// `X,Y,Z`: three finite numbers.
fn parse_vec3(s: &str) -> Result<Vec3, String> {
    let v: Vec<f32> = s
        .split(',')
        .map(|c| c.trim().parse::<f32>().ok().filter(|x| x.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| format!("'{s}': expected three numbers X,Y,Z"))?;
    <[f32; 3]>::try_from(v)
        .map(Vec3::from)
        .map_err(|_| format!("'{s}': expected three numbers X,Y,Z"))
}

/// `--fov`: degrees, 1 to 179.
fn parse_fov(s: &str) -> Result<f32, String> {
    s.trim()
        .parse::<f32>()
        .ok()
        .filter(|f| (1.0..=179.0).contains(f))
        .ok_or_else(|| format!("'{s}': allowed 1 to 179 degrees"))
}
