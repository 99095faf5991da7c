//! `lightc validate`: the spec's shaders on a real driver, every sample held
//! to the interpreter.

use lightc::Options;
use lightc_runtime::{Devices, Target, ValidateOptions};

use crate::args::{ValidateArgs, specialize};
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
    let mut accepted = Vec::new();
    for &t in &targets {
        if t.accepts(scene.accuracy) {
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
