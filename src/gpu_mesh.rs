//! A mesh on the GPU: vertex and index buffers, one texture per material (or a white
//! texel), a descriptor set per material, and the texture palette.
//!
//! GL equivalent: a VAO with `GL_ARRAY_BUFFER` and `GL_ELEMENT_ARRAY_BUFFER` filled once by
//! `glBufferData` (the report: "the buffer only ever has to be calculated once per model"),
//! and `glTexImage2D` + `glGenerateMipmap` per texture, bound with `glBindTexture` per draw.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use std::sync::atomic::{AtomicU64, Ordering};
use vk_core::buffer::Buffer;
use vk_core::descriptors::{DescriptorPool, DescriptorSetLayout};
use vk_core::device::Device;
use vk_core::texture::{Sampler, Texture};
use vk_core::vk;

use crate::palette;
use crate::passes::layouts::material_set_layout;
use crate::style::{PaletteMode, TextureStyle};
use crate::{Error, Result};

/// Bytes per vertex of the surface stream (binding 1): smoothed normal 3, first principal
/// direction 3, principal curvatures 2, curvature derivative 4 (floats).
pub const SURFACE_STRIDE: u32 = 12 * 4;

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
pub fn surface_stream(mesh: &mesh::Mesh) -> (Vec<SurfaceVertex>, f32) {
    let c = mesh::curvature::compute(&mesh.vertices, &mesh.indices);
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

/// For each face, the faces across its edges (corner k to k+1), −1 on a border or a
/// non-manifold edge; computed on welded positions so UV seams are not borders. Uses the
/// corners around each welded vertex ([`mesh::weld::Rings`]), no hash map.
pub fn face_adjacency(mesh: &mesh::Mesh) -> Vec<i32> {
    let welded = mesh::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
    let corner = |c: usize| welded.id[mesh.indices[c] as usize] as usize;
    let faces = mesh.indices.len() / 3;
    let corner_pos: Vec<u32> = mesh
        .indices
        .iter()
        .map(|&i| welded.id[i as usize])
        .collect();
    let rings = mesh::weld::Rings::new(&corner_pos, welded.count);
    // Scanning the faces around a vertex per edge is quadratic in the vertex's valence:
    // where one vertex has hundreds of faces (a fan's centre, a hostile file), sort the
    // edges instead.
    if rings.largest() > mesh::normals::MAX_RING {
        return adjacency_by_sorting(faces, corner);
    }
    let mut adjacency = vec![-1i32; 3 * faces];
    for f in 0..faces {
        for k in 0..3 {
            let (a, b) = (corner(3 * f + k), corner(3 * f + (k + 1) % 3));
            // The other faces around `a` that also have `b`: exactly one is a manifold edge.
            let mut found = None;
            let mut count = 0;
            for &o in rings.at(a) {
                let g = o as usize / 3;
                if g != f && (0..3).any(|l| corner(3 * g + l) == b) {
                    found = Some(g);
                    count += 1;
                }
            }
            if let (Some(g), 1) = (found, count) {
                adjacency[3 * f + k] = g as i32;
            }
        }
    }
    adjacency
}

/// [`face_adjacency`] by sorting all edges by their welded end points: O(n log n) whatever
/// the valences.
fn adjacency_by_sorting(faces: usize, corner: impl Fn(usize) -> usize) -> Vec<i32> {
    let mut edges: Vec<(u32, u32, u32)> = (0..3 * faces)
        .map(|c| {
            let (a, b) = (corner(c), corner(c - c % 3 + (c + 1) % 3));
            (a.min(b) as u32, a.max(b) as u32, c as u32)
        })
        .collect();
    edges.sort_unstable();
    let mut adjacency = vec![-1i32; 3 * faces];
    let mut i = 0;
    while i < edges.len() {
        let mut j = i + 1;
        while j < edges.len() && edges[j].0 == edges[i].0 && edges[j].1 == edges[i].1 {
            j += 1;
        }
        // Exactly two corners on this edge, of different faces: a manifold edge.
        if j - i == 2 && edges[i].0 != edges[i].1 {
            let (c, d) = (edges[i].2 as usize, edges[i + 1].2 as usize);
            if c / 3 != d / 3 {
                adjacency[c] = (d / 3) as i32;
                adjacency[d] = (c / 3) as i32;
            }
        }
        i = j;
    }
    adjacency
}

/// One `vkCmdDrawIndexed` with its material.
#[derive(Clone, Copy, Debug)]
pub struct DrawRange {
    /// First index.
    pub first: u32,
    /// Index count.
    pub count: u32,
    /// Index into [`GpuMesh::materials`].
    pub material: usize,
    /// Whether the material has a texture.
    pub textured: bool,
    /// Set 1 for this draw.
    pub set: vk::DescriptorSet,
}

/// An RGBA8 image loaded from a file.
pub struct LoadedImage {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
    /// Pixels, rows top first.
    pub pixels: Vec<u8>,
}

/// Refuses a mesh whose storage buffers one descriptor could not cover on `device`
/// (`maxStorageBufferRange`, 128 MiB on lavapipe), naming the buffer and the limit.
fn check_buffer_limits(device: &Device, mesh: &mesh::Mesh) -> Result<()> {
    let limit = device.info().max_storage_buffer_range as u64;
    let faces = mesh.triangle_count() as u64;
    let vertices = mesh.vertices.len() as u64;
    for (name, bytes) in [
        (
            "vertex",
            vertices * std::mem::size_of::<mesh::Vertex>() as u64,
        ),
        ("surface", vertices * SURFACE_STRIDE as u64),
        ("index", faces * 12),
        ("adjacency", faces * 12),
    ] {
        if bytes > limit {
            return Err(Error::Invalid(format!(
                "{}: {} triangles and {} vertices need a {bytes}-byte {name} storage buffer, more than {}'s maxStorageBufferRange ({limit} bytes); use a smaller model",
                mesh.name,
                faces,
                vertices,
                device.info().name
            )));
        }
    }
    Ok(())
}

/// Largest width or height of an image toonvk decodes (the decoder refuses larger ones
/// before allocating); textures larger than the device allows are scaled down at upload.
pub const MAX_IMAGE_SIDE: u32 = 65_536;

/// Loads an image file as RGBA8: a regular file under the file-size cap
/// ([`mesh::files::read_file`]), decoded with the dimensions capped.
pub fn load_image(path: &Path) -> Result<LoadedImage> {
    let bytes =
        mesh::files::read_file(path, "image", mesh::files::file_limit()).map_err(Error::Mesh)?;
    decode_image(path, bytes)
}

/// Decodes an encoded image (PNG, JPEG, GIF) as RGBA8 with the dimensions capped; `path`
/// names it in errors (for an image inside a GLB, `model.glb#image0`).
pub fn decode_image(path: &Path, bytes: Vec<u8>) -> Result<LoadedImage> {
    let err = |message: String| Error::Image {
        path: path.display().to_string(),
        message,
    };
    let mut reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| err(format!("cannot read image: {e}")))?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIDE);
    limits.max_image_height = Some(MAX_IMAGE_SIDE);
    reader.limits(limits);
    let img = mesh::files::quietly(|| reader.decode())
        .map_err(|why| {
            err(format!(
                "cannot read image: the decoder failed on this file ({why})"
            ))
        })?
        .map_err(|e| err(format!("cannot read image: {e}")))?;
    let rgba = img.to_rgba8();
    Ok(LoadedImage {
        width: rgba.width(),
        height: rgba.height(),
        pixels: rgba.into_raw(),
    })
}

impl LoadedImage {
    /// The image scaled down (aspect kept) so that neither side exceeds `max`.
    pub fn fit(&self, max: u32) -> LoadedImage {
        let scale = max as f64 / self.width.max(self.height) as f64;
        let w = ((self.width as f64 * scale).floor() as u32).clamp(1, max);
        let h = ((self.height as f64 * scale).floor() as u32).clamp(1, max);
        let src = image::RgbaImage::from_raw(self.width, self.height, self.pixels.clone())
            .expect("width * height * 4 bytes");
        let out = image::imageops::resize(&src, w, h, image::imageops::FilterType::Triangle);
        LoadedImage {
            width: w,
            height: h,
            pixels: out.into_raw(),
        }
    }
}

/// Buffers, textures and draw ranges of one mesh.
pub struct GpuMesh {
    /// Interleaved 9-float vertices.
    pub vertices: Buffer,
    /// 32-bit indices.
    pub indices: Buffer,
    /// Surface stream: smoothed normals, principal directions, curvatures, derivatives.
    pub surface: Buffer,
    /// For each face, the faces across its three edges (−1: none), for the report's line
    /// method.
    pub adjacency: Buffer,
    /// Whether every edge has exactly two faces (no border, manifold): seen from outside,
    /// its back faces never show.
    pub closed: bool,
    /// rtsc's feature size (line thresholds are divided by its square).
    pub feature_size: f32,
    /// Unique in the process: passes that keep per-mesh state (the line buffers) tell
    /// meshes apart by it.
    pub uid: u64,
    /// Draws, one per material.
    pub ranges: Vec<DrawRange>,
    /// The mesh's materials.
    pub materials: Vec<mesh::Material>,
    /// The texture palette (sRGB), empty when off.
    pub palette: Vec<[f32; 3]>,
    /// Bounds, for the camera.
    pub bounds: mesh::Bounds,
    /// Triangles in total.
    pub triangles: usize,
    /// Where it came from.
    pub name: String,
    // Owned for the descriptor sets; dropped after them (the pool frees the sets).
    _pool: DescriptorPool,
    _set_layout: DescriptorSetLayout,
    _textures: Vec<Texture>,
    _sampler: Sampler,
}

impl GpuMesh {
    /// Uploads `mesh`, loading its textures (or `style.file` for every material) and
    /// extracting the palette `style` asks for. A material texture that cannot be read is a
    /// warning and the diffuse colour; a replacement texture that cannot be read is an error.
    pub fn upload(device: &Arc<Device>, mesh: &mesh::Mesh, style: &TextureStyle) -> Result<Self> {
        check_buffer_limits(device, mesh)?;
        let vertices = Buffer::with_data(
            device,
            "vertices",
            mesh::vertex::as_bytes(&mesh.vertices),
            vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        let indices = Buffer::with_data(
            device,
            "indices",
            bytemuck::cast_slice(&mesh.indices),
            vk::BufferUsageFlags::INDEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        let (surface_data, feature_size) = surface_stream(mesh);
        let surface = Buffer::with_data(
            device,
            "surface",
            bytemuck::cast_slice(&surface_data),
            vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;

        // Images, deduplicated by path; a white texel for untextured materials.
        let replacement = match &style.file {
            Some(p) => Some((p.clone(), load_image(p)?)),
            None => None,
        };
        let mut images: Vec<LoadedImage> = vec![LoadedImage {
            width: 1,
            height: 1,
            pixels: vec![255; 4],
        }];
        let mut by_path: HashMap<PathBuf, usize> = HashMap::new();
        if let Some((path, img)) = replacement {
            by_path.insert(path, 1);
            images.push(img);
        }
        let mut material_image = Vec::with_capacity(mesh.materials.len());
        for m in &mesh.materials {
            let path = match (&style.file, &m.diffuse_texture) {
                (Some(p), _) => Some(p.clone()),
                (None, Some(p)) => Some(p.clone()),
                (None, None) => None,
            };
            let index = match path {
                None => 0,
                Some(p) => match by_path.get(&p) {
                    Some(&i) => i,
                    // An image inside the model file (GLB) comes with its bytes.
                    None => match m
                        .texture_bytes
                        .as_ref()
                        .filter(|_| style.file.is_none())
                        .map_or_else(|| load_image(&p), |b| decode_image(&p, b.to_vec()))
                    {
                        Ok(img) => {
                            images.push(img);
                            by_path.insert(p, images.len() - 1);
                            images.len() - 1
                        }
                        Err(e) => {
                            log::warn!(
                                "{}: material '{}': {e}; using the diffuse colour",
                                mesh.name,
                                m.name
                            );
                            by_path.insert(p, 0);
                            0
                        }
                    },
                },
            };
            material_image.push(index);
        }

        let palette = match style.palette {
            PaletteMode::None => Vec::new(),
            PaletteMode::List => style.colors.clone(),
            mode => {
                let texels: Vec<[f32; 3]> = images[1..]
                    .iter()
                    .flat_map(|i| palette::sample_texels(&i.pixels))
                    .collect();
                if texels.is_empty() {
                    log::warn!(
                        "{}: palette requested but the model has no texture",
                        mesh.name
                    );
                    Vec::new()
                } else if mode == PaletteMode::Kmeans {
                    palette::kmeans(&texels, style.palette_size as usize, 20)
                } else {
                    palette::median_cut(&texels, style.palette_size as usize)
                }
            }
        };

        let max_side = device.info().max_image_dimension_2d;
        for (k, img) in images.iter_mut().enumerate() {
            if img.width > max_side || img.height > max_side {
                let name = by_path
                    .iter()
                    .find(|(_, &i)| i == k)
                    .map(|(p, _)| p.display().to_string())
                    .unwrap_or_default();
                let (w, h) = (img.width, img.height);
                *img = img.fit(max_side);
                log::warn!(
                    "{name}: {w}x{h} is larger than this device's maxImageDimension2D ({max_side}); scaled down to {}x{}",
                    img.width,
                    img.height
                );
            }
        }
        let textures = images
            .iter()
            .map(|i| Texture::from_rgba8(device, i.width, i.height, &i.pixels, true))
            .collect::<std::result::Result<Vec<_>, _>>()?;
        let sampler = Sampler::new(device, 16.0)?;
        let set_layout = material_set_layout(device)?;
        let n = mesh.ranges.len().max(1) as u32;
        let pool = DescriptorPool::new(
            device,
            n,
            &[vk::DescriptorPoolSize {
                ty: vk::DescriptorType::COMBINED_IMAGE_SAMPLER,
                descriptor_count: n,
            }],
        )?;
        let mut ranges = Vec::with_capacity(mesh.ranges.len());
        for r in &mesh.ranges {
            let image = material_image[r.material];
            let set = pool.allocate(&set_layout)?;
            pool.write_image_sampler(set, 0, textures[image].view(), sampler.raw());
            ranges.push(DrawRange {
                first: r.first,
                count: r.count,
                material: r.material,
                textured: image != 0,
                set,
            });
        }
        let adjacency_faces = face_adjacency(mesh);
        let closed = adjacency_faces.iter().all(|&g| g >= 0);
        let adjacency = Buffer::with_data(
            device,
            "adjacency",
            bytemuck::cast_slice(&adjacency_faces),
            vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        static NEXT_UID: AtomicU64 = AtomicU64::new(1);
        Ok(Self {
            vertices,
            indices,
            surface,
            adjacency,
            closed,
            feature_size,
            uid: NEXT_UID.fetch_add(1, Ordering::Relaxed),
            ranges,
            materials: mesh.materials.clone(),
            palette,
            bounds: mesh.bounds,
            triangles: mesh.triangle_count(),
            name: mesh.name.clone(),
            _pool: pool,
            _set_layout: set_layout,
            _textures: textures,
            _sampler: sampler,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sorting fallback (for high valences) gives the same neighbours as the
    /// compressed-row scan, also on a mesh with borders (a torus cut open is not needed:
    /// the report-style cube of 24 vertices has welded seams).
    #[test]
    fn both_adjacency_methods_agree() {
        for source in ["builtin:blob:5000", "builtin:cube", "builtin:torus:2000"] {
            let mesh = mesh::Mesh::load(source).unwrap();
            let welded = mesh::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
            let corner = |c: usize| welded.id[mesh.indices[c] as usize] as usize;
            assert_eq!(
                face_adjacency(&mesh),
                adjacency_by_sorting(mesh.triangle_count(), corner),
                "{source}"
            );
        }
    }

    /// Each neighbour shares the edge's two welded end points, and the relation is
    /// symmetric; a closed generated model has no border.
    #[test]
    fn adjacency_is_symmetric_and_shares_edges() {
        let mesh = mesh::Mesh::load("builtin:blob:5000").unwrap();
        let adj = face_adjacency(&mesh);
        let welded = mesh::weld::weld_positions(mesh.vertices.iter().map(|v| v.position));
        let corners = |f: usize| -> Vec<u32> {
            (0..3)
                .map(|k| welded.id[mesh.indices[3 * f + k] as usize])
                .collect()
        };
        for f in 0..mesh.triangle_count() {
            for k in 0..3 {
                let g = adj[3 * f + k];
                assert!(g >= 0, "face {f} edge {k} has no neighbour");
                let g = g as usize;
                assert!(adj[3 * g..3 * g + 3].contains(&(f as i32)));
                let (a, b) = (corners(f)[k], corners(f)[(k + 1) % 3]);
                assert!(corners(g).contains(&a) && corners(g).contains(&b));
            }
        }
    }
}
