//! The light: directional or point, in view space (it moves with the camera, so
//! `dir:0,0,-1` always lights the model head-on).

use glam::Vec3;
use serde::{Deserialize, Serialize};

/// Directional or point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LightKind {
    /// Parallel rays travelling along the vector (`"dir"` in style files).
    #[serde(rename = "dir")]
    Directional,
    /// Rays from a position (`"point"`).
    #[serde(rename = "point")]
    Point,
}

/// One light (a `[[lighting.lights]]` table in a style file).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Light {
    /// Directional or point.
    pub kind: LightKind,
    /// View space: the direction the light travels, or the light's position (model units,
    /// camera at the origin looking down −Z).
    pub vector: Vec3,
    /// Colour (linear RGB).
    pub color: Vec3,
    /// Multiplies the colour.
    pub intensity: f32,
}

impl Default for Light {
    fn default() -> Self {
        Self {
            kind: LightKind::Directional,
            vector: Vec3::new(0.45, -0.55, -1.0),
            color: Vec3::ONE,
            intensity: 0.85,
        }
    }
}

/// The largest light coordinate a style takes (model units; far past any model).
pub const MAX_COORDINATE: f32 = 1e6;

impl Light {
    /// Parses `dir:X,Y,Z` or `point:X,Y,Z`.
    pub fn parse(spec: &str) -> Result<Self, String> {
        let (kind, rest) = match spec.split_once(':') {
            Some(("dir", r)) => (LightKind::Directional, r),
            Some(("point", r)) => (LightKind::Point, r),
            _ => {
                return Err(format!(
                    "--light '{spec}': expected dir:X,Y,Z or point:X,Y,Z"
                ))
            }
        };
        let v: Vec<f32> = rest
            .split(',')
            .map(|s| s.trim().parse::<f32>().ok().filter(|f| f.is_finite()))
            .collect::<Option<_>>()
            .filter(|v: &Vec<f32>| v.len() == 3)
            .ok_or_else(|| format!("--light '{spec}': X,Y,Z must be three numbers"))?;
        let light = Self {
            kind,
            vector: Vec3::new(v[0], v[1], v[2]),
            ..Self::default()
        };
        light
            .check()
            .map_err(|e| format!("--light '{spec}': {e}"))?;
        Ok(light)
    }

    /// Checks the vector: finite, and a direction must have one (any non-zero length,
    /// as long as it can be normalised).
    pub fn check(&self) -> Result<(), String> {
        if !self.vector.is_finite() {
            return Err("every component must be a finite number".into());
        }
        if self.vector.abs().max_element() > MAX_COORDINATE {
            return Err(format!(
                "allowed -{MAX_COORDINATE:e} to {MAX_COORDINATE:e} per component"
            ));
        }
        if self.kind == LightKind::Directional && self.vector.normalize_or_zero() == Vec3::ZERO {
            return Err(if self.vector == Vec3::ZERO {
                "a direction cannot be zero".into()
            } else {
                "too short to give a direction".into()
            });
        }
        Ok(())
    }

    /// The uniform-block form: xyz and w = 0 (direction) or 1 (position).
    pub fn as_vec4(&self) -> [f32; 4] {
        match self.kind {
            LightKind::Directional => {
                let d = self.vector.normalize();
                [d.x, d.y, d.z, 0.0]
            }
            LightKind::Point => [self.vector.x, self.vector.y, self.vector.z, 1.0],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_both_kinds() {
        assert_eq!(
            Light::parse("dir:0,0,-1").unwrap().as_vec4(),
            [0.0, 0.0, -1.0, 0.0]
        );
        assert_eq!(
            Light::parse("point:1,2,3").unwrap().as_vec4(),
            [1.0, 2.0, 3.0, 1.0]
        );
        assert!(Light::parse("spot:1,2,3").is_err());
        assert!(Light::parse("dir:1,2").is_err());
        assert!(Light::parse("dir:0,0,0").is_err());
        // Any length that can be normalised is a direction.
        assert_eq!(
            Light::parse("dir:1e-7,0,0").unwrap().as_vec4(),
            [1.0, 0.0, 0.0, 0.0]
        );
    }
}
