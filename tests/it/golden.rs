//! Golden files: for every spec in `specs/`, its IR text, WGSL, SPIR-V
//! disassembly and GLSL 330 (both stages) under `tests/out/`; for a
//! `Half`-tier spec, which has no GLSL, the error message GLSL gives
//! (`tests/out/glsl/NAME.error`).
//!
//! Rewrite them with `LIGHTC_BLESS=1 cargo test -p lightc-tests golden`.

use lightc::{GlslVersion, Options, Stage};
use lightc_tests::golden;

#[test]
fn every_spec_matches_its_golden_files() {
    let mut mismatches = Vec::new();
    let specs = lightc_tests::spec_paths();
    assert!(!specs.is_empty(), "specs/ holds no .ron files");
    for path in specs {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let compiled = lightc::compile_file(&path, &Options::default())
            .unwrap_or_else(|e| panic!("{} does not compile:\n{e}", path.display()));
        let glsl = |stage| compiled.glsl(GlslVersion::Desktop(330), stage);
        let glsl_outputs = if compiled.scene().accuracy == lightc::Accuracy::Half {
            let error = glsl(Stage::Vertex).expect_err("Half has no GLSL");
            vec![(format!("tests/out/glsl/{name}.error"), format!("{error}\n"))]
        } else {
            vec![
                (
                    format!("tests/out/glsl/{name}.vert"),
                    glsl(Stage::Vertex).unwrap(),
                ),
                (
                    format!("tests/out/glsl/{name}.frag"),
                    glsl(Stage::Fragment).unwrap(),
                ),
            ]
        };
        let outputs = [
            (format!("tests/out/ir/{name}.ir"), compiled.ir_text()),
            (
                format!("tests/out/wgsl/{name}.wgsl"),
                compiled.wgsl().unwrap(),
            ),
            (
                format!("tests/out/spvasm/{name}.spvasm"),
                compiled.spirv_asm().unwrap(),
            ),
        ];
        for (file, text) in outputs.into_iter().chain(glsl_outputs) {
            mismatches.extend(golden::compare(&file, &text));
        }
    }
    golden::assert_all(mismatches);
}
