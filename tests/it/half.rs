//! The `Half` tier: f16 in the IR, the interpreter and the bounds, its
//! error against GL's equation, and the GLSL refusal.
//!
//! The GPU side (every spec as `Half` on WGSL and SPIR-V, held to the
//! f16-rounding interpreter) is `gpu.rs`, `half_tier_shaders_pass_too`.

use lightc::interp::bounds::{self, F16, Interval};
use lightc::ir::{Expr, Scalar};
use lightc::{Accuracy, EmitError, Face, GlslVersion, Options, Precision, Sample, Scene, Stage};
use lightc_tests::random::{self, Rng};

fn half(scene: &Scene) -> Scene {
    Scene {
        accuracy: Accuracy::Half,
        ..scene.clone()
    }
}

fn specs() -> Vec<Scene> {
    lightc_tests::spec_paths()
        .iter()
        .map(|p| lightc::spec::load(p).unwrap())
        .collect()
}

#[test]
fn f16_rounding_is_round_to_nearest_even() {
    // lightc's f64 → f16 rounding (f16 constants, in the interpreter and
    // the emitted literals) at every midpoint of consecutive finite f16
    // values, just either side of it, and at the values themselves.
    let step = |v: f64, up: bool| {
        let bits = v.to_bits();
        f64::from_bits(if (v > 0.0) == up { bits + 1 } else { bits - 1 })
    };
    let finite: Vec<f64> = (0u16..=0x7bff)
        .map(|b| f64::from(half::f16::from_bits(b).to_f32()))
        .collect();
    for pair in finite.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        for (lo, hi) in [(a, b), (-b, -a)] {
            let mid = (lo + hi) / 2.0;
            let even = |v: f64| half::f16::from_f64(v).to_bits() & 1 == 0;
            assert_eq!(bounds::nearest16(lo), lo);
            assert_eq!(
                bounds::nearest16(mid),
                if even(lo) { lo } else { hi },
                "{mid}"
            );
            assert_eq!(bounds::nearest16(step(mid, true)), hi, "{mid}");
            assert_eq!(bounds::nearest16(step(mid, false)), lo, "{mid}");
            assert!(
                bounds::down16(mid) == lo && bounds::up16(mid) == hi,
                "{mid}"
            );
        }
    }
    assert_eq!(bounds::nearest16(65519.999), 65504.0);
    assert_eq!(bounds::nearest16(65520.0), f64::INFINITY);
    assert_eq!(bounds::nearest16(-65520.0), f64::NEG_INFINITY);
    assert_eq!(bounds::nearest16(2f64.powi(-25)), 0.0); // a tie with 0: even
    // Just above a subnormal tie, where an f32 in between would round to
    // the tie itself: 818.50003 steps of 2⁻²⁴ rounds to 819. (The `half`
    // crate's `f16::from_f64` gives 818 here: it rounds through f32.)
    let x = 4.878_640_341_354_309_4e-5;
    assert_eq!(bounds::nearest16(x), 819.0 * 2f64.powi(-24));
    // The interpreter's f16 operations round f32 results with
    // `f16::from_f32`: the same rounding, for every f32 input.
    let mut rng = Rng::new(0x0f16);
    for _ in 0..100_000 {
        let e = rng.range(-27.0, 16.5);
        let sign = if rng.chance(0.5) { -1.0 } else { 1.0 };
        let x = (sign * 2f64.powf(e)) as f32;
        let want = bounds::nearest16(f64::from(x));
        let got = f64::from(half::f16::from_f32(x).to_f32());
        assert_eq!(got.to_bits(), want.to_bits(), "{x}");
    }
}

#[test]
fn every_f16_node_holds_an_f16_value_in_the_f32_run() {
    // The f32 interpreter rounds each f16 result to f16; the f64 one does
    // not round, and so is the exact model of the same IR.
    let mut rng = Rng::new(0x4a1f);
    let mut checked = 0;
    for scene in specs() {
        let compiled = lightc_tests::compile(&half(&scene), &Options::default()).unwrap();
        let program = compiled.program();
        let halves: Vec<usize> = (0..program.nodes.len())
            .filter(|&i| program.nodes[i].ty.is_half())
            .collect();
        assert!(!halves.is_empty(), "{scene:?}: no f16 node");
        assert!(
            program
                .nodes
                .iter()
                .any(|n| matches!(n.expr, Expr::Convert(_, Scalar::F16))),
            "{scene:?}: nothing converted to f16"
        );
        for _ in 0..16 {
            let (position, normal) = random::sample(&mut rng);
            let env = lightc::interp::Env {
                position: position.map(|x| x as f32),
                normal: normal.map(|x| x as f32),
                texcoord: [0.0; 2],
                tangent: [0.0; 4],
                front_facing: true,
                uniforms: compiled.default_uniforms().to::<f32>(),
                textures: compiled.textures().clone(),
            };
            let values = lightc::interp::eval_all(program, &env, &[]);
            for &i in &halves {
                if let lightc::interp::Value::Float(v, n) = values[i] {
                    for &x in &v[..n as usize] {
                        assert_eq!(half::f16::from_f32(x).to_f32(), x, "node %{i}");
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 1000, "{checked}");
}

#[test]
fn f16_bounds_follow_the_half_precision_column() {
    let p = Interval::point;
    // Correctly rounded: 1/3 as an f16 sum is the two f16 neighbours.
    let third = F16.add(p(0.25), p(1.0 / 12.0));
    assert_eq!(
        (third.lo, third.hi),
        (bounds::down16(1.0 / 3.0), bounds::up16(1.0 / 3.0))
    );
    // inverseSqrt: 1 ULP of f16 (2⁻¹⁰ relative at most), not f32's 2.
    let r = F16.inverse_sqrt(p(2.0));
    let exact = 0.5f64.sqrt();
    assert!(r.contains(exact) && r.radius_about(exact) <= 2.0 * exact / 1024.0);
    assert!(r.radius_about(exact) > exact / 4096.0, "{r:?}");
    // log2 inside [0.5, 2]: 2⁻⁷ absolute.
    let l = F16.log2(p(1.0));
    assert!(l.contains(1.0 / 128.0) && l.contains(-1.0 / 128.0) && !l.contains(0.01));
    // exp2: 1 + 2|x| ULP; at x = 3, 7 ULP of f16 around 8.
    let e = F16.exp2(p(3.0));
    assert!(
        e.contains(8.0 + 7.0 * 8.0 / 1024.0 * 0.99) && !e.contains(8.0 + 8.0 * 8.0 / 1024.0 * 1.01)
    );
    // An f16 subnormal result may be flushed: below 2⁻¹⁴ the bound holds 0.
    assert!(F16.mul(p(1.0 / 128.0), p(1.0 / 1024.0)).contains(0.0));
    assert!(!F16.mul(p(1.0 / 128.0), p(1.0 / 64.0)).contains(0.0));
    // Overflow past 65504 is infinite, never a finite f16.
    assert_eq!(F16.mul(p(256.0), p(256.0)).hi, f64::INFINITY);
}

#[test]
fn the_interpreter_lies_in_its_own_f16_bound() {
    // The f32 run is one conforming evaluation, f16 rounding included, so
    // it must lie inside the interval model of every colour.
    let mut rng = Rng::new(0xb0_0f16);
    let mut scenes = specs();
    scenes.extend((0..100).map(|_| random::scene(&mut rng)));
    for scene in scenes {
        let compiled = lightc_tests::compile(&half(&scene), &Options::default()).unwrap();
        for _ in 0..8 {
            let (position, normal) = random::sample(&mut rng);
            for front_facing in [true, false] {
                let env = lightc::interp::Env {
                    position: position.map(|x| x as f32),
                    normal: normal.map(|x| x as f32),
                    texcoord: [0.0; 2],
                    tangent: [0.0; 4],
                    front_facing,
                    uniforms: compiled.default_uniforms().to::<f32>(),
                    textures: compiled.textures().clone(),
                };
                let value = lightc::interp::eval(compiled.program(), &env);
                let bound = bounds::color(compiled.program(), &env, &[], &bounds::Limits::LAVAPIPE);
                assert!(
                    bound.matching(value).is_some(),
                    "{value:?} outside {:?}\n{scene:?}",
                    bound.alternatives
                );
            }
        }
    }
}

/// Half's f32-run colour (f16 rounding included) against GL's equation in
/// f64, with unit normals (for which `Half` computes GL's equation; it
/// always normalises, `docs/accuracy.md`): `(max, mean, count)` of the
/// absolute error over every RGB component.
fn measure(scenes: &[Scene], rng: &mut Rng, samples: usize) -> (f64, f64, usize) {
    let (mut max, mut sum, mut count) = (0.0f64, 0.0, 0);
    for scene in scenes {
        let compiled = lightc_tests::compile(&half(scene), &Options::default()).unwrap();
        for _ in 0..samples {
            let (position, normal) = random::sample(rng);
            let len = normal.iter().map(|c| c * c).sum::<f64>().sqrt();
            let normal = normal.map(|c| c / len);
            let sample = Sample { position, normal };
            for face in [Face::Front, Face::Back] {
                let got = compiled.eval(&sample, face, Precision::F32);
                let want = lightc::reference::shade(scene, position, normal, face);
                assert!(got.iter().all(|c| c.is_finite()), "{got:?} {scene:?}");
                for c in 0..3 {
                    let e = (got[c] - want[c]).abs();
                    max = max.max(e);
                    sum += e;
                    count += 1;
                }
            }
        }
    }
    (max, sum / count as f64, count)
}

#[test]
fn half_error_against_the_reference_is_measured() {
    // The figures docs/accuracy.md quotes, printed with `--nocapture`.
    // The limits are the measured maxima rounded up to the next
    // power of two: they fail if the f16 arithmetic gets worse, and they
    // are not what the GPU check uses (that is the bound model).
    let mut rng = Rng::new(0x04a1_fe77);
    let spec_scenes = specs();
    let (max, mean, n) = measure(&spec_scenes, &mut rng, 256);
    eprintln!("Half vs reference, specs: max {max:.3e}, mean {mean:.3e} over {n} components");
    // Random scenes where Half computes GL's equation at f16 precision:
    // unit normals (`normalize: true`, since Half always normalises), and
    // attenuation at most 1 (k0 ≥ 1), since a larger one (up to 2¹²⁶ for
    // all-zero coefficients) multiplies an f16 spot or specular factor
    // that has underflowed to 0 (`docs/accuracy.md`, range).
    let mut scenes_rng = Rng::new(random::COVERAGE_SEED);
    let mut random_scenes: Vec<Scene> = (0..300).map(|_| random::scene(&mut scenes_rng)).collect();
    let unrestricted = measure(&random_scenes, &mut Rng::new(0x04a1_fe78), 16);
    for scene in &mut random_scenes {
        scene.normalize = true;
        for light in &mut scene.lights {
            light.constant_attenuation = light.constant_attenuation.max(1.0);
        }
    }
    let (rmax, rmean, rn) = measure(&random_scenes, &mut rng, 16);
    eprintln!(
        "Half vs reference, random scenes (unit normals, attenuation ≤ 1): \
         max {rmax:.3e}, mean {rmean:.3e} over {rn} components"
    );
    eprintln!(
        "Half vs reference, random scenes unrestricted: max {:.3e}, mean {:.3e}",
        unrestricted.0, unrestricted.1
    );
    // Without spotlights: the cone's edge, cos(cutoff) and the cosine both
    // rounded to f16, moves by up to an f16 ULP, and a sample that crosses
    // it gains or loses the light's whole spot term.
    for scene in &mut random_scenes {
        for light in &mut scene.lights {
            light.spot_cutoff = 180.0;
        }
    }
    let (smax, smean, _) = measure(&random_scenes, &mut rng, 16);
    eprintln!("Half vs reference, same scenes without spots: max {smax:.3e}, mean {smean:.3e}");
    assert!(max < 1.0 / 32.0 && mean < 1.0 / 4096.0, "{max} {mean}");
    assert!(rmax < 1.0 / 4.0 && rmean < 1.0 / 4096.0, "{rmax} {rmean}");
    assert!(smax < 1.0 / 16.0 && smean < 1.0 / 4096.0, "{smax} {smean}");
    // The tier does compute in f16: it is measurably coarser than Exact.
    assert!(max > 1e-4, "{max}: no f16 rounding visible");
}

#[test]
fn half_is_finite_on_every_spec_and_random_scene() {
    let mut rng = Rng::new(0xf1_f16);
    let mut scenes = specs();
    scenes.extend((0..300).map(|_| random::scene(&mut rng)));
    for scene in scenes {
        let compiled = lightc_tests::compile(&half(&scene), &Options::default()).unwrap();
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
fn exact_and_fast_programs_have_no_f16() {
    for scene in specs() {
        for accuracy in [Accuracy::Exact, Accuracy::Fast] {
            let scene = Scene {
                accuracy,
                ..scene.clone()
            };
            let compiled = lightc_tests::compile(&scene, &Options::default()).unwrap();
            assert!(!compiled.lowered().half);
            assert!(compiled.program().nodes.iter().all(|n| !n.ty.is_half()));
            assert!(!compiled.wgsl().unwrap().contains("f16"));
        }
    }
}

#[test]
fn half_compiles_to_wgsl_and_spirv_and_refuses_glsl() {
    let scene = lightc::spec::load(&lightc_tests::workspace_root().join("specs/half.ron")).unwrap();
    assert_eq!(scene.accuracy, Accuracy::Half);
    let compiled = lightc_tests::compile(&scene, &Options::default()).unwrap();
    let wgsl = compiled.wgsl().unwrap();
    assert!(wgsl.starts_with("enable f16;"), "{wgsl}");
    let asm = compiled.spirv_asm().unwrap();
    assert!(asm.contains("OpCapability Float16") && asm.contains("OpTypeFloat 16"));
    // The ABI stays f32: the shader I/O needs no 16-bit capability.
    assert!(!asm.contains("StorageInputOutput16"), "{asm}");
    for stage in Stage::ALL {
        let error = compiled.glsl(GlslVersion::Desktop(450), stage).unwrap_err();
        assert!(
            matches!(error, EmitError::Unsupported { tier: "Half", .. }),
            "{error:?}"
        );
        let text = error.to_string();
        assert!(text.contains("`Half`") && text.contains("GLSL") && text.contains("allowed:"));
    }
}

#[test]
fn half_is_an_ordinary_tier() {
    // The trade table iterates over the tiers.
    assert_eq!(Accuracy::ALL.len(), 4);
    assert_eq!(Accuracy::ALL[3], Accuracy::Half);
    assert_eq!(Accuracy::Half.name(), "Half");
    let scene = lightc::spec::parse(b"Scene(accuracy: Half)", "inline.ron").unwrap();
    assert_eq!(scene.accuracy, Accuracy::Half);
    let error = lightc::spec::parse(b"Scene(accuracy: Quarter)", "inline.ron").unwrap_err();
    assert!(
        error
            .to_string()
            .contains("`Exact`, `Fast`, `Approximate` or `Half`"),
        "{error}"
    );
}

/// Issue 10, case 4: `Scene(accuracy: Half, lights: [])` folds to a
/// program with no f16 node, and still refuses GLSL: the refusal follows
/// the tier the spec asks for, not what the scene happens to fold to.
#[test]
fn issue_10_case_4_half_refuses_glsl_even_when_nothing_is_f16() {
    for text in [
        "Scene(accuracy: Half, lights: [])",
        "Scene(accuracy: Half, lights: [], shading: PerFragment)",
        "Scene(accuracy: Half, front: (diffuse: (0, 0, 0, 1)), lights: [(specular: (0, 0, 0, 1))])",
    ] {
        let scene = lightc::spec::parse(text.as_bytes(), "inline.ron").unwrap();
        let compiled = lightc_tests::compile(&scene, &Options::default()).unwrap();
        assert!(!compiled.lowered().half, "{text}: folds to no f16");
        for version in [
            GlslVersion::Desktop(330),
            GlslVersion::Es(300),
            GlslVersion::Desktop(450),
        ] {
            for stage in Stage::ALL {
                let error = compiled.glsl(version, stage).unwrap_err();
                assert!(
                    matches!(error, EmitError::Unsupported { tier: "Half", .. }),
                    "{text}: {error:?}"
                );
            }
        }
        // WGSL and SPIR-V still compile, as for every `Half` scene.
        compiled.wgsl().unwrap();
        compiled.spirv().unwrap();
        // The bindings' defaults and the runtime's targets agree.
        assert!(
            !lightc::build::Target::defaults_for(scene.accuracy)
                .iter()
                .any(|t| matches!(t, lightc::build::Target::Glsl(_)))
        );
        assert!(!lightc_runtime::Target::Glsl.accepts(scene.accuracy));
    }
}
