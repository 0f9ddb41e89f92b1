//! Occlusion culling of the back-face lines: only the back faces whose wide lines can show
//! are drawn, and the picture is the one all of them give.
//!
//! Length: its five compute steps share one set of buffers, one recording and one
//! explanation of why the picture cannot change.
//!
//! The report's outline draws every back face as three 5-pixel lines. On a CPU rasterizer
//! that is the frame's most expensive pass, and it is paid per line, not per pixel
//! (lavapipe turns each triangle into lines and each line into a quad on the CPU): on the
//! cat, 5-pixel and 1-pixel lines cost the same. Yet the model is drawn first, and almost
//! every back-face line lies behind it, failing the depth test everywhere. Those are
//! found before drawing and left out:
//!
//! 1. the depth the model pass left is copied into a buffer (single-sample `D32_SFLOAT`);
//! 2. `glsl/outline_tiles.comp` takes the farthest depth of each 8×8 tile (two `vec4`
//!    loads a row where the width is a multiple of 4), then of each 8×8 block of tiles
//!    (two levels of a max-depth pyramid);
//! 3. `glsl/outline_cull.comp` drops each face that faces the eye (the pipeline culls
//!    those anyway) or whose lines' nearest possible depth is no nearer than the farthest
//!    depth under the box they can reach. The others are appended to an index buffer,
//!    which the outline pipeline draws with `vkCmdDrawIndexedIndirect`.
//!
//! 4. with `outline.each_edge_once` (the default), the face test also writes each kept back
//!    face's depth offset — the rasterizer's depth bias for that triangle, computed as
//!    lavapipe computes it for a float depth buffer: the slope factor times the larger of
//!    |∂z/∂x| and |∂z/∂y| in window coordinates, plus the constant factor times 2^(e − 23)
//!    for the exponent e of its largest depth — and `glsl/outline_edges.comp` lists each
//!    kept face's edges once: an edge two kept faces share goes to the one with the lower
//!    number, with the smaller of their two offsets. (The face test adds a face's own
//!    offset to the nearest depth its lines can have: each edge once, they are drawn with
//!    exactly that offset. A neighbour's smaller one comes with the neighbour, which is
//!    tested with its own.) `glsl/outline_edges.vert` draws them
//!    as line primitives, each end's window depth pushed back by the offset (Vulkan, like
//!    GL's `glPolygonOffset`, applies depth bias to polygons only). A line with the smaller
//!    offset passes the depth test wherever either face's copy would, and the lines are
//!    one colour: the same picture with about half the lines (51–55 % of the kept faces'
//!    edges on the test models; where a line's end is under no other line, lavapipe's
//!    line-primitive end rule may differ by a few pixels from a polygon-mode edge's: 3 of
//!    the holodeck's 36,864, docs/performance.md). A face with a corner behind the eye is still drawn as a
//!    face (its clipped polygon's offset is not computable here).
//! 5. under `outline.cull_min_faces`, with `each_edge_once`, only the face test (without
//!    the occlusion test: every back face in the image is kept) and the edge pass run,
//!    before the frame: no depth copy, no tiles, no pause in rendering
//!    ([`facing_applies`]).
//!
//! Why the picture is exactly the same: a dropped face's lines would have failed the depth
//! test (LESS) at every pixel, and the depth bias only pushes them further back (culling is
//! off for a negative bias), so they wrote nothing. The kept faces come in a different
//! order, but opaque lines of one colour tested LESS leave the same colour and the same
//! depth (the nearest) whatever their order. `tests/outlines.rs` compares the two pictures
//! pixel for pixel.
//!
//! | GL 3                                                      | Vulkan (this file)                            |
//! |-----------------------------------------------------------|-----------------------------------------------|
//! | `glReadPixels(GL_DEPTH_COMPONENT)` into a pixel-pack buffer | `vkCmdCopyImageToBuffer` (depth aspect)     |
//! | (no compute stage in GL 3; an occlusion query per object)   | `vkCmdDispatch` ×4 with barriers            |
//! | `glDrawElements` of every face                              | `vkCmdDrawIndexedIndirect` of the faces kept |
//! | `glPolygonOffset` on each face's three lines                | each shared edge once, `vkCmdDrawIndirect` of lines, the offset added in the vertex shader |

use vk_core::buffer::Buffer;
use vk_core::commands::ImageBarrier;
use vk_core::compute::ComputePipeline;
use vk_core::descriptors::DescriptorSet;
use vk_core::pipeline::SpecConstant;
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::target::TargetViews;
use vk_core::{vk, MemoryLocation};

use super::super::{PassContext, TargetFormat};
use crate::gpu_mesh::GpuMesh;
use crate::shaders;
use crate::style::Outline;

/// Pixels of the depth tiles and of the blocks of tiles (`glsl/outline_cull.glsl`).
const TILE: u32 = 8;

/// Bytes of the indirect command, the face count and the faces kept (`Draw` in
/// `outline_cull.glsl`).
const DRAW_BYTES: u64 = 28;

/// Bytes of the edges' `VkDrawIndirectCommand` (`EdgeDraw` in `outline_cull.glsl`).
const EDGE_DRAW_BYTES: u64 = 16;

/// Whether the back-face lines of `outline` are culled for a mesh of `faces` faces on
/// `target`: the style asks for it, the mesh has `outline.cull_min_faces` faces or more,
/// the bias only pushes lines back, and the depth can be copied out as floats
/// (single-sample `D32_SFLOAT`; a multisampled depth image cannot be copied, and GPUs,
/// which default to 4 samples, draw wide lines cheaply).
pub fn applies(outline: &Outline, target: TargetFormat, faces: usize) -> bool {
    faces >= outline.cull_min_faces as usize && facing_applies(outline, target)
}

/// Whether, below [`applies`]'s floor, the back faces' edges are still drawn once each
/// (`outline.each_edge_once`), found by facing alone before the frame (no depth copy, no
/// pause in rendering): the same conditions but the mesh's size.
pub fn facing_applies(outline: &Outline, target: TargetFormat) -> bool {
    outline.cull
        && outline.depth_bias_constant >= 0.0
        && outline.depth_bias_slope >= 0.0
        && target.samples == vk::SampleCountFlags::TYPE_1
        && target.depth == vk::Format::D32_SFLOAT
}

/// The culling's pipelines and, once prepared, the buffers for one mesh at one size.
pub struct OutlineCull {
    /// The tiles' farthest depth, read a float at a time, and in whole `vec4`s (rows that
    /// start on 16 bytes: a width that is a multiple of 4).
    tiles: [ComputePipeline; 2],
    blocks: ComputePipeline,
    /// The face test: for every kept face's lines, for each edge once, and for each edge
    /// once by facing alone (no depth).
    faces: [ComputePipeline; 3],
    edges: ComputePipeline,
    buffers: Option<CullBuffers>,
}

/// What the culling writes for one mesh at one target size.
struct CullBuffers {
    mesh: u64,
    extent: vk::Extent2D,
    faces: u32,
    depth: Buffer,
    _tiles: Buffer,
    _blocks: Buffer,
    kept: Buffer,
    draw: Buffer,
    _face_offsets: Buffer,
    _edges: Buffer,
    edge_draw: Buffer,
    set: DescriptorSet,
}

impl OutlineCull {
    /// Builds the compute pipelines.
    pub fn new(cx: &PassContext<'_>) -> crate::Result<Self> {
        let tiles_shader = ShaderModule::new(cx.device, shaders::OUTLINE_TILES_COMP)?;
        let faces_shader = ShaderModule::new(cx.device, shaders::OUTLINE_CULL_COMP)?;
        let edges_shader = ShaderModule::new(cx.device, shaders::OUTLINE_EDGES_COMP)?;
        let faces = |once: bool, occlusion: bool, name: &str| {
            ComputePipeline::new(
                cx.device,
                name,
                &cx.layouts.cull,
                &faces_shader,
                &[
                    SpecConstant {
                        id: 0,
                        name: "EACH_EDGE_ONCE",
                        value: once as u32,
                    },
                    SpecConstant {
                        id: 1,
                        name: "OCCLUSION",
                        value: occlusion as u32,
                    },
                ],
            )
        };
        let level = |level: u32, quads: bool, name: &str| {
            ComputePipeline::new(
                cx.device,
                name,
                &cx.layouts.cull,
                &tiles_shader,
                &[
                    SpecConstant {
                        id: 0,
                        name: "LEVEL",
                        value: level,
                    },
                    SpecConstant {
                        id: 1,
                        name: "ROWS_OF_VEC4",
                        value: quads as u32,
                    },
                ],
            )
        };
        Ok(Self {
            tiles: [
                level(1, false, "outline culling: farthest depth per 8x8 tile")?,
                level(
                    1,
                    true,
                    "outline culling: farthest depth per 8x8 tile, rows read as vec4",
                )?,
            ],
            blocks: level(2, false, "outline culling: farthest depth per 64x64 block")?,
            faces: [
                faces(false, true, "outline culling: faces whose lines can show")?,
                faces(
                    true,
                    true,
                    "outline culling: faces whose lines can show, with their depth offsets",
                )?,
                faces(
                    true,
                    false,
                    "outline culling: back faces in the image, with their depth offsets",
                )?,
            ],
            edges: ComputePipeline::new(
                cx.device,
                "outline culling: each kept back face's edges once",
                &cx.layouts.cull,
                &edges_shader,
                &[],
            )?,
            buffers: None,
        })
    }

    /// The compute pipelines, for printing.
    pub fn pipelines(&self) -> impl Iterator<Item = &ComputePipeline> {
        [
            &self.tiles[0],
            &self.tiles[1],
            &self.blocks,
            &self.faces[0],
            &self.faces[1],
            &self.faces[2],
            &self.edges,
        ]
        .into_iter()
    }

    /// Makes the buffers for `mesh` at `extent` unless they exist (a new mesh or a new
    /// size makes new ones; nothing is allocated per frame); returns what the frame
    /// records.
    pub fn prepare(
        &mut self,
        cx: &PassContext<'_>,
        mesh: &GpuMesh,
        extent: vk::Extent2D,
    ) -> crate::Result<PreparedCull<'_>> {
        let fits = |b: &CullBuffers| b.mesh == mesh.uid && b.extent == extent;
        if !self.buffers.as_ref().is_some_and(fits) {
            // The old ones go first (their Drop waits for frames in flight that use them).
            self.buffers = None;
            self.buffers = Some(CullBuffers::new(cx, mesh, extent)?);
        }
        let this = &*self;
        match &this.buffers {
            Some(buffers) => Ok(PreparedCull {
                cull: this,
                buffers,
            }),
            None => unreachable!("made above"),
        }
    }

    /// How many faces the last completed frame kept, of how many (None before any).
    pub fn kept_faces(&self) -> crate::Result<Option<(u32, u32)>> {
        let Some(b) = &self.buffers else {
            return Ok(None);
        };
        let bytes = b.draw.mapped()?;
        let kept = u32::from_le_bytes([bytes[24], bytes[25], bytes[26], bytes[27]]);
        Ok(Some((kept, b.faces)))
    }

    /// How many edges the last completed frame drew once each (None before any, or 0 if
    /// it drew faces).
    pub fn drawn_edges(&self) -> crate::Result<Option<u32>> {
        let Some(b) = &self.buffers else {
            return Ok(None);
        };
        let bytes = b.edge_draw.mapped()?;
        Ok(Some(
            u32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]) / 2,
        ))
    }
}

impl CullBuffers {
    fn new(cx: &PassContext<'_>, mesh: &GpuMesh, extent: vk::Extent2D) -> crate::Result<Self> {
        let floats = |n: u32| 4 * n as u64;
        let storage = vk::BufferUsageFlags::STORAGE_BUFFER;
        let gpu =
            |name, size, usage| Buffer::new(cx.device, name, size, usage, MemoryLocation::GpuOnly);
        let tiles_x = extent.width.div_ceil(TILE);
        let tiles_y = extent.height.div_ceil(TILE);
        let faces = mesh.triangles as u32;
        let depth = gpu(
            "outline culling depth",
            floats(extent.width * extent.height),
            storage | vk::BufferUsageFlags::TRANSFER_DST,
        )?;
        let tiles = gpu("outline culling tiles", floats(tiles_x * tiles_y), storage)?;
        let blocks = gpu(
            "outline culling blocks",
            floats(tiles_x.div_ceil(TILE) * tiles_y.div_ceil(TILE)),
            storage,
        )?;
        let kept = gpu(
            "outline culling kept faces",
            floats(3 * faces),
            storage | vk::BufferUsageFlags::INDEX_BUFFER,
        )?;
        // Host-visible: tests and the benchmark read how many faces were kept.
        let draw = Buffer::new(
            cx.device,
            "outline culling draw",
            DRAW_BYTES,
            storage | vk::BufferUsageFlags::INDIRECT_BUFFER | vk::BufferUsageFlags::TRANSFER_DST,
            MemoryLocation::GpuToCpu,
        )?;
        let face_offsets = gpu("outline culling face offsets", floats(faces), storage)?;
        // At most three edges per face, three words each.
        let edges = gpu("outline culling edges", floats(9 * faces), storage)?;
        let edge_draw = Buffer::new(
            cx.device,
            "outline culling edge draw",
            EDGE_DRAW_BYTES,
            storage | vk::BufferUsageFlags::INDIRECT_BUFFER | vk::BufferUsageFlags::TRANSFER_DST,
            MemoryLocation::GpuToCpu,
        )?;
        let set = super::super::storage_set(
            cx,
            "outline culling set",
            &cx.layouts.cull_set,
            &[
                &mesh.vertices,
                &mesh.indices,
                &depth,
                &tiles,
                &blocks,
                &kept,
                &draw,
                &face_offsets,
                &mesh.geometry.adjacency,
                &edges,
                &edge_draw,
            ],
        )?;
        Ok(CullBuffers {
            mesh: mesh.uid,
            extent,
            faces,
            depth,
            _tiles: tiles,
            _blocks: blocks,
            kept,
            draw,
            _face_offsets: face_offsets,
            _edges: edges,
            edge_draw,
            set,
        })
    }
}

/// What the culling records this frame, made by [`OutlineCull::prepare`]: its pipelines
/// and the buffers for this mesh and size.
pub struct PreparedCull<'r> {
    cull: &'r OutlineCull,
    buffers: &'r CullBuffers,
}

/// How the kept back faces are drawn.
#[derive(Clone, Copy, Debug)]
pub struct EdgesOnce {
    /// The depth bias's constant factor.
    pub constant: f32,
    /// Its slope factor.
    pub slope: f32,
    /// Faces are kept by the occlusion test (after the model pass), else by facing alone
    /// (before it).
    pub occlusion: bool,
}

impl PreparedCull<'_> {
    /// Records the culling, outside rendering, after the model pass stored its depth:
    /// the depth copied out, its two levels, the faces tested. `reach` is how far (pixels)
    /// a face's lines reach past its corners. Leaves the depth image in
    /// `DEPTH_ATTACHMENT_OPTIMAL` and the kept faces ready for [`OutlineCull::record_draw`].
    pub fn record<'a>(
        &'a self,
        rec: &Recorder<'a>,
        views: &TargetViews<'a>,
        frame_set: &'a DescriptorSet,
        layouts: &'a crate::passes::Layouts,
        reach: f32,
        once: Option<EdgesOnce>,
    ) {
        let (b, c) = (self.buffers, self.cull);
        rec.section("outline culling");
        // The previous frame's culling and draw may still read these buffers (one set of
        // buffers serves every frame in flight): they finish before this frame writes.
        rec.memory_barrier(
            vk::PipelineStageFlags2::COMPUTE_SHADER
                | vk::PipelineStageFlags2::DRAW_INDIRECT
                | vk::PipelineStageFlags2::INDEX_INPUT,
            vk::AccessFlags2::NONE,
            vk::PipelineStageFlags2::COPY | vk::PipelineStageFlags2::CLEAR,
            vk::AccessFlags2::NONE,
            "write-after-read: the previous frame's culling and indirect draw finish with these buffers before this frame's copy and clear write them",
        );
        let occlusion = once.is_none_or(|o| o.occlusion);
        if occlusion {
            rec.image_barrier(
                views.depth_image,
                vk::ImageAspectFlags::DEPTH,
                ImageBarrier::DEPTH_TO_TRANSFER_SRC,
                "the model pass's depth writes finish, and the image becomes a copy source, before the depth is copied out",
            );
            rec.copy_depth_to_buffer(views.depth_image, &b.depth, views.extent);
            rec.image_barrier(
                views.depth_image,
                vk::ImageAspectFlags::DEPTH,
                ImageBarrier::TRANSFER_SRC_TO_DEPTH,
                "the copy finishes reading before the outline's depth tests read and write the image again",
            );
        }
        let header: [u32; 7] = [0, 1, 0, 0, 0, b.faces, 0];
        rec.update_buffer(&b.draw, 0, bytemuck::cast_slice(&header));
        if once.is_some() {
            rec.update_buffer(&b.edge_draw, 0, bytemuck::cast_slice(&[0u32, 1, 0, 0]));
        }
        rec.memory_barrier(
            vk::PipelineStageFlags2::COPY | vk::PipelineStageFlags2::CLEAR,
            vk::AccessFlags2::TRANSFER_WRITE,
            vk::PipelineStageFlags2::COMPUTE_SHADER,
            vk::AccessFlags2::SHADER_STORAGE_READ | vk::AccessFlags2::SHADER_STORAGE_WRITE,
            "the draw header (vkCmdUpdateBuffer) and the depth copy land before the culling shaders read them",
        );
        rec.bind_compute_descriptor_set(&layouts.cull, 0, frame_set);
        rec.bind_compute_descriptor_set(&layouts.cull, 1, &b.set);
        rec.push_constants(
            &layouts.cull,
            vk::ShaderStageFlags::COMPUTE,
            bytemuck::cast_slice(&[
                reach,
                once.map_or(0.0, |o| o.constant),
                once.map_or(0.0, |o| o.slope),
                0.0,
            ]),
        );
        let between = |rec: &Recorder<'_>| {
            rec.memory_barrier(
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_WRITE,
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_READ,
                "one culling stage's output (tiles, blocks) before the next stage reads it",
            )
        };
        if occlusion {
            let tiles_x = views.extent.width.div_ceil(TILE);
            let tiles_y = views.extent.height.div_ceil(TILE);
            let quads = views.extent.width.is_multiple_of(4);
            rec.bind_compute_pipeline(&c.tiles[quads as usize]);
            rec.dispatch((tiles_x * tiles_y).div_ceil(64));
            between(rec);
            rec.bind_compute_pipeline(&c.blocks);
            rec.dispatch((tiles_x.div_ceil(TILE) * tiles_y.div_ceil(TILE)).div_ceil(64));
            between(rec);
        }
        let test = match once {
            None => 0,
            Some(EdgesOnce {
                occlusion: true, ..
            }) => 1,
            Some(_) => 2,
        };
        rec.bind_compute_pipeline(&c.faces[test]);
        rec.dispatch(b.faces.div_ceil(64));
        if once.is_some() {
            rec.memory_barrier(
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_WRITE,
                vk::PipelineStageFlags2::COMPUTE_SHADER,
                vk::AccessFlags2::SHADER_STORAGE_READ,
                "every face's offset (the face test) before the edge pass reads its neighbours'",
            );
            rec.bind_compute_pipeline(&c.edges);
            rec.dispatch(b.faces.div_ceil(64));
        }
        rec.memory_barrier(
            vk::PipelineStageFlags2::COMPUTE_SHADER,
            vk::AccessFlags2::SHADER_STORAGE_WRITE,
            vk::PipelineStageFlags2::DRAW_INDIRECT
                | vk::PipelineStageFlags2::INDEX_INPUT
                | vk::PipelineStageFlags2::VERTEX_SHADER,
            vk::AccessFlags2::INDIRECT_COMMAND_READ
                | vk::AccessFlags2::INDEX_READ
                | vk::AccessFlags2::SHADER_STORAGE_READ,
            "the kept faces' indices, the edges and the draw counts (compute writes) before the indirect draws, the index fetch and the edges' vertex shader read them",
        );
    }

    /// Draws the kept faces with the pipeline bound (inside rendering), then binds the
    /// mesh's own index buffer again for the passes after.
    pub fn record_draw<'a>(&'a self, rec: &Recorder<'a>, mesh: &'a GpuMesh) {
        let b = self.buffers;
        rec.bind_index_buffer(&b.kept);
        rec.draw_indexed_indirect(&b.draw);
        rec.bind_index_buffer(&mesh.indices);
    }

    /// Draws the edges listed once each with `pipeline` (the outline's edge pipeline, whose
    /// line width is `width`), after [`Self::record_draw`] drew the faces the edge
    /// pass leaves to the face pipeline (those with a corner behind the eye).
    pub fn record_edges<'a>(
        &'a self,
        rec: &Recorder<'a>,
        pipeline: &'a vk_core::pipeline::Pipeline,
        layouts: &'a crate::passes::Layouts,
        width: f32,
    ) {
        rec.bind_pipeline(pipeline);
        rec.set_line_width(width);
        rec.bind_descriptor_set(&layouts.outline_edges, 1, &self.buffers.set);
        rec.draw_indirect(&self.buffers.edge_draw);
    }
}
