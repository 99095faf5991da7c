//! Renders the animated-lights scene headlessly and writes one PNG per frame.
//!
//! ```sh
//! cargo run -p lightc-example-animated-lights [-- OUT_DIR [FRAMES]]
//! ```
//!
//! `OUT_DIR` defaults to `target/animated-lights` (relative to the current
//! directory) and `FRAMES` to 6. It prints each file with light 0's
//! position and the centroid of the highlight, and fails unless the
//! highlight moves between every two frames.

use std::path::PathBuf;
use std::process::ExitCode;

use lightc_example_animated_lights::{FRAMES, Renderer, least_step, render_frames, sphere};

/// The least the highlight must move between frames, in pixels, for the
/// animation to count as visible.
const VISIBLE_STEP: f32 = 10.0;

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
    let mut args = std::env::args_os().skip(1);
    let dir = args
        .next()
        .map_or_else(|| PathBuf::from("target/animated-lights"), PathBuf::from);
    let frames = match args.next() {
        Some(n) => n
            .to_str()
            .and_then(|n| n.parse::<usize>().ok())
            .filter(|&n| n >= 2)
            .ok_or("FRAMES must be a whole number, at least 2")?,
        None => FRAMES,
    };
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;

    let renderer = Renderer::new(&sphere(48, 96)).map_err(|e| e.to_string())?;
    println!("adapter: {}", renderer.adapter());
    let rendered = render_frames(&renderer, frames).map_err(|e| e.to_string())?;
    for (i, frame) in rendered.iter().enumerate() {
        let path = dir.join(format!("frame_{i}.png"));
        frame
            .image
            .write_png(&path)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let centroid = frame
            .centroid
            .map_or_else(|| "none".to_owned(), |(x, y)| format!("({x:.1}, {y:.1})"));
        let l = frame.light;
        println!(
            "{}  light 0 at ({:.2}, {:.2}, {:.2})  highlight centroid {centroid}",
            path.display(),
            l.x,
            l.y,
            l.z
        );
    }
    match least_step(&rendered) {
        Some(step) if step >= VISIBLE_STEP => {
            println!("the highlight moves at least {step:.1} px between frames");
            Ok(())
        }
        Some(step) => Err(format!(
            "the highlight moves only {step:.1} px between frames (at least {VISIBLE_STEP} expected)"
        )),
        None => Err("a frame has no highlight".into()),
    }
}
