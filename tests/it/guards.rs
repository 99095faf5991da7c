//! The numerical guards at the extremes, each checked in the f64 and f32
//! interpreters and the reference model (see `docs/spec-format.md`,
//! "Numerical guards").
//!
//! Each case has a value GL's equation gives exactly; all three evaluators
//! must give it, and every output must be finite.

use lightc::{Face, Light, Material, Precision, Sample, Scene, Shading};

/// f32 results are within a few ULP of values near 1; 1e-6 is ~8 ULP at 1.
const F32_TOLERANCE: f64 = 1e-6;
const F64_TOLERANCE: f64 = 1e-12;

fn scene(front: Material, lights: Vec<Light>) -> Scene {
    Scene {
        scene_ambient: [0.0, 0.0, 0.0, 1.0],
        front,
        lights,
        ..Scene::default()
    }
}

/// Checks every evaluator, in both shading frequencies, against `expected`.
#[track_caller]
pub(crate) fn check(name: &str, mut scene: Scene, sample: Sample, expected: [f64; 4]) {
    for shading in [Shading::PerVertex, Shading::PerFragment] {
        scene.shading = shading;
        // Per-fragment renormalises; the guard cases all use unit normals.
        let compiled =
            lightc_tests::compile(&scene, &lightc::Options::default()).expect("compiles");
        let reference =
            lightc::reference::shade(&scene, sample.position, sample.normal, Face::Front);
        for (who, got, tolerance) in [
            ("reference", reference, F64_TOLERANCE),
            (
                "interp f64",
                compiled.eval(&sample, Face::Front, Precision::F64),
                F64_TOLERANCE,
            ),
            (
                "interp f32",
                compiled.eval(&sample, Face::Front, Precision::F32),
                F32_TOLERANCE,
            ),
        ] {
            assert!(
                got.iter().all(|c| c.is_finite()),
                "{name} ({shading:?}): {who} gave {got:?}"
            );
            let error = got
                .iter()
                .zip(expected)
                .map(|(g, e)| (g - e).abs())
                .fold(0.0, f64::max);
            assert!(
                error <= tolerance,
                "{name} ({shading:?}): {who} gave {got:?}, expected {expected:?} (error {error:e} > {tolerance:e})"
            );
        }
    }
}

fn white_light(position: [f64; 4]) -> Light {
    Light {
        position,
        ..Light::gl_default(0)
    }
}

#[test]
fn shininess_zero_is_gl_zero_to_the_zero() {
    // n ⊙ ĥ is exactly 0 here, yet n ⊙ VP > 0: GL's 0^0 = 1 makes the
    // specular term s_cm * s_cli = 0.5; a bare pow(0, 0) gives 0 on lavapipe.
    let front = Material {
        specular: [0.5, 0.5, 0.5, 1.0],
        shininess: 0.0,
        ..Material::BLACK
    };
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let sample = Sample {
        position: [0.0; 3],
        normal: [s, 0.0, -s],
    };
    check(
        "0^0",
        scene(front.clone(), vec![white_light([1.0, 0.0, 0.0, 0.0])]),
        sample,
        [0.5, 0.5, 0.5, 1.0],
    );
    // With n ⊙ VP = 0, f_i = 0 and the specular term vanishes.
    let sample = Sample {
        position: [0.0; 3],
        normal: [0.0, 1.0, 0.0],
    };
    check(
        "0^0 with f_i = 0",
        scene(front, vec![white_light([1.0, 0.0, 0.0, 0.0])]),
        sample,
        [0.0, 0.0, 0.0, 1.0],
    );
}

#[test]
fn half_vector_zero_when_light_opposite_eye() {
    // Infinite viewer (0,0,1), light along (0,0,-1): h = 0. The normal faces
    // the light, so the diffuse term is 0.25 and the specular 0^s.
    for (shininess, specular) in [(10.0, 0.0), (0.0, 0.5)] {
        let front = Material {
            diffuse: [0.25, 0.25, 0.25, 1.0],
            specular: [0.5, 0.5, 0.5, 1.0],
            shininess,
            ..Material::BLACK
        };
        let sample = Sample {
            position: [0.0; 3],
            normal: [0.0, 0.0, -1.0],
        };
        let c = 0.25 + specular;
        check(
            "h = 0",
            scene(front, vec![white_light([0.0, 0.0, -1.0, 0.0])]),
            sample,
            [c, c, c, 1.0],
        );
    }
}

#[test]
fn light_at_the_vertex() {
    // VP has length 0: no diffuse, no specular, but the ambient term stays.
    let front = Material {
        ambient: [1.0, 1.0, 1.0, 1.0],
        diffuse: [1.0, 1.0, 1.0, 1.0],
        specular: [1.0, 1.0, 1.0, 1.0],
        shininess: 5.0,
        ..Material::BLACK
    };
    let light = Light {
        ambient: [0.25, 0.25, 0.25, 1.0],
        constant_attenuation: 2.0,
        linear_attenuation: 1.0,
        ..white_light([0.5, -1.0, 2.0, 1.0])
    };
    let sample = Sample {
        position: [0.5, -1.0, 2.0],
        normal: [0.0, 0.0, 1.0],
    };
    check(
        "VP = 0",
        scene(front, vec![light]),
        sample,
        [0.125, 0.125, 0.125, 1.0],
    );
}

#[test]
fn zero_attenuation_denominator() {
    // k0 = k1 = k2 = 0: the denominator is floored at 2^-100, so the light
    // saturates what it reaches and multiplies zero terms to exactly zero.
    let front = Material {
        diffuse: [0.5, 0.0, 0.5, 1.0],
        ..Material::BLACK
    };
    let light = Light {
        constant_attenuation: 0.0,
        ..white_light([0.0, 0.0, 1.0, 1.0])
    };
    let sample = Sample {
        position: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
    };
    check(
        "denominator 0",
        scene(front.clone(), vec![light.clone()]),
        sample,
        [1.0, 0.0, 1.0, 1.0],
    );
    // At the vertex too, with a linear term: d = 0 there.
    let light = Light {
        linear_attenuation: 1.0,
        ..light
    };
    let sample = Sample {
        position: [0.0, 0.0, 1.0],
        normal: [0.0, 0.0, 1.0],
    };
    check(
        "denominator 0 at d = 0",
        scene(front, vec![light]),
        sample,
        [0.0, 0.0, 0.0, 1.0],
    );
}

#[test]
fn huge_distances_do_not_overflow() {
    // |VP|² overflows f32 from 1.8e19 on; the direction must survive.
    let front = Material {
        diffuse: [0.75, 0.75, 0.75, 1.0],
        ..Material::BLACK
    };
    for d in [1e20, 1e25, 1e30, 1e35] {
        let sample = Sample {
            position: [1.0, 2.0, 0.0],
            normal: [0.0, 0.0, 1.0],
        };
        check(
            "far light",
            scene(front.clone(), vec![white_light([0.0, 0.0, d, 1.0])]),
            sample,
            [0.75, 0.75, 0.75, 1.0],
        );
        // With quadratic attenuation the GL value is 0.75 / (1 + d²) ≈ 0.
        let light = Light {
            quadratic_attenuation: 1.0,
            ..white_light([0.0, 0.0, d, 1.0])
        };
        check(
            "far light, 1/d²",
            scene(front.clone(), vec![light]),
            sample,
            [0.0, 0.0, 0.0, 1.0],
        );
        // A vertex far from a light at the origin, lit along −z.
        let far = Sample {
            position: [0.0, 0.0, -d],
            normal: [0.0, 0.0, 1.0],
        };
        let light = white_light([0.0, 0.0, 0.0, 1.0]);
        check(
            "far vertex",
            scene(front.clone(), vec![light]),
            far,
            [0.75, 0.75, 0.75, 1.0],
        );
    }
}

#[test]
fn tiny_distances_do_not_underflow() {
    // |VP|² underflows f32 below 1e-19; the direction must survive.
    let front = Material {
        diffuse: [0.75, 0.75, 0.75, 1.0],
        ..Material::BLACK
    };
    for d in [1e-20, 1e-30] {
        let sample = Sample {
            position: [0.0; 3],
            normal: [0.0, 0.0, 1.0],
        };
        check(
            "near light",
            scene(front.clone(), vec![white_light([0.0, 0.0, d, 1.0])]),
            sample,
            [0.75, 0.75, 0.75, 1.0],
        );
    }
}

#[test]
fn spot_exactly_at_cutoff() {
    // A 90° spot pointing down −z from (0,0,1): a vertex at (1,0,1) lies in
    // the cone's plane, PV · ŝ = 0 = cos 90° exactly: inside (GL's ≥).
    let front = Material {
        ambient: [1.0, 1.0, 1.0, 1.0],
        ..Material::BLACK
    };
    let spot = |exponent: f64, cutoff: f64| Light {
        ambient: [0.5, 0.5, 0.5, 1.0],
        spot_cutoff: cutoff,
        spot_exponent: exponent,
        ..white_light([0.0, 0.0, 1.0, 1.0])
    };
    let edge = Sample {
        position: [1.0, 0.0, 1.0],
        normal: [0.0, 0.0, 1.0],
    };
    // spot = 0^0 = 1 at the edge with exponent 0, and 0^e = 0 for e > 0.
    check(
        "cutoff 90, exponent 0",
        scene(front.clone(), vec![spot(0.0, 90.0)]),
        edge,
        [0.5, 0.5, 0.5, 1.0],
    );
    check(
        "cutoff 90, exponent 2",
        scene(front.clone(), vec![spot(2.0, 90.0)]),
        edge,
        [0.0, 0.0, 0.0, 1.0],
    );
    // Just above the plane is outside.
    let outside = Sample {
        position: [1.0, 0.0, 1.0 + 1e-3],
        normal: [0.0, 0.0, 1.0],
    };
    check(
        "cutoff 90, outside",
        scene(front.clone(), vec![spot(0.0, 90.0)]),
        outside,
        [0.0, 0.0, 0.0, 1.0],
    );
    // Cutoff 0: only the axis itself, where PV · ŝ = 1 exactly.
    let axis = Sample {
        position: [0.0, 0.0, -3.0],
        normal: [0.0, 0.0, 1.0],
    };
    check(
        "cutoff 0, on axis",
        scene(front.clone(), vec![spot(7.0, 0.0)]),
        axis,
        [0.5, 0.5, 0.5, 1.0],
    );
    let off = Sample {
        position: [0.01, 0.0, -3.0],
        normal: [0.0, 0.0, 1.0],
    };
    check(
        "cutoff 0, off axis",
        scene(front, vec![spot(7.0, 0.0)]),
        off,
        [0.0, 0.0, 0.0, 1.0],
    );
}

#[test]
fn zero_normal_with_normalize() {
    // normalize of a zero normal is the zero vector: no diffuse, no NaN.
    let front = Material {
        ambient: [0.5, 0.5, 0.5, 1.0],
        diffuse: [1.0; 4],
        ..Material::BLACK
    };
    let mut s = scene(front, vec![white_light([0.0, 0.0, 1.0, 0.0])]);
    s.normalize = true;
    s.lights[0].ambient = [1.0, 1.0, 1.0, 1.0];
    let sample = Sample {
        position: [0.0; 3],
        normal: [0.0; 3],
    };
    check("zero normal", s, sample, [0.5, 0.5, 0.5, 1.0]);
}

#[test]
fn eye_at_the_vertex_with_local_viewer() {
    // VP_e has length 0 at the eye itself: h = VP, so n ⊙ ĥ = n ⊙ VP = 1.
    let front = Material {
        specular: [0.5, 0.5, 0.5, 1.0],
        shininess: 30.0,
        ..Material::BLACK
    };
    let mut s = scene(front, vec![white_light([0.0, 0.0, 1.0, 0.0])]);
    s.local_viewer = true;
    let sample = Sample {
        position: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
    };
    check("V = eye", s, sample, [0.5, 0.5, 0.5, 1.0]);
}

#[test]
fn back_face_of_one_sided_scene_is_front_colour() {
    let s = Scene::default();
    let compiled = lightc_tests::compile(&s, &lightc::Options::default()).unwrap();
    let sample = Sample {
        position: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
    };
    assert_eq!(
        compiled.eval(&sample, Face::Back, Precision::F64),
        compiled.eval(&sample, Face::Front, Precision::F64)
    );
}
