//! The frame's GL objects and how they are made: programs from `glsl/` (through
//! [`crate::translate`]), the framebuffer object, the VAO and its buffers, the uniform
//! buffers, the textures; all owned by [`Objects`], which deletes them.

use glow::HasContext;

use crate::scene::{DepthBits, Programs, Scene};
use crate::translate::{glsl330, Stage, Translation};
use crate::Error;

/// `GL_TEXTURE_MAX_ANISOTROPY` (EXT/ARB_texture_filter_anisotropic).
const TEXTURE_MAX_ANISOTROPY: u32 = 0x84FE;

pub(crate) fn gl_error(gl: &glow::Context, what: &str) -> Result<(), Error> {
    // SAFETY: a current context (the caller's `Context`); glGetError only reads state.
    let e = unsafe { gl.get_error() };
    if e == glow::NO_ERROR {
        Ok(())
    } else {
        Err(Error::Gl(format!("{what}: GL error 0x{e:04X}")))
    }
}

/// Compiles and links one program (`glCompileShader`, `glLinkProgram`).
///
/// # Safety
/// `gl`'s context is current on this thread.
pub(crate) unsafe fn program(
    gl: &glow::Context,
    name: &str,
    vs: &str,
    fs: &str,
) -> Result<glow::Program, Error> {
    // SAFETY: (whole body) the caller's current context; every object used was made here.
    unsafe {
        let p = gl.create_program().map_err(Error::Gl)?;
        let mut shaders = Vec::new();
        for (kind, src, stage) in [
            (glow::VERTEX_SHADER, vs, "vertex"),
            (glow::FRAGMENT_SHADER, fs, "fragment"),
        ] {
            let s = gl.create_shader(kind).map_err(Error::Gl)?;
            gl.shader_source(s, src);
            gl.compile_shader(s);
            if !gl.get_shader_compile_status(s) {
                return Err(Error::Shader(format!(
                    "{name} {stage} stage: glCompileShader: {}",
                    gl.get_shader_info_log(s)
                )));
            }
            gl.attach_shader(p, s);
            shaders.push(s);
        }
        gl.link_program(p);
        if !gl.get_program_link_status(p) {
            return Err(Error::Shader(format!(
                "{name}: glLinkProgram: {}",
                gl.get_program_info_log(p)
            )));
        }
        for s in shaders {
            gl.detach_shader(p, s);
            gl.delete_shader(s);
        }
        // The Vulkan set/binding and push constants become uniform buffer binding points.
        for (block, point) in [("Frame", 0), ("Material", 1)] {
            if let Some(i) = gl.get_uniform_block_index(p, block) {
                gl.uniform_block_binding(p, i, point);
            }
        }
        Ok(p)
    }
}

pub(crate) fn translated(
    p: &Programs<'_>,
    file: &str,
    stage: Stage,
    model: bool,
) -> Result<String, Error> {
    let text = (p.source)(file).ok_or_else(|| Error::Shader(format!("{file}: not in glsl/")))?;
    let t = Translation {
        include: p.source,
        defines: if model { p.defines } else { &[] },
        constants: if model { p.constants } else { &[] },
    };
    glsl330(file, text, stage, &t).map_err(|e| Error::Shader(e.to_string()))
}

/// The GL objects of one frame, deleted on drop (also when a step fails half way).
pub(crate) struct Objects<'a> {
    pub(crate) gl: &'a glow::Context,
    pub(crate) programs: Vec<glow::Program>,
    pub(crate) framebuffer: Option<glow::Framebuffer>,
    pub(crate) renderbuffers: Vec<glow::Renderbuffer>,
    pub(crate) vertex_array: Option<glow::VertexArray>,
    pub(crate) buffers: Vec<glow::Buffer>,
    pub(crate) textures: Vec<glow::Texture>,
}

impl Drop for Objects<'_> {
    fn drop(&mut self) {
        let gl = self.gl;
        // SAFETY: the context that made every object here is current on this thread (the
        // `Context` borrowed by `draw`); each object is deleted once.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            for t in self.textures.drain(..) {
                gl.delete_texture(t);
            }
            for b in self.buffers.drain(..) {
                gl.delete_buffer(b);
            }
            if let Some(v) = self.vertex_array.take() {
                gl.delete_vertex_array(v);
            }
            for r in self.renderbuffers.drain(..) {
                gl.delete_renderbuffer(r);
            }
            if let Some(f) = self.framebuffer.take() {
                gl.delete_framebuffer(f);
            }
            for p in self.programs.drain(..) {
                gl.delete_program(p);
            }
        }
    }
}

/// The framebuffer object: a colour and a depth renderbuffer (the report drew into its
/// window's default framebuffer; Vulkan: the offscreen target's images).
///
/// # Safety
/// `o.gl`'s context is current on this thread.
pub(crate) unsafe fn framebuffer(o: &mut Objects<'_>, scene: &Scene<'_>) -> Result<(), Error> {
    let gl = o.gl;
    let [w, h] = scene.size.map(|v| v as i32);
    let stencil = scene.outline.is_some_and(|l| l.stencil);
    // SAFETY: the caller's current context; the objects go into `o`.
    unsafe {
        let fbo = gl.create_framebuffer().map_err(Error::Gl)?;
        o.framebuffer = Some(fbo);
        gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
        let color = gl.create_renderbuffer().map_err(Error::Gl)?;
        o.renderbuffers.push(color);
        gl.bind_renderbuffer(glow::RENDERBUFFER, Some(color));
        let color_format = if scene.options.srgb {
            glow::SRGB8_ALPHA8
        } else {
            glow::RGBA8
        };
        gl.renderbuffer_storage(glow::RENDERBUFFER, color_format, w, h);
        gl.framebuffer_renderbuffer(
            glow::FRAMEBUFFER,
            glow::COLOR_ATTACHMENT0,
            glow::RENDERBUFFER,
            Some(color),
        );
        let depth = gl.create_renderbuffer().map_err(Error::Gl)?;
        o.renderbuffers.push(depth);
        gl.bind_renderbuffer(glow::RENDERBUFFER, Some(depth));
        let (depth_format, attachment) = match (scene.options.depth, stencil) {
            (DepthBits::Float32, false) => (glow::DEPTH_COMPONENT32F, glow::DEPTH_ATTACHMENT),
            (DepthBits::Fixed24, false) => (glow::DEPTH_COMPONENT24, glow::DEPTH_ATTACHMENT),
            (DepthBits::Float32, true) => (glow::DEPTH32F_STENCIL8, glow::DEPTH_STENCIL_ATTACHMENT),
            (DepthBits::Fixed24, true) => (glow::DEPTH24_STENCIL8, glow::DEPTH_STENCIL_ATTACHMENT),
        };
        gl.renderbuffer_storage(glow::RENDERBUFFER, depth_format, w, h);
        gl.framebuffer_renderbuffer(
            glow::FRAMEBUFFER,
            attachment,
            glow::RENDERBUFFER,
            Some(depth),
        );
        let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
        if status != glow::FRAMEBUFFER_COMPLETE {
            return Err(Error::Gl(format!(
                "glCheckFramebufferStatus: 0x{status:04X}"
            )));
        }
    }
    Ok(())
}

/// A buffer object bound to `target` and filled with `bytes` (`glGenBuffers`,
/// `glBindBuffer`, `glBufferData(…, GL_STATIC_DRAW)`), owned by `o`.
///
/// # Safety
/// `o.gl`'s context is current on this thread.
unsafe fn buffer(o: &mut Objects<'_>, target: u32, bytes: &[u8]) -> Result<glow::Buffer, Error> {
    let gl = o.gl;
    // SAFETY: the caller's current context; `bytes` is live for the call.
    unsafe {
        let b = gl.create_buffer().map_err(Error::Gl)?;
        o.buffers.push(b);
        gl.bind_buffer(target, Some(b));
        gl.buffer_data_u8_slice(target, bytes, glow::STATIC_DRAW);
        Ok(b)
    }
}

/// The VAO: the report's 9-float vertex in one buffer, and the index buffer.
///
/// # Safety
/// `o.gl`'s context is current on this thread.
pub(crate) unsafe fn geometry(o: &mut Objects<'_>, scene: &Scene<'_>) -> Result<(), Error> {
    let gl = o.gl;
    // SAFETY: the caller's current context; the slices are live for the calls.
    unsafe {
        let vao = gl.create_vertex_array().map_err(Error::Gl)?;
        o.vertex_array = Some(vao);
        gl.bind_vertex_array(Some(vao));
        buffer(o, glow::ARRAY_BUFFER, as_bytes(scene.vertices))?;
        // Position, normal, texture coordinate: 3 floats each, at the mesh's offsets.
        let (stride, offsets) = scene.vertex_layout;
        for (location, offset) in offsets.into_iter().enumerate() {
            gl.enable_vertex_attrib_array(location as u32);
            gl.vertex_attrib_pointer_f32(
                location as u32,
                3,
                glow::FLOAT,
                false,
                stride as i32,
                offset as i32,
            );
        }
        buffer(o, glow::ELEMENT_ARRAY_BUFFER, as_bytes(scene.indices))?;
    }
    Ok(())
}

/// The uniform blocks: the Vulkan frame's bytes at binding point 0, and the material block
/// (Vulkan's push constants) at 1, rewritten before each draw; returns the latter.
///
/// # Safety
/// `o.gl`'s context is current on this thread.
pub(crate) unsafe fn uniforms(
    o: &mut Objects<'_>,
    scene: &Scene<'_>,
) -> Result<glow::Buffer, Error> {
    let gl = o.gl;
    // SAFETY: the caller's current context; `scene.frame` is live for the call.
    unsafe {
        let frame = buffer(o, glow::UNIFORM_BUFFER, scene.frame)?;
        gl.bind_buffer_base(glow::UNIFORM_BUFFER, 0, Some(frame));
        let material = gl.create_buffer().map_err(Error::Gl)?;
        o.buffers.push(material);
        gl.bind_buffer(glow::UNIFORM_BUFFER, Some(material));
        gl.buffer_data_size(glow::UNIFORM_BUFFER, 32, glow::DYNAMIC_DRAW);
        gl.bind_buffer_base(glow::UNIFORM_BUFFER, 1, Some(material));
        Ok(material)
    }
}

/// The textures: sRGB, with mipmaps, trilinear, repeating, anisotropic as the Vulkan sampler.
///
/// # Safety
/// `o.gl`'s context is current on this thread.
pub(crate) unsafe fn textures(o: &mut Objects<'_>, scene: &Scene<'_>) -> Result<(), Error> {
    let gl = o.gl;
    // SAFETY: the caller's current context; each image's pixels are live for the upload.
    unsafe {
        let anisotropic = scene.max_anisotropy > 1.0
            && gl
                .supported_extensions()
                .iter()
                .any(|e| e.ends_with("texture_filter_anisotropic"));
        for img in &scene.images {
            let t = gl.create_texture().map_err(Error::Gl)?;
            o.textures.push(t);
            gl.bind_texture(glow::TEXTURE_2D, Some(t));
            gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
            gl.tex_image_2d(
                glow::TEXTURE_2D,
                0,
                glow::SRGB8_ALPHA8 as i32,
                img.width as i32,
                img.height as i32,
                0,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(img.pixels)),
            );
            gl.generate_mipmap(glow::TEXTURE_2D);
            let linear_mips = glow::LINEAR_MIPMAP_LINEAR as i32;
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, linear_mips);
            gl.tex_parameter_i32(
                glow::TEXTURE_2D,
                glow::TEXTURE_MAG_FILTER,
                glow::LINEAR as i32,
            );
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_S, glow::REPEAT as i32);
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_T, glow::REPEAT as i32);
            if anisotropic {
                gl.tex_parameter_f32(
                    glow::TEXTURE_2D,
                    TEXTURE_MAX_ANISOTROPY,
                    scene.max_anisotropy,
                );
            }
        }
    }
    gl_error(gl, "setting up the frame")
}

pub(crate) fn as_bytes<T: Copy>(v: &[T]) -> &[u8] {
    // SAFETY: f32 and u32 have no padding or invalid bit patterns; the length is the
    // slice's size in bytes.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast(), std::mem::size_of_val(v)) }
}
