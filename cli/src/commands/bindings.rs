//! `lightc bindings`: the typed Rust module for a spec (`docs/bindings.md`).

use lightc::Options;
use lightc::bindings::{BindingsOptions, Target as Embed};

use crate::args::{BindingsArgs, BindingsTarget};
use crate::io;

/// Writes the module.
pub fn run(args: BindingsArgs) -> anyhow::Result<()> {
    let options = Options {
        form: args.form.into(),
        ..Options::default()
    };
    let compiled = io::compile(&args.spec, &options)?;
    // No --target: WGSL alone with the wgpu items (and for the module
    // form), else every target the scene's tier compiles to.
    let targets = if args.targets.is_empty() {
        Embed::defaults(!args.no_wgpu, options.form, compiled.scene().accuracy)
            .into_iter()
            .map(|t| match t {
                Embed::Glsl(_) => Embed::Glsl(args.glsl_version),
                other => other,
            })
            .collect()
    } else {
        args.targets
            .iter()
            .map(|t| match t {
                BindingsTarget::Wgsl => Embed::Wgsl,
                BindingsTarget::Spirv => Embed::Spirv,
                BindingsTarget::Glsl => Embed::Glsl(args.glsl_version),
            })
            .collect()
    };
    let options = BindingsOptions {
        wgpu: !args.no_wgpu,
        targets,
        source_name: args.spec.file_name(),
    };
    let text = lightc::bindings::rust_module(&compiled, &options)?;
    io::write(args.output.as_deref(), text.as_bytes())
}
