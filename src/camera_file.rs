//! A camera as a file: what `toonvk view` saves on a key and `toonvk render --camera-file`
//! reads, so that a view found by orbiting is rendered exactly (rtsc's `model.xf`, f3d's
//! camera options). TOML, in the model file's own coordinates (before `--up` turns it):
//!
//! ```toml
//! position = [2.1, 0.8, 3.5]
//! target = [0.0, 0.1, 0.0]
//! up = [0.0, 1.0, 0.0]
//! fov = 40.0
//! model_up = "+Y"
//! ```

use std::path::Path;

use glam::Vec3;
use mesh::{Bounds, Up};
use serde::{Deserialize, Serialize};

use crate::camera::Camera;

/// A saved camera: eye, target and screen-up in model coordinates, the vertical field of
/// view, and the up axis the model was turned by.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraFile {
    /// Where the eye is.
    pub position: [f32; 3],
    /// The point at the centre of the picture.
    pub target: [f32; 3],
    /// The direction up on screen.
    pub up: [f32; 3],
    /// Vertical field of view in degrees.
    pub fov: f32,
    /// The model's up axis (`--up`); render uses it unless `--up` is given.
    #[serde(default = "default_up")]
    pub model_up: String,
}

fn default_up() -> String {
    "+Y".into()
}

impl CameraFile {
    /// The camera `camera` is on a model of `bounds` (already turned by `model_up`), at
    /// `aspect`.
    pub fn from_camera(camera: &Camera, bounds: &Bounds, aspect: f32, model_up: Up) -> Self {
        let back = model_up.rotation().transpose();
        let (view, _) = camera.matrices(bounds, aspect);
        // The view matrix's second row is the camera's up axis in the world.
        let up = view.row(1).truncate();
        let to_file = |v: Vec3| (back * v).to_array();
        Self {
            position: to_file(camera.eye(bounds, aspect)),
            target: to_file(camera.target(bounds)),
            up: to_file(up),
            fov: camera.fov_y_deg,
            model_up: model_up.to_string(),
        }
    }

    /// The up axis it was saved with.
    pub fn model_up(&self) -> Result<Up, String> {
        self.model_up.parse().map_err(|e| format!("model_up: {e}"))
    }

    /// The camera on a model of `bounds` turned by `model_up`.
    pub fn camera(&self, bounds: &Bounds, model_up: Up) -> Result<Camera, String> {
        let r = model_up.rotation();
        let mut camera = Camera::look_at(
            r * Vec3::from(self.position),
            Some(r * Vec3::from(self.target)),
            r * Vec3::from(self.up),
            bounds,
        )?;
        camera.fov_y_deg = self.fov;
        Ok(camera)
    }

    /// The same camera as `render` options.
    pub fn command_line(&self) -> String {
        let v = |a: [f32; 3]| format!("{},{},{}", a[0], a[1], a[2]);
        let mut s = format!(
            "--camera-position {} --camera-target {} --camera-up {} --fov {}",
            v(self.position),
            v(self.target),
            v(self.up),
            self.fov
        );
        if self.model_up != "+Y" {
            s += &format!(" --up {}", self.model_up);
        }
        s
    }

    /// As TOML, with a comment saying how to use it.
    pub fn to_toml(&self) -> String {
        format!(
            "# A toonvk camera: toonvk render MODEL --camera-file THIS_FILE\n# or: {}\n{}",
            self.command_line(),
            toml::to_string(self).expect("plain numbers and a string")
        )
    }

    /// Reads and checks a camera file.
    pub fn load(path: &Path) -> Result<Self, String> {
        let bytes = mesh::files::read_file(path, "camera", mesh::files::file_limit())
            .map_err(|e| e.to_string())?;
        let text = std::str::from_utf8(&bytes)
            .map_err(|_| format!("{}: a camera file is TOML text (UTF-8)", path.display()))?;
        let file: Self = toml::from_str(text).map_err(|e| {
            // Where the error is and the key on that line: "cam.toml:2: key `up`: …".
            let at = e.span().map(|s| text[..s.start].lines().count().max(1));
            let key = at
                .and_then(|l| text.lines().nth(l - 1))
                .and_then(|l| l.split_once('='))
                .map(|(k, _)| format!("key `{}`: ", k.trim()))
                .unwrap_or_default();
            format!(
                "{}{}: {key}{}",
                path.display(),
                at.map(|l| format!(":{l}")).unwrap_or_default(),
                e.message()
            )
        })?;
        for (key, v) in [
            ("position", file.position),
            ("target", file.target),
            ("up", file.up),
        ] {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(format!("{}: {key} {v:?} must be finite", path.display()));
            }
        }
        let (eye, target, up) = (
            Vec3::from(file.position),
            Vec3::from(file.target),
            Vec3::from(file.up),
        );
        if (eye - target).length_squared() == 0.0 {
            return Err(format!(
                "{}: position {eye} is the target: nothing to look along",
                path.display()
            ));
        }
        if up.length_squared() == 0.0 {
            return Err(format!("{}: up must not be zero", path.display()));
        }
        if up.normalize().cross((target - eye).normalize()).length() < 1e-6 {
            return Err(format!(
                "{}: up {up} is along the line of sight from position {eye} to target {target}",
                path.display()
            ));
        }
        if !(1.0..=179.0).contains(&file.fov) {
            return Err(format!(
                "{}: fov {}: allowed 1 to 179 degrees",
                path.display(),
                file.fov
            ));
        }
        file.model_up()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(file)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_saved_camera_reads_back_as_the_same_view() {
        let b = Bounds::of([[-1.0, -2.0, -1.0], [3.0, 1.0, 2.0]]);
        let mut c = Camera::parse("-40,25").unwrap();
        c.pan = Vec3::new(0.2, -0.1, 0.3);
        c.fov_y_deg = 33.0;
        for up in [Up::PosY, Up::PosZ, Up::NegX] {
            let f = CameraFile::from_camera(&c, &b, 1.6, up);
            let back: CameraFile = toml::from_str(&f.to_toml()).unwrap();
            assert_eq!(back, f);
            let c2 = back.camera(&b, up).unwrap();
            let (v1, p1) = c.matrices(&b, 1.6);
            let (v2, p2) = c2.matrices(&b, 1.6);
            assert!(
                v1.abs_diff_eq(v2, 1e-4) && p1.abs_diff_eq(p2, 1e-4),
                "{up}: {v1} vs {v2}"
            );
        }
    }
}
