//! Texture maps: the interpreter against the reference, the texel lookup
//! against its definition, the zero cost of declaring none, and the GPU
//! check on every target (including that a wrong texel fails it).

use lightc::interp::Uniforms;
use lightc::spec::{Texture, Textures};
use lightc::{Face, Options, Precision, Sample, Scene, Shading, Surface, reference};
use lightc_runtime::{self as gpu, Plan, PlanOptions, Target};
use lightc_tests::random::{self, Rng};
use lightc_tests::{relative_error, spec};

use crate::gpu::devices;

/// The interpreter and the reference compute in f64 and differ only by the
/// order of roundings, as in `reference.rs`; the texel is the same one.
const TOLERANCE: f64 = 1e-12;

fn texel(rng: &mut Rng) -> [f64; 4] {
    [rng.unit(), rng.unit(), rng.unit(), rng.unit()]
}

fn size(rng: &mut Rng) -> [u32; 2] {
    [1 << rng.below(5), 1 << rng.below(5)]
}

fn texture(rng: &mut Rng) -> Texture {
    match rng.below(3) {
        0 => Texture::Checker {
            size: size(rng),
            a: texel(rng),
            b: texel(rng),
        },
        1 => Texture::Gradient {
            size: size(rng),
            from: texel(rng),
            to: texel(rng),
        },
        _ => {
            let size = size(rng);
            let texels = (0..size[0] * size[1]).map(|_| texel(rng)).collect();
            Texture::Texels { size, texels }
        }
    }
}

/// A random scene made per-fragment, with one or both maps.
fn textured_scene(rng: &mut Rng) -> Scene {
    let scene = random::scene(rng);
    let map = |rng: &mut Rng| rng.chance(0.6).then(|| texture(rng));
    let (diffuse, specular) = (map(rng), map(rng));
    // At most one of a normal map and a bump map.
    let (normal, bump) = match rng.below(3) {
        0 => (Some(texture(rng)), None),
        1 => (None, Some(texture(rng))),
        _ => (None, None),
    };
    Scene {
        shading: Shading::PerFragment,
        textures: Textures {
            diffuse,
            specular,
            normal,
            bump,
            bump_scale: rng.range(-4.0, 4.0),
            ..Textures::default()
        },
        ..scene
    }
}

fn check_against_reference(scene: &Scene, rng: &mut Rng, samples: usize) -> f64 {
    lightc::spec::check(scene).unwrap_or_else(|e| panic!("{e}\n{scene:#?}"));
    let compiled = lightc_tests::compile(scene, &Options::default()).expect("compiles");
    let uniforms = compiled.default_uniforms();
    let mut worst: f64 = 0.0;
    for _ in 0..samples {
        let (position, normal) = random::sample(rng);
        // Coordinates well outside [0, 1] exercise the repeat wrap.
        let texcoord = [rng.range(-3.0, 4.0), rng.range(-3.0, 4.0)];
        // Any tangent, not necessarily perpendicular to the normal, either sign.
        let [tx, ty, tz] = rng.unit_vec3();
        let length = rng.range(0.25, 4.0);
        let sign = if rng.chance(0.5) { 1.0 } else { -1.0 };
        let surface = Surface {
            texcoord,
            tangent: [tx * length, ty * length, tz * length, sign],
        };
        for face in [Face::Front, Face::Back] {
            let got = compiled.eval_at(
                &Sample { position, normal },
                &surface,
                face,
                Precision::F64,
                &uniforms,
            );
            let want = reference::shade_textured(scene, position, normal, &surface, face);
            let e = relative_error(got, want);
            assert!(
                e <= TOLERANCE,
                "interpreter {got:?}, reference {want:?} (error {e:e}) at p={position:?} n={normal:?} uv={texcoord:?} {face:?}\n{scene:#?}"
            );
            worst = worst.max(e);
        }
    }
    worst
}

#[test]
fn interpreter_matches_reference_on_textured_scenes() {
    let mut rng = Rng::new(0x7e47_0001);
    let mut worst = check_against_reference(&spec("textured.ron"), &mut rng, 400);
    for _ in 0..200 {
        let scene = textured_scene(&mut rng);
        worst = worst.max(check_against_reference(&scene, &mut rng, 20));
    }
    eprintln!("textured scenes: worst relative error {worst:e}");
    let mut rng = Rng::new(0x7e47_0002);
    check_against_reference(&spec("normal_mapped.ron"), &mut rng, 400);
    check_against_reference(&spec("bumped.ron"), &mut rng, 400);
}

/// A one-light scene lit along `light` with a bump map: the red channel
/// of the light's diffuse term at a surface facing +z, tangent +x with
/// sign `w`, in the middle of the map.
fn bump_lit(texels: Vec<[f64; 4]>, size: [u32; 2], light: [f64; 4], w: f64) -> f64 {
    let mut scene = Scene {
        shading: Shading::PerFragment,
        scene_ambient: [0.0, 0.0, 0.0, 1.0],
        lights: vec![lightc::Light {
            position: light,
            ..lightc::Light::gl_default(0)
        }],
        textures: Textures {
            bump: Some(Texture::Texels { size, texels }),
            ..Textures::default()
        },
        ..Scene::default()
    };
    scene.front.diffuse = [1.0; 4];
    lightc::spec::check(&scene).expect("valid");
    let compiled = lightc_tests::compile(&scene, &Options::default()).expect("compiles");
    compiled.eval_at(
        &Sample {
            position: [0.0; 3],
            normal: [0.0, 0.0, 1.0],
        },
        &Surface {
            texcoord: [0.5, 0.5],
            tangent: [1.0, 0.0, 0.0, w],
        },
        Face::Front,
        Precision::F64,
        &compiled.default_uniforms(),
    )[0]
}

#[test]
fn bumps_tilt_the_normal_downhill() {
    let grey = |h: f64| [h, 0.0, 0.0, 1.0];
    let (x, minus_x) = ([1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0]);
    let (y, minus_y) = ([0.0, 1.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0]);
    // Height rising along +u (columns): the normal leans towards −u = −x.
    let ramp_u: Vec<[f64; 4]> = (0..4).map(|i| grey(f64::from(i) / 4.0)).collect();
    assert!(bump_lit(ramp_u.clone(), [4, 1], minus_x, 1.0) > 0.1);
    assert_eq!(bump_lit(ramp_u, [4, 1], x, 1.0), 0.0);
    // Height rising along +v (rows). With w = 1, B = N̂ × T̂ = +y points
    // towards −v (up the image), so +v is −y and the normal leans to +y;
    // w = −1 mirrors the frame.
    let ramp_v: Vec<[f64; 4]> = (0..4).map(|j| grey(f64::from(j) / 4.0)).collect();
    assert!(bump_lit(ramp_v.clone(), [1, 4], y, 1.0) > 0.1);
    assert_eq!(bump_lit(ramp_v.clone(), [1, 4], minus_y, 1.0), 0.0);
    assert!(bump_lit(ramp_v.clone(), [1, 4], minus_y, -1.0) > 0.1);
    assert_eq!(bump_lit(ramp_v, [1, 4], y, -1.0), 0.0);
    // A flat height field leaves the facing normal: no light from the side.
    let flat = vec![grey(0.5); 4];
    assert_eq!(bump_lit(flat.clone(), [2, 2], x, 1.0), 0.0);
    assert_eq!(bump_lit(flat, [2, 2], [0.0, 0.0, 1.0, 0.0], 1.0), 1.0);
}

#[test]
fn a_flat_normal_map_changes_nothing() {
    // The texel (0.5, 0.5, 1) encodes t = (0, 0, 1): n′ = N̂, whatever the
    // tangent, so the colour is the unmapped scene's (to rounding: n′ is
    // N̂ normalised once more).
    let base = spec("per_fragment.ron");
    let mapped = Scene {
        textures: Textures {
            normal: Some(Texture::Checker {
                size: [1, 1],
                a: [0.5, 0.5, 1.0, 1.0],
                b: [0.5, 0.5, 1.0, 1.0],
            }),
            ..Textures::default()
        },
        ..base.clone()
    };
    let plain = lightc_tests::compile(&base, &Options::default()).expect("compiles");
    let compiled = lightc_tests::compile(&mapped, &Options::default()).expect("compiles");
    let uniforms = plain.default_uniforms();
    let mut rng = Rng::new(0x7e47_0003);
    for _ in 0..200 {
        let (position, normal) = random::sample(&mut rng);
        let [tx, ty, tz] = rng.unit_vec3();
        let surface = Surface {
            texcoord: [rng.unit(), rng.unit()],
            tangent: [tx, ty, tz, 1.0],
        };
        let sample = Sample { position, normal };
        let want = plain.eval_at(&sample, &surface, Face::Front, Precision::F64, &uniforms);
        let got = compiled.eval_at(&sample, &surface, Face::Front, Precision::F64, &uniforms);
        assert!(
            relative_error(got, want) < 1e-12,
            "{got:?} against {want:?}"
        );
    }
}

#[test]
fn a_tilted_normal_map_tilts_the_normal_towards_the_tangent() {
    // One light along +x, the surface facing +z with its tangent along +x:
    // unmapped, n · l = 0 (no diffuse); the texel (1, 0.5, 0.5) encodes
    // t = (1, 0, 0), so n′ = T̂ = +x and the light hits it head on. The
    // bitangent's sign flips the effect of green: (0.5, 1, 0.5) gives
    // n′ = B = w (N × T) = w · (+y).
    let scene = |texel: [f64; 4], light: [f64; 4]| {
        let mut scene = Scene {
            shading: Shading::PerFragment,
            scene_ambient: [0.0, 0.0, 0.0, 1.0],
            lights: vec![lightc::Light {
                position: light,
                ..lightc::Light::gl_default(0)
            }],
            textures: Textures {
                normal: Some(Texture::Texels {
                    size: [1, 1],
                    texels: vec![texel],
                }),
                ..Textures::default()
            },
            ..Scene::default()
        };
        scene.front.diffuse = [1.0; 4];
        scene
    };
    let shade = |scene: &Scene, w: f64| {
        let compiled = lightc_tests::compile(scene, &Options::default()).expect("compiles");
        compiled.eval_at(
            &Sample {
                position: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
            },
            &Surface {
                texcoord: [0.5, 0.5],
                tangent: [1.0, 0.0, 0.0, w],
            },
            Face::Front,
            Precision::F64,
            &compiled.default_uniforms(),
        )[0]
    };
    let x = [1.0, 0.0, 0.0, 0.0];
    let y = [0.0, 1.0, 0.0, 0.0];
    assert_eq!(shade(&scene([1.0, 0.5, 0.5, 1.0], x), 1.0), 1.0);
    assert_eq!(shade(&scene([0.5, 0.5, 1.0, 1.0], x), 1.0), 0.0);
    assert_eq!(shade(&scene([0.5, 1.0, 0.5, 1.0], y), 1.0), 1.0);
    assert_eq!(shade(&scene([0.5, 1.0, 0.5, 1.0], y), -1.0), 0.0);
}

/// Emission 0, no lights, ambient 1 everywhere: the colour is the diffuse
/// map's texel (times 1), alpha included.
fn texel_probe(texture: Texture) -> lightc::Compiled {
    let mut scene = Scene {
        shading: Shading::PerFragment,
        scene_ambient: [1.0; 4],
        lights: vec![],
        textures: Textures {
            diffuse: Some(texture),
            ..Textures::default()
        },
        ..Scene::default()
    };
    scene.front.ambient = [1.0; 4];
    scene.front.diffuse = [1.0; 4];
    lightc::spec::check(&scene).expect("valid");
    lightc_tests::compile(&scene, &Options::default()).expect("compiles")
}

#[test]
fn texel_lookup_is_nearest_and_repeats() {
    // 4 × 2 texels, each distinct: texel (i, j) = (i / 4, j / 2, 0.25, 1).
    let texels: Vec<[f64; 4]> = (0..8)
        .map(|k| [f64::from(k % 4) / 4.0, f64::from(k / 4) / 2.0, 0.25, 1.0])
        .collect();
    let compiled = texel_probe(Texture::Texels {
        size: [4, 2],
        texels: texels.clone(),
    });
    let uniforms = compiled.default_uniforms();
    let at = |u: f64, v: f64, precision| {
        compiled.eval_at(
            &Sample {
                position: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
            },
            &Surface {
                texcoord: [u, v],
                ..Surface::default()
            },
            Face::Front,
            precision,
            &uniforms,
        )
    };
    for precision in [Precision::F64, Precision::F32] {
        for j in 0..2 {
            for i in 0..4 {
                let want = texels[j * 4 + i];
                // Anywhere inside the texel, and a whole period away either side.
                for (du, dv) in [(0.01, 0.02), (0.5, 0.5), (0.99, 0.97)] {
                    for shift in [-2.0, -1.0, 0.0, 1.0, 3.0] {
                        let u = (i as f64 + du) / 4.0 + shift;
                        let v = (j as f64 + dv) / 2.0 - shift;
                        assert_eq!(at(u, v, precision), want, "({u}, {v}) {precision:?}");
                    }
                }
            }
        }
        // The texel's left and top edges belong to it: floor, not round.
        assert_eq!(at(0.25, 0.5, precision), texels[4 + 1]);
        assert_eq!(at(-0.0, 0.0, precision), texels[0]);
    }
}

#[test]
fn patterns_follow_their_definitions() {
    let white = [1.0; 4];
    let black = [0.0, 0.0, 0.0, 1.0];
    let checker = Texture::Checker {
        size: [2, 2],
        a: white,
        b: black,
    }
    .texels();
    assert_eq!(checker, vec![white, black, black, white]);
    let gradient = Texture::Gradient {
        size: [4, 2],
        from: [0.0; 4],
        to: [0.75, 1.5 / 2.0, 0.0, 0.375],
    }
    .texels();
    assert_eq!(gradient[1], [0.25, 0.25, 0.0, 0.125]);
    assert_eq!(gradient[3], [0.75, 0.75, 0.0, 0.375]);
    assert_eq!(gradient[4..], gradient[..4]);
}

#[test]
fn no_maps_cost_nothing() {
    // `textures: ()` is the same scene as no `textures` at all, byte for byte.
    let plain = lightc::spec::parse(b"Scene(shading: PerFragment)", "a.ron").expect("parses");
    let empty =
        lightc::spec::parse(b"Scene(shading: PerFragment, textures: ())", "b.ron").expect("parses");
    assert_eq!(plain, empty);
    let a = lightc_tests::compile(&plain, &Options::default()).expect("compiles");
    let b = lightc_tests::compile(&empty, &Options::default()).expect("compiles");
    assert_eq!(a.wgsl().unwrap(), b.wgsl().unwrap());
    assert_eq!(a.spirv().unwrap(), b.spirv().unwrap());
    assert!(!a.wgsl().unwrap().contains("texcoord"));
    // A map whose material colour is zero adds no term: black specular
    // with a specular map samples nothing.
    let mut scene = spec("textured.ron");
    scene.front.specular = [0.0, 0.0, 0.0, 1.0];
    let compiled = lightc_tests::compile(&scene, &Options::default()).expect("compiles");
    assert_eq!(
        compiled
            .wgsl()
            .unwrap()
            .matches("textureSampleLevel")
            .count(),
        1
    );
}

#[test]
fn a_wrong_texel_fails_the_check() {
    // The plan holds the spec's texels; render with one texel of the
    // checker changed by 1e-3 (and the shaders otherwise the same).
    let Some(devices) = devices() else { return };
    let scene = spec("textured.ron");
    let mut off = scene.clone();
    let Some(Texture::Checker { a, .. }) = off.textures.diffuse.as_mut() else {
        panic!("textured.ron's diffuse map is a checker");
    };
    a[0] -= 1e-3;
    let compiled = lightc_tests::compile(&scene, &Options::default()).expect("compiles");
    let compiled_off = lightc_tests::compile(&off, &Options::default()).expect("compiles");
    let samples = gpu::samples(&scene, 64);
    let uniforms: Vec<Uniforms<f64>> = vec![compiled.default_uniforms()];
    let plan = Plan::new(
        &compiled,
        &samples,
        &uniforms,
        PlanOptions {
            points: true,
            triangles: 4,
        },
    );
    for target in Target::ALL {
        let gpu_ = devices.get(target.backend()).expect("opened above");
        assert!(plan.run(&compiled, gpu_, target).expect("runs").passed());
        let report = plan.run(&compiled_off, gpu_, target).expect("runs");
        assert!(
            !report.passed() && report.failed > 0,
            "{target:?}: {}",
            report.summary()
        );
    }
}
