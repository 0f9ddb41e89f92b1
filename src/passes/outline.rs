//! Outline pass: the model's back faces drawn as wide lines, before the model itself.
//!
//! Where a back face's edges lie on the silhouette, half of each line sticks out past the
//! front surface drawn afterwards: that half is the outline. Everywhere else the front
//! surface covers the lines, helped by a depth bias that pushes them back.
//!
//! | GL 3 (the report)                                  | Vulkan (this file)                                   |
//! |----------------------------------------------------|------------------------------------------------------|
//! | `glEnable(GL_CULL_FACE); glCullFace(GL_FRONT)`     | `cullMode = FRONT`                                   |
//! | `glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)`        | `polygonMode = LINE` (device feature `fillModeNonSolid`) |
//! | `glLineWidth(5.0)`                                 | dynamic `LINE_WIDTH`, `vkCmdSetLineWidth(5.0)` (feature `wideLines`) |
//! | `glEnable(GL_POLYGON_OFFSET_LINE); glPolygonOffset(slope, units)` | `depthBiasEnable`, dynamic `DEPTH_BIAS`, `vkCmdSetDepthBias(constant, clamp, slope)` |
//! | `glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS)`    | `depthTestEnable`, `depthWriteEnable`, `compareOp = LESS` |
//! | `glUseProgram(outline); glDrawElements(...)`       | `vkCmdBindPipeline`, `vkCmdDrawIndexed` per material |

use vk_core::pipeline::{BlendState, DepthBias, DepthState, PipelineDesc, RasterState};
use vk_core::record::Recorder;
use vk_core::vk;

use super::TargetFormat;
use crate::gpu_mesh::GpuMesh;
use crate::style::Outline;
use vk_core::pipeline::DepthBias as Bias;

/// The outline pipeline's state.
pub fn pipeline_desc(target: TargetFormat) -> PipelineDesc {
    PipelineDesc {
        name: "outline".into(),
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
        },
        depth: DepthState {
            test: true,
            write: true,
            compare: vk::CompareOp::LESS,
        },
        blend: BlendState { alpha_blend: false },
        dynamic: vec![vk::DynamicState::LINE_WIDTH, vk::DynamicState::DEPTH_BIAS],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
    }
}

/// The inverted-hull pipeline's state: the hull's back faces, filled (GL: the same
/// `glCullFace(GL_FRONT)` with `glPolygonMode(GL_FILL)` and a vertex shader that extrudes).
pub fn hull_pipeline_desc(target: TargetFormat) -> PipelineDesc {
    let mut d = pipeline_desc(target);
    d.name = "outline (inverted hull)".into();
    d.vertex_input = super::vertex_input(&[0, 3]);
    d.raster.polygon_mode = vk::PolygonMode::FILL;
    d.raster.depth_bias = None;
    d.dynamic = vec![];
    d
}

/// Records the hull draws.
pub fn record_hull(rec: &Recorder<'_>, mesh: &GpuMesh) {
    for range in &mesh.ranges {
        rec.draw_indexed(range.count, range.first);
    }
}

/// Records the outline draws with lines `width_px` wide (the pipeline, descriptor set and
/// buffers are bound by the caller).
pub fn record(rec: &Recorder<'_>, mesh: &GpuMesh, outline: &Outline, width_px: f32) {
    rec.set_line_width(width_px);
    rec.set_depth_bias(Bias {
        constant: outline.depth_bias_constant,
        slope: outline.depth_bias_slope,
        clamp: 0.0,
    });
    for range in &mesh.ranges {
        rec.draw_indexed(range.count, range.first);
    }
}
