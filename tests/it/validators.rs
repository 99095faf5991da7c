//! Every output of every spec, in both shading frequencies, through naga's
//! own front end and validator, `spirv-val` and `glslangValidator`.
//!
//! The external tools come from Debian's `spirv-tools` and `glslang-tools`
//! (`.ci/run` installs them). Without them these tests fail, saying so;
//! `LIGHTC_SKIP_EXTERNAL_VALIDATORS=1` skips the external half explicitly.

use std::path::{Path, PathBuf};
use std::process::Command;

use lightc::lighting::Specialize;
use lightc::{Compiled, GlslVersion, Options, Shading, SpirvOptions, Stage};

const SKIP_VAR: &str = "LIGHTC_SKIP_EXTERNAL_VALIDATORS";

/// The GLSL versions checked: GL 3.3 core, GLES 3.0, and 4.5 core
/// (which takes the explicit-binding path).
const GLSL_VERSIONS: [GlslVersion; 3] = [
    GlslVersion::Desktop(330),
    GlslVersion::Es(300),
    GlslVersion::Desktop(450),
];

/// Every spec, in each shading frequency, compiled seven ways: specialised,
/// everything on, with every parameter dynamic, in the `Fast` and
/// `Approximate` tiers, and in `Half` specialised and everything on
/// (WGSL and SPIR-V).
fn all_variants() -> Vec<(String, Compiled)> {
    let mut out = Vec::new();
    for path in lightc_tests::spec_paths() {
        let scene = lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        for shading in [Shading::PerVertex, Shading::PerFragment] {
            let scene = lightc::Scene {
                shading,
                ..scene.clone()
            };
            let mut dynamic = scene.clone();
            dynamic.dynamic = lightc_tests::random::all_params(&scene);
            let fast = lightc::Scene {
                accuracy: lightc::Accuracy::Fast,
                ..scene.clone()
            };
            let approximate = lightc::Scene {
                accuracy: lightc::Accuracy::Approximate,
                ..scene.clone()
            };
            let half = lightc::Scene {
                accuracy: lightc::Accuracy::Half,
                ..scene.clone()
            };
            for (variant, scene, specialize) in [
                ("specialised", &scene, Specialize::Full),
                ("everything-on", &scene, Specialize::None),
                ("all-dynamic", &dynamic, Specialize::Full),
                ("fast", &fast, Specialize::Full),
                ("approximate", &approximate, Specialize::Full),
                ("half", &half, Specialize::Full),
                ("half-everything-on", &half, Specialize::None),
            ] {
                let options = Options {
                    specialize,
                    ..Options::default()
                };
                let name = format!("{stem}-{shading:?}-{variant}");
                out.push((name, lightc::compile(scene, &options).unwrap()));
            }
        }
    }
    out
}

fn scratch_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lightc-validators-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Whether `tool` runs; panics with install advice when it does not,
/// unless skipping was asked for.
fn tool_available(tool: &str, package: &str) -> bool {
    if Command::new(tool).arg("--version").output().is_ok() {
        return true;
    }
    if std::env::var_os(SKIP_VAR).is_some() {
        eprintln!("SKIPPED: {tool} not found and {SKIP_VAR} is set");
        return false;
    }
    panic!(
        "{tool} not found: install it with `apt-get install -y {package}`, or set {SKIP_VAR}=1 to skip"
    );
}

fn run(tool: &str, args: &[&str], file: &Path, source: &str) -> Option<String> {
    let out = Command::new(tool)
        .args(args)
        .arg(file)
        .output()
        .expect("tool runs");
    if out.status.success() {
        return None;
    }
    Some(format!(
        "{tool} rejected {}:\n{}{}\n--- source ---\n{source}",
        file.display(),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    ))
}

#[test]
fn wgsl_round_trips_through_naga() {
    for (name, compiled) in all_variants() {
        let wgsl = compiled.wgsl().unwrap();
        let module = naga::front::wgsl::parse_str(&wgsl).unwrap_or_else(|e| {
            panic!(
                "{name}: naga cannot parse our WGSL: {}\n{wgsl}",
                e.emit_to_string(&wgsl)
            )
        });
        // f16 needs its capability; every other module must pass without it.
        let capabilities = if compiled.lowered().half {
            naga::valid::Capabilities::SHADER_FLOAT16
        } else {
            naga::valid::Capabilities::empty()
        };
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities)
            .validate(&module)
            .unwrap_or_else(|e| panic!("{name}: naga rejects our WGSL: {e:?}\n{wgsl}"));
    }
}

#[test]
fn spirv_passes_spirv_val() {
    if !tool_available("spirv-val", "spirv-tools") {
        return;
    }
    let dir = scratch_dir();
    let mut failures = Vec::new();
    let mut checked = 0;
    for (name, compiled) in all_variants() {
        for flip_y in [false, true] {
            let words = lightc::emit::spirv(compiled.lowered(), SpirvOptions { flip_y }).unwrap();
            let file = dir.join(format!("{name}-{flip_y}.spv"));
            std::fs::write(
                &file,
                words
                    .iter()
                    .flat_map(|w| w.to_le_bytes())
                    .collect::<Vec<u8>>(),
            )
            .unwrap();
            let asm = lightc::emit::spirv_disassemble(&words).unwrap();
            failures.extend(run(
                "spirv-val",
                &["--target-env", "vulkan1.1"],
                &file,
                &asm,
            ));
            checked += 1;
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    eprintln!("spirv-val accepted {checked} modules");
}

#[test]
fn glsl_passes_glslang() {
    if !tool_available("glslangValidator", "glslang-tools") {
        return;
    }
    let dir = scratch_dir();
    let mut failures = Vec::new();
    let mut checked = 0;
    for (name, compiled) in all_variants() {
        if compiled.scene().accuracy == lightc::Accuracy::Half {
            // No GLSL for f16: the emitter says so (`it/half.rs` checks the message).
            assert!(
                compiled
                    .glsl(GlslVersion::Desktop(450), Stage::Fragment)
                    .is_err(),
                "{name}"
            );
            continue;
        }
        for version in GLSL_VERSIONS {
            for stage in Stage::ALL {
                let source = compiled.glsl(version, stage).unwrap();
                let file = dir.join(format!("{name}-{version}.{}", stage.extension()));
                std::fs::write(&file, &source).unwrap();
                failures.extend(run("glslangValidator", &[], &file, &source));
                checked += 1;
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    eprintln!("glslangValidator accepted {checked} shaders");
}

/// Every spec in both frequencies under a random ABI (seeded), whole and
/// as a module: naga re-reads and validates the WGSL and finds each
/// choice in it (entry points, attribute locations and widths, every
/// resource's group and binding, the module's functions); the whole
/// shaders' SPIR-V passes `spirv-val` and their GLSL `glslangValidator`;
/// the module form refuses SPIR-V and GLSL, saying why.
#[test]
fn random_abis_pass_every_validator() {
    use lightc::abi::Form;
    let externals = tool_available("spirv-val", "spirv-tools")
        && tool_available("glslangValidator", "glslang-tools");
    let dir = scratch_dir();
    let mut rng = lightc_tests::random::Rng::new(0xab1_7a1d);
    let mut failures = Vec::new();
    let mut checked = 0;
    for path in lightc_tests::spec_paths() {
        let scene = lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        for shading in [Shading::PerVertex, Shading::PerFragment] {
            if scene.textures.any() && shading != scene.shading {
                continue;
            }
            let mut scene = lightc::Scene {
                shading,
                ..scene.clone()
            };
            let dense = rng.chance(0.5);
            scene.abi = lightc_tests::random::abi(&mut rng, &scene, dense);
            lightc::spec::check(&scene).unwrap_or_else(|e| panic!("{stem}: {e}"));
            let name = format!("{stem}-{shading:?}-abi");
            for form in [Form::Whole, Form::Module] {
                let options = Options {
                    form,
                    ..Options::default()
                };
                let compiled = lightc::compile(&scene, &options).unwrap();
                check_wgsl_interface(&name, &compiled);
                checked += 1;
                if form == Form::Module {
                    for result in [
                        compiled.spirv().map(drop),
                        compiled
                            .glsl(GlslVersion::Desktop(450), Stage::Vertex)
                            .map(drop),
                    ] {
                        let message = result
                            .expect_err("the module form is WGSL only")
                            .to_string();
                        assert!(message.contains("WGSL only"), "{message}");
                    }
                    continue;
                }
                if !externals || scene.accuracy == lightc::Accuracy::Half {
                    continue;
                }
                let words = compiled.spirv().unwrap();
                let file = dir.join(format!("{name}.spv"));
                let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
                std::fs::write(&file, bytes).unwrap();
                let asm = lightc::emit::spirv_disassemble(&words).unwrap();
                failures.extend(run(
                    "spirv-val",
                    &["--target-env", "vulkan1.1"],
                    &file,
                    &asm,
                ));
                for version in [GlslVersion::Desktop(450), GlslVersion::Es(300)] {
                    for stage in Stage::ALL {
                        let source = compiled.glsl(version, stage).unwrap();
                        let file = dir.join(format!("{name}-{version}.{}", stage.extension()));
                        std::fs::write(&file, &source).unwrap();
                        failures.extend(run("glslangValidator", &[], &file, &source));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    eprintln!("{checked} shaders under random ABIs re-read by naga, their choices found");
}

/// naga re-reads `compiled`'s WGSL, validates it, and finds its interface
/// in it.
fn check_wgsl_interface(name: &str, compiled: &Compiled) {
    let wgsl = compiled.wgsl().unwrap();
    let module = naga::front::wgsl::parse_str(&wgsl)
        .unwrap_or_else(|e| panic!("{name}: {}\n{wgsl}", e.emit_to_string(&wgsl)));
    let capabilities = if compiled.lowered().half {
        naga::valid::Capabilities::SHADER_FLOAT16
    } else {
        naga::valid::Capabilities::empty()
    };
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities)
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: naga rejects our WGSL: {e:?}\n{wgsl}"));
    let interface = compiled.interface();
    for resource in &interface.resources {
        let found = module.global_variables.iter().any(|(_, g)| {
            g.name.as_deref() == Some(resource.name.as_str())
                && g.binding
                    == Some(naga::ResourceBinding {
                        group: resource.slot.group,
                        binding: resource.slot.binding,
                    })
        });
        assert!(found, "{name}: no {resource:?} in\n{wgsl}");
    }
    let globals = module.global_variables.iter().count();
    assert_eq!(
        globals,
        interface.resources.len(),
        "{name}: globals\n{wgsl}"
    );
    match (&interface.entry_points, &interface.module) {
        (Some((vertex, fragment)), None) => {
            let names: Vec<&str> = module
                .entry_points
                .iter()
                .map(|e| e.name.as_str())
                .collect();
            assert_eq!(names, [vertex.as_str(), fragment.as_str()], "{name}");
            let arguments = &module.entry_points[0].function.arguments;
            assert_eq!(arguments.len(), interface.attributes.len(), "{name}");
            for (argument, (kind, choice)) in arguments.iter().zip(&interface.attributes) {
                assert_eq!(argument.name.as_deref(), Some(kind.name()), "{name}");
                let location = match argument.binding {
                    Some(naga::Binding::Location { location, .. }) => location,
                    ref other => panic!("{name}: {other:?}"),
                };
                assert_eq!(location, choice.location, "{name}: {kind:?}");
                let width = match module.types[argument.ty].inner {
                    naga::TypeInner::Vector { size, .. } => size as u8,
                    ref other => panic!("{name}: {other:?}"),
                };
                assert_eq!(width, choice.format.components(), "{name}: {kind:?}");
            }
        }
        (None, Some(functions)) => {
            assert!(module.entry_points.is_empty(), "{name}");
            for function in &functions.functions {
                let (_, f) = module
                    .functions
                    .iter()
                    .find(|(_, f)| f.name.as_deref() == Some(function.name.as_str()))
                    .unwrap_or_else(|| panic!("{name}: no {}\n{wgsl}", function.name));
                let params: Vec<&str> = f
                    .arguments
                    .iter()
                    .filter_map(|a| a.name.as_deref())
                    .collect();
                let expected: Vec<&str> = function.names.iter().map(String::as_str).collect();
                assert_eq!(params, expected, "{name}: {}", function.name);
            }
        }
        other => panic!("{name}: {other:?}"),
    }
}
