//! The GPU check: every spec, 200 seeded random scenes and the numerical
//! guards' extremes, run on real drivers (lavapipe for WGSL and SPIR-V,
//! llvmpipe over EGL for GLSL) and held to the interpreter within the
//! bounds of `docs/tolerances.md`.
//!
//! Without an adapter these tests fail, saying what to install;
//! `LIGHTC_SKIP_GPU=1` skips them explicitly (and loudly). Each test prints
//! the adapters' names and how many samples it checked (see them with
//! `cargo test -- --nocapture`, or in the failure message).

use std::sync::{Mutex, OnceLock};

use lightc::interp::Uniforms;
use lightc::{Light, Material, Options, Sample, Scene, Shading};
use lightc_runtime::{self as gpu, Devices, Plan, PlanOptions, Report, Target, ValidateOptions};
use lightc_tests::random;

/// One device per backend for the whole test binary, and one GPU test at
/// a time on it (2 cores, and lavapipe threads of its own).
pub(crate) fn devices() -> Option<std::sync::MutexGuard<'static, Devices>> {
    static DEVICES: OnceLock<Mutex<Devices>> = OnceLock::new();
    let guard = DEVICES
        .get_or_init(|| Mutex::new(Devices::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    for backend in [gpu::Backend::Gl, gpu::Backend::Vulkan] {
        if let Err(e) = guard.get(backend) {
            if std::env::var(lightc_runtime_skip_var()).is_ok_and(|v| v == "1") {
                eprintln!(
                    "SKIPPED: GPU validation ({e}); {}=1 is set",
                    lightc_runtime_skip_var()
                );
                return None;
            }
            panic!("{e}");
        }
    }
    Some(guard)
}

/// The variable that, set to 1, skips these tests (`lightc_runtime::SKIP_VAR`).
fn lightc_runtime_skip_var() -> &'static str {
    "LIGHTC_SKIP_GPU"
}

/// Prints the adapters once per test, so the log shows what ran.
fn print_adapters(devices: &Devices) {
    for backend in [gpu::Backend::Vulkan, gpu::Backend::Gl] {
        if let Ok(g) = devices.get(backend) {
            eprintln!("adapter {backend:?}: {}", g.adapter_name());
        }
    }
}

/// Totals over many reports, and the details of those that failed.
#[derive(Default)]
struct Tally {
    reports: usize,
    samples: usize,
    fragments: usize,
    ambiguous: usize,
    loose: usize,
    max_ulps: f64,
    failures: Vec<String>,
}

impl Tally {
    fn add(&mut self, name: &str, report: &Report) {
        self.reports += 1;
        self.samples += report.samples;
        self.fragments += report.samples - report.points;
        self.ambiguous += report.ambiguous;
        self.loose += report.loose;
        self.max_ulps = self.max_ulps.max(report.max_ulps);
        if !report.passed() {
            self.failures.push(format!("{name}: {}", report.details()));
        }
    }

    fn finish(&self, what: &str) {
        eprintln!(
            "{what}: {} target runs, {} samples checked ({} triangle fragments, {} ambiguous, {} loose), max {:.0} ulp",
            self.reports, self.samples, self.fragments, self.ambiguous, self.loose, self.max_ulps
        );
        assert!(
            self.failures.is_empty(),
            "{} of {} runs failed:\n{}",
            self.failures.len(),
            self.reports,
            self.failures.join("\n")
        );
    }
}

/// Validates every spec in `specs/`, in `tier` when one is given (else as
/// written), on every target that takes its tier and in both frequencies
/// (a textured spec only as written: its maps need PerFragment), and adds
/// each report to `tally`, labelled with the file name and `label`.
fn validate_every_spec(
    devices: &Devices,
    options: &ValidateOptions,
    compile: &Options,
    tier: Option<lightc::Accuracy>,
    label: &str,
    tally: &mut Tally,
) {
    for path in lightc_tests::spec_paths() {
        let mut scene = lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
        if let Some(accuracy) = tier {
            scene.accuracy = accuracy;
        }
        let targets = Target::accepting(scene.accuracy);
        let reports = gpu::validate_scene(&scene, compile, options, devices, &targets)
            .unwrap_or_else(|e| panic!("{} ({label}): {e}", path.display()));
        let frequencies = if scene.textures.any() { 1 } else { 2 };
        assert_eq!(
            reports.len(),
            frequencies * targets.len(),
            "{} ({label}): every target that takes the tier × {frequencies} frequencies",
            path.display()
        );
        let name = path.file_name().unwrap().to_string_lossy();
        for report in &reports {
            assert!(
                report.samples > report.points,
                "{name} ({label}): no triangle was drawn: {}",
                report.summary()
            );
            if label.is_empty() {
                tally.add(&name, report);
            } else {
                tally.add(&format!("{name} ({label})"), report);
            }
        }
    }
}

#[test]
fn every_spec_in_both_frequencies_on_every_target() {
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let options = ValidateOptions {
        samples: 96,
        model_views: 3,
        triangles: 8,
        both_shadings: true,
    };
    let mut tally = Tally::default();
    validate_every_spec(
        &devices,
        &options,
        &Options::default(),
        None,
        "",
        &mut tally,
    );
    tally.finish("specs");
}

/// Scenes that once failed on a driver, kept so they cannot fail again
/// unnoticed (`tests/in/gpu/`, each file says what went wrong).
#[test]
fn regression_scenes_on_every_target() {
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let options = ValidateOptions {
        samples: 256,
        model_views: 3,
        triangles: 16,
        both_shadings: true,
    };
    let mut tally = Tally::default();
    let dir = lightc_tests::workspace_root().join("tests/in/gpu");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/in/gpu")
        .map(|entry| entry.expect("directory entry").path())
        .collect();
    paths.sort();
    assert!(!paths.is_empty());
    for path in paths {
        let scene = lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let reports = gpu::validate_scene(
            &scene,
            &Options::default(),
            &options,
            &devices,
            &Target::ALL,
        )
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        for report in &reports {
            tally.add(&path.file_name().unwrap().to_string_lossy(), report);
        }
    }
    tally.finish("regression scenes");
}

#[test]
fn two_hundred_random_scenes_on_every_target() {
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let mut rng = random::Rng::new(random::COVERAGE_SEED);
    let mut coverage = random::Coverage::default();
    let mut tally = Tally::default();
    for k in 0..200 {
        let scene = random::scene(&mut rng);
        coverage.add(&scene);
        let compiled =
            lightc_tests::compile(&scene, &Options::default()).expect("random scenes compile");
        let samples: Vec<Sample> = (0..18)
            .map(|_| {
                let (position, normal) = random::sample(&mut rng);
                Sample { position, normal }
            })
            .collect();
        // The scene's model-view, then a new one written at run time.
        let mut uniforms = vec![compiled.default_uniforms()];
        let mut moved = compiled.default_uniforms();
        moved.set_model_view(random::model_view(&mut rng));
        uniforms.push(moved);
        let plan = Plan::new(
            &compiled,
            &samples,
            &uniforms,
            PlanOptions {
                points: true,
                triangles: 4,
                ..PlanOptions::default()
            },
        );
        for target in Target::ALL {
            let report = gpu::validate(&compiled, &plan, &devices, target)
                .unwrap_or_else(|e| panic!("scene {k}: {e}"));
            tally.add(&format!("random scene {k} ({scene:?})"), &report);
        }
    }
    eprintln!(
        "random scenes: features not reached: {:?}",
        coverage.missing()
    );
    tally.finish("random scenes");
}

fn white_light(position: [f64; 4]) -> Light {
    Light {
        position,
        ..Light::gl_default(0)
    }
}

/// One guard case: a scene, a sample, and the colour GL's equation gives.
struct Extreme {
    name: String,
    scene: Scene,
    sample: Sample,
    expected: [f64; 4],
}

/// The cases of `guards.rs`, each a place where a naive lowering (a bare
/// `pow(0, 0)`, `normalize(0)`, an unguarded `1 / (k0 + k1 d + k2 d²)`, an
/// overflowing `|VP|²`) gives a different or non-finite colour.
fn extremes() -> Vec<Extreme> {
    let mut out = Vec::new();
    let mut case = |name: &str,
                    front: Material,
                    lights: Vec<Light>,
                    position: [f64; 3],
                    normal: [f64; 3],
                    expected: [f64; 4]| {
        let scene = Scene {
            scene_ambient: [0.0, 0.0, 0.0, 1.0],
            front,
            lights,
            ..Scene::default()
        };
        out.push(Extreme {
            name: name.into(),
            scene,
            sample: Sample { position, normal },
            expected,
        });
    };
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let shiny = Material {
        specular: [0.5, 0.5, 0.5, 1.0],
        shininess: 0.0,
        ..Material::BLACK
    };
    case(
        "0^0",
        shiny.clone(),
        vec![white_light([1.0, 0.0, 0.0, 0.0])],
        [0.0; 3],
        [s, 0.0, -s],
        [0.5, 0.5, 0.5, 1.0],
    );
    case(
        "0^0 with f_i = 0",
        shiny,
        vec![white_light([1.0, 0.0, 0.0, 0.0])],
        [0.0; 3],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    );
    for (shininess, specular) in [(10.0, 0.0), (0.0, 0.5)] {
        let front = Material {
            diffuse: [0.25, 0.25, 0.25, 1.0],
            specular: [0.5, 0.5, 0.5, 1.0],
            shininess,
            ..Material::BLACK
        };
        let c = 0.25 + specular;
        case(
            &format!("h = 0, shininess {shininess}"),
            front,
            vec![white_light([0.0, 0.0, -1.0, 0.0])],
            [0.0; 3],
            [0.0, 0.0, -1.0],
            [c, c, c, 1.0],
        );
    }
    let lit = Material {
        ambient: [1.0; 4],
        diffuse: [1.0; 4],
        specular: [1.0; 4],
        shininess: 5.0,
        ..Material::BLACK
    };
    let at_vertex = Light {
        ambient: [0.25, 0.25, 0.25, 1.0],
        constant_attenuation: 2.0,
        linear_attenuation: 1.0,
        ..white_light([0.5, -1.0, 2.0, 1.0])
    };
    case(
        "VP = 0",
        lit,
        vec![at_vertex],
        [0.5, -1.0, 2.0],
        [0.0, 0.0, 1.0],
        [0.125, 0.125, 0.125, 1.0],
    );
    let magenta = Material {
        diffuse: [0.5, 0.0, 0.5, 1.0],
        ..Material::BLACK
    };
    let zero_k = Light {
        constant_attenuation: 0.0,
        ..white_light([0.0, 0.0, 1.0, 1.0])
    };
    case(
        "denominator 0",
        magenta.clone(),
        vec![zero_k.clone()],
        [0.0; 3],
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 1.0, 1.0],
    );
    let zero_k_linear = Light {
        linear_attenuation: 1.0,
        ..zero_k
    };
    case(
        "denominator 0 at d = 0",
        magenta,
        vec![zero_k_linear],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 0.0, 1.0],
    );
    let grey = Material {
        diffuse: [0.75, 0.75, 0.75, 1.0],
        ..Material::BLACK
    };
    for d in [1e20, 1e25, 1e30, 1e35] {
        case(
            &format!("far light {d:e}"),
            grey.clone(),
            vec![white_light([0.0, 0.0, d, 1.0])],
            [1.0, 2.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.75, 0.75, 0.75, 1.0],
        );
        let quadratic = Light {
            quadratic_attenuation: 1.0,
            ..white_light([0.0, 0.0, d, 1.0])
        };
        case(
            &format!("far light 1/d² {d:e}"),
            grey.clone(),
            vec![quadratic],
            [1.0, 2.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, 0.0, 1.0],
        );
        case(
            &format!("far vertex {d:e}"),
            grey.clone(),
            vec![white_light([0.0, 0.0, 0.0, 1.0])],
            [0.0, 0.0, -d],
            [0.0, 0.0, 1.0],
            [0.75, 0.75, 0.75, 1.0],
        );
    }
    for d in [1e-20, 1e-30] {
        case(
            &format!("near light {d:e}"),
            grey.clone(),
            vec![white_light([0.0, 0.0, d, 1.0])],
            [0.0; 3],
            [0.0, 0.0, 1.0],
            [0.75, 0.75, 0.75, 1.0],
        );
    }
    let ambient = Material {
        ambient: [1.0; 4],
        ..Material::BLACK
    };
    let spot = |exponent: f64, cutoff: f64| Light {
        ambient: [0.5, 0.5, 0.5, 1.0],
        spot_cutoff: cutoff,
        spot_exponent: exponent,
        ..white_light([0.0, 0.0, 1.0, 1.0])
    };
    case(
        "cutoff 90, exponent 0",
        ambient.clone(),
        vec![spot(0.0, 90.0)],
        [1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
        [0.5, 0.5, 0.5, 1.0],
    );
    case(
        "cutoff 90, exponent 2",
        ambient.clone(),
        vec![spot(2.0, 90.0)],
        [1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 0.0, 1.0],
    );
    case(
        "cutoff 90, outside",
        ambient.clone(),
        vec![spot(0.0, 90.0)],
        [1.0, 0.0, 1.001],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 0.0, 1.0],
    );
    case(
        "cutoff 0, on axis",
        ambient.clone(),
        vec![spot(7.0, 0.0)],
        [0.0, 0.0, -3.0],
        [0.0, 0.0, 1.0],
        [0.5, 0.5, 0.5, 1.0],
    );
    case(
        "cutoff 0, off axis",
        ambient,
        vec![spot(7.0, 0.0)],
        [0.01, 0.0, -3.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 0.0, 1.0],
    );
    out
}

#[test]
fn every_numerical_guard_holds_on_every_target() {
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let mut tally = Tally::default();
    let mut off_gl = Vec::new();
    for case in extremes() {
        for shading in [Shading::PerVertex, Shading::PerFragment] {
            let scene = Scene {
                shading,
                ..case.scene.clone()
            };
            let compiled =
                lightc_tests::compile(&scene, &Options::default()).expect("guard scenes compile");
            let uniforms: Vec<Uniforms<f64>> = vec![compiled.default_uniforms()];
            let plan = Plan::new(
                &compiled,
                &[case.sample],
                &uniforms,
                PlanOptions {
                    points: true,
                    triangles: 0,
                    ..PlanOptions::default()
                },
            );
            for target in Target::ALL {
                let report = gpu::validate(&compiled, &plan, &devices, target)
                    .unwrap_or_else(|e| panic!("{}: {e}", case.name));
                let name = format!("{} ({shading:?}, {})", case.name, target.name());
                tally.add(&name, &report);
                // The bound must pin the value, and the value must be GL's:
                // this is where a bare pow(0, 0) or normalize(0) would show.
                let rgba = report.point_values[0].2;
                let error = rgba
                    .iter()
                    .zip(case.expected)
                    .map(|(&g, e)| (f64::from(g) - e).abs())
                    .fold(0.0, f64::max);
                // Where the specs' precision lets a comparison go either
                // way (the 0° spot's axis: a normalised vector's z may round
                // below 1), the bound has both outcomes; lavapipe still
                // gives GL's.
                if report.ambiguous > 0 {
                    eprintln!("guard {name}: ambiguous under the specs' precision; gpu {rgba:?}");
                }
                if !(error < 1e-5 && (report.ambiguous > 0 || report.max_bound < 1e-5)) {
                    off_gl.push(format!(
                        "{name}: gpu {rgba:?}, GL {:?}, bound ±{:.1e}, ambiguous {}",
                        case.expected, report.max_bound, report.ambiguous
                    ));
                }
            }
        }
    }
    tally.finish("numerical guards");
    assert!(
        off_gl.is_empty(),
        "guards the GPU check does not pin to GL's value:\n{}",
        off_gl.join("\n")
    );
}

#[test]
fn a_broken_colour_fails_the_check() {
    // The check can fail: the same plan, held to a scene whose diffuse
    // colour differs by 1e-4, flags (nearly) every pixel.
    let Some(devices) = devices() else { return };
    let path = lightc_tests::workspace_root().join("specs/gl_defaults.ron");
    let scene = lightc::spec::load(&path).expect("gl_defaults loads");
    let mut off = scene.clone();
    off.front.diffuse[0] += 1e-4;
    let compiled = lightc_tests::compile(&scene, &Options::default()).expect("compiles");
    let compiled_off = lightc_tests::compile(&off, &Options::default()).expect("compiles");
    let samples = gpu::samples(&scene, 32);
    let uniforms = vec![compiled.default_uniforms()];
    // Plan with one scene's expectations, render the other's shaders.
    let plan = Plan::new(
        &compiled,
        &samples,
        &uniforms,
        PlanOptions {
            points: true,
            triangles: 2,
            ..PlanOptions::default()
        },
    );
    for target in Target::ALL {
        let gpu_ = devices
            .get(target.backend().expect("a wgpu target"))
            .expect("opened above");
        let report = plan.run(&compiled_off, gpu_, target).expect("runs");
        assert!(
            !report.passed() && report.failed > 0,
            "{}",
            report.summary()
        );
        assert!(
            report.details().contains("OUT OF BOUND"),
            "{}",
            report.details()
        );
    }
}

#[test]
fn everything_on_shaders_pass_too() {
    // The general shader computes the same colours as the specialised one
    // (tests/it/specialize.rs holds them together in the interpreter); here
    // it runs on the drivers, held to the same interpreter.
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let options = ValidateOptions {
        samples: 48,
        model_views: 2,
        triangles: 4,
        both_shadings: true,
    };
    let compile = Options {
        specialize: lightc::lighting::Specialize::None,
        ..Options::default()
    };
    let mut tally = Tally::default();
    validate_every_spec(
        &devices,
        &options,
        &compile,
        None,
        "everything on",
        &mut tally,
    );
    tally.finish("everything-on specs");
}

#[test]
fn dynamic_light_uniforms_take_several_values() {
    // The seed's "multiple animated lights": the same compiled shader, its
    // light parameters rewritten in the uniform buffer between draws, must
    // match the interpreter given the same values every time.
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let mut rng = random::Rng::new(0xa_11_9e);
    let mut tally = Tally::default();
    let path = lightc_tests::workspace_root().join("specs/animated_lights.ron");
    let animated = lightc::spec::load(&path).unwrap();
    let mut scenes = vec![animated];
    // And random scenes with every light parameter dynamic.
    for _ in 0..12 {
        let mut scene = random::scene(&mut rng);
        scene.dynamic = random::all_params(&scene)
            .into_iter()
            .filter(|p| matches!(p, lightc::spec::Param::Light(..)))
            .collect();
        scenes.push(scene);
    }
    for (k, scene) in scenes.iter().enumerate() {
        let compiled = lightc_tests::compile(scene, &Options::default()).unwrap();
        assert!(!compiled.params().is_empty());
        let samples: Vec<Sample> = (0..24)
            .map(|_| {
                let (position, normal) = random::sample(&mut rng);
                Sample { position, normal }
            })
            .collect();
        // Four values for every parameter: the spec's, then three others
        // taken from random scenes' lights (positions orbit, colours change,
        // a light may turn directional or into a spot).
        let mut uniforms = vec![compiled.default_uniforms()];
        for _ in 0..3 {
            let other = random::scene(&mut rng);
            let mut target = scene.clone();
            for (i, light) in target.lights.iter_mut().enumerate() {
                let donor = &other.lights[i % other.lights.len()];
                *light = lightc::Light { ..donor.clone() };
            }
            let mut u = compiled.default_uniforms();
            u.params = compiled.params().iter().map(|p| p.value(&target)).collect();
            uniforms.push(u);
        }
        // The values must change what the shader computes, or this checks nothing.
        let probe = samples[0];
        let colours: Vec<[f64; 4]> = uniforms
            .iter()
            .map(|u| compiled.eval_with(&probe, lightc::Face::Front, lightc::Precision::F64, u))
            .collect();
        assert!(
            colours.windows(2).any(|w| w[0] != w[1]),
            "scene {k}: the parameter values do not change the colour"
        );
        let plan = Plan::new(
            &compiled,
            &samples,
            &uniforms,
            PlanOptions {
                points: true,
                triangles: 4,
                ..PlanOptions::default()
            },
        );
        for target in Target::ALL {
            let report = gpu::validate(&compiled, &plan, &devices, target)
                .unwrap_or_else(|e| panic!("scene {k}: {e}"));
            tally.add(&format!("dynamic scene {k}"), &report);
        }
    }
    tally.finish("dynamic light uniforms");
}

#[test]
fn cheaper_tier_shaders_pass_too() {
    // The Fast and Approximate tiers' own operations (inverseSqrt,
    // Schlick's power) are in the IR, so the GPU is held to the
    // interpreter of each tier's program.
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let options = ValidateOptions {
        samples: 48,
        model_views: 2,
        triangles: 4,
        both_shadings: true,
    };
    let mut tally = Tally::default();
    for tier in [lightc::Accuracy::Fast, lightc::Accuracy::Approximate] {
        assert_eq!(Target::accepting(tier), Target::ALL);
        let label = format!("{tier:?}");
        validate_every_spec(
            &devices,
            &options,
            &Options::default(),
            Some(tier),
            &label,
            &mut tally,
        );
    }
    tally.finish("Fast- and Approximate-tier specs");
}

#[test]
fn half_tier_shaders_pass_too() {
    // The Half tier's f16 arithmetic is in the IR, and the f32 interpreter
    // rounds each f16 operation to f16, so the GPU's f16 shaders are held
    // to it under the specs' half-precision rules (`docs/tolerances.md`).
    // GLSL does not take the tier; lavapipe has `SHADER_F16`.
    let Some(devices) = devices() else { return };
    print_adapters(&devices);
    let vulkan = devices.get(lightc_runtime::Backend::Vulkan).unwrap();
    assert!(
        vulkan.has_f16(),
        "{} lacks SHADER_F16",
        vulkan.adapter_name()
    );
    let options = ValidateOptions {
        samples: 48,
        model_views: 2,
        triangles: 4,
        both_shadings: true,
    };
    let targets = Target::accepting(lightc::Accuracy::Half);
    assert_eq!(targets, [Target::Wgsl, Target::SpirV]);
    let mut tally = Tally::default();
    let tier = Some(lightc::Accuracy::Half);
    validate_every_spec(
        &devices,
        &options,
        &Options::default(),
        tier,
        "Half",
        &mut tally,
    );
    tally.finish("Half-tier specs");
}
