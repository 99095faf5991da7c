//! A GL or GLES context with no wgpu in front of it: EGL on Mesa's
//! surfaceless platform (llvmpipe here), `glow` for the calls, an
//! `RGBA32F` framebuffer object to draw into. It runs the GLSL a plain GL
//! or GLES user compiles, and draws a [`Job`] pass by pass.
//!
//! ```text
//!  Context::new(Api::Gl33 | Api::Gles30) ── EGL surfaceless display, a 3.3 core or ES 3.0 context, made current
//!  Context::draw(&Job) ── per job: two programs (blocks bound to 0, samplers to units), textures;
//!                         per pass: vertices, surfaces, one uniform block per draw (glBindBufferRange),
//!                         depth test, culling, glReadPixels (RGBA, FLOAT), rows turned top-down
//! ```
//!
//! The uniform block and the samplers are bound by name, as GLSL 330 and
//! ES 300 need (`docs/abi.md`): every active uniform block to binding 0
//! (the ABI has one), and each texture's sampler uniform to the unit of
//! its rank in binding order. Vertex inputs and the colour output carry
//! their locations in the GLSL.
//!
//! A context belongs to the thread that created it (neither `Send` nor
//! `Sync`), and is current there only while it draws: it is released
//! after each job, and the thread's bound API (`eglBindAPI`, which wgpu's
//! GL backend relies on) is left as it was. The EGL display is shared with
//! every other EGL user in the process (wgpu's GL backend opens the same
//! surfaceless display), so a context never terminates it: it destroys
//! only its own context. Opening one sets Mesa's extension override first,
//! as the wgpu harness does (`harness::device`), since Mesa reads it once,
//! at the process's first context.
//!
//! `egl.rs` opens the context; `draw.rs` makes the GL calls. Both are
//! `unsafe` FFI, which is why they are apart from everything else.

mod draw;
mod egl;

use std::marker::PhantomData;

use crate::SKIP_VAR;
use crate::validate::consumer::Job;

/// Which API a [`Context`] speaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Api {
    /// Desktop OpenGL, a 3.3 core-profile context (GLSL 330 core).
    Gl33,
    /// OpenGL ES 3.0 (GLSL ES 300), with `EXT_color_buffer_float` for the
    /// `RGBA32F` target.
    Gles30,
}

impl Api {
    /// The name, as the reports print it.
    pub fn name(self) -> &'static str {
        match self {
            Api::Gl33 => "OpenGL 3.3 core",
            Api::Gles30 => "OpenGL ES 3.0",
        }
    }
}

/// A failure of the EGL/GL runner.
#[derive(Debug, thiserror::Error)]
pub enum GlError {
    /// libEGL could not be loaded, or has no surfaceless platform.
    #[error(
        "cannot open EGL ({0}): install Mesa's EGL with `apt-get install -y libegl1 libegl-mesa0 libgl1-mesa-dri` (or set {SKIP_VAR}=1 to skip GPU checks)"
    )]
    Egl(String),
    /// The context lacks something the runner needs.
    #[error("the {api} context ({context}) lacks {what}")]
    Unsupported {
        /// The API.
        api: &'static str,
        /// The context's version and renderer.
        context: String,
        /// What is missing.
        what: String,
    },
    /// A shader did not compile, or the program did not link.
    #[error("{api}: the {stage} {what}:\n{log}")]
    Compile {
        /// The API.
        api: &'static str,
        /// `vertex stage`, `fragment stage` or `program`.
        stage: &'static str,
        /// `does not compile` or `does not link`.
        what: &'static str,
        /// The driver's info log.
        log: String,
    },
    /// A GL call failed.
    #[error("{api}: {doing}: GL error 0x{code:04x}")]
    Call {
        /// The API.
        api: &'static str,
        /// What was being done.
        doing: &'static str,
        /// `glGetError`'s code.
        code: u32,
    },
    /// The job's input does not fit a draw (e.g. surfaces for an
    /// untextured program).
    #[error("{0}")]
    Mismatch(String),
}

/// An EGL context, current on the thread that made it.
pub struct Context {
    api: Api,
    egl: egl::Egl,
    gl: glow::Context,
    description: String,
    extensions: Vec<String>,
    /// Current on one thread: neither `Send` nor `Sync`.
    _thread: PhantomData<*const ()>,
}

impl std::fmt::Debug for Context {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Context")
            .field("api", &self.api)
            .field("description", &self.description)
            .finish_non_exhaustive()
    }
}

impl Context {
    /// Opens a headless context of `api` on EGL's surfaceless platform and
    /// makes it current on this thread.
    pub fn new(api: Api) -> Result<Context, GlError> {
        let (egl, gl) = egl::Egl::open(api)?;
        let mut context = Context {
            api,
            egl,
            gl,
            description: String::new(),
            extensions: Vec::new(),
            _thread: PhantomData,
        };
        let (description, extensions) = context.describe();
        context.description = description;
        context.extensions = extensions;
        context.egl.release()?;
        if api == Api::Gles30 && !context.has_extension("GL_EXT_color_buffer_float") {
            return Err(context.unsupported(
                "GL_EXT_color_buffer_float, which an RGBA32F render target needs in GLES 3.0",
            ));
        }
        Ok(context)
    }

    /// The API.
    pub fn api(&self) -> Api {
        self.api
    }

    /// The context's version and renderer, e.g. `OpenGL ES 3.2 Mesa 22.3.6
    /// on llvmpipe (LLVM 15.0.6, 256 bits)`.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Whether the context lists an extension.
    pub fn has_extension(&self, name: &str) -> bool {
        self.extensions.iter().any(|e| e == name)
    }

    /// Draws every pass of `job` and reads each back, row by row from the
    /// top (pixel `(x, y)` at `y * width + x`, as the wgpu harness reads).
    pub fn draw(&self, job: &Job) -> Result<Vec<Vec<[f32; 4]>>, GlError> {
        self.egl.make_current()?;
        let pixels = self.draw_job(job);
        self.egl.release()?;
        pixels
    }

    fn unsupported(&self, what: &str) -> GlError {
        GlError::Unsupported {
            api: self.api.name(),
            context: self.description.clone(),
            what: what.into(),
        }
    }
}
