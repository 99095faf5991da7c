//! The GLSL users get, run where no wgpu sits in front of it: a desktop
//! GL 3.3 core and a GLES 3.0 context over EGL (llvmpipe), and WebGL2 in
//! headless Chromium (ANGLE on SwiftShader). Each draws the same
//! `validate::Plan` as the wgpu targets, is held to the same interpreter
//! and bounds, and also draws every triangle render with back-face
//! culling on (`validate::consumer`).
//!
//! Without EGL these tests fail, saying what to install (`LIGHTC_SKIP_GPU=1`
//! skips them); without Chromium the WebGL2 ones fail likewise
//! (`LIGHTC_SKIP_EXTERNAL_VALIDATORS=1` skips them). Each prints its
//! context and figures (`cargo test -- --nocapture`).

use std::sync::{Mutex, MutexGuard, OnceLock};

use lightc::interp::Uniforms;
use lightc::{Compiled, GlslOptions, Options, Shading};
use lightc_runtime::gl::{Api, Context};
use lightc_runtime::{Plan, PlanOptions, Report, Target, webgl};

/// Samples per uniform set, uniform sets and triangles per set: the GPU
/// tests' `every_spec_in_both_frequencies_on_every_target` sizes.
const SAMPLES: usize = 96;
const MODEL_VIEWS: usize = 3;
const TRIANGLES: usize = 8;

/// One test of this file at a time: each drives a software rasterizer
/// that takes every core.
fn serial() -> MutexGuard<'static, ()> {
    static LOCK: Mutex<()> = Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

/// One spec in one shading frequency, compiled and planned.
struct Case {
    name: String,
    compiled: Compiled,
    plan: Plan,
}

fn case(name: String, scene: &lightc::Scene, options: &Options) -> Case {
    let compiled = lightc::compile(scene, options).unwrap_or_else(|e| panic!("{name}: {e}"));
    let samples = lightc_runtime::samples(scene, SAMPLES);
    let defaults = compiled.default_uniforms();
    let uniforms: Vec<Uniforms<f64>> = lightc_runtime::model_views(scene, MODEL_VIEWS)
        .into_iter()
        .map(|mv| {
            let mut u = defaults.clone();
            u.set_model_view(mv);
            u
        })
        .collect();
    let plan = Plan::new(
        &compiled,
        &samples,
        &uniforms,
        PlanOptions {
            points: true,
            triangles: TRIANGLES,
            limits: lightc_runtime::validate::consumer::CONSUMER_LIMITS,
        },
    );
    Case {
        name,
        compiled,
        plan,
    }
}

/// Every spec that has GLSL (all but the `Half` tier's, which GLSL
/// refuses) in both shading frequencies (a textured one as written).
fn every_spec() -> &'static [Case] {
    static CASES: OnceLock<Vec<Case>> = OnceLock::new();
    CASES.get_or_init(|| {
        let mut cases = Vec::new();
        for path in lightc_tests::spec_paths() {
            let scene = lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
            if scene.accuracy == lightc::Accuracy::Half {
                continue;
            }
            let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
            let mut shadings = vec![scene.shading];
            if !scene.textures.any() {
                shadings.push(match scene.shading {
                    Shading::PerVertex => Shading::PerFragment,
                    Shading::PerFragment => Shading::PerVertex,
                });
            }
            for shading in shadings {
                let scene = lightc::Scene {
                    shading,
                    ..scene.clone()
                };
                cases.push(case(
                    format!("{stem} {shading:?}"),
                    &scene,
                    &Options::default(),
                ));
            }
        }
        cases
    })
}

/// A context of `api`, or `None` when there is none and skipping was asked for.
fn context(api: Api) -> Option<Context> {
    match Context::new(api) {
        Ok(context) => Some(context),
        Err(e) if std::env::var(lightc_runtime::SKIP_VAR).is_ok_and(|v| v == "1") => {
            eprintln!(
                "SKIPPED: {} ({e}); {}=1 is set",
                api.name(),
                lightc_runtime::SKIP_VAR
            );
            None
        }
        Err(e) => panic!("{e}"),
    }
}

/// Whether Chromium runs; panics with install advice when it does not,
/// unless skipping was asked for.
fn browser_available() -> bool {
    const SKIP: &str = "LIGHTC_SKIP_EXTERNAL_VALIDATORS";
    match webgl::browser_version() {
        Ok(_) => true,
        Err(e) if std::env::var_os(SKIP).is_some() => {
            eprintln!("SKIPPED: WebGL2 ({e}); {SKIP} is set");
            false
        }
        Err(e) => panic!("{e} (or set {SKIP}=1 to skip)"),
    }
}

/// Totals over one consumer's reports.
#[derive(Default)]
struct Tally {
    runs: usize,
    samples: usize,
    points: usize,
    back_faces: usize,
    two_sided_back_faces: usize,
    culled: usize,
    ambiguous: usize,
    max_abs: f64,
    max_ulps: f64,
    ambiguous_max_abs: f64,
    failures: Vec<String>,
}

impl Tally {
    fn add(&mut self, case: &Case, report: &Report) {
        self.runs += 1;
        self.samples += report.samples;
        self.points += report.points;
        self.back_faces += report.back_faces;
        if case.compiled.scene().two_side {
            self.two_sided_back_faces += report.back_faces;
        }
        self.culled += report.culled;
        self.ambiguous += report.ambiguous + report.loose;
        self.max_abs = self.max_abs.max(report.max_abs);
        self.max_ulps = self.max_ulps.max(report.max_ulps);
        self.ambiguous_max_abs = self.ambiguous_max_abs.max(report.ambiguous_max_abs);
        if !report.passed() {
            self.failures
                .push(format!("{}: {}", case.name, report.details()));
        }
        // Every case draws triangles of both facings, and culls the back ones.
        assert!(
            report.back_faces > 0 && report.culled > 0,
            "{}: no back face was checked or culled: {}",
            case.name,
            report.summary()
        );
    }

    fn finish(&self, what: &str) {
        eprintln!(
            "{what}: {} runs, {} pixels checked ({} points, {} fragments; {} back-face fragments, {} of them two-sided), {} back-face pixels culled, worst error {:.2e} ({:.0} ulp); {} ambiguous or loose (worst {:.2e})",
            self.runs,
            self.samples,
            self.points,
            self.samples - self.points,
            self.back_faces,
            self.two_sided_back_faces,
            self.culled,
            self.max_abs,
            self.max_ulps,
            self.ambiguous,
            self.ambiguous_max_abs,
        );
        assert!(
            self.failures.is_empty(),
            "{} of {} runs failed:\n{}",
            self.failures.len(),
            self.runs,
            self.failures.join("\n")
        );
        assert!(
            self.two_sided_back_faces > 0,
            "no two-sided spec was checked"
        );
    }
}

/// Draws every case in one context and tallies the reports.
fn run_in_context(context: &Context, target: Target, cases: &[Case]) -> Tally {
    let mut tally = Tally::default();
    for case in cases {
        let job = case
            .plan
            .job(&case.compiled, target)
            .unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let pixels = context
            .draw(&job)
            .unwrap_or_else(|e| panic!("{} on {}: {e}", case.name, context.description()));
        let report = case.plan.check_job(&case.compiled, &job, &pixels);
        tally.add(case, &report);
    }
    tally
}

/// Draws every case in one WebGL2 page and tallies the reports.
fn run_in_webgl2(cases: &[Case]) -> (String, Tally) {
    let jobs: Vec<_> = cases
        .iter()
        .map(|case| {
            case.plan
                .job(&case.compiled, Target::WebGl2)
                .unwrap_or_else(|e| panic!("{}: {e}", case.name))
        })
        .collect();
    let outcome = webgl::draw(&jobs).unwrap_or_else(|e| panic!("{e}"));
    let mut tally = Tally::default();
    for ((case, job), pixels) in cases.iter().zip(&jobs).zip(&outcome.jobs) {
        let pixels = pixels
            .as_ref()
            .unwrap_or_else(|e| panic!("{} on {}: {e}", case.name, outcome.description));
        let report = case.plan.check_job(&case.compiled, job, pixels);
        tally.add(case, &report);
    }
    (outcome.description, tally)
}

#[test]
fn every_spec_in_gl330_and_gles300_contexts() {
    let _serial = serial();
    for (api, target) in [(Api::Gl33, Target::Gl330), (Api::Gles30, Target::Gles300)] {
        let Some(context) = context(api) else { return };
        eprintln!("context {}: {}", target.name(), context.description());
        run_in_context(&context, target, every_spec()).finish(target.name());
    }
}

#[test]
fn every_spec_in_webgl2() {
    let _serial = serial();
    if !browser_available() {
        return;
    }
    let (description, tally) = run_in_webgl2(every_spec());
    eprintln!("context webgl2: {description}");
    tally.finish("webgl2");
}

/// Issue 10, case 1: the GLSL drew upside down in a plain GL or WebGL2
/// context, with the winding reversed, because it ended in wgpu's
/// GL-backend y flip. The default GLSL is upright there; the flipped
/// GLSL (`GlslOptions::flip_y`, wgpu's convention) must fail the same
/// check, by misplaced pixels, wrong materials on two-sided back faces
/// and wrongly culled triangles.
#[test]
fn issue_10_case_1_glsl_upright_in_plain_gl_and_webgl2() {
    let _serial = serial();
    let scene = lightc_tests::spec("two_sided.ron");
    let upright = case("two_sided".into(), &scene, &Options::default());
    let flipped = case(
        "two_sided, --glsl-flip-y".into(),
        &scene,
        &Options {
            glsl: GlslOptions {
                flip_y: true,
                point_size: false,
            },
            ..Options::default()
        },
    );
    let vertex = |case: &Case| {
        case.compiled
            .glsl(lightc::GlslVersion::Es(300), lightc::Stage::Vertex)
            .unwrap()
    };
    // The default GLSL writes GL's depth remap in the module, and no flip.
    assert!(vertex(&upright).contains(".z * 2.0) - "));
    assert!(!vertex(&upright).contains("gl_Position.yz"));
    assert!(vertex(&flipped).contains("gl_Position.yz = vec2(-gl_Position.y"));
    let check_flipped = |target: Target, report: &Report| {
        assert!(
            !report.passed()
                && !report.stray.is_empty()
                && !report.not_culled.is_empty()
                && report.failed > 0,
            "{}: the y-flipped GLSL must be caught (misplaced pixels, back faces drawn with culling on, wrong colours): {}",
            target.name(),
            report.summary()
        );
    };
    for (api, target) in [(Api::Gl33, Target::Gl330), (Api::Gles30, Target::Gles300)] {
        let Some(context) = context(api) else { return };
        for (case, upright) in [(&upright, true), (&flipped, false)] {
            let job = case.plan.job(&case.compiled, target).unwrap();
            let report = case
                .plan
                .check_job(&case.compiled, &job, &context.draw(&job).unwrap());
            if upright {
                assert!(report.passed(), "{}: {}", target.name(), report.details());
            } else {
                check_flipped(target, &report);
            }
        }
        // The material check alone can fail: a fragment stage that takes
        // the other face's material is out of bound on both faces, with
        // every pixel in its place.
        let mut job = upright.plan.job(&upright.compiled, target).unwrap();
        for pair in [&mut job.programs.points, &mut job.programs.triangles] {
            assert!(pair.fragment.contains("= gl_FrontFacing;"));
            pair.fragment = pair
                .fragment
                .replace("= gl_FrontFacing;", "= !gl_FrontFacing;");
        }
        let report = upright
            .plan
            .check_job(&upright.compiled, &job, &context.draw(&job).unwrap());
        assert!(
            report.failed > 0 && report.stray.is_empty() && report.not_culled.is_empty(),
            "{}: the other face's material must be out of bound: {}",
            target.name(),
            report.summary()
        );
    }
    if !browser_available() {
        return;
    }
    let jobs: Vec<_> = [&upright, &flipped]
        .iter()
        .map(|case| case.plan.job(&case.compiled, Target::WebGl2).unwrap())
        .collect();
    let outcome = webgl::draw(&jobs).unwrap_or_else(|e| panic!("{e}"));
    let report = |k: usize| {
        let case = [&upright, &flipped][k];
        let pixels = outcome.jobs[k].as_ref().unwrap_or_else(|e| panic!("{e}"));
        case.plan.check_job(&case.compiled, &jobs[k], pixels)
    };
    let upright_report = report(0);
    assert!(
        upright_report.passed(),
        "webgl2: {}",
        upright_report.details()
    );
    check_flipped(Target::WebGl2, &report(1));
}

/// The depth check can fail: the GLSL for wgpu's GL backend without its
/// final line keeps WebGPU's clip depth (`z/w = ½`, window depth ¾ in
/// GL), and its first pass (`LESS` than ½ + 1/16) draws nothing; remapped
/// twice (window depth 0), its culling pass (`GREATER` than ½ − 1/16)
/// draws nothing. With only the one remap put back, it passes.
#[test]
fn a_shader_without_gl_depth_fails_in_gl() {
    let _serial = serial();
    let Some(context) = context(Api::Gles30) else {
        return;
    };
    let scene = lightc_tests::spec("point_light.ron");
    let wgpu = case(
        "point_light, --glsl-flip-y".into(),
        &scene,
        &Options {
            glsl: GlslOptions {
                flip_y: true,
                point_size: false,
            },
            ..Options::default()
        },
    );
    let adjust = "gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);";
    let run = |replacement: &str| {
        let mut job = wgpu.plan.job(&wgpu.compiled, Target::Gles300).unwrap();
        for pair in [&mut job.programs.points, &mut job.programs.triangles] {
            assert!(pair.vertex.contains(adjust), "{}", pair.vertex);
            pair.vertex = pair.vertex.replace(adjust, replacement);
        }
        let pixels = context.draw(&job).unwrap();
        wgpu.plan.check_job(&wgpu.compiled, &job, &pixels)
    };
    let remap = "gl_Position.z = gl_Position.z * 2.0 - gl_Position.w;";
    for (what, replacement) in [
        ("WebGPU's depth", String::new()),
        ("a double remap", format!("{remap}\n    {remap}")),
    ] {
        let report = run(&replacement);
        assert!(
            !report.passed()
                && !report.missing.is_empty()
                && report.stray.is_empty()
                && report.failed == 0,
            "{what}: {}",
            report.summary()
        );
    }
    let gl_depth = run(remap);
    assert!(gl_depth.passed(), "{}", gl_depth.details());
}
