//! The model's up axis: models made Z-up (CAD, STL, Blender's OBJ export without its axis
//! conversion) are turned so that their up axis is toonvk's +Y, the axis the orbit camera
//! turns about and the top of a front view.

use glam::{Mat3, Vec3};

use crate::{Bounds, Mesh};

/// Which of the model's axes points up.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Up {
    /// +X.
    PosX,
    /// −X.
    NegX,
    /// +Y: toonvk's own (and OBJ's and glTF's usual) convention; nothing turns.
    #[default]
    PosY,
    /// −Y.
    NegY,
    /// +Z: CAD, STL, Blender.
    PosZ,
    /// −Z.
    NegZ,
}

impl std::str::FromStr for Up {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let t = s.trim().to_ascii_lowercase();
        let t = t.strip_prefix('+').unwrap_or(&t);
        Ok(match t {
            "x" => Up::PosX,
            "-x" => Up::NegX,
            "y" => Up::PosY,
            "-y" => Up::NegY,
            "z" => Up::PosZ,
            "-z" => Up::NegZ,
            _ => return Err(format!("'{s}': expected +X, -X, +Y, -Y, +Z or -Z")),
        })
    }
}

impl std::fmt::Display for Up {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Up::PosX => "+X",
            Up::NegX => "-X",
            Up::PosY => "+Y",
            Up::NegY => "-Y",
            Up::PosZ => "+Z",
            Up::NegZ => "-Z",
        })
    }
}

impl Up {
    /// The rotation that takes this axis to +Y. For +Z it is −90° about X: +Z goes up and
    /// −Y (the side a Z-up front view is seen from) comes toward +Z, toonvk's front.
    pub fn rotation(self) -> Mat3 {
        // Columns: where the model's X, Y and Z axes go.
        let (x, y, z) = match self {
            Up::PosY => (Vec3::X, Vec3::Y, Vec3::Z),
            Up::NegY => (-Vec3::X, -Vec3::Y, Vec3::Z),
            Up::PosZ => (Vec3::X, -Vec3::Z, Vec3::Y),
            Up::NegZ => (Vec3::X, Vec3::Z, -Vec3::Y),
            Up::PosX => (Vec3::Y, -Vec3::X, Vec3::Z),
            Up::NegX => (-Vec3::Y, Vec3::X, Vec3::Z),
        };
        Mat3::from_cols(x, y, z)
    }
}

impl Mesh {
    /// Turns the mesh so that `up` becomes +Y (positions and normals; a rotation, so
    /// windings and curvatures are kept).
    pub fn reorient(&mut self, up: Up) {
        if up == Up::PosY {
            return;
        }
        let r = up.rotation();
        for v in &mut self.vertices {
            v.position = (r * Vec3::from(v.position)).into();
            v.normal = (r * Vec3::from(v.normal)).into();
        }
        self.bounds = Bounds::of(
            self.indices
                .iter()
                .map(|&i| self.vertices[i as usize].position),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_up_axis_goes_to_plus_y_by_a_rotation() {
        for (up, axis) in [
            (Up::PosX, Vec3::X),
            (Up::NegX, -Vec3::X),
            (Up::PosY, Vec3::Y),
            (Up::NegY, -Vec3::Y),
            (Up::PosZ, Vec3::Z),
            (Up::NegZ, -Vec3::Z),
        ] {
            let r = up.rotation();
            assert!((r * axis - Vec3::Y).length() < 1e-6, "{up}");
            assert!((r.determinant() - 1.0).abs() < 1e-6, "{up} is a rotation");
            assert_eq!(up.to_string().parse::<Up>().unwrap(), up);
        }
        // Z-up: the front (−Y) faces toonvk's camera at +Z.
        assert!((Up::PosZ.rotation() * -Vec3::Y - Vec3::Z).length() < 1e-6);
        assert!("w".parse::<Up>().is_err());
    }
}
