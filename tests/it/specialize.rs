//! Specialisation: the specialised shader, the everything-on shader and
//! shaders with runtime parameters all compute the same colours, and the
//! specialised one carries no term the scene makes zero or constant.

use lightc::interp::Uniforms;
use lightc::ir::{Binary, Builtin, Expr, Program, Unary};
use lightc::lighting::Specialize;
use lightc::spec::{LightField, MaterialField, Param, Side};
use lightc::{Face, Light, Material, Options, Precision, Sample, Scene};
use lightc_tests::random::{self, Rng};

/// The bound the f64 interpreter is held to against the reference (see
/// `tests/it/reference.rs`): relative to max(1, |x|).
const TOLERANCE: f64 = 1e-12;

fn compile(scene: &Scene, specialize: Specialize) -> lightc::Compiled {
    let options = Options {
        specialize,
        ..Options::default()
    };
    lightc_tests::compile(scene, &options).unwrap_or_else(|e| panic!("{e}\n{scene:#?}"))
}

fn close(a: [f64; 4], b: [f64; 4]) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= TOLERANCE * y.abs().max(1.0))
}

fn scenes() -> Vec<(String, Scene)> {
    let mut out: Vec<(String, Scene)> = lightc_tests::spec_paths()
        .iter()
        .map(|p| (p.display().to_string(), lightc::spec::load(p).unwrap()))
        .collect();
    let mut rng = Rng::new(0x5bec_1a11);
    out.extend((0..200).map(|i| (format!("random scene {i}"), random::scene(&mut rng))));
    out
}

#[test]
fn everything_on_computes_the_same_colours() {
    let mut rng = Rng::new(7);
    for (name, scene) in scenes() {
        let ours = compile(&scene, Specialize::Full);
        let all = compile(&scene, Specialize::None);
        for _ in 0..8 {
            let (position, normal) = random::sample(&mut rng);
            let sample = Sample { position, normal };
            for face in [Face::Front, Face::Back] {
                let a = ours.eval(&sample, face, Precision::F64);
                let b = all.eval(&sample, face, Precision::F64);
                assert!(
                    close(a, b),
                    "{name}: specialised {a:?}, everything on {b:?} at {sample:?} {face:?}"
                );
            }
        }
    }
}

/// Copies one field from `src` to `dst` (when `src` has it).
fn copy_param(dst: &mut Scene, src: &Scene, param: Param) {
    fn material(scene: &mut Scene, side: Side) -> &mut Material {
        match side {
            Side::Front => &mut scene.front,
            Side::Back => scene.back.as_mut().expect("dynamic back material exists"),
        }
    }
    match param {
        Param::SceneAmbient => dst.scene_ambient = src.scene_ambient,
        Param::Material(side, field) => {
            let from = match side {
                Side::Front => src.front.clone(),
                Side::Back => src.back_material().clone(),
            };
            let to = material(dst, side);
            match field {
                MaterialField::Ambient => to.ambient = from.ambient,
                MaterialField::Diffuse => to.diffuse = from.diffuse,
                MaterialField::Specular => to.specular = from.specular,
                MaterialField::Emission => to.emission = from.emission,
                MaterialField::Shininess => to.shininess = from.shininess,
            }
        }
        Param::Light(index, field) => {
            let Some(from) = src.lights.get(index) else {
                return;
            };
            let to: &mut Light = &mut dst.lights[index];
            match field {
                LightField::Position => to.position = from.position,
                LightField::Ambient => to.ambient = from.ambient,
                LightField::Diffuse => to.diffuse = from.diffuse,
                LightField::Specular => to.specular = from.specular,
                LightField::SpotDirection => to.spot_direction = from.spot_direction,
                LightField::SpotExponent => to.spot_exponent = from.spot_exponent,
                LightField::SpotCutoff => to.spot_cutoff = from.spot_cutoff,
                LightField::ConstantAttenuation => {
                    to.constant_attenuation = from.constant_attenuation
                }
                LightField::LinearAttenuation => to.linear_attenuation = from.linear_attenuation,
                LightField::QuadraticAttenuation => {
                    to.quadratic_attenuation = from.quadratic_attenuation
                }
            }
        }
    }
}

#[test]
fn runtime_parameters_take_any_valid_value() {
    // A parameter is never folded: the shader must give the reference's
    // colour for the spec's value and for every other valid value, including
    // values that change what a light is (w 0 ↔ 1, cutoff 180 ↔ 30,
    // shininess 0, attenuation 0).
    let mut rng = Rng::new(0xd1_4a41);
    let mut checked = 0;
    for i in 0..300 {
        let mut scene = random::scene(&mut rng);
        let params = random::all_params(&scene);
        scene.dynamic = params
            .into_iter()
            .filter(|_| rng.chance(if i % 10 == 0 { 1.0 } else { 0.3 }))
            .collect();
        scene.dynamic.sort();
        lightc::spec::check(&scene).unwrap();
        let compiled = compile(&scene, Specialize::Full);
        assert_eq!(compiled.params(), scene.dynamic.as_slice());

        for round in 0..4 {
            // Round 0 keeps the spec's values; later rounds take another
            // random scene's values for every dynamic field, and its model-view.
            let mut target = scene.clone();
            if round > 0 {
                // The values must make a valid scene: an area or linear
                // light, say, cannot take a directional position.
                for _ in 0..100 {
                    let other = random::scene(&mut rng);
                    let mut candidate = scene.clone();
                    for &p in &scene.dynamic {
                        copy_param(&mut candidate, &other, p);
                    }
                    candidate.model_view = other.model_view;
                    if lightc::spec::check(&candidate).is_ok() {
                        target = candidate;
                        break;
                    }
                }
            }
            let mut uniforms: Uniforms<f64> = compiled.default_uniforms();
            uniforms.params = scene.dynamic.iter().map(|p| p.value(&target)).collect();
            uniforms.set_model_view(target.model_view);
            for _ in 0..4 {
                let (position, normal) = random::sample(&mut rng);
                let sample = Sample { position, normal };
                for face in [Face::Front, Face::Back] {
                    let got = compiled.eval_with(&sample, face, Precision::F64, &uniforms);
                    let want = lightc::reference::shade(&target, position, normal, face);
                    assert!(
                        close(got, want),
                        "scene {i} round {round}: shader {got:?}, reference {want:?}\n\
                         dynamic {:?}\nsample {sample:?} {face:?}\ntarget {target:#?}",
                        scene.dynamic
                    );
                    checked += 1;
                }
            }
        }
    }
    eprintln!("runtime parameters: {checked} colours checked against the reference");
}

/// The nodes of a program that compute something from constants alone.
fn foldable(program: &Program) -> Vec<String> {
    program
        .nodes
        .iter()
        .enumerate()
        .filter(|(_, node)| {
            let operands = node.expr.operands();
            !operands.is_empty()
                && !matches!(node.expr, Expr::Varying(_))
                && operands
                    .iter()
                    .all(|h| matches!(program.node(*h).expr, Expr::Const(_)))
        })
        .map(|(i, node)| format!("%{i} = {:?}", node.expr))
        .collect()
}

#[test]
fn specialised_programs_fold_every_constant() {
    for (name, scene) in scenes() {
        let compiled = compile(&scene, Specialize::Full);
        let left = foldable(compiled.program());
        // A fold is refused only where its value would not be a finite f32;
        // the GPU then computes it (see ir::builder).
        assert!(
            left.is_empty(),
            "{name}: constant expressions left unfolded: {left:?}"
        );
    }
}

fn count(program: &Program, f: impl Fn(&Expr) -> bool) -> usize {
    program.nodes.iter().filter(|n| f(&n.expr)).count()
}

fn pows(p: &Program) -> usize {
    count(p, |e| matches!(e, Expr::Binary(Binary::Pow, ..)))
}

fn base() -> Scene {
    Scene {
        front: Material {
            specular: [0.5, 0.5, 0.5, 1.0],
            shininess: 20.0,
            ..Material::default()
        },
        lights: vec![Light {
            position: [1.0, 2.0, 3.0, 1.0],
            ..Light::gl_default(0)
        }],
        ..Scene::default()
    }
}

fn program(scene: &Scene) -> Program {
    compile(scene, Specialize::Full).program().clone()
}

#[test]
fn black_specular_has_no_half_vector_pow_or_f_i() {
    let mut scene = base();
    let lit = program(&scene);
    assert_eq!(pows(&lit), 1);
    scene.front.specular = [0.0, 0.0, 0.0, 1.0];
    let p = program(&scene);
    assert_eq!(pows(&p), 0);
    // f_i is the only `n ⊙ VP > 0` test, and ĥ = (VP + E) · inverseSqrt(…)
    // the only normalisation of VP + E; neither is left.
    let greater = |p: &Program| count(p, |e| matches!(e, Expr::Binary(Binary::Greater, ..)));
    assert_eq!(greater(&p) + 1, greater(&lit), "{p}");
    let inverse_sqrt = |p: &Program| count(p, |e| matches!(e, Expr::Unary(Unary::InverseSqrt, _)));
    assert_eq!(inverse_sqrt(&p) + 1, inverse_sqrt(&lit), "{p}");
    // Black *light* specular does the same.
    let mut scene = base();
    scene.lights[0].specular = [0.0, 0.0, 0.0, 1.0];
    assert_eq!(pows(&program(&scene)), 0);
}

#[test]
fn black_light_ambient_drops_its_term() {
    let mut lit = base();
    lit.lights[0].ambient = [0.3, 0.3, 0.3, 1.0];
    let dark = program(&base());
    let lit = program(&lit);
    // The term is one constant colour added under the attenuation.
    assert!(dark.nodes.len() < lit.nodes.len(), "{dark}\n{lit}");
}

#[test]
fn cutoff_180_has_no_spot() {
    let is_spot_test = |e: &Expr| matches!(e, Expr::Binary(Binary::GreaterEqual, ..));
    assert_eq!(count(&program(&base()), is_spot_test), 0);
    let mut spot = base();
    spot.lights[0].spot_cutoff = 30.0;
    assert_eq!(count(&program(&spot), is_spot_test), 1);
}

#[test]
fn constant_attenuation_and_directional_lights_need_no_distance() {
    // A positional light's VP is scaled by the power of two of its largest
    // component (`guarded::scaled`), which divides nothing; an attenuation
    // that reads the distance divides once, and a directional light does
    // neither.
    let divisions = |p: &Program| count(p, |e| matches!(e, Expr::Binary(Binary::Div, ..)));
    let scalings = |p: &Program| count(p, |e| matches!(e, Expr::Unary(Unary::BinadeScale, _)));
    let mut scene = base();
    let constant = program(&scene);
    assert_eq!(divisions(&constant), 0, "attenuation 1/0/0: {constant}");
    assert_eq!(scalings(&constant), 1, "attenuation 1/0/0: {constant}");
    scene.lights[0].quadratic_attenuation = 0.1;
    let attenuated = program(&scene);
    assert_eq!(divisions(&attenuated), 1, "{attenuated}");
    assert_eq!(scalings(&attenuated), 1, "{attenuated}");
    scene.lights[0].position = [1.0, 2.0, 3.0, 0.0];
    let directional = program(&scene);
    assert_eq!(divisions(&directional), 0, "directional: {directional}");
    assert_eq!(scalings(&directional), 0, "directional: {directional}");
}

#[test]
fn directional_light_with_infinite_viewer_has_a_constant_half_vector() {
    let mut scene = base();
    scene.lights[0].position = [1.0, 2.0, 3.0, 0.0];
    let p = program(&scene);
    // VP and E are constants, so ĥ is folded: nothing is normalised at all.
    let normalisations = |p: &Program| {
        count(p, |e| {
            matches!(e, Expr::Unary(Unary::Normalize | Unary::InverseSqrt, _))
        })
    };
    assert_eq!(normalisations(&p), 0, "{p}");
    scene.local_viewer = true;
    assert!(normalisations(&program(&scene)) > 0);
}

#[test]
fn shininess_zero_has_no_pow() {
    let mut scene = base();
    scene.front.shininess = 0.0;
    assert_eq!(pows(&program(&scene)), 0);
}

#[test]
fn emission_and_scene_ambient_fold_into_one_constant() {
    let mut scene = base();
    scene.front.emission = [0.1, 0.2, 0.3, 1.0];
    scene.lights.clear();
    let p = program(&scene);
    // No lights: the whole colour is e_cm + a_cm * a_cs, one constant.
    assert!(matches!(p.node(p.color).expr, Expr::Const(_)), "{p}");
}

#[test]
fn one_sided_scenes_have_no_back_colour() {
    let facing = |p: &Program| count(p, |e| matches!(e, Expr::Builtin(Builtin::FrontFacing)));
    let varyings = |p: &Program| p.varyings().len();
    let scene = base();
    let p = program(&scene);
    assert_eq!((facing(&p), varyings(&p)), (0, 1));
    let two = Scene {
        two_side: true,
        ..base()
    };
    let p = program(&two);
    assert_eq!((facing(&p), varyings(&p)), (1, 2));
}

#[test]
fn specialisation_never_costs_instructions() {
    for path in lightc_tests::spec_paths() {
        let scene = lightc::spec::load(&path).unwrap();
        let count = |s| lightc::emit::spirv_counts(&compile(&scene, s).spirv().unwrap());
        let (ours, all) = (count(Specialize::Full), count(Specialize::None));
        assert!(
            ours.code <= all.code && ours.total <= all.total,
            "{}: {ours:?} vs {all:?}",
            path.display()
        );
    }
    // The yardstick: diffuse only, one directional light, at most
    // 0.3 of the everything-on code.
    let scene =
        lightc::spec::load(&lightc_tests::workspace_root().join("specs/diffuse_directional.ron"))
            .unwrap();
    let ours = lightc::emit::spirv_counts(&compile(&scene, Specialize::Full).spirv().unwrap());
    let all = lightc::emit::spirv_counts(&compile(&scene, Specialize::None).spirv().unwrap());
    let ratio = ours.code as f64 / all.code as f64;
    assert!(
        ratio <= 0.3,
        "diffuse_directional: {} / {} = {ratio:.2}",
        ours.code,
        all.code
    );
}
