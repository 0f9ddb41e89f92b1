//! What the model pass replaces, for `toonvk explain`: the report's model render loop.

use super::{cull_mode, depth_bias, depth_test, Facts, Mapping, Origin, PassExplanation};

/// The model pass of the frame `f` recorded; `None` when the style drew no model.
pub fn describe(f: &Facts<'_>) -> Option<PassExplanation> {
    let s = "model";
    let d = *f.bound(s).first()?;
    let spec = |name: &str| {
        d.specialization
            .iter()
            .find(|c| c.name == name)
            .map(|c| format!("{name} = {}", c.value))
            .unwrap_or_else(|| format!("{name} not declared"))
    };
    let pushes = f.recorded(s, "vkCmdPushConstants");
    let draws = f.recorded(s, "vkCmdDrawIndexed");
    let sets = f.recorded(s, "vkCmdBindDescriptorSets");
    let m = Mapping::new;
    Some(PassExplanation {
        name: s.into(),
        title: "the lit, cel-banded model (the report's model render loop, figure 3)".into(),
        source: "src/passes/model/mod.rs, variant.rs; glsl/model.vert, model.frag".into(),
        pipelines: f.bound(s).iter().map(|d| d.to_string()).collect(),
        mappings: vec![
            m(
                Origin::Report,
                "glUseProgram(model)",
                "vkCmdBindPipeline: the program and all its fixed-function state in one immutable VkPipeline",
                format!("'{}', {} specialization constants", d.name, d.specialization.len()),
            ),
            m(
                Origin::Toonvk,
                "glUniform1i(u_model, …) and the other switches a uniform makes per draw",
                "specialization constants, fixed when the pipeline is built (the driver drops the code they turn off)",
                d.specialization
                    .iter()
                    .map(|c| format!("{} = {}", c.name, c.value))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            m(
                Origin::Report,
                "glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)",
                "polygonMode",
                format!("{:?}", d.raster.polygon_mode),
            ),
            if f.style.shading.two_sided {
                m(
                    Origin::Toonvk,
                    "glDisable(GL_CULL_FACE) (both sides lit)",
                    "dynamic CULL_MODE, vkCmdSetCullMode: front faces first, then back faces (hidden back faces fail the depth test before shading); a closed mesh draws its front faces only",
                    cull_mode(d, &f.recorded(s, "vkCmdSetCullMode")),
                )
            } else {
                m(
                    Origin::Toonvk,
                    "glEnable(GL_CULL_FACE); glCullFace(GL_BACK) (style shading.two_sided = false)",
                    "dynamic CULL_MODE, vkCmdSetCullMode(BACK)",
                    cull_mode(d, &f.recorded(s, "vkCmdSetCullMode")),
                )
            },
            m(
                Origin::Report,
                "glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS)",
                "depthTestEnable, depthWriteEnable, depthCompareOp",
                depth_test(d),
            ),
            m(
                Origin::Rtsc,
                "glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(5, 30) under extracted lines (rtsc)",
                "dynamic DEPTH_BIAS, vkCmdSetDepthBias(constant, clamp, slope)",
                depth_bias(d, &f.recorded(s, "vkCmdSetDepthBias")),
            ),
            m(
                Origin::Report,
                "glShadeModel(GL_SMOOTH) / glShadeModel(GL_FLAT) (GL 3 core: the flat qualifier)",
                "the FLAT specialization constant: model.frag takes a `flat` varying, the normal of the triangle's provoking vertex (the first in Vulkan, the last in GL; VK_EXT_provoking_vertex's LAST_VERTEX with shading.provoking_vertex = \"last\")",
                spec("FLAT"),
            ),
            m(
                Origin::Report,
                "glUniform3fv / glUniformMatrix4fv: light, camera, bands, colours",
                "one uniform buffer, glsl/frame.glsl's Frame block (src/frame.rs FrameUniforms, layout checked against the SPIR-V), descriptor set 0, written once per frame",
                "set 0 bound once per frame (see frame)".into(),
            ),
            m(
                Origin::Report,
                "glUniform4fv(u_diffuse, Kd) per material",
                "vkCmdPushConstants per material draw",
                format!("{} push(es): {}", pushes.len(), pushes.first().copied().unwrap_or("none")),
            ),
            m(
                Origin::Report,
                "glActiveTexture(GL_TEXTURE0); glBindTexture(GL_TEXTURE_2D, tex)",
                "a combined image sampler in descriptor set 1 per material, vkCmdBindDescriptorSets",
                format!("{}; {}", sets.join(", "), spec("TEXTURE")),
            ),
            m(
                Origin::Toonvk,
                "glGenerateMipmap(GL_TEXTURE_2D); GL_LINEAR_MIPMAP_LINEAR; GL_TEXTURE_MAX_ANISOTROPY",
                "no glGenerateMipmap: each level is blitted from the one above at upload (vkCmdBlitImage, LINEAR), mipmapMode LINEAR, anisotropy with samplerAnisotropy",
                f.feature("samplerAnisotropy"),
            ),
            m(
                Origin::Report,
                "glVertexAttribPointer(0..2, 3, GL_FLOAT, GL_FALSE, 36, offset) (the report's 9 floats)",
                "vertexInput: binding 0 (position, normal, uvw), binding 1 the surface stream (smoothed normal, curvature)",
                format!("strides {:?}, {} attributes", d.vertex_input.strides, d.vertex_input.attributes.len()),
            ),
            m(
                Origin::Report,
                "glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, offset) per material",
                "vkCmdDrawIndexed per material (and per side)",
                draws.join("; "),
            ),
        ],
        commands: f.commands(s),
        notes: vec![
            "A GL program keeps every branch and uniforms choose per fragment; a CPU rasterizer such as \
             lavapipe pays for each. A Vulkan pipeline fixes them: each style builds its own pipeline the \
             first time it is drawn, and values the shaders read (colours, band count, thresholds) stay \
             in the uniform block, so changing them builds nothing."
                .into(),
        ],
    })
}
