//! Generates the lighting of `own_renderer.ron` as a module: WGSL functions
//! with no entry points, and the bindings of their bind group.

use lightc::abi::Form;
use lightc::build::Builder;

fn main() -> Result<(), lightc::build::BuildError> {
    Builder::new()
        .spec("own_renderer.ron")
        .form(Form::Module)
        .generate()?;
    Ok(())
}
