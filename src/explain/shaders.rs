//! The shader path, for `toonvk explain`: what replaces `glCompileShader` and
//! `glLinkProgram` (GLSL compiled to SPIR-V when toonvk is built), the rules Vulkan's GLSL
//! follows, the descriptor set layouts, specialization constants against `#define`
//! variants, and what a pipeline costs to create. Read from the SPIR-V `build.rs` wrote,
//! the layouts the renderer made and the pipelines this frame built.

use vk_core::reflect;

use super::{Facts, Mapping, Origin, PassExplanation};
use crate::passes::model::ModelInterface;
use crate::shaders;

/// The model pipeline's variant in this frame (its name lists its features).
fn model_variant_bits(f: &Facts<'_>) -> Option<usize> {
    let d = f.bound("model").into_iter().next()?;
    // The interface variant: which varyings its name lists (model/mod.rs names them).
    let has = |s: &str| d.name.contains(s);
    let i = ModelInterface {
        surface: has("position, normal"),
        flat: has("flat normal"),
        uv: has("uv"),
        lines: has("line quantities"),
    };
    Some(i.bits())
}

/// The shader path of the frame `f` recorded.
pub fn describe(f: &Facts<'_>) -> PassExplanation {
    let sources = shaders::GLSL_SOURCES.len();
    let stages = shaders::GLSL_SOURCES
        .iter()
        .filter(|(n, _)| !n.ends_with(".glsl"))
        .count();
    let frame = reflect::block_members(shaders::MODEL_FRAG, "Frame").unwrap_or_default();
    let material = reflect::block_members(shaders::MODEL_FRAG, "Material").unwrap_or_default();
    let bits = model_variant_bits(f);
    let inputs = bits
        .and_then(|b| reflect::input_locations(shaders::MODEL_VERT_VARIANTS[b]))
        .unwrap_or_default();
    let spec = f
        .bound("model")
        .first()
        .map(|d| d.specialization.len())
        .unwrap_or(0);
    let mappings = vec![
        Mapping::new(
            Origin::Report,
            "glShaderSource; glCompileShader; glAttachShader; glLinkProgram (at run time, per program)",
            "GLSL 450 compiled to SPIR-V 1.5 when toonvk is built (build.rs, shaderc, every core); vkCreateShaderModule takes the words; the driver compiles them to machine code in vkCreateGraphicsPipelines",
            format!("{sources} files in glsl/: {stages} stages, the rest #included; the model stages in 16 interface variants each"),
        ),
        Mapping::new(
            Origin::Report,
            "glGetUniformLocation + glUniform* per value",
            "uniform blocks only (no loose uniforms), each at an explicit set and binding with an explicit layout (std140): glsl/frame.glsl's Frame block, written as one buffer (src/frame.rs, its offsets checked against the SPIR-V)",
            format!(
                "Frame: {} members, the last at byte {} (read from model.frag's SPIR-V)",
                frame.len(),
                frame.last().map_or(0, |m| m.offset)
            ),
        ),
        Mapping::new(
            Origin::Report,
            "glUniform4fv(u_diffuse, Kd) per draw",
            "push constants: a std430 block of at most maxPushConstantsSize bytes, set with vkCmdPushConstants per draw",
            format!("Material: {} members, 32 bytes", material.len()),
        ),
        Mapping::new(
            Origin::Report,
            "glBindAttribLocation / the linker's locations; varyings matched by name",
            "explicit layout(location = N) on every input and output: stages are matched by location, not name (the GL twin strips them between stages)",
            format!("this frame's model vertex stage reads locations {inputs:?}"),
        ),
        Mapping::new(
            Origin::Report,
            "glUniform1i(sampler, unit) + glActiveTexture/glBindTexture",
            "descriptor set layouts (which binding holds what, for which stages), a descriptor pool, and sets written with vkUpdateDescriptorSets, bound with vkCmdBindDescriptorSets",
            f.set_layouts.join("; "),
        ),
        Mapping::new(
            Origin::Toonvk,
            "#define variants of one source, each compiled and linked at run time",
            "build.rs compiles the model stages per interface (#define HAS_SURFACE, HAS_FLAT, HAS_UV, HAS_LINES: inputs a specialization constant cannot remove); code paths are specialization constants, fixed at vkCreateGraphicsPipelines",
            format!(
                "interface variant {}; {spec} specialization constants",
                bits.map_or("none".to_owned(), |b| b.to_string())
            ),
        ),
        Mapping::new(
            Origin::NoGl,
            "(GL compiles at glLinkProgram and again when state changes a driver bakes in; no cache the program controls)",
            "vkCreateGraphicsPipelines with a VkPipelineCache, saved between runs (crates/app/src/pipeline_cache.rs); a pipeline is built the first time a style needs it",
            format!(
                "{} graphics and {} compute pipelines built for this frame (their creation times: toonvk explain in text or HTML)",
                f.graphics.len(),
                f.compute.len()
            ),
        ),
    ];
    PassExplanation {
        name: "shaders".into(),
        title: "the shader path: GLSL to SPIR-V at build time, layouts, pipelines".into(),
        source: "build.rs; glsl/; src/shaders.rs; src/passes/layouts.rs; crates/vk-core/src/shader.rs, reflect.rs, pipeline/".into(),
        pipelines: Vec::new(),
        mappings,
        commands: Vec::new(),
        notes: vec![
            "A GL program compiles its GLSL when it runs, and a driver may compile again when a \
             draw's state changes what it baked in. Vulkan takes SPIR-V, compiled here once when \
             toonvk is built (a GLSL error fails the build, naming the file and line), and \
             compiles it for the device in vkCreateGraphicsPipelines, with every fixed-function \
             state the pipeline needs: that is where the cost is, which is why pipelines are built \
             once per style and kept, and why the pipeline cache is saved."
                .into(),
        ],
    }
}
