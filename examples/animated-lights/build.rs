//! Generates the typed bindings for `animated_lights.ron` into `OUT_DIR`.
//!
//! This is all a user of lightc writes: the spec in, a Rust module out, and
//! `include!` in `src/lib.rs`. A spec error fails the build with lightc's
//! own message (file, line, column and caret).

use lightc::build::{Builder, Target};

fn main() -> Result<(), lightc::build::BuildError> {
    // WGSL is the default; the SPIR-V and GLSL are here for the tests,
    // which hold every embedded shader to what lightc compiles.
    Builder::new()
        .spec("animated_lights.ron")
        .targets(&[
            Target::Wgsl,
            Target::Spirv,
            Target::Glsl(lightc::GlslVersion::Desktop(330)),
        ])
        .generate()?;
    Ok(())
}
