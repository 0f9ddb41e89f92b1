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
    /// The direction that is up on screen (`--camera-up`); +Y unless given. Looking along
    /// it, the yaw's own direction is up instead.
    pub up: Vec3,
}

/// The standard views (`--view`), as orbit angles: front looks down −Z from +Z, right
/// from +X, top down −Y with −Z at the top of the picture (after `--up`, the model's up
/// axis is +Y).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewPreset {
    /// From +Z.
    Front,
    /// From −Z.
    Back,
    /// From −X.
    Left,
    /// From +X.
    Right,
    /// From +Y, looking down.
    Top,
    /// From −Y, looking up.
    Bottom,
    /// Isometric: yaw 45°, pitch atan(1/√2) ≈ 35.26° (the cube's diagonal toward the eye).
    Iso,
}

impl ViewPreset {
    /// Every preset, with its name.
    pub const ALL: [(&'static str, ViewPreset); 7] = [
        ("front", ViewPreset::Front),
        ("back", ViewPreset::Back),
        ("left", ViewPreset::Left),
        ("right", ViewPreset::Right),
        ("top", ViewPreset::Top),
        ("bottom", ViewPreset::Bottom),
        ("iso", ViewPreset::Iso),
    ];

    /// Yaw and pitch in degrees.
    pub fn angles(self) -> (f32, f32) {
        match self {
            ViewPreset::Front => (0.0, 0.0),
            ViewPreset::Back => (180.0, 0.0),
            ViewPreset::Left => (-90.0, 0.0),
            ViewPreset::Right => (90.0, 0.0),
            ViewPreset::Top => (0.0, 90.0),
            ViewPreset::Bottom => (0.0, -90.0),
            ViewPreset::Iso => (45.0, (1.0f32 / 2.0f32.sqrt()).atan().to_degrees()),
        }
    }
}

impl std::str::FromStr for ViewPreset {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(s.trim()))
            .map(|&(_, v)| v)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|(n, _)| *n).collect();
                format!("unknown view '{s}'; allowed: {}", names.join(", "))
            })
    }
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            yaw_deg: 25.0,
            pitch_deg: 15.0,
            distance: None,
            fov_y_deg: 40.0,
            pan: Vec3::ZERO,
            up: Vec3::Y,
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

    /// A standard view at the fitting distance.
    pub fn preset(view: ViewPreset) -> Self {
        let (yaw_deg, pitch_deg) = view.angles();
        Self {
            yaw_deg,
            pitch_deg,
            ..Self::default()
        }
    }

    /// The camera at `eye` looking at `target` (the bounds' centre when `None`), with `up`
    /// up on screen: the same orbit camera, its angles and distance computed from the two
    /// points, so that the viewer can orbit on from it and `matrices` gives the look-at
    /// view. Errors when the eye is on the target or `up` is along the line of sight.
    pub fn look_at(
        eye: Vec3,
        target: Option<Vec3>,
        up: Vec3,
        bounds: &Bounds,
    ) -> Result<Self, String> {
        let target = target.unwrap_or_else(|| bounds.center());
        let offset = eye - target;
        let distance = offset.length();
        if !distance.is_finite() || distance <= bounds.radius() * 1e-6 {
            return Err(format!(
                "--camera-position {eye} is on the camera target {target}: nothing to look along"
            ));
        }
        let dir = offset / distance;
        let Some(up) = up.try_normalize() else {
            return Err("--camera-up: the up direction must not be zero".into());
        };
        if dir.cross(up).length() < 1e-4 {
            return Err(format!(
                "--camera-up {up} is along the line of sight from {eye} to {target}; give an up direction across it"
            ));
        }
        Ok(Self {
            yaw_deg: dir.x.atan2(dir.z).to_degrees(),
            pitch_deg: dir.y.clamp(-1.0, 1.0).asin().to_degrees(),
            distance: Some(distance),
            pan: target - bounds.center(),
            up,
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
        // Screen-up is `up` (+Y), except looking straight along it, where it is the
        // direction the yaw faces (so `0,90` looks down with −Z at the top of the picture).
        let along = self.direction().dot(self.up);
        let up = if self.direction().cross(self.up).length() < 1e-4 {
            let yaw = self.yaw_deg.to_radians();
            -Vec3::new(yaw.sin(), 0.0, yaw.cos()) * along.signum()
        } else {
            self.up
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
    fn look_at_is_the_orbit_camera_it_names() {
        let b = Bounds::of([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]]);
        let orbit = Camera::parse("30,20,6").unwrap();
        let eye = orbit.eye(&b, 1.5);
        let look = Camera::look_at(eye, None, Vec3::Y, &b).unwrap();
        let (v1, p1) = orbit.matrices(&b, 1.5);
        let (v2, p2) = look.matrices(&b, 1.5);
        assert!(
            v1.abs_diff_eq(v2, 1e-5) && p1.abs_diff_eq(p2, 1e-5),
            "{v1} {v2}"
        );
        // Top view: looking down, -Z at the top.
        let top = Camera::preset(ViewPreset::Top);
        let (v, _) = top.matrices(&b, 1.0);
        assert!((v.transform_vector3(-Vec3::Z) - Vec3::Y).length() < 1e-5);
        assert!(Camera::look_at(Vec3::ZERO, None, Vec3::Y, &b).is_err());
        assert!(Camera::look_at(Vec3::Y * 5.0, None, Vec3::Y, &b).is_err());
        assert!("Iso".parse::<ViewPreset>().is_ok() && "diagonal".parse::<ViewPreset>().is_err());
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
