//! lightc compiles a declarative lighting spec, written in RON, to GPU
//! shaders: WGSL, SPIR-V and GLSL, lit per vertex or per fragment by
//! OpenGL's fixed-function equation and its extensions, and specialised to
//! the scene (terms it makes zero are not in the shader, constants fold).
//!
//! # From a build script
//!
//! Most users want [`build::Builder`]: specs in, a Rust module per spec in
//! `OUT_DIR` out, with the shaders as constants and a typed uniform struct.
//!
//! ```no_run
//! // build.rs; Cargo.toml: [build-dependencies] lightc = { path = "…/compiler" }
//! fn main() -> Result<(), lightc::build::BuildError> {
//!     lightc::build::Builder::new().spec("specs/scene.ron").generate()?;
//!     Ok(())
//! }
//! ```
//!
//! and in the crate `mod scene { include!(concat!(env!("OUT_DIR"), "/scene.rs")); }`
//! (`docs/bindings.md`).
//!
//! # As a library
//!
//! [`spec::parse`] or [`spec::load`] gives a checked [`Scene`]; [`compile`]
//! gives a [`Compiled`], which emits each target ([`Compiled::wgsl`],
//! [`Compiled::spirv`], [`Compiled::spirv_asm`], [`Compiled::glsl`]) and
//! evaluates the lighting with the IR interpreter ([`Compiled::eval`]), so
//! a test can take its expected colours from the same model the shader
//! was compiled from. [`reference::shade`] is an independent f64 model of
//! GL's equation.
//!
//! ```
//! let scene = lightc::spec::parse(b"Scene()", "inline.ron").unwrap();
//! let compiled = lightc::compile(&scene, &lightc::Options::default()).unwrap();
//! let wgsl = compiled.wgsl().unwrap();
//! assert!(wgsl.contains("fn vs_main"));
//!
//! // GL's defaults at the origin, facing the light: 0 + 0.2·0.2 + 0.8·1·1.
//! let sample = lightc::Sample { position: [0.0; 3], normal: [0.0, 0.0, 1.0] };
//! let rgba = compiled.eval(&sample, lightc::Face::Front, lightc::Precision::F64);
//! assert_eq!(rgba.map(|c| c as f32), [0.84, 0.84, 0.84, 1.0]);
//! ```
//!
//! # The pipeline
//!
//! ```text
//!  RON text ─spec─▶ Scene ─lighting─▶ ir::Program ─opt─▶ ir::Program ─lower─▶ naga::Module ─emit─▶ WGSL
//!                     │                                       │                                     SPIR-V
//!                     ▼                                       ▼                                     GLSL
//!               reference (f64)                        interp (f64, f32)
//! ```
//!
//! A spec's `abi: (...)` chooses how the shaders meet the application
//! ([`abi::Abi`]; [`Compiled::interface`] is what they then bind), and
//! [`Options::form`] = [`abi::Form::Module`] writes the lighting as WGSL
//! functions for a renderer's own shaders (`docs/abi.md`).
//!
//! The public modules are the interface: [`spec`] (the format and its
//! errors), [`abi`] (what an application binds), [`emit`]'s options,
//! [`interp`] and [`reference`](mod@reference) (the two evaluators), [`bindings`] and
//! [`build`], [`samples`] (the `eval` file format), [`brdf`] (the models
//! read as BRDFs) and [`ir`] (to inspect what a scene compiled to). The
//! stages behind them (`lighting`, `lower`) are hidden from these docs:
//! they are public only for the workspace's runtime and tests.
//!
//! The references: `docs/spec-format.md` (every field), `docs/abi.md`
//! (entry points, vertex inputs, the uniform block), `docs/bindings.md`,
//! `docs/accuracy.md` (the accuracy tiers), `docs/tolerances.md` (the
//! GPU check's bounds), `docs/specialization.md`, and `ARCHITECTURE.md`.
//! The GPU check itself is the crate `lightc-runtime`; the `lightc`
//! binary is `lightc-cli`.

pub mod abi;
pub mod bindings;
pub mod brdf;
pub mod build;
pub mod emit;
pub mod interp;
pub mod ir;
#[doc(hidden)]
pub mod lighting;
#[doc(hidden)]
pub mod lower;
pub mod opt;
pub mod reference;
pub mod samples;
pub mod spec;

pub use emit::{EmitError, GlslVersion, SpirvOptions, Stage};
pub use lighting::Specialize;
pub use lower::LowerError;
pub use spec::{Accuracy, Light, LightShape, Material, Model, Scene, Shading, SpecError};

/// Which face of a primitive is being lit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Face {
    /// The front face, lit with the front material.
    #[default]
    Front,
    /// The back face: with `two_side`, the back material and the negated normal;
    /// without it, the same colour as the front.
    Back,
}

/// The arithmetic the interpreter evaluates in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Precision {
    /// f64 throughout: held to the reference model.
    #[default]
    F64,
    /// f32, rounded after every operation, as a GPU computes.
    F32,
}

/// One point to evaluate the lighting at, in object space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The object-space position.
    pub position: [f64; 3],
    /// The object-space normal (not necessarily unit).
    pub normal: [f64; 3],
}

/// The texture-space attributes at a sample, for textured scenes
/// (`docs/abi.md`: the vertex input at location 2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// The texture coordinate `(u, v)`.
    pub texcoord: [f64; 2],
    /// The object-space tangent (along `+u`) and, in `w`, the bitangent's
    /// sign: `B = w · (N × T)` (location 3).
    pub tangent: [f64; 4],
}

impl Default for Surface {
    /// `(u, v) = (0, 0)`, tangent `+x` with a right-handed frame (`w = 1`).
    fn default() -> Self {
        Surface {
            texcoord: [0.0; 2],
            tangent: [1.0, 0.0, 0.0, 1.0],
        }
    }
}

/// Compilation options.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    /// SPIR-V output options.
    pub spirv: SpirvOptions,
    /// How far the shader is specialised to its scene; `Specialize::None`
    /// is the everything-on baseline.
    pub specialize: Specialize,
    /// Whole shaders (the default), or the lighting as WGSL functions for
    /// a renderer's own shaders (`docs/abi.md`, "Module form").
    pub form: abi::Form,
}

/// Any error lightc reports.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The spec is invalid.
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// Lowering failed (a lightc bug, reported rather than panicking).
    #[error(transparent)]
    Lower(#[from] LowerError),
    /// A backend failed.
    #[error(transparent)]
    Emit(#[from] EmitError),
}

/// A compiled scene: its IR and the validated naga module.
#[derive(Debug)]
pub struct Compiled {
    scene: Scene,
    options: Options,
    program: ir::Program,
    lowered: lower::Lowered,
}

/// Compiles a scene to its IR and a validated naga module.
pub fn compile(scene: &Scene, options: &Options) -> Result<Compiled, Error> {
    let program = lighting::build(
        scene,
        lighting::BuildOptions {
            specialize: options.specialize,
        },
    );
    let lowered = lower::lower_with(&program, &scene.abi, options.form, scene.shading)?;
    Ok(Compiled {
        scene: scene.clone(),
        options: *options,
        program,
        lowered,
    })
}

/// Loads the spec at `path` and compiles it.
pub fn compile_file(
    path: impl AsRef<std::path::Path>,
    options: &Options,
) -> Result<Compiled, Error> {
    let scene = spec::load(path.as_ref())?;
    compile(&scene, options)
}

impl Compiled {
    /// The scene this was compiled from.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The options it was compiled with.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// The lighting IR.
    pub fn program(&self) -> &ir::Program {
        &self.program
    }

    /// The validated naga module and its analysis.
    pub fn lowered(&self) -> &lower::Lowered {
        &self.lowered
    }

    /// The IR as text.
    pub fn ir_text(&self) -> String {
        self.program.to_string()
    }

    /// WGSL for both entry points.
    pub fn wgsl(&self) -> Result<String, EmitError> {
        emit::wgsl(&self.lowered)
    }

    /// A SPIR-V binary holding both entry points.
    pub fn spirv(&self) -> Result<Vec<u32>, EmitError> {
        emit::spirv(&self.lowered, self.options.spirv)
    }

    /// The SPIR-V binary's disassembly.
    pub fn spirv_asm(&self) -> Result<String, EmitError> {
        emit::spirv_disassemble(&self.spirv()?)
    }

    /// GLSL for one stage.
    pub fn glsl(&self, version: GlslVersion, stage: Stage) -> Result<String, EmitError> {
        emit::glsl(&self.lowered, version, stage)
    }

    /// The colour at a sample, with the spec's `model_view` and the IR
    /// interpreter in the given precision.
    pub fn eval(&self, sample: &Sample, face: Face, precision: Precision) -> [f64; 4] {
        self.eval_with(sample, face, precision, &self.default_uniforms())
    }

    /// The uniform values the spec gives: its `model_view` (with the normal
    /// matrix), an identity projection, and every runtime parameter's value.
    pub fn default_uniforms(&self) -> interp::Uniforms<f64> {
        let params = self
            .scene
            .dynamic
            .iter()
            .map(|p| p.value(&self.scene))
            .collect();
        interp::Uniforms::for_model_view(self.scene.model_view, params)
    }

    /// The uniform block's layout (`docs/abi.md`); no members when the
    /// shaders declare no block (the transforms elsewhere and no runtime
    /// parameters).
    pub fn uniform_layout(&self) -> &abi::UniformLayout {
        &self.lowered.layout
    }

    /// What the shaders bind under the scene's ABI: entry points,
    /// attributes, every resource's group and binding, and the module
    /// form's functions.
    pub fn interface(&self) -> &abi::Interface {
        &self.lowered.interface
    }

    /// The ABI the shaders were compiled with (the spec's `abi`).
    pub fn abi(&self) -> &abi::Abi {
        &self.lowered.abi
    }

    /// The bytes of a transforms struct (`transforms: User(...)`, or a
    /// renderer's own): `model_view`, `projection` and `normal_matrix` at
    /// offsets 0, 64 and 128 in WGSL's uniform layout, 176 bytes.
    pub fn transforms_bytes(&self, uniforms: &interp::Uniforms<f64>) -> Vec<u8> {
        let mut bytes = vec![0u8; abi::TRANSFORMS_SIZE as usize];
        let mut put = |offset: usize, values: &[f64]| {
            for (i, &v) in values.iter().enumerate() {
                let at = offset + 4 * i;
                bytes[at..at + 4].copy_from_slice(&(v as f32).to_le_bytes());
            }
        };
        put(0, uniforms.model_view.as_flattened());
        put(64, uniforms.projection.as_flattened());
        for (c, column) in uniforms.normal_matrix.iter().enumerate() {
            put(128 + 16 * c, column);
        }
        bytes
    }

    /// The bytes of every uniform buffer the whole shaders read, in the
    /// interface's order (the order of `lightc_runtime`'s `Layout::of`):
    /// the uniform block when declared, then the transforms struct when
    /// the ABI has one.
    pub fn draw_bytes(&self, uniforms: &interp::Uniforms<f64>) -> Vec<u8> {
        let mut bytes = Vec::new();
        if self.lowered.interface.uniforms().is_some() {
            bytes.extend(self.uniform_bytes(uniforms));
        }
        if self.lowered.interface.transforms().is_some() {
            bytes.extend(self.transforms_bytes(uniforms));
        }
        bytes
    }

    /// The runtime parameters, in uniform-block order.
    pub fn params(&self) -> &[spec::Param] {
        &self.scene.dynamic
    }

    /// The uniform block's bytes for these values: little-endian f32s at
    /// the layout's offsets, padding zeroed.
    pub fn uniform_bytes(&self, uniforms: &interp::Uniforms<f64>) -> Vec<u8> {
        let layout = &self.lowered.layout;
        let mut bytes = vec![0u8; layout.size as usize];
        let mut put = |offset: u32, values: &[f64]| {
            for (i, &v) in values.iter().enumerate() {
                let at = offset as usize + 4 * i;
                bytes[at..at + 4].copy_from_slice(&(v as f32).to_le_bytes());
            }
        };
        for member in &layout.members {
            match member.uniform {
                ir::Uniform::ModelView => put(member.offset, uniforms.model_view.as_flattened()),
                ir::Uniform::Projection => put(member.offset, uniforms.projection.as_flattened()),
                ir::Uniform::NormalMatrix => {
                    for (c, column) in uniforms.normal_matrix.iter().enumerate() {
                        put(member.offset + 16 * c as u32, column);
                    }
                }
                ir::Uniform::Param { index, width } => {
                    put(
                        member.offset,
                        &uniforms.params[index as usize][..width as usize],
                    );
                }
            }
        }
        bytes
    }

    /// The colour at a sample with explicit uniform values.
    pub fn eval_with(
        &self,
        sample: &Sample,
        face: Face,
        precision: Precision,
        uniforms: &interp::Uniforms<f64>,
    ) -> [f64; 4] {
        self.eval_at(sample, &Surface::default(), face, precision, uniforms)
    }

    /// The colour at a sample with its texture-space attributes and
    /// explicit uniform values.
    pub fn eval_at(
        &self,
        sample: &Sample,
        surface: &Surface,
        face: Face,
        precision: Precision,
        uniforms: &interp::Uniforms<f64>,
    ) -> [f64; 4] {
        let front_facing = face == Face::Front;
        match precision {
            Precision::F64 => {
                let env = interp::Env {
                    position: sample.position,
                    normal: sample.normal,
                    texcoord: surface.texcoord,
                    tangent: surface.tangent,
                    front_facing,
                    uniforms: uniforms.clone(),
                };
                interp::eval(&self.program, &env)
            }
            Precision::F32 => {
                let env = interp::Env {
                    position: sample.position.map(|x| x as f32),
                    normal: sample.normal.map(|x| x as f32),
                    texcoord: surface.texcoord.map(|x| x as f32),
                    tangent: surface.tangent.map(|x| x as f32),
                    front_facing,
                    uniforms: uniforms.to::<f32>(),
                };
                interp::eval(&self.program, &env).map(f64::from)
            }
        }
    }
}
