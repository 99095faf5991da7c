//! The command line's argument types: what each subcommand takes, as clap
//! parses it, and the conversions to the library's own types.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand, ValueEnum};

use lightc::Specialize;
use lightc::{Face, GlslVersion, Stage};

/// The top-level `--help` epilogue.
pub const AFTER_HELP: &str = "\
Examples:
  lightc compile specs/gl_defaults.ron -o shader.wgsl      # target from the extension
  lightc compile specs/brass.ron -t glsl -G 300es -o brass  # brass.vert, brass.frag
  lightc compile specs/brass.ron -t wgsl --form module     # the lighting as WGSL functions
  lightc check - < scene.ron                               # a spec from standard input
  lightc validate specs/brass.ron                          # run it on the driver

SPEC is a RON scene file (docs/spec-format.md), or `-` for standard input.

Exit codes:
  0  success
  1  bad input: an invalid spec or samples file, an output that cannot be
     written, a shader the driver rejects, or samples out of their bound
  2  bad usage: unknown flags, missing or contradictory arguments";

/// A subcommand.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Compile a spec to a shader target.
    #[command(after_long_help = COMPILE_HELP)]
    Compile(CompileArgs),
    /// Check a spec and print a one-line summary.
    Check {
        /// The spec file (RON), or `-` for standard input.
        spec: Input,
    },
    /// Print the lighting IR of a spec.
    Ir {
        /// The spec file (RON), or `-` for standard input.
        spec: Input,
        /// Print the general, unspecialised IR.
        #[arg(long)]
        everything_on: bool,
    },
    /// Generate a Rust module with typed bindings for a spec: the uniform
    /// struct and its setters, the shaders as constants, the wgpu layouts.
    Bindings(BindingsArgs),
    /// Print each spec's SPIR-V instruction count, specialised and with
    /// everything on, and their ratio.
    Stats {
        /// The spec files (RON); one of them may be `-` for standard input.
        #[arg(required = true)]
        specs: Vec<Input>,
    },
    /// Run the spec's shaders on a real driver (lavapipe / llvmpipe through
    /// wgpu, plain GL, GLES and WebGL2) and hold every sample to the
    /// interpreter within the specs' precision.
    #[command(after_long_help = VALIDATE_HELP)]
    Validate(ValidateArgs),
    /// Render a lit sphere with the spec's shaders on a real driver and
    /// write it as a PNG; with --sheet, several specs side by side, labelled.
    Preview(PreviewArgs),
    /// Measure the speed/accuracy trade: for each accuracy tier and shading
    /// frequency, the error against GL's equation at the pixels of a
    /// tessellated sphere, the SPIR-V size, the throughput relative to
    /// Exact per fragment and the compile time (docs/accuracy.md).
    Trade(TradeArgs),
    /// Orbit a light around the sphere and measure how much the specular
    /// highlight wobbles, per vertex against per fragment; write a plot.
    Wobble(WobbleArgs),
    /// The extremes suite: each numerical extreme in every accuracy tier,
    /// GL's value and the worst error on the GPU and in the interpreter,
    /// as a Markdown table. Exit 1 when any value is not finite.
    Extremes {
        /// Write the table here (default: stdout).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Draw the progress bar even when stderr is not a terminal.
        #[arg(long)]
        progress: bool,
    },
    /// Evaluate the lighting at samples, one `r,g,b,a` line per sample.
    Eval(EvalArgs),
}

const COMPILE_HELP: &str = "\
The target is --target, or else the output's extension, as naga-cli and
glslangValidator read them: .wgsl, .spv (binary SPIR-V), .spvasm (its
disassembly), .vert and .frag (one GLSL stage). GLSL is one stage per file:
to stdout it needs --stage; with -o PATH and no stage it writes PATH.vert and
PATH.frag.

Examples:
  lightc compile specs/gl_defaults.ron -t wgsl
  lightc compile specs/brass.ron -o brass.spv
  lightc compile specs/brass.ron -G 300es -o brass.frag
  cat scene.ron | lightc compile - -t spirv-asm
  lightc compile specs/*.ron -t spirv --out-dir out -j 2   # many specs, 2 threads";

const VALIDATE_HELP: &str = "\
Each line is one target and shading frequency:
  samples     pixels checked: points drawn on their own pixel with exact
              inputs, and fragments of triangles with exact barycentrics
  max abs     the largest |GPU - interpreter| over the pixels that are pinned
  max ulp     the same error in ULPs of the interpreter's value (counted at
              2^-10 below 2^-10, where an absolute error is what matters)
  ambiguous   pixels where a comparison (a spot cutoff, a facing test, a
              guard) may go either way within the precision allowed; they
              pass when the GPU matches either outcome's bound
  loose       pixels with no ambiguous comparison whose bound is still wider
              than 1e-3 (a vector that may round to zero); checked, not pinned
  (max abs)   the largest error over the ambiguous and loose pixels
  culled      gl330, gles300 and webgl2 only: back-face pixels that a second
              pass, with back-face culling on, left undrawn, as it must
gl330 and gles300 run the GLSL users get in EGL contexts with no wgpu in
front (llvmpipe); webgl2 in headless Chromium (chromium-headless-shell).
On failure the worst samples follow, with their inputs and bounds.
docs/tolerances.md derives every bound.";

/// Where a spec or samples file comes from: a path, or `-` for standard input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Input {
    /// Standard input.
    Stdin,
    /// A file.
    Path(PathBuf),
}

impl std::str::FromStr for Input {
    type Err = std::convert::Infallible;

    fn from_str(s: &str) -> Result<Input, Self::Err> {
        Ok(if s == "-" {
            Input::Stdin
        } else {
            Input::Path(PathBuf::from(s))
        })
    }
}

impl Input {
    /// The name diagnostics give it.
    pub fn name(&self) -> String {
        match self {
            Input::Stdin => "<stdin>".into(),
            Input::Path(path) => path.display().to_string(),
        }
    }

    /// The label a preview sheet gives it: the file stem.
    pub fn label(&self) -> String {
        match self {
            Input::Stdin => "stdin".into(),
            Input::Path(path) => path.file_stem().map_or_else(
                || path.display().to_string(),
                |s| s.to_string_lossy().into_owned(),
            ),
        }
    }

    /// The file name, for the generated bindings' header.
    pub fn file_name(&self) -> Option<String> {
        match self {
            Input::Stdin => None,
            Input::Path(path) => path.file_name().map(|n| n.to_string_lossy().into_owned()),
        }
    }
}

/// `lightc compile`.
#[derive(Args, Debug)]
pub struct CompileArgs {
    /// The spec files (RON), or `-` for standard input. More than one
    /// needs --out-dir and --target.
    #[arg(required = true, num_args = 1..)]
    pub specs: Vec<Input>,
    /// Write each spec's output into DIR as STEM.EXT (.wgsl, .spv, .spvasm,
    /// or STEM.vert and STEM.frag), compiling on --jobs threads.
    #[arg(long, value_name = "DIR")]
    pub out_dir: Option<PathBuf>,
    /// Threads for --out-dir (default: one per core).
    #[arg(short, long, value_name = "N")]
    pub jobs: Option<usize>,
    /// The output language (default: from -o's extension).
    #[arg(short, long, value_enum)]
    pub target: Option<Target>,
    /// The GLSL version: 330, 400, 410, 420, 430, 440, 450, 460, 300es, 310es, 320es.
    #[arg(short = 'G', long, default_value = "330", value_parser = parse_glsl_version)]
    pub glsl_version: GlslVersion,
    /// The GLSL stage to write (default: from -o's extension, .vert or .frag).
    #[arg(short = 'S', long, value_enum)]
    pub stage: Option<StageArg>,
    /// Output path (default: stdout).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Negate clip-space y in SPIR-V, for Vulkan with a positive viewport height.
    #[arg(long)]
    pub spirv_flip_y: bool,
    /// Negate clip-space y in GLSL, for wgpu's GL backend (the default
    /// GLSL is for a plain GL or WebGL2 context: y up).
    #[arg(long)]
    pub glsl_flip_y: bool,
    /// Write a point size of 1 in the SPIR-V and GLSL vertex stages, for
    /// drawing point lists (SPIRV-Cross cannot translate it to HLSL).
    #[arg(long)]
    pub point_size: bool,
    /// Build the general shader: every term of every light, nothing
    /// folded (the baseline that specialisation is measured against).
    #[arg(long)]
    pub everything_on: bool,
    /// Whole shaders, or the lighting as WGSL functions with no entry
    /// points for a renderer's own shaders (WGSL only; docs/abi.md).
    #[arg(short = 'F', long, value_enum, default_value = "whole")]
    pub form: FormArg,
}

/// `--form`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormArg {
    /// A vertex and a fragment entry point.
    Whole,
    /// WGSL functions with no entry points.
    Module,
}

impl From<FormArg> for lightc::abi::Form {
    fn from(form: FormArg) -> lightc::abi::Form {
        match form {
            FormArg::Whole => lightc::abi::Form::Whole,
            FormArg::Module => lightc::abi::Form::Module,
        }
    }
}

/// `lightc bindings`.
#[derive(Args, Debug)]
pub struct BindingsArgs {
    /// The spec file (RON), or `-` for standard input.
    pub spec: Input,
    /// Output path (default: stdout).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Leave out the wgpu items: the module then needs only bytemuck and glam.
    #[arg(long)]
    pub no_wgpu: bool,
    /// The shaders to embed, comma-separated (default: WGSL alone with the
    /// wgpu items; with --no-wgpu all three, or WGSL and SPIR-V for
    /// `accuracy: Half`).
    #[arg(short = 't', long = "target", value_enum, value_delimiter = ',')]
    pub targets: Vec<BindingsTarget>,
    /// The GLSL version of the embedded GLSL.
    #[arg(short = 'G', long, default_value = "330", value_parser = parse_glsl_version)]
    pub glsl_version: GlslVersion,
    /// Bindings for whole shaders, or for the module form's WGSL functions.
    #[arg(short = 'F', long, value_enum, default_value = "whole")]
    pub form: FormArg,
}

/// `lightc validate`.
#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// The spec file (RON), or `-` for standard input.
    pub spec: Input,
    /// Which shaders to run: WGSL and SPIR-V on Vulkan, GLSL on wgpu's GL
    /// backend, and the GLSL users get on GL 3.3, GLES 3.0 and WebGL2.
    #[arg(short, long, value_enum, default_value = "all")]
    pub target: ValidateTarget,
    /// Samples per model-view.
    #[arg(long, default_value_t = 256)]
    pub samples: usize,
    /// Model-views: the spec's, then animated ones written at run time.
    #[arg(long, default_value_t = 4)]
    pub model_views: usize,
    /// Check only the spec's own shading frequency.
    #[arg(long)]
    pub own_shading: bool,
    /// Validate the general, everything-on shader instead.
    #[arg(long)]
    pub everything_on: bool,
    /// Whole shaders, or the module form drawn through a generated shader
    /// of an application's kind (WGSL on Vulkan and on GL).
    #[arg(short = 'F', long, value_enum, default_value = "whole")]
    pub form: FormArg,
}

/// `lightc preview`.
#[derive(Args, Debug)]
pub struct PreviewArgs {
    /// The spec files (RON); more than one needs --sheet.
    #[arg(required = true)]
    pub specs: Vec<Input>,
    /// The PNG to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Each sphere's image side, in pixels.
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(16..=4096))]
    pub size: u32,
    /// Lay the specs out side by side, each labelled with its file name.
    #[arg(long)]
    pub sheet: bool,
    /// With --sheet, start a new row after this many specs (0: one row).
    #[arg(long, default_value_t = 0)]
    pub columns: usize,
    /// Which shaders to run: WGSL and SPIR-V on Vulkan, GLSL on GL.
    #[arg(short, long, value_enum, default_value = "wgsl")]
    pub target: PreviewTarget,
    /// Keep the spec's own model_view instead of placing the sphere at
    /// z = -3 in front of the eye (the lights are in eye space either way).
    #[arg(long)]
    pub spec_model_view: bool,
}

/// `lightc trade`.
#[derive(Args, Debug)]
pub struct TradeArgs {
    /// The spec file (RON), or `-` for standard input.
    pub spec: Input,
    /// Also write the table as CSV here (one line per tier, frequency
    /// and tessellation).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// The sphere's tessellations, in segments of longitude.
    #[arg(long, value_delimiter = ',', default_value = "8,16,32,64,128")]
    pub segments: Vec<u32>,
    /// The sphere image's side, in pixels.
    #[arg(long, default_value_t = 256)]
    pub size: u32,
    /// The throughput grid's side, in pixels.
    #[arg(long, default_value_t = 1024)]
    pub throughput_size: u32,
    /// Full-screen draws per throughput round.
    #[arg(long, default_value_t = 8)]
    pub draws: u32,
    /// Throughput rounds per row.
    #[arg(long, default_value_t = 15)]
    pub rounds: usize,
    /// Measure no times (no throughput, no compile time): the output is
    /// then the same from run to run.
    #[arg(long)]
    pub no_timing: bool,
    /// Draw the progress bar even when stderr is not a terminal.
    #[arg(long)]
    pub progress: bool,
}

/// `lightc wobble`.
#[derive(Args, Debug)]
pub struct WobbleArgs {
    /// The spec file (RON), or `-` for standard input.
    pub spec: Input,
    /// Frames over one orbit.
    #[arg(long, default_value_t = 120)]
    pub frames: u32,
    /// The sphere's tessellations, in segments of longitude.
    #[arg(long, value_delimiter = ',', default_value = "16,128")]
    pub segments: Vec<u32>,
    /// The image's side, in pixels.
    #[arg(long, default_value_t = 256)]
    pub size: u32,
    /// Write the plot here (PNG).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Also write the per-frame series as CSV here.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the progress bar even when stderr is not a terminal.
    #[arg(long)]
    pub progress: bool,
}

/// `lightc eval`.
#[derive(Args, Debug)]
pub struct EvalArgs {
    /// The spec file (RON), or `-` for standard input.
    pub spec: Input,
    /// The samples: one `px,py,pz,nx,ny,nz` line each (then `u,v` for a
    /// textured scene, whose maps are sampled there as at a fragment on
    /// its own: level 0, magnified), object space; `-` for standard input.
    #[arg(short, long)]
    pub samples: Input,
    /// Which face's colour to print.
    #[arg(short, long, value_enum, default_value = "front")]
    pub face: FaceArg,
    /// Who computes: the IR interpreter in f64 or in f32, or the
    /// independent f64 reference model of the GL equation.
    #[arg(short, long, value_enum, default_value = "interp")]
    pub evaluator: Evaluator,
    /// Print each component as the shortest text that reads back to the
    /// same f32 (default) or f64.
    #[arg(long, value_enum, default_value = "f32")]
    pub print: PrintPrecision,
}

/// `compile --target`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// WGSL text.
    Wgsl,
    /// Binary SPIR-V.
    Spirv,
    /// SPIR-V disassembly.
    SpirvAsm,
    /// GLSL, one stage per file.
    Glsl,
}

impl Target {
    /// The target an output path's extension names, and for `.vert` and
    /// `.frag` the GLSL stage.
    pub fn from_extension(path: &Path) -> Option<(Target, Option<Stage>)> {
        let extension = path.extension()?.to_str()?;
        Some(match extension {
            "wgsl" => (Target::Wgsl, None),
            "spv" => (Target::Spirv, None),
            "spvasm" => (Target::SpirvAsm, None),
            "vert" => (Target::Glsl, Some(Stage::Vertex)),
            "frag" => (Target::Glsl, Some(Stage::Fragment)),
            "glsl" => (Target::Glsl, None),
            _ => return None,
        })
    }
}

/// `bindings --target`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum BindingsTarget {
    /// Embed the WGSL.
    Wgsl,
    /// Embed the SPIR-V words.
    Spirv,
    /// Embed both GLSL stages at --glsl-version.
    Glsl,
}

/// `validate --target`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValidateTarget {
    /// WGSL through wgpu's front end, on Vulkan.
    Wgsl,
    /// The exact SPIR-V, through passthrough, on Vulkan.
    Spirv,
    /// The exact GLSL 450 in wgpu's convention, through passthrough, on wgpu's GL backend.
    Glsl,
    /// GLSL 330 in a desktop GL 3.3 core context over EGL, no wgpu.
    Gl330,
    /// GLSL ES 300 in a GLES 3.0 context over EGL, no wgpu.
    Gles300,
    /// GLSL ES 300 in headless Chromium's WebGL2.
    Webgl2,
    /// wgsl, spirv and glsl: lightc's wgpu harness.
    Wgpu,
    /// gl330, gles300 and webgl2: the consumers with no wgpu in front.
    Consumers,
    /// All six.
    All,
}

impl ValidateTarget {
    /// The runtime's targets.
    pub fn runtime(self) -> Vec<lightc_runtime::Target> {
        use lightc_runtime::Target;
        match self {
            ValidateTarget::Wgsl => vec![Target::Wgsl],
            ValidateTarget::Spirv => vec![Target::SpirV],
            ValidateTarget::Glsl => vec![Target::Glsl],
            ValidateTarget::Gl330 => vec![Target::Gl330],
            ValidateTarget::Gles300 => vec![Target::Gles300],
            ValidateTarget::Webgl2 => vec![Target::WebGl2],
            ValidateTarget::Wgpu => Target::ALL.to_vec(),
            ValidateTarget::Consumers => Target::CONSUMERS.to_vec(),
            ValidateTarget::All => Target::ALL.into_iter().chain(Target::CONSUMERS).collect(),
        }
    }
}

/// `preview --target`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum PreviewTarget {
    /// WGSL on Vulkan.
    Wgsl,
    /// SPIR-V on Vulkan.
    Spirv,
    /// GLSL on GL.
    Glsl,
}

impl PreviewTarget {
    /// The runtime's target.
    pub fn runtime(self) -> lightc_runtime::Target {
        match self {
            PreviewTarget::Wgsl => lightc_runtime::Target::Wgsl,
            PreviewTarget::Spirv => lightc_runtime::Target::SpirV,
            PreviewTarget::Glsl => lightc_runtime::Target::Glsl,
        }
    }
}

/// `compile --stage`.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum StageArg {
    /// The vertex stage.
    Vertex,
    /// The fragment stage.
    Fragment,
}

impl From<StageArg> for Stage {
    fn from(stage: StageArg) -> Stage {
        match stage {
            StageArg::Vertex => Stage::Vertex,
            StageArg::Fragment => Stage::Fragment,
        }
    }
}

/// `eval --face`.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum FaceArg {
    /// The front face.
    Front,
    /// The back face.
    Back,
}

impl From<FaceArg> for Face {
    fn from(face: FaceArg) -> Face {
        match face {
            FaceArg::Front => Face::Front,
            FaceArg::Back => Face::Back,
        }
    }
}

/// `eval --evaluator`.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum Evaluator {
    /// The IR interpreter in f64.
    Interp,
    /// The IR interpreter in f32, op by op, as a GPU computes.
    InterpF32,
    /// The independent f64 reference model.
    Reference,
}

/// `eval --print`.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum PrintPrecision {
    /// The shortest text that reads back to the same f32.
    F32,
    /// The shortest text that reads back to the same f64.
    F64,
}

/// The specialisation `--everything-on` asks for.
pub fn specialize(everything_on: bool) -> Specialize {
    if everything_on {
        Specialize::None
    } else {
        Specialize::Full
    }
}

fn parse_glsl_version(s: &str) -> Result<GlslVersion, String> {
    s.parse()
}
