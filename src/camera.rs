//! The orbit camera: yaw and pitch about the model's centre, at a distance that frames
//! its bounding sphere unless one is given.
//!
//! GL equivalent: `gluLookAt` + `gluPerspective`. The projection maps depth to [0, 1]
//! (Vulkan's clip volume, not GL's [−1, 1]); +Y stays up because the viewport is flipped
//! (see `Recorder::set_viewport_gl`).

use glam::{Mat4, Vec3};
use mesh::Bounds;

/// Margin by which a fitted camera's view exceeds the bounding sphere.
pub const FIT_MARGIN: f32 = 1.05;

/// Where the camera is, relative to the model's bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Degrees about +Y; 0 puts the camera on the +Z side of the centre.
    pub yaw_deg: f32,
    /// Degrees above the XZ plane (toward +Y).
    pub pitch_deg: f32,
    /// Distance from the bounds' centre in model units; `None` fits the bounds.
    pub distance: Option<f32>,
    /// Vertical field of view in degrees.
    pub fov_y_deg: f32,
    /// Offset of the orbit centre from the bounds' centre, in model units (panning).
    pub pan: Vec3,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            yaw_deg: 25.0,
            pitch_deg: 15.0,
            distance: None,
            fov_y_deg: 40.0,
            pan: Vec3::ZERO,
        }
    }
}

impl Camera {
    /// Parses `YAW,PITCH[,DIST]` (degrees, model units).
    pub fn parse(spec: &str) -> Result<Self, String> {
        let parts: Vec<&str> = spec.split(',').map(str::trim).collect();
        if !(2..=3).contains(&parts.len()) {
            return Err(format!("--camera '{spec}': expected YAW,PITCH[,DIST]"));
        }
        let num = |s: &str, what: &str| {
            s.parse::<f32>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("--camera '{spec}': {what} '{s}' is not a number"))
        };
        let yaw = num(parts[0], "yaw")?;
        let pitch = num(parts[1], "pitch")?;
        if pitch.abs() > 90.0 {
            return Err(format!(
                "--camera '{spec}': pitch must be between -90 and 90 degrees"
            ));
        }
        let distance = match parts.get(2) {
            Some(d) => {
                let d = num(d, "distance")?;
                if d <= 0.0 {
                    return Err(format!("--camera '{spec}': distance must be positive"));
                }
                Some(d)
            }
            None => None,
        };
        Ok(Self {
            yaw_deg: yaw,
            pitch_deg: pitch,
            distance,
            ..Self::default()
        })
    }

    /// Distance at which the bounding sphere fits both fields of view, with [`FIT_MARGIN`].
    pub fn fit_distance(&self, bounds: &Bounds, aspect: f32) -> f32 {
        let half_y = (self.fov_y_deg.to_radians() / 2.0).max(1e-3);
        let half_x = (half_y.tan() * aspect).atan();
        let half = half_y.min(half_x);
        bounds.radius() * FIT_MARGIN / half.sin()
    }

    /// The distance used: given or fitted.
    pub fn distance_for(&self, bounds: &Bounds, aspect: f32) -> f32 {
        self.distance
            .unwrap_or_else(|| self.fit_distance(bounds, aspect))
    }

    /// The point the camera orbits.
    pub fn target(&self, bounds: &Bounds) -> Vec3 {
        bounds.center() + self.pan
    }

    /// Unit vector from the target toward the eye.
    pub fn direction(&self) -> Vec3 {
        let (yaw, pitch) = (self.yaw_deg.to_radians(), self.pitch_deg.to_radians());
        Vec3::new(
            pitch.cos() * yaw.sin(),
            pitch.sin(),
            pitch.cos() * yaw.cos(),
        )
    }

    /// Eye position in model space.
    pub fn eye(&self, bounds: &Bounds, aspect: f32) -> Vec3 {
        self.target(bounds) + self.direction() * self.distance_for(bounds, aspect)
    }

    /// View and projection matrices for an image of `aspect` = width / height.
    ///
    /// Near and far planes hug the bounding sphere, for the depth precision the outline
    /// pass's depth bias depends on.
    pub fn matrices(&self, bounds: &Bounds, aspect: f32) -> (Mat4, Mat4) {
        let d = self.distance_for(bounds, aspect);
        let eye = self.eye(bounds, aspect);
        // Screen-up is +Y, except looking straight down or up, where it is the direction the
        // yaw faces (so `0,90` looks down with −Z at the top of the picture).
        let up = if self.direction().y.abs() > 0.9999 {
            let yaw = self.yaw_deg.to_radians();
            -Vec3::new(yaw.sin(), 0.0, yaw.cos()) * self.direction().y.signum()
        } else {
            Vec3::Y
        };
        let view = glam::camera::rh::view::look_at_mat4(eye, self.target(bounds), up);
        let r = bounds.radius() * 1.2 + self.pan.length();
        let near = (d - r).max(d * 1e-3).max(r * 1e-3);
        let far = d + r;
        // Depth [0, 1] with +Y up (the "directx" convention in glam's naming); the negative
        // viewport height does the Y flip Vulkan's window coordinates need.
        let proj = glam::camera::rh::proj::directx::perspective(
            self.fov_y_deg.to_radians(),
            aspect,
            near,
            far,
        );
        (view, proj)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_yaw_and_pitch_looks_down_minus_z() {
        let b = Bounds::of([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]]);
        let c = Camera::parse("0,0,5").unwrap();
        assert!((c.eye(&b, 1.0) - Vec3::new(0.0, 0.0, 5.0)).length() < 1e-5);
        let c = Camera::parse("90,0,5").unwrap();
        assert!((c.eye(&b, 1.0) - Vec3::new(5.0, 0.0, 0.0)).length() < 1e-5);
        let c = Camera::parse("0,30,2").unwrap();
        assert!(c.eye(&b, 1.0).y > 0.99);
    }

    #[test]
    fn bad_camera_specs_are_errors() {
        assert!(Camera::parse("10").is_err());
        assert!(Camera::parse("a,b").is_err());
        assert!(Camera::parse("0,91").is_err());
        let b = Bounds::of([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]]);
        let (view, _) = Camera::parse("0,90,5").unwrap().matrices(&b, 1.0);
        assert!(view.is_finite(), "looking straight down works");
        assert!(Camera::parse("0,0,-1").is_err());
    }
}
