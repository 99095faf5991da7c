//! `lightc compile`: a spec to one shader target, on stdout or in files.

use std::io::IsTerminal;
use std::path::Path;

use lightc::{Compiled, Options, SpirvOptions, Stage};

use crate::args::{CompileArgs, FormArg, Target, specialize};
use crate::error::usage;
use crate::io;

/// Compiles the spec and writes the target.
pub fn run(args: CompileArgs) -> anyhow::Result<()> {
    let (target, stage) = target_and_stage(&args)?;
    if args.form == FormArg::Module && target != Target::Wgsl {
        return Err(usage(
            "the module form (--form module) is WGSL only: SPIR-V and GLSL have whole shaders \
             only; give --target wgsl, or leave out --form",
        ));
    }
    let options = Options {
        spirv: SpirvOptions {
            flip_y: args.spirv_flip_y,
        },
        specialize: specialize(args.everything_on),
        form: args.form.into(),
    };
    let compiled = io::compile(&args.spec, &options)?;
    let output = args.output.as_deref();
    match target {
        Target::Wgsl => io::write(output, compiled.wgsl()?.as_bytes()),
        Target::SpirvAsm => io::write(output, compiled.spirv_asm()?.as_bytes()),
        Target::Spirv => {
            if output.is_none() && std::io::stdout().is_terminal() {
                return Err(usage(
                    "refusing to write binary SPIR-V to a terminal; use -o PATH or redirect stdout",
                ));
            }
            let bytes: Vec<u8> = compiled
                .spirv()?
                .iter()
                .flat_map(|w| w.to_le_bytes())
                .collect();
            io::write(output, &bytes)
        }
        Target::Glsl => glsl(&compiled, &args, stage, output),
    }
}

/// The target and GLSL stage: `--target` and `--stage` where given, else
/// what `-o`'s extension names.
fn target_and_stage(args: &CompileArgs) -> anyhow::Result<(Target, Option<Stage>)> {
    let inferred = args.output.as_deref().and_then(Target::from_extension);
    let target = match (args.target, inferred) {
        (Some(target), _) => target,
        (None, Some((target, _))) => target,
        (None, None) => {
            return Err(usage(match &args.output {
                Some(path) => format!(
                    "cannot tell the target from `{}`: give --target wgsl|spirv|spirv-asm|glsl, \
                     or an output ending in .wgsl, .spv, .spvasm, .vert or .frag",
                    path.display()
                ),
                None => "give --target wgsl|spirv|spirv-asm|glsl, or -o with an extension \
                         that names one (.wgsl, .spv, .spvasm, .vert, .frag)"
                    .into(),
            }));
        }
    };
    if target != Target::Glsl && args.stage.is_some() {
        return Err(usage("--stage applies only to --target glsl"));
    }
    let stage = args
        .stage
        .map(Stage::from)
        .or_else(|| inferred.and_then(|(t, stage)| (t == target).then_some(stage).flatten()));
    Ok((target, stage))
}

/// Writes one GLSL stage (to stdout or `-o`), or both as `PATH.vert` and
/// `PATH.frag`.
fn glsl(
    compiled: &Compiled,
    args: &CompileArgs,
    stage: Option<Stage>,
    output: Option<&Path>,
) -> anyhow::Result<()> {
    match (stage, output) {
        (Some(stage), output) => {
            io::write(output, compiled.glsl(args.glsl_version, stage)?.as_bytes())
        }
        (None, Some(output)) => {
            for stage in Stage::ALL {
                let mut path = output.to_path_buf().into_os_string();
                path.push(".");
                path.push(stage.extension());
                io::write_file(
                    Path::new(&path),
                    compiled.glsl(args.glsl_version, stage)?.as_bytes(),
                )?;
            }
            Ok(())
        }
        (None, None) => Err(usage(
            "GLSL is one file per stage: give --stage vertex|fragment, or -o PATH to write \
             PATH.vert and PATH.frag (or -o PATH.vert / PATH.frag for one stage)",
        )),
    }
}
