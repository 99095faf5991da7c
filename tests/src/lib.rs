//! Helpers shared by the workspace's integration tests: golden files and seeded random scenes.

pub mod golden;
pub mod maps;
pub mod random;

use std::path::PathBuf;

/// The workspace root, where `specs/` and `tests/` live.
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf()
}

/// The spec `specs/NAME`, loaded and checked; panics with the rendered
/// error if it does not load.
pub fn spec(name: &str) -> lightc::Scene {
    let path = workspace_root().join("specs").join(name);
    lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The largest per-component error of `got` against `want`, relative to
/// `max(1, |want|)`; NaN anywhere counts as infinitely wrong. The measure
/// behind every interpreter-against-reference bound (`tests/it/reference.rs`).
pub fn relative_error(got: [f64; 4], want: [f64; 4]) -> f64 {
    got.iter()
        .zip(want)
        .map(|(g, w)| {
            let e = (g - w).abs() / w.abs().max(1.0);
            if e.is_nan() { f64::INFINITY } else { e }
        })
        .fold(0.0, f64::max)
}

/// Every spec in `specs/`, sorted by file name.
pub fn spec_paths() -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(workspace_root().join("specs"))
        .expect("specs/ is readable")
        .map(|entry| entry.expect("specs/ entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "ron"))
        .collect();
    paths.sort();
    paths
}
