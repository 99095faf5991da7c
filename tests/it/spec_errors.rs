//! The spec stage's diagnostics, snapshotted rendered, and the examples of `SPEC_FORMAT.md`.
//!
//! Each bad input is `tests/in/errors/NAME.ron`; its rendered error is
//! `tests/out/errors/NAME.txt` (rewrite with `LIGHTC_BLESS=1`). Each case also
//! states its line, column, field and kind, so a golden file cannot drift
//! silently away from what the accessors say.

use std::path::Path;

use lightc::spec::{self, SpecError, SpecErrorKind as Kind};
use lightc_tests::{golden, workspace_root};

/// One bad input and where its error must point.
struct Case {
    name: &'static str,
    kind: Kind,
    /// Line and column, or `None` for an error not located in the text.
    at: Option<(usize, usize)>,
    field: Option<&'static str>,
}

const fn case(
    name: &'static str,
    kind: Kind,
    line: usize,
    column: usize,
    field: Option<&'static str>,
) -> Case {
    Case {
        name,
        kind,
        at: Some((line, column)),
        field,
    }
}

const CASES: &[Case] = &[
    // The ABI (issue 11): collisions, names, formats, ranges.
    case(
        "abi_location_collision",
        Kind::AbiCollision,
        6,
        32,
        Some("abi.attributes.normal.location"),
    ),
    case(
        "abi_texcoord_collision",
        Kind::AbiCollision,
        5,
        45,
        Some("abi.attributes.texcoord.location"),
    ),
    case(
        "abi_uniforms_at_sampler",
        Kind::AbiCollision,
        6,
        39,
        Some("abi.uniforms.binding"),
    ),
    case(
        "abi_texture_at_uniforms",
        Kind::AbiCollision,
        10,
        57,
        Some("abi.textures.first_binding"),
    ),
    case(
        "abi_transforms_collision",
        Kind::AbiCollision,
        5,
        45,
        Some("abi.transforms.binding"),
    ),
    case(
        "abi_name_collision",
        Kind::AbiCollision,
        3,
        58,
        Some("abi.entry_points.fragment"),
    ),
    case(
        "abi_keyword",
        Kind::InvalidName,
        2,
        55,
        Some("abi.entry_points.fragment"),
    ),
    case(
        "abi_name_digit",
        Kind::InvalidName,
        2,
        35,
        Some("abi.uniforms.struct_name"),
    ),
    case(
        "abi_format",
        Kind::WrongFormat,
        2,
        56,
        Some("abi.attributes.position.format"),
    ),
    case(
        "abi_group_range",
        Kind::OutOfRange,
        2,
        29,
        Some("abi.textures.group"),
    ),
    case(
        "abi_unknown_format",
        Kind::UnknownVariant,
        2,
        41,
        Some("abi.attributes.normal.format"),
    ),
    // Syntax.
    case("missing_comma", Kind::Syntax, 3, 5, Some("local_viewer")),
    case("unclosed", Kind::Syntax, 5, 5, Some("lights[1]")),
    case("truncated", Kind::Syntax, 3, 18, Some("front.diffuse")),
    case("trailing", Kind::Syntax, 4, 1, None),
    case("unclosed_comment", Kind::Syntax, 2, 5, None),
    case("wrong_struct_name", Kind::WrongStructName, 1, 1, None),
    case(
        "wrong_material_name",
        Kind::WrongStructName,
        4,
        11,
        Some("back"),
    ),
    // Unknown names.
    case(
        "unknown_field",
        Kind::UnknownField,
        4,
        42,
        Some("lights[1].colour"),
    ),
    case(
        "unknown_variant",
        Kind::UnknownVariant,
        2,
        11,
        Some("shading"),
    ),
    case("unknown_model", Kind::UnknownVariant, 1, 14, Some("model")),
    case(
        "duplicate_field",
        Kind::DuplicateField,
        4,
        5,
        Some("local_viewer"),
    ),
    // Types.
    case(
        "wrong_type_string",
        Kind::WrongType,
        3,
        20,
        Some("front.shininess"),
    ),
    case("wrong_type_bool", Kind::WrongType, 1, 17, Some("two_side")),
    case("wrong_type_enum", Kind::WrongType, 1, 16, Some("shading")),
    case("wrong_type_list", Kind::WrongType, 3, 13, Some("lights")),
    case("wrong_type_top", Kind::WrongType, 1, 1, None),
    case(
        "too_few_elements",
        Kind::WrongType,
        3,
        22,
        Some("front.diffuse"),
    ),
    case(
        "too_many_elements",
        Kind::WrongType,
        3,
        67,
        Some("lights[0].spot_direction"),
    ),
    case("some_none", Kind::WrongType, 2, 16, Some("back")),
    case(
        "integer_suffix",
        Kind::WrongType,
        1,
        26,
        Some("front.shininess"),
    ),
    // GL_INVALID_VALUE.
    case(
        "spot_cutoff",
        Kind::OutOfRange,
        14,
        26,
        Some("lights[2].spot_cutoff"),
    ),
    case(
        "shininess",
        Kind::OutOfRange,
        3,
        55,
        Some("front.shininess"),
    ),
    case(
        "spot_exponent",
        Kind::OutOfRange,
        3,
        54,
        Some("lights[0].spot_exponent"),
    ),
    case(
        "attenuation",
        Kind::OutOfRange,
        4,
        62,
        Some("lights[0].linear_attenuation"),
    ),
    // Numbers.
    case("nan", Kind::NotFinite, 4, 24, Some("back.diffuse[1]")),
    case("infinity", Kind::NotFinite, 3, 31, Some("scene_ambient[2]")),
    case(
        "f32_overflow",
        Kind::NotF32,
        3,
        26,
        Some("lights[0].position[0]"),
    ),
    case(
        "f64_overflow",
        Kind::NotF32,
        7,
        15,
        Some("model_view[3][1]"),
    ),
    // Structure and our own checks.
    case(
        "too_many_lights",
        Kind::TooManyLights,
        8,
        9,
        Some("lights[32]"),
    ),
    case("not_affine", Kind::NotAffine, 6, 25, Some("model_view")),
    case("singular", Kind::Singular, 3, 17, Some("model_view")),
    case("nearly_singular", Kind::Singular, 3, 17, Some("model_view")),
    case(
        "underflow_singular",
        Kind::Singular,
        3,
        17,
        Some("model_view"),
    ),
    case(
        "zero_spot_direction",
        Kind::ZeroSpotDirection,
        5,
        77,
        Some("lights[1].spot_direction"),
    ),
    case(
        "zero_direction",
        Kind::ZeroDirection,
        3,
        25,
        Some("lights[0].position"),
    ),
    // Light shapes.
    case(
        "area_no_samples",
        Kind::TooManySamples,
        6,
        74,
        Some("lights[0].shape.samples"),
    ),
    case(
        "linear_too_many_samples",
        Kind::TooManySamples,
        4,
        88,
        Some("lights[0].shape.samples"),
    ),
    case(
        "directional_area",
        Kind::DirectionalShape,
        6,
        20,
        Some("lights[0].shape"),
    ),
    case(
        "too_many_points",
        Kind::TooManyLights,
        5,
        50,
        Some("lights[1].shape"),
    ),
    case(
        "unknown_shape",
        Kind::UnknownVariant,
        3,
        49,
        Some("lights[0].shape"),
    ),
    // Fog.
    case("fog_range", Kind::FogRange, 3, 42, Some("fog.end")),
    case("fog_mode", Kind::UnknownVariant, 2, 17, Some("fog.mode")),
    // Texture maps.
    case(
        "texture_per_vertex",
        Kind::TextureNeedsPerFragment,
        4,
        25,
        Some("textures.diffuse"),
    ),
    case(
        "texture_size",
        Kind::OutOfRange,
        5,
        35,
        Some("textures.specular.size[0]"),
    ),
    case(
        "texture_negative_size",
        Kind::OutOfRange,
        4,
        43,
        Some("textures.diffuse.size[1]"),
    ),
    case(
        "texel_count",
        Kind::TexelCount,
        5,
        47,
        Some("textures.diffuse.texels"),
    ),
    case(
        "texel_range",
        Kind::OutOfRange,
        4,
        56,
        Some("textures.diffuse.a[1]"),
    ),
    case(
        "unknown_pattern",
        Kind::UnknownVariant,
        4,
        25,
        Some("textures.diffuse"),
    ),
    case(
        "normal_and_bump",
        Kind::NormalAndBump,
        6,
        15,
        Some("textures.bump"),
    ),
    case(
        "texture_missing_field",
        Kind::MissingField,
        4,
        25,
        Some("textures.diffuse"),
    ),
    case(
        "cube_face_count",
        Kind::CubeFaces,
        5,
        34,
        Some("textures.environment.faces"),
    ),
    case(
        "cube_face_size",
        Kind::CubeFaces,
        9,
        13,
        Some("textures.environment.faces[3]"),
    ),
    case(
        "reflectivity_range",
        Kind::OutOfRange,
        5,
        29,
        Some("textures.reflectivity[1]"),
    ),
    case(
        "environment_per_vertex",
        Kind::TextureNeedsPerFragment,
        4,
        22,
        Some("textures.environment"),
    ),
    case(
        "environment_unknown_variant",
        Kind::UnknownVariant,
        5,
        22,
        Some("textures.environment"),
    ),
    case(
        "image_missing",
        Kind::Image,
        5,
        30,
        Some("textures.diffuse.source"),
    ),
    case(
        "image_not_png",
        Kind::Image,
        5,
        29,
        Some("textures.normal.source"),
    ),
    case(
        "image_interlaced",
        Kind::Image,
        6,
        21,
        Some("textures.specular.source"),
    ),
    case(
        "map_without_source",
        Kind::MissingField,
        5,
        18,
        Some("textures.diffuse"),
    ),
    case(
        "map_unknown_filter",
        Kind::UnknownVariant,
        5,
        64,
        Some("textures.diffuse.filter"),
    ),
    case(
        "cube_mixed_faces",
        Kind::CubeFaces,
        11,
        13,
        Some("textures.environment.faces[5]"),
    ),
    // `normalize` and the declared ranges.
    case(
        "normalize_variant",
        Kind::WrongType,
        2,
        16,
        Some("normalize"),
    ),
    case(
        "ranges_inverted",
        Kind::EmptyRange,
        4,
        23,
        Some("ranges.eye_distance"),
    ),
    case(
        "ranges_unknown_field",
        Kind::UnknownField,
        2,
        14,
        Some("ranges.eye_distnce"),
    ),
    case(
        "ranges_model_view",
        Kind::OutsideRanges,
        3,
        17,
        Some("model_view"),
    ),
    case(
        "ranges_empty",
        Kind::EmptyRange,
        5,
        20,
        Some("ranges.eye_depth"),
    ),
    case(
        "ranges_spread",
        Kind::OutOfRange,
        2,
        29,
        Some("ranges.normal_spread"),
    ),
    case(
        "ranges_box",
        Kind::EmptyRange,
        2,
        24,
        Some("ranges.position"),
    ),
    case(
        "ranges_scale_zero",
        Kind::OutOfRange,
        2,
        33,
        Some("ranges.model_view_scale[0]"),
    ),
    case(
        "ranges_too_many",
        Kind::WrongType,
        2,
        36,
        Some("ranges.eye_depth"),
    ),
    Case {
        name: "empty",
        kind: Kind::Empty,
        at: None,
        field: None,
    },
];

fn parse_fixture(name: &str) -> Result<lightc::Scene, SpecError> {
    let path = format!("tests/in/errors/{name}.ron");
    let bytes = std::fs::read(workspace_root().join(&path)).expect("read fixture");
    // Image paths are relative to the fixture, wherever the test runs.
    spec::parse_in(&bytes, &path, &workspace_root().join("tests/in/errors"))
}

fn located(err: &SpecError) -> Option<(usize, usize)> {
    err.line().zip(err.column())
}

#[test]
fn error_goldens() {
    let mut mismatches = Vec::new();
    for case in CASES {
        let err = match parse_fixture(case.name) {
            Ok(_) => {
                mismatches.push(format!("{}: parsed without an error", case.name));
                continue;
            }
            Err(err) => err,
        };
        let rendered = format!("{err}\n");
        if let Some(mismatch) =
            golden::compare(&format!("tests/out/errors/{}.txt", case.name), &rendered)
        {
            mismatches.push(mismatch);
        }
        let actual = (err.kind(), located(&err), err.field());
        let expected = (case.kind, case.at, case.field);
        if actual != expected {
            mismatches.push(format!(
                "{}: expected {expected:?}, got {actual:?}\n{rendered}",
                case.name
            ));
        }
        assert_eq!(err.file(), format!("tests/in/errors/{}.ron", case.name));
        assert!(
            err.allowed().is_some(),
            "{}: says nothing about what is allowed",
            case.name
        );
        assert!(
            rendered.starts_with(&format!("error: {}\n", err.message())),
            "{rendered}"
        );
    }
    mismatches.extend(not_utf8_golden());
    golden::assert_all(mismatches);
}

/// Every fixture has a case, so none is silently left untested.
#[test]
fn every_fixture_has_a_case() {
    let dir = workspace_root().join("tests/in/errors");
    for entry in std::fs::read_dir(dir).expect("tests/in/errors is readable") {
        let path = entry.expect("entry").path();
        let name = path
            .file_stem()
            .and_then(|stem| stem.to_str())
            .unwrap_or_default()
            .to_owned();
        assert!(
            CASES.iter().any(|case| case.name == name),
            "{} has no case",
            path.display()
        );
    }
}

/// The non-UTF-8 input is made here, so that no fixture holds bytes an editor might "fix".
fn not_utf8_golden() -> Option<String> {
    let mut bytes = b"Scene(\n    front: (shininess: 1\xFF0.0),\n)\n".to_vec();
    let err = spec::parse(&bytes, "not_utf8.ron").expect_err("not UTF-8");
    assert_eq!(err.kind(), Kind::NotUtf8);
    assert_eq!(located(&err), Some((2, 25)));
    assert_eq!(err.field(), Some("front.shininess"));
    let mismatch = golden::compare("tests/out/errors/not_utf8.txt", &format!("{err}\n"));

    // A file that ends inside a multi-byte character.
    bytes = b"Scene() // caf\xC3".to_vec();
    let err = spec::parse(&bytes, "cut.ron").expect_err("not UTF-8");
    assert_eq!(
        (err.kind(), located(&err), err.field()),
        (Kind::NotUtf8, Some((1, 15)), None)
    );
    mismatch
}

#[test]
fn load_names_the_file() {
    // Integration tests run in the crate's folder, `tests/`.
    let err = spec::load(Path::new("in/errors/spot_cutoff.ron")).expect_err("out of range");
    assert_eq!(err.file(), "in/errors/spot_cutoff.ron");
    assert_eq!(located(&err), Some((14, 26)));
    assert!(
        err.to_string()
            .contains("--> in/errors/spot_cutoff.ron:14:26"),
        "{err}"
    );

    let err = spec::load(Path::new("in/errors/no_such_file.ron")).expect_err("missing");
    assert_eq!(err.kind(), Kind::Io);
    assert_eq!(err.file(), "in/errors/no_such_file.ron");
    assert_eq!(located(&err), None);
    assert!(
        err.message()
            .starts_with("cannot read in/errors/no_such_file.ron: "),
        "{err}"
    );
    assert!(std::error::Error::source(&err).is_some());
}

#[test]
fn out_of_range_renders_like_the_contract() {
    let err = parse_fixture("spot_cutoff").expect_err("out of range");
    assert_eq!(err.message(), "lights[2].spot_cutoff is 95, out of range");
    assert_eq!(
        err.allowed(),
        Some("0 to 90 inclusive, or exactly 180 (no spotlight)")
    );
    assert_eq!(
        err.to_string(),
        "\
error: lights[2].spot_cutoff is 95, out of range
  --> tests/in/errors/spot_cutoff.ron:14:26
   |
14 |             spot_cutoff: 95.0,
   |                          ^^^^ allowed: 0 to 90 inclusive, or exactly 180 (no spotlight)"
    );
}

#[test]
fn range_edges() {
    let ok = |text: &str| {
        spec::parse(text.as_bytes(), "edge.ron")
            .map(|_| ())
            .map_err(|err| err.to_string())
    };
    let bad = |text: &str| {
        spec::parse(text.as_bytes(), "edge.ron")
            .err()
            .map(|err| err.kind())
    };
    for cutoff in ["0", "0.0", "90", "90.0", "180", "180.0", "45.5"] {
        let text = format!("Scene(lights: [(spot_cutoff: {cutoff})])");
        assert_eq!(ok(&text), Ok(()), "{text}");
    }
    for cutoff in ["-0.001", "90.0001", "179.9", "180.1", "360"] {
        let text = format!("Scene(lights: [(spot_cutoff: {cutoff})])");
        assert_eq!(bad(&text), Some(Kind::OutOfRange), "{text}");
    }
    for value in ["0", "128", "128.0", "64.5"] {
        assert_eq!(ok(&format!("Scene(front: (shininess: {value}))")), Ok(()));
        assert_eq!(
            ok(&format!("Scene(lights: [(spot_exponent: {value})])")),
            Ok(())
        );
    }
    for value in ["-1", "128.5", "1e3"] {
        assert_eq!(
            bad(&format!("Scene(back: (shininess: {value}))")),
            Some(Kind::OutOfRange)
        );
        assert_eq!(
            bad(&format!("Scene(lights: [(spot_exponent: {value})])")),
            Some(Kind::OutOfRange)
        );
    }
    assert_eq!(
        ok("Scene(lights: [(constant_attenuation: 0, quadratic_attenuation: 0.0)])"),
        Ok(())
    );
    assert_eq!(
        bad("Scene(lights: [(quadratic_attenuation: -1e-9)])"),
        Some(Kind::OutOfRange)
    );
    // -0.0 is not below 0.
    assert_eq!(ok("Scene(lights: [(linear_attenuation: -0.0)])"), Ok(()));
    // f32::MAX itself is fine; twice it is not.
    assert_eq!(ok("Scene(scene_ambient: (3.4028235e38, 0, 0, 1))"), Ok(()));
    assert_eq!(
        bad("Scene(scene_ambient: (6.8e38, 0, 0, 1))"),
        Some(Kind::NotF32)
    );
    for literal in ["inf", "+inf", "-inf", "NaN", "-NaN", "inff64", "NaNf64"] {
        assert_eq!(
            bad(&format!("Scene(front: (emission: (0, 0, {literal}, 1)))")),
            Some(Kind::NotFinite),
            "{literal}"
        );
    }
    // A spotlight needs a direction; a point light does not care about it.
    assert_eq!(
        ok("Scene(lights: [(position: (0, 0, 0, 1), spot_direction: (0, 0, 0))])"),
        Ok(())
    );
    assert_eq!(
        bad("Scene(lights: [(spot_cutoff: 10, spot_direction: (1e-50, 0, 0))])"),
        Some(Kind::ZeroSpotDirection)
    );
    // Tiny and huge directions normalise exactly (the shaders scale first).
    assert_eq!(
        ok("Scene(lights: [(spot_cutoff: 10, spot_direction: (1e-30, 0, 0))])"),
        Ok(())
    );
    assert_eq!(
        ok("Scene(lights: [(position: (1e20, 1e20, 0, 0))])"),
        Ok(())
    );
    // A positional light may sit at the origin.
    assert_eq!(ok("Scene(lights: [(position: (0, 0, 0, 1))])"), Ok(()));
    // A rotation and a non-uniform scale are fine; so is a translation.
    assert_eq!(
        ok("Scene(model_view: ((0, 2, 0, 0), (-3, 0, 0, 0), (0, 0, 0.5, 0), (10, -4, 2, 1)))"),
        Ok(())
    );
    assert_eq!(
        bad("Scene(model_view: ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 2)))"),
        Some(Kind::NotAffine)
    );
}

#[test]
fn check_works_on_scenes_built_in_code() {
    let mut scene = lightc::Scene::default();
    assert!(spec::check(&scene).is_ok());
    scene.lights[0].spot_cutoff = 91.0;
    let err = spec::check(&scene).expect_err("out of range");
    assert_eq!(err.kind(), Kind::OutOfRange);
    assert_eq!(err.field(), Some("lights[0].spot_cutoff"));
    assert_eq!(err.file(), "<scene>");
    assert_eq!(located(&err), None);
    scene.lights = vec![lightc::Light::gl_default(1); spec::MAX_LIGHTS];
    assert!(spec::check(&scene).is_ok());
    scene.lights.push(lightc::Light::gl_default(1));
    assert_eq!(
        spec::check(&scene).map_err(|err| err.kind()),
        Err(Kind::TooManyLights)
    );
}

/// The first example of `SPEC_FORMAT.md`: every field at its OpenGL initial value.
const EVERY_FIELD: &str = r"
Scene(
    shading: PerVertex,            // PerVertex | PerFragment
    model: BlinnPhong,             // BlinnPhong (OpenGL) | Phong | Lambert
    local_viewer: false,           // GL_LIGHT_MODEL_LOCAL_VIEWER
    two_side: false,               // GL_LIGHT_MODEL_TWO_SIDE
    separate_specular: false,      // GL_LIGHT_MODEL_COLOR_CONTROL
    scene_ambient: (0.2, 0.2, 0.2, 1.0),
    normalize: false,              // GL_NORMALIZE
    model_view: (                  // column-major; default identity
        (1.0, 0.0, 0.0, 0.0),
        (0.0, 1.0, 0.0, 0.0),
        (0.0, 0.0, 1.0, 0.0),
        (0.0, 0.0, 0.0, 1.0),
    ),
    front: (
        ambient: (0.2, 0.2, 0.2, 1.0),
        diffuse: (0.8, 0.8, 0.8, 1.0),
        specular: (0.0, 0.0, 0.0, 1.0),
        emission: (0.0, 0.0, 0.0, 1.0),
        shininess: 0.0,
    ),
    back: None,                    // Some(( ...same fields as front... ))
    lights: [
        (
            position: (0.0, 0.0, 1.0, 0.0),
            ambient: (0.0, 0.0, 0.0, 1.0),
            diffuse: (1.0, 1.0, 1.0, 1.0),
            specular: (1.0, 1.0, 1.0, 1.0),
            spot_direction: (0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        ),
    ],
)
";

/// The second example of `SPEC_FORMAT.md`: a small scene that relies on the defaults.
const SMALL: &str = r"
Scene(
    shading: PerFragment,
    local_viewer: true,
    front: (diffuse: (0.75, 0.2, 0.1, 1.0), specular: (0.9, 0.9, 0.9, 1.0), shininess: 64.0),
    lights: [
        (position: (2.0, 3.0, 4.0, 1.0), quadratic_attenuation: 0.01),
        (position: (-1.0, 0.5, 1.0, 0.0), diffuse: (0.2, 0.2, 0.3, 1.0)),
    ],
)
";

fn parse_ok(text: &str) -> lightc::Scene {
    spec::parse(text.as_bytes(), "example.ron").unwrap_or_else(|err| panic!("{err}"))
}

#[test]
fn the_first_example_is_the_gl_defaults() {
    assert_eq!(parse_ok(EVERY_FIELD), lightc::Scene::default());
    assert_eq!(parse_ok("Scene()"), lightc::Scene::default());
    assert_eq!(parse_ok("()"), lightc::Scene::default());
    assert_eq!(
        parse_ok("  // a comment first\nScene( ) // and after\n"),
        lightc::Scene::default()
    );
    assert_eq!(parse_ok("\u{feff}Scene()"), lightc::Scene::default());
    assert_eq!(parse_ok("Scene(lights: [])").lights, vec![]);
}

#[test]
fn the_second_example_relies_on_defaults() {
    use lightc::{Light, Material, Shading};
    let scene = parse_ok(SMALL);
    assert_eq!(scene.shading, Shading::PerFragment);
    assert!(scene.local_viewer);
    assert!(!scene.two_side && !scene.separate_specular && !scene.normalize);
    assert_eq!(scene.scene_ambient, [0.2, 0.2, 0.2, 1.0]);
    assert_eq!(scene.model_view, spec::IDENTITY);
    assert_eq!(
        scene.front,
        Material {
            diffuse: [0.75, 0.2, 0.1, 1.0],
            specular: [0.9, 0.9, 0.9, 1.0],
            shininess: 64.0,
            ..Material::default()
        }
    );
    assert_eq!(scene.back, None);
    assert_eq!(
        scene.lights,
        vec![
            Light {
                position: [2.0, 3.0, 4.0, 1.0],
                quadratic_attenuation: 0.01,
                ..Light::gl_default(0)
            },
            Light {
                position: [-1.0, 0.5, 1.0, 0.0],
                diffuse: [0.2, 0.2, 0.3, 1.0],
                ..Light::gl_default(1)
            },
        ]
    );
    // Light 0 is white; light 1's specular stays black.
    assert_eq!(scene.lights[0].specular, [1.0; 4]);
    assert_eq!(scene.lights[0].diffuse, [1.0; 4]);
    assert_eq!(scene.lights[1].specular, [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(scene.lights[1].ambient, [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn ways_of_writing_the_same_thing() {
    let back = Some(lightc::Material {
        shininess: 5.0,
        ..Default::default()
    });
    for text in [
        "Scene(back: (shininess: 5.0))",
        "Scene(back: Some((shininess: 5.0)))",
        "Scene(back: Material(shininess: 5.0))",
        "Scene(back: Some(Material(shininess: 5)))",
        "Scene(back: (shininess: Some(5)))",
        "#![enable(implicit_some)]\nScene(back: (shininess: +5))",
    ] {
        assert_eq!(parse_ok(text).back, back, "{text}");
    }
    assert_eq!(parse_ok("Scene(back: None)").back, None);
    // `None` counts as left out, so the defaults apply.
    assert_eq!(
        parse_ok("Scene(front: None, lights: None)"),
        lightc::Scene::default()
    );
    // Integers, a leading `+` and `_` separators are numbers too.
    let scene = parse_ok("Scene(lights: [Light(spot_cutoff: 45, spot_exponent: 1_0)])");
    assert_eq!(
        (scene.lights[0].spot_cutoff, scene.lights[0].spot_exponent),
        (45.0, 10.0)
    );
}

#[test]
fn every_spec_in_specs_parses() {
    for path in lightc_tests::spec_paths() {
        let bytes = std::fs::read(&path).expect("read spec");
        if let Err(err) = spec::parse(&bytes, &path.display().to_string()) {
            panic!("{err}");
        }
    }
}

/// Truncations and single-byte corruptions of valid specs give `Ok` or `Err`,
/// never a panic, and every error in the text is located.
#[test]
fn never_panics() {
    const UNICODE: &str = "Scene( // caf\u{e9}\n  front: (shininess: 5.0), /* \u{fc} */ lights: [(position: (1, 2, 3, 1))],\n)";
    let corruptions: &[u8] = b"()[]{},:\"'/*#!r-+.e0 \n\xFF\xC3";
    for text in [SMALL, EVERY_FIELD, UNICODE] {
        let bytes = text.as_bytes();
        let mut inputs: Vec<Vec<u8>> = (0..=bytes.len()).map(|end| bytes[..end].to_vec()).collect();
        for at in 0..bytes.len() {
            // Two corruptions per position, cycling so that every byte meets every corruption.
            for pick in [at, at * 7 + 3] {
                let mut corrupt = bytes.to_vec();
                corrupt[at] = corruptions[pick % corruptions.len()];
                inputs.push(corrupt);
            }
            let mut deleted = bytes.to_vec();
            deleted.remove(at);
            inputs.push(deleted);
        }
        for input in inputs {
            if let Err(err) = spec::parse(&input, "fuzz.ron") {
                let rendered = err.to_string();
                if err.kind() != Kind::Empty {
                    assert!(located(&err).is_some(), "not located:\n{rendered}");
                }
            }
        }
    }
}
