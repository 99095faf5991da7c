//! `lightc compile`: a spec to one shader target, on stdout or in files.

use std::io::IsTerminal;
use std::path::Path;

use lightc::{Compiled, GlslOptions, Options, SpirvOptions, Stage};

use crate::args::{CompileArgs, FormArg, Target, specialize};
use crate::error::usage;
use crate::io;

/// Compiles the spec and writes the target; or, with `--out-dir` or more
/// than one spec, every spec into the directory.
pub fn run(args: CompileArgs) -> anyhow::Result<()> {
    let options = Options {
        spirv: SpirvOptions {
            flip_y: args.spirv_flip_y,
            point_size: args.point_size,
        },
        glsl: GlslOptions {
            flip_y: args.glsl_flip_y,
            point_size: args.point_size,
        },
        specialize: specialize(args.everything_on),
        form: args.form.into(),
    };
    if args.out_dir.is_some() || args.specs.len() > 1 {
        return batch(&args, &options);
    }
    if args.jobs.is_some() {
        return Err(usage("--jobs applies only with --out-dir"));
    }
    let (target, stage) = target_and_stage(&args)?;
    module_form_is_wgsl(&args, target)?;
    let compiled = io::compile(&args.specs[0], &options)?;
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

/// The module form is WGSL functions: SPIR-V and GLSL have whole shaders
/// only, which is bad usage, said so.
fn module_form_is_wgsl(args: &CompileArgs, target: Target) -> anyhow::Result<()> {
    if args.form == FormArg::Module && target != Target::Wgsl {
        return Err(usage(
            "the module form (--form module) is WGSL only: SPIR-V and GLSL have whole shaders \
             only; give --target wgsl, or leave out --form",
        ));
    }
    Ok(())
}

/// The target and GLSL stage: `--target` and `--stage` where given, else
/// what `-o`'s extension names, else WGSL for the module form (its only
/// target).
fn target_and_stage(args: &CompileArgs) -> anyhow::Result<(Target, Option<Stage>)> {
    let inferred = args.output.as_deref().and_then(Target::from_extension);
    let target = match (args.target, inferred) {
        (Some(target), _) => target,
        (None, Some((target, _))) => target,
        (None, None) if args.form == FormArg::Module => Target::Wgsl,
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

/// Every spec into `--out-dir` as `STEM.EXT`, compiled on `--jobs`
/// threads (`lightc::batch`). Every spec is loaded and checked first, so a
/// bad one is reported before anything is written.
fn batch(args: &CompileArgs, options: &Options) -> anyhow::Result<()> {
    let Some(dir) = args.out_dir.as_deref() else {
        return Err(usage("more than one spec needs --out-dir DIR"));
    };
    let Some(target) = args.target else {
        return Err(usage("--out-dir needs --target wgsl|spirv|spirv-asm|glsl"));
    };
    module_form_is_wgsl(args, target)?;
    if args.output.is_some() || args.stage.is_some() {
        return Err(usage(
            "--out-dir writes every file itself: leave out -o and --stage",
        ));
    }
    let mut stems = Vec::new();
    let mut scenes = Vec::new();
    for input in &args.specs {
        let crate::args::Input::Path(path) = input else {
            return Err(usage("--out-dir reads spec files, not standard input"));
        };
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if stems.contains(&stem) {
            return Err(usage(format!(
                "two specs would both write {stem}.*: {} repeats a file name",
                path.display()
            )));
        }
        stems.push(stem);
        scenes.push(io::load(input)?);
    }
    let jobs = args.jobs.unwrap_or_else(lightc::batch::available_jobs);
    let version = args.glsl_version;
    let outputs = lightc::batch::map(&scenes, jobs, |scene| {
        let compiled = lightc::compile(scene, options)?;
        let files: Vec<(&str, Vec<u8>)> = match target {
            Target::Wgsl => vec![("wgsl", compiled.wgsl()?.into_bytes())],
            Target::SpirvAsm => vec![("spvasm", compiled.spirv_asm()?.into_bytes())],
            Target::Spirv => vec![(
                "spv",
                compiled
                    .spirv()?
                    .iter()
                    .flat_map(|w| w.to_le_bytes())
                    .collect(),
            )],
            Target::Glsl => Stage::ALL
                .iter()
                .map(|&stage| {
                    Ok((
                        stage.extension(),
                        compiled.glsl(version, stage)?.into_bytes(),
                    ))
                })
                .collect::<Result<_, lightc::EmitError>>()?,
        };
        Ok::<_, lightc::Error>(files)
    });
    std::fs::create_dir_all(dir)
        .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", dir.display()))?;
    for (stem, files) in stems.iter().zip(outputs) {
        for (extension, bytes) in files? {
            io::write_file(&dir.join(format!("{stem}.{extension}")), &bytes)?;
        }
    }
    Ok(())
}
