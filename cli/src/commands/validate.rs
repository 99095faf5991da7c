//! `lightc validate`: the spec's shaders on a real driver, every sample held
//! to the interpreter.

use lightc::Options;
use lightc_runtime::{Devices, Target, ValidateOptions};

use crate::args::{FormArg, ValidateArgs, ValidateTarget, specialize};
use crate::error::{input, usage};
use crate::io;

/// One summary line per target and frequency on stdout, the worst-samples
/// table on failure; exit 1 when any sample is out of its bound (or
/// misplaced), or when no driver can be opened.
pub fn run(args: ValidateArgs) -> anyhow::Result<()> {
    if args.samples < 3 || args.model_views == 0 {
        return Err(usage(
            "--samples must be at least 3 and --model-views at least 1",
        ));
    }
    let scene = io::load(&args.spec)?;
    let targets: Vec<Target> = args.target.runtime();
    let options = ValidateOptions {
        samples: args.samples,
        model_views: args.model_views,
        both_shadings: !args.own_shading,
        ..ValidateOptions::default()
    };
    let compile_options = Options {
        specialize: specialize(args.everything_on),
        ..Options::default()
    };
    let devices = Devices::new();
    let mut adapters: Vec<String> = Vec::new();
    let mut failed = false;
    let mut out = String::new();
    if args.form == FormArg::Module {
        if !matches!(
            args.target,
            ValidateTarget::All | ValidateTarget::Wgpu | ValidateTarget::Wgsl
        ) {
            return Err(usage(
                "the module form is WGSL only: give --target wgsl, wgpu or all with --form module",
            ));
        }
        let mut backends = vec![lightc_runtime::Backend::Vulkan];
        if lightc_runtime::Target::Glsl.accepts(scene.accuracy) {
            backends.push(lightc_runtime::Backend::Gl);
        }
        let reports = lightc_runtime::validate_module_scene(
            &scene,
            &compile_options,
            &options,
            &devices,
            &backends,
        )
        .map_err(|e| input(format!("error: module: {e}")))?;
        for report in reports {
            failed |= !report.passed();
            out.push_str(&format!("adapter {}\n", report.adapter));
            out.push_str(&report.details());
        }
    }
    let whole_targets = if args.form == FormArg::Module {
        Vec::new()
    } else {
        targets
    };
    let whole = lightc::compile(&scene, &compile_options)?;
    let dense = whole.interface().is_dense();
    let user_transforms = whole.abi().user_transforms().is_some();
    let mut accepted = Vec::new();
    for &t in &whole_targets {
        if t == Target::SpirV && !dense {
            // Said in the table, not skipped silently.
            out.push_str(
                "spirv: skipped: the ABI's bindings are not dense from 0 in every group, and \
                 wgpu's Vulkan backend, which renumbers a layout's entries densely, cannot run \
                 such SPIR-V through passthrough (a Vulkan application binding these numbers \
                 can; spirv-val checks the module)\n",
            );
        } else if t.backend().is_none() && user_transforms {
            out.push_str(&format!(
                "{}: skipped: the ABI takes the transforms from a struct of the application's, \
                 and the consumers bind one uniform buffer to every block (the wgpu targets \
                 bind each block at its slot)\n",
                t.name()
            ));
        } else if t.accepts(scene.accuracy) {
            accepted.push(t);
        } else {
            // Said in the table, not skipped silently: GLSL has no f16 here.
            out.push_str(&format!(
                "{}: skipped: the `Half` accuracy tier computes in f16, \
                 which lightc's GLSL output cannot express (the wgsl and spirv targets take it)\n",
                t.name()
            ));
        }
    }
    // One plan per shading frequency serves every target.
    let mut reports =
        lightc_runtime::validate_scene(&scene, &compile_options, &options, &devices, &accepted)
            .map_err(|e| input(format!("error: {e}")))?;
    // Target by target, as asked, each frequency in validate_scene's order.
    reports.sort_by_key(|r| accepted.iter().position(|&t| t == r.target));
    for report in reports {
        let adapter = match report.target.backend() {
            Some(backend) => format!("{backend:?}: {}", report.adapter),
            None => format!("{}: {}", report.target.name(), report.adapter),
        };
        if !adapters.contains(&adapter) {
            out.push_str(&format!("adapter {adapter}\n"));
            adapters.push(adapter);
        }
        failed |= !report.passed();
        out.push_str(&report.details());
    }
    io::write_stdout(out.as_bytes())?;
    if failed {
        return Err(input(format!(
            "error: {}: some samples are out of their bound",
            args.spec.name()
        )));
    }
    Ok(())
}
