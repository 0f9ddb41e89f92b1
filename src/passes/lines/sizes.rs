//! The segment list's layout and size: its header (the indirect draw the extraction
//! fills), bytes per segment, and how many segments a mesh's list starts with and may grow to.

/// The segment list's header, `glsl/line_buffers.glsl`'s `Draw` block: the
/// `VkDrawIndirectCommand` the extraction fills (6 vertices, one instance per segment),
/// then its limits. `tests/uniform_layout.rs` checks it against the compiled SPIR-V.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LineHeader {
    /// Vertices per segment quad: 6.
    pub vertex_count: u32,
    /// Segments found (the shader counts past the end: the host reads it to grow).
    pub instance_count: u32,
    /// 0.
    pub first_vertex: u32,
    /// 0.
    pub first_instance: u32,
    /// Faces to test.
    pub face_count: u32,
    /// Segments the list holds.
    pub max_segments: u32,
}

/// Bytes per extracted segment: two vec4 (object-space end points with rtsc's fade).
pub const SEGMENT_BYTES: u64 = 32;

/// The most segments the list may hold: 4 per face, and no more than one storage-buffer
/// descriptor can cover on `device` (`maxStorageBufferRange`).
pub(super) fn max_segments(device: &vk_core::device::Device, triangles: usize) -> u32 {
    let by_device = device.info().max_storage_buffer_range as u64 / SEGMENT_BYTES;
    (4 * triangles.max(1) as u64)
        .min(by_device)
        .min(u32::MAX as u64) as u32
}

/// The first capacity of a mesh's segment buffer: contours and suggestive contours are
/// curves, so a view crosses about √faces of the faces; 64 √faces leaves room for noisy
/// meshes, and the buffer grows when a view needs more. At most 4 per face (the report's
/// method emits up to three contour edges and one suggestive segment per face).
pub fn initial_capacity(faces: u32) -> u32 {
    let estimate = (64.0 * (faces as f64).sqrt()) as u32;
    estimate.max(4096).min(4 * faces.max(1))
}
