//! The benchmark floor: the cheapest frame of a mesh, for `toonvk bench --floor`.
//!
//! One depth-only draw of every triangle (no fragment shader, colour writes off): what any
//! renderer must at least pay to rasterize this mesh at this size and sample count. A
//! frame's cost as a multiple of this floor says how much the passes add.
//!
//! | GL 3                                                | Vulkan (this file)                              |
//! |-----------------------------------------------------|-------------------------------------------------|
//! | `glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)` | `colorWriteMask = 0`, no fragment stage       |
//! | `glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS)`     | `depthTestEnable`, `depthWriteEnable`, `compareOp = LESS` |
//! | `glDisable(GL_CULL_FACE)`, or `glCullFace(GL_BACK)` for a closed mesh | dynamic `CULL_MODE`: `NONE`, or `BACK` when the mesh is closed (the sides the model pass draws) |

use std::sync::Arc;

use vk_core::device::Device;
use vk_core::pipeline::{BlendState, DepthState, Pipeline, PipelineDesc, RasterState};
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::vk;

use super::{PassContext, TargetFormat};
use crate::gpu_mesh::GpuMesh;
use crate::shaders;

/// The floor pipeline's state.
pub fn pipeline_desc(target: TargetFormat) -> PipelineDesc {
    PipelineDesc {
        name: "floor (depth only)".into(),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        vertex_input: super::vertex_input(&[0]),
        // Cull mode set per mesh (dynamic): the sides the model pass draws.
        raster: RasterState::FILL,
        depth: DepthState::LESS,
        stencil: None,
        blend: BlendState::NO_COLOR,
        dynamic: vec![vk::DynamicState::CULL_MODE],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
        specialization: vec![],
    }
}

/// The floor pass (built on first use).
pub struct FloorPass {
    pipeline: Option<Pipeline>,
    vertex: ShaderModule,
}

impl FloorPass {
    /// Loads the shader.
    pub fn new(device: &Arc<Device>) -> crate::Result<Self> {
        Ok(Self {
            pipeline: None,
            vertex: ShaderModule::new(device, shaders::OUTLINE_VERT)?,
        })
    }

    /// Builds the pipeline unless it exists; returns what the frame records.
    pub fn prepare(&mut self, cx: &PassContext<'_>) -> crate::Result<PreparedFloor<'_>> {
        let vertex = &self.vertex;
        let pipeline = super::built(&mut self.pipeline, || {
            Pipeline::new(
                cx.device,
                &cx.layouts.model,
                &pipeline_desc(cx.target),
                vertex,
                None,
            )
        })?;
        Ok(PreparedFloor { pipeline })
    }

    /// The pipeline, once built.
    pub fn pipeline(&self) -> Option<&Pipeline> {
        self.pipeline.as_ref()
    }
}

/// What the floor records this frame, made by [`FloorPass::prepare`].
pub struct PreparedFloor<'r> {
    pipeline: &'r Pipeline,
}

impl PreparedFloor<'_> {
    /// Records the draw of the sides the model pass draws (`two_sided`: both sides of an
    /// open mesh; set 0 and the vertex buffers are bound by the caller).
    pub fn record<'a>(&'a self, rec: &Recorder<'a>, mesh: &'a GpuMesh, two_sided: bool) {
        rec.bind_pipeline(self.pipeline);
        rec.set_cull_mode(if mesh.closed || !two_sided {
            vk::CullModeFlags::BACK
        } else {
            vk::CullModeFlags::NONE
        });
        rec.draw_indexed(3 * mesh.triangles as u32, 0);
    }
}
