//! The accuracy tiers: what `Fast` and `Approximate` change, and what they keep.
//!
//! Each tier is modelled in the IR, so the interpreter and the GPU check
//! hold it to its own operations (`tests/it/gpu.rs`, `validators.rs`); here
//! it is held to GL's equation where its approximations are exact, and to
//! finiteness everywhere.

use lightc::{Accuracy, Face, Light, Material, Options, Precision, Sample, Scene, Shading};
use lightc_tests::random::{self, Rng};

fn tier(scene: &Scene, accuracy: Accuracy) -> Scene {
    Scene {
        accuracy,
        ..scene.clone()
    }
}

/// The tiers other than `Exact`.
const CHEAPER: [Accuracy; 2] = [Accuracy::Fast, Accuracy::Approximate];

#[test]
fn cheaper_tiers_are_finite_on_every_spec_and_random_scene() {
    let mut rng = Rng::new(0xfa57);
    let mut scenes: Vec<Scene> = lightc_tests::spec_paths()
        .iter()
        .map(|p| lightc::spec::load(p).unwrap())
        .collect();
    scenes.extend((0..300).map(|_| random::scene(&mut rng)));
    for (scene, accuracy) in scenes.iter().flat_map(|s| CHEAPER.map(|a| (s, a))) {
        let compiled = lightc_tests::compile(&tier(scene, accuracy), &Options::default()).unwrap();
        for _ in 0..8 {
            let (position, normal) = random::sample(&mut rng);
            let sample = Sample { position, normal };
            for face in [Face::Front, Face::Back] {
                for precision in [Precision::F64, Precision::F32] {
                    let c = compiled.eval(&sample, face, precision);
                    assert!(
                        c.iter().all(|x| x.is_finite() && (0.0..=1.0).contains(x)),
                        "{c:?} {scene:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn cheaper_tiers_match_gl_where_their_approximations_are_exact() {
    // Diffuse only and spot exponents 0 (no power to approximate), per
    // vertex, unit normals and an orthonormal model-view (no
    // renormalisation to skip): Fast and Approximate differ from Exact
    // only by the normalisation's rounding.
    let mut rng = Rng::new(0xd1ff);
    for _ in 0..200 {
        let mut scene = random::scene(&mut rng);
        scene.shading = Shading::PerVertex;
        scene.model = lightc::Model::Lambert;
        scene.model_view = lightc::spec::IDENTITY;
        for light in &mut scene.lights {
            light.spot_exponent = 0.0;
        }
        for accuracy in CHEAPER {
            let compiled =
                lightc_tests::compile(&tier(&scene, accuracy), &Options::default()).unwrap();
            for _ in 0..8 {
                let (position, normal) = random::sample(&mut rng);
                let len = normal.iter().map(|x| x * x).sum::<f64>().sqrt();
                let normal = normal.map(|x| x / len);
                let sample = Sample { position, normal };
                let got = compiled.eval(&sample, Face::Front, Precision::F64);
                let want = lightc::reference::shade(&scene, position, normal, Face::Front);
                for (g, w) in got.iter().zip(want) {
                    assert!(
                        (g - w).abs() <= 1e-12 * w.abs().max(1.0),
                        "{accuracy:?}: {got:?} vs {want:?}\n{scene:#?}"
                    );
                }
            }
        }
    }
}

#[test]
fn fast_keeps_gl_powers_and_per_fragment_normals() {
    // Fast changes only how vectors are normalised: on every random scene
    // (powers, spots, per-fragment shading with non-unit normals and
    // scaling model-views) its f64 colour is GL's to within the rounding
    // that inverseSqrt's form adds, far below 1/255.
    let mut rng = Rng::new(0xfa51);
    for _ in 0..300 {
        let scene = random::scene(&mut rng);
        let compiled =
            lightc_tests::compile(&tier(&scene, Accuracy::Fast), &Options::default()).unwrap();
        for _ in 0..8 {
            let (position, normal) = random::sample(&mut rng);
            for face in [Face::Front, Face::Back] {
                let sample = Sample { position, normal };
                let got = compiled.eval(&sample, face, Precision::F64);
                let want = lightc::reference::shade(&scene, position, normal, face);
                for (g, w) in got.iter().zip(want) {
                    assert!((g - w).abs() <= 1e-9, "{got:?} vs {want:?}\n{scene:#?}");
                }
            }
        }
    }
}

#[test]
fn schlick_power_is_exact_at_its_ends_and_keeps_zero_to_the_zero() {
    // One white light along +z, white specular, infinite viewer: the lobe
    // is n·ĥ, and the specular term is lobe^s exactly at lobe 1 and 0.
    let black = Material {
        ambient: [0.0, 0.0, 0.0, 1.0],
        diffuse: [0.0, 0.0, 0.0, 1.0],
        specular: [1.0, 1.0, 1.0, 1.0],
        emission: [0.0, 0.0, 0.0, 1.0],
        shininess: 0.0,
    };
    for shininess in [0.0, 1.0, 37.5, 128.0] {
        let scene = Scene {
            accuracy: Accuracy::Approximate,
            scene_ambient: [0.0, 0.0, 0.0, 1.0],
            front: Material {
                shininess,
                ..black.clone()
            },
            lights: vec![Light {
                position: [0.0, 0.0, 1.0, 0.0],
                ..Light::gl_default(0)
            }],
            ..Scene::default()
        };
        let compiled = lightc_tests::compile(&scene, &Options::default()).unwrap();
        // n = ĥ = (0, 0, 1): lobe 1, so 1^s = 1.
        let head_on = Sample {
            position: [0.0; 3],
            normal: [0.0, 0.0, 1.0],
        };
        assert_eq!(compiled.eval(&head_on, Face::Front, Precision::F64)[0], 1.0);
        // n ⊥ ĥ but n·VP > 0: lobe 0, so 0^s: 1 for s = 0, else 0.
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let scene = Scene {
            lights: vec![Light {
                position: [1.0, 0.0, 0.0, 0.0],
                ..Light::gl_default(0)
            }],
            ..scene
        };
        let compiled = lightc_tests::compile(&scene, &Options::default()).unwrap();
        let grazing = Sample {
            position: [0.0; 3],
            normal: [s, 0.0, -s],
        };
        let want = if shininess == 0.0 { 1.0 } else { 0.0 };
        let got = compiled.eval(&grazing, Face::Front, Precision::F64)[0];
        assert!((got - want).abs() < 1e-12, "s = {shininess}: {got}");
    }
}
