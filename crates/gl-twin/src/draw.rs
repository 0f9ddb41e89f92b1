//! One frame of the report in GL 3.3 core, call by call.
//!
//! | step | GL 3.3 (this file) | marked |
//! |---|---|---|
//! | target | `glGenFramebuffers`, `glRenderbufferStorage(GL_SRGB8_ALPHA8 / GL_RGBA8)`, depth `GL_DEPTH_COMPONENT32F` or `24` (`_STENCIL8` with the stencil outline) | toonvk's (the report drew into the window) |
//! | geometry | `glGenVertexArrays`, `glBufferData`, `glVertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, 9 * 4, offset)` | the report's |
//! | programs | `glShaderSource`, `glCompileShader`, `glLinkProgram` of GLSL 330 | the report's |
//! | uniforms | `glBufferData(GL_UNIFORM_BUFFER)` + `glUniformBlockBinding` (the report: `glUniform*` per value) | toonvk's: the Vulkan block's bytes |
//! | texture | `glTexImage2D(GL_SRGB8_ALPHA8)`, `glGenerateMipmap`, trilinear, repeat | the report's call, toonvk's sRGB format |
//! | model | `glEnable(GL_DEPTH_TEST)`, `glDepthFunc(GL_LESS)`, `glEnable(GL_CULL_FACE)` front faces then back faces, `glDrawElements` per material | the report's, toonvk's order |
//! | outline | `glCullFace(GL_FRONT)`, `glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)`, `glLineWidth`, `glEnable(GL_POLYGON_OFFSET_LINE)`, `glPolygonOffset` | the report's |
//! | stencil outline | model: `glStencilFunc(GL_ALWAYS, 1, 0xFF)`, `glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)`; outline: `glStencilMask(0)`, `glStencilFunc(GL_NOTEQUAL, 1, 0xFF)` | the report's (its stencil section) |
//! | read-back | `glFinish`, `glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE)`, rows flipped (GL's origin is the bottom row) | the report's |

use glow::HasContext;

use crate::scene::{Picture, Scene};
use crate::setup::{
    framebuffer, geometry, gl_error, program, textures, translated, uniforms, Objects,
};
use crate::translate::Stage;
use crate::{Context, Error};

/// Draws `scene` and reads it back.
pub fn draw(cx: &Context, scene: &Scene<'_>) -> Result<Picture, Error> {
    let gl = &cx.gl;
    let model_vs = translated(&scene.programs, "model.vert", Stage::Vertex, true)?;
    let model_fs = translated(&scene.programs, "model.frag", Stage::Fragment, true)?;
    let outline_vs = translated(&scene.programs, "outline.vert", Stage::Vertex, false)?;
    let outline_fs = translated(&scene.programs, "outline.frag", Stage::Fragment, false)?;
    let mut o = Objects {
        gl,
        programs: Vec::new(),
        framebuffer: None,
        renderbuffers: Vec::new(),
        vertex_array: None,
        buffers: Vec::new(),
        textures: Vec::new(),
    };
    let (renderer, version) = cx.strings();
    // SAFETY: (every step) `cx`'s context is current on this thread (made current by
    // `Context::new` on it; `Context` is not Send); every buffer handed to GL is a live slice
    // of the size passed; every object is made into `o`, which deletes it.
    let pixels = unsafe {
        let model = program(gl, "model", &model_vs, &model_fs)?;
        o.programs.push(model);
        let outline = program(gl, "outline", &outline_vs, &outline_fs)?;
        o.programs.push(outline);
        framebuffer(&mut o, scene)?;
        geometry(&mut o, scene)?;
        let material = uniforms(&mut o, scene)?;
        textures(&mut o, scene)?;
        conventions(cx, scene.options)?;
        model_pass(&o, scene, model, material)?;
        if let Some(line) = scene.outline {
            outline_pass(gl, scene, outline, line)?;
        }
        read_back(gl, scene.size)?
    };
    Ok(Picture {
        width: scene.size[0],
        height: scene.size[1],
        pixels,
        renderer,
        version,
    })
}

/// Where GL's defaults differ from Vulkan's, each set as `options` asks.
///
/// # Safety
/// `cx`'s context is current on this thread.
unsafe fn conventions(cx: &Context, options: crate::scene::Options) -> Result<(), Error> {
    let gl = &cx.gl;
    let provoking = cx
        .provoking_vertex
        .ok_or_else(|| Error::Gl("no glProvokingVertex".into()))?;
    let mode = if options.provoking_first {
        glow::FIRST_VERTEX_CONVENTION
    } else {
        glow::LAST_VERTEX_CONVENTION
    };
    let clip = if options.clip_zero_to_one {
        glow::ZERO_TO_ONE
    } else {
        glow::NEGATIVE_ONE_TO_ONE
    };
    if options.clip_zero_to_one && cx.clip_control.is_none() {
        return Err(Error::Gl(
            "glClipControl(GL_ZERO_TO_ONE) needs GL 4.5 or ARB_clip_control".into(),
        ));
    }
    // SAFETY: the caller's current context; the pointers are that context's entry points
    // with these signatures (context.rs); the enums are ones the calls take.
    unsafe {
        provoking(mode);
        if let Some(clip_control) = cx.clip_control {
            clip_control(glow::LOWER_LEFT, clip);
        }
    }
    gl_error(gl, "glProvokingVertex / glClipControl")?;
    // SAFETY: the caller's current context.
    unsafe {
        if options.srgb {
            gl.enable(glow::FRAMEBUFFER_SRGB);
        } else {
            gl.disable(glow::FRAMEBUFFER_SRGB);
        }
    }
    Ok(())
}

/// The clear and the model: front faces, then back faces (an open mesh's inside), one
/// `glDrawElements` per material; with the stencil outline, 1 written wherever it is drawn.
///
/// # Safety
/// `o.gl`'s context is current on this thread; `o` holds the frame's objects.
unsafe fn model_pass(
    o: &Objects<'_>,
    scene: &Scene<'_>,
    model: glow::Program,
    material: glow::Buffer,
) -> Result<(), Error> {
    let gl = o.gl;
    let [w, h] = scene.size.map(|v| v as i32);
    let c = scene.clear;
    // SAFETY: the caller's current context; the program, buffer and textures are `o`'s.
    unsafe {
        gl.viewport(0, 0, w, h);
        gl.clear_color(c[0], c[1], c[2], c[3]);
        gl.clear_depth_f64(1.0);
        gl.clear_stencil(0);
        gl.stencil_mask(0xFF);
        gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT | glow::STENCIL_BUFFER_BIT);
        gl.enable(glow::DEPTH_TEST);
        gl.depth_func(glow::LESS);
        gl.depth_mask(true);
        if scene.outline.is_some_and(|l| l.stencil) {
            gl.enable(glow::STENCIL_TEST);
            gl.stencil_func(glow::ALWAYS, 1, 0xFF);
            gl.stencil_op(glow::KEEP, glow::KEEP, glow::REPLACE);
            gl.stencil_mask(0xFF);
        }
        gl.use_program(Some(model));
        if let Some(loc) = gl.get_uniform_location(model, "material_texture") {
            gl.uniform_1_i32(Some(&loc), 0);
        }
        gl.active_texture(glow::TEXTURE0);
        gl.enable(glow::CULL_FACE);
        gl.front_face(glow::CCW);
        let sides: &[u32] = if scene.two_sided {
            &[glow::BACK, glow::FRONT]
        } else {
            &[glow::BACK]
        };
        for &cull in sides {
            gl.cull_face(cull);
            for d in &scene.draws {
                gl.bind_buffer(glow::UNIFORM_BUFFER, Some(material));
                gl.buffer_sub_data_u8_slice(glow::UNIFORM_BUFFER, 0, &d.material);
                gl.bind_texture(glow::TEXTURE_2D, o.textures.get(d.image).copied());
                let offset = 4 * d.first as i32;
                gl.draw_elements(glow::TRIANGLES, d.count as i32, glow::UNSIGNED_INT, offset);
            }
        }
    }
    gl_error(gl, "the model pass")
}

/// The outline: back faces as wide lines, pushed back by the polygon offset; with the
/// stencil method only where the model left no 1.
///
/// # Safety
/// `gl`'s context is current on this thread; `outline` is a program of it.
unsafe fn outline_pass(
    gl: &glow::Context,
    scene: &Scene<'_>,
    outline: glow::Program,
    line: crate::scene::OutlineLines,
) -> Result<(), Error> {
    // SAFETY: the caller's current context and program.
    unsafe {
        if line.stencil {
            gl.stencil_mask(0x00);
            gl.stencil_func(glow::NOTEQUAL, 1, 0xFF);
        }
        gl.use_program(Some(outline));
        gl.cull_face(glow::FRONT);
        gl.polygon_mode(glow::FRONT_AND_BACK, glow::LINE);
        gl.line_width(line.width);
        gl.enable(glow::POLYGON_OFFSET_LINE);
        gl.polygon_offset(line.factor, line.units);
        for d in &scene.draws {
            let offset = 4 * d.first as i32;
            gl.draw_elements(glow::TRIANGLES, d.count as i32, glow::UNSIGNED_INT, offset);
        }
        gl.polygon_mode(glow::FRONT_AND_BACK, glow::FILL);
        gl.disable(glow::POLYGON_OFFSET_LINE);
        gl.disable(glow::STENCIL_TEST);
    }
    gl_error(gl, "the outline pass")
}

/// `glFinish` and `glReadPixels`, rows turned top first (GL's row 0 is the bottom one).
///
/// # Safety
/// `gl`'s context is current on this thread with the frame's framebuffer bound.
unsafe fn read_back(gl: &glow::Context, size: [u32; 2]) -> Result<Vec<u8>, Error> {
    let [w, h] = size;
    let mut pixels = vec![0u8; (w * h * 4) as usize];
    // SAFETY: the caller's current context; `pixels` holds w * h RGBA8 texels, packed.
    unsafe {
        gl.finish();
        gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
        gl.read_pixels(
            0,
            0,
            w as i32,
            h as i32,
            glow::RGBA,
            glow::UNSIGNED_BYTE,
            glow::PixelPackData::Slice(Some(&mut pixels)),
        );
    }
    gl_error(gl, "glReadPixels")?;
    let row = (w * 4) as usize;
    Ok(pixels.chunks_exact(row).rev().flatten().copied().collect())
}
