//! Model pass: the lit, cel-shaded model, drawn over the outline pass.
//!
//! The fragment shader (`glsl/model.frag`) does the report's figure 3: ambient, diffuse and
//! Blinn-Phong specular light, the terminator rim, the clamp of extreme values and the cel
//! bands. Both faces are drawn (open meshes show their inside) and lit two-sided.
//!
//! | GL 3 (the report)                                   | Vulkan (this file)                              |
//! |-----------------------------------------------------|-------------------------------------------------|
//! | `glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)`         | `polygonMode = FILL`                            |
//! | `glDisable(GL_CULL_FACE)`                           | `cullMode = NONE`                               |
//! | `glPolygonOffset(5, 30)` when lines are extracted    | dynamic `DEPTH_BIAS`, `vkCmdSetDepthBias(30, 0, 5)` (else 0) |
//! | `glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS)`     | `depthTestEnable`, `depthWriteEnable`, `compareOp = LESS` |
//! | `glUniform4fv(u_diffuse, Kd)` per material          | `vkCmdPushConstants` (32 bytes: Kd, Ks, Ns)     |
//! | `glActiveTexture(GL_TEXTURE0); glBindTexture(...)`  | `vkCmdBindDescriptorSets` set 1 per material    |
//! | `glShadeModel(GL_FLAT)` (the report's flat look)    | a `flat` normal in the shader, chosen by the style |
//! | `glUseProgram(model); glDrawElements(...)`          | `vkCmdBindPipeline`, `vkCmdDrawIndexed` per material |

use vk_core::pipeline::{BlendState, DepthState, PipelineDesc, PipelineLayout, RasterState};
use vk_core::record::Recorder;
use vk_core::vk;

use super::TargetFormat;
use crate::frame::MaterialConstants;
use crate::gpu_mesh::GpuMesh;
use crate::style::Style;

/// The model pipeline's state.
pub fn pipeline_desc(target: TargetFormat) -> PipelineDesc {
    PipelineDesc {
        name: "model".into(),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        vertex_input: super::vertex_input(&[0, 1, 2, 3, 4, 5, 6]),
        raster: RasterState {
            polygon_mode: vk::PolygonMode::FILL,
            cull_mode: vk::CullModeFlags::NONE,
            front_face: vk::FrontFace::COUNTER_CLOCKWISE,
            line_width: 1.0,
            // Off (0, 0) unless extracted lines are drawn: then pushed back as rtsc pushes
            // its mesh (glPolygonOffset(5, 30)) so the lines on the surface win.
            depth_bias: Some(vk_core::pipeline::DepthBias {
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
        dynamic: vec![vk::DynamicState::DEPTH_BIAS],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
    }
}

/// Records one draw per material, each with its texture set and push constants.
pub fn record(
    rec: &Recorder<'_>,
    layout: &PipelineLayout,
    mesh: &GpuMesh,
    style: &Style,
    biased: bool,
) {
    rec.set_depth_bias(if biased {
        super::lines::SURFACE_BIAS
    } else {
        vk_core::pipeline::DepthBias {
            constant: 0.0,
            slope: 0.0,
            clamp: 0.0,
        }
    });
    for range in &mesh.ranges {
        let constants =
            MaterialConstants::new(&mesh.materials[range.material], range.textured, style);
        rec.bind_descriptor_set(layout, 1, range.set);
        rec.push_constants(
            layout,
            vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT,
            &constants.to_bytes(),
        );
        rec.draw_indexed(range.count, range.first);
    }
}
