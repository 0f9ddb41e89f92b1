//! A style: every shading and outline parameter of a picture. [`Style::report`] is the
//! report's look: Phong with its terminator rim, 4 cel bands and 5-pixel outlines.

use vk_core::pipeline::DepthBias;

/// The report's rim: grey added where 0 < n·l < 0.16 (it marks the light's terminator).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terminator {
    /// On or off.
    pub enabled: bool,
    /// Lower n·l bound (exclusive).
    pub low: f32,
    /// Upper n·l bound (exclusive).
    pub high: f32,
    /// Grey added to the lighting.
    pub amount: f32,
}

/// The outline pass: back faces drawn as wide lines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outline {
    /// On or off.
    pub enabled: bool,
    /// Line width in pixels.
    pub width_px: f32,
    /// Line colour (linear RGB) and alpha.
    pub color: [f32; 4],
    /// Depth bias pushing the lines behind the surface.
    pub depth_bias: DepthBias,
}

/// All parameters of a picture apart from camera and light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Cel bands; 0 turns banding off (smooth shading).
    pub bands: u32,
    /// Lighting is clamped into [low, high] before banding.
    pub clamp: [f32; 2],
    /// Ambient light (linear RGB).
    pub ambient: [f32; 3],
    /// Specular light colour (linear RGB).
    pub specular: [f32; 3],
    /// Blinn-Phong exponent (the report used 0.5 for every model).
    pub shininess: f32,
    /// The report's terminator rim.
    pub terminator: Terminator,
    /// The outline pass.
    pub outline: Outline,
    /// Background colour (linear RGB).
    pub background: [f32; 3],
}

impl Default for Style {
    fn default() -> Self {
        Self::report()
    }
}

impl Style {
    /// The report's look.
    pub fn report() -> Self {
        Self {
            bands: 4,
            clamp: [0.15, 1.0],
            ambient: [0.2, 0.2, 0.2],
            specular: [0.15, 0.15, 0.15],
            shininess: 0.5,
            terminator: Terminator {
                enabled: true,
                low: 0.0,
                high: 0.16,
                amount: 0.4,
            },
            outline: Outline {
                enabled: true,
                width_px: 5.0,
                color: [0.0, 0.0, 0.0, 1.0],
                depth_bias: DepthBias {
                    constant: 1.0,
                    slope: 1.0,
                    clamp: 0.0,
                },
            },
            background: [1.0, 1.0, 1.0],
        }
    }

    /// Checks ranges; the message names the parameter and what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        if self.bands > 64 {
            return Err(format!("bands = {}: allowed 0 (off) to 64", self.bands));
        }
        let [lo, hi] = self.clamp;
        if !(0.0..=16.0).contains(&lo) || !(0.0..=16.0).contains(&hi) || lo >= hi {
            return Err(format!("clamp = [{lo}, {hi}]: need 0 <= low < high <= 16"));
        }
        let w = self.outline.width_px;
        if !(w.is_finite() && (0.0..=255.0).contains(&w)) {
            return Err(format!("outline width = {w}: allowed 0 to 255 pixels"));
        }
        if !(self.shininess.is_finite() && self.shininess >= 0.0) {
            return Err(format!("shininess = {}: must be >= 0", self.shininess));
        }
        Ok(())
    }
}
