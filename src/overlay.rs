//! The viewer's panel, drawn into the frame: a user interface's textured, premultiplied
//! triangles with a scissor per clip rectangle (egui's output, converted by the viewer),
//! after the frame's passes and before the resolve, in the frame's own rendering scope.
//!
//! Length: one pass with its texture store and per-frame buffers; the GL table below and the
//! scissor's tests belong with it.
//!
//! | GL 3                                                  | Vulkan (this file)                             |
//! |-------------------------------------------------------|------------------------------------------------|
//! | `glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)` | blend `ONE`, `ONE_MINUS_SRC_ALPHA` (premultiplied "over") |
//! | `glDisable(GL_DEPTH_TEST)`, `glDisable(GL_CULL_FACE)` | `depthTestEnable = false`, `cullMode = NONE`   |
//! | `glEnable(GL_SCISSOR_TEST); glScissor(x, y, w, h)` per mesh | `vkCmdSetScissor` per mesh (from the top left: no flip) |
//! | `glBufferData(GL_STREAM_DRAW)` every frame            | a host-visible vertex and index buffer per frame in flight, grown when too small |
//! | `glTexImage2D` / `glTexSubImage2D` of the font atlas  | the whole texture uploaded again on a change (`Texture::single_level_rgba8`; changes are rare: new glyphs) |
//! | `glBindTexture` per mesh                              | one descriptor set per texture, bound per mesh |
//!
//! Hidden, the panel records nothing: [`OverlayPass::prepare`] is not called.

use std::collections::HashMap;
use std::sync::Arc;

use vk_core::buffer::Buffer;
use vk_core::descriptors::{DescriptorPool, DescriptorSet, DescriptorSetLayout, Write};
use vk_core::device::Device;
use vk_core::pipeline::{
    BlendEquation, BlendFactors, BlendState, DepthState, Pipeline, PipelineDesc, PipelineLayout,
    RasterState, VertexAttribute, VertexInput,
};
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::texture::{Sampler, Texture};
use vk_core::{vk, MemoryLocation};

use crate::passes::TargetFormat;
use crate::shaders;

/// One vertex as egui makes it (`epaint::Vertex`: position in points, texture coordinate,
/// sRGB-encoded premultiplied colour), 20 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct OverlayVertex {
    /// Points from the target's top left.
    pub pos: [f32; 2],
    /// Texture coordinate, 0 to 1.
    pub uv: [f32; 2],
    /// sRGB-encoded, premultiplied RGBA.
    pub color: [u8; 4],
}

/// One mesh to draw: its triangles, texture and clip rectangle.
pub struct OverlayMesh<'m> {
    /// Clip rectangle in points: min x, min y, max x, max y.
    pub clip: [f32; 4],
    /// The texture it samples ([`OverlayPass::set_texture`]'s id).
    pub texture: u64,
    /// Its vertices.
    pub vertices: &'m [OverlayVertex],
    /// Its triangles, indices into `vertices`.
    pub indices: &'m [u32],
}

/// A texture's pixels on the CPU (a partial update changes them), and on the device.
struct OverlayTexture {
    size: [u32; 2],
    pixels: Vec<u8>,
    gpu: Option<(Texture, DescriptorSet)>,
}

/// One frame in flight's vertices and indices.
#[derive(Default)]
struct SlotBuffers {
    vertices: Option<Buffer>,
    indices: Option<Buffer>,
}

/// The panel's pipeline, textures and per-frame buffers.
pub struct OverlayPass {
    device: Arc<Device>,
    layout: Arc<PipelineLayout>,
    set_layout: Arc<DescriptorSetLayout>,
    sampler: Sampler,
    vertex: ShaderModule,
    fragment: ShaderModule,
    pipeline: Option<Pipeline>,
    textures: HashMap<u64, OverlayTexture>,
    slots: Vec<SlotBuffers>,
    uploads: u64,
}

/// One draw of a prepared overlay.
struct Draw<'r> {
    set: &'r DescriptorSet,
    scissor: vk::Rect2D,
    first_index: u32,
    count: u32,
}

/// What the overlay records this frame, made by [`OverlayPass::prepare`].
pub struct PreparedOverlay<'r> {
    pipeline: &'r Pipeline,
    vertices: &'r Buffer,
    indices: &'r Buffer,
    draws: Vec<Draw<'r>>,
    size_points: [f32; 2],
    extent: vk::Extent2D,
}

/// The pipeline's state (GL: the blend, depth and cull calls in the table above).
pub fn pipeline_desc(target: TargetFormat) -> PipelineDesc {
    let premultiplied = BlendFactors {
        src: vk::BlendFactor::ONE,
        dst: vk::BlendFactor::ONE_MINUS_SRC_ALPHA,
        op: vk::BlendOp::ADD,
    };
    let attribute = |location, format, offset| VertexAttribute {
        binding: 0,
        location,
        format,
        offset,
    };
    PipelineDesc {
        name: "panel (egui overlay)".into(),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        vertex_input: VertexInput {
            strides: vec![std::mem::size_of::<OverlayVertex>() as u32],
            attributes: vec![
                attribute(0, vk::Format::R32G32_SFLOAT, 0),
                attribute(1, vk::Format::R32G32_SFLOAT, 8),
                attribute(2, vk::Format::R8G8B8A8_UNORM, 16),
            ],
        },
        raster: RasterState::FILL,
        depth: DepthState {
            test: false,
            write: false,
            compare: vk::CompareOp::ALWAYS,
        },
        stencil: None,
        blend: BlendState {
            equation: Some(BlendEquation {
                color: premultiplied,
                alpha: premultiplied,
            }),
            write_mask: vk::ColorComponentFlags::RGBA,
        },
        dynamic: vec![],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
        specialization: vec![],
    }
}

impl OverlayPass {
    /// The layouts, sampler and shaders, for `frames_in_flight` frames; the pipeline is
    /// built on the first frame (for that frame's target).
    pub fn new(device: &Arc<Device>, frames_in_flight: usize) -> crate::Result<Self> {
        let set_layout = Arc::new(DescriptorSetLayout::new(
            device,
            "panel set 0: texture",
            &[vk::DescriptorSetLayoutBinding::default()
                .binding(0)
                .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                .descriptor_count(1)
                .stage_flags(vk::ShaderStageFlags::FRAGMENT)],
        )?);
        let layout = PipelineLayout::new(
            device,
            "panel layout",
            &[&set_layout],
            &[vk::PushConstantRange::default()
                .stage_flags(vk::ShaderStageFlags::VERTEX)
                .offset(0)
                .size(8)],
        )?;
        Ok(Self {
            device: device.clone(),
            layout,
            set_layout,
            sampler: Sampler::clamped_linear(device, "panel sampler (bilinear, clamped)")?,
            vertex: ShaderModule::new(device, shaders::OVERLAY_VERT)?,
            fragment: ShaderModule::new(device, shaders::OVERLAY_FRAG)?,
            pipeline: None,
            textures: HashMap::new(),
            slots: (0..frames_in_flight)
                .map(|_| SlotBuffers::default())
                .collect(),
            uploads: 0,
        })
    }

    /// Sets texture `id` to `rgba` (sRGB-encoded, premultiplied, `size` pixels), or with
    /// `at`, the rectangle of that size at `at` in the existing texture. Uploaded on the
    /// next [`prepare`](Self::prepare).
    pub fn set_texture(
        &mut self,
        id: u64,
        at: Option<[u32; 2]>,
        size: [u32; 2],
        rgba: &[u8],
    ) -> Result<(), String> {
        let [w, h] = size;
        if rgba.len() != (w * h * 4) as usize {
            return Err(format!(
                "panel texture {id}: {w}x{h} with {} bytes",
                rgba.len()
            ));
        }
        match at {
            None => {
                self.textures.insert(
                    id,
                    OverlayTexture {
                        size,
                        pixels: rgba.to_vec(),
                        gpu: None,
                    },
                );
            }
            Some([x, y]) => {
                let t = self
                    .textures
                    .get_mut(&id)
                    .ok_or_else(|| format!("panel texture {id}: updated before it was set"))?;
                if x + w > t.size[0] || y + h > t.size[1] {
                    return Err(format!(
                        "panel texture {id}: {w}x{h} at ({x}, {y}) past its {}x{}",
                        t.size[0], t.size[1]
                    ));
                }
                let row = (t.size[0] * 4) as usize;
                for r in 0..h as usize {
                    let dst = (y as usize + r) * row + x as usize * 4;
                    let src = r * w as usize * 4;
                    t.pixels[dst..dst + w as usize * 4]
                        .copy_from_slice(&rgba[src..src + w as usize * 4]);
                }
                t.gpu = None;
            }
        }
        Ok(())
    }

    /// Forgets texture `id` (its device copy goes once no frame in flight uses it).
    pub fn free_texture(&mut self, id: u64) {
        self.textures.remove(&id);
    }

    /// Textures uploaded so far (whole ones; a hidden or unchanged panel uploads none).
    pub fn texture_uploads(&self) -> u64 {
        self.uploads
    }

    /// Uploads changed textures, writes `meshes` into frame `slot`'s buffers (the caller has
    /// waited for that slot's last frame) and returns what to record. `extent`: the target
    /// in pixels; `pixels_per_point`: egui's scale.
    pub fn prepare(
        &mut self,
        slot: usize,
        target: TargetFormat,
        extent: vk::Extent2D,
        pixels_per_point: f32,
        meshes: &[OverlayMesh<'_>],
    ) -> crate::Result<PreparedOverlay<'_>> {
        if self.pipeline.as_ref().is_some_and(|p| {
            p.desc().color_format != target.color
                || p.desc().samples != target.samples
                || p.desc().depth_format != target.depth
        }) {
            self.pipeline = None;
        }
        let (vertex, fragment, layout) = (&self.vertex, &self.fragment, &self.layout);
        crate::passes::built(&mut self.pipeline, || {
            Pipeline::new(
                &self.device,
                layout,
                &pipeline_desc(target),
                vertex,
                Some(fragment),
            )
        })?;
        for (id, t) in &mut self.textures {
            if t.gpu.is_none() {
                let texture =
                    Texture::single_level_rgba8(&self.device, t.size[0], t.size[1], &t.pixels)?;
                let pool = DescriptorPool::new(
                    &self.device,
                    1,
                    &[vk::DescriptorPoolSize::default()
                        .ty(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                        .descriptor_count(1)],
                )?;
                let set = pool.allocate(
                    &format!("panel texture {id}"),
                    &self.set_layout,
                    &[(0, Write::ImageSampler(&texture, &self.sampler))],
                )?;
                t.gpu = Some((texture, set));
                self.uploads += 1;
            }
        }
        // Every mesh's vertices one after the other, its indices offset to match.
        let vertex_count: usize = meshes.iter().map(|m| m.vertices.len()).sum();
        let index_count: usize = meshes.iter().map(|m| m.indices.len()).sum();
        let buffers = &mut self.slots[slot];
        let vertices = grown(
            &self.device,
            &mut buffers.vertices,
            "panel vertices",
            vertex_count * std::mem::size_of::<OverlayVertex>(),
            vk::BufferUsageFlags::VERTEX_BUFFER,
        )?;
        let mut ranges = Vec::with_capacity(meshes.len());
        let (mut v_at, mut i_at) = (0usize, 0usize);
        let mut all_indices = Vec::with_capacity(index_count);
        for m in meshes {
            vertices.write(
                v_at * std::mem::size_of::<OverlayVertex>(),
                bytemuck::cast_slice(m.vertices),
            )?;
            all_indices.extend(m.indices.iter().map(|&i| i + v_at as u32));
            ranges.push((i_at as u32, m.indices.len() as u32));
            v_at += m.vertices.len();
            i_at += m.indices.len();
        }
        let indices = grown(
            &self.device,
            &mut buffers.indices,
            "panel indices",
            index_count * 4,
            vk::BufferUsageFlags::INDEX_BUFFER,
        )?;
        indices.write(0, bytemuck::cast_slice(&all_indices))?;
        let buffers = &self.slots[slot];
        let mut draws = Vec::with_capacity(meshes.len());
        for (m, (first_index, count)) in meshes.iter().zip(ranges) {
            let Some((_, set)) = self.textures.get(&m.texture).and_then(|t| t.gpu.as_ref()) else {
                log::warn!(
                    "panel: a mesh samples texture {} that was never set",
                    m.texture
                );
                continue;
            };
            if let Some(scissor) = scissor(m.clip, pixels_per_point, extent) {
                if count > 0 {
                    draws.push(Draw {
                        set,
                        scissor,
                        first_index,
                        count,
                    });
                }
            }
        }
        Ok(PreparedOverlay {
            pipeline: self.pipeline.as_ref().expect("built above"),
            vertices: buffers.vertices.as_ref().expect("made above"),
            indices: buffers.indices.as_ref().expect("made above"),
            draws,
            size_points: [
                extent.width as f32 / pixels_per_point,
                extent.height as f32 / pixels_per_point,
            ],
            extent,
        })
    }
}

/// `slot`'s buffer, made again (twice as big as asked, at least 64 KiB) when smaller than
/// `bytes`.
fn grown<'s>(
    device: &Arc<Device>,
    slot: &'s mut Option<Buffer>,
    name: &str,
    bytes: usize,
    usage: vk::BufferUsageFlags,
) -> crate::Result<&'s mut Buffer> {
    if slot.as_ref().is_none_or(|b| (b.size() as usize) < bytes) {
        *slot = Some(Buffer::new(
            device,
            name,
            (bytes * 2).max(64 << 10) as u64,
            usage,
            MemoryLocation::CpuToGpu,
        )?);
    }
    Ok(slot.as_mut().expect("made above"))
}

/// A clip rectangle in points as a scissor in pixels inside `extent` (None if empty).
pub fn scissor(clip: [f32; 4], pixels_per_point: f32, extent: vk::Extent2D) -> Option<vk::Rect2D> {
    let px = |v: f32, max: u32| ((v * pixels_per_point).round().max(0.0) as u32).min(max);
    let (x0, y0) = (px(clip[0], extent.width), px(clip[1], extent.height));
    let (x1, y1) = (px(clip[2], extent.width), px(clip[3], extent.height));
    (x1 > x0 && y1 > y0).then(|| vk::Rect2D {
        offset: vk::Offset2D {
            x: x0 as i32,
            y: y0 as i32,
        },
        extent: vk::Extent2D {
            width: x1 - x0,
            height: y1 - y0,
        },
    })
}

impl PreparedOverlay<'_> {
    /// Records the panel's draws into the frame's rendering scope.
    pub fn record<'a>(&'a self, rec: &Recorder<'a>) {
        if self.draws.is_empty() {
            return;
        }
        rec.section("panel");
        rec.bind_pipeline(self.pipeline);
        rec.set_viewport_gl(self.extent);
        rec.bind_vertex_buffers(&[self.vertices]);
        rec.bind_index_buffer(self.indices);
        rec.push_constants(
            self.pipeline.layout(),
            vk::ShaderStageFlags::VERTEX,
            bytemuck::cast_slice(&self.size_points),
        );
        for d in &self.draws {
            rec.bind_descriptor_set(self.pipeline.layout(), 0, d.set);
            rec.set_scissor(d.scissor);
            rec.draw_indexed(d.count, d.first_index);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clip_rectangles_become_scissors_inside_the_target() {
        let extent = vk::Extent2D {
            width: 800,
            height: 600,
        };
        let s = scissor([10.0, 20.0, 110.0, 70.0], 2.0, extent).unwrap();
        assert_eq!((s.offset.x, s.offset.y), (20, 40));
        assert_eq!((s.extent.width, s.extent.height), (200, 100));
        // egui's "everything" clip: clamped to the target.
        let s = scissor([-1e9, -1e9, 1e9, 1e9], 1.0, extent).unwrap();
        assert_eq!((s.offset.x, s.extent.width, s.extent.height), (0, 800, 600));
        assert!(scissor([500.0, 0.0, 400.0, 10.0], 1.0, extent).is_none());
        assert!(scissor([900.0, 0.0, 1000.0, 10.0], 1.0, extent).is_none());
    }

    #[test]
    fn the_vertex_is_egui_s_layout() {
        assert_eq!(std::mem::size_of::<OverlayVertex>(), 20);
    }
}
