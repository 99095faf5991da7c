//! The f64 interpreter held to the independent reference model, on every spec and on random scenes.
//!
//! The bound is 1e-12 per component, relative to `max(1, |reference|)`. Both
//! sides compute in f64 and every colour term is a short chain of products
//! and sums of non-negative values (at most 32 lights, powers up to 128), so
//! they can differ only by rounding in a different order of operations. The
//! worst difference seen when these tests were written was 1.5e-14 (about 70
//! ulps at 1); 1e-12 (about 4500 ulps) leaves room for reordering and is still
//! far below any wrong term (a 1e-6 change in one weight fails both tests).

use lightc::reference;
use lightc::{Face, Scene};
use lightc_tests::random::{self, Coverage, Rng};
use lightc_tests::relative_error;

/// The per-component bound, relative to `max(1, |reference|)`.
const TOLERANCE: f64 = 1e-12;

/// How many failures are printed in full before the rest are only counted.
const PRINTED_FAILURES: usize = 5;

/// One disagreement between the interpreter and the reference.
struct Failure {
    /// Where the scene came from: a spec file or a random-scene index.
    origin: String,
    /// The scene, printed with `Debug` on failure.
    scene: Scene,
    /// The object-space position.
    position: [f64; 3],
    /// The object-space normal.
    normal: [f64; 3],
    /// The face that was lit.
    face: Face,
    /// The interpreter's colour.
    got: [f64; 4],
    /// The reference colour.
    want: [f64; 4],
    /// The largest relative component error.
    error: f64,
}

/// Compares the interpreter with the reference on `samples` random samples of
/// `scene`, both faces each, and records any disagreement in `failures`.
fn check_scene(
    origin: &str,
    scene: &Scene,
    rng: &mut Rng,
    samples: usize,
    failures: &mut Vec<Failure>,
) {
    let compiled = lightc_tests::compile(scene, &lightc::Options::default())
        .unwrap_or_else(|e| panic!("{origin}: does not compile: {e}\n{scene:#?}"));
    for _ in 0..samples {
        let (position, normal) = random::sample(rng);
        for face in [Face::Front, Face::Back] {
            let got: [f64; 4] = compiled.eval(
                &lightc::Sample { position, normal },
                face,
                lightc::Precision::F64,
            );
            let want = reference::shade(scene, position, normal, face);
            let error = relative_error(got, want);
            if error.is_nan() || error > TOLERANCE {
                failures.push(Failure {
                    origin: origin.to_owned(),
                    scene: scene.clone(),
                    position,
                    normal,
                    face,
                    got,
                    want,
                    error,
                });
            }
        }
    }
}

/// Panics with the worst failures printed in full, if there are any.
fn report(mut failures: Vec<Failure>, checked: usize) {
    if failures.is_empty() {
        return;
    }
    failures.sort_by(|a, b| b.error.total_cmp(&a.error));
    let mut text = format!(
        "{} of {checked} colours differ from the reference by more than {TOLERANCE:e}; the worst:\n",
        failures.len()
    );
    for f in failures.iter().take(PRINTED_FAILURES) {
        text += &format!(
            "\n{}: position {:?}, normal {:?}, face {:?}\n  interpreter {:?}\n  reference   {:?}\n  error {:e}\n  scene {:#?}\n",
            f.origin, f.position, f.normal, f.face, f.got, f.want, f.error, f.scene
        );
    }
    panic!("{text}");
}

#[test]
fn interpreter_matches_reference_on_every_spec() {
    const SAMPLES: usize = 64;
    let paths = lightc_tests::spec_paths();
    assert!(!paths.is_empty(), "specs/ has no .ron files");
    let mut rng = Rng::new(0x5bec_0001);
    let mut failures = Vec::new();
    for path in &paths {
        let scene = lightc::spec::load(path)
            .unwrap_or_else(|e| panic!("{}: does not load: {e}", path.display()));
        let name = path.file_name().expect("spec file name").to_string_lossy();
        check_scene(&name, &scene, &mut rng, SAMPLES, &mut failures);
    }
    report(failures, paths.len() * SAMPLES * 2);
}

#[test]
fn interpreter_matches_reference_on_random_scenes() {
    const SCENES: usize = 500;
    const SAMPLES: usize = 8;
    // Scenes and samples come from separate generators, so the scenes are
    // exactly the ones `random`'s own coverage test checks for this seed.
    let mut scenes = Rng::new(random::COVERAGE_SEED);
    let mut samples = Rng::new(0x5a3f_0002);
    let mut coverage = Coverage::default();
    let mut failures = Vec::new();
    for index in 0..SCENES {
        let scene = random::scene(&mut scenes);
        coverage.add(&scene);
        check_scene(
            &format!("random scene {index}"),
            &scene,
            &mut samples,
            SAMPLES,
            &mut failures,
        );
    }
    report(failures, SCENES * SAMPLES * 2);
    assert_eq!(
        coverage.missing(),
        Vec::<&str>::new(),
        "features not reached:\n{coverage:#?}"
    );
    // The features the brief singles out, asserted by name as well.
    assert!(coverage.directional > 0 && coverage.positional > 0 && coverage.spot > 0);
    assert!(coverage.two_side_with_back + coverage.two_side_without_back > 0);
    assert!(coverage.local_viewer > 0 && coverage.infinite_viewer > 0);
    assert!(coverage.blinn_phong > 0 && coverage.phong > 0 && coverage.lambert > 0);
}
