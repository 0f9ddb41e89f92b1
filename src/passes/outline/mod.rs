//! Outline pass: the model's back faces drawn as wide lines (the report's method), or an
//! inverted hull.
//!
//! Where a back face's edges lie on the silhouette, half of each line sticks out past the
//! front surface: that half is the outline. Everywhere else the front surface covers the
//! lines, helped by a depth bias that pushes them back. The model is drawn first, so the
//! hidden part of every line fails the depth test before anything is written (the report
//! drew the outline first; the picture is the same, README, performance).
//!
//! | GL 3 (the report)                                  | Vulkan (this file)                                   |
//! |----------------------------------------------------|------------------------------------------------------|
//! | `glEnable(GL_CULL_FACE); glCullFace(GL_FRONT)`     | `cullMode = FRONT`                                   |
//! | `glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)`        | `polygonMode = LINE` (device feature `fillModeNonSolid`) |
//! | `glLineWidth(5.0)`                                 | dynamic `LINE_WIDTH`, `vkCmdSetLineWidth(5.0)` (feature `wideLines`) |
//! | `glEnable(GL_POLYGON_OFFSET_LINE); glPolygonOffset(slope, units)` | `depthBiasEnable`, dynamic `DEPTH_BIAS`, `vkCmdSetDepthBias(constant, clamp, slope)` |
//! | `glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS)`    | `depthTestEnable`, `depthWriteEnable`, `compareOp = LESS` |
//! | `glUseProgram(outline); glDrawElements(...)`       | `vkCmdBindPipeline`, `vkCmdDrawIndexed` per material |
//! | (every back face drawn)                            | on one sample: only the back faces whose lines can show, `vkCmdDrawIndexedIndirect` (`cull.rs`) |
//! | (each face's three lines)                          | with the culling: each kept edge once, as a line primitive with its face's depth offset computed in the shader (`cull.rs`, `outline.each_edge_once`) |

pub mod cull;
pub mod shown;

pub use cull::OutlineCull;

use std::sync::Arc;

use vk_core::device::Device;
use vk_core::pipeline::{
    BlendState, DepthBias, DepthState, LineMode, Pipeline, PipelineDesc, RasterState, SpecConstant,
    StencilTest,
};
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::vk;

use super::{PassContext, TargetFormat};
use crate::gpu_mesh::GpuMesh;
use crate::shaders;
use crate::style::{LineRasterization, Outline, OutlineMethod, WidthMode};

/// The outline pipeline's state.
pub fn pipeline_desc(target: TargetFormat) -> PipelineDesc {
    PipelineDesc {
        name: "outline (back-face lines)".into(),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        vertex_input: super::vertex_input(&[0]),
        raster: RasterState {
            polygon_mode: vk::PolygonMode::LINE,
            cull_mode: vk::CullModeFlags::FRONT,
            front_face: vk::FrontFace::COUNTER_CLOCKWISE,
            line_width: 1.0,
            // The values are set per draw (dynamic state); this only enables the bias.
            depth_bias: Some(DepthBias {
                constant: 0.0,
                slope: 0.0,
                clamp: 0.0,
            }),
            line_mode: LineMode::Default,
            provoking_last: false,
        },
        depth: DepthState::LESS,
        stencil: None,
        blend: BlendState::OPAQUE,
        dynamic: vec![vk::DynamicState::LINE_WIDTH, vk::DynamicState::DEPTH_BIAS],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
        specialization: vec![],
    }
}

/// The pipeline of the back faces' edges drawn once each (`outline.each_edge_once`): the
/// lines' state, but line primitives pulled from the culling's edge list, each end's depth
/// pushed back by its face's offset in the vertex shader (GL's `glPolygonOffset` applies to
/// polygons only, as Vulkan's depth bias does: a line primitive gets none).
pub fn edges_pipeline_desc(target: TargetFormat) -> PipelineDesc {
    let mut d = pipeline_desc(target);
    d.name = "outline (back-face edges once each)".into();
    d.topology = vk::PrimitiveTopology::LINE_LIST;
    d.vertex_input = vk_core::pipeline::VertexInput::none();
    d.raster.polygon_mode = vk::PolygonMode::FILL;
    d.raster.cull_mode = vk::CullModeFlags::NONE;
    d.raster.depth_bias = None;
    d.dynamic = vec![vk::DynamicState::LINE_WIDTH];
    d
}

/// The inverted-hull pipeline's state: the hull's back faces, filled (GL: the same
/// `glCullFace(GL_FRONT)` with `glPolygonMode(GL_FILL)` and a vertex shader that extrudes),
/// offset in model units (`world`) or in pixels.
pub fn hull_pipeline_desc(target: TargetFormat, world: bool) -> PipelineDesc {
    let mut d = pipeline_desc(target);
    d.name = format!(
        "outline (inverted hull, width in {})",
        if world { "model units" } else { "pixels" }
    );
    d.vertex_input = super::vertex_input(&[0, 3]);
    d.raster.polygon_mode = vk::PolygonMode::FILL;
    d.raster.depth_bias = None;
    d.dynamic = vec![];
    d.specialization = vec![SpecConstant {
        id: 0,
        name: "WORLD_WIDTH",
        value: world as u32,
    }];
    d
}

/// The stencil outline's pipeline: the back-face lines' state, drawn only where the model
/// pass left no 1 in the stencil buffer (GL: `glStencilMask(0x00)`,
/// `glStencilFunc(GL_NOTEQUAL, 1, 0xFF)`), so only the half of each silhouette line outside
/// the model shows and nothing inside it can z-fight.
pub fn stencil_pipeline_desc(target: TargetFormat) -> PipelineDesc {
    let mut d = pipeline_desc(target);
    d.name = "outline (back-face lines outside the model's stencil)".into();
    d.stencil = Some(StencilTest::OUTSIDE_ONE);
    d
}

/// `desc` with Bresenham lines (GL's non-antialiased wide lines: runs of `width` pixels
/// along the minor axis; VK_EXT_line_rasterization's `lineRasterizationMode`).
pub fn bresenham(mut desc: PipelineDesc) -> PipelineDesc {
    desc.name = format!("{}, Bresenham", desc.name.trim_end_matches(')'));
    desc.name.push(')');
    desc.raster.line_mode = LineMode::Bresenham;
    desc
}

fn lines_mode(desc: PipelineDesc, bresenham_lines: bool) -> PipelineDesc {
    if bresenham_lines {
        bresenham(desc)
    } else {
        desc
    }
}

/// Which outline a frame draws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OutlineDraw {
    /// Every back face's edges as lines `width` pixels wide (the report).
    Lines {
        /// Line width in pixels.
        width: f32,
        /// Only the faces whose lines can show, found after the model pass (`cull.rs`).
        cull: bool,
        /// Below the culling's floor (`outline.cull_min_faces`), with
        /// `outline.each_edge_once`: the back faces in the image found by facing alone,
        /// before the frame (no depth copy, no pause in rendering), to draw their edges once.
        facing: bool,
        /// With `cull` or `facing`: the kept faces' edges once each (`outline.each_edge_once`).
        once: bool,
        /// Bresenham lines (GL's rule) instead of the device's.
        bresenham: bool,
    },
    /// The report's stencil method: the lines of every back face, outside the model's
    /// pixels only.
    Stencil {
        /// Line width in pixels.
        width: f32,
        /// Bresenham lines (GL's rule) instead of the device's.
        bresenham: bool,
    },
    /// The inverted hull (also where the device cannot draw lines).
    Hull {
        /// Offset in model units instead of pixels.
        world: bool,
    },
}

impl OutlineDraw {
    /// The outline `outline` asks for on `device` drawing a mesh of `faces` faces into
    /// `target`, with lines `width` pixels wide.
    pub fn of(
        outline: &Outline,
        device: &Device,
        target: TargetFormat,
        width: f32,
        faces: usize,
    ) -> Option<Self> {
        if !outline.enabled || outline.method == OutlineMethod::Edges {
            // Edges are drawn with the extracted lines (passes/lines/).
            return None;
        }
        let bresenham = outline.line_rasterization == LineRasterization::Bresenham;
        Some(
            match (outline.method, device.features().fill_mode_non_solid) {
                (OutlineMethod::Lines, true) => {
                    let cull = cull::applies(outline, target, faces);
                    let facing =
                        !cull && outline.each_edge_once && cull::facing_applies(outline, target);
                    OutlineDraw::Lines {
                        width,
                        cull,
                        facing,
                        once: (cull || facing) && outline.each_edge_once,
                        bresenham,
                    }
                }
                (OutlineMethod::Stencil, true) => OutlineDraw::Stencil { width, bresenham },
                _ => OutlineDraw::Hull {
                    world: outline.width_mode == WidthMode::World,
                },
            },
        )
    }
}

/// The outline pass: shaders, its three possible pipelines and the lines' culling, built
/// when first needed.
pub struct OutlinePass {
    lines: [Option<Pipeline>; 2],
    edges: [Option<Pipeline>; 2],
    stencil: [Option<Pipeline>; 2],
    cull: Option<OutlineCull>,
    hull: [Option<Pipeline>; 2],
    vertex: ShaderModule,
    hull_vertex: ShaderModule,
    edges_vertex: ShaderModule,
    fragment: ShaderModule,
}

impl OutlinePass {
    /// Loads the shaders.
    pub fn new(device: &Arc<Device>) -> crate::Result<Self> {
        Ok(Self {
            lines: [None, None],
            edges: [None, None],
            stencil: [None, None],
            cull: None,
            hull: [None, None],
            vertex: ShaderModule::new(device, shaders::OUTLINE_VERT)?,
            edges_vertex: ShaderModule::new(device, shaders::OUTLINE_EDGES_VERT)?,
            hull_vertex: ShaderModule::new(device, shaders::HULL_VERT)?,
            fragment: ShaderModule::new(device, shaders::OUTLINE_FRAG)?,
        })
    }

    /// Builds the pipeline `draw` needs unless it exists, and the culling's buffers for
    /// `mesh` at `extent` when it culls; returns what the frame records.
    pub fn prepare(
        &mut self,
        cx: &PassContext<'_>,
        draw: OutlineDraw,
        mesh: &GpuMesh,
        extent: vk::Extent2D,
    ) -> crate::Result<PreparedOutline<'_>> {
        let cull = match draw {
            OutlineDraw::Lines { cull: true, .. } | OutlineDraw::Lines { facing: true, .. } => {
                let cull = super::built(&mut self.cull, || OutlineCull::new(cx))?;
                Some(cull.prepare(cx, mesh, extent)?)
            }
            _ => None,
        };
        let (built, desc, vertex) = match draw {
            OutlineDraw::Lines { bresenham: b, .. } => (
                &mut self.lines[b as usize],
                lines_mode(pipeline_desc(cx.target), b),
                &self.vertex,
            ),
            OutlineDraw::Stencil { bresenham: b, .. } => (
                &mut self.stencil[b as usize],
                lines_mode(stencil_pipeline_desc(cx.target), b),
                &self.vertex,
            ),
            OutlineDraw::Hull { world } => (
                &mut self.hull[world as usize],
                hull_pipeline_desc(cx.target, world),
                &self.hull_vertex,
            ),
        };
        let fragment = &self.fragment;
        let pipeline = super::built(built, || {
            Pipeline::new(cx.device, &cx.layouts.model, &desc, vertex, Some(fragment))
        })?;
        let edges = match draw {
            OutlineDraw::Lines {
                once: true,
                bresenham: b,
                ..
            } => {
                let (vertex, desc) = (
                    &self.edges_vertex,
                    lines_mode(edges_pipeline_desc(cx.target), b),
                );
                Some(&*super::built(&mut self.edges[b as usize], || {
                    Pipeline::new(
                        cx.device,
                        &cx.layouts.outline_edges,
                        &desc,
                        vertex,
                        Some(fragment),
                    )
                })?)
            }
            _ => None,
        };
        Ok(PreparedOutline {
            draw,
            pipeline,
            edges,
            cull,
        })
    }

    /// The pipelines built so far.
    pub fn pipelines(&self) -> impl Iterator<Item = &Pipeline> {
        self.lines
            .iter()
            .chain(self.edges.iter())
            .chain(self.stencil.iter())
            .chain(self.hull.iter())
            .flatten()
    }

    /// The culling (None until a frame culled).
    pub fn culling(&self) -> Option<&OutlineCull> {
        self.cull.as_ref()
    }
}

/// What the outline records this frame, made by [`OutlinePass::prepare`]: the draw, its
/// pipeline, and the culling when it culls.
pub struct PreparedOutline<'r> {
    /// Which outline.
    pub draw: OutlineDraw,
    pipeline: &'r Pipeline,
    /// The edge pipeline, when each edge is drawn once.
    edges: Option<&'r Pipeline>,
    cull: Option<cull::PreparedCull<'r>>,
}

impl PreparedOutline<'_> {
    /// Whether the outline is culled (its culling runs between the model pass and it).
    pub fn culls(&self) -> bool {
        self.cull.is_some()
    }

    /// Whether its culling reads the model pass's depth (runs between the model pass and
    /// the outline); else, culling by facing alone, it runs before the frame.
    pub fn culls_after_model(&self) -> bool {
        matches!(self.draw, OutlineDraw::Lines { cull: true, .. })
    }

    /// Records the culling if it culls (outside rendering, after the model pass stored its
    /// depth); how far a face's lines reach past its corners follows from the line width.
    pub fn record_cull<'a>(
        &'a self,
        rec: &Recorder<'a>,
        views: &vk_core::target::TargetViews<'a>,
        frame_set: &'a vk_core::descriptors::DescriptorSet,
        layouts: &'a super::Layouts,
        outline: &Outline,
    ) {
        if let (
            Some(cull),
            OutlineDraw::Lines {
                width,
                once,
                facing,
                ..
            },
        ) = (&self.cull, self.draw)
        {
            // Half the width, the half pixel lavapipe's lines reach past their ends, and
            // a pixel for rounding (more is only slower, never wrong).
            let reach = 0.5 * width + 2.0;
            let once = once.then_some(cull::EdgesOnce {
                constant: outline.depth_bias_constant,
                slope: outline.depth_bias_slope,
                occlusion: !facing,
            });
            cull.record(rec, views, frame_set, layouts, reach, once);
        }
    }

    /// Records the outline draws (set 0 and the vertex buffers are bound by the caller).
    pub fn record<'a>(
        &'a self,
        rec: &Recorder<'a>,
        mesh: &'a GpuMesh,
        outline: &Outline,
        layouts: &'a super::Layouts,
    ) {
        rec.bind_pipeline(self.pipeline);
        match self.draw {
            OutlineDraw::Lines { width, .. } | OutlineDraw::Stencil { width, .. } => {
                rec.set_line_width(width);
                rec.set_depth_bias(DepthBias {
                    constant: outline.depth_bias_constant,
                    slope: outline.depth_bias_slope,
                    clamp: 0.0,
                });
            }
            OutlineDraw::Hull { .. } => {}
        }
        if let Some(cull) = &self.cull {
            cull.record_draw(rec, mesh);
            if let (Some(edges), OutlineDraw::Lines { width, .. }) = (self.edges, self.draw) {
                cull.record_edges(rec, edges, layouts, width);
            }
            return;
        }
        for range in mesh.ranges() {
            rec.draw_indexed(range.count, range.first);
        }
    }
}
