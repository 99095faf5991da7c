//! GL's fog (2.1 §3.10): the factor of each mode at known distances, its
//! extremes, and that a scene without fog pays nothing for it.
//!
//! The scenes here have no lights and an emission-only material, so the
//! lit colour is the emission exactly and the fogged colour is
//! `f·e + (1 − f)·C_f` with `f` from the eye distance alone.

use lightc::spec::{Fog, FogMode};
use lightc::{Face, Material, Precision, Sample, Scene, Shading};

/// The f64 interpreter meets the reference to rounding (`tests/it/reference.rs`).
const F64_TOLERANCE: f64 = 1e-12;
/// The f32 interpreter: `exp2` is correctly rounded there, and the distance
/// and the blend add a few more roundings; 1e-6 is about 8 ULP at 1.
const F32_TOLERANCE: f64 = 1e-6;

const EMISSION: [f64; 4] = [0.9, 0.5, 0.1, 0.75];
const FOG_COLOUR: [f64; 4] = [0.2, 0.3, 0.4, 1.0];

fn scene(fog: Fog) -> Scene {
    Scene {
        scene_ambient: [0.0, 0.0, 0.0, 1.0],
        front: Material {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [0.0, 0.0, 0.0, EMISSION[3]],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: EMISSION,
            shininess: 0.0,
        },
        lights: vec![],
        fog: Some(fog),
        ..Scene::default()
    }
}

/// `f·e + (1 − f)·C_f` on rgb, the emission's alpha.
fn fogged(f: f64, fog_colour: [f64; 4]) -> [f64; 4] {
    let mix = |k: usize| f * EMISSION[k] + (1.0 - f) * fog_colour[k];
    [mix(0), mix(1), mix(2), EMISSION[3]]
}

/// Every evaluator, both frequencies, at eye-space `position`.
#[track_caller]
fn check(name: &str, fog: Fog, position: [f64; 3], expected: [f64; 4]) {
    let mut scene = scene(fog);
    for shading in [Shading::PerVertex, Shading::PerFragment] {
        scene.shading = shading;
        let compiled = lightc::compile(&scene, &lightc::Options::default()).expect("compiles");
        let sample = Sample {
            position,
            normal: [0.0, 0.0, 1.0],
        };
        for (who, got, tolerance) in [
            (
                "reference",
                lightc::reference::shade(&scene, position, sample.normal, Face::Front),
                F64_TOLERANCE,
            ),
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
                "{name}: {who} gave {got:?}"
            );
            let error = (0..4)
                .map(|k| (got[k] - expected[k]).abs())
                .fold(0.0, f64::max);
            assert!(
                error <= tolerance,
                "{name} ({shading:?}): {who} gave {got:?}, expected {expected:?} (error {error:e})"
            );
        }
    }
}

fn linear(start: f64, end: f64) -> Fog {
    Fog {
        mode: FogMode::Linear,
        start,
        end,
        color: FOG_COLOUR,
        ..Fog::default()
    }
}

fn exponential(mode: FogMode, density: f64) -> Fog {
    Fog {
        mode,
        density,
        color: FOG_COLOUR,
        ..Fog::default()
    }
}

#[test]
fn linear_fog_runs_from_start_to_end() {
    let fog = linear(2.0, 6.0);
    check(
        "before start",
        fog,
        [0.0, 0.0, -1.0],
        fogged(1.0, FOG_COLOUR),
    );
    check("at start", fog, [0.0, 0.0, -2.0], fogged(1.0, FOG_COLOUR));
    // Distance 4 along a diagonal: |(0, 2.4, -3.2)| = 4, halfway.
    check("halfway", fog, [0.0, 2.4, -3.2], fogged(0.5, FOG_COLOUR));
    check("at end", fog, [0.0, 0.0, -6.0], fogged(0.0, FOG_COLOUR));
    check("past end", fog, [3.0, 0.0, -70.0], fogged(0.0, FOG_COLOUR));
    // start > end runs backwards: thick near, clear far.
    let backwards = linear(6.0, 2.0);
    check(
        "backwards",
        backwards,
        [0.0, 0.0, -3.0],
        fogged(0.25, FOG_COLOUR),
    );
}

#[test]
fn exp_and_exp2_fog_follow_their_exponentials() {
    for d in [0.5f64, 1.0, 3.0, 7.0] {
        let position = [0.0, 0.0, -d];
        let f = (-0.3 * d).exp();
        check(
            "exp",
            exponential(FogMode::Exp, 0.3),
            position,
            fogged(f, FOG_COLOUR),
        );
        let f = (-(0.3 * d) * (0.3 * d)).exp();
        check(
            "exp2",
            exponential(FogMode::Exp2, 0.3),
            position,
            fogged(f, FOG_COLOUR),
        );
    }
    // GL's initial fog: Exp, density 1, colour (0, 0, 0, 0).
    let f = (-2.0f64).exp();
    check(
        "GL's initial fog",
        Fog::default(),
        [0.0, 0.0, -2.0],
        fogged(f, [0.0; 4]),
    );
}

#[test]
fn fog_colour_is_clamped_and_alpha_untouched() {
    let fog = Fog {
        color: [2.0, -1.0, 0.5, 7.0],
        ..linear(0.0, 4.0)
    };
    check(
        "clamped colour",
        fog,
        [0.0, 0.0, -3.0],
        fogged(0.25, [1.0, 0.0, 0.5, 0.0]),
    );
}

#[test]
fn fog_is_finite_at_extreme_distances() {
    // From the eye to 1e30 away, in every mode and at extreme densities: f32
    // cannot square 1e30, and c is capped, so no ∞ · 0 reaches the shader.
    // `f` here is GL's formula in f64, clamped.
    let factor = |fog: &Fog, c: f64| -> f64 {
        match fog.mode {
            FogMode::Linear => (fog.end - c) / (fog.end - fog.start),
            FogMode::Exp => (-fog.density * c).exp(),
            FogMode::Exp2 => (-(fog.density * c).powi(2)).exp(),
        }
        .clamp(0.0, 1.0)
    };
    for fog in [
        linear(0.5, 10.0),
        linear(10.0, 0.5),
        exponential(FogMode::Exp, 0.5),
        exponential(FogMode::Exp2, 0.5),
        exponential(FogMode::Exp, 1e-30),
        exponential(FogMode::Exp2, 1e30),
    ] {
        for (name, position) in [
            ("at the eye", [0.0; 3]),
            ("1e-30 away", [1e-30, 0.0, 0.0]),
            ("1e30 away", [0.0, 1e30, 0.0]),
        ] {
            let c = position.iter().map(|x| x * x).sum::<f64>().sqrt();
            check(name, fog, position, fogged(factor(&fog, c), FOG_COLOUR));
        }
    }
}

#[test]
fn no_fog_costs_nothing() {
    // Density 0 is f = 1 for the exponential modes: the same shader as no fog.
    let plain = Scene {
        fog: None,
        ..scene(Fog::default())
    };
    let wgsl = |s: &Scene| {
        lightc::compile(s, &lightc::Options::default())
            .unwrap()
            .wgsl()
            .unwrap()
    };
    for mode in [FogMode::Exp, FogMode::Exp2] {
        assert_eq!(wgsl(&scene(exponential(mode, 0.0))), wgsl(&plain));
    }
    assert!(!wgsl(&plain).contains("exp2"));
    assert!(wgsl(&scene(exponential(FogMode::Exp, 0.5))).contains("exp2"));
}
