//! Model pass: the lit, cel-shaded model.
//!
//! The fragment shader (`glsl/model.frag`) does the report's figure 3: ambient, diffuse and
//! Blinn-Phong specular light, the terminator rim, the clamp of extreme values and the cel
//! bands. Both faces are drawn (open meshes show their inside) and lit two-sided. Each
//! style gets its own pipeline, specialised to the code it uses ([`ModelVariant`]), built
//! the first time the style is drawn and kept.
//!
//! | GL 3 (the report)                                   | Vulkan (this file)                              |
//! |-----------------------------------------------------|-------------------------------------------------|
//! | `glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)`         | `polygonMode = FILL`                            |
//! | `glDisable(GL_CULL_FACE)` (both sides lit)          | dynamic `CULL_MODE`: `vkCmdSetCullMode(BACK)`, draw, then `FRONT`, draw (open meshes) |
//! | `glPolygonOffset(5, 30)` when lines are extracted    | dynamic `DEPTH_BIAS`, `vkCmdSetDepthBias(30, 0, 5)` (else 0) |
//! | `glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS)`     | `depthTestEnable`, `depthWriteEnable`, `compareOp = LESS` |
//! | `glUniform1i(u_model, ...)` and the other switches   | specialization constants, fixed per pipeline    |
//! | `glLinkProgram` (one set of varyings for all)       | one of 16 stage pairs declaring only the varyings the style reads ([`ModelInterface`]) |
//! | `glUniform4fv(u_diffuse, Kd)` per material          | `vkCmdPushConstants` (32 bytes: Kd, Ks, Ns)     |
//! | `glActiveTexture(GL_TEXTURE0); glBindTexture(...)`  | `vkCmdBindDescriptorSets` set 1 per material    |
//! | `glShadeModel(GL_FLAT)` (the report's flat look)    | a `flat` normal, chosen by the `FLAT` constant  |
//! | `glUseProgram(model); glDrawElements(...)`          | `vkCmdBindPipeline`, `vkCmdDrawIndexed` per material |

mod interface;
mod variant;

pub use interface::ModelInterface;

use std::collections::HashMap;
use std::sync::Arc;

use vk_core::device::Device;
use vk_core::pipeline::{
    BlendState, DepthBias, DepthState, LineMode, Pipeline, PipelineDesc, RasterState, StencilTest,
};
use vk_core::record::Recorder;
use vk_core::shader::ShaderModule;
use vk_core::vk;

pub use variant::{BandVariant, ModelVariant};

use super::{PassContext, TargetFormat};
use crate::frame::MaterialConstants;
use crate::gpu_mesh::GpuMesh;
use crate::style::Style;

/// No depth bias (the model pass without extracted lines).
const NO_BIAS: DepthBias = DepthBias {
    constant: 0.0,
    slope: 0.0,
    clamp: 0.0,
};

/// The model pipeline's state for `variant`.
pub fn pipeline_desc(target: TargetFormat, variant: &ModelVariant) -> PipelineDesc {
    PipelineDesc {
        name: format!(
            "model ({}; varyings: {})",
            variant.features().join(", "),
            match ModelInterface::of(variant).names() {
                n if n.is_empty() => "none".to_owned(),
                n => n.join(", "),
            }
        ),
        topology: vk::PrimitiveTopology::TRIANGLE_LIST,
        // The attributes this interface variant's vertex stage reads, read back from its
        // SPIR-V (the compiler drops an input no live code uses).
        vertex_input: super::vertex_input(
            &vk_core::reflect::input_locations(ModelInterface::of(variant).vertex_spirv())
                .expect("build.rs wrote SPIR-V"),
        ),
        raster: RasterState {
            polygon_mode: vk::PolygonMode::FILL,
            // Set per draw (dynamic): front faces first, then back faces.
            cull_mode: vk::CullModeFlags::NONE,
            front_face: vk::FrontFace::COUNTER_CLOCKWISE,
            line_width: 1.0,
            // Off (0, 0) unless extracted lines are drawn: then pushed back as rtsc pushes
            // its mesh (glPolygonOffset(5, 30)) so the lines on the surface win.
            depth_bias: Some(NO_BIAS),
            line_mode: LineMode::Default,
            // GL's rule where the style asks for it (VK_EXT_provoking_vertex).
            provoking_last: variant.provoking_last,
        },
        depth: DepthState::LESS,
        // The stencil outline: 1 wherever the model is drawn (GL: glStencilFunc(GL_ALWAYS, 1,
        // 0xFF), glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)).
        stencil: variant.stencil.then_some(StencilTest::WRITE_ONE),
        blend: BlendState::OPAQUE,
        dynamic: vec![vk::DynamicState::DEPTH_BIAS, vk::DynamicState::CULL_MODE],
        samples: target.samples,
        color_format: target.color,
        depth_format: target.depth,
        specialization: variant.constants(),
    }
}

/// The model pass: one pipeline per variant drawn so far, and the stages of each
/// interface variant they use.
pub struct ModelPass {
    pipelines: HashMap<ModelVariant, Pipeline>,
    /// Vertex and fragment modules by [`ModelInterface::bits`], loaded when first needed.
    stages: HashMap<usize, (ShaderModule, ShaderModule)>,
}

impl ModelPass {
    /// An empty pass; pipelines (and the shader modules they need) are made by
    /// [`ModelPass::prepare`].
    pub fn new(_device: &Arc<Device>) -> crate::Result<Self> {
        Ok(Self {
            pipelines: HashMap::new(),
            stages: HashMap::new(),
        })
    }

    /// Builds the pipeline of `variant` unless it exists; returns what the frame records.
    pub fn prepare(
        &mut self,
        cx: &PassContext<'_>,
        variant: &ModelVariant,
    ) -> crate::Result<PreparedModel<'_>> {
        if !self.pipelines.contains_key(variant) {
            self.build(cx, variant)?;
        }
        Ok(PreparedModel {
            variant: *variant,
            pipeline: &self.pipelines[variant],
        })
    }

    fn build(&mut self, cx: &PassContext<'_>, variant: &ModelVariant) -> crate::Result<()> {
        let t = std::time::Instant::now();
        let desc = pipeline_desc(cx.target, variant);
        let interface = ModelInterface::of(variant);
        let (vertex, fragment) = match self.stages.entry(interface.bits()) {
            std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
            std::collections::hash_map::Entry::Vacant(e) => e.insert((
                ShaderModule::new(cx.device, interface.vertex_spirv())?,
                ShaderModule::new(cx.device, interface.fragment_spirv())?,
            )),
        };
        let pipeline = Pipeline::new(cx.device, &cx.layouts.model, &desc, vertex, Some(fragment))?;
        log::info!(
            "built pipeline '{}' in {:.1} ms",
            desc.name,
            t.elapsed().as_secs_f64() * 1e3
        );
        self.pipelines.insert(*variant, pipeline);
        Ok(())
    }

    /// The pipelines built so far.
    pub fn pipelines(&self) -> impl Iterator<Item = (&ModelVariant, &Pipeline)> {
        self.pipelines.iter()
    }
}

/// What the model pass records this frame, made by [`ModelPass::prepare`].
pub struct PreparedModel<'r> {
    /// The shader variant.
    pub variant: ModelVariant,
    pipeline: &'r Pipeline,
}

impl PreparedModel<'_> {
    /// Records one draw per material, each with its texture set and push constants; the
    /// frame's set 0 and the vertex buffers are bound by the caller. `biased` pushes the
    /// surface back for extracted lines.
    pub fn record<'a>(
        &'a self,
        rec: &Recorder<'a>,
        cx_layouts: &'a super::Layouts,
        mesh: &'a GpuMesh,
        style: &Style,
        biased: bool,
    ) {
        rec.bind_pipeline(self.pipeline);
        rec.set_depth_bias(if biased {
            super::lines::SURFACE_BIAS
        } else {
            NO_BIAS
        });
        let layout = &cx_layouts.model;
        // Both sides are drawn (two-sided lighting shows an open mesh's inside), front
        // faces first: back faces behind them then fail the depth test before shading.
        // Drawn in index order instead, the hidden back faces are shaded and overwritten,
        // which costs a CPU rasterizer about twice the whole pass. A closed mesh's back
        // faces can never show from outside, so only its front faces are drawn.
        // `shading.two_sided = false` draws the front faces of any mesh.
        let sides: &[vk::CullModeFlags] = if mesh.closed || !style.shading.two_sided {
            &[vk::CullModeFlags::BACK]
        } else {
            &[vk::CullModeFlags::BACK, vk::CullModeFlags::FRONT]
        };
        for &cull in sides {
            rec.set_cull_mode(cull);
            for range in mesh.ranges() {
                let constants = MaterialConstants::new(
                    &mesh.mesh_materials()[range.material],
                    range.textured,
                    style,
                );
                rec.bind_descriptor_set(layout, 1, &range.set);
                rec.push_constants(
                    layout,
                    vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT,
                    &constants.to_bytes(),
                );
                rec.draw_indexed(range.count, range.first);
            }
        }
    }
}
