//! Every output of every spec, in both shading frequencies, through naga's
//! own front end and validator, `spirv-val`, `glslangValidator`, and
//! SPIRV-Cross to MSL and HLSL (as Metal and D3D users take SPIR-V).
//!
//! The external tools come from Debian's `spirv-tools`, `glslang-tools`
//! and `spirv-cross` (`.ci/run` installs them). Without them these tests fail, saying so;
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

/// Every spec, in each shading frequency, compiled eight ways: specialised,
/// everything on, with every parameter dynamic, in the `Fast` and
/// `Approximate` tiers, in `Half` specialised and everything on (WGSL and
/// SPIR-V), and the ubershader of its shape (`lightc::uber`, switches as
/// uniforms; the override form is WGSL only and is checked below).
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
                out.push((name, lightc_tests::compile(scene, &options).unwrap()));
            }
            let uber = uber(&scene, lightc::uber::Switches::Uniforms);
            out.push((format!("{stem}-{shading:?}-uber"), uber));
        }
    }
    out
}

/// The ubershader of a scene's shape, with its switches bound as `switches`.
fn uber(scene: &lightc::Scene, switches: lightc::uber::Switches) -> Compiled {
    let options = lightc::uber::UberOptions {
        switches,
        ..Default::default()
    };
    lightc::uber::compile(&lightc::uber::Shape::of(scene), &options)
        .unwrap_or_else(|e| panic!("{e}"))
        .into_compiled()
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
    let overrides = lightc_tests::spec_paths().into_iter().map(|path| {
        let scene = lightc::spec::load(&path).unwrap();
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        (
            format!("{name}-uber-overrides"),
            uber(&scene, lightc::uber::Switches::Overrides),
        )
    });
    for (name, compiled) in all_variants().into_iter().chain(overrides) {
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

/// Every variant's SPIR-V in each of the four output forms: with and
/// without `flip_y`, with and without `point_size` (the validation
/// harness's form); named `NAME-flip-FLIP-points-POINTS`.
fn spirv_modules() -> Vec<(String, SpirvOptions, Vec<u32>)> {
    let mut out = Vec::new();
    for (name, compiled) in all_variants() {
        for flip_y in [false, true] {
            for point_size in [false, true] {
                let options = SpirvOptions { flip_y, point_size };
                let words = compiled.spirv_with(options).unwrap();
                out.push((
                    format!("{name}-flip-{flip_y}-points-{point_size}"),
                    options,
                    words,
                ));
            }
        }
    }
    out
}

fn write_words(file: &Path, words: &[u32]) {
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    std::fs::write(file, bytes).unwrap();
}

#[test]
fn spirv_passes_spirv_val() {
    if !tool_available("spirv-val", "spirv-tools") {
        return;
    }
    let dir = scratch_dir();
    let mut failures = Vec::new();
    let mut checked = 0;
    for (name, _, words) in spirv_modules() {
        let file = dir.join(format!("{name}.spv"));
        write_words(&file, &words);
        let asm = lightc::emit::spirv_disassemble(&words).unwrap();
        failures.extend(run(
            "spirv-val",
            &["--target-env", "vulkan1.1"],
            &file,
            &asm,
        ));
        checked += 1;
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    eprintln!("spirv-val accepted {checked} modules");
}

/// SPIRV-Cross's translations of one entry point of one module: MSL, and
/// HLSL at shader model 6.0, the way Metal and D3D users take SPIR-V.
fn spirv_cross(file: &Path, entry: &str, stage: &str, hlsl: bool) -> Result<(), String> {
    let mut args = vec!["--entry", entry, "--stage", stage];
    if hlsl {
        args.extend(["--hlsl", "--shader-model", "60"]);
    } else {
        args.push("--msl");
    }
    let out = Command::new("spirv-cross")
        .arg(file)
        .args(&args)
        .output()
        .expect("spirv-cross runs");
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "spirv-cross {} {}: {}",
            file.display(),
            args.join(" "),
            String::from_utf8_lossy(&out.stderr).trim()
        ))
    }
}

/// Every SPIR-V module of the tests (each distinct one once), through
/// SPIRV-Cross to MSL and HLSL, both entry points: all of them for the
/// forms users get (no `PointSize`); the harness's form, which writes
/// `PointSize`, to MSL and its fragment stage to HLSL (HLSL has no point
/// size: `spirv_cross_refuses_point_size_in_hlsl`).
#[test]
fn spirv_translates_to_msl_and_hlsl_with_spirv_cross() {
    if !tool_available("spirv-cross", "spirv-cross") {
        return;
    }
    let dir = scratch_dir();
    let mut seen = std::collections::HashSet::new();
    let mut work = Vec::new();
    for (name, options, words) in spirv_modules() {
        if !seen.insert(words.clone()) {
            continue;
        }
        let file = dir.join(format!("{name}-cross.spv"));
        write_words(&file, &words);
        for (entry, stage) in [("vs_main", "vert"), ("fs_main", "frag")] {
            for hlsl in [false, true] {
                if hlsl && options.point_size && stage == "vert" {
                    continue;
                }
                work.push((file.clone(), entry, stage, hlsl));
            }
        }
    }
    let modules = seen.len();
    let translations = work.len();
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    let chunk = work.len().div_ceil(threads).max(1);
    let failures: Vec<String> = std::thread::scope(|scope| {
        let handles: Vec<_> = work
            .chunks(chunk)
            .map(|part| {
                scope.spawn(move || {
                    part.iter()
                        .filter_map(|(file, entry, stage, hlsl)| {
                            spirv_cross(file, entry, stage, *hlsl).err()
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a spirv-cross thread"))
            .collect()
    });
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    eprintln!(
        "spirv-cross translated {modules} distinct SPIR-V modules ({translations} MSL and HLSL translations)"
    );
}

/// Issue 10, case 8: `spirv-cross --hlsl --entry vs_main` failed for every
/// spec ("Unsupported builtin in HLSL: 1"), because the vertex stage
/// always wrote `PointSize`. What users get no longer writes it, and
/// every spec's vertex stage translates; the harness's form still writes
/// it, which is why `point_size` is off by default (and HLSL's refusal is
/// asserted, so that this test notices if SPIRV-Cross ever changes).
#[test]
fn issue_10_case_8_spirv_cross_translates_every_vertex_stage_to_hlsl() {
    if !tool_available("spirv-cross", "spirv-cross") {
        return;
    }
    let dir = scratch_dir();
    for path in lightc_tests::spec_paths() {
        let compiled = lightc::compile_file(&path, &Options::default()).unwrap();
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let asm = compiled.spirv_asm().unwrap();
        assert!(!asm.contains("PointSize"), "{stem}: {asm}");
        let file = dir.join(format!("{stem}-case-8.spv"));
        write_words(&file, &compiled.spirv().unwrap());
        spirv_cross(&file, "vs_main", "vert", true).unwrap_or_else(|e| panic!("{e}"));
        let harness = compiled
            .spirv_with(SpirvOptions {
                point_size: true,
                ..SpirvOptions::default()
            })
            .unwrap();
        assert!(
            lightc::emit::spirv_disassemble(&harness)
                .unwrap()
                .contains("BuiltIn PointSize")
        );
        let file = dir.join(format!("{stem}-case-8-points.spv"));
        write_words(&file, &harness);
        let refused = spirv_cross(&file, "vs_main", "vert", true).expect_err(
            "SPIRV-Cross now translates PointSize to HLSL: `point_size` could be on by default",
        );
        assert!(refused.contains("Unsupported builtin in HLSL"), "{refused}");
    }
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

/// Issue 10, case 3: one definition of a finite constant. `3.4028235e38`
/// (the shortest decimal for `f32::MAX`, a little above it in f64) is an
/// f32 constant for the verifier as for `ir::fits`; the next decimal up is
/// not, and the folder refuses to make it.
#[test]
fn issue_10_case_3_the_verifier_and_the_folder_share_one_definition() {
    use lightc::ir::{Binary, Const, Expr, fits};
    assert!(fits(3.402_823_5e38, false));
    assert!(!fits(3.402_823_6e38, false));
    assert!(fits(65519.0, true) && !fits(65520.0, true));
    assert!(!fits(f64::NAN, false) && !fits(f64::INFINITY, true));
    let program = |x: f64| {
        let mut b = lightc::opt::Builder::new(false);
        let c = b.push(Expr::Const(Const::vector([x, 0.0, 0.0, 1.0], 4)));
        b.finish(c, c, Vec::new())
    };
    assert!(program(3.402_823_5e38).verify().is_ok());
    assert!(program(3.402_823_6e38).verify().is_err());
    // A fold that overflows is not made: the product stays an operation.
    let mut b = lightc::opt::Builder::new(true);
    let big = b.scalar(3e38);
    let two = b.scalar(2.0);
    let product = b.binary(Binary::Mul, big, two);
    assert!(b.as_const(product).is_none());
    let small = b.scalar(1.5e38);
    let product = b.binary(Binary::Mul, small, two);
    assert_eq!(b.as_const(product), Some(Const::scalar(3e38)));
}

/// Issue 10, case 2: specs at the edges of the value range compile on every
/// target, specialised and everything-on, and what they emit reads back.
#[test]
fn issue_10_case_2_the_edges_of_the_value_range_compile_on_every_target() {
    let most = lightc::spec::MAX_MAGNITUDE;
    let specs = [
        // Colours at ±2^10, products of them folded.
        "Scene(scene_ambient: (1024, -1024, 1024, 1), front: (ambient: (1024, 1024, -1024, 1), emission: (1024, 0, 0, 1), diffuse: (-1024, 1024, 1024, 1)), lights: [(diffuse: (1024, 1024, 1024, 1), ambient: (-1024, 0, 0, 1))])".to_owned(),
        // A light's point at 2^126, and one 10^30 away along a tiny w.
        format!("Scene(lights: [(position: ({most:e}, 0, -{most:e}, 1)), (position: (1, 0, 0, 1e-30), linear_attenuation: 1)])"),
        // Attenuation and fog at 2^126.
        format!("Scene(shading: PerFragment, lights: [(position: (0, 1, 2, 1), constant_attenuation: {most:e}, quadratic_attenuation: {most:e})], fog: (mode: Exp, density: {most:e}))"),
        format!("Scene(fog: (mode: Linear, start: -{most:e}, end: 0))"),
        format!("Scene(fog: (mode: Exp2, density: {most:e}))"),
        // The smallest attenuation, the largest shininess, a spot at 0°.
        "Scene(front: (specular: (1024, 1024, 1024, 1), shininess: 128), lights: [(position: (0, 0, 1, 1), constant_attenuation: 0, spot_cutoff: 0, spot_exponent: 128, spot_direction: (1e-45, 0, -1e-45))])".to_owned(),
        // An area light at the far edge, and a bump scale of 2^126.
        "Scene(lights: [(position: (8e37, 0, 0, 1), shape: Area(u: (1e36, 0, 0), v: (0, 1e36, 0), samples: (2, 2)))])".to_owned(),
        format!("Scene(shading: PerFragment, textures: (bump: Checker(size: (2, 2), a: (0, 0, 0, 1), b: (1, 1, 1, 1)), bump_scale: {most:e}))"),
    ];
    for text in &specs {
        let scene =
            lightc::spec::parse(text.as_bytes(), "edge.ron").unwrap_or_else(|e| panic!("{e}"));
        for accuracy in lightc::Accuracy::ALL {
            for specialize in [Specialize::Full, Specialize::None] {
                let scene = lightc::Scene {
                    accuracy,
                    ..scene.clone()
                };
                let options = Options {
                    specialize,
                    ..Options::default()
                };
                let compiled = lightc_tests::compile(&scene, &options)
                    .unwrap_or_else(|e| panic!("{text}: {e}"));
                let half = compiled.lowered().half;
                let words = compiled.spirv().unwrap();
                lightc_tests::fuzz::reread_spirv(&words, half)
                    .unwrap_or_else(|e| panic!("{text}: {e}"));
                if accuracy != lightc::Accuracy::Half {
                    for version in GLSL_VERSIONS {
                        for stage in Stage::ALL {
                            compiled.glsl(version, stage).unwrap();
                        }
                    }
                }
            }
        }
        // And the oracle's samples: no NaN, a finite colour.
        if let Err(finding) = lightc_tests::fuzz::check(text.as_bytes(), false) {
            panic!("{text}: {}: {}", finding.what, finding.detail);
        }
    }
}

/// The SPIR-V of every spec variant reads back through naga's SPIR-V front
/// end and passes its validator, as the WGSL does.
#[test]
fn spirv_round_trips_through_naga() {
    for (name, compiled) in all_variants() {
        for flip_y in [false, true] {
            let words = lightc::emit::spirv(
                compiled.lowered(),
                SpirvOptions {
                    flip_y,
                    ..SpirvOptions::default()
                },
            )
            .unwrap();
            lightc_tests::fuzz::reread_spirv(&words, compiled.lowered().half)
                .unwrap_or_else(|e| panic!("{name}, flip_y {flip_y}: {e}"));
        }
    }
}

/// Issue 10, case 2: the oracle that reads every emitted WGSL back can see
/// the defect. The WGSL the folder used to leave for a light at
/// `(1, 0, 0, 1e-45)` is refused by naga's WGSL front end, as by wgpu's
/// `create_shader_module`; its SPIR-V counterpart was valid, which is why
/// the WGSL text itself must be re-read.
#[test]
fn issue_10_case_2_wgsl_reread_refuses_an_overflowing_constant_expression() {
    let shader = |expr: &str| {
        format!(
            "@fragment fn fs_main() -> @location(0) vec4<f32> {{\n    let p = {expr};\n    return vec4<f32>(p, 1.0);\n}}\n"
        )
    };
    let tiny = format!("0.{}1f", "0".repeat(44));
    let overflow = shader(&format!("vec3<f32>(1f, 0f, 0f) / vec3({tiny})"));
    let error = lightc_tests::fuzz::reread_wgsl(&overflow, false).unwrap_err();
    assert!(error.contains("infinite"), "{error}");
    let product = shader("vec3<f32>(3e38f, 0f, 0f) * vec3(2f)");
    assert!(lightc_tests::fuzz::reread_wgsl(&product, false).is_err());
    // The same shape with a constant in range reads back.
    let fine = shader("vec3<f32>(1f, 0f, 0f) / vec3(0.5f)");
    lightc_tests::fuzz::reread_wgsl(&fine, false).unwrap();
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
