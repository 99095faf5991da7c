//! From a validated module to text and binaries: WGSL, SPIR-V (binary and
//! disassembly) and GLSL (one stage per file).
//!
//! Every backend's options are spelled out here in full rather than taken
//! from naga's `Default`s: naga's SPIR-V default adds debug info in debug
//! builds only, which would make the output depend on how lightc was built.

use std::fmt;
use std::str::FromStr;

use rspirv::binary::Disassemble;

use crate::abi;
use crate::lower::{ClipDepth, Lowered};

/// An emitter failure.
#[derive(Debug, thiserror::Error)]
pub enum EmitError {
    /// naga's WGSL writer failed.
    #[error("WGSL backend: {0}")]
    Wgsl(#[from] naga::back::wgsl::Error),
    /// naga's SPIR-V writer failed.
    #[error("SPIR-V backend: {0}")]
    Spirv(#[from] naga::back::spv::Error),
    /// naga's GLSL writer failed.
    #[error("GLSL backend: {0}")]
    Glsl(#[from] naga::back::glsl::Error),
    /// The SPIR-V words could not be read back for disassembly.
    #[error("SPIR-V disassembly: {0}")]
    Disassembly(String),
    /// The module form is WGSL only.
    #[error(
        "the module form is WGSL only: {reason}; allowed: `--target wgsl` with \
         `--form module`, or whole shaders (`--form whole`) for {target}"
    )]
    ModuleForm {
        /// The target asked for.
        target: &'static str,
        /// Why the target has no module form.
        reason: &'static str,
    },
    /// The module was lowered for another clip-space depth than the target
    /// writes (a caller's mistake: `Compiled` picks the right module).
    #[error("{target} needs a module lowered with {expected:?} clip depth, not {found:?}")]
    ClipDepth {
        /// The target.
        target: &'static str,
        /// The depth the target's options need.
        expected: ClipDepth,
        /// The module's.
        found: ClipDepth,
    },
    /// Lowering the module for GL's clip depth failed (a lightc bug).
    #[error("lowering for GL's clip space: {0}")]
    Lower(String),
    /// The scene's accuracy tier cannot be expressed in this target.
    #[error(
        "the `{tier}` accuracy tier cannot be compiled to {target}: {reason}; \
         allowed: {allowed}"
    )]
    Unsupported {
        /// The tier, as the spec writes it.
        tier: &'static str,
        /// The target.
        target: &'static str,
        /// Why not.
        reason: &'static str,
        /// What would work instead.
        allowed: &'static str,
    },
}

/// A shader stage, for the one-stage-per-file GLSL output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    /// The vertex stage (`.vert`).
    Vertex,
    /// The fragment stage (`.frag`).
    Fragment,
}

impl Stage {
    /// Both stages, vertex first.
    pub const ALL: [Stage; 2] = [Stage::Vertex, Stage::Fragment];

    /// The conventional file extension: `vert` or `frag`.
    pub fn extension(self) -> &'static str {
        match self {
            Stage::Vertex => "vert",
            Stage::Fragment => "frag",
        }
    }

    fn naga(self) -> naga::ShaderStage {
        match self {
            Stage::Vertex => naga::ShaderStage::Vertex,
            Stage::Fragment => naga::ShaderStage::Fragment,
        }
    }
}

/// A GLSL dialect and version.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlslVersion {
    /// Desktop core GLSL: 330, 400, 410, 420, 430, 440, 450 or 460.
    Desktop(u16),
    /// GLSL ES: 300, 310 or 320.
    Es(u16),
}

impl GlslVersion {
    /// The versions lightc supports, in the form `FromStr` reads.
    pub const SUPPORTED: &'static str =
        "330, 400, 410, 420, 430, 440, 450, 460, 300es, 310es, 320es";

    fn naga(self) -> naga::back::glsl::Version {
        match self {
            GlslVersion::Desktop(v) => naga::back::glsl::Version::Desktop(v),
            GlslVersion::Es(v) => naga::back::glsl::Version::new_gles(v),
        }
    }
}

impl Default for GlslVersion {
    fn default() -> Self {
        GlslVersion::Desktop(330)
    }
}

impl fmt::Display for GlslVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GlslVersion::Desktop(v) => write!(f, "{v}"),
            GlslVersion::Es(v) => write!(f, "{v}es"),
        }
    }
}

impl FromStr for GlslVersion {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || {
            format!(
                "unsupported GLSL version `{s}`; supported: {}",
                GlslVersion::SUPPORTED
            )
        };
        let (digits, es) = match s.strip_suffix("es").or_else(|| s.strip_suffix(" es")) {
            Some(d) => (d, true),
            None => (s, false),
        };
        let v: u16 = digits.parse().map_err(|_| bad())?;
        let ok = if es {
            matches!(v, 300 | 310 | 320)
        } else {
            matches!(v, 330 | 400 | 410 | 420 | 430 | 440 | 450 | 460)
        };
        if !ok {
            return Err(bad());
        }
        Ok(if es {
            GlslVersion::Es(v)
        } else {
            GlslVersion::Desktop(v)
        })
    }
}

/// SPIR-V output options.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SpirvOptions {
    /// Negate the clip-space y, for a Vulkan consumer with a positive
    /// viewport height. Off by default: wgpu (and the WebGPU convention the
    /// WGSL output follows) flips with a negative viewport instead.
    pub flip_y: bool,
    /// Write `PointSize = 1` in the vertex stage, for drawing point lists:
    /// Vulkan (before `maintenance5`) leaves a point's size undefined when
    /// nothing writes it. Off by default, because SPIRV-Cross cannot
    /// translate the builtin to HLSL (`docs/abi.md`).
    pub point_size: bool,
}

/// GLSL output options.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct GlslOptions {
    /// wgpu's GL-backend convention instead of GL's: negate the clip-space
    /// y (wgpu's GL backend renders upside down and flips when it
    /// presents), which also reverses the winding on screen. Off by
    /// default: the GLSL is for a plain GL or WebGL2 context, y up.
    pub flip_y: bool,
    /// Write `gl_PointSize = 1` in the vertex stage, for drawing point
    /// lists: GLES and WebGL2 leave a point's size undefined when nothing
    /// writes it (desktop GL takes `glPointSize` unless
    /// `GL_PROGRAM_POINT_SIZE` is on). Off by default.
    pub point_size: bool,
}

impl GlslOptions {
    /// The clip-space depth of the module the GLSL writer must be given:
    /// WebGPU's for the wgpu convention, which naga's coordinate
    /// adjustment remaps; GL's for GL's own, which the module writes.
    pub fn depth(self) -> ClipDepth {
        if self.flip_y {
            ClipDepth::ZeroToOne
        } else {
            ClipDepth::MinusOneToOne
        }
    }
}

/// WGSL source for both entry points, or, in the module form, the
/// functions after a header: the `#define_import_path` line when the ABI
/// names one (naga_oil), and a comment listing each function.
pub fn wgsl(lowered: &Lowered) -> Result<String, EmitError> {
    if lowered.depth != ClipDepth::ZeroToOne {
        return Err(EmitError::ClipDepth {
            target: "WGSL",
            expected: ClipDepth::ZeroToOne,
            found: lowered.depth,
        });
    }
    let text = naga::back::wgsl::write_string(
        &lowered.module,
        &lowered.info,
        naga::back::wgsl::WriterFlags::empty(),
    )?;
    Ok(match &lowered.interface.module {
        Some(functions) => module_header(lowered, functions) + &text,
        None => text,
    })
}

/// The module form's header (see [`wgsl`]).
fn module_header(lowered: &Lowered, functions: &abi::ModuleInterface) -> String {
    let mut out = String::new();
    if let Some(path) = &lowered.abi.import_path {
        out.push_str(&format!("#define_import_path {path}\n\n"));
    }
    out.push_str("// lightc's lighting as functions (docs/abi.md, \"Module form\"):\n");
    for function in &functions.functions {
        out.push_str(&format!(
            "//   {}\n",
            function.signature(functions.colors.as_deref())
        ));
    }
    out.push_str("// Eye-space arguments are in the space of the spec's lights.\n\n");
    out
}

/// A SPIR-V 1.0 module holding both entry points.
pub fn spirv(lowered: &Lowered, options: SpirvOptions) -> Result<Vec<u32>, EmitError> {
    if lowered.interface.module.is_some() {
        return Err(EmitError::ModuleForm {
            target: "SPIR-V",
            reason: "a SPIR-V module without entry points needs the `Linkage` capability, \
                     which Vulkan does not accept and naga's SPIR-V writer does not write",
        });
    }
    if lowered.depth != ClipDepth::ZeroToOne {
        return Err(EmitError::ClipDepth {
            target: "SPIR-V",
            expected: ClipDepth::ZeroToOne,
            found: lowered.depth,
        });
    }
    spirv_of(&lowered.module, &lowered.info, options)
}

/// Any validated naga module as SPIR-V, with exactly the options [`spirv`]
/// uses: so that a baseline written by hand (in WGSL, through naga's
/// front end) is compared with lightc's output on equal terms.
pub fn spirv_of(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    options: SpirvOptions,
) -> Result<Vec<u32>, EmitError> {
    use naga::back::spv::WriterFlags;
    let mut flags = WriterFlags::LABEL_VARYINGS;
    // `PointSize = 1` only when asked: `lightc validate` draws point lists
    // (wgpu forces it into every module it writes itself), but SPIRV-Cross
    // refuses the builtin in HLSL ("Unsupported builtin in HLSL: 1").
    if options.point_size {
        flags |= WriterFlags::FORCE_POINT_SIZE;
    }
    if options.flip_y {
        flags |= WriterFlags::ADJUST_COORDINATE_SPACE;
    }
    let spv_options = naga::back::spv::Options {
        lang_version: (1, 0),
        flags,
        // lightc's shader I/O is f32 in every tier, so an f16 module needs
        // no `StorageInputOutput16`. (naga declares the two 16-bit buffer
        // capabilities with any f16 type; wgpu's `SHADER_F16` includes them.)
        use_storage_input_output_16: false,
        ..naga::back::spv::Options::default()
    };
    Ok(naga::back::spv::write_vec(
        module,
        info,
        &spv_options,
        None,
    )?)
}

/// Instruction counts of a SPIR-V module.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpirvCounts {
    /// Every instruction after the header: capabilities, types, constants,
    /// decorations, variables and code.
    pub total: usize,
    /// The instructions inside functions (`OpFunction` to `OpFunctionEnd`):
    /// the code that runs per vertex and per fragment.
    pub code: usize,
}

/// Counts a SPIR-V module's instructions.
///
/// Each instruction's first word holds its length in words in the high 16
/// bits and its opcode in the low 16; a malformed length ends the count
/// rather than looping.
pub fn spirv_counts(words: &[u32]) -> SpirvCounts {
    const OP_FUNCTION: u32 = 54;
    const OP_FUNCTION_END: u32 = 56;
    let mut at = 5; // the header: magic, version, generator, bound, schema
    let mut counts = SpirvCounts { total: 0, code: 0 };
    let mut in_function = false;
    while at < words.len() {
        let (length, opcode) = ((words[at] >> 16) as usize, words[at] & 0xffff);
        if length == 0 {
            break;
        }
        in_function |= opcode == OP_FUNCTION;
        counts.total += 1;
        counts.code += usize::from(in_function);
        in_function &= opcode != OP_FUNCTION_END;
        at += length;
    }
    counts
}

/// The disassembly of SPIR-V words, one instruction a line.
pub fn spirv_disassemble(words: &[u32]) -> Result<String, EmitError> {
    let module =
        rspirv::dr::load_words(words).map_err(|e| EmitError::Disassembly(e.to_string()))?;
    let mut text = module.disassemble();
    text.push('\n');
    Ok(text)
}

/// The refusal of GLSL for the `Half` tier: [`Compiled::glsl`](crate::Compiled::glsl)
/// gives it for every `Half` scene, [`glsl`] for every module with f16 in it.
pub(crate) fn half_glsl_error() -> EmitError {
    EmitError::Unsupported {
        tier: "Half",
        target: "GLSL",
        reason: "it computes in f16, which GLSL has only through extensions \
                 that naga's GLSL writer does not emit",
        allowed: "`--target wgsl`, `spirv` or `spirv-asm` for `accuracy: Half`, \
                  or `accuracy: Exact`, `Fast` or `Approximate` for GLSL",
    }
}

/// GLSL source for one stage.
///
/// By default the output follows GL's conventions for a plain GL or WebGL2
/// context: y up, counter-clockwise front faces, depth −1 to 1. `lowered`
/// must then be lowered to GL's clip depth ([`ClipDepth::MinusOneToOne`]),
/// which writes the depth remap itself. With [`GlslOptions::flip_y`] it
/// follows wgpu's GL backend: `lowered` is the WebGPU-clip module and
/// naga's coordinate adjustment negates y and remaps depth.
/// ([`GlslOptions::depth`] names the module each needs;
/// `Compiled::glsl` picks it.) The uniform block is bound explicitly on
/// versions that allow it (420 and up, ES 310 and up).
pub fn glsl(
    lowered: &Lowered,
    version: GlslVersion,
    stage: Stage,
    options: GlslOptions,
) -> Result<String, EmitError> {
    use naga::back::glsl;
    let Some((vertex_entry, fragment_entry)) = &lowered.interface.entry_points else {
        return Err(EmitError::ModuleForm {
            target: "GLSL",
            reason: "naga's GLSL writer writes one entry point's shader per call, as \
                     `void main()`; GLSL has no modules, so it has whole shaders only",
        });
    };
    if lowered.depth != options.depth() {
        return Err(EmitError::ClipDepth {
            target: "GLSL",
            expected: options.depth(),
            found: lowered.depth,
        });
    }
    if lowered.half {
        return Err(half_glsl_error());
    }
    // Uniform buffers and textures each count from 0, groups in order and
    // bindings in order within each, as wgpu's GL backend numbers them
    // (`docs/abi.md`); the sampler is folded into each `sampler2D`.
    let mut binding_map = glsl::BindingMap::default();
    for (slot, unit) in lowered.interface.gl_units() {
        binding_map.insert(
            naga::ResourceBinding {
                group: slot.group,
                binding: slot.binding,
            },
            unit,
        );
    }
    let mut writer_flags = glsl::WriterFlags::empty();
    if options.flip_y {
        // `gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w)`.
        writer_flags |= glsl::WriterFlags::ADJUST_COORDINATE_SPACE;
    }
    if options.point_size {
        writer_flags |= glsl::WriterFlags::FORCE_POINT_SIZE;
    }
    let options = glsl::Options {
        version: version.naga(),
        writer_flags,
        binding_map,
        zero_initialize_workgroup_memory: false,
    };
    let entry_point = match stage {
        Stage::Vertex => vertex_entry,
        Stage::Fragment => fragment_entry,
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: stage.naga(),
        entry_point: entry_point.clone(),
        multiview: None,
    };
    let write = || -> Result<String, EmitError> {
        let mut out = String::new();
        let mut writer = glsl::Writer::new(
            &mut out,
            &lowered.module,
            &lowered.info,
            &options,
            &pipeline,
            naga::proc::BoundsCheckPolicies::default(),
        )?;
        writer.write()?;
        Ok(out)
    };
    on_a_deep_stack(write)
}

/// The stack the GLSL writer runs on: 64 MiB, reserved, not committed.
///
/// naga's GLSL writer writes an expression that is used once in place,
/// recursing into its operands, so its depth grows with the length of the
/// lighting sum: a scene of 32 lights needs about 3 MB in a debug build,
/// more than the 2 MiB a spawned thread (a test, a build script's worker)
/// has. The fuzzing found it (`tests/in/fuzz/glsl_writer_stack_overflow.ron`).
/// The largest scene (64 point lights) needs well under a tenth of this.
const GLSL_STACK_BYTES: usize = 64 << 20;

/// Runs `f` on a scoped thread with [`GLSL_STACK_BYTES`] of stack, or on
/// this thread if no thread can be started.
fn on_a_deep_stack<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    let mut f = Some(f);
    let result = std::thread::scope(|scope| {
        let spawned = std::thread::Builder::new()
            .name("lightc-glsl".into())
            .stack_size(GLSL_STACK_BYTES)
            .spawn_scoped(scope, || (f.take().expect("run once"))());
        spawned.ok().map(|handle| {
            handle
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
        })
    });
    match result {
        Some(value) => value,
        None => (f.take().expect("not run yet"))(),
    }
}
