//! The GL twin's scene made from the Vulkan frame's own values: the uniform block as
//! `Renderer::prepare` writes it, the push constants as the model pass pushes them, the
//! model pipeline's specialization constants and interface switches, the mesh's vertices
//! and the textures its materials sample.

use anyhow::{bail, Result};
use glam::Mat4;
use toonvk::frame::{FrameParams, FrameUniforms, MaterialConstants};
use toonvk::gpu_mesh::materials::MaterialImages;
use toonvk::gpu_mesh::GpuMesh;
use toonvk::passes::model::{ModelInterface, ModelVariant};
use toonvk::style::{OutlineMethod, Style};
use toonvk::Camera;
use toonvk_gl_twin as gl;

/// The parts of the report's frame the twin draws; anything else is refused by name.
pub fn check_style(style: &Style) -> Result<()> {
    use toonvk::style::ShadingModel;
    let mut not = Vec::new();
    if style.shading.model != ShadingModel::Phong {
        not.push(format!("shading.model = {:?}", style.shading.model));
    }
    if style.rim.enabled {
        not.push("rim.enabled".into());
    }
    if style.lines.kinds().next().is_some() {
        not.push("extracted lines (lines.*)".into());
    }
    if style.outline.enabled
        && !matches!(
            style.outline.method,
            OutlineMethod::Lines | OutlineMethod::Stencil
        )
    {
        not.push(format!("outline.method = {:?}", style.outline.method));
    }
    if style.transparent {
        not.push("transparent".into());
    }
    if !not.is_empty() {
        bail!(
            "the GL twin draws the report's frame (Phong, terminator, bands, texture, back-face-line or stencil outline); style '{}' also asks for: {}",
            style.name,
            not.join(", ")
        );
    }
    Ok(())
}

/// `proj` and `mvp` from Vulkan's clip depth (0..w) to GL's (−w..w): z' = 2z − w, what
/// a GL program's projection (glm::perspective, JOML's `perspective`) gives.
pub fn gl_clip_depth(u: &mut FrameUniforms) {
    let d = Mat4::from_cols_array(&[
        1.0, 0.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, 0.0, //
        0.0, 0.0, 2.0, -1.0, //
        0.0, 0.0, 0.0, 1.0,
    ])
    .transpose();
    u.proj = (d * Mat4::from_cols_array_2d(&u.proj)).to_cols_array_2d();
    u.mvp = (d * Mat4::from_cols_array_2d(&u.mvp)).to_cols_array_2d();
}

/// What a GL scene borrows: kept alive by the caller while the scene is drawn.
pub struct GlInputs {
    /// The uniform block's bytes.
    pub frame: Vec<u8>,
    /// The textures.
    pub images: MaterialImages,
    /// Specialization constants (id, value).
    pub constants: Vec<(u32, u32)>,
    /// Interface switches.
    pub defines: Vec<(&'static str, bool)>,
    /// Draws.
    pub draws: Vec<gl::Draw>,
    /// Outline.
    pub outline: Option<gl::OutlineLines>,
    /// Back faces drawn too.
    pub two_sided: bool,
    /// Clear colour (linear).
    pub clear: [f32; 4],
}

/// The values of the Vulkan frame of `style` on `mesh` (uploaded as `gpu_mesh`) seen by
/// `camera` at `size`, for GL. `gl_depth`: GL's clip depth instead of Vulkan's.
pub fn inputs(
    mesh: &mesh::Mesh,
    gpu_mesh: &GpuMesh,
    style: &Style,
    camera: &Camera,
    size: [u32; 2],
    max_side: u32,
    gl_depth: bool,
) -> Result<GlInputs> {
    // The same parameters the Vulkan frame computes, once (toonvk::frame::FrameParams).
    let params = FrameParams::new(camera, style, &gpu_mesh.bounds, size, gpu_mesh.feature_size);
    let mut u =
        FrameUniforms::from_params(&params, style, &gpu_mesh.bounds, size, gpu_mesh.palette());
    if gl_depth {
        gl_clip_depth(&mut u);
    }
    let variant = ModelVariant::of(style, gpu_mesh);
    let interface = ModelInterface::of(&variant);
    let images = MaterialImages::load(mesh, &style.texture, max_side)?;
    let draws = gpu_mesh
        .ranges()
        .iter()
        .map(|r| gl::Draw {
            first: r.first,
            count: r.count,
            material: MaterialConstants::new(
                &gpu_mesh.mesh_materials()[r.material],
                r.textured,
                style,
            )
            .to_bytes(),
            image: images.material_image[r.material],
        })
        .collect();
    let o = &style.outline;
    let outline = o.enabled.then(|| gl::OutlineLines {
        width: params.line_px,
        factor: o.depth_bias_slope,
        units: o.depth_bias_constant,
        stencil: o.method == OutlineMethod::Stencil,
    });
    let bg = style.background;
    Ok(GlInputs {
        frame: u.as_bytes().to_vec(),
        images,
        constants: variant
            .constants()
            .iter()
            .map(|c| (c.id, c.value))
            .collect(),
        defines: vec![
            ("HAS_SURFACE", interface.surface),
            ("HAS_FLAT", interface.flat),
            ("HAS_UV", interface.uv),
            ("HAS_LINES", interface.lines),
        ],
        draws,
        outline,
        two_sided: !gpu_mesh.closed && style.shading.two_sided,
        clear: [bg[0], bg[1], bg[2], 1.0],
    })
}

fn source(name: &str) -> Option<&'static str> {
    toonvk::shaders::glsl_source(name)
}

/// The scene, borrowing `inputs` and `mesh`.
pub fn scene<'a>(
    inputs: &'a GlInputs,
    mesh: &'a mesh::Mesh,
    size: [u32; 2],
    max_anisotropy: f32,
    options: gl::Options,
) -> gl::Scene<'a> {
    gl::Scene {
        size,
        programs: gl::Programs {
            source,
            defines: &inputs.defines,
            constants: &inputs.constants,
        },
        frame: &inputs.frame,
        vertices: bytemuck_floats(&mesh.vertices),
        vertex_layout: (
            mesh::vertex::STRIDE,
            [
                mesh::vertex::POSITION_OFFSET,
                mesh::vertex::NORMAL_OFFSET,
                mesh::vertex::UVW_OFFSET,
            ],
        ),
        indices: &mesh.indices,
        draws: inputs.draws.clone(),
        images: inputs
            .images
            .images
            .iter()
            .map(|i| gl::GlImage {
                width: i.width,
                height: i.height,
                pixels: &i.pixels,
            })
            .collect(),
        max_anisotropy,
        two_sided: inputs.two_sided,
        clear: inputs.clear,
        outline: inputs.outline,
        options,
    }
}

/// The 9-float vertices as floats (`mesh::Vertex` is `#[repr(C)]` f32s, `Pod`).
fn bytemuck_floats(v: &[mesh::Vertex]) -> &[f32] {
    bytemuck::cast_slice(v)
}
