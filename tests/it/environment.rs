//! Environment mapping: Vulkan's cube face selection in the interpreter
//! against the reference's (each written from the spec's table), their
//! edge cases (ties, axes, face edges, where a linear filter reads the
//! neighbouring faces), the interpreter against the reference on random
//! mirrored scenes (points and quads, every filter), the zero cost of
//! leaving the map out, and the GPU check on every target (including that
//! a cube whose faces are swapped fails it).

use lightc::interp::Uniforms;
use lightc::spec::{Environment, Texture, Textures};
use lightc::{Face, Options, Precision, Sample, Scene, Shading, Surface, reference};
use lightc_runtime::{self as gpu, Plan, PlanOptions, Target};
use lightc_tests::maps;
use lightc_tests::random::{self, Rng};
use lightc_tests::{relative_error, spec};

use crate::gpu::devices;

/// The interpreter and the reference compute in f64 and differ only by the
/// order of roundings; the texel is the same one.
const TOLERANCE: f64 = 1e-12;

fn colour(rng: &mut Rng) -> [f64; 4] {
    [rng.unit(), rng.unit(), rng.unit(), rng.unit()]
}

/// A cube whose every texel is distinct: face `f`, texel `(i, j)` holds
/// `(f, i, j, 1) / 8`-ish values, so a texel identifies its face and place.
fn labelled(n: u32) -> Environment {
    let faces = (0..6)
        .map(|f| Texture::Texels {
            size: [n, n],
            texels: (0..n * n)
                .map(|k| {
                    let (i, j) = (k % n, k / n);
                    [
                        f64::from(f) / 8.0,
                        f64::from(i) / f64::from(n),
                        f64::from(j) / f64::from(n),
                        1.0,
                    ]
                })
                .collect(),
        })
        .collect();
    Environment::cube(faces)
}

/// The compiled cube's texture, its sampler and its default texels.
fn ir_cube(
    environment: &Environment,
) -> (
    lightc::ir::Texture,
    lightc::ir::Sampler,
    lightc::texture::Image,
) {
    let scene = Scene {
        shading: Shading::PerFragment,
        textures: Textures {
            environment: Some(environment.clone()),
            ..Textures::default()
        },
        ..Scene::default()
    };
    let compiled = lightc_tests::compile(&scene, &Options::default()).expect("compiles");
    let texture = compiled.program().textures[0].clone();
    assert!(texture.is_cube());
    let sampler = compiled.program().samplers[texture.sampler as usize].sampler;
    (texture, sampler, compiled.textures()[0].clone())
}

#[test]
fn face_selection_follows_the_vulkan_table() {
    use lightc::ir::cube_face;
    // (direction, layer, s, t), worked by hand from the table.
    let cases: &[([f64; 3], u32, f64, f64)] = &[
        ([2.0, 0.5, -1.0], 0, 0.75, 0.375),   // +x: sc = −rz, tc = −ry
        ([-2.0, 0.5, -1.0], 1, 0.25, 0.375),  // −x: sc = +rz, tc = −ry
        ([0.5, 4.0, 1.0], 2, 0.5625, 0.625),  // +y: sc = +rx, tc = +rz
        ([0.5, -4.0, 1.0], 3, 0.5625, 0.375), // −y: sc = +rx, tc = −rz
        ([0.5, 1.0, 2.0], 4, 0.625, 0.25),    // +z: sc = +rx, tc = −ry
        ([0.5, 1.0, -2.0], 5, 0.375, 0.25),   // −z: sc = −rx, tc = −ry
        // Ties: z wins over y and x, y over x.
        ([1.0, 1.0, 1.0], 4, 1.0, 0.0),
        ([-1.0, -1.0, -1.0], 5, 1.0, 1.0),
        ([1.0, 0.0, 1.0], 4, 1.0, 0.5),
        ([0.0, -1.0, 1.0], 4, 0.5, 1.0),
        ([1.0, 1.0, 0.0], 2, 1.0, 0.5),
        ([-1.0, -1.0, 0.0], 3, 0.0, 0.5),
        // Axes: face centres.
        ([1.0, 0.0, 0.0], 0, 0.5, 0.5),
        ([0.0, 0.0, -3.0], 5, 0.5, 0.5),
    ];
    for &(r, layer, s, t) in cases {
        assert_eq!(cube_face(r), (layer, s, t), "{r:?}");
    }
}

#[test]
fn cube_sampling_matches_the_reference_at_the_edges() {
    // Nearest and linear (which reads across the face edges and averages
    // the corners), at every tie, axis, texel edge and centre.
    let mut rng = Rng::new(0xe4_0001);
    for n in [1u32, 2, 4, 16] {
        for filter in [lightc::spec::Filter::Nearest, lightc::spec::Filter::Linear] {
            let mut environment = labelled(n);
            environment.sampling.filter = filter;
            let (_, sampler, image) = ir_cube(&environment);
            let mut directions: Vec<[f64; 3]> = Vec::new();
            // Every tie and axis: components from {−1, 0, 1}, not all zero.
            for k in 0..27 {
                let d = [k % 3, (k / 3) % 3, k / 9].map(|c| f64::from(c) - 1.0);
                if d != [0.0; 3] {
                    directions.push(d);
                }
            }
            // Texel edges and centres on every face: sc, tc at multiples of 1/(2n).
            for face in 0..6 {
                for a in 0..=2 * n {
                    for b in 0..=2 * n {
                        let sc = f64::from(a) / f64::from(n) - 1.0;
                        let tc = f64::from(b) / f64::from(n) - 1.0;
                        let mut d = [sc, tc, 0.0];
                        d.rotate_right(face as usize / 2);
                        d[face as usize / 2] = if face % 2 == 0 { 1.0 } else { -1.0 };
                        directions.push(d);
                    }
                }
            }
            for _ in 0..2000 {
                let [x, y, z] = rng.unit_vec3();
                directions.push([x, y, z]);
            }
            let zero = lightc::interp::Derivatives::default();
            for r in directions {
                let got = lightc::interp::texture::sample_cube(&image, &sampler, r, &zero);
                let want =
                    reference::texture::cube(&image, &environment.sampling, r, [0.0; 3], [0.0; 3]);
                let e = relative_error(got, want);
                assert!(
                    e < 1e-14,
                    "n = {n}, {filter:?}, r = {r:?}: {got:?} against {want:?}"
                );
            }
        }
    }
}

/// A random scene made per-fragment with an environment map, and
/// sometimes other maps too.
fn mirrored_scene(rng: &mut Rng) -> Scene {
    let scene = random::scene(rng);
    let diffuse = rng.chance(0.3).then(|| maps::map(rng));
    Scene {
        shading: Shading::PerFragment,
        textures: Textures {
            diffuse,
            environment: Some(maps::cube(rng)),
            reflectivity: colour(rng),
            ..Textures::default()
        },
        ..scene
    }
}

fn check_against_reference(scene: &Scene, rng: &mut Rng, samples: usize) -> f64 {
    lightc::spec::check(scene).unwrap_or_else(|e| panic!("{e}\n{scene:#?}"));
    let compiled = lightc_tests::compile(scene, &Options::default()).expect("compiles");
    let uniforms = compiled.default_uniforms();
    let textures = compiled.textures();
    let mut worst: f64 = 0.0;
    for _ in 0..samples {
        let quad = crate::textures::random_quad(rng);
        let fragments = quad.map(|(sample, surface)| reference::Fragment {
            position: sample.position,
            normal: sample.normal,
            surface,
        });
        for face in [Face::Front, Face::Back] {
            let (sample, surface) = quad[0];
            let got = compiled.eval_at(&sample, &surface, face, Precision::F64, &uniforms);
            let want = reference::shade_fragment(scene, textures, &fragments[0], face);
            let e = relative_error(got, want);
            assert!(
                e <= TOLERANCE,
                "interpreter {got:?}, reference {want:?} (error {e:e}) at {sample:?} {face:?}\n{scene:#?}"
            );
            worst = worst.max(e);
            let got = compiled.eval_quad(&quad, face, Precision::F64, &uniforms, textures);
            let want = reference::shade_quad(scene, textures, &fragments, face);
            for k in 0..4 {
                let e = relative_error(got[k], want[k]);
                assert!(
                    e <= TOLERANCE,
                    "lane {k}: interpreter {:?}, reference {:?} (error {e:e}) at {quad:?} {face:?}\n{scene:#?}",
                    got[k],
                    want[k]
                );
                worst = worst.max(e);
            }
        }
    }
    worst
}

#[test]
fn interpreter_matches_reference_on_mirrored_scenes() {
    let mut rng = Rng::new(0xe4_0002);
    let mut worst = check_against_reference(&spec("environment.ron"), &mut rng, 300);
    for _ in 0..200 {
        let scene = mirrored_scene(&mut rng);
        worst = worst.max(check_against_reference(&scene, &mut rng, 10));
    }
    eprintln!("mirrored scenes: worst relative error {worst:e}");
}

#[test]
fn the_reflection_picks_the_mirrored_face() {
    // A black, unlit surface facing +z at (0, 0, −2): the eye looks along
    // −z, so R = (0, 0, 1) and the colour is ρ ⊙ the +z face's centre
    // texel; tilting the normal towards +x sends R to the +x face.
    let environment = labelled(4);
    let scene = Scene {
        shading: Shading::PerFragment,
        scene_ambient: [0.0; 4],
        lights: vec![],
        textures: Textures {
            environment: Some(environment),
            reflectivity: [1.0, 1.0, 0.5, 1.0],
            ..Textures::default()
        },
        ..Scene::default()
    };
    let compiled = lightc_tests::compile(&scene, &Options::default()).expect("compiles");
    let uniforms = compiled.default_uniforms();
    let at = |normal: [f64; 3]| {
        compiled.eval_at(
            &Sample {
                position: [0.0, 0.0, -2.0],
                normal,
            },
            &Surface::default(),
            Face::Front,
            Precision::F64,
            &uniforms,
        )
    };
    // +z (layer 4), s = t = ½: texel (2, 2) of 4.
    assert_eq!(at([0.0, 0.0, 1.0]), [0.5, 0.5, 0.25, 1.0]);
    // N = (0.6, 0, 0.8): I·N = −0.8, R = I + 1.6 N = (0.96, 0, 0.28), face
    // +x (layer 0), sc = −rz = −0.28, s = ½(−0.28/0.96 + 1) ≈ 0.354: column
    // 1; tc = −ry = 0, t = ½: row 2.
    assert_eq!(at([0.6, 0.0, 0.8]), [0.0, 0.25, 0.25, 1.0]);
}

#[test]
fn no_environment_costs_nothing() {
    let plain = spec("per_fragment.ron");
    let mut with_reflectivity = plain.clone();
    // A reflectivity without a map changes nothing.
    with_reflectivity.textures.reflectivity = [0.25, 0.5, 0.75, 1.0];
    let a = lightc_tests::compile(&plain, &Options::default()).expect("compiles");
    let b = lightc_tests::compile(&with_reflectivity, &Options::default()).expect("compiles");
    assert_eq!(a.wgsl().unwrap(), b.wgsl().unwrap());
    assert_eq!(a.spirv().unwrap(), b.spirv().unwrap());
    assert!(!a.wgsl().unwrap().contains("texture_cube"));
    let mirrored =
        lightc_tests::compile(&spec("environment.ron"), &Options::default()).expect("compiles");
    let wgsl = mirrored.wgsl().unwrap();
    assert!(wgsl.contains("texture_cube<f32>"), "{wgsl}");
    assert_eq!(wgsl.matches("textureSample(").count(), 1);
}

#[test]
fn swapped_faces_fail_the_check() {
    // The plan holds the spec's cube; render with the +x and −x faces
    // swapped (and the shaders the same): the GPU's face selection must
    // then disagree with the interpreter's.
    let Some(devices) = devices() else { return };
    let scene = spec("environment.ron");
    let mut off = scene.clone();
    let Some(environment) = off.textures.environment.as_mut() else {
        panic!("environment.ron has a cube map");
    };
    environment.faces.swap(0, 1);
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
            ..PlanOptions::default()
        },
    );
    for target in Target::ALL {
        let gpu_ = devices
            .get(target.backend().expect("a wgpu target"))
            .expect("opened above");
        let report = plan.run(&compiled, gpu_, target).expect("runs");
        assert!(report.passed(), "{target:?}: {}", report.summary());
        let report = plan
            .run_with_textures(&compiled, gpu_, target, compiled_off.textures())
            .expect("runs");
        assert!(
            !report.passed() && report.failed > 0,
            "{target:?}: {}",
            report.summary()
        );
    }
}
