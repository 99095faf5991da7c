//! Generates the typed bindings for `animated_lights.ron` into `OUT_DIR`,
//! and for the workspace's `specs/tiles.ron` (texture maps from PNG files,
//! whose texture and sampler items the tests build a pipeline from).
//!
//! This is all a user of lightc writes: the spec in, a Rust module out, and
//! `include!` in `src/lib.rs`. A spec error fails the build with lightc's
//! own message (file, line, column and caret); the maps' image files are
//! watched like the specs.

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
    Builder::new()
        .spec("../../specs/tiles.ron")
        .targets(&[Target::Wgsl])
        .generate()?;
    Ok(())
}
