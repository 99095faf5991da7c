//! Renders the own-renderer example's grid of instanced spheres headlessly
//! and writes it as a PNG.
//!
//! ```sh
//! cargo run -p lightc-example-own-renderer [-- OUT.png]
//! ```
//!
//! `OUT.png` defaults to `target/own-renderer.png`. It fails unless every
//! sphere's centre is drawn (not the background).

use std::path::PathBuf;
use std::process::ExitCode;

use glam::Mat4;
use lightc_example_own_renderer::{
    BACKGROUND, SIZE, instances, projection, render, sphere, uniforms, view,
};

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("target/own-renderer.png"), PathBuf::from);
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let (image, adapter) = render(&sphere(32, 64), &uniforms()).map_err(|e| e.to_string())?;
    println!("adapter: {adapter}");
    image
        .write_png(&path)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    for (k, instance) in instances().iter().enumerate() {
        let centre =
            projection() * view() * Mat4::from_cols_array_2d(&instance.model) * glam::Vec4::W;
        let to_pixel = |c: f32| (((c / centre.w + 1.0) / 2.0) * SIZE as f32) as u32;
        let (x, y) = (to_pixel(centre.x), SIZE - 1 - to_pixel(centre.y));
        let pixel = image.pixel(x, y);
        if pixel == BACKGROUND {
            return Err(format!("sphere {k}'s centre ({x}, {y}) was not drawn"));
        }
        println!("sphere {k} at ({x}, {y}): rgba {pixel:?}");
    }
    println!(
        "wrote {} ({SIZE} × {SIZE}, 9 instanced spheres)",
        path.display()
    );
    Ok(())
}
