//! The render passes, in drawing order. Each file holds one pass: its pipeline state as
//! data and the commands it records, with the GL 3 calls it replaces.
//!
//! 1. [`outline`]: back faces as wide black lines (the report's outline render loop)
//! 2. [`model`]: the lit, cel-banded model (the report's model render loop)

pub mod model;
pub mod outline;

use vk_core::pipeline::{VertexAttribute, VertexInput};
use vk_core::vk;

/// Formats and sample count of the target the pipelines draw into.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TargetFormat {
    /// Colour attachment format.
    pub color: vk::Format,
    /// Depth attachment format.
    pub depth: vk::Format,
    /// MSAA samples.
    pub samples: vk::SampleCountFlags,
}

/// The 9-float vertex; `locations` picks which attributes a pass's vertex shader reads
/// (0 position, 1 normal, 2 texture coordinate).
/// GL: `glVertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, 36, offset_i)` per attribute.
pub fn vertex_input(locations: &[u32]) -> VertexInput {
    let offsets = [
        mesh::vertex::POSITION_OFFSET,
        mesh::vertex::NORMAL_OFFSET,
        mesh::vertex::UVW_OFFSET,
    ];
    VertexInput {
        stride: mesh::vertex::STRIDE,
        attributes: locations
            .iter()
            .map(|&location| VertexAttribute {
                location,
                format: vk::Format::R32G32B32_SFLOAT,
                offset: offsets[location as usize],
            })
            .collect(),
    }
}
