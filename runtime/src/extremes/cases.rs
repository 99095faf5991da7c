//! The extremes suite's cases: each a scene and one sample where a naive or
//! a cheap evaluation gives a different or non-finite colour, grouped by
//! the term that is extreme. The order is the table's.

use super::Case;
use lightc::spec::Ranges;
use lightc::{Light, Material, Sample, Scene};

/// `1/√2`: a normal at 45° between two axes.
const S: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The suite's cases, each where a naive or a cheap evaluation gives a
/// different or non-finite colour.
pub fn cases() -> Vec<Case> {
    let mut out = Cases::default();
    specular(&mut out);
    grazing(&mut out);
    distances(&mut out);
    spots(&mut out);
    subnormals(&mut out);
    normals(&mut out);
    clamps(&mut out);
    ranged(&mut out);
    out.0
}

/// The cases collected so far.
#[derive(Default)]
struct Cases(Vec<Case>);

impl Cases {
    /// Adds a case, with the scene ambient black so that only the lights
    /// contribute.
    fn add(&mut self, name: &str, scene: Scene, position: [f64; 3], normal: [f64; 3]) {
        self.0.push(Case {
            name: name.into(),
            scene: Scene {
                scene_ambient: [0.0, 0.0, 0.0, 1.0],
                ..scene
            },
            sample: Sample { position, normal },
        });
    }
}

fn grey(c: f64) -> [f64; 4] {
    [c, c, c, 1.0]
}

fn white_light(position: [f64; 4]) -> Light {
    Light {
        position,
        ..Light::gl_default(0)
    }
}

/// GL's default scene with this front material and these lights.
fn lit(front: Material, lights: Vec<Light>) -> Scene {
    Scene {
        front,
        lights,
        ..Scene::default()
    }
}

fn x_light() -> Vec<Light> {
    vec![white_light([1.0, 0.0, 0.0, 0.0])]
}

fn z_light() -> Vec<Light> {
    vec![white_light([0.0, 0.0, 1.0, 0.0])]
}

/// A grey diffuse and specular material with this exponent.
fn shiny(shininess: f64) -> Material {
    Material {
        diffuse: grey(0.25),
        specular: grey(0.5),
        shininess,
        ..Material::BLACK
    }
}

/// A diffuse-only grey.
fn diffuse() -> Material {
    Material {
        diffuse: grey(0.75),
        ..Material::BLACK
    }
}

/// A diffuse-only magenta.
fn magenta() -> Material {
    Material {
        diffuse: [0.5, 0.0, 0.5, 1.0],
        ..Material::BLACK
    }
}

/// Shininess 0 and 128, and N.H = 0.
fn specular(out: &mut Cases) {
    out.add(
        "shininess 0, n.h = 0 (GL: 0^0 = 1)",
        lit(shiny(0.0), x_light()),
        [0.0; 3],
        [S, 0.0, -S],
    );
    let tilt = |degrees: f64| {
        let a = f64::to_radians(degrees);
        [a.sin(), 0.0, a.cos()]
    };
    // The light along +z and the infinite viewer: h = +z, n.h = cos(angle).
    out.add(
        "shininess 128, n.h = cos 2 deg",
        lit(shiny(128.0), z_light()),
        [0.0; 3],
        tilt(2.0),
    );
    out.add(
        "shininess 128, n.h = cos 25 deg",
        lit(shiny(128.0), z_light()),
        [0.0; 3],
        tilt(25.0),
    );
    // N.H = 0 with a positive exponent: the lobe is 0, the diffuse stays.
    out.add(
        "n.h = 0, shininess 10",
        lit(shiny(10.0), x_light()),
        [0.0; 3],
        [S, 0.0, -S],
    );
}

/// N.L → 0⁺, and the light opposite the viewer.
fn grazing(out: &mut Cases) {
    // N.L → 0⁺: the light grazes the surface; f_i = 1 keeps the specular.
    for e in [1e-4, 1e-20, 1e-40] {
        let name = format!(
            "n.l = {e:e} (grazing{})",
            if e < 1e-38 { ", subnormal" } else { "" }
        );
        // Shininess 1, where Schlick's power is exact: the row shows the
        // grazing angle, not the approximation.
        let scene = lit(
            Material {
                diffuse: grey(1.0),
                ..shiny(1.0)
            },
            vec![white_light([1.0, 0.0, e, 0.0])],
        );
        out.add(&name, scene, [0.0; 3], [0.0, 0.0, 1.0]);
    }
    // The light exactly opposite the infinite viewer: h = 0.
    for shininess in [10.0, 0.0] {
        out.add(
            &format!("light opposite the viewer (h = 0), shininess {shininess}"),
            lit(shiny(shininess), vec![white_light([0.0, 0.0, -1.0, 0.0])]),
            [0.0; 3],
            [0.0, 0.0, -1.0],
        );
    }
}

/// The light at the vertex, distances from 1e-30 to 1e30, and extreme
/// attenuation.
fn distances(out: &mut Cases) {
    // The light at the vertex: VP = 0, only the ambient term stays.
    let full = Material {
        ambient: grey(1.0),
        diffuse: grey(1.0),
        specular: grey(1.0),
        shininess: 5.0,
        ..Material::BLACK
    };
    let at_vertex = Light {
        ambient: grey(0.25),
        constant_attenuation: 2.0,
        linear_attenuation: 1.0,
        ..white_light([0.5, -1.0, 2.0, 1.0])
    };
    out.add(
        "light at the vertex (VP = 0)",
        lit(full, vec![at_vertex]),
        [0.5, -1.0, 2.0],
        [0.0, 0.0, 1.0],
    );
    // Distances from 1e-30 to 1e30.
    for d in [1e-30, 1e-10, 1e10, 1e30] {
        out.add(
            &format!("light at distance {d:e}"),
            lit(diffuse(), vec![white_light([0.0, 0.0, d, 1.0])]),
            [0.0; 3],
            [0.0, 0.0, 1.0],
        );
    }
    let quadratic = Light {
        quadratic_attenuation: 1.0,
        ..white_light([0.0, 0.0, 1e30, 1.0])
    };
    out.add(
        "light at distance 1e30, attenuation 1/d^2",
        lit(diffuse(), vec![quadratic]),
        [0.0; 3],
        [0.0, 0.0, 1.0],
    );
    out.add(
        "vertex at distance 1e30 from a light",
        lit(diffuse(), vec![white_light([0.0, 0.0, 0.0, 1.0])]),
        [0.0, 0.0, -1e30],
        [0.0, 0.0, 1.0],
    );
    // Attenuation (0, 0, 1e-30): att = 1e30 at d = 1, the denominator's
    // floor at d = 1e-20.
    for d in [1.0, 1e-20] {
        let light = Light {
            constant_attenuation: 0.0,
            quadratic_attenuation: 1e-30,
            ..white_light([0.0, 0.0, d, 1.0])
        };
        out.add(
            &format!("attenuation (0, 0, 1e-30), d = {d:e}"),
            lit(magenta(), vec![light]),
            [0.0; 3],
            [0.0, 0.0, 1.0],
        );
    }
}

/// Spots: at the cutoff ± 1 ulp (of the f32 cutoff), cutoff 0 and 90,
/// exponent 128.
fn spots(out: &mut Cases) {
    let ambient = Material {
        ambient: grey(1.0),
        ..Material::BLACK
    };
    let spot = |exponent: f64, cutoff: f64| Light {
        ambient: grey(0.5),
        spot_cutoff: cutoff,
        spot_exponent: exponent,
        ..white_light([0.0, 0.0, 1.0, 1.0])
    };
    let ulp30 = f64::from(f32::from_bits(30f32.to_bits() + 1)) - 30.0;
    let edge = {
        let a = 30f64.to_radians();
        [3.0 * a.sin(), 0.0, 1.0 - 3.0 * a.cos()]
    };
    for (name, cutoff) in [
        (
            "spot cutoff 30 + 1 ulp, vertex on the 30 deg edge",
            30.0 + ulp30,
        ),
        (
            "spot cutoff 30 - 1 ulp, vertex on the 30 deg edge",
            30.0 - ulp30,
        ),
    ] {
        out.add(
            name,
            lit(ambient.clone(), vec![spot(0.0, cutoff)]),
            edge,
            [0.0, 0.0, 1.0],
        );
    }
    out.add(
        "spot cutoff 0, on the axis",
        lit(ambient.clone(), vec![spot(7.0, 0.0)]),
        [0.0, 0.0, -3.0],
        [0.0, 0.0, 1.0],
    );
    out.add(
        "spot cutoff 0, off the axis",
        lit(ambient.clone(), vec![spot(7.0, 0.0)]),
        [0.01, 0.0, -3.0],
        [0.0, 0.0, 1.0],
    );
    out.add(
        "spot cutoff 90, on the edge, exponent 0",
        lit(ambient.clone(), vec![spot(0.0, 90.0)]),
        [1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
    );
    out.add(
        "spot cutoff 90, on the edge, exponent 2",
        lit(ambient.clone(), vec![spot(2.0, 90.0)]),
        [1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
    );
    out.add(
        "spot exponent 128, 5 deg off the axis",
        lit(ambient, vec![spot(128.0, 45.0)]),
        {
            let a = 5f64.to_radians();
            [3.0 * a.sin(), 0.0, 1.0 - 3.0 * a.cos()]
        },
        [0.0, 0.0, 1.0],
    );
}

/// Subnormal inputs (below 2^-126: a GPU may flush them to 0).
fn subnormals(out: &mut Cases) {
    out.add(
        "subnormal normal (0, 0, 1e-39), normalize on",
        Scene {
            normalize: true,
            ..lit(diffuse(), z_light())
        },
        [0.0; 3],
        [0.0, 0.0, 1e-39],
    );
    out.add(
        "subnormal position (1e-40, -1e-40, 1e-41)",
        lit(diffuse(), vec![white_light([0.0, 0.0, 1.0, 1.0])]),
        [1e-40, -1e-40, 1e-41],
        [0.0, 0.0, 1.0],
    );
}

/// Zero-length and non-unit normals, and a non-uniform scale in the
/// model-view, each with normalize on and off.
fn normals(out: &mut Cases) {
    // Shininess 1: Schlick's power is exact there, so these rows show
    // the normals' extreme, not the approximation (the rows above do).
    // Dim, so that a normal longer than 1 does not clamp the colour.
    let glossy = Material {
        diffuse: grey(0.2),
        specular: grey(0.1),
        shininess: 1.0,
        ..Material::BLACK
    };
    let oblique = || vec![white_light([1.0, 2.0, 3.0, 0.0])];
    let on_off = |on: bool| if on { "on" } else { "off" };
    for (normal, what) in [
        ([0.0, 0.0, 0.0], "zero-length normal"),
        ([0.0, 0.0, 3.0], "normal of length 3"),
        ([0.0, 0.0, 0.25], "normal of length 0.25"),
    ] {
        for on in [true, false] {
            let scene = Scene {
                normalize: on,
                ..lit(glossy.clone(), oblique())
            };
            out.add(
                &format!("{what}, normalize {}", on_off(on)),
                scene,
                [0.0; 3],
                normal,
            );
        }
    }
    // Non-uniform scale in the model-view: normals go through the inverse
    // transpose.
    for on in [true, false] {
        let scene = Scene {
            normalize: on,
            model_view: [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 4.0, 0.0, 0.0],
                [0.0, 0.0, 0.25, 0.0],
                [0.0, 0.0, -2.0, 1.0],
            ],
            ..lit(glossy.clone(), oblique())
        };
        out.add(
            &format!("model-view scale (1, 4, 0.25), normalize {}", on_off(on)),
            scene,
            [0.3, 0.2, 0.1],
            [0.6, 0.48, 0.64],
        );
    }
    // GL_RESCALE_NORMAL: exact for a uniform scale (the normal comes out
    // unit), GL's f = 1/|(m31, m32, m33)| for another, and 1e-15 scales.
    let scaled = |x: f64, y: f64, z: f64| {
        [
            [x, 0.0, 0.0, 0.0],
            [0.0, y, 0.0, 0.0],
            [0.0, 0.0, z, 0.0],
            [0.0, 0.0, -2.0, 1.0],
        ]
    };
    for (what, model_view) in [
        ("uniform scale 4", scaled(4.0, 4.0, 4.0)),
        ("scale (1, 4, 0.25)", scaled(1.0, 4.0, 0.25)),
        ("uniform scale 1e-15", scaled(1e-15, 1e-15, 1e-15)),
    ] {
        let scene = Scene {
            rescale_normal: true,
            model_view,
            ..lit(glossy.clone(), oblique())
        };
        out.add(
            &format!("rescale normal, model-view {what}"),
            scene,
            [0.3, 0.2, 0.1],
            [0.6, 0.48, 0.64],
        );
    }
}

/// Scenes with declared ranges, each sampled at an edge of what it
/// declares: there the guards the ranges proved unnecessary are gone, and
/// the shader must still be exact and finite.
fn ranged(out: &mut Cases) {
    let wide = |ranges: Ranges| Ranges {
        normal_length: Some([1.0, 1.0]),
        model_view_scale: Some([1.0, 1.0]),
        ..ranges
    };
    let local = |scene: Scene| Scene {
        local_viewer: true,
        ..scene
    };
    // The eye vector at the nearest and farthest declared distances.
    for d in [1e-6, 1e6] {
        let scene = Scene {
            ranges: wide(Ranges {
                eye_distance: Some([1e-6, 1e6]),
                ..Ranges::default()
            }),
            ..local(lit(shiny(10.0), z_light()))
        };
        out.add(
            &format!("ranges: eye at distance {d:e}, eye_distance (1e-6, 1e6)"),
            scene,
            [0.0, 0.0, -d],
            [0.0, S, S],
        );
    }
    // A headlight: the light at the eye, the vertex at the nearest
    // declared distance from it, attenuated by 1 / (1 + d^2).
    let headlight = Light {
        quadratic_attenuation: 1.0,
        ..white_light([0.0, 0.0, 0.0, 1.0])
    };
    for d in [1e-6, 1e6] {
        let scene = Scene {
            ranges: wide(Ranges {
                eye_distance: Some([1e-6, 1e6]),
                ..Ranges::default()
            }),
            ..local(lit(shiny(10.0), vec![headlight.clone()]))
        };
        out.add(
            &format!("ranges: headlight, vertex at distance {d:e}"),
            scene,
            [0.0, 0.0, -d],
            [0.0, 0.0, 1.0],
        );
    }
    // The normal at the shortest and longest declared lengths, through
    // model-views at the ends of the declared scales.
    let glossy = Material {
        diffuse: grey(0.5),
        specular: grey(0.25),
        shininess: 3.0,
        ..Material::BLACK
    };
    for (length, scale) in [(1e-3, 1e2), (1e3, 1e-2)] {
        let scene = Scene {
            normalize: true,
            model_view: [
                [scale, 0.0, 0.0, 0.0],
                [0.0, scale, 0.0, 0.0],
                [0.0, 0.0, scale, 0.0],
                [0.0, 0.0, -2.0, 1.0],
            ],
            ranges: Ranges {
                normal_length: Some([1e-3, 1e3]),
                model_view_scale: Some([1e-2, 1e2]),
                ..Ranges::default()
            },
            ..lit(glossy.clone(), vec![white_light([1.0, 2.0, 3.0, 0.0])])
        };
        out.add(
            &format!("ranges: normal of length {length:e}, model-view scale {scale:e}"),
            scene,
            [0.0; 3],
            [0.0, length * S, length * S],
        );
    }
    // An attenuation without its floor (k0 = 0): the vertex at the
    // nearest declared distance, 1e-3, where 1/d^2 = 1e6.
    let close = Light {
        constant_attenuation: 0.0,
        quadratic_attenuation: 1.0,
        ..white_light([0.0, 0.0, 0.0, 1.0])
    };
    let scene = Scene {
        ranges: wide(Ranges {
            eye_distance: Some([1e-3, 1e3]),
            ..Ranges::default()
        }),
        ..lit(magenta(), vec![close])
    };
    out.add(
        "ranges: attenuation 1/d^2, vertex at distance 1e-3",
        scene,
        [0.0, 0.0, -1e-3],
        [0.0, 0.0, 1.0],
    );
    // A colour the ranges prove within [0, 1]: no clamp, at its greatest.
    let scene = Scene {
        ranges: wide(Ranges::default()),
        normalize: true,
        ..lit(diffuse(), z_light())
    };
    out.add(
        "ranges: no clamp (colour at most 0.75), n = l",
        scene,
        [0.0; 3],
        [0.0, 0.0, 1.0],
    );
    // The half vector proven away from 0 (a light in front, geometry
    // from 1 to 10 deep): at the nearest depth, the highlight's peak.
    let scene = Scene {
        ranges: wide(Ranges {
            eye_distance: Some([1.0, 20.0]),
            eye_depth: Some([1.0, 10.0]),
            ..Ranges::default()
        }),
        ..local(lit(shiny(64.0), vec![white_light([0.0, 0.0, 4.0, 1.0])]))
    };
    out.add(
        "ranges: light in front, vertex at depth 1",
        scene,
        [0.0, 0.0, -1.0],
        [0.0, 0.0, 1.0],
    );
}

/// Colours above 1 before the clamp.
fn clamps(out: &mut Cases) {
    let bright = Light {
        diffuse: grey(4.0),
        ..white_light([0.0, 0.0, 1.0, 0.0])
    };
    out.add(
        "diffuse 4 x 0.5 = 2 before the clamp",
        lit(magenta(), vec![bright]),
        [0.0; 3],
        [0.0, 0.0, 1.0],
    );
    let separate = Scene {
        separate_specular: true,
        ..lit(
            Material {
                diffuse: grey(0.9),
                specular: grey(0.9),
                shininess: 1.0,
                ..Material::BLACK
            },
            z_light(),
        )
    };
    out.add(
        "separate specular, 0.9 + 0.9 before the clamp",
        separate,
        [0.0; 3],
        [0.0, 0.0, 1.0],
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_case_is_named_once_and_the_scenes_check() {
        let cases = cases();
        for (i, c) in cases.iter().enumerate() {
            assert!(
                cases[i + 1..].iter().all(|d| d.name != c.name),
                "{}",
                c.name
            );
            lightc::spec::check(&c.scene).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        }
        assert!(cases.len() >= 30);
    }
}
