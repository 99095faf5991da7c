//! Opening a headless EGL context: libEGL loaded at run time, Mesa's
//! surfaceless platform (`EGL_MESA_platform_surfaceless`), a pbuffer-capable
//! config, a GL 3.3 core or GLES 3.0 context made current with no surface
//! (`EGL_KHR_surfaceless_context`), and `glow` loaded through
//! `eglGetProcAddress`.

#![expect(
    unsafe_code,
    reason = "EGL is a C API: loading libEGL, its display and glow's loader are FFI"
)]

use khronos_egl as k;

use super::{Api, GlError};

/// `EGL_PLATFORM_SURFACELESS_MESA`.
const PLATFORM_SURFACELESS_MESA: k::Enum = 0x31DD;

/// One EGL context on the process's surfaceless display.
pub(super) struct Egl {
    instance: k::DynamicInstance<k::EGL1_5>,
    display: k::Display,
    context: k::Context,
    /// The context's client API, for `eglBindAPI`.
    bind: k::Enum,
}

impl Egl {
    /// Opens a context of `api`, makes it current and loads GL through it.
    pub(super) fn open(api: Api) -> Result<(Egl, glow::Context), GlError> {
        let fail = |what: &str, e: &dyn std::fmt::Display| GlError::Egl(format!("{what}: {e}"));
        // Mesa reads its extension override once, when the process's first
        // context is created: set it before this one may be that context,
        // as wgpu's GL backend needs it (`harness::device`).
        crate::harness::enable_mesa_float_color_buffers();
        // SAFETY: libEGL.so.1 is the Khronos EGL library (glvnd's, here);
        // loading it runs its constructors, as linking it would.
        let instance = unsafe { k::DynamicInstance::<k::EGL1_5>::load_required() }
            .map_err(|e| fail("loading libEGL.so.1 (EGL 1.5)", &e))?;
        let client = instance
            .query_string(None, k::EXTENSIONS)
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if !client
            .split_whitespace()
            .any(|e| e == "EGL_MESA_platform_surfaceless")
        {
            return Err(GlError::Egl(
                "libEGL has no EGL_MESA_platform_surfaceless (Mesa's EGL provides it)".into(),
            ));
        }
        // SAFETY: the surfaceless platform takes no native display.
        let display = unsafe {
            instance.get_platform_display(
                PLATFORM_SURFACELESS_MESA,
                k::DEFAULT_DISPLAY,
                &[k::ATTRIB_NONE],
            )
        }
        .map_err(|e| fail("eglGetPlatformDisplay(surfaceless)", &e))?;
        instance
            .initialize(display)
            .map_err(|e| fail("eglInitialize", &e))?;
        let (bind, renderable, attributes): (k::Enum, k::Int, Vec<k::Int>) = match api {
            Api::Gl33 => (
                k::OPENGL_API,
                k::OPENGL_BIT,
                vec![
                    k::CONTEXT_MAJOR_VERSION,
                    3,
                    k::CONTEXT_MINOR_VERSION,
                    3,
                    k::CONTEXT_OPENGL_PROFILE_MASK,
                    k::CONTEXT_OPENGL_CORE_PROFILE_BIT,
                    k::NONE,
                ],
            ),
            Api::Gles30 => (
                k::OPENGL_ES_API,
                k::OPENGL_ES3_BIT,
                vec![
                    k::CONTEXT_MAJOR_VERSION,
                    3,
                    k::CONTEXT_MINOR_VERSION,
                    0,
                    k::NONE,
                ],
            ),
        };
        // The bound API is the thread's own state, which wgpu's GL backend
        // relies on staying EGL's default: bound for the config and the
        // context only, then restored.
        let previous = instance.query_api();
        instance
            .bind_api(bind)
            .map_err(|e| fail("eglBindAPI", &e))?;
        let created = Egl::create(&instance, display, api, renderable, &attributes);
        let _ = instance.bind_api(previous);
        let context = created?;
        let egl = Egl {
            instance,
            display,
            context,
            bind,
        };
        egl.make_current()?;
        // SAFETY: the context is current on this thread, and every
        // pointer eglGetProcAddress returns is a GL entry point of it.
        let gl = unsafe {
            glow::Context::from_loader_function(|name| {
                egl.instance
                    .get_proc_address(name)
                    .map_or(std::ptr::null(), |f| f as *const std::ffi::c_void)
            })
        };
        Ok((egl, gl))
    }

    /// A config that renders `api` to pbuffers, and a context of it.
    fn create(
        instance: &k::DynamicInstance<k::EGL1_5>,
        display: k::Display,
        api: Api,
        renderable: k::Int,
        attributes: &[k::Int],
    ) -> Result<k::Context, GlError> {
        let fail = |what: &str, e: &dyn std::fmt::Display| GlError::Egl(format!("{what}: {e}"));
        let config = instance
            .choose_first_config(
                display,
                &[
                    k::SURFACE_TYPE,
                    k::PBUFFER_BIT,
                    k::RENDERABLE_TYPE,
                    renderable,
                    k::NONE,
                ],
            )
            .map_err(|e| fail("eglChooseConfig", &e))?
            .ok_or_else(|| GlError::Egl(format!("no EGL config renders {}", api.name())))?;
        instance
            .create_context(display, config, None, attributes)
            .map_err(|e| fail(&format!("eglCreateContext({})", api.name()), &e))
    }

    /// Makes the context current on this thread, with no surface (its API
    /// is the context's own, whatever the thread has bound).
    pub(super) fn make_current(&self) -> Result<(), GlError> {
        self.instance
            .make_current(self.display, None, None, Some(self.context))
            .map_err(|e| GlError::Egl(format!("eglMakeCurrent: {e}")))
    }

    /// Releases the context from this thread. `eglMakeCurrent` with no
    /// context releases the current one of the thread's bound API, so the
    /// context's API is bound for the call and the thread's restored.
    pub(super) fn release(&self) -> Result<(), GlError> {
        let previous = self.instance.query_api();
        let _ = self.instance.bind_api(self.bind);
        let released = self
            .instance
            .make_current(self.display, None, None, None)
            .map_err(|e| GlError::Egl(format!("eglMakeCurrent(none): {e}")));
        let _ = self.instance.bind_api(previous);
        released
    }
}

impl Drop for Egl {
    /// Destroys the context (released first, in case it is still current).
    /// The display stays initialised: it is the process's, shared with any
    /// other EGL user.
    fn drop(&mut self) {
        let _ = self.release();
        let _ = self.instance.destroy_context(self.display, self.context);
    }
}
