//! `[bands]`: the cel bands.

use serde::{Deserialize, Serialize};

/// How lighting is quantised into bands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BandMode {
    /// `count` levels spread evenly from the clamp's low to its high value.
    Even,
    /// The report's formula, per channel: floor(c·n)/n.
    Report,
}

/// Cel bands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Bands {
    /// Number of bands, 0 = smooth (default 4).
    pub count: u32,
    /// `even` | `report` (default `even`).
    pub mode: BandMode,
    /// Smooth band edges over one pixel with `fwidth` (default true).
    pub antialias: bool,
}

impl Default for Bands {
    fn default() -> Self {
        Self {
            count: 4,
            mode: BandMode::Even,
            antialias: true,
        }
    }
}

impl Bands {
    /// Checks the section's ranges.
    pub fn check(&self) -> Result<(), String> {
        if self.count > 64 {
            return Err(format!(
                "bands.count = {}: allowed 0 (off) to 64",
                self.count
            ));
        }
        Ok(())
    }
}
