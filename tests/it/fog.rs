//! GL's fog (2.1 §3.10): the factor of each mode at known distances, its
//! extremes, and that a scene without fog pays nothing for it.
//!
//! The scenes here have no lights and an emission-only material, so the
//! lit colour is the emission exactly and the fogged colour is
//! `f·e + (1 − f)·C_f` with `f` from the eye distance alone.

use lightc::spec::{Fog, FogMode};
use lightc::{Material, Sample, Scene};

const EMISSION: [f64; 4] = [0.9, 0.5, 0.1, 0.75];
const FOG_COLOUR: [f64; 4] = [0.2, 0.3, 0.4, 1.0];

fn scene(fog: Fog) -> Scene {
    Scene {
        scene_ambient: [0.0, 0.0, 0.0, 1.0],
        front: Material {
            diffuse: [0.0, 0.0, 0.0, EMISSION[3]],
            emission: EMISSION,
            ..Material::BLACK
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

/// Every evaluator, both frequencies, at eye-space `position`, within the
/// guards' tolerances (`tests/it/guards.rs`): f64 to rounding, and f32
/// within 1e-6, where `exp2` is correctly rounded and the distance and the
/// blend add a few roundings.
#[track_caller]
fn check(name: &str, fog: Fog, position: [f64; 3], expected: [f64; 4]) {
    let sample = Sample {
        position,
        normal: [0.0, 0.0, 1.0],
    };
    crate::guards::check(name, scene(fog), sample, expected);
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
        lightc_tests::compile(s, &lightc::Options::default())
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
