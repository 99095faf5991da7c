//! The `lightc` binary end to end: output, exit codes, files written.
//!
//! This is the `lightc` crate's one integration-test binary; it lives here
//! rather than in `tests/` because only this package can name its binary
//! (`CARGO_BIN_EXE_lightc`). Everything else is tested in `lightc-tests`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn lightc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightc"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("lightc runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lightc-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).unwrap()
}

#[test]
fn compile_wgsl_to_stdout() {
    let out = lightc(&["compile", "specs/gl_defaults.ron", "--target", "wgsl"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("fn vs_main") && text.contains("fn fs_main"),
        "{text}"
    );
}

#[test]
fn eval_gl_defaults_gives_the_lecture_value() {
    // emission 0 + 0.2·0.2 + 0.8·1·1 = 0.84, alpha from the diffuse.
    let samples = scratch("defaults.txt");
    std::fs::write(&samples, "0,0,0,0,0,1\n").unwrap();
    let out = lightc(&[
        "eval",
        "specs/gl_defaults.ron",
        "--samples",
        samples.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(stdout(&out), "0.84,0.84,0.84,1\n");
    for evaluator in ["interp-f32", "reference"] {
        let out = lightc(&[
            "eval",
            "specs/gl_defaults.ron",
            "--samples",
            samples.to_str().unwrap(),
            "--evaluator",
            evaluator,
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let values: Vec<f32> = stdout(&out)
            .trim()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect();
        assert!(
            values
                .iter()
                .zip([0.84f32, 0.84, 0.84, 1.0])
                .all(|(a, b)| (a - b).abs() < 1e-6),
            "{values:?}"
        );
    }
}

#[test]
fn eval_reads_texture_coordinates_for_a_textured_scene() {
    // textured.ron: u = 0.01 is in the checker's texel 0 (colour `a`,
    // alpha 1), u = 0.2 in texel 1 (colour `b`, alpha 0.5); six numbers
    // mean u = v = 0.
    let samples = scratch("textured.txt");
    std::fs::write(
        &samples,
        "0,0,0,0,0,1,0.01,0.01\n0,0,0,0,0,1,0.2,0.01\n0,0,0,0,0,1\n",
    )
    .unwrap();
    let out = lightc(&[
        "eval",
        "specs/textured.ron",
        "--samples",
        samples.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let lines: Vec<String> = stdout(&out).lines().map(str::to_owned).collect();
    assert_eq!(lines.len(), 3);
    assert!(
        lines[0].ends_with(",1") && lines[1].ends_with(",0.5"),
        "{lines:?}"
    );
    assert_eq!(lines[0], lines[2]);
    // Seven numbers are neither form; untextured scenes keep six.
    std::fs::write(&samples, "0,0,0,0,0,1,0.5\n").unwrap();
    let out = lightc(&[
        "eval",
        "specs/textured.ron",
        "--samples",
        samples.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("each sample is 6, 8 or 12"),
        "{}",
        stderr(&out)
    );
    std::fs::write(&samples, "0,0,0,0,0,1,0.5,0.5\n").unwrap();
    let out = lightc(&[
        "eval",
        "specs/gl_defaults.ron",
        "--samples",
        samples.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("exactly 6"), "{}", stderr(&out));
}

#[test]
fn eval_prints_round_trip_values_in_order() {
    let samples = scratch("order.txt");
    std::fs::write(&samples, "0,0,0,0,0,1\n\n0,0,0,0,1,0\n0,0,0,0,0.6,0.8\n").unwrap();
    let out = lightc(&[
        "eval",
        "specs/gl_defaults.ron",
        "--samples",
        samples.to_str().unwrap(),
        "--print",
        "f64",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    // Facing away from the light leaves only the global ambient, 0.04.
    let second: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(second, vec![0.2 * 0.2, 0.2 * 0.2, 0.2 * 0.2, 1.0]);
}

#[test]
fn eval_back_face_of_a_two_sided_scene() {
    let samples = scratch("back.txt");
    std::fs::write(&samples, "0,0,0,0,0,1\n").unwrap();
    let path = samples.to_str().unwrap();
    let front = lightc(&["eval", "specs/two_sided.ron", "--samples", path]);
    let back = lightc(&[
        "eval",
        "specs/two_sided.ron",
        "--samples",
        path,
        "--face",
        "back",
    ]);
    assert_eq!(front.status.code(), Some(0), "{}", stderr(&front));
    assert_eq!(back.status.code(), Some(0), "{}", stderr(&back));
    assert_ne!(stdout(&front), stdout(&back));
}

#[test]
fn half_tier_has_no_glsl() {
    // A clear error naming the tier and what is allowed, exit 1, no panic;
    // the same spec compiles to WGSL and SPIR-V.
    let out = lightc(&[
        "compile",
        "specs/half.ron",
        "--target",
        "glsl",
        "--stage",
        "fragment",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let message = stderr(&out);
    assert!(
        message.starts_with("error: the `Half` accuracy tier cannot be compiled to GLSL")
            && message.contains("allowed: `--target wgsl`, `spirv` or `spirv-asm`"),
        "{message}"
    );
    assert!(
        !message.contains("panicked") && !message.contains("internal"),
        "{message}"
    );
    assert!(stdout(&out).is_empty());
    for target in ["wgsl", "spirv-asm"] {
        let out = lightc(&["compile", "specs/half.ron", "--target", target]);
        assert_eq!(out.status.code(), Some(0), "{target}: {}", stderr(&out));
    }
}

/// Issue 10, case 4: a `Half` scene with nothing left in f16 after folding
/// refuses GLSL as every `Half` scene does.
#[test]
fn issue_10_case_4_half_without_lights_has_no_glsl() {
    let out = lightc_with_stdin(
        &["compile", "-", "--target", "glsl", "--stage", "vertex"],
        b"Scene(accuracy: Half, lights: [])",
    );
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let message = stderr(&out);
    assert!(
        message.starts_with("error: the `Half` accuracy tier cannot be compiled to GLSL"),
        "{message}"
    );
    assert_eq!(message.matches("error:").count(), 1, "{message}");
    assert!(stdout(&out).is_empty());
}

#[test]
fn half_tier_bindings_leave_out_glsl_unless_asked() {
    // With no --target and no wgpu items, the bindings embed what the
    // tier compiles to.
    let out = lightc(&["bindings", "specs/half.ron", "--no-wgpu"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("pub const WGSL: &str") && text.contains("pub const SPIRV: &[u32]"));
    assert!(!text.contains("GLSL_330_VERTEX"), "{text}");
    // Asking for GLSL is the compiler's clear error.
    let out = lightc(&["bindings", "specs/half.ron", "--target", "glsl"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("cannot be compiled to GLSL"),
        "{}",
        stderr(&out)
    );
    // Other tiers keep all three.
    let out = lightc(&["bindings", "specs/brass.ron", "--no-wgpu"]);
    assert!(stdout(&out).contains("GLSL_330_VERTEX"));
}

#[test]
fn glsl_needs_a_stage_or_an_output() {
    let out = lightc(&["compile", "specs/gl_defaults.ron", "--target", "glsl"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--stage"), "{}", stderr(&out));

    let out = lightc(&[
        "compile",
        "specs/gl_defaults.ron",
        "--target",
        "glsl",
        "--stage",
        "fragment",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).starts_with("#version 330"), "{}", stdout(&out));

    let base = scratch("shader");
    let out = lightc(&[
        "compile",
        "specs/gl_defaults.ron",
        "--target",
        "glsl",
        "--glsl-version",
        "300es",
        "-o",
        base.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    for ext in ["vert", "frag"] {
        let text = std::fs::read_to_string(base.with_extension(ext)).unwrap();
        assert!(text.starts_with("#version 300 es"), "{text}");
    }
}

#[test]
fn spirv_binary_to_a_file() {
    let file = scratch("out.spv");
    let out = lightc(&[
        "compile",
        "specs/gl_defaults.ron",
        "--target",
        "spirv",
        "-o",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let bytes = std::fs::read(&file).unwrap();
    assert_eq!(&bytes[..4], &0x0723_0203u32.to_le_bytes());
}

#[test]
fn bad_input_exits_1_with_a_located_message() {
    let spec = scratch("bad.ron");
    std::fs::write(&spec, "Scene(\n    lights: [(spot_cutoff: 95.0)],\n)\n").unwrap();
    let out = lightc(&["check", spec.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(err.contains("bad.ron:2:"), "{err}");
    assert!(err.contains("lights[0].spot_cutoff"), "{err}");

    let out = lightc(&["check", "specs/does-not-exist.ron"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("does-not-exist.ron"),
        "{}",
        stderr(&out)
    );

    let samples = scratch("bad-samples.txt");
    std::fs::write(&samples, "0,0,0,0,0\n").unwrap();
    let out = lightc(&[
        "eval",
        "specs/gl_defaults.ron",
        "--samples",
        samples.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("bad-samples.txt:1:"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bad_usage_exits_2() {
    assert_eq!(
        lightc(&["compile", "specs/gl_defaults.ron", "--target", "hlsl"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(lightc(&["frobnicate"]).status.code(), Some(2));
    assert_eq!(
        lightc(&["compile", "specs/gl_defaults.ron"]).status.code(),
        Some(2)
    );
    let out = lightc(&[
        "compile",
        "specs/gl_defaults.ron",
        "--target",
        "glsl",
        "--glsl-version",
        "100",
        "--stage",
        "vertex",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn check_and_ir() {
    let out = lightc(&["check", "specs/gl_defaults.ron"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).starts_with("ok: "));
    let out = lightc(&["ir", "specs/gl_defaults.ron"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).starts_with("; lightc IR"));
}

/// Every spec in `specs/`, sorted.
fn specs() -> Vec<String> {
    let mut specs: Vec<String> = std::fs::read_dir(root().join("specs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| format!("specs/{}", p.file_name().unwrap().to_string_lossy()))
        .collect();
    specs.sort();
    specs
}

#[test]
fn output_is_byte_identical_across_processes() {
    // Build scripts cache on output bytes: two separate runs must agree
    // exactly (no hash-map order, no addresses, no build-profile switches).
    for spec in specs() {
        for target in ["wgsl", "spirv", "spirv-asm", "glsl"] {
            if target == "glsl" && spec == "specs/half.ron" {
                continue; // no GLSL for the Half tier: `half_tier_has_no_glsl`
            }
            let run = |n: usize| {
                let stem = spec.trim_start_matches("specs/").trim_end_matches(".ron");
                let base = scratch(&format!("det-{n}-{stem}-{target}"));
                let out = lightc(&[
                    "compile",
                    &spec,
                    "--target",
                    target,
                    "-o",
                    base.to_str().unwrap(),
                ]);
                assert_eq!(
                    out.status.code(),
                    Some(0),
                    "{spec} {target}: {}",
                    stderr(&out)
                );
                if target == "glsl" {
                    [base.with_extension("vert"), base.with_extension("frag")]
                        .iter()
                        .flat_map(|p| std::fs::read(p).unwrap())
                        .collect::<Vec<u8>>()
                } else {
                    std::fs::read(&base).unwrap()
                }
            };
            let (first, second) = (run(1), run(2));
            assert!(!first.is_empty(), "{spec} {target}: empty output");
            assert!(first == second, "{spec} {target}: two runs differ");
        }
    }
}

#[test]
fn bindings_to_stdout_and_to_a_file() {
    let out = lightc(&["bindings", "specs/animated_lights.ron"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.starts_with("// Generated by lightc "), "{text}");
    for item in [
        "pub struct Uniforms",
        "pub fn set_lights_0_position(&mut self, value: glam::Vec4)",
        "pub const WGSL: &str",
        "pub const fn bind_group_layout_entries()",
        "pub fn create_bind_group(",
    ] {
        assert!(text.contains(item), "no {item}");
    }
    // A wgpu user gets WGSL alone unless they ask.
    assert!(
        !text.contains("pub const SPIRV") && !text.contains("GLSL_330"),
        "{text}"
    );

    let path = scratch("bindings.rs");
    let out = lightc(&[
        "bindings",
        "specs/animated_lights.ron",
        "--no-wgpu",
        "--target",
        "wgsl,glsl",
        "--glsl-version",
        "300es",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let written = std::fs::read_to_string(&path).unwrap();
    assert!(written.contains("pub const GLSL_300ES_VERTEX: &str"));
    assert!(!written.contains("pub const SPIRV"));
    assert!(!written.contains("pub const fn vertex_buffer_layout"));

    let bad = scratch("bad-bindings.ron");
    std::fs::write(&bad, "Scene(front: (shininess: 200.0))\n").unwrap();
    let out = lightc(&["bindings", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("front.shininess"), "{}", stderr(&out));
    let out = lightc(&["bindings", "specs/gl_defaults.ron", "--target", "hlsl"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn preview_exit_codes_and_a_sheet() {
    let png = scratch("preview.png");
    let png = png.to_str().unwrap();
    // A bad spec is reported, located, before any driver is opened.
    let bad = scratch("bad-preview.ron");
    std::fs::write(&bad, "Scene(\n    lights: [(spot_cutoff: 95.0)],\n)\n").unwrap();
    let out = lightc(&[
        "preview",
        "specs/plastic.ron",
        bad.to_str().unwrap(),
        "--sheet",
        "-o",
        png,
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("bad-preview.ron:2:"),
        "{}",
        stderr(&out)
    );
    // Usage: several specs without --sheet, no -o, a size out of range.
    let usage = [
        &["preview", "specs/plastic.ron", "specs/brass.ron", "-o", png][..],
        &["preview", "specs/plastic.ron"],
        &["preview", "specs/plastic.ron", "-o", png, "--size", "8"],
        &[
            "preview",
            "specs/plastic.ron",
            "-o",
            png,
            "--target",
            "hlsl",
        ],
    ];
    for args in usage {
        assert_eq!(lightc(args).status.code(), Some(2), "{args:?}");
    }
    if std::env::var("LIGHTC_SKIP_GPU").is_ok_and(|v| v == "1") {
        eprintln!("SKIPPED: the preview render (LIGHTC_SKIP_GPU=1)");
        return;
    }
    // Two 32-pixel cells side by side, a 13-pixel label strip under them.
    let out = lightc(&[
        "preview",
        "specs/plastic.ron",
        "specs/ebony.ron",
        "--sheet",
        "--size",
        "32",
        "-o",
        png,
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let bytes = std::fs::read(png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&bytes[16..24], &[0, 0, 0, 64, 0, 0, 0, 45]);
}

#[test]
fn trade_and_wobble_refuse_bad_usage_before_opening_a_driver() {
    // Out-of-range tessellations and sizes, and a scene without a
    // highlight to track, are usage errors (exit 2); a bad spec is bad
    // input (exit 1). None of these opens a driver.
    for args in [
        &["trade", "specs/per_fragment.ron", "--segments", "2"][..],
        &["trade", "specs/per_fragment.ron", "--size", "8"],
        &["trade", "specs/per_fragment.ron", "--rounds", "0"],
        &["wobble", "specs/lambert.ron"],
        &["wobble", "specs/per_fragment.ron", "--frames", "1"],
    ] {
        let out = lightc(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).starts_with("error: "), "{}", stderr(&out));
    }
    let bad = scratch("bad-trade.ron");
    std::fs::write(&bad, "Scene(\n    lights: [(spot_cutoff: 95.0)],\n)\n").unwrap();
    for command in ["trade", "wobble"] {
        let out = lightc(&[command, bad.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1));
        assert!(
            stderr(&out).contains("bad-trade.ron:2:"),
            "{}",
            stderr(&out)
        );
    }
}

fn lightc_with_stdin(args: &[&str], input: &[u8]) -> Output {
    use std::io::Write as _;
    let mut child = Command::new(env!("CARGO_BIN_EXE_lightc"))
        .args(args)
        .current_dir(root())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("lightc runs");
    // A command that fails before reading closes the pipe: not an error here.
    let _ = child.stdin.take().unwrap().write_all(input);
    child.wait_with_output().expect("lightc finishes")
}

#[test]
fn the_output_extension_names_the_target() {
    let wgsl = lightc(&["compile", "specs/brass.ron", "--target", "wgsl"]);
    let frag = lightc(&[
        "compile",
        "specs/brass.ron",
        "--target",
        "glsl",
        "--stage",
        "fragment",
    ]);
    let vert = lightc(&["compile", "specs/brass.ron", "-t", "glsl", "-S", "vertex"]);
    let asm = lightc(&["compile", "specs/brass.ron", "-t", "spirv-asm"]);
    for out in [&wgsl, &frag, &vert, &asm] {
        assert_eq!(out.status.code(), Some(0), "{}", stderr(out));
    }
    let cases: [(&str, &[u8]); 4] = [
        ("brass.wgsl", &wgsl.stdout),
        ("brass.frag", &frag.stdout),
        ("brass.vert", &vert.stdout),
        ("brass.spvasm", &asm.stdout),
    ];
    for (name, expected) in cases {
        let path = scratch(name);
        let out = lightc(&["compile", "specs/brass.ron", "-o", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(0), "{name}: {}", stderr(&out));
        assert_eq!(std::fs::read(&path).unwrap(), expected, "{name}");
    }
    // One GLSL stage per `.vert`/`.frag` output, not `PATH.frag.frag`.
    assert!(!scratch("brass.frag.frag").exists());
    assert!(!scratch("brass.frag.vert").exists());

    let spv = scratch("brass.spv");
    let out = lightc(&["compile", "specs/brass.ron", "-o", spv.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(
        &std::fs::read(&spv).unwrap()[..4],
        &0x0723_0203u32.to_le_bytes()
    );

    // --target wins over the extension.
    let forced = scratch("forced.spv");
    let out = lightc(&[
        "compile",
        "specs/brass.ron",
        "--target",
        "wgsl",
        "-o",
        forced.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(std::fs::read(&forced).unwrap(), wgsl.stdout);

    // An extension that names no target is bad usage, and says what would.
    let out = lightc(&["compile", "specs/brass.ron", "-o", "shader.txt"]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("shader.txt") && err.contains(".spvasm"),
        "{err}"
    );
    assert_eq!(err.matches("error:").count(), 1, "{err}");
}

#[test]
fn a_dash_reads_standard_input() {
    let spec = std::fs::read(root().join("specs/brass.ron")).unwrap();
    let from_file = lightc(&["compile", "specs/brass.ron", "-t", "wgsl"]);
    let from_stdin = lightc_with_stdin(&["compile", "-", "-t", "wgsl"], &spec);
    assert_eq!(from_stdin.status.code(), Some(0), "{}", stderr(&from_stdin));
    assert_eq!(from_stdin.stdout, from_file.stdout);

    let out = lightc_with_stdin(&["check", "-"], b"Scene(lights: [(spot_cutoff: 95.0)])");
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(err.contains("<stdin>:1:"), "{err}");
    assert_eq!(err.matches("error:").count(), 1, "{err}");

    let out = lightc_with_stdin(
        &["eval", "specs/gl_defaults.ron", "--samples", "-"],
        b"0,0,0,0,0,1\n",
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(stdout(&out), "0.84,0.84,0.84,1\n");

    let out = lightc_with_stdin(&["eval", "-", "-s", "-"], &spec);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("standard input"), "{}", stderr(&out));
}

#[test]
fn help_gives_exit_codes_examples_and_validate_columns() {
    let out = lightc(&["--help"]);
    assert_eq!(out.status.code(), Some(0));
    let help = stdout(&out);
    for needle in [
        "Exit codes:",
        "Examples:",
        "lightc compile",
        "standard input",
    ] {
        assert!(help.contains(needle), "no {needle:?} in\n{help}");
    }
    let out = lightc(&["validate", "--help"]);
    let help = stdout(&out);
    for needle in ["max ulp", "ambiguous", "loose", "docs/tolerances.md"] {
        assert!(help.contains(needle), "no {needle:?} in\n{help}");
    }
    let out = lightc(&["compile", "--help"]);
    let help = stdout(&out);
    for needle in [".spvasm", ".vert", ".frag", "-t, --target", "-S, --stage"] {
        assert!(help.contains(needle), "no {needle:?} in\n{help}");
    }
}

/// The subcommands `lightc --help` lists.
fn subcommands() -> Vec<String> {
    let help = stdout(&lightc(&["--help"]));
    help.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|name| *name != "help")
        .map(str::to_owned)
        .collect()
}

/// The long flags `lightc SUBCOMMAND --help` lists.
fn long_flags(subcommand: &str) -> Vec<String> {
    let help = stdout(&lightc(&[subcommand, "--help"]));
    help.lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with('-'))
        .filter_map(|l| {
            l.split([' ', ',', '='])
                .find(|w| w.starts_with("--"))
                .map(str::to_owned)
        })
        .filter(|flag| flag != "--help")
        .collect()
}

#[test]
fn the_readme_lists_every_subcommand_and_flag() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let section = readme
        .split("## The CLI")
        .nth(1)
        .and_then(|s| s.split("\n## ").next())
        .expect("README has a `## The CLI` section");
    let commands = subcommands();
    assert!(commands.len() >= 11, "{commands:?}");
    for command in &commands {
        // The lines that start a subcommand's entry, and their continuations.
        let entry: String = section
            .lines()
            .skip_while(|l| !l.starts_with(&format!("lightc {command}")))
            .take_while(|l| {
                !l.starts_with("lightc ") || l.starts_with(&format!("lightc {command}"))
            })
            .collect::<Vec<_>>()
            .join("\n");
        assert!(
            !entry.is_empty(),
            "README's CLI list has no `lightc {command}`"
        );
        for flag in long_flags(command) {
            assert!(
                entry.contains(&flag),
                "README's `lightc {command}` entry lacks {flag}:\n{entry}"
            );
        }
    }
}

#[test]
fn the_module_form_is_wgsl_functions() {
    let out = lightc(&[
        "compile",
        "specs/per_fragment.ron",
        "-t",
        "wgsl",
        "--form",
        "module",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("fn lightc_shade(position_eye: vec3<f32>, normal_eye: vec3<f32>, front_facing: bool) -> vec4<f32>"),
        "{text}"
    );
    assert!(
        !text.contains("@vertex") && !text.contains("@fragment"),
        "{text}"
    );
    // WGSL is the module form's only target, so it needs no -t.
    let implied = lightc(&["compile", "specs/per_fragment.ron", "--form", "module"]);
    assert_eq!(implied.status.code(), Some(0), "{}", stderr(&implied));
    assert_eq!(stdout(&implied), text);
    // GLSL and SPIR-V have whole shaders only: bad usage, saying so.
    for target in ["glsl", "spirv-asm"] {
        let out = lightc(&[
            "compile",
            "specs/per_fragment.ron",
            "-t",
            target,
            "-F",
            "module",
        ]);
        assert_eq!(out.status.code(), Some(2), "{target}");
        assert!(stderr(&out).contains("WGSL only"), "{}", stderr(&out));
    }
    // The bindings of the module form name its functions.
    let out = lightc(&["bindings", "specs/two_sided.ron", "--form", "module"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("pub const VERTEX_FUNCTION: &str = \"lightc_vertex\";"),
        "{text}"
    );
    assert!(!text.contains("pub struct Vertex"), "{text}");
}

#[test]
fn compile_many_specs_into_a_directory_on_two_threads() {
    let dir = scratch("batch");
    let _ = std::fs::remove_dir_all(&dir);
    let specs = [
        "specs/brass.ron",
        "specs/spotlight.ron",
        "specs/two_sided.ron",
    ];
    let mut args = vec!["compile"];
    args.extend(specs);
    let out_dir = dir.display().to_string();
    args.extend(["-t", "glsl", "-G", "450", "--out-dir", &out_dir, "-j", "2"]);
    let out = lightc(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    for spec in specs {
        let stem = std::path::Path::new(spec)
            .file_stem()
            .unwrap()
            .to_str()
            .unwrap();
        for stage in ["vertex", "fragment"] {
            let one = lightc(&["compile", spec, "-t", "glsl", "-G", "450", "-S", stage]);
            let extension = if stage == "vertex" { "vert" } else { "frag" };
            let batch = std::fs::read(dir.join(format!("{stem}.{extension}"))).unwrap();
            assert_eq!(batch, one.stdout, "{spec} {stage}");
        }
    }
    // More than one spec needs a directory; a directory needs a target.
    let out = lightc(&[
        "compile",
        "specs/brass.ron",
        "specs/copper.ron",
        "-t",
        "wgsl",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("--out-dir"), "{}", stderr(&out));
    let out = lightc(&["compile", "specs/brass.ron", "--out-dir", &out_dir]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--target"), "{}", stderr(&out));
}
