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
//! read as BRDFs) and [`ir`] (to inspect what a scene compiled to); for
//! scenes that change at run time, [`key`] (the [`VariantKey`]), [`cache`]
//! (the [`Cache`]), [`uber`] (the ubershader) and [`batch`] (many scenes
//! across cores), described in `docs/variants.md`. The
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
pub mod batch;
pub mod bindings;
pub mod brdf;
pub mod build;
pub mod cache;
pub mod emit;
pub mod interp;
pub mod ir;
pub mod key;
#[doc(hidden)]
pub mod lighting;
#[doc(hidden)]
pub mod lower;
pub mod opt;
pub mod reference;
pub mod samples;
pub mod spec;
pub mod texture;
pub mod uber;

pub use cache::{Cache, CacheOptions, Lookup};
pub use emit::{EmitError, GlslOptions, GlslVersion, SpirvOptions, Stage};
pub use key::VariantKey;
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
    /// GLSL output options.
    pub glsl: GlslOptions,
    /// How far the shader is specialised to its scene; `Specialize::None`
    /// is the everything-on baseline.
    pub specialize: Specialize,
    /// Whole shaders (the default), or the lighting as WGSL functions for
    /// a renderer's own shaders (`docs/abi.md`, "Module form").
    pub form: abi::Form,
}

/// Any error lightc reports.
///
/// Its `Debug` is its `Display` without a leading `error: `, so that
/// `fn main() -> Result<(), lightc::Error>` prints one prefix, Rust's `Error: `.
#[derive(thiserror::Error)]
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

impl std::fmt::Debug for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let message = self.to_string();
        f.write_str(message.strip_prefix("error: ").unwrap_or(&message))
    }
}

/// A compiled scene: its IR and the validated naga module.
#[derive(Debug)]
pub struct Compiled {
    scene: Scene,
    options: Options,
    program: ir::Program,
    lowered: lower::Lowered,
    lowering: lower::LowerOptions,
    /// The spec's texels, made when first asked for (the shaders need none).
    textures: std::sync::OnceLock<interp::Textures>,
    /// The module lowered to GL's clip depth, for GL-convention GLSL:
    /// lowered on first use, so that WGSL and SPIR-V users never pay for it.
    gl_lowered: std::sync::OnceLock<Result<lower::Lowered, String>>,
}

/// Compiles a scene to its IR and a validated naga module.
pub fn compile(scene: &Scene, options: &Options) -> Result<Compiled, Error> {
    compile_program(scene, options, build_program(scene, options))
}

/// The scene's lighting program, built and optimised for `options`: the
/// first half of [`compile`], and all that a [`VariantKey`] needs.
pub fn build_program(scene: &Scene, options: &Options) -> ir::Program {
    lighting::build(
        scene,
        lighting::BuildOptions {
            specialize: options.specialize,
        },
    )
}

/// How [`compile`] lowers `scene`'s program: in the options' form, under
/// the scene's ABI, for its shading frequency, in WebGPU's clip depth.
pub(crate) fn lowering_for(scene: &Scene, options: &Options) -> lower::LowerOptions {
    lower::LowerOptions {
        abi: scene.abi.clone(),
        form: options.form,
        shading: scene.shading,
        ..lower::LowerOptions::default()
    }
}

/// The second half of [`compile`]: lowers a program built from `scene`
/// with `options` (by [`build_program`]) in the options' form under the
/// scene's ABI, and validates the module.
pub fn compile_program(
    scene: &Scene,
    options: &Options,
    program: ir::Program,
) -> Result<Compiled, Error> {
    let lowering = lowering_for(scene, options);
    let lowered = lower::lower_with(&program, &lowering)?;
    Ok(Compiled {
        scene: scene.clone(),
        options: *options,
        program,
        lowered,
        lowering,
        textures: std::sync::OnceLock::new(),
        gl_lowered: std::sync::OnceLock::new(),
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

    /// The variant key of this shader for `target` (`lightc::key`).
    pub fn key(&self, target: key::Target) -> VariantKey {
        key::of_lowering(&self.program, &self.options, &self.lowering, target)
    }

    /// The lighting IR.
    pub fn program(&self) -> &ir::Program {
        &self.program
    }

    /// The texels the spec's maps give, as the GPU holds them (formats and
    /// mip chains, `texture::Image`), indexed like `program().textures`:
    /// what previews, the GPU check and [`Compiled::eval`] bind. The
    /// shaders sample whatever the application binds instead.
    pub fn textures(&self) -> &interp::Textures {
        self.textures
            .get_or_init(|| self.scene.textures.images().into())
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

    /// A SPIR-V binary holding both entry points, with the options it was
    /// compiled with.
    pub fn spirv(&self) -> Result<Vec<u32>, EmitError> {
        emit::spirv(&self.lowered, self.options.spirv)
    }

    /// A SPIR-V binary with other output options (the validation harness
    /// asks for `point_size`).
    pub fn spirv_with(&self, options: SpirvOptions) -> Result<Vec<u32>, EmitError> {
        emit::spirv(&self.lowered, options)
    }

    /// The SPIR-V binary's disassembly.
    pub fn spirv_asm(&self) -> Result<String, EmitError> {
        emit::spirv_disassemble(&self.spirv()?)
    }

    /// GLSL for one stage, with the options it was compiled with.
    ///
    /// The `Half` tier is refused whatever the scene folds to: a scene
    /// whose lights all fold away computes nothing in f16, but the tier is
    /// what the spec asks for, and the answer must not depend on how much
    /// of the scene is constant (`docs/accuracy.md`).
    pub fn glsl(&self, version: GlslVersion, stage: Stage) -> Result<String, EmitError> {
        self.glsl_with(version, stage, self.options.glsl)
    }

    /// GLSL for one stage with other output options (the validation
    /// harness asks for wgpu's convention on wgpu's GL backend).
    pub fn glsl_with(
        &self,
        version: GlslVersion,
        stage: Stage,
        options: GlslOptions,
    ) -> Result<String, EmitError> {
        // The module form's refusal first: it has no GLSL in any tier.
        if self.scene.accuracy == Accuracy::Half && self.lowered.interface.module.is_none() {
            return Err(emit::half_glsl_error());
        }
        emit::glsl(self.lowered_for(options.depth())?, version, stage, options)
    }

    /// The module lowered to `depth`: the one [`Compiled::lowered`] holds,
    /// or GL's, lowered on first use.
    pub fn lowered_for(&self, depth: lower::ClipDepth) -> Result<&lower::Lowered, EmitError> {
        if depth == self.lowered.depth {
            return Ok(&self.lowered);
        }
        self.gl_lowered
            .get_or_init(|| {
                let options = lower::LowerOptions {
                    depth,
                    ..self.lowering.clone()
                };
                lower::lower_with(&self.program, &options).map_err(|e| e.to_string())
            })
            .as_ref()
            .map_err(|e| EmitError::Lower(e.clone()))
    }

    /// The colour at a sample, with the spec's `model_view` and the IR
    /// interpreter in the given precision.
    pub fn eval(&self, sample: &Sample, face: Face, precision: Precision) -> [f64; 4] {
        self.eval_with(sample, face, precision, &self.default_uniforms())
    }

    /// The uniform values the spec gives: its `model_view` (with the normal
    /// matrix), an identity projection, and every runtime parameter's value
    /// (0 for an ubershader's switches: every light off).
    pub fn default_uniforms(&self) -> interp::Uniforms<f64> {
        let mut params: Vec<[f64; 4]> = self
            .scene
            .dynamic
            .iter()
            .map(|p| p.value(&self.scene))
            .collect();
        params.resize(self.program.params.len(), [0.0; 4]);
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
    /// explicit uniform values, the spec's texels bound. The sample is a
    /// fragment on its own: a map's coordinate has no derivatives, so it
    /// is magnified and reads level 0 ([`Compiled::eval_quad`] has them).
    pub fn eval_at(
        &self,
        sample: &Sample,
        surface: &Surface,
        face: Face,
        precision: Precision,
        uniforms: &interp::Uniforms<f64>,
    ) -> [f64; 4] {
        let lane = [(*sample, *surface)];
        self.eval_lanes(&lane, face, precision, uniforms, self.textures())[0]
    }

    /// The colours of a 2 × 2 quad of fragments (lane order `(x, y)`,
    /// `(x + 1, y)`, `(x, y + 1)`, `(x + 1, y + 1)`), each at its sample
    /// and surface, with `textures` bound (`Compiled::textures` for the
    /// spec's): a map's coordinate takes its derivatives from the lanes'
    /// differences, as a GPU's do, so the level of detail and the filter
    /// between levels are those a triangle through the lanes would see.
    pub fn eval_quad(
        &self,
        lanes: &[(Sample, Surface); 4],
        face: Face,
        precision: Precision,
        uniforms: &interp::Uniforms<f64>,
        textures: &interp::Textures,
    ) -> [[f64; 4]; 4] {
        let out = self.eval_lanes(lanes, face, precision, uniforms, textures);
        [out[0], out[1], out[2], out[3]]
    }

    fn eval_lanes(
        &self,
        lanes: &[(Sample, Surface)],
        face: Face,
        precision: Precision,
        uniforms: &interp::Uniforms<f64>,
        textures: &interp::Textures,
    ) -> Vec<[f64; 4]> {
        fn env<R: ir::Real>(
            (sample, surface): &(Sample, Surface),
            front_facing: bool,
            uniforms: &interp::Uniforms<f64>,
            textures: &interp::Textures,
        ) -> interp::Env<R> {
            interp::Env {
                position: sample.position.map(R::of),
                normal: sample.normal.map(R::of),
                texcoord: surface.texcoord.map(R::of),
                tangent: surface.tangent.map(R::of),
                front_facing,
                uniforms: uniforms.to::<R>(),
                textures: textures.clone(),
            }
        }
        fn run<R: ir::Real>(
            program: &ir::Program,
            lanes: &[(Sample, Surface)],
            front_facing: bool,
            uniforms: &interp::Uniforms<f64>,
            textures: &interp::Textures,
        ) -> Vec<[f64; 4]> {
            let color = |values: &[interp::Value<R>]| {
                values[program.color.index()]
                    .as_vec4()
                    .map(|x: R| x.to_f64())
            };
            if let [a, b, c, d] = lanes {
                let envs = [a, b, c, d].map(|l| env::<R>(l, front_facing, uniforms, textures));
                let none: [Vec<(ir::Handle, interp::Value<R>)>; 4] = Default::default();
                interp::eval_quad(program, &envs, &none)
                    .iter()
                    .map(|v| color(v))
                    .collect()
            } else {
                lanes
                    .iter()
                    .map(|l| {
                        let e = env::<R>(l, front_facing, uniforms, textures);
                        color(&interp::eval_all(program, &e, &[]))
                    })
                    .collect()
            }
        }
        let front_facing = face == Face::Front;
        match precision {
            Precision::F64 => run::<f64>(&self.program, lanes, front_facing, uniforms, textures),
            Precision::F32 => run::<f32>(&self.program, lanes, front_facing, uniforms, textures),
        }
    }
}
