//! The variant key (`lightc::key`, `docs/variants.md`): on random pairs of
//! scenes, equal shader code ⇔ equal key, per target; and the variant
//! cache's contract.

use lightc::key::Target;
use lightc::spec::{LightField, MaterialField, Param, Side};
use lightc::{GlslVersion, Options, Scene, SpirvOptions, Stage, VariantKey};
use lightc_tests::random::{self, Rng};

/// Every output of one target, as bytes.
fn code(compiled: &lightc::Compiled, target: Target) -> Vec<u8> {
    match target {
        Target::Wgsl => compiled.wgsl().unwrap().into_bytes(),
        Target::Spirv => compiled
            .spirv()
            .unwrap()
            .iter()
            .flat_map(|w| w.to_le_bytes())
            .collect(),
        Target::Glsl(version) => {
            let mut out = compiled.glsl(version, Stage::Vertex).unwrap().into_bytes();
            out.push(0);
            out.extend(
                compiled
                    .glsl(version, Stage::Fragment)
                    .unwrap()
                    .into_bytes(),
            );
            out
        }
    }
}

/// A parameter of the scene, picked at random.
fn some_param(rng: &mut Rng, scene: &Scene) -> Param {
    rng.pick(&random::all_params(scene))
}

/// The next f64 above `x`: the same f32 for every value the scenes hold.
fn nudge(x: f64) -> f64 {
    f64::from_bits(x.to_bits() + 1)
}

/// A second scene for `a`: either a change the shader should not see (a
/// dynamic value, a uniform, a field the scene's structure ignores, a
/// value below f32's resolution) or one it should (a constant, a switch,
/// a light more, another ABI). Which it is does not matter to the check, which compares
/// the code itself; the mix keeps both outcomes common.
fn partner(rng: &mut Rng, a: &mut Scene) -> Scene {
    let mut b = a.clone();
    match rng.below(11) {
        0 => {
            // The same parameter dynamic in both, with another value in b.
            let p = some_param(rng, a);
            a.dynamic = vec![p];
            b.dynamic = vec![p];
            set_param(&mut b, p, rng);
        }
        1 => b.model_view = random::model_view(rng),
        2 => {
            // Spot fields of a light that is no spot.
            for l in b.lights.iter_mut().filter(|l| !l.is_spot()) {
                l.spot_exponent = rng.range(0.0, 128.0);
                l.spot_direction = rng.unit_vec3();
            }
        }
        3 => {
            // Attenuation of directional lights.
            for l in b.lights.iter_mut().filter(|l| l.is_directional()) {
                l.linear_attenuation = rng.range(0.0, 2.0);
            }
        }
        4 => {
            // The back material of a one-sided scene.
            b.back = Some(random::material(rng));
            a.back = None;
        }
        5 => b.front.diffuse[0] = nudge(b.front.diffuse[0]),
        6 => {
            // A constant the shader holds, unless folded away.
            let i = rng.below(b.lights.len());
            b.lights[i].diffuse = random::colour(rng);
        }
        7 => b.local_viewer = !b.local_viewer,
        9 => {
            // Another ABI (names, locations, slots): other code, another key.
            let dense = rng.chance(0.5);
            b.abi = random::abi(rng, &b, dense);
        }
        8 => {
            if b.lights.len() < 8 {
                b.lights.push(random::light(rng));
            } else {
                b.lights.pop();
            }
        }
        _ => b.front.shininess = rng.range(0.0, 128.0),
    }
    b
}

/// Gives parameter `p` of `scene` a new random (valid) value.
fn set_param(scene: &mut Scene, p: Param, rng: &mut Rng) {
    let colour = random::colour(rng);
    match p {
        Param::SceneAmbient => scene.scene_ambient = colour,
        Param::Material(side, field) => {
            let m = match side {
                Side::Front => &mut scene.front,
                Side::Back => scene.back.as_mut().expect("a back parameter has a back"),
            };
            match field {
                MaterialField::Ambient => m.ambient = colour,
                MaterialField::Diffuse => m.diffuse = colour,
                MaterialField::Specular => m.specular = colour,
                MaterialField::Emission => m.emission = colour,
                MaterialField::Shininess => m.shininess = rng.range(0.0, 128.0),
            }
        }
        Param::Light(i, field) => {
            let l = &mut scene.lights[i];
            match field {
                LightField::Position => {
                    let p = rng.vec3(-8.0, 8.0);
                    l.position = [p[0], p[1], p[2], 1.0];
                }
                LightField::Ambient => l.ambient = colour,
                LightField::Diffuse => l.diffuse = colour,
                LightField::Specular => l.specular = colour,
                LightField::SpotDirection => l.spot_direction = rng.unit_vec3(),
                LightField::SpotExponent => l.spot_exponent = rng.range(0.0, 128.0),
                LightField::SpotCutoff => l.spot_cutoff = rng.range(0.0, 90.0),
                LightField::ConstantAttenuation => l.constant_attenuation = rng.range(0.1, 2.0),
                LightField::LinearAttenuation => l.linear_attenuation = rng.range(0.0, 1.0),
                LightField::QuadraticAttenuation => l.quadratic_attenuation = rng.range(0.0, 1.0),
            }
        }
    }
}

/// How many random pairs the suite checks; `LIGHTC_KEY_PAIRS` overrides it.
fn pairs() -> usize {
    std::env::var("LIGHTC_KEY_PAIRS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000)
}

#[test]
fn equal_code_iff_equal_key_on_random_pairs() {
    let mut rng = Rng::new(0x6b65_7973);
    let targets = [
        Target::Wgsl,
        Target::Spirv,
        Target::Glsl(GlslVersion::Desktop(450)),
    ];
    let options = Options::default();
    let (mut same, mut different) = (0, 0);
    for pair in 0..pairs() {
        let mut a = random::scene(&mut rng);
        let b = partner(&mut rng, &mut a);
        lightc::spec::check(&a).unwrap();
        lightc::spec::check(&b).unwrap();
        let (ca, cb) = (
            lightc::compile(&a, &options).unwrap(),
            lightc::compile(&b, &options).unwrap(),
        );
        for target in targets {
            let equal_code = code(&ca, target) == code(&cb, target);
            let (ka, kb) = (
                VariantKey::new(&a, &options, target),
                VariantKey::new(&b, &options, target),
            );
            assert_eq!(ka, ca.key(target), "pair {pair}: key of the compiled scene");
            assert_eq!(
                equal_code,
                ka == kb,
                "pair {pair}, {target:?}: equal code {equal_code}, keys {ka} and {kb}\n\
                 {a:#?}\n{b:#?}"
            );
            if equal_code {
                same += 1;
            } else {
                different += 1;
            }
        }
    }
    // Both directions were exercised, not one.
    let n = 3 * pairs();
    eprintln!(
        "{} pairs × 3 targets: {same} with equal code, {different} with different code",
        pairs()
    );
    assert!(
        same >= n / 5 && different >= n / 5,
        "{same} same, {different} different"
    );
}

#[test]
fn the_flip_is_in_the_spirv_key_and_code_only() {
    let scene = lightc_tests::spec("brass.ron");
    let plain = lightc::compile(&scene, &Options::default()).unwrap();
    let flipped = lightc::compile(
        &scene,
        &Options {
            spirv: SpirvOptions {
                flip_y: true,
                ..SpirvOptions::default()
            },
            ..Options::default()
        },
    )
    .unwrap();
    for target in Target::MAIN {
        let equal_code = code(&plain, target) == code(&flipped, target);
        assert_eq!(equal_code, plain.key(target) == flipped.key(target));
        assert_eq!(equal_code, target != Target::Spirv, "{target:?}");
    }
}
