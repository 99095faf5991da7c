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
//! rasterizer covers and interpolates, `run.rs` draws a plan and checks
//! it, `report.rs` holds the outcome and `samples.rs` the inputs.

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
use lightc::{Compiled, EmitError, GlslVersion, Sample, Stage, Surface};
use report::Report;
use samples::{model_views, samples};

/// The GLSL version validated on the GL backend: desktop 450, the version
/// whose uniform block carries `layout(binding = 0)`. wgpu's GL
/// passthrough does no reflection, so a block must say its binding.
pub const GLSL_VERSION: GlslVersion = GlslVersion::Desktop(450);

/// A shader language and the driver path it is run on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Target {
    /// WGSL through wgpu's WGSL front end, on Vulkan.
    Wgsl,
    /// The exact SPIR-V words, through passthrough, on Vulkan.
    SpirV,
    /// The exact GLSL 450 text, through passthrough, on GL (EGL).
    Glsl,
}

impl Target {
    /// Every target.
    pub const ALL: [Target; 3] = [Target::Wgsl, Target::SpirV, Target::Glsl];

    /// Whether lightc compiles a tier to this target: GLSL takes every
    /// tier but `Half`, whose f16 it cannot express.
    pub fn accepts(self, accuracy: lightc::Accuracy) -> bool {
        !(self == Target::Glsl && accuracy == lightc::Accuracy::Half)
    }

    /// The targets that take a tier, in [`Target::ALL`]'s order.
    pub fn accepting(accuracy: lightc::Accuracy) -> Vec<Target> {
        Target::ALL
            .into_iter()
            .filter(|t| t.accepts(accuracy))
            .collect()
    }

    /// The backend this target runs on.
    pub fn backend(self) -> Backend {
        match self {
            Target::Wgsl | Target::SpirV => Backend::Vulkan,
            Target::Glsl => Backend::Gl,
        }
    }

    /// The name the CLI uses: `wgsl`, `spirv`, `glsl`.
    pub fn name(self) -> &'static str {
        match self {
            Target::Wgsl => "wgsl",
            Target::SpirV => "spirv",
            Target::Glsl => "glsl",
        }
    }

    /// The shaders lightc emits for this target, as the runtime takes them.
    pub fn shaders(self, compiled: &Compiled) -> Result<Shaders, EmitError> {
        Ok(match self {
            Target::Wgsl => Shaders::Wgsl(compiled.wgsl()?),
            Target::SpirV => Shaders::SpirV(compiled.spirv()?),
            Target::Glsl => Shaders::Glsl {
                vertex: compiled.glsl(GLSL_VERSION, Stage::Vertex)?,
                fragment: compiled.glsl(GLSL_VERSION, Stage::Fragment)?,
            },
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

/// A program's textures as the runtime uploads them: the spec's texels
/// rounded to `f32`, which `Rgba32Float` then holds exactly.
pub fn runtime_textures(program: &lightc::ir::Program) -> Vec<crate::Texture> {
    program
        .textures
        .iter()
        .map(|t| crate::Texture {
            binding: t.binding,
            width: t.width,
            height: t.height,
            layers: t.layers,
            texels: t.texels.iter().map(|c| c.map(|x| x as f32)).collect(),
        })
        .collect()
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

/// Validates a compiled scene on one target with the given plan, opening
/// the backend's device from `devices`.
pub fn validate(
    compiled: &Compiled,
    plan: &Plan,
    devices: &Devices,
    target: Target,
) -> Result<Report, ValidateError> {
    let gpu = devices
        .get(target.backend())
        .map_err(|e| ValidateError::Runtime(RuntimeError::Mismatch(e)))?;
    if compiled.lowered().half && !gpu.has_f16() {
        return Err(ValidateError::Setup(format!(
            "the `Half` accuracy tier computes in f16, and the adapter {} has no \
             `Features::SHADER_F16`",
            gpu.adapter_name()
        )));
    }
    let mut report = plan.run(compiled, gpu, target)?;
    report.adapter = gpu.adapter_name();
    report.skipped_triangles = plan.skipped_triangles;
    Ok(report)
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

/// The scenes and plans `validate_scene` and `validate_module_scene` run:
/// the scene in its own shading frequency (and the other, when asked and
/// it has no maps), each compiled with `compile_options` and planned.
fn planned(
    scene: &lightc::Scene,
    compile_options: &lightc::Options,
    options: &ValidateOptions,
) -> Result<Vec<(Compiled, Plan)>, ValidateError> {
    let mut shadings = vec![scene.shading];
    // Texture maps need per-fragment shading: a textured scene has one.
    if options.both_shadings && !scene.textures.any() {
        shadings.push(match scene.shading {
            lightc::Shading::PerVertex => lightc::Shading::PerFragment,
            lightc::Shading::PerFragment => lightc::Shading::PerVertex,
        });
    }
    let samples = samples(scene, options.samples);
    let mut out = Vec::new();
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
        let plan = Plan::new(
            &compiled,
            &samples,
            &uniforms,
            PlanOptions {
                points: true,
                triangles: options.triangles,
            },
        );
        out.push((compiled, plan));
    }
    Ok(out)
}

/// Validates a scene's module form on each backend (WGSL on Vulkan, and
/// through wgpu's GL backend): compiles it as a module (in both shading
/// frequencies, when asked), and draws the plan through a generated user
/// shader ([`UserShader::generate`] around the module's groups). One
/// report per backend and frequency, in that order.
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
    let mut reports = Vec::new();
    for (compiled, plan) in planned(scene, &compile_options, options)? {
        let user = UserShader::generate(&compiled, &UserChoice::around(&compiled))?;
        for &backend in backends {
            reports.push(validate_module(&compiled, &plan, devices, backend, &user)?);
        }
    }
    Ok(reports)
}

/// Validates a scene on each target: compiles it (in both shading
/// frequencies, when asked), plans the samples and model-views once per
/// frequency, and runs the plan on every target. One report per target
/// and frequency, in that order.
pub fn validate_scene(
    scene: &lightc::Scene,
    compile_options: &lightc::Options,
    options: &ValidateOptions,
    devices: &Devices,
    targets: &[Target],
) -> Result<Vec<Report>, ValidateError> {
    let mut reports = Vec::new();
    for (compiled, plan) in planned(scene, compile_options, options)? {
        for &target in targets {
            reports.push(validate(&compiled, &plan, devices, target)?);
        }
    }
    Ok(reports)
}
