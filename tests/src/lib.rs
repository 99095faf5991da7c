//! Helpers shared by the workspace's integration tests: golden files, seeded
//! random scenes, the fuzzing oracle, and [`compile`], which reads back the
//! WGSL of everything the tests compile.

pub mod fuzz;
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

/// [`lightc::compile`], and the WGSL of what it compiled read back through
/// naga's own WGSL front end and validated, as wgpu's
/// `create_shader_module` would: the tests compile every scene through
/// this, so every WGSL text the suite makes, of every spec and every random
/// scene, is read back (issue 10). Panics, with the text, when naga refuses
/// it. With `LIGHTC_WGSL_REREAD_LOG=FILE`, each re-read adds a line to FILE,
/// which is how the suite's count is taken.
pub fn compile(
    scene: &lightc::Scene,
    options: &lightc::Options,
) -> Result<lightc::Compiled, lightc::Error> {
    let compiled = lightc::compile(scene, options)?;
    let wgsl = compiled.wgsl()?;
    if let Err(e) = fuzz::reread_wgsl(&wgsl, compiled.lowered().half) {
        panic!("naga's WGSL front end refuses lightc's WGSL of {scene:?}:\n{e}");
    }
    if let Some(log) = std::env::var_os("LIGHTC_WGSL_REREAD_LOG") {
        use std::io::Write as _;
        if let Ok(mut file) = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(log)
        {
            let _ = writeln!(file, "{}", wgsl.len());
        }
    }
    Ok(compiled)
}

/// The seed specs that fuzzing mutates: every `specs/*.ron`'s bytes.
pub fn fuzz_seeds() -> Vec<Vec<u8>> {
    spec_paths()
        .iter()
        .map(|path| std::fs::read(path).expect("read a spec"))
        .collect()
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
