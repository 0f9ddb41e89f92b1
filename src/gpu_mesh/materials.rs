//! The part of a mesh on the GPU that changes with the style: one texture per material (or
//! `texture.file` for all, or a white texel), the texture palette, and a descriptor set per
//! draw range.
//!
//! GL equivalent: `glTexImage2D` + `glGenerateMipmap` per texture, bound with
//! `glBindTexture` per draw.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

use vk_core::descriptors::{DescriptorPool, DescriptorSetLayout, Write};
use vk_core::device::Device;
use vk_core::texture::{Sampler, Texture};
use vk_core::vk;

use crate::images::{decode_image, load_image, RgbaImage};
use crate::palette;
use crate::style::{PaletteMode, TextureStyle};
use crate::Result;

use super::DrawRange;

/// Material uploads so far in this process.
pub fn uploads() -> u64 {
    UPLOADS.load(std::sync::atomic::Ordering::Relaxed)
}

static UPLOADS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// Textures, palette and per-draw descriptor sets of one mesh for one texture style.
pub struct GpuMaterials {
    /// Draws, one per material.
    pub ranges: Vec<DrawRange>,
    /// The mesh's materials.
    pub materials: Vec<mesh::Material>,
    /// The texture palette (sRGB), empty when off.
    pub palette: Vec<[f32; 3]>,
    /// What they were made for.
    pub style: TextureStyle,
    // What the descriptor sets point at (each set holds its pool itself).
    _textures: Vec<Texture>,
    _sampler: Sampler,
}

/// The images a mesh's materials sample for one texture style, before any upload.
pub struct MaterialImages {
    /// The images; index 0 is a white texel (untextured materials).
    pub images: Vec<RgbaImage>,
    /// Per material, its image in `images`.
    pub material_image: Vec<usize>,
    /// The texture palette (sRGB), empty when off.
    pub palette: Vec<[f32; 3]>,
}

impl MaterialImages {
    /// Loads `mesh`'s textures (or `style.file` for every material), scales each to at
    /// most `max_side` pixels a side, and extracts the palette `style` asks for. A
    /// material texture that cannot be read is a warning and the diffuse colour; a
    /// replacement texture that cannot be read is an error. (The GL twin samples the same.)
    pub fn load(mesh: &mesh::Mesh, style: &TextureStyle, max_side: u32) -> Result<Self> {
        // Images, deduplicated by path; a white texel for untextured materials.
        let replacement = match &style.file {
            Some(p) => Some((p.clone(), load_image(p)?)),
            None => None,
        };
        let mut images: Vec<RgbaImage> = vec![RgbaImage {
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
        Ok(Self {
            images,
            material_image,
            palette,
        })
    }
}

impl GpuMaterials {
    /// Loads `mesh`'s textures (or `style.file` for every material) and extracts the
    /// palette `style` asks for. A material texture that cannot be read is a warning and
    /// the diffuse colour; a replacement texture that cannot be read is an error.
    pub fn upload(device: &Arc<Device>, mesh: &mesh::Mesh, style: &TextureStyle) -> Result<Self> {
        let MaterialImages {
            images,
            material_image,
            palette,
        } = MaterialImages::load(mesh, style, device.info().max_image_dimension_2d)?;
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
            let set = pool.allocate(
                &format!("material set: {}", mesh.materials[r.material].name),
                &set_layout,
                &[(0, Write::ImageSampler(&textures[image], &sampler))],
            )?;
            ranges.push(DrawRange {
                first: r.first,
                count: r.count,
                material: r.material,
                textured: image != 0,
                set,
            });
        }
        UPLOADS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        Ok(Self {
            ranges,
            materials: mesh.materials.clone(),
            palette,
            style: style.clone(),
            _textures: textures,
            _sampler: sampler,
        })
    }
}

/// The layout of the material set: the texture (binding 0, fragment stage).
pub fn material_set_layout(device: &Arc<Device>) -> crate::Result<DescriptorSetLayout> {
    Ok(DescriptorSetLayout::new(
        device,
        "set 1: material texture",
        &[vk::DescriptorSetLayoutBinding::default()
            .binding(0)
            .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
            .descriptor_count(1)
            .stage_flags(vk::ShaderStageFlags::FRAGMENT)],
    )?)
}
