//! The interleaved vertex: 9 floats, as in the report ("a strided array of nine floating
//! point values per vertex": position 3, normal 3, texture coordinate 3).

use std::mem::{offset_of, size_of};

/// Floats per vertex.
pub const FLOATS_PER_VERTEX: usize = size_of::<Vertex>() / size_of::<f32>();
/// Bytes per vertex (the vertex buffer stride): the struct's own size.
pub const STRIDE: u32 = size_of::<Vertex>() as u32;
/// Byte offset of the position.
pub const POSITION_OFFSET: u32 = offset_of!(Vertex, position) as u32;
/// Byte offset of the normal.
pub const NORMAL_OFFSET: u32 = offset_of!(Vertex, normal) as u32;
/// Byte offset of the texture coordinate (u, v, w; w is 0 for 2-D coordinates).
pub const UVW_OFFSET: u32 = offset_of!(Vertex, uvw) as u32;

// The report's layout: 9 floats, position, normal, texture coordinate, no padding.
const _: () = assert!(FLOATS_PER_VERTEX == 9 && STRIDE == 36);
const _: () = assert!(POSITION_OFFSET == 0 && NORMAL_OFFSET == 12 && UVW_OFFSET == 24);

/// One vertex. `#[repr(C)]` so a slice of them is the vertex buffer's bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    /// Object-space position.
    pub position: [f32; 3],
    /// Unit normal.
    pub normal: [f32; 3],
    /// Texture coordinate as in the file (OBJ's v axis points up).
    pub uvw: [f32; 3],
}

impl Vertex {
    /// The 9 floats in buffer order.
    pub fn to_floats(&self) -> [f32; FLOATS_PER_VERTEX] {
        let [px, py, pz] = self.position;
        let [nx, ny, nz] = self.normal;
        let [u, v, w] = self.uvw;
        [px, py, pz, nx, ny, nz, u, v, w]
    }
}

/// The vertex buffer's bytes: 36 per vertex, f32s in [`Vertex`] order (the slice itself,
/// no copy).
pub fn as_bytes(vertices: &[Vertex]) -> &[u8] {
    bytemuck::cast_slice(vertices)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_is_nine_floats_in_order() {
        assert_eq!(std::mem::size_of::<Vertex>(), 36);
        assert_eq!(STRIDE, 36);
        let v = Vertex {
            position: [1.0, 2.0, 3.0],
            normal: [4.0, 5.0, 6.0],
            uvw: [7.0, 8.0, 9.0],
        };
        let one = [v];
        let bytes = as_bytes(&one);
        let floats: Vec<f32> = bytes
            .chunks(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect();
        assert_eq!(floats, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        assert_eq!(std::mem::offset_of!(Vertex, normal) as u32, NORMAL_OFFSET);
        assert_eq!(std::mem::offset_of!(Vertex, uvw) as u32, UVW_OFFSET);
    }
}
