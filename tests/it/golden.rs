//! Golden files: for every spec in `specs/`, its IR text, WGSL, SPIR-V
//! disassembly and GLSL 330 (both stages) under `tests/out/`.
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
            (
                format!("tests/out/glsl/{name}.vert"),
                compiled
                    .glsl(GlslVersion::Desktop(330), Stage::Vertex)
                    .unwrap(),
            ),
            (
                format!("tests/out/glsl/{name}.frag"),
                compiled
                    .glsl(GlslVersion::Desktop(330), Stage::Fragment)
                    .unwrap(),
            ),
        ];
        for (file, text) in outputs {
            mismatches.extend(golden::compare(&file, &text));
        }
    }
    golden::assert_all(mismatches);
}
