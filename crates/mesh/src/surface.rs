//! The surface stream: per vertex, the smoothed normal, the first principal direction, the
//! principal curvatures and the curvature derivative, as the line shaders read them
//! (vertex binding 1), and rtsc's feature size.

/// Bytes per vertex of the surface stream (binding 1): smoothed normal 3, first principal
/// direction 3, principal curvatures 2, curvature derivative 4 (floats): the struct's size.
pub const SURFACE_STRIDE: u32 = std::mem::size_of::<SurfaceVertex>() as u32;

/// Byte offsets of [`SurfaceVertex`]'s members: normal, first principal direction,
/// principal curvatures, curvature derivative (shader locations 3, 4, 5, 6).
pub const SURFACE_OFFSETS: [u32; 4] = [
    std::mem::offset_of!(SurfaceVertex, normal) as u32,
    std::mem::offset_of!(SurfaceVertex, pdir1) as u32,
    std::mem::offset_of!(SurfaceVertex, k) as u32,
    std::mem::offset_of!(SurfaceVertex, dcurv) as u32,
];

// No padding: 12 floats, in the order glsl/model.vert declares them.
const _: () = assert!(SURFACE_STRIDE == 48);

/// One vertex of the surface stream (binding 1), as the shaders read it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct SurfaceVertex {
    /// Smoothed normal (welded across hard edges).
    pub normal: [f32; 3],
    /// First principal direction.
    pub pdir1: [f32; 3],
    /// Principal curvatures k1, k2.
    pub k: [f32; 2],
    /// The curvature derivative tensor.
    pub dcurv: [f32; 4],
}

/// The surface stream of `mesh` (binding 1), for lines and the inverted hull, and the
/// feature size.
pub fn surface_stream(mesh: &crate::Mesh) -> (Vec<SurfaceVertex>, f32) {
    let c = crate::curvature::compute_with(&mesh.vertices, &mesh.indices, &mesh.feature_sample);
    let out = c
        .vertices
        .iter()
        .map(|v| SurfaceVertex {
            normal: v.normal.to_array(),
            pdir1: v.pdir1.to_array(),
            k: [v.k1, v.k2],
            dcurv: v.dcurv,
        })
        .collect();
    (out, c.feature_size)
}
