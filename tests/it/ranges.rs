//! Declared input ranges and GL_RESCALE_NORMAL: what the ranges remove from
//! the shader, that what is left is still GL's equation over the ranges
//! (against the reference, in f64, and within its own bounds in f32), and
//! that a scene declaring nothing compiles as it always did.

use lightc::interp::{self, Env, Uniforms, bounds};
use lightc::ir::{Binary, Expr, Program, Unary};
use lightc::spec::Ranges;
use lightc::{Face, Options, Precision, Sample, Scene, reference};
use lightc_tests::random::{self, Rng};
use lightc_tests::relative_error;

/// The per-component bound of the f64 interpreter against the reference,
/// relative to `max(1, |reference|)`: the one `tests/it/reference.rs`
/// derives (both sides in f64, only the order of operations differs).
const TOLERANCE: f64 = 1e-12;

fn compile(scene: &Scene) -> lightc::Compiled {
    lightc::compile(scene, &Options::default()).unwrap_or_else(|e| panic!("{e}\n{scene:#?}"))
}

fn count(program: &Program, f: impl Fn(&Expr) -> bool) -> usize {
    program.nodes.iter().filter(|n| f(&n.expr)).count()
}

fn bench_spec(name: &str) -> Scene {
    let path = lightc_tests::workspace_root().join(format!("runtime/benches/hand/{name}.ron"));
    lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn ranges_drop_the_guards_they_prove_unnecessary() {
    let ranged = bench_spec("point_light");
    let plain = Scene {
        ranges: Ranges::default(),
        ..ranged.clone()
    };
    let (with, without) = (compile(&ranged), compile(&plain));
    let (with, without) = (with.program(), without.program());
    // Without ranges: the overflow scaling (by the power of two of the
    // largest component) for n, E and VP, and the floors before
    // inverseSqrt.
    let scalings = |p: &Program| count(p, |e| matches!(e, Expr::Unary(Unary::BinadeScale, _)));
    let normalize = |p: &Program| count(p, |e| matches!(e, Expr::Unary(Unary::Normalize, _)));
    let inverse_sqrt = |p: &Program| count(p, |e| matches!(e, Expr::Unary(Unary::InverseSqrt, _)));
    let clamp = |p: &Program| count(p, |e| matches!(e, Expr::Clamp(..)));
    assert_eq!(scalings(without), 3, "{without}");
    assert_eq!(scalings(with), 0, "{with}");
    // With them: a bare normalize for n, E and VP, the half vector's
    // cosine `(n·h) · inverseSqrt(h·h)`, and no floor before it.
    let floored_inverse_sqrt = |p: &Program| {
        count(p, |e| match *e {
            Expr::Unary(Unary::InverseSqrt, x) => {
                matches!(p.nodes[x.index()].expr, Expr::Binary(Binary::Max, ..))
            }
            _ => false,
        })
    };
    assert_eq!(normalize(with), 3, "{with}");
    assert_eq!(inverse_sqrt(with), 1, "{with}");
    assert_eq!(floored_inverse_sqrt(with), 0, "{with}");
    assert!(floored_inverse_sqrt(without) > 0, "{without}");
    // Every term is non-negative, so the clamp's lower half goes; the
    // colour may exceed 1, so its upper half stays, as a `min`.
    assert_eq!(clamp(without), 1);
    assert_eq!(clamp(with), 0, "{with}");
    // d² is reused for k2 d².
    assert_eq!(
        count(with, |e| matches!(e, Expr::Unary(Unary::Length, _))),
        0,
        "{with}"
    );
    assert!(with.nodes.len() < without.nodes.len());
}

#[test]
fn ranges_that_prove_nothing_change_nothing() {
    // A scene whose ranges leave the inputs free compiles to the shader of
    // one that declares none, byte for byte, and `ranges: ()` is no ranges.
    let spec = lightc_tests::spec("per_fragment.ron");
    let loose = Scene {
        ranges: Ranges {
            normal_spread: Some(180.0),
            ..Ranges::default()
        },
        ..spec.clone()
    };
    assert_eq!(
        compile(&spec).wgsl().unwrap(),
        compile(&loose).wgsl().unwrap()
    );
    let empty = lightc::spec::parse(b"Scene(ranges: ())", "empty.ron").unwrap();
    assert!(!empty.ranges.any());
    assert_eq!(empty, Scene::default());
}

/// Random ranges a random scene can meet: each field present or not, and
/// the scene's own model-view (whose scales are in [0.5, 2]) inside the
/// declared scale.
fn random_ranges(rng: &mut Rng) -> Ranges {
    let mut ranges = Ranges::default();
    if rng.chance(0.7) {
        let lo = rng.range(0.2, 1.0);
        ranges.normal_length = Some([lo, lo * rng.range(1.0, 3.0)]);
    }
    if rng.chance(0.7) {
        ranges.normal_spread = Some(rng.range(5.0, 85.0));
    }
    if rng.chance(0.7) {
        ranges.model_view_scale = Some([0.5, 2.0]);
    }
    if rng.chance(0.8) {
        let near = rng.range(0.5, 4.0);
        ranges.eye_distance = Some([near, near + rng.range(2.0, 30.0)]);
    }
    if rng.chance(0.6) {
        let near = rng.range(0.25, 3.0);
        ranges.eye_depth = Some([near, near + rng.range(2.0, 20.0)]);
    }
    if rng.chance(0.5) {
        let c = rng.vec3(-2.0, 2.0);
        let r = rng.range(0.5, 2.0);
        ranges.position = Some([c.map(|x| x - r), c.map(|x| x + r)]);
    }
    ranges
}

/// A scene, or `None` where the random ranges cannot hold together.
fn ranged_scene(rng: &mut Rng) -> Option<Scene> {
    let mut scene = random::scene(rng);
    scene.ranges = random_ranges(rng);
    if let (Some([_, far]), Some([near, _])) = (scene.ranges.eye_distance, scene.ranges.eye_depth) {
        if near > far {
            return None;
        }
    }
    lightc::spec::check(&scene).ok().map(|_| scene)
}

/// On random scenes with random ranges, at samples and model-views within
/// the ranges (`lightc_runtime::{samples, model_views}`, the GPU check's):
/// the f64 interpreter of the ranged shader is GL's equation (the
/// reference), and the f32 interpreter is finite and inside its own
/// bound, the one the GPU is held to.
#[test]
fn ranged_shaders_are_gl_within_their_ranges() {
    let mut rng = Rng::new(0x07a6_e9e5);
    let mut scenes = 0;
    let mut checked = 0;
    let mut smaller = 0;
    while scenes < 120 {
        let Some(scene) = ranged_scene(&mut rng) else {
            continue;
        };
        scenes += 1;
        let compiled = compile(&scene);
        let unranged = compile(&Scene {
            ranges: Ranges::default(),
            ..scene.clone()
        });
        smaller += usize::from(compiled.program().nodes.len() < unranged.program().nodes.len());
        let samples = lightc_runtime::samples(&scene, 12);
        let views = lightc_runtime::model_views(&scene, 3);
        for view in &views {
            let at_view = Scene {
                model_view: *view,
                ..scene.clone()
            };
            let uniforms = Uniforms::for_model_view(*view, Vec::new());
            let f32_uniforms = uniforms.to::<f32>();
            for sample in &samples {
                for face in [Face::Front, Face::Back] {
                    let got = compiled.eval_with(sample, face, Precision::F64, &uniforms);
                    let want = reference::shade(&at_view, sample.position, sample.normal, face);
                    let error = relative_error(got, want);
                    assert!(
                        error <= TOLERANCE,
                        "error {error:e}: {got:?} against GL's {want:?} at {sample:?}, {face:?}, \
                         view {view:?}\n{scene:#?}\n{}",
                        compiled.program()
                    );
                    let env = Env {
                        position: sample.position.map(|x| x as f32),
                        normal: sample.normal.map(|x| x as f32),
                        texcoord: [0.0; 2],
                        tangent: [1.0, 0.0, 0.0, 1.0],
                        front_facing: face == Face::Front,
                        uniforms: f32_uniforms.clone(),
                        textures: compiled.textures().clone(),
                    };
                    let value = interp::eval(compiled.program(), &env);
                    assert!(value.iter().all(|c| c.is_finite()), "{value:?}");
                    let bound =
                        bounds::color(compiled.program(), &env, &[], &bounds::Limits::LAVAPIPE);
                    assert!(
                        bound.matching(value).is_some(),
                        "f32 {value:?} outside its bound at {sample:?}\n{scene:#?}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 4000, "{checked} checked");
    // The ranges prove something in most scenes.
    assert!(smaller > scenes / 2, "{smaller} of {scenes} shrank");
}

/// GL_RESCALE_NORMAL with a uniformly scaled model-view gives the unit
/// normal's colour, the same as `normalize`; with another scale it is GL's
/// `f · N n`, not a normalisation.
#[test]
fn rescale_normal_is_exact_for_uniform_scales_and_gl_for_others() {
    let base = lightc_tests::spec("rescale_normal.ron");
    assert!(base.rescale_normal && !base.normalize);
    let normalised = Scene {
        normalize: true,
        rescale_normal: false,
        ..base.clone()
    };
    let plain = Scene {
        rescale_normal: false,
        ..base.clone()
    };
    let (rescaled, normalised, plain) = (compile(&base), compile(&normalised), compile(&plain));
    let mut rng = Rng::new(0x5ca1e);
    for _ in 0..64 {
        let position = rng.vec3(-1.0, 1.0);
        let normal = rng.unit_vec3();
        let sample = Sample { position, normal };
        let got = rescaled.eval(&sample, Face::Front, Precision::F64);
        let want = normalised.eval(&sample, Face::Front, Precision::F64);
        assert!(relative_error(got, want) < TOLERANCE, "{got:?} {want:?}");
        let want = reference::shade(&base, position, normal, Face::Front);
        assert!(relative_error(got, want) < TOLERANCE, "{got:?} {want:?}");
    }
    // The model-view scales by 3, so without rescaling the normal is a
    // third long and the colour differs.
    let sample = Sample {
        position: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
    };
    let got = rescaled.eval(&sample, Face::Front, Precision::F64);
    let short = plain.eval(&sample, Face::Front, Precision::F64);
    assert!(relative_error(got, short) > 1e-2, "{got:?} {short:?}");

    // Scale (1, 4, 0.25): N = diag(1, 1/4, 4), and f is one over the
    // length of its third column, 1/4: GL's f · N n, written out.
    let stretched = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 4.0, 0.0, 0.0],
        [0.0, 0.0, 0.25, 0.0],
        [0.0, 0.0, -2.0, 1.0],
    ];
    let scene = Scene {
        model_view: stretched,
        ..base.clone()
    };
    let by_hand = Scene {
        model_view: stretched,
        rescale_normal: false,
        ..base.clone()
    };
    let (a, b) = (compile(&scene), compile(&by_hand));
    for normal in [[0.6, 0.0, 0.8], [0.0, 1.0, 0.0], [0.3, -0.4, 0.5]] {
        let sample = Sample {
            position: [0.1, 0.2, 0.3],
            normal,
        };
        // f · N n = N (f n): the scene without rescaling, given f · n.
        let quarter = Sample {
            normal: normal.map(|x| x / 4.0),
            ..sample
        };
        let got = a.eval(&sample, Face::Front, Precision::F64);
        let want = b.eval(&quarter, Face::Front, Precision::F64);
        assert!(relative_error(got, want) < TOLERANCE, "{got:?} {want:?}");
        let gl = reference::shade(&scene, sample.position, normal, Face::Front);
        assert!(relative_error(got, gl) < TOLERANCE, "{got:?} {gl:?}");
    }
}

#[test]
fn normalize_takes_a_flag_or_rescale() {
    for (text, normalize, rescale) in [
        ("Scene(normalize: true)", true, false),
        ("Scene(normalize: false)", false, false),
        ("Scene(normalize: Rescale)", false, true),
        ("Scene()", false, false),
    ] {
        let scene = lightc::spec::parse(text.as_bytes(), "t.ron").unwrap();
        assert_eq!(
            (scene.normalize, scene.rescale_normal),
            (normalize, rescale),
            "{text}"
        );
    }
}

#[test]
fn the_rescale_factor_reads_the_normal_matrix_column() {
    // One Column node, of the normal matrix's third column, and its
    // inverseSqrt, only where the scene rescales.
    let columns = |p: &Program| count(p, |e| matches!(e, Expr::Column(_, 2)));
    let scene = lightc_tests::spec("rescale_normal.ron");
    assert_eq!(columns(compile(&scene).program()), 1);
    let off = Scene {
        rescale_normal: false,
        ..scene.clone()
    };
    assert_eq!(columns(compile(&off).program()), 0);
    let both = Scene {
        normalize: true,
        ..scene
    };
    // Normalising after rescaling would undo it: GL's result is the
    // normalisation's alone.
    let p = compile(&both);
    assert_eq!(columns(p.program()), 0);
    // The normalisation is the overflow-safe one, scaled by a power of two.
    assert!(
        count(p.program(), |e| matches!(
            e,
            Expr::Unary(Unary::BinadeScale, _)
        )) > 0
    );
}

/// The benches' scenes with their declared ranges, in `Exact` and `Fast`,
/// on every target: samples and model-views within the ranges
/// (`lightc_runtime::samples`), every pixel held to the interpreter.
#[test]
fn ranged_scenes_pass_the_gpu_check_on_every_target() {
    use lightc_runtime::{Target, ValidateOptions};
    let Some(devices) = crate::gpu::devices() else {
        return;
    };
    let options = ValidateOptions {
        samples: 96,
        model_views: 3,
        triangles: 12,
        both_shadings: false,
    };
    let mut checked = 0;
    for name in [
        "brass_per_fragment",
        "lambert_per_fragment",
        "point_light",
        "spotlight",
    ] {
        for tier in [lightc::Accuracy::Exact, lightc::Accuracy::Fast] {
            let scene = Scene {
                accuracy: tier,
                ..bench_spec(name)
            };
            let reports = lightc_runtime::validate_scene(
                &scene,
                &Options::default(),
                &options,
                &devices,
                &Target::ALL,
            )
            .unwrap_or_else(|e| panic!("{name} {tier:?}: {e}"));
            for report in &reports {
                assert!(report.passed(), "{name} {tier:?}: {}", report.details());
                assert!(report.samples > report.points, "{name}: no triangle drawn");
                checked += report.samples;
            }
        }
    }
    eprintln!("{checked} samples checked");
}
