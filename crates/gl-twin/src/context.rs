//! A GL 3.3 core context with no window: EGL on Mesa's surfaceless platform
//! (`EGL_MESA_platform_surfaceless`), made current without a surface
//! (`EGL_KHR_surfaceless_context`); everything is drawn into framebuffer objects.
//!
//! LWJGL's GL 3 renderer got its context from a window (GLFW: `glfwCreateWindow`,
//! `glfwMakeContextCurrent`); the Vulkan side needs none at all for headless work
//! (`vkCreateInstance` + `vkCreateDevice`).

use khronos_egl as egl;

use crate::Error;

/// `EGL_PLATFORM_SURFACELESS_MESA`.
const PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;

/// An EGL display and a current GL 3.3 core context, released on drop.
pub struct Context {
    egl: egl::DynamicInstance<egl::EGL1_5>,
    display: egl::Display,
    context: egl::Context,
    /// The GL functions, loaded through `eglGetProcAddress`.
    pub gl: glow::Context,
    /// `glProvokingVertex` (GL 3.2 core; glow does not bind it).
    pub provoking_vertex: Option<unsafe extern "system" fn(u32)>,
    /// `glClipControl` (GL 4.5, ARB_clip_control; glow does not bind it).
    pub clip_control: Option<unsafe extern "system" fn(u32, u32)>,
}

impl Context {
    /// Loads libEGL, opens the surfaceless display and makes a GL 3.3 core context current
    /// on this thread.
    pub fn new() -> Result<Self, Error> {
        let fail = |what: &str, e: &dyn std::fmt::Display| Error::Context(format!("{what}: {e}"));
        // SAFETY: loads the system's libEGL.so.1 and resolves its entry points; no EGL call
        // has been made in this process by another loader that this one could conflict with
        // (libglvnd's dispatch is made for several users).
        let egl = unsafe { egl::DynamicInstance::<egl::EGL1_5>::load_required() }
            .map_err(|e| fail("libEGL.so.1 (Debian: libegl1 libegl-mesa0)", &e))?;
        let client = egl
            .query_string(None, egl::EXTENSIONS)
            .map_err(|e| fail("eglQueryString", &e))?;
        if !client
            .to_string_lossy()
            .contains("EGL_MESA_platform_surfaceless")
        {
            return Err(Error::Context(
                "EGL has no EGL_MESA_platform_surfaceless (Mesa's libegl-mesa0 provides it)".into(),
            ));
        }
        // SAFETY: the platform enum and EGL_DEFAULT_DISPLAY are what the extension defines;
        // the attribute list is terminated.
        let display = unsafe {
            egl.get_platform_display(
                PLATFORM_SURFACELESS_MESA,
                egl::DEFAULT_DISPLAY,
                &[egl::ATTRIB_NONE],
            )
        }
        .map_err(|e| fail("eglGetPlatformDisplay(surfaceless)", &e))?;
        egl.initialize(display)
            .map_err(|e| fail("eglInitialize", &e))?;
        egl.bind_api(egl::OPENGL_API)
            .map_err(|e| fail("eglBindAPI(OPENGL)", &e))?;
        let config = egl
            .choose_first_config(
                display,
                &[
                    egl::SURFACE_TYPE,
                    0,
                    egl::RENDERABLE_TYPE,
                    egl::OPENGL_BIT,
                    egl::NONE,
                ],
            )
            .map_err(|e| fail("eglChooseConfig", &e))?
            .ok_or_else(|| {
                Error::Context("no EGL config renders OpenGL without a surface".into())
            })?;
        let context = egl
            .create_context(
                display,
                config,
                None,
                &[
                    egl::CONTEXT_MAJOR_VERSION,
                    3,
                    egl::CONTEXT_MINOR_VERSION,
                    3,
                    egl::CONTEXT_OPENGL_PROFILE_MASK,
                    egl::CONTEXT_OPENGL_CORE_PROFILE_BIT,
                    egl::NONE,
                ],
            )
            .map_err(|e| fail("eglCreateContext(GL 3.3 core)", &e))?;
        egl.make_current(display, None, None, Some(context))
            .map_err(|e| fail("eglMakeCurrent (no surface)", &e))?;
        // SAFETY: the context is current on this thread; every pointer comes from
        // eglGetProcAddress for that context's API (null where it has no such function).
        let gl = unsafe {
            glow::Context::from_loader_function(|name| {
                egl.get_proc_address(name)
                    .map_or(std::ptr::null(), |p| p as *const _)
            })
        };
        let provoking_vertex = egl.get_proc_address("glProvokingVertex").map(|p| {
            // SAFETY: the GL 3.2 signature `void glProvokingVertex(GLenum)`.
            unsafe {
                std::mem::transmute::<extern "system" fn(), unsafe extern "system" fn(u32)>(p)
            }
        });
        let clip_control = egl.get_proc_address("glClipControl").map(|p| {
            // SAFETY: the GL 4.5 signature `void glClipControl(GLenum, GLenum)`.
            unsafe {
                std::mem::transmute::<extern "system" fn(), unsafe extern "system" fn(u32, u32)>(p)
            }
        });
        Ok(Self {
            egl,
            display,
            context,
            gl,
            provoking_vertex,
            clip_control,
        })
    }
}

impl Context {
    /// `GL_RENDERER` and `GL_VERSION`: which driver draws.
    pub fn strings(&self) -> (String, String) {
        use glow::HasContext;
        // SAFETY: the context is current on this thread (made so in `new`; `glow::Context`
        // is not Send, so neither is this); glGetString only reads.
        unsafe {
            (
                self.gl.get_parameter_string(glow::RENDERER),
                self.gl.get_parameter_string(glow::VERSION),
            )
        }
    }
}

impl Drop for Context {
    fn drop(&mut self) {
        let _ = self.egl.make_current(self.display, None, None, None);
        let _ = self.egl.destroy_context(self.display, self.context);
        let _ = self.egl.terminate(self.display);
    }
}
