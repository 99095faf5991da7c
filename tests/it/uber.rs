//! The ubershader (`lightc::uber`): the same colours as each scene's
//! specialised shader (f64 interpreters, 1e-12), every scene of a shape in
//! one shader, clear errors for the scenes it cannot draw, and on the GPU
//! (every target, and the WGSL override form) within the bounds of the
//! interpreter of its own IR with the scene written into its uniforms.

use lightc::uber::{self, Shape, Switches, Uber, UberError, UberOptions};
use lightc::{Face, Options, Precision, Sample, Scene};
use lightc_runtime::{self as gpu, Plan, PlanOptions, Target};
use lightc_tests::random::{self, Rng};

/// The f64 interpreters' agreement, relative to max(1, |x|), as in
/// `tests/it/specialize.rs`: the two programs compute the same equation
/// with the same operations, the ubershader's with every value a uniform.
const TOLERANCE: f64 = 1e-12;

/// Ubershaders compiled so far, by shape and slot count.
#[derive(Default)]
struct Ubers(Vec<(Shape, UberOptions, Uber)>);

impl Ubers {
    /// The ubershader for `scene`: 8 slots, or 32 when its area and linear
    /// lights need more (a random scene has at most 32 points).
    fn get(&mut self, scene: &Scene, switches: Switches) -> &Uber {
        let points: usize = scene.lights.iter().map(|l| l.shape.sample_count()).sum();
        let options = UberOptions {
            max_lights: if points <= 8 { 8 } else { 32 },
            switches,
        };
        let shape = Shape::of(scene);
        let at = match self
            .0
            .iter()
            .position(|(s, o, _)| *s == shape && *o == options)
        {
            Some(at) => at,
            None => {
                let u = uber::compile(&shape, &options).unwrap_or_else(|e| panic!("{e}"));
                self.0.push((shape, options, u));
                self.0.len() - 1
            }
        };
        &self.0[at].2
    }
}

fn close(a: [f64; 4], b: [f64; 4]) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= TOLERANCE * y.abs().max(1.0))
}

#[test]
fn the_ubershader_computes_each_scenes_colours() {
    let mut rng = Rng::new(random::COVERAGE_SEED);
    let mut ubers = Ubers::default();
    let mut scenes: Vec<(String, Scene)> = lightc_tests::spec_paths()
        .iter()
        .map(|p| (p.display().to_string(), lightc::spec::load(p).unwrap()))
        .filter(|(_, s)| {
            s.lights
                .iter()
                .map(|l| l.shape.sample_count())
                .sum::<usize>()
                <= 32
        })
        .collect();
    scenes.extend((0..300).map(|i| (format!("random scene {i}"), random::scene(&mut rng))));
    for (name, scene) in &scenes {
        let specialised = lightc::compile(scene, &Options::default()).unwrap();
        let u = ubers.get(scene, Switches::Uniforms);
        let uniforms = u.uniforms(scene).unwrap_or_else(|e| panic!("{name}: {e}"));
        for _ in 0..6 {
            let (position, normal) = random::sample(&mut rng);
            let sample = Sample { position, normal };
            for face in [Face::Front, Face::Back] {
                let want = specialised.eval(&sample, face, Precision::F64);
                let got = u
                    .compiled()
                    .eval_with(&sample, face, Precision::F64, &uniforms);
                assert!(
                    close(got, want),
                    "{name}: ubershader {got:?}, specialised {want:?} at {sample:?} {face:?}"
                );
            }
        }
    }
    // One ubershader per shape, not per scene.
    assert!(
        ubers.0.len() < scenes.len() / 4,
        "{} ubershaders",
        ubers.0.len()
    );
}

#[test]
fn scenes_of_one_shape_share_one_shader() {
    let mut rng = Rng::new(11);
    let mut a = random::scene(&mut rng);
    a.lights.truncate(2);
    let mut b = random::scene(&mut rng);
    b.shading = a.shading;
    b.model = a.model;
    b.two_side = a.two_side;
    b.lights.truncate(5);
    let u = uber::compile(&Shape::of(&a), &UberOptions::default()).unwrap();
    assert!(u.fits(&a).is_ok() && u.fits(&b).is_ok());
    assert_ne!(u.uniforms(&a).unwrap(), u.uniforms(&b).unwrap());
    // The key of the ubershader is one for both, and not a specialised one's.
    let key = u.compiled().key(lightc::key::Target::Wgsl);
    let specialised = lightc::compile(&a, &Options::default()).unwrap();
    assert_ne!(key, specialised.key(lightc::key::Target::Wgsl));
    let overrides = uber::compile(
        &Shape::of(&a),
        &UberOptions {
            switches: Switches::Overrides,
            ..UberOptions::default()
        },
    )
    .unwrap();
    assert_ne!(key, overrides.compiled().key(lightc::key::Target::Wgsl));
    let wgsl = overrides.compiled().wgsl().unwrap();
    assert!(wgsl.contains("override light_count: f32;"), "{wgsl}");
    // naga's SPIR-V writer refuses overrides: the override form is WGSL only.
    assert!(overrides.compiled().spirv().is_err());
}

#[test]
fn scenes_it_cannot_draw_are_refused() {
    let scene = lightc_tests::spec("eight_lights.ron");
    let u = uber::compile(
        &Shape::of(&scene),
        &UberOptions {
            max_lights: 4,
            ..UberOptions::default()
        },
    )
    .unwrap();
    let e = u.uniforms(&scene).unwrap_err();
    assert!(
        matches!(e, UberError::TooManyLights { points: 8, max: 4 }),
        "{e}"
    );
    let other = Scene {
        shading: match scene.shading {
            lightc::Shading::PerVertex => lightc::Shading::PerFragment,
            lightc::Shading::PerFragment => lightc::Shading::PerVertex,
        },
        ..Scene::default()
    };
    assert_eq!(
        u.uniforms(&other).unwrap_err().to_string(),
        "the scene's `shading` differs from the ubershader's"
    );
    let e = uber::compile(
        &Shape::of(&scene),
        &UberOptions {
            max_lights: 0,
            ..UberOptions::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "an ubershader has 1 to 64 light slots, not 0"
    );
}

/// How many random scenes the GPU test draws; `LIGHTC_UBER_SCENES`
/// overrides it (`docs/variants.md` reports the full 200).
fn gpu_scenes() -> usize {
    std::env::var("LIGHTC_UBER_SCENES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10)
}

#[test]
fn random_scenes_in_the_ubershader_on_every_target() {
    let Some(devices) = crate::gpu::devices() else {
        return;
    };
    let mut rng = Rng::new(0x0b_e5_4a_de);
    let mut ubers = Ubers::default();
    let mut overrides = Ubers::default();
    let (mut reports, mut fragments) = (0, 0);
    for k in 0..gpu_scenes() {
        let scene = random::scene(&mut rng);
        let samples: Vec<Sample> = (0..12)
            .map(|_| {
                let (position, normal) = random::sample(&mut rng);
                Sample { position, normal }
            })
            .collect();
        let mut moved = scene.clone();
        moved.model_view = random::model_view(&mut rng);
        let options = PlanOptions {
            points: true,
            triangles: 3,
            ..PlanOptions::default()
        };
        let u = ubers.get(&scene, Switches::Uniforms);
        let uniforms = vec![u.uniforms(&scene).unwrap(), u.uniforms(&moved).unwrap()];
        let plan = Plan::new(u.compiled(), &samples, &uniforms, options);
        for target in Target::ALL {
            let report = gpu::validate(u.compiled(), &plan, &devices, target)
                .unwrap_or_else(|e| panic!("scene {k}: {e}"));
            assert!(
                report.passed(),
                "scene {k} {target:?}: {}\n{scene:#?}",
                report.details()
            );
            reports += 1;
            fragments += report.samples;
        }
        // The override form on WGSL, the switches fixed by the pipeline.
        let o = overrides.get(&scene, Switches::Overrides);
        let uniforms = vec![o.uniforms(&scene).unwrap(), o.uniforms(&moved).unwrap()];
        let constants = o.constants(&uniforms[0]);
        let plan = Plan::new(o.compiled(), &samples, &uniforms, options);
        let report =
            gpu::validate_with_constants(o.compiled(), &plan, &devices, Target::Wgsl, &constants)
                .unwrap_or_else(|e| panic!("scene {k}, overrides: {e}"));
        assert!(
            report.passed(),
            "scene {k} overrides: {}\n{scene:#?}",
            report.details()
        );
        reports += 1;
        fragments += report.samples;
    }
    eprintln!(
        "ubershader: {} random scenes, {reports} reports, {fragments} samples checked, {} ubershaders",
        gpu_scenes(),
        ubers.0.len() + overrides.0.len()
    );
}

/// The hybrid renderer draws the ubershader first, then, once the worker
/// has compiled it, the specialised pipeline, and both draw the scene:
/// their pixels agree within 1e-3 (both are held to the interpreter
/// elsewhere; this checks the switch and the uniforms each is given).
#[test]
fn the_hybrid_switches_from_the_ubershader_to_the_specialised_shader() {
    use lightc_runtime::hybrid::{Hybrid, HybridOptions};
    use lightc_runtime::{Draw, Size, throughput};
    let Some(devices) = crate::gpu::devices() else {
        return;
    };
    let gpu = devices.get(gpu::Backend::Vulkan).unwrap();
    let gpu = std::sync::Arc::new(
        lightc_runtime::Gpu::new(gpu::Backend::Vulkan).unwrap_or_else(|e| {
            panic!("a second Vulkan device beside {}: {e}", gpu.adapter_name())
        }),
    );
    let mut scene = lightc_tests::spec("spotlight.ron");
    scene.model_view =
        glam::DMat4::from_translation(glam::DVec3::new(0.0, 0.0, -3.0)).to_cols_array_2d();
    let mut hybrid =
        Hybrid::new(gpu.clone(), &Shape::of(&scene), HybridOptions::default()).unwrap();
    hybrid.projection =
        glam::dcamera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.5, 10.0)
            .to_cols_array_2d();
    let (vertices, indices) = throughput::grid();
    let draw = |choice: &lightc_runtime::hybrid::Choice| {
        gpu.render(
            &choice.pipeline,
            Size {
                width: 32,
                height: 32,
            },
            &vertices,
            Some(&indices),
            &[Draw {
                uniforms: choice.uniforms.clone(),
                range: 0..indices.len() as u32,
            }],
        )
        .unwrap()
    };
    let first = hybrid.choose(&scene).unwrap();
    assert!(first.uber, "a new scene draws with the ubershader");
    let uber_pixels = draw(&first);
    hybrid.wait_idle();
    let later = hybrid.choose(&scene).unwrap();
    assert!(
        !later.uber,
        "the specialised pipeline is ready after the worker"
    );
    let specialised_pixels = draw(&later);
    let worst = uber_pixels
        .iter()
        .zip(&specialised_pixels)
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0f32, f32::max);
    assert!(
        worst <= 1e-3,
        "ubershader and specialised differ by {worst}"
    );
    assert!(
        specialised_pixels.iter().any(|p| p[0] > 0.05),
        "the grid is lit"
    );
    let stats = hybrid.stats();
    assert_eq!((stats.misses, stats.hits, stats.compiled), (1, 1, 1));
}
