//! The render passes, in drawing order. Each module owns its pass: the pipelines (built
//! lazily, one per variant the styles drawn so far need), their state as data, and the
//! commands the pass records, with the GL 3 calls it replaces. The renderer
//! (`renderer.rs`) only orders them.
//!
//! 1. [`lines`] (extraction): a compute pass finds the line segments; on one sample it runs
//!    after the model pass, in a pause in rendering (before rendering with more samples)
//! 2. [`model`]: the lit, cel-banded model (the report's model render loop), with the
//!    band-method lines
//! 3. [`outline`]: back faces as wide black lines (the report's outline render loop), drawn
//!    after the model so that hidden outline fragments fail the depth test before shading
//! 4. [`lines`] (drawing): the extracted segments as quads

pub mod append;
pub mod floor;
pub mod layouts;
pub mod lines;
pub mod model;
pub mod outline;

use std::sync::Arc;

use vk_core::descriptors::{DescriptorSet, Write};
use vk_core::device::Device;
use vk_core::pipeline::{VertexAttribute, VertexInput};
use vk_core::vk;

pub use layouts::Layouts;

/// A descriptor set of the line layout for `mesh`: its vertices, surface stream and
/// indices, `outputs` (the segment list, its header, the per-face offsets) and the face
/// adjacency, at bindings 0–6 as `glsl/line_buffers.glsl` declares them.
pub fn mesh_set(
    cx: &PassContext<'_>,
    mesh: &crate::gpu_mesh::GpuMesh,
    outputs: [&vk_core::buffer::Buffer; 4],
) -> crate::Result<DescriptorSet> {
    storage_set(
        cx,
        "line extraction set",
        &cx.layouts.line_set,
        &[
            &mesh.vertices,
            &mesh.surface,
            &mesh.indices,
            outputs[0],
            outputs[1],
            &mesh.adjacency,
            outputs[2],
            &mesh.face_materials,
            outputs[3],
        ],
    )
}

/// A descriptor set of `layout` with `buffers` as storage buffers at bindings 0, 1, … (from
/// a pool of its own, which the set holds).
pub fn storage_set(
    cx: &PassContext<'_>,
    name: &str,
    layout: &vk_core::descriptors::DescriptorSetLayout,
    buffers: &[&vk_core::buffer::Buffer],
) -> crate::Result<DescriptorSet> {
    let pool = vk_core::descriptors::DescriptorPool::new(
        cx.device,
        1,
        &[vk::DescriptorPoolSize {
            ty: vk::DescriptorType::STORAGE_BUFFER,
            descriptor_count: buffers.len() as u32,
        }],
    )?;
    let writes: Vec<(u32, Write<'_>)> = buffers
        .iter()
        .enumerate()
        .map(|(b, buf)| (b as u32, Write::Storage(buf)))
        .collect();
    Ok(pool.allocate(name, layout, &writes)?)
}

/// `slot`'s value, made by `make` first when it has none: std's `get_or_insert_with` for a
/// `make` that can fail (a pipeline or a buffer, built the first time a frame needs it).
pub(crate) fn built<T, E>(
    slot: &mut Option<T>,
    make: impl FnOnce() -> Result<T, E>,
) -> Result<&mut T, E> {
    if slot.is_none() {
        *slot = Some(make()?);
    }
    Ok(slot.get_or_insert_with(|| unreachable!("filled above")))
}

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

/// What a pass needs to build its pipelines.
#[derive(Clone, Copy)]
pub struct PassContext<'a> {
    /// The device.
    pub device: &'a Arc<Device>,
    /// The shared set and pipeline layouts.
    pub layouts: &'a Layouts,
    /// The target's formats and samples.
    pub target: TargetFormat,
}

/// The vertex streams; `locations` picks which attributes a pass's vertex shader reads.
/// Binding 0 is the report's 9-float vertex (0 position, 1 normal, 2 texture coordinate);
/// binding 1 the surface data of `gpu_mesh::SurfaceVertex` (3 smoothed normal, 4 first
/// principal direction, 5 principal curvatures, 6 curvature derivative).
/// GL: `glVertexAttribPointer(i, size, GL_FLOAT, GL_FALSE, stride, offset_i)` per attribute.
pub fn vertex_input(locations: &[u32]) -> VertexInput {
    use crate::gpu_mesh::geometry::SURFACE_OFFSETS;
    use vk::Format as F;
    let table = [
        (0, F::R32G32B32_SFLOAT, mesh::vertex::POSITION_OFFSET),
        (0, F::R32G32B32_SFLOAT, mesh::vertex::NORMAL_OFFSET),
        (0, F::R32G32B32_SFLOAT, mesh::vertex::UVW_OFFSET),
        (1, F::R32G32B32_SFLOAT, SURFACE_OFFSETS[0]),
        (1, F::R32G32B32_SFLOAT, SURFACE_OFFSETS[1]),
        (1, F::R32G32_SFLOAT, SURFACE_OFFSETS[2]),
        (1, F::R32G32B32A32_SFLOAT, SURFACE_OFFSETS[3]),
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
