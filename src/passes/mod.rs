//! The render passes, in drawing order. Each file holds one pass: its pipeline state as
//! data and the commands it records, with the GL 3 calls it replaces.
//!
//! 1. [`outline`]: back faces as wide black lines (the report's outline render loop)
//! 2. [`model`]: the lit, cel-banded model (the report's model render loop), with the
//!    band-method lines
//! 3. [`lines`]: lines extracted per face in a compute shader, drawn as quads

pub mod lines;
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

/// The vertex streams; `locations` picks which attributes a pass's vertex shader reads.
/// Binding 0 is the report's 9-float vertex (0 position, 1 normal, 2 texture coordinate);
/// binding 1 the surface data of `gpu_mesh::SurfaceVertex` (3 smoothed normal, 4 first
/// principal direction, 5 principal curvatures, 6 curvature derivative).
/// GL: `glVertexAttribPointer(i, size, GL_FLOAT, GL_FALSE, stride, offset_i)` per attribute.
pub fn vertex_input(locations: &[u32]) -> VertexInput {
    use vk::Format as F;
    let table = [
        (0, F::R32G32B32_SFLOAT, mesh::vertex::POSITION_OFFSET),
        (0, F::R32G32B32_SFLOAT, mesh::vertex::NORMAL_OFFSET),
        (0, F::R32G32B32_SFLOAT, mesh::vertex::UVW_OFFSET),
        (1, F::R32G32B32_SFLOAT, 0),
        (1, F::R32G32B32_SFLOAT, 12),
        (1, F::R32G32_SFLOAT, 24),
        (1, F::R32G32B32A32_SFLOAT, 32),
    ];
    VertexInput {
        strides: vec![mesh::vertex::STRIDE, crate::gpu_mesh::SURFACE_STRIDE],
        attributes: locations
            .iter()
            .map(|&location| {
                let (binding, format, offset) = table[location as usize];
                VertexAttribute {
                    binding,
                    location,
                    format,
                    offset,
                }
            })
            .collect(),
    }
}
