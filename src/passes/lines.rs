//! Extracted lines: a compute pass before rendering finds each face's contour and
//! suggestive-contour segment (or the report's per-face test), and a draw after the model
//! pass expands every segment into a screen-aligned quad, depth-tested against the surface
//! (which the model pass pushes back with a depth bias, as rtsc does).
//!
//! | GL (rtsc, the report)                               | Vulkan (this file)                              |
//! |-----------------------------------------------------|-------------------------------------------------|
//! | CPU loop over faces, `glBegin(GL_LINES)`            | `segments.comp`: one invocation per face, `atomicAdd` into a segment buffer |
//! | `glLineWidth(2.5)` + `GL_LINE_SMOOTH`               | `segments.vert`: a quad per segment, any width, square caps; MSAA |
//! | `glDepthFunc(GL_LEQUAL); glDepthMask(GL_FALSE)`     | `depthCompareOp = LESS_OR_EQUAL`, `depthWriteEnable = false` |
//! | `glEnable(GL_BLEND)` (faded lines)                  | alpha blending, rtsc's fade in the vertex alpha |
//! | `glDisable(GL_DEPTH_TEST)` (hidden lines pass)      | a second pipeline with the depth test off       |
//! | `glDrawArrays(GL_LINES, 0, n)` with n from the CPU  | `vkCmdDrawIndirect`: the GPU wrote the count    |

use vk_core::compute::ComputePipeline;
use vk_core::pipeline::{
    BlendState, DepthBias, DepthState, Pipeline, PipelineDesc, PipelineLayout, RasterState,
    VertexInput,
};
use vk_core::record::Recorder;
use vk_core::vk;

use super::TargetFormat;
use crate::gpu_mesh::GpuMesh;
use crate::style::{LineMethod, Style};

/// The model pass's depth bias while extracted lines are drawn (rtsc: glPolygonOffset(5, 30)).
pub const SURFACE_BIAS: DepthBias = DepthBias {
    constant: 30.0,
    slope: 5.0,
    clamp: 0.0,
};

/// Whether `style` draws extracted segments (not the fragment band).
pub fn uses_segments(style: &Style) -> bool {
    (style.lines.contours || style.lines.suggestive) && style.lines.method != LineMethod::Band
}

/// The segment pipeline's state; `hidden` draws through the surface.
pub fn pipeline_desc(target: TargetFormat, hidden: bool) -> PipelineDesc {
    PipelineDesc {
        name: if hidden {
            "lines (hidden)"
        } else {
            "lines (segments)"
        }
        .into(),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        vertex_input: VertexInput {
            strides: vec![],
            attributes: vec![],
        },
        raster: RasterState {
            polygon_mode: vk::PolygonMode::FILL,
            cull_mode: vk::CullModeFlags::NONE,
            front_face: vk::FrontFace::COUNTER_CLOCKWISE,
            line_width: 1.0,
            depth_bias: None,
        },
        depth: DepthState {
            test: !hidden,
            write: false,
            compare: vk::CompareOp::LESS_OR_EQUAL,
        },
        blend: BlendState { alpha_blend: true },
        dynamic: vec![],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
    }
}

/// Records the extraction (outside rendering): reset the draw command, run the compute
/// shader over the faces, and make its writes visible to the draw.
pub fn extract(
    rec: &Recorder<'_>,
    compute: &ComputePipeline,
    layout: &PipelineLayout,
    frame_set: vk::DescriptorSet,
    mesh: &GpuMesh,
) {
    let lines = &mesh.lines;
    // The previous frame's draw may still read these buffers (write-after-read).
    rec.memory_barrier(
        vk::PipelineStageFlags2::VERTEX_SHADER | vk::PipelineStageFlags2::DRAW_INDIRECT,
        vk::AccessFlags2::NONE,
        vk::PipelineStageFlags2::COPY | vk::PipelineStageFlags2::COMPUTE_SHADER,
        vk::AccessFlags2::NONE,
    );
    let header: Vec<u8> = [6u32, 0, 0, 0, lines.faces, lines.capacity]
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    rec.update_buffer(&lines.draw, 0, &header);
    rec.memory_barrier(
        vk::PipelineStageFlags2::COPY,
        vk::AccessFlags2::TRANSFER_WRITE,
        vk::PipelineStageFlags2::COMPUTE_SHADER,
        vk::AccessFlags2::SHADER_STORAGE_READ | vk::AccessFlags2::SHADER_STORAGE_WRITE,
    );
    rec.bind_compute_pipeline(compute);
    rec.bind_compute_descriptor_set(layout, 0, frame_set);
    rec.bind_compute_descriptor_set(layout, 1, lines.set);
    rec.dispatch(lines.faces.div_ceil(64));
    rec.memory_barrier(
        vk::PipelineStageFlags2::COMPUTE_SHADER,
        vk::AccessFlags2::SHADER_STORAGE_WRITE,
        vk::PipelineStageFlags2::VERTEX_SHADER | vk::PipelineStageFlags2::DRAW_INDIRECT,
        vk::AccessFlags2::SHADER_STORAGE_READ | vk::AccessFlags2::INDIRECT_COMMAND_READ,
    );
}

/// Draws the extracted segments (inside rendering, after the model pass): hidden ones
/// first if asked for, then the visible ones.
pub fn draw(
    rec: &Recorder<'_>,
    visible: &Pipeline,
    hidden: Option<&Pipeline>,
    layout: &PipelineLayout,
    frame_set: vk::DescriptorSet,
    mesh: &GpuMesh,
) {
    for pipeline in hidden.into_iter().chain(std::iter::once(visible)) {
        rec.bind_pipeline(pipeline);
        rec.bind_descriptor_set(layout, 0, frame_set);
        rec.bind_descriptor_set(layout, 1, mesh.lines.set);
        rec.draw_indirect(&mesh.lines.draw);
    }
}
