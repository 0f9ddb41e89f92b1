//! Which extraction pipeline a frame runs: the shader (rtsc's zero crossings or the
//! report's per-face test), the lines it looks for and the phase (count or write), as
//! specialization constants (`glsl/line_variant.glsl`).

use vk_core::pipeline::SpecConstant;

/// The extraction's phases (`PHASE` in `glsl/line_variant.glsl`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Count each face's segments (then `line_scan.comp` turns counts into offsets).
    Count = 0,
    /// Write each face's segments at its offset: the list in face order.
    Write = 1,
    /// One pass, appending with `atomicAdd`: fastest, in an order that depends on thread
    /// timing (the window uses it; pictures written to files do not).
    Append = 2,
}

/// Which extraction shader, and which lines it looks for (its specialization constants).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ExtractVariant {
    /// `report` (per-face n·v against the neighbours) or `segments` (exact zero crossings).
    pub report: bool,
    /// `CONTOURS`.
    pub contours: bool,
    /// `SUGGESTIVE`.
    pub suggestive: bool,
    /// `PHASE`: what the pipeline does with the segments it finds.
    pub phase: Phase,
}

impl ExtractVariant {
    /// The constants of `line_variant.glsl`.
    pub fn constants(&self) -> Vec<SpecConstant> {
        vec![
            SpecConstant {
                id: 0,
                name: "CONTOURS",
                value: self.contours as u32,
            },
            SpecConstant {
                id: 1,
                name: "SUGGESTIVE",
                value: self.suggestive as u32,
            },
            SpecConstant {
                id: 2,
                name: "PHASE",
                value: self.phase as u32,
            },
        ]
    }
}
