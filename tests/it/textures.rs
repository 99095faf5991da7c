//! Texture maps: the interpreter against the reference (at points, and on
//! quads of fragments whose derivatives choose the level of detail), the
//! texel lookup and filters against their definitions, the old form's
//! meaning, the zero cost of declaring none, the texture-size-free
//! shaders, and the GPU check on every target: every filter and colour
//! space, a texture of another size and contents bound at run time, and
//! one texel changed in one mip level failing it.

use lightc::interp::Uniforms;
use lightc::spec::{ColorSpace, Filter, Map, Mipmaps, Sampling, Source, Texture, Textures};
use lightc::texture::{Format, Image};
use lightc::{Face, Options, Precision, Sample, Scene, Shading, Surface, reference};
use lightc_runtime::{self as gpu, Plan, PlanOptions, Target};
use lightc_tests::maps;
use lightc_tests::random::{self, Rng};
use lightc_tests::{relative_error, spec};

use crate::gpu::devices;

/// The interpreter and the reference compute in f64 and differ only by the
/// order of roundings: the texels are the same, and so are the filter's
/// weights and level of detail to a few ulps (`docs/tolerances.md`).
const TOLERANCE: f64 = 1e-12;

/// A random scene made per-fragment, with one or both colour maps and at
/// most one of a normal map and a bump map, each of any form.
fn textured_scene(rng: &mut Rng) -> Scene {
    let scene = random::scene(rng);
    let map = |rng: &mut Rng| rng.chance(0.6).then(|| maps::map(rng));
    let (diffuse, specular) = (map(rng), map(rng));
    let (normal, bump) = match rng.below(3) {
        0 => (Some(maps::map(rng)), None),
        1 => (None, Some(maps::map(rng))),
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

/// A random surface: coordinates well outside [0, 1] (the address modes),
/// any tangent, either sign.
fn surface(rng: &mut Rng) -> Surface {
    let [tx, ty, tz] = rng.unit_vec3();
    let length = rng.range(0.25, 4.0);
    let sign = if rng.chance(0.5) { 1.0 } else { -1.0 };
    Surface {
        texcoord: [rng.range(-3.0, 4.0), rng.range(-3.0, 4.0)],
        tangent: [tx * length, ty * length, tz * length, sign],
    }
}

/// A random quad around a random sample: a pixel steps the texture
/// coordinate by up to 2^±4 texels of a 16-texel map along a random
/// direction, so the quads span magnified to minified past the last level.
pub(crate) fn random_quad(rng: &mut Rng) -> [(Sample, Surface); 4] {
    let (position, normal) = random::sample(rng);
    let base = (Sample { position, normal }, surface(rng));
    let scale = rng.range(-4.0, 4.0).exp2() / 16.0;
    let angle = rng.range(0.0, 6.3);
    let stretch = rng.range(0.2, 1.0);
    let (s, c) = f64::sin_cos(angle);
    let duv = [
        [scale * c, scale * s],
        [-scale * s * stretch, scale * c * stretch],
    ];
    let dp = [rng.vec3(-0.05, 0.05), rng.vec3(-0.05, 0.05)];
    maps::quad(base, dp, duv, rng.range(-0.5, 0.5))
}

fn check_against_reference(scene: &Scene, rng: &mut Rng, samples: usize) -> f64 {
    lightc::spec::check(scene).unwrap_or_else(|e| panic!("{e}\n{scene:#?}"));
    let compiled = lightc_tests::compile(scene, &Options::default()).expect("compiles");
    let uniforms = compiled.default_uniforms();
    let textures = compiled.textures();
    let mut worst: f64 = 0.0;
    for _ in 0..samples {
        let quad = random_quad(rng);
        let fragments = quad.map(|(sample, surface)| reference::Fragment {
            position: sample.position,
            normal: sample.normal,
            surface,
        });
        for face in [Face::Front, Face::Back] {
            // One fragment on its own (level 0, magnified) and the quad.
            let (sample, surface) = quad[0];
            let got = compiled.eval_at(&sample, &surface, face, Precision::F64, &uniforms);
            let want = reference::shade_fragment(scene, textures, &fragments[0], face);
            let e = relative_error(got, want);
            assert!(
                e <= TOLERANCE,
                "point: interpreter {got:?}, reference {want:?} (error {e:e}) at {quad:?} {face:?}\n{scene:#?}"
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
fn interpreter_matches_reference_on_textured_scenes() {
    let mut rng = Rng::new(0x7e47_0001);
    let mut worst = check_against_reference(&spec("textured.ron"), &mut rng, 200);
    for _ in 0..200 {
        let scene = textured_scene(&mut rng);
        worst = worst.max(check_against_reference(&scene, &mut rng, 10));
    }
    let mut rng = Rng::new(0x7e47_0002);
    for name in ["normal_mapped.ron", "bumped.ron", "tiles.ron"] {
        worst = worst.max(check_against_reference(&spec(name), &mut rng, 200));
    }
    eprintln!("textured scenes (points and quads): worst relative error {worst:e}");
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
            bump: Some(Map::pattern(Texture::Texels { size, texels })),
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
            normal: Some(Map::pattern(Texture::Checker {
                size: [1, 1],
                a: [0.5, 0.5, 1.0, 1.0],
                b: [0.5, 0.5, 1.0, 1.0],
            })),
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
                normal: Some(Map::pattern(Texture::Texels {
                    size: [1, 1],
                    texels: vec![texel],
                })),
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
fn texel_probe(texture: Map) -> lightc::Compiled {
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
    let compiled = texel_probe(Map::pattern(Texture::Texels {
        size: [4, 2],
        texels: texels.clone(),
    }));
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
        compiled.wgsl().unwrap().matches("textureSample(").count(),
        1
    );
}

/// A scene whose colour is the diffuse map's sample: no lights, ambient 1.
fn probe_scene(diffuse: Map) -> Scene {
    let mut scene = Scene {
        shading: Shading::PerFragment,
        scene_ambient: [1.0; 4],
        lights: vec![],
        textures: Textures {
            diffuse: Some(diffuse),
            ..Textures::default()
        },
        ..Scene::default()
    };
    scene.front.ambient = [1.0; 4];
    scene.front.diffuse = [1.0; 4];
    scene
}

/// A spec written in the test, as if it were a file in `specs/` (image
/// paths are relative to it).
fn parse(text: &str) -> Scene {
    let name = lightc_tests::workspace_root().join("specs/inline.ron");
    lightc::spec::parse(text.as_bytes(), &name.display().to_string())
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_old_form_is_a_nearest_declaration_without_mipmaps() {
    // A bare pattern means exactly Map(filter: Nearest, mipmaps: None,
    // address: Repeat, color_space: Linear): the same shaders, the same
    // texels, stored exactly (`Rgba32Float`, one level).
    let checker = "Checker(size: (8, 4), a: (0.9, 0.75, 0.2, 1.0), b: (0.15, 0.3, 0.8, 0.5))";
    let bare = parse(&format!(
        "Scene(shading: PerFragment, textures: (diffuse: {checker}))"
    ));
    let declared = parse(&format!(
        "Scene(shading: PerFragment, textures: (diffuse: Map(source: {checker}, filter: Nearest, \
         mipmaps: None, address: Repeat, color_space: Linear)))"
    ));
    let (a, b) = (
        bare.textures.diffuse.as_ref().unwrap(),
        declared.textures.diffuse.as_ref().unwrap(),
    );
    assert_eq!(a.sampling, Sampling::PATTERN);
    assert_eq!(a.sampling, b.sampling);
    let a = lightc::compile(&bare, &Options::default()).unwrap();
    let b = lightc::compile(&declared, &Options::default()).unwrap();
    assert_eq!(a.wgsl().unwrap(), b.wgsl().unwrap());
    assert_eq!(a.spirv().unwrap(), b.spirv().unwrap());
    let image = &a.textures()[0];
    assert_eq!(
        (image.format(), image.level_count(), image.size()),
        (Format::Rgba32Float, 1, [8, 4])
    );
    assert_eq!(a.textures()[0], b.textures()[0]);
    assert_eq!(image.stored(0, 0, 1, 0), [0.15, 0.3, 0.8, 0.5]);
}

#[test]
fn declarations_take_their_slots_defaults() {
    let scene = parse(
        "Scene(shading: PerFragment, textures: (diffuse: Map(source: Image(\"maps/tiles_diffuse.png\")), \
         normal: Map(source: Image(\"maps/tiles_normal.png\"), mipmaps: None, address_v: ClampToEdge)))",
    );
    let diffuse = scene.textures.diffuse.as_ref().unwrap();
    assert_eq!(
        diffuse.sampling,
        Sampling {
            filter: Filter::Linear,
            mipmaps: Mipmaps::Linear,
            address: [lightc::spec::Address::Repeat; 2],
            color_space: ColorSpace::Srgb,
        }
    );
    let normal = scene.textures.normal.as_ref().unwrap();
    // `mipmaps: None` is the mode, not a field left out.
    assert_eq!(normal.sampling.mipmaps, Mipmaps::None);
    assert_eq!(normal.sampling.color_space, ColorSpace::Linear);
    assert_eq!(
        normal.sampling.address,
        [
            lightc::spec::Address::Repeat,
            lightc::spec::Address::ClampToEdge
        ]
    );
    let compiled = lightc::compile(&scene, &Options::default()).unwrap();
    let [d, n] = [&compiled.textures()[0], &compiled.textures()[1]];
    assert_eq!(
        (d.format(), d.level_count(), d.size()),
        (Format::Rgba8UnormSrgb, 8, [128, 128])
    );
    assert_eq!((n.format(), n.level_count()), (Format::Rgba8Unorm, 1));
    // Two samplers (the maps are sampled differently): the first at 0,
    // the textures at 1 and 2, the second sampler after them.
    let program = compiled.program();
    let bindings: Vec<u32> = program.samplers.iter().map(|s| s.binding).collect();
    assert_eq!(bindings, [0, 3]);
    assert_eq!(program.samplers[1].name, "normal_map_sampler");
    assert_eq!(
        program
            .textures
            .iter()
            .map(|t| t.binding)
            .collect::<Vec<_>>(),
        [1, 2]
    );
}

#[test]
fn formats_follow_the_source_and_the_declaration() {
    let mut rng = Rng::new(0x7e47_0010);
    let image = |rng: &mut Rng, bits| Source::Image(maps::image(rng, 5, 3, bits));
    let declared = |filter, mipmaps, color_space| Sampling {
        filter,
        mipmaps,
        address: [lightc::spec::Address::Repeat; 2],
        color_space,
    };
    let cases = [
        (
            image(&mut rng, 8),
            declared(Filter::Linear, Mipmaps::Linear, ColorSpace::Srgb),
            Format::Rgba8UnormSrgb,
            3,
        ),
        (
            image(&mut rng, 8),
            declared(Filter::Nearest, Mipmaps::None, ColorSpace::Linear),
            Format::Rgba8Unorm,
            1,
        ),
        (
            image(&mut rng, 16),
            declared(Filter::Linear, Mipmaps::Nearest, ColorSpace::Linear),
            Format::Rgba16Unorm,
            3,
        ),
        (
            image(&mut rng, 16),
            declared(Filter::Nearest, Mipmaps::None, ColorSpace::Srgb),
            Format::Rgba32Float,
            1,
        ),
        (
            image(&mut rng, 16),
            declared(Filter::Linear, Mipmaps::None, ColorSpace::Srgb),
            Format::Rgba16Float,
            1,
        ),
        (
            Source::Pattern(maps::pattern(&mut rng, [4, 4])),
            declared(Filter::Nearest, Mipmaps::Linear, ColorSpace::Linear),
            Format::Rgba16Float,
            3,
        ),
    ];
    for (source, sampling, format, levels) in cases {
        let image = Map::declared(source, sampling).image();
        assert_eq!(
            (image.format(), image.level_count()),
            (format, levels),
            "{sampling:?}"
        );
    }
}

#[test]
fn shaders_do_not_depend_on_the_texture_size() {
    // The same declaration of two images of different sizes: the same
    // shaders, byte for byte; only the default texels differ.
    let mut rng = Rng::new(0x7e47_0011);
    let scene = |rng: &mut Rng, w, h| {
        let sampling = Sampling::declared(lightc::spec::Slot::Bump);
        let mut scene = probe_scene(Map::declared(
            Source::Image(maps::image(rng, w, h, 8)),
            sampling,
        ));
        scene.textures.bump = scene.textures.diffuse.take();
        scene.lights = vec![lightc::Light::gl_default(0)];
        scene
    };
    let a = lightc::compile(&scene(&mut rng, 16, 16), &Options::default()).unwrap();
    let b = lightc::compile(&scene(&mut rng, 37, 5), &Options::default()).unwrap();
    assert_eq!(a.wgsl().unwrap(), b.wgsl().unwrap());
    assert_eq!(a.spirv().unwrap(), b.spirv().unwrap());
    let glsl = lightc::GlslVersion::Es(300);
    assert_eq!(
        a.glsl(glsl, lightc::Stage::Fragment).unwrap(),
        b.glsl(glsl, lightc::Stage::Fragment).unwrap()
    );
    assert_ne!(a.textures()[0].size(), b.textures()[0].size());
    // The bump map's texel step is the bound texture's own size.
    assert!(a.wgsl().unwrap().contains("textureDimensions(bump_map)"));
}

#[test]
fn filters_follow_their_definitions() {
    // A 4 × 1 linear map of 0, 1/3, 2/3, 1 in red, clamped: bilinear at
    // u = 0.5 (between texels 1 and 2) is their mean; at a quarter texel
    // left of centre 1 it is a quarter of the way back to texel 0.
    let texels: Vec<[f64; 4]> = (0..4)
        .map(|i| [f64::from(i) / 3.0, 0.0, 0.0, 1.0])
        .collect();
    let map = |filter, mipmaps| {
        Map::declared(
            Source::Pattern(Texture::Texels {
                size: [4, 1],
                texels: texels.clone(),
            }),
            Sampling {
                filter,
                mipmaps,
                address: [lightc::spec::Address::ClampToEdge; 2],
                color_space: ColorSpace::Linear,
            },
        )
    };
    let compiled = lightc::compile(
        &probe_scene(map(Filter::Linear, Mipmaps::None)),
        &Options::default(),
    )
    .unwrap();
    let at = |compiled: &lightc::Compiled, u: f64| {
        compiled.eval_at(
            &Sample {
                position: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
            },
            &Surface {
                texcoord: [u, 0.5],
                ..Surface::default()
            },
            Face::Front,
            Precision::F64,
            &compiled.default_uniforms(),
        )[0]
    };
    // The linear map is stored as f16 (`Rgba16Float`): compare with its texels.
    let t = |i: u32| compiled.textures()[0].stored(0, 0, i, 0)[0];
    assert_eq!(at(&compiled, 0.5), (t(1) + t(2)) / 2.0);
    assert_eq!(at(&compiled, (1.25) / 4.0), 0.75 * t(1) + 0.25 * t(0));
    assert_eq!(at(&compiled, -3.0), t(0));
    // Trilinear on a quad: a pixel steps 2^1.25 texels, λ = 1.25: 3/4 of
    // level 1 and 1/4 of level 2 (each a box of level 0).
    let compiled = lightc::compile(
        &probe_scene(map(Filter::Nearest, Mipmaps::Linear)),
        &Options::default(),
    )
    .unwrap();
    let image = &compiled.textures()[0];
    assert_eq!(image.level_count(), 3);
    let step = 1.25f64.exp2() / 4.0;
    let quad = maps::quad(
        (
            Sample {
                position: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
            },
            Surface {
                texcoord: [0.3, 0.5],
                ..Surface::default()
            },
        ),
        [[0.0; 3]; 2],
        [[step, 0.0], [0.0, 0.0]],
        0.0,
    );
    let got = compiled.eval_quad(
        &quad,
        Face::Front,
        Precision::F64,
        &compiled.default_uniforms(),
        compiled.textures(),
    )[0][0];
    // u = 0.3: level 1 (2 texels) reads texel 0, level 2 (1 texel) texel 0.
    let want = 0.75 * image.stored(1, 0, 0, 0)[0] + 0.25 * image.stored(2, 0, 0, 0)[0];
    assert!((got - want).abs() < 1e-12, "{got} against {want}");
}

#[test]
fn srgb_maps_are_decoded_before_filtering_and_output_is_encoded() {
    // A black and a white sRGB texel: halfway between them is half the
    // light, 0.5, not the decode of the mean code (0.21); with `output:
    // Srgb` that colour is encoded back, 0.735 (IEC 61966-2-1).
    let black_white = lightc_tests::maps::image(&mut Rng::new(1), 2, 1, 8);
    let decoded = lightc::texture::png::Decoded {
        texels: vec![[0, 0, 0, 255], [255, 255, 255, 255]],
        ..(*black_white.decoded).clone()
    };
    let file = lightc::spec::ImageFile {
        decoded: std::sync::Arc::new(decoded),
        ..black_white
    };
    let sampling = Sampling {
        filter: Filter::Linear,
        mipmaps: Mipmaps::None,
        address: [lightc::spec::Address::ClampToEdge; 2],
        color_space: ColorSpace::Srgb,
    };
    let mut scene = probe_scene(Map::declared(Source::Image(file), sampling));
    let sample = Sample {
        position: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
    };
    let surface = Surface {
        texcoord: [0.5, 0.5],
        ..Surface::default()
    };
    let shade = |scene: &Scene| {
        let compiled = lightc::compile(scene, &Options::default()).unwrap();
        let got = compiled.eval_at(
            &sample,
            &surface,
            Face::Front,
            Precision::F64,
            &compiled.default_uniforms(),
        );
        let want =
            reference::shade_textured(scene, sample.position, sample.normal, &surface, Face::Front);
        assert!(
            relative_error(got, want) < TOLERANCE,
            "{got:?} against {want:?}"
        );
        got[0]
    };
    assert!((shade(&scene) - 0.5).abs() < 1e-15);
    scene.output = lightc::spec::Output::Srgb;
    let encoded = 1.055 * 0.5f64.powf(1.0 / 2.4) - 0.055;
    assert!((shade(&scene) - encoded).abs() < 1e-15);
}

#[test]
fn output_srgb_matches_the_reference_on_random_scenes() {
    let mut rng = Rng::new(0x7e47_0012);
    for _ in 0..100 {
        let mut scene = textured_scene(&mut rng);
        scene.output = lightc::spec::Output::Srgb;
        check_against_reference(&scene, &mut rng, 4);
    }
}

/// Validates `scene` on every target with the adapters' own precision,
/// and returns each target's report.
fn validate(scene: &Scene, devices: &gpu::Devices) -> Vec<gpu::Report> {
    let options = gpu::ValidateOptions {
        samples: 96,
        model_views: 2,
        triangles: 12,
        both_shadings: false,
    };
    gpu::validate_scene(scene, &Options::default(), &options, devices, &Target::ALL)
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_filter_and_colour_space_passes_on_every_target() {
    // The tiles' colour map (8-bit) under each filter, in each colour
    // space: the figures `docs/tolerances.md` quotes.
    let Some(devices) = devices() else { return };
    let tiles = spec("tiles.ron");
    let source = tiles.textures.diffuse.as_ref().unwrap().source.clone();
    let filters = [
        ("nearest", Filter::Nearest, Mipmaps::None),
        ("linear", Filter::Linear, Mipmaps::None),
        ("linear-mipmap-linear", Filter::Linear, Mipmaps::Linear),
    ];
    let mut failures = Vec::new();
    for (name, filter, mipmaps) in filters {
        for color_space in [ColorSpace::Srgb, ColorSpace::Linear] {
            let sampling = Sampling {
                filter,
                mipmaps,
                address: [lightc::spec::Address::Repeat; 2],
                color_space,
            };
            let scene = probe_scene(Map::declared(source.clone(), sampling));
            for report in validate(&scene, &devices) {
                eprintln!(
                    "{name:<20} {color_space:?}  {:<5} samples {:>5}  max abs {:.2e}  max ulp {:.0}  bound ≤ {:.2e}  {}",
                    report.target.name(),
                    report.samples,
                    report.overall_max_abs,
                    report.overall_max_ulps,
                    report.overall_max_bound,
                    if report.passed() { "ok" } else { "FAILED" }
                );
                if !report.passed() {
                    failures.push(format!("{name} {color_space:?}: {}", report.details()));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_texture_bound_at_run_time_is_sampled_as_declared() {
    // tiles.ron's shaders, with textures of other sizes and contents
    // bound (a noisy 37 × 23 colour map, a smooth 20 × 64 normal map,
    // each with its own mip chain): held to the interpreter given those
    // texels, and not to the spec's.
    let Some(devices) = devices() else { return };
    let scene = spec("tiles.ron");
    let compiled = lightc::compile(&scene, &Options::default()).expect("compiles");
    let mut rng = Rng::new(0x7e47_0013);
    let [d, n] = [&scene.textures.diffuse, &scene.textures.normal].map(|m| m.as_ref().unwrap());
    let colour = maps::image(&mut rng, 37, 23, 8).decoded.texels.clone();
    let normal: Vec<[u16; 4]> = (0..20 * 64)
        .map(|k| {
            let (x, y) = (f64::from(k % 20), f64::from(k / 20));
            let (tx, ty) = (0.25 * (0.3 * x).sin(), 0.25 * (0.1 * y).cos());
            let tz = (1.0 - tx * tx - ty * ty).sqrt();
            [tx, ty, tz, 1.0].map(|c| ((0.5 + 0.5 * c) * 255.0).round() as u16)
        })
        .collect();
    let image = |w, h, texels, map: &Map| {
        let texture = lightc::texture::Texture::Unorm { bits: 8, texels };
        Image::new(w, h, 1, texture, map.sampling.storage())
    };
    let bound: lightc::interp::Textures =
        vec![image(37, 23, colour, d), image(20, 64, normal, n)].into();
    assert_ne!(bound[0].size(), compiled.textures()[0].size());
    assert_eq!(bound[0].level_count(), 6);
    let samples = gpu::samples(&scene, 64);
    let uniforms = vec![compiled.default_uniforms()];
    let mut plans: Vec<(lightc::interp::bounds::Limits, Plan)> = Vec::new();
    for target in Target::ALL {
        let g = devices
            .get(target.backend().expect("a wgpu target"))
            .expect("opened");
        let limits = g.texture_limits();
        if !plans.iter().any(|(l, _)| *l == limits) {
            let options = PlanOptions {
                points: true,
                triangles: 8,
                limits,
            };
            let plan = Plan::with_textures(&compiled, &bound, &samples, &uniforms, options);
            plans.push((limits, plan));
        }
        let plan = &plans.iter().find(|(l, _)| *l == limits).expect("made").1;
        let report = plan.run(&compiled, g, target).expect("runs");
        eprintln!(
            "bound 37×23 and 20×64: {}  max abs {:.2e} (all pixels)",
            report.summary(),
            report.overall_max_abs
        );
        assert!(report.passed(), "{target:?}: {}", report.details());
        // The spec's own texels are not what was drawn.
        let spec_textures = plan
            .run_with_textures(&compiled, g, target, compiled.textures())
            .expect("runs");
        assert!(
            !spec_textures.passed(),
            "{target:?}: the spec's texels passed too"
        );
    }
}

#[test]
fn one_texel_changed_in_one_mip_level_fails_the_check() {
    // A trilinear 8 × 8 map: the plan expects the generated levels; the
    // GPU is given the same texture with one texel of level 1 inverted.
    let Some(devices) = devices() else { return };
    let texels: Vec<[f64; 4]> = (0..64)
        .map(|k| {
            let (i, j) = (f64::from(k % 8), f64::from(k / 8));
            [0.2 + 0.05 * i, 0.3 + 0.04 * j, 0.5, 1.0]
        })
        .collect();
    let sampling = Sampling {
        filter: Filter::Linear,
        mipmaps: Mipmaps::Linear,
        address: [lightc::spec::Address::Repeat; 2],
        color_space: ColorSpace::Linear,
    };
    let scene = probe_scene(Map::declared(
        Source::Pattern(Texture::Texels {
            size: [8, 8],
            texels,
        }),
        sampling,
    ));
    let compiled = lightc::compile(&scene, &Options::default()).expect("compiles");
    let mut changed = compiled.textures()[0].clone();
    assert_eq!(changed.level_count(), 4);
    let old = changed.stored(1, 0, 1, 2);
    changed.set_stored(1, 0, 1, 2, [1.0 - old[0], 1.0 - old[1], old[2], old[3]]);
    let changed: lightc::interp::Textures = vec![changed].into();
    let samples = gpu::samples(&scene, 64);
    let uniforms: Vec<Uniforms<f64>> = vec![compiled.default_uniforms()];
    for target in Target::ALL {
        let g = devices
            .get(target.backend().expect("a wgpu target"))
            .expect("opened");
        let options = PlanOptions {
            points: true,
            triangles: 12,
            limits: g.texture_limits(),
        };
        let plan = Plan::new(&compiled, &samples, &uniforms, options);
        let report = plan.run(&compiled, g, target).expect("runs");
        assert!(report.passed(), "{target:?}: {}", report.details());
        let report = plan
            .run_with_textures(&compiled, g, target, &changed)
            .expect("runs");
        eprintln!("level 1, texel (1, 2) inverted: {}", report.summary());
        assert!(
            !report.passed() && report.failed > 0,
            "{target:?}: {}",
            report.summary()
        );
    }
}

#[test]
fn a_wrong_texel_fails_the_check() {
    // The old form's exact texels: one texel of the checker changed by
    // 1e-3, rendered with the same shaders, fails.
    let Some(devices) = devices() else { return };
    let scene = spec("textured.ron");
    let compiled = lightc_tests::compile(&scene, &Options::default()).expect("compiles");
    let mut changed = compiled.textures()[0].clone();
    let old = changed.stored(0, 0, 0, 0);
    changed.set_stored(0, 0, 0, 0, [old[0] - 1e-3, old[1], old[2], old[3]]);
    let changed: lightc::interp::Textures = vec![changed, compiled.textures()[1].clone()].into();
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
        assert!(plan.run(&compiled, gpu_, target).expect("runs").passed());
        let report = plan
            .run_with_textures(&compiled, gpu_, target, &changed)
            .expect("runs");
        assert!(
            !report.passed() && report.failed > 0,
            "{target:?}: {}",
            report.summary()
        );
    }
}

#[test]
fn every_format_and_a_filtered_cube_pass_on_every_target() {
    // The formats the other GPU tests leave out: 16-bit linear
    // (`Rgba16Unorm`), 16-bit sRGB decoded on the CPU (`Rgba16Float`
    // filtered, `Rgba32Float` not), a filtered pattern (`Rgba16Float`);
    // and a trilinear cube of sRGB images with seamless edges.
    let Some(devices) = devices() else { return };
    let mut rng = Rng::new(0x7e47_0014);
    let declared = |filter, mipmaps, color_space| Sampling {
        filter,
        mipmaps,
        address: [
            lightc::spec::Address::MirroredRepeat,
            lightc::spec::Address::ClampToEdge,
        ],
        color_space,
    };
    let mut scenes = Vec::new();
    for (bits, sampling) in [
        (
            16,
            declared(Filter::Linear, Mipmaps::Linear, ColorSpace::Linear),
        ),
        (
            16,
            declared(Filter::Linear, Mipmaps::Nearest, ColorSpace::Srgb),
        ),
        (
            16,
            declared(Filter::Nearest, Mipmaps::None, ColorSpace::Srgb),
        ),
    ] {
        let image = Source::Image(maps::image(&mut rng, 24, 17, bits));
        scenes.push(probe_scene(Map::declared(image, sampling)));
    }
    let pattern = Source::Pattern(maps::pattern(&mut rng, [8, 16]));
    scenes.push(probe_scene(Map::declared(
        pattern,
        declared(Filter::Linear, Mipmaps::Linear, ColorSpace::Srgb),
    )));
    let mut mirrored = spec("environment.ron");
    mirrored.textures.environment = Some(lightc::spec::Environment {
        faces: (0..6)
            .map(|_| Source::Image(maps::image(&mut rng, 12, 12, 8)))
            .collect(),
        sampling: Sampling {
            address: [lightc::spec::Address::ClampToEdge; 2],
            ..declared(Filter::Linear, Mipmaps::Linear, ColorSpace::Srgb)
        },
        bare: false,
    });
    scenes.push(mirrored);
    let mut failures = Vec::new();
    for scene in &scenes {
        let compiled = lightc::compile(scene, &Options::default()).expect("compiles");
        let formats: Vec<&str> = compiled
            .textures()
            .iter()
            .map(|i| i.format().name())
            .collect();
        for report in validate(scene, &devices) {
            eprintln!(
                "{formats:?} {:<5} samples {:>5}  max abs {:.2e}  bound ≤ {:.2e}  {}",
                report.target.name(),
                report.samples,
                report.overall_max_abs,
                report.overall_max_bound,
                if report.passed() { "ok" } else { "FAILED" }
            );
            if !report.passed() {
                failures.push(format!("{formats:?}: {}", report.details()));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
