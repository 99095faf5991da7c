//! Runs a compiled scene's shaders on a real driver and holds every pixel
//! to the interpreter, within the bounds the WGSL and Vulkan specs allow.
//!
//! ```text
//!  Compiled ─plan─▶ Plan: per sample, its draw and its bound ─run(Gpu, Target)─▶ Report
//!                   (points: one pixel each, exact inputs;        ▲
//!                    triangles: interpolated inputs, both faces)  └ crate::harness
//! ```
//!
//! A [`Plan`] is built once per compiled scene and uniform set, and run on
//! each [`Target`]:
//!
//! - **Points.** One draw per sample, whose projection puts the sample on
//!   its own pixel centre exactly (the projection does not change the
//!   lighting). A point's varyings are its vertex's values, so the
//!   fragment sees exactly what the interpreter sees.
//! - **Triangles.** Three samples make a triangle whose projection puts its
//!   vertices on integer pixel corners, so the rasterizer's snapped
//!   vertices are exactly those; every covered pixel centre's barycentrics
//!   are then exact rationals, and the interpolated varyings are bounded
//!   by them plus the rasterizer's own error ([`INTERPOLATION_ULPS`]). Half
//!   the triangles wind clockwise: two-sided scenes are checked on back
//!   faces there.
//!
//! Each pixel passes when every component lies in the interval that
//! [`lightc::interp::bounds`] gives for it (or in one of the alternatives,
//! where a comparison can go either way). The tolerance model is
//! documented in `docs/tolerances.md`; how to run it in `docs/runtime.md`.
//!
//! The module form has no entry points: `module.rs` draws the same plan
//! through a shader of its user's kind ([`UserShader`]) and holds it to
//! the same bounds ([`validate_module`]).
//!
//! This file holds the targets, the devices and the entry points
//! ([`validate`], [`validate_scene`]); `plan.rs` places the samples and
//! states each pixel's expectation, `raster.rs` predicts what the
//! rasterizer covers and interpolates, `run.rs` draws a plan on a wgpu
//! target and checks it, `consumer.rs` makes it the job a GL, GLES or
//! WebGL2 consumer draws (with culling and depth passes) and checks that,
//! `report.rs` holds the outcome and `samples.rs` the inputs.

pub mod consumer;
pub mod module;
pub mod report;
pub mod samples;

mod plan;
mod raster;
mod run;

pub use module::{Camera, UserChoice, UserShader, validate_module, validate_module_source};
pub use plan::{Agreement, Plan, PlanOptions, Probe, TARGET_WIDTH, TILE};
pub use raster::{INTERPOLATION_ULPS, interpolation_error};

use crate::{Backend, Gpu, RuntimeError, Shaders, Vertex};
use lightc::interp::Uniforms;
use lightc::{Compiled, EmitError, GlslOptions, GlslVersion, Sample, SpirvOptions, Stage, Surface};
use report::Report;
use samples::{model_views, samples};

/// The GLSL version validated on wgpu's GL backend: desktop 450, the
/// version whose uniform block carries `layout(binding = 0)`. wgpu's GL
/// passthrough does no reflection, so a block must say its binding.
pub const GLSL_VERSION: GlslVersion = GlslVersion::Desktop(450);

/// A shader language and the driver path it is run on.
///
/// The first three run in lightc's wgpu harness ([`Target::ALL`]); the
/// last three are consumers with no wgpu in front of them
/// ([`Target::CONSUMERS`]): the GLSL a plain GL, GLES or WebGL2 user
/// compiles, run by `crate::gl` and `crate::webgl`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Target {
    /// WGSL through wgpu's WGSL front end, on Vulkan.
    Wgsl,
    /// The exact SPIR-V words, through passthrough, on Vulkan.
    SpirV,
    /// The exact GLSL 450 text in wgpu's GL-backend convention
    /// (`GlslOptions::flip_y`), through passthrough, on wgpu's GL backend.
    Glsl,
    /// GLSL 330 in GL's own conventions, in a desktop GL 3.3 core context
    /// over EGL ([`crate::gl`]).
    Gl330,
    /// GLSL ES 300 in GL's own conventions, in a GLES 3.0 context over EGL.
    Gles300,
    /// GLSL ES 300 in GL's own conventions, in headless Chromium's WebGL2
    /// (ANGLE on SwiftShader; [`crate::webgl`]).
    WebGl2,
}

impl Target {
    /// The targets lightc's wgpu harness runs: WGSL, SPIR-V and GLSL.
    pub const ALL: [Target; 3] = [Target::Wgsl, Target::SpirV, Target::Glsl];

    /// The consumers with no wgpu in front of them: GL 3.3, GLES 3.0 and
    /// WebGL2, each given the GLSL users get.
    pub const CONSUMERS: [Target; 3] = [Target::Gl330, Target::Gles300, Target::WebGl2];

    /// Whether lightc compiles a tier to this target: the GLSL targets
    /// take every tier but `Half`, whose f16 GLSL cannot express.
    pub fn accepts(self, accuracy: lightc::Accuracy) -> bool {
        !(self.is_glsl() && accuracy == lightc::Accuracy::Half)
    }

    /// Whether the target runs GLSL.
    pub fn is_glsl(self) -> bool {
        !matches!(self, Target::Wgsl | Target::SpirV)
    }

    /// The targets of [`Target::ALL`] that take a tier, in its order.
    pub fn accepting(accuracy: lightc::Accuracy) -> Vec<Target> {
        Target::ALL
            .into_iter()
            .filter(|t| t.accepts(accuracy))
            .collect()
    }

    /// The wgpu backend this target runs on; `None` for the consumers,
    /// which no wgpu sits in front of.
    pub fn backend(self) -> Option<Backend> {
        match self {
            Target::Wgsl | Target::SpirV => Some(Backend::Vulkan),
            Target::Glsl => Some(Backend::Gl),
            Target::Gl330 | Target::Gles300 | Target::WebGl2 => None,
        }
    }

    /// The GLSL version the target compiles.
    pub fn glsl_version(self) -> Option<GlslVersion> {
        match self {
            Target::Wgsl | Target::SpirV => None,
            Target::Glsl => Some(GLSL_VERSION),
            Target::Gl330 => Some(GlslVersion::Desktop(330)),
            Target::Gles300 | Target::WebGl2 => Some(GlslVersion::Es(300)),
        }
    }

    /// The name the CLI uses: `wgsl`, `spirv`, `glsl`, `gl330`, `gles300`,
    /// `webgl2`.
    pub fn name(self) -> &'static str {
        match self {
            Target::Wgsl => "wgsl",
            Target::SpirV => "spirv",
            Target::Glsl => "glsl",
            Target::Gl330 => "gl330",
            Target::Gles300 => "gles300",
            Target::WebGl2 => "webgl2",
        }
    }

    /// The shaders lightc emits for this target. For the wgpu harness: the
    /// WGSL, the SPIR-V with `PointSize` (the harness draws point lists)
    /// and the GLSL 450 in wgpu's GL-backend convention with
    /// `gl_PointSize`. For a consumer: the GLSL a user gets, with the
    /// compile options' [`GlslOptions`] (the consumers' runners add
    /// `gl_PointSize` for point lists where GLES needs it:
    /// [`consumer::Programs`]).
    pub fn shaders(self, compiled: &Compiled) -> Result<Shaders, EmitError> {
        let glsl = GlslOptions {
            flip_y: true,
            point_size: true,
        };
        Ok(match self {
            Target::Wgsl => Shaders::Wgsl(compiled.wgsl()?),
            Target::SpirV => Shaders::SpirV(compiled.spirv_with(SpirvOptions {
                point_size: true,
                ..compiled.options().spirv
            })?),
            Target::Glsl => Shaders::Glsl {
                vertex: compiled.glsl_with(GLSL_VERSION, Stage::Vertex, glsl)?,
                fragment: compiled.glsl_with(GLSL_VERSION, Stage::Fragment, glsl)?,
            },
            Target::Gl330 | Target::Gles300 | Target::WebGl2 => {
                let version = self.glsl_version().expect("a GLSL target");
                Shaders::Glsl {
                    vertex: compiled.glsl(version, Stage::Vertex)?,
                    fragment: compiled.glsl(version, Stage::Fragment)?,
                }
            }
        })
    }
}

/// A validation failure that is not a numerical one.
#[derive(Debug, thiserror::Error)]
pub enum ValidateError {
    /// The harness or driver failed.
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
    /// A backend failed to emit the shaders.
    #[error(transparent)]
    Emit(#[from] EmitError),
    /// The emitted SPIR-V was not emitted for wgpu's Vulkan convention.
    #[error("{0}")]
    Setup(String),
    /// The GL or GLES context failed.
    #[error(transparent)]
    Gl(#[from] crate::gl::GlError),
    /// The browser failed.
    #[error(transparent)]
    WebGl(#[from] crate::webgl::WebGlError),
    /// A consumer refused the shaders (WebGL2: a compile or link error).
    #[error("{target}: {message}")]
    Consumer {
        /// The consumer's name.
        target: &'static str,
        /// Its message.
        message: String,
    },
}

/// One Vulkan and one GL device, opened when first asked for.
#[derive(Debug, Default)]
pub struct Devices {
    vulkan: std::sync::OnceLock<Result<Gpu, String>>,
    gl: std::sync::OnceLock<Result<Gpu, String>>,
}

impl Devices {
    /// No device opened yet.
    pub fn new() -> Devices {
        Devices::default()
    }

    /// The device for a backend, opening it on first use. GL is opened
    /// before Vulkan whichever is asked for first: the GL instance sets an
    /// environment variable Mesa reads (see [`Gpu::new`]), best done
    /// before any driver thread runs.
    pub fn get(&self, backend: Backend) -> Result<&Gpu, String> {
        let gl = self
            .gl
            .get_or_init(|| Gpu::new(Backend::Gl).map_err(|e| e.to_string()));
        let slot = match backend {
            Backend::Gl => gl,
            Backend::Vulkan => self
                .vulkan
                .get_or_init(|| Gpu::new(Backend::Vulkan).map_err(|e| e.to_string())),
        };
        slot.as_ref().map_err(Clone::clone)
    }
}

/// A compiled scene's textures and samplers as the runtime binds them,
/// with the spec's texels.
pub fn runtime_textures(compiled: &Compiled) -> crate::TextureSet {
    crate::TextureSet::of_program(compiled.program(), compiled.textures().clone())
}

pub(super) fn runtime_surface(surface: &Surface) -> crate::Surface {
    crate::Surface {
        texcoord: surface.texcoord.map(|x| x as f32),
        tangent: surface.tangent.map(|x| x as f32),
    }
}

pub(super) fn vertex(sample: &Sample) -> Vertex {
    Vertex {
        position: sample.position.map(|x| x as f32),
        normal: sample.normal.map(|x| x as f32),
    }
}

/// Validates a compiled scene on one target with the given plan: a wgpu
/// target on the backend's device from `devices`; a consumer in a GL or
/// GLES context opened for the call, or in one headless Chromium page.
pub fn validate(
    compiled: &Compiled,
    plan: &Plan,
    devices: &Devices,
    target: Target,
) -> Result<Report, ValidateError> {
    validate_with_constants(compiled, plan, devices, target, &[])
}

/// [`validate`], with values for the WGSL module's `override` constants:
/// the ubershader's switches in their override form (`lightc::uber`,
/// [`lightc::uber::Uber::constants`]).
pub fn validate_with_constants(
    compiled: &Compiled,
    plan: &Plan,
    devices: &Devices,
    target: Target,
    constants: &[(String, f64)],
) -> Result<Report, ValidateError> {
    let Some(backend) = target.backend() else {
        // A consumer runs GLSL, which has no `override` constants.
        return validate_consumer(compiled, plan, target);
    };
    let gpu = devices
        .get(backend)
        .map_err(|e| ValidateError::Runtime(RuntimeError::Mismatch(e)))?;
    if compiled.lowered().half && !gpu.has_f16() {
        return Err(ValidateError::Setup(format!(
            "the `Half` accuracy tier computes in f16, and the adapter {} has no \
             `Features::SHADER_F16`",
            gpu.adapter_name()
        )));
    }
    let mut report = plan.run_with_constants(compiled, gpu, target, constants)?;
    report.adapter = gpu.adapter_name();
    report.skipped_triangles = plan.skipped_triangles;
    Ok(report)
}

/// Validates on a consumer with no wgpu in front of it: the scene's GLSL
/// as its user gets it, which must be in GL's convention (not
/// `--glsl-flip-y`'s, which is for wgpu's GL backend).
pub fn validate_consumer(
    compiled: &Compiled,
    plan: &Plan,
    target: Target,
) -> Result<Report, ValidateError> {
    let mut reports = validate_consumers(&[(compiled, plan)], target)?;
    Ok(reports.remove(0))
}

/// [`validate_consumer`] for several compiled scenes and plans at once,
/// one report each, in order: one GL or GLES context for all of them, or
/// one WebGL2 page (one browser start).
pub fn validate_consumers(
    cases: &[(&Compiled, &Plan)],
    target: Target,
) -> Result<Vec<Report>, ValidateError> {
    let mut jobs = Vec::with_capacity(cases.len());
    for &(compiled, plan) in cases {
        if compiled.options().glsl.flip_y {
            return Err(ValidateError::Setup(format!(
                "GLSL emitted with --glsl-flip-y is for wgpu's GL backend, which flips y again; {} takes GL's own convention",
                target.name()
            )));
        }
        jobs.push(plan.job(compiled, target)?);
    }
    let (adapter, pixels) = if target == Target::WebGl2 {
        let outcome = crate::webgl::draw(&jobs)?;
        let pixels = outcome
            .jobs
            .into_iter()
            .map(|job| {
                job.map_err(|message| ValidateError::Consumer {
                    target: target.name(),
                    message,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        (outcome.description, pixels)
    } else {
        // `Plan::job` took only consumers: this is GL 3.3 or GLES 3.0.
        let api = if target == Target::Gl330 {
            crate::gl::Api::Gl33
        } else {
            crate::gl::Api::Gles30
        };
        let context = crate::gl::Context::new(api)?;
        let pixels = jobs
            .iter()
            .map(|job| context.draw(job))
            .collect::<Result<Vec<_>, _>>()?;
        (context.description().to_string(), pixels)
    };
    Ok(cases
        .iter()
        .zip(&jobs)
        .zip(&pixels)
        .map(|((&(compiled, plan), job), pixels)| {
            let mut report = plan.check_job(compiled, job, pixels);
            report.adapter = adapter.clone();
            report.skipped_triangles = plan.skipped_triangles;
            report
        })
        .collect())
}

/// What `validate` checks for one scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ValidateOptions {
    /// Samples per uniform set ([`samples()`]).
    pub samples: usize,
    /// Model-views checked ([`model_views`]): the spec's, then animated ones.
    pub model_views: usize,
    /// Triangles per model-view.
    pub triangles: usize,
    /// Check the other shading frequency too, not only the spec's.
    pub both_shadings: bool,
}

impl Default for ValidateOptions {
    fn default() -> Self {
        ValidateOptions {
            samples: 256,
            model_views: 4,
            triangles: 16,
            both_shadings: true,
        }
    }
}

/// The scenes `validate_scene` and `validate_module_scene` run, with
/// the samples and each scene's model-views' uniforms: the scene in its
/// own shading frequency (and the other, when asked and it has no maps),
/// each compiled with `compile_options`.
#[allow(clippy::type_complexity)]
fn compiled_cases(
    scene: &lightc::Scene,
    compile_options: &lightc::Options,
    options: &ValidateOptions,
) -> Result<(Vec<Sample>, Vec<(Compiled, Vec<Uniforms<f64>>)>), ValidateError> {
    let mut shadings = vec![scene.shading];
    // Texture maps need per-fragment shading: a textured scene has one.
    if options.both_shadings && !scene.textures.any() {
        shadings.push(match scene.shading {
            lightc::Shading::PerVertex => lightc::Shading::PerFragment,
            lightc::Shading::PerFragment => lightc::Shading::PerVertex,
        });
    }
    let samples = samples(scene, options.samples);
    let mut out = Vec::with_capacity(shadings.len());
    for shading in shadings {
        let scene = lightc::Scene {
            shading,
            ..scene.clone()
        };
        let compiled = lightc::compile(&scene, compile_options)
            .map_err(|e| ValidateError::Setup(e.to_string()))?;
        let defaults = compiled.default_uniforms();
        let uniforms: Vec<Uniforms<f64>> = model_views(&scene, options.model_views)
            .into_iter()
            .map(|mv| {
                let mut u = defaults.clone();
                u.set_model_view(mv);
                u
            })
            .collect();
        out.push((compiled, uniforms));
    }
    Ok((samples, out))
}

/// Validates a scene's module form on each backend (WGSL on Vulkan, and
/// through wgpu's GL backend): compiles it as a module (in both shading
/// frequencies, when asked), and draws the plan through a generated user
/// shader ([`UserShader::generate`] around the module's groups). One
/// report per frequency and backend, in that order.
pub fn validate_module_scene(
    scene: &lightc::Scene,
    compile_options: &lightc::Options,
    options: &ValidateOptions,
    devices: &Devices,
    backends: &[Backend],
) -> Result<Vec<Report>, ValidateError> {
    let compile_options = lightc::Options {
        form: lightc::abi::Form::Module,
        ..*compile_options
    };
    let (samples, cases) = compiled_cases(scene, &compile_options, options)?;
    let mut reports = Vec::new();
    for (compiled, uniforms) in &cases {
        let user = UserShader::generate(compiled, &UserChoice::around(compiled))?;
        let textured = !compiled.program().textures.is_empty();
        for &backend in backends {
            // The module runs as WGSL on either backend: the sampler
            // precision is that adapter's.
            let target = match backend {
                Backend::Vulkan => Target::Wgsl,
                Backend::Gl => Target::Glsl,
            };
            let plan = Plan::new(
                compiled,
                &samples,
                uniforms,
                PlanOptions {
                    points: true,
                    triangles: options.triangles,
                    limits: target_limits(textured, target, devices)?,
                },
            );
            reports.push(validate_module(compiled, &plan, devices, backend, &user)?);
        }
    }
    Ok(reports)
}

/// Validates a scene on each target: compiles it (in both shading
/// frequencies, when asked), plans the samples and model-views once per
/// frequency, and runs the plans on every target (a consumer's all in one
/// context or one browser page). One report per frequency and target,
/// frequency by frequency, each in `targets`' order.
pub fn validate_scene(
    scene: &lightc::Scene,
    compile_options: &lightc::Options,
    options: &ValidateOptions,
    devices: &Devices,
    targets: &[Target],
) -> Result<Vec<Report>, ValidateError> {
    let (samples, cases) = compiled_cases(scene, compile_options, options)?;
    let mut planned = Vec::with_capacity(cases.len());
    for (compiled, uniforms) in cases {
        // One plan per sampler precision: a textured program's bounds
        // depend on the adapter that runs it (a consumer's, on GL's rules).
        let textured = !compiled.program().textures.is_empty();
        let mut plans: Vec<(lightc::interp::bounds::Limits, Plan)> = Vec::new();
        for &target in targets {
            let limits = target_limits(textured, target, devices)?;
            if !plans.iter().any(|(l, _)| *l == limits) {
                let plan = Plan::new(
                    &compiled,
                    &samples,
                    &uniforms,
                    PlanOptions {
                        points: true,
                        triangles: options.triangles,
                        limits,
                    },
                );
                plans.push((limits, plan));
            }
        }
        planned.push((compiled, textured, plans));
    }
    // Per target, every frequency (a consumer's in one context or page);
    // then frequency by frequency, target by target.
    let mut by_target = Vec::with_capacity(targets.len());
    for &target in targets {
        let mut cases: Vec<(&Compiled, &Plan)> = Vec::with_capacity(planned.len());
        for (compiled, textured, plans) in &planned {
            let limits = target_limits(*textured, target, devices)?;
            let plan = &plans
                .iter()
                .find(|(l, _)| *l == limits)
                .expect("a plan for every target's limits was made above")
                .1;
            cases.push((compiled, plan));
        }
        by_target.push(if target.backend().is_some() {
            cases
                .iter()
                .map(|&(compiled, plan)| validate(compiled, plan, devices, target))
                .collect::<Result<Vec<_>, _>>()?
        } else {
            validate_consumers(&cases, target)?
        });
    }
    let mut reports = Vec::with_capacity(planned.len() * targets.len());
    let mut by_target: Vec<_> = by_target.into_iter().map(Vec::into_iter).collect();
    for _ in 0..planned.len() {
        for target_reports in &mut by_target {
            reports.extend(target_reports.next());
        }
    }
    Ok(reports)
}

/// The sampler precision a target's bounds assume: its adapter's on a wgpu
/// backend, [`consumer::CONSUMER_LIMITS`] in a consumer (whose context is
/// opened only when it draws); untextured programs need none.
fn target_limits(
    textured: bool,
    target: Target,
    devices: &Devices,
) -> Result<lightc::interp::bounds::Limits, ValidateError> {
    if !textured {
        return Ok(PlanOptions::default().limits);
    }
    Ok(match target.backend() {
        Some(backend) => devices
            .get(backend)
            .map_err(|e| ValidateError::Runtime(RuntimeError::Mismatch(e)))?
            .texture_limits(),
        None => consumer::CONSUMER_LIMITS,
    })
}
