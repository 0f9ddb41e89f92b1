//! The segment list's layout and size: its header (the indirect draw the extraction
//! fills), bytes per segment, and how many segments a mesh's list starts with and may grow to.

/// The segment list's header, `glsl/line_buffers.glsl`'s `Draw` block: the
/// `VkDrawIndirectCommand` the extraction fills (one instance, 6 vertices per segment),
/// then its limits. `tests/uniform_layout.rs` checks it against the compiled SPIR-V.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LineHeader {
    /// 6 per segment found ([`VERTICES_PER_SEGMENT`]; the shader counts past the end:
    /// the host reads it to grow).
    pub vertex_count: u32,
    /// 1.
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

/// Vertices drawn per segment (two triangles of a quad).
pub const VERTICES_PER_SEGMENT: u32 = 6;

/// One extracted segment as `glsl/line_buffers.glsl`'s `Segment` stores it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct SegmentData {
    /// One end, object space.
    pub a: [f32; 3],
    /// The line type ([`crate::style::LineKind`] order).
    pub kind: u32,
    /// The other end.
    pub b: [f32; 3],
    /// rtsc's fade at a and b, `packUnorm2x16`.
    pub alpha: u32,
}

impl SegmentData {
    /// The fade at each end, 0..1.
    pub fn alphas(&self) -> [f32; 2] {
        [
            (self.alpha & 0xffff) as f32 / 65535.0,
            (self.alpha >> 16) as f32 / 65535.0,
        ]
    }

    /// The line type, if the number is one.
    pub fn line_kind(&self) -> Option<crate::style::LineKind> {
        crate::style::LineKind::ALL.get(self.kind as usize).copied()
    }
}

/// Bytes per extracted segment (end points, type and fade: [`SegmentData`]).
pub const SEGMENT_BYTES: u64 = std::mem::size_of::<SegmentData>() as u64;

/// The most segments the list may hold: `per_face` (the most one face can emit,
/// `ExtractVariant::face_segments`) for every face, and no more than one storage-buffer
/// descriptor can cover on `device` (`maxStorageBufferRange`).
pub(super) fn max_segments(
    device: &vk_core::device::Device,
    triangles: usize,
    per_face: u32,
) -> u32 {
    let by_device = device.info().max_storage_buffer_range as u64 / SEGMENT_BYTES;
    (per_face.max(1) as u64 * triangles.max(1) as u64)
        .min(by_device)
        .min(u32::MAX as u64) as u32
}

/// The first capacity of a mesh's segment buffer: contours and suggestive contours are
/// curves, so a view crosses about √faces of the faces; 64 √faces leaves room for noisy
/// meshes, and the buffer grows when a view needs more. At most `per_face` per face
/// (`ExtractVariant::face_segments`).
pub fn initial_capacity(faces: u32, per_face: u32) -> u32 {
    let estimate = (64.0 * (faces as f64).sqrt()) as u32;
    estimate
        .max(4096)
        .min(per_face.max(1).saturating_mul(faces.max(1)))
}
