//! Area and linear lights: what they expand into, and the errors at their limits.
//!
//! An `Area` or `Linear` light is shorthand for a grid of point lights that
//! share its colours equally (`docs/spec-format.md`, "Light shapes"). These
//! tests hold the shorthand to the point lights written out by hand, in both
//! the interpreter and the reference model, and check that a one-sample
//! shape is exactly the point light it names.

use lightc::{Face, LightShape, Precision, Sample, Scene, spec};
use lightc_tests::random::{self, Rng};
use lightc_tests::workspace_root;

/// The f64 interpreter and the reference agree to this (`tests/it/reference.rs`
/// explains the bound); a scene written as points and the same scene written
/// as a shape differ only in how the sample positions were rounded.
const TOLERANCE: f64 = 1e-12;

fn parse(text: &str) -> Scene {
    spec::parse(text.as_bytes(), "shapes.ron").unwrap_or_else(|e| panic!("{e}"))
}

/// The largest component difference between two scenes' interpreted colours
/// (f64) and their reference colours, over random samples and both faces.
fn worst_difference(a: &Scene, b: &Scene) -> f64 {
    let options = lightc::Options::default();
    let (ca, cb) = (
        lightc_tests::compile(a, &options).unwrap(),
        lightc_tests::compile(b, &options).unwrap(),
    );
    let mut rng = Rng::new(0x5_4a9e);
    let mut worst: f64 = 0.0;
    for _ in 0..256 {
        let (position, normal) = random::sample(&mut rng);
        let sample = Sample { position, normal };
        for face in [Face::Front, Face::Back] {
            let pairs = [
                (
                    ca.eval(&sample, face, Precision::F64),
                    cb.eval(&sample, face, Precision::F64),
                ),
                (
                    lightc::reference::shade(a, position, normal, face),
                    lightc::reference::shade(b, position, normal, face),
                ),
                (
                    ca.eval(&sample, face, Precision::F64),
                    lightc::reference::shade(a, position, normal, face),
                ),
            ];
            for (x, y) in pairs {
                for k in 0..4 {
                    let e = (x[k] - y[k]).abs();
                    assert!(!e.is_nan(), "NaN at {position:?} {normal:?}");
                    worst = worst.max(e);
                }
            }
        }
    }
    worst
}

#[test]
fn a_one_sample_shape_is_its_point_light() {
    let point = lightc_tests::spec("point_light.ron");
    for shape in [
        "Area(u: (1.0, 0.0, 0.0), v: (0.0, 1.0, 0.0), samples: (1, 1))",
        "Linear(axis: (0.0, 0.0, 3.0), samples: 1)",
        "Point",
    ] {
        let text = std::fs::read_to_string(workspace_root().join("specs/point_light.ron"))
            .unwrap()
            .replace(
                "specular: (0.0, 0.0, 0.0, 1.0),\n        ),",
                &format!(
                    "specular: (0.0, 0.0, 0.0, 1.0),\n            shape: {shape},\n        ),"
                ),
            );
        let shaped = parse(&text);
        assert_ne!(
            shaped.lights[0].shape == LightShape::Point,
            shape != "Point"
        );
        // The same program, so the same shader, byte for byte.
        let wgsl = |s: &Scene| {
            lightc_tests::compile(s, &lightc::Options::default())
                .unwrap()
                .wgsl()
                .unwrap()
        };
        assert_eq!(wgsl(&shaped), wgsl(&point), "{shape}");
    }
}

#[test]
fn an_area_light_is_its_grid_of_points() {
    // specs/area_12_points.ron writes out a 4 × 3 grid by hand: 0.6 wide,
    // 0.4 tall, centred at (0, 3, 2), each point with 1/12 of white.
    let points = lightc_tests::spec("area_12_points.ron");
    let area = parse(
        "Scene(
            shading: PerFragment,
            local_viewer: true,
            front: (diffuse: (0.8, 0.8, 0.8, 1.0), specular: (0.5, 0.5, 0.5, 1.0), shininess: 16.0),
            lights: [(
                position: (0.0, 3.0, 2.0, 1.0),
                quadratic_attenuation: 0.02,
                shape: Area(u: (0.8, 0.0, 0.0), v: (0.0, 0.6, 0.0), samples: (4, 3)),
            )],
        )",
    );
    assert_eq!(area.lights[0].shape.sample_count(), 12);
    let worst = worst_difference(&area, &points);
    assert!(
        worst <= TOLERANCE,
        "area vs its 12 points differ by {worst:e}"
    );
}

#[test]
fn a_linear_light_is_its_row_of_points() {
    // Four points at x = −0.75, −0.25, 0.25, 0.75 with a quarter each of
    // the colours (ambient too), against a 2-long line of 4 samples.
    let line = parse(
        "Scene(
            local_viewer: true,
            front: (specular: (1.0, 1.0, 1.0, 1.0), shininess: 20.0),
            lights: [(
                position: (0.0, 2.0, 3.0, 1.0),
                ambient: (0.2, 0.4, 0.8, 1.0),
                linear_attenuation: 0.3,
                spot_direction: (0.0, -1.0, -1.0),
                spot_cutoff: 60.0,
                spot_exponent: 2.0,
                shape: Linear(axis: (2.0, 0.0, 0.0), samples: 4),
            )],
        )",
    );
    let point = |x: f64| {
        format!(
            "(position: ({x}, 2.0, 3.0, 1.0), ambient: (0.05, 0.1, 0.2, 1.0),
              diffuse: (0.25, 0.25, 0.25, 1.0), specular: (0.25, 0.25, 0.25, 1.0),
              linear_attenuation: 0.3, spot_direction: (0.0, -1.0, -1.0),
              spot_cutoff: 60.0, spot_exponent: 2.0)"
        )
    };
    let points = parse(&format!(
        "Scene(
            local_viewer: true,
            front: (specular: (1.0, 1.0, 1.0, 1.0), shininess: 20.0),
            lights: [{}],
        )",
        [-0.75, -0.25, 0.25, 0.75].map(point).join(", ")
    ));
    let worst = worst_difference(&line, &points);
    assert!(
        worst <= TOLERANCE,
        "line vs its 4 points differ by {worst:e}"
    );
}

#[test]
fn the_shares_add_up_to_the_light() {
    // However a light is cut up, its samples carry its whole colour: at a
    // point far from the panel (where every sample is nearly as near and as
    // straight on), the area light's diffuse tends to the point light's.
    let point = lightc_tests::spec("point_light.ron");
    let area = lightc_tests::spec("area_light.ron");
    let far = |scene: &Scene| {
        let mut s = scene.clone();
        // Move the light 1e4 away along its own direction from the origin.
        let p = s.lights[0].position;
        s.lights[0].position = [p[0] * 1e4, p[1] * 1e4, p[2] * 1e4, 1.0];
        lightc::reference::shade(&s, [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], Face::Front)
    };
    let (a, p) = (far(&area), far(&point));
    for k in 0..3 {
        assert!((a[k] - p[k]).abs() < 1e-6, "{a:?} vs {p:?}");
    }
    // And near it they differ: on the point light's terminator (a normal
    // at right angles to the centre's direction (2.5, 1.5, -1.5)) the point
    // gives no diffuse, while half the panel still lights the surface.
    let near = |s: &Scene| lightc::reference::shade(s, [0.0; 3], [0.6, 0.0, 1.0], Face::Front);
    let (a, p) = (near(&area), near(&point));
    assert!(a[0] > p[0] + 0.05, "{a:?} vs {p:?}");
}
