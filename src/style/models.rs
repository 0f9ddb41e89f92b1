//! The shading models' own sections: `[rim]` (Fresnel), `[gooch]`, `[tf2]` and `[mtoon]`.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::check::{color, range};
use super::color;

/// Most ramp stops.
pub const MAX_RAMP_STOPS: usize = 8;

/// View rim (Fresnel form), optionally masked by the light and biased upward (TF2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Rim {
    /// On (default false).
    pub enabled: bool,
    /// Colour added, linear RGB (default white).
    #[serde(deserialize_with = "color::rgb")]
    pub color: [f32; 3],
    /// `pow(saturate(1 − n·v + lift), power)`: power (default 4).
    pub power: f32,
    /// Lift (default 0).
    pub lift: f32,
    /// 0..1: how much the rim is limited to the lit side (default 0).
    pub light_mask: f32,
    /// 0..1: how much the rim is limited to upward-facing surfaces, TF2's (n·up) (default 0).
    pub up_bias: f32,
}

impl Default for Rim {
    fn default() -> Self {
        Self {
            enabled: false,
            color: [1.0; 3],
            power: 4.0,
            lift: 0.0,
            light_mask: 0.0,
            up_bias: 0.0,
        }
    }
}

/// Gooch cool-to-warm shading: k_cool = (0,0,b) + α·Kd, k_warm = (y,y,0) + β·Kd.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Gooch {
    /// b (default 0.4).
    pub blue: f32,
    /// y (default 0.4).
    pub yellow: f32,
    /// α (default 0.2).
    pub alpha: f32,
    /// β (default 0.6).
    pub beta: f32,
}

impl Default for Gooch {
    fn default() -> Self {
        Self {
            blue: 0.4,
            yellow: 0.4,
            alpha: 0.2,
            beta: 0.6,
        }
    }
}

/// One stop of a warp ramp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RampStop {
    /// Position on the ramp, 0..1.
    pub at: f32,
    /// Colour there, linear RGB.
    #[serde(deserialize_with = "color::rgb")]
    pub color: [f32; 3],
}

/// TF2: half-Lambert (α·n·l + β)^γ looked up in a warp ramp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Tf2 {
    /// α (default 0.5).
    pub alpha: f32,
    /// β (default 0.5).
    pub beta: f32,
    /// γ (default 1).
    pub gamma: f32,
    /// Ramp stops (2 to 8), used unless `ramp_image` is given.
    pub ramp: Vec<RampStop>,
    /// A ramp image: its middle row, left (dark) to right (lit), sampled into 8 stops.
    pub ramp_image: Option<PathBuf>,
}

impl Default for Tf2 {
    fn default() -> Self {
        Self {
            alpha: 0.5,
            beta: 0.5,
            gamma: 1.0,
            ramp: vec![
                RampStop {
                    at: 0.0,
                    color: [0.18, 0.16, 0.2],
                },
                RampStop {
                    at: 0.45,
                    color: [0.45, 0.33, 0.3],
                },
                RampStop {
                    at: 0.55,
                    color: [0.75, 0.7, 0.68],
                },
                RampStop {
                    at: 1.0,
                    color: [1.0, 1.0, 1.0],
                },
            ],
            ramp_image: None,
        }
    }
}

/// MToon's lit/shade pair.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Mtoon {
    /// Shade colour, multiplied by the base colour (default (0.55, 0.4, 0.55)).
    #[serde(deserialize_with = "color::rgb")]
    pub shade_color: [f32; 3],
    /// Shift of the shade boundary, −1..1 (default 0).
    pub shift: f32,
    /// Toony: 0 = soft Lambert, 1 = a hard edge (default 0.9).
    pub toony: f32,
}

impl Default for Mtoon {
    fn default() -> Self {
        Self {
            shade_color: [0.55, 0.4, 0.55],
            shift: 0.0,
            toony: 0.9,
        }
    }
}

impl Rim {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        color("rim.color", &self.color)?;
        range("rim.power", self.power, 0.01, 64.0)?;
        range("rim.lift", self.lift, -1.0, 1.0)?;
        range("rim.light_mask", self.light_mask, 0.0, 1.0)?;
        range("rim.up_bias", self.up_bias, 0.0, 1.0)
    }
}

impl Gooch {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        for (k, v) in [
            ("gooch.blue", self.blue),
            ("gooch.yellow", self.yellow),
            ("gooch.alpha", self.alpha),
            ("gooch.beta", self.beta),
        ] {
            range(k, v, 0.0, 1.0)?;
        }
        Ok(())
    }
}

impl Tf2 {
    /// Checks the section's ranges and the ramp's stops.
    pub fn check(&self) -> Result<(), String> {
        range("tf2.alpha", self.alpha, 0.0, 1.0)?;
        range("tf2.beta", self.beta, 0.0, 1.0)?;
        range("tf2.gamma", self.gamma, 0.1, 8.0)?;
        if self.ramp_image.is_none() && !(2..=MAX_RAMP_STOPS).contains(&self.ramp.len()) {
            return Err(format!(
                "tf2.ramp: {} stops; allowed 2 to {MAX_RAMP_STOPS}",
                self.ramp.len()
            ));
        }
        let mut last = -1.0;
        for (i, s) in self.ramp.iter().enumerate() {
            range(&format!("tf2.ramp[{i}].at"), s.at, 0.0, 1.0)?;
            if s.at < last {
                return Err(format!(
                    "tf2.ramp[{i}].at = {}: stops must be in increasing order",
                    s.at
                ));
            }
            last = s.at;
            color(&format!("tf2.ramp[{i}].color"), &s.color)?;
        }
        Ok(())
    }
}

impl Mtoon {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        color("mtoon.shade_color", &self.shade_color)?;
        range("mtoon.shift", self.shift, -1.0, 1.0)?;
        range("mtoon.toony", self.toony, 0.0, 1.0)
    }
}
