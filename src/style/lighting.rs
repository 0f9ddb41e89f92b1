//! `[lighting]` and `[terminator]`: the report's light terms (ambient, diffuse, specular,
//! the clamp of extreme values, the lights) and its terminator rim.

use serde::{Deserialize, Serialize};

use crate::light::Light;

use super::check::{color, range};
use super::color;

/// Most lights a style may have.
pub const MAX_LIGHTS: usize = 4;

/// Light terms of the Phong model, and the clamp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Lighting {
    /// Ambient light, linear RGB (default 0.2 grey).
    #[serde(deserialize_with = "color::rgb")]
    pub ambient: [f32; 3],
    /// Specular light colour (default 0.15 grey).
    #[serde(deserialize_with = "color::rgb")]
    pub specular: [f32; 3],
    /// Blinn-Phong exponent (default 0.5, the report's).
    pub shininess: f32,
    /// Use the MTL's `Ns` where a material has one (default false: the report used 0.5).
    pub material_shininess: bool,
    /// "Reduce extreme light and dark values": lighting is clamped into [low, high]
    /// before banding (default [0.15, 1.0]).
    pub clamp: [f32; 2],
    /// Lights; `--light` replaces the list (default: one directional light).
    pub lights: Vec<Light>,
}

impl Default for Lighting {
    fn default() -> Self {
        Self {
            ambient: [0.2; 3],
            specular: [0.15; 3],
            shininess: 0.5,
            material_shininess: false,
            clamp: [0.15, 1.0],
            lights: vec![Light::default()],
        }
    }
}

/// The report's rim: grey added where 0 < n·l < 0.16.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Terminator {
    /// On (default true).
    pub enabled: bool,
    /// Lower n·l bound, exclusive (default 0).
    pub low: f32,
    /// Upper n·l bound, exclusive (default 0.16).
    pub high: f32,
    /// Grey added (default 0.4).
    pub amount: f32,
}

impl Default for Terminator {
    fn default() -> Self {
        Self {
            enabled: true,
            low: 0.0,
            high: 0.16,
            amount: 0.4,
        }
    }
}

impl Lighting {
    /// Checks the section's ranges and lights.
    pub fn check(&self) -> Result<(), String> {
        let [lo, hi] = self.clamp;
        range("lighting.clamp[0]", lo, 0.0, 16.0)?;
        range("lighting.clamp[1]", hi, 0.0, 16.0)?;
        if lo >= hi {
            return Err(format!(
                "lighting.clamp = [{lo}, {hi}]: low must be below high"
            ));
        }
        color("lighting.ambient", &self.ambient)?;
        color("lighting.specular", &self.specular)?;
        range("lighting.shininess", self.shininess, 0.0, 10_000.0)?;
        if self.lights.is_empty() || self.lights.len() > MAX_LIGHTS {
            return Err(format!(
                "lighting.lights: {} lights; allowed 1 to {MAX_LIGHTS}",
                self.lights.len()
            ));
        }
        for (i, l) in self.lights.iter().enumerate() {
            l.check()
                .map_err(|e| format!("lighting.lights[{i}].vector = {}: {e}", l.vector))?;
            color(&format!("lighting.lights[{i}].color"), &l.color.to_array())?;
            range(
                &format!("lighting.lights[{i}].intensity"),
                l.intensity,
                0.0,
                100.0,
            )?;
        }
        Ok(())
    }
}

impl Terminator {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        range("terminator.low", self.low, -1.0, 1.0)?;
        range("terminator.high", self.high, -1.0, 1.0)?;
        range("terminator.amount", self.amount, 0.0, 4.0)
    }
}
