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
    // The value range (issue 10, cases 2 and 3).
    case(
        "issue10_case2_point_at_infinity",
        Kind::PointOutOfRange,
        4,
        27,
        Some("lights[0].position"),
    ),
    case(
        "issue10_case2_colour_product",
        Kind::OutOfRange,
        4,
        23,
        Some("front.diffuse[0]"),
    ),
    case(
        "issue10_case2_emission_plus_ambient",
        Kind::OutOfRange,
        3,
        24,
        Some("front.emission[0]"),
    ),
    case(
        "issue10_case3_f32_max_colour",
        Kind::OutOfRange,
        4,
        23,
        Some("scene_ambient[0]"),
    ),
    case(
        "point_w_rounds_to_zero",
        Kind::PointOutOfRange,
        2,
        27,
        Some("lights[0].position"),
    ),
    case(
        "shape_sample_out_of_range",
        Kind::PointOutOfRange,
        5,
        16,
        Some("lights[0].shape"),
    ),
    case(
        "colour_range",
        Kind::OutOfRange,
        2,
        34,
        Some("lights[0].specular[2]"),
    ),
    // Input limits and diagnostics (issue 10, cases 5 to 7).
    case(
        "issue10_case5_deep_brackets",
        Kind::TooDeep,
        3,
        56,
        Some("lights[0].position[0]"),
    ),
    case(
        "issue10_case5_deep_fields",
        Kind::TooDeep,
        2,
        262,
        Some("front"),
    ),
    case(
        "issue10_case6_long_line",
        Kind::OutOfRange,
        3,
        742,
        Some("lights[20].spot_cutoff"),
    ),
    case(
        "issue10_case7_did_you_mean_field",
        Kind::UnknownField,
        2,
        15,
        Some("front.shinyness"),
    ),
    case(
        "issue10_case7_did_you_mean_variant",
        Kind::UnknownVariant,
        2,
        16,
        Some("shading"),
    ),
    case(
        "issue10_case7_did_you_mean_dynamic",
        Kind::UnknownParam,
        4,
        15,
        Some("dynamic[0]"),
    ),
    case(
        "issue10_case7_model_view_is_not_a_parameter",
        Kind::UnknownParam,
        2,
        17,
        Some("dynamic[0]"),
    ),
    case(
        "issue10_case7_fog_is_compile_time",
        Kind::UnknownParam,
        2,
        38,
        Some("dynamic[0]"),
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
    // The value range: colours within 2^10, other numbers within 2^126;
    // beyond f32 is its own kind of error.
    for colour in ["1024", "-1024", "1024.0", "0.5"] {
        assert_eq!(
            ok(&format!("Scene(scene_ambient: ({colour}, 0, 0, 1))")),
            Ok(())
        );
    }
    for colour in ["1024.0001", "-1025", "3.4028235e38"] {
        assert_eq!(
            bad(&format!("Scene(front: (emission: (0, {colour}, 0, 1)))")),
            Some(Kind::OutOfRange),
            "{colour}"
        );
    }
    let most = "8.507059173023462e37"; // 2^126
    assert_eq!(
        ok(&format!(
            "Scene(lights: [(position: ({most}, 0, -{most}, 1))])"
        )),
        Ok(())
    );
    assert_eq!(
        ok(&format!(
            "Scene(lights: [(linear_attenuation: {most}, spot_direction: ({most}, 0, 0))])"
        )),
        Ok(())
    );
    for value in ["8.507059173023463e37", "3.4028235e38", "-1e38"] {
        assert_eq!(
            bad(&format!(
                "Scene(lights: [(spot_direction: (0, 0, {value}), spot_cutoff: 10)])"
            )),
            Some(Kind::OutOfRange),
            "{value}"
        );
    }
    assert_eq!(
        bad("Scene(scene_ambient: (6.8e38, 0, 0, 1))"),
        Some(Kind::NotF32)
    );
    // A light's point xyz / w: in range, or refused; w = 0 is directional.
    assert_eq!(ok("Scene(lights: [(position: (1, 0, 0, 1e-30))])"), Ok(()));
    assert_eq!(ok("Scene(lights: [(position: (0, 0, 0, 1e-40))])"), Ok(()));
    for position in [
        "(1, 0, 0, 1e-45)",
        "(1e30, 0, 0, 1e-10)",
        "(0, 0, 0, 1e-46)",
    ] {
        assert_eq!(
            bad(&format!("Scene(lights: [(position: {position})])")),
            Some(Kind::PointOutOfRange),
            "{position}"
        );
    }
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

/// One bomb: its name, its bytes and the kind of error it must get.
type Bomb = (&'static str, Vec<u8>, Kind);

/// The nesting bombs of issue 10, case 5: `(`, `[` and struct fields
/// 10⁵ deep, unclosed.
fn nesting_bombs() -> Vec<Bomb> {
    let n = 100_000;
    vec![
        ("( x 10^5", "(".repeat(n).into_bytes(), Kind::TooDeep),
        ("[ x 10^5", "[".repeat(n).into_bytes(), Kind::TooDeep),
        (
            "fields x 10^5",
            format!("Scene({}", "front: (".repeat(n)).into_bytes(),
            Kind::TooDeep,
        ),
        (
            // 12 bytes a level: 5 x 10^4 levels stay under the size limit.
            "fields and lists x 5 x 10^4",
            format!("Scene(lights: [{}", "(position: [".repeat(n / 2)).into_bytes(),
            Kind::TooDeep,
        ),
    ]
}

/// The size bombs of issue 10, case 6 (10⁶ lights on one line, a 50 MB
/// string, a 50 MB file), and inputs just under the limits, whose errors
/// the span scanner must locate and quote briefly.
fn size_bombs() -> Vec<Bomb> {
    let lights = |element: &str, count: usize| {
        let mut text = String::from("Scene(lights: [");
        for _ in 0..count {
            text.push_str(element);
        }
        text.push_str("])");
        text
    };
    vec![
        (
            "10^6 lights on one line",
            lights("(position: (1, 2, 3, 1)), ", 1_000_000).into_bytes(),
            Kind::TooLarge,
        ),
        (
            "10^6 empty lights on one line",
            lights("(),", 1_000_000).into_bytes(),
            Kind::TooLarge,
        ),
        (
            "3 x 10^5 empty lights, under the size limit",
            lights("(),", 300_000).into_bytes(),
            Kind::TooManyElements,
        ),
        (
            "a 50 MB string",
            format!("Scene(dynamic: [\"{}\"])", "a".repeat(50 << 20)).into_bytes(),
            Kind::TooLarge,
        ),
        (
            "a 50 MB file",
            format!("Scene() // {}", "x".repeat(50 << 20)).into_bytes(),
            Kind::TooLarge,
        ),
        (
            "a string just under the size limit",
            format!(
                "Scene(dynamic: [\"{}\"])",
                "a".repeat(spec::MAX_SPEC_BYTES - 100)
            )
            .into_bytes(),
            Kind::UnknownParam,
        ),
        (
            "an unknown field at the end of a long line",
            format!(
                "{}, {}: 1)",
                lights("(position: (1, 2, 3, 1)), ", 30).trim_end_matches(')'),
                "x".repeat(spec::MAX_SPEC_BYTES - 2000)
            )
            .into_bytes(),
            Kind::UnknownField,
        ),
        (
            "2 x 10^4 lights on one line, under the size limit",
            lights("(position: (1, 2, 3, 1)), ", 20_000).into_bytes(),
            Kind::TooManyLights,
        ),
    ]
}

/// Each bomb is refused by its own kind, with a message under 4 KB, one
/// `error:` prefix and, where it is located, an excerpt of at most
/// `EXCERPT_CHARS` characters. (Time and memory are measured by
/// `fuzz/bombs.sh`, not asserted: `docs/spec-format.md`, "Limits".)
fn refused_briefly(bombs: Vec<Bomb>) {
    for (name, bytes, kind) in bombs {
        let err = spec::parse(&bytes, "bomb.ron").expect_err(name);
        let rendered = err.to_string();
        assert_eq!(err.kind(), kind, "{name}:\n{rendered}");
        assert!(rendered.len() < 4096, "{name}: {} bytes", rendered.len());
        assert_eq!(rendered.matches("error:").count(), 1, "{name}");
        if kind != Kind::TooLarge {
            assert!(located(&err).is_some(), "{name}:\n{rendered}");
            // The quoted line is an excerpt of at most EXCERPT_CHARS characters (and the `…`s).
            let quoted = rendered.lines().nth(3).unwrap_or_default();
            let excerpt = quoted.split_once(" | ").map_or("", |(_, line)| line);
            assert!(
                excerpt.chars().count() <= spec::EXCERPT_CHARS + 2,
                "{name}: {quoted}"
            );
        }
    }
}

/// Issue 10, case 5: nesting 10⁵ deep took seconds and gigabytes, then
/// aborted. It is refused at the 33rd level (`MAX_DEPTH`), located there,
/// by a prescan that keeps nothing per level.
#[test]
fn issue_10_case_5_nesting_bombs_are_refused_at_the_depth_limit() {
    let bombs = nesting_bombs();
    for (name, bytes, _) in &bombs {
        let err = spec::parse(bytes, "bomb.ron").expect_err(name);
        // The 33rd bracket is where the error points.
        let at = err
            .column()
            .unwrap_or_else(|| panic!("{name}: not located: {err}"));
        let opened = bytes[..at]
            .iter()
            .filter(|&&b| b == b'(' || b == b'[')
            .count();
        assert_eq!(opened, spec::MAX_DEPTH + 1, "{name}: {err}");
    }
    refused_briefly(bombs);
}

/// Issue 10, case 6: a one-line spec of 10⁶ lights gave a 64 MB message and
/// a 50 MB `dynamic` name a 157 MB one. Each is refused by the size limit,
/// and an error in a long line just under the limits quotes an excerpt.
#[test]
fn issue_10_case_6_messages_stay_short() {
    refused_briefly(size_bombs());
}

/// Issue 10, case 2: the constants that overflowed the folder, so that
/// the WGSL held a constant expression naga's WGSL front end refuses
/// ("Float literal is infinite"), are refused by the spec check, with a
/// span on the field and the range allowed.
#[test]
fn issue_10_case_2_overflowing_constants_are_refused_with_a_span() {
    for (text, kind, field, column, allowed) in [
        (
            "Scene(lights: [(position: (1, 0, 0, 1e-45))])",
            Kind::PointOutOfRange,
            "lights[0].position",
            27,
            "w = 0 for a light at infinity",
        ),
        (
            "Scene(front: (diffuse: (3e38, 0, 0, 1)), lights: [(diffuse: (2, 2, 2, 1))])",
            Kind::OutOfRange,
            "front.diffuse[0]",
            25,
            "-1024 to 1024",
        ),
        (
            "Scene(front: (emission: (3.4e38, 0, 0, 1), ambient: (1, 0, 0, 1)), scene_ambient: (1, 0, 0, 1))",
            Kind::OutOfRange,
            "front.emission[0]",
            26,
            "-1024 to 1024",
        ),
        (
            "Scene(lights: [(position: (3e38, 0, 0, 1))])",
            Kind::OutOfRange,
            "lights[0].position[0]",
            28,
            "2^126",
        ),
    ] {
        let err = spec::parse(text.as_bytes(), "case2.ron").expect_err(text);
        assert_eq!(err.kind(), kind, "{text}: {err}");
        assert_eq!(err.field(), Some(field), "{text}: {err}");
        assert_eq!(located(&err), Some((1, column)), "{text}: {err}");
        assert!(err.to_string().contains(allowed), "{text}: {err}");
    }
}

/// Issue 10, case 3: `f32::MAX` as a colour passed the spec check and
/// failed the IR verifier, an internal compiler error. The check and the
/// verifier now share `ir::fits`, and the value range keeps it out of the
/// IR: it is the user's spanned error, for a colour as for every number.
#[test]
fn issue_10_case_3_f32_max_is_the_users_error_not_an_internal_one() {
    for (text, field) in [
        (
            "Scene(scene_ambient: (3.4028235e38, 0, 0, 1))",
            "scene_ambient[0]",
        ),
        (
            "Scene(lights: [(position: (3.4028235e38, 0, 0, 0))])",
            "lights[0].position[0]",
        ),
        (
            "Scene(lights: [(constant_attenuation: 3.4028235e38)])",
            "lights[0].constant_attenuation",
        ),
        (
            "Scene(fog: (mode: Exp, density: 3.4028235e38))",
            "fog.density",
        ),
        (
            "Scene(model_view: ((3.4028235e38, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)))",
            "model_view[0][0]",
        ),
    ] {
        let err = spec::parse(text.as_bytes(), "case3.ron").expect_err(text);
        assert_eq!(err.kind(), Kind::OutOfRange, "{text}: {err}");
        assert_eq!(err.field(), Some(field), "{text}: {err}");
        assert!(located(&err).is_some(), "{text}: {err}");
        assert!(!err.to_string().contains("internal"), "{text}: {err}");
    }
}

/// A file over the limit is refused by `load` without being read whole,
/// and `read` stops one byte past the limit.
#[test]
fn issue_10_case_5_load_and_read_refuse_a_large_input() {
    let path = std::env::temp_dir().join(format!("lightc-large-{}.ron", std::process::id()));
    std::fs::write(&path, vec![b' '; spec::MAX_SPEC_BYTES + 1]).unwrap();
    let err = spec::load(&path).expect_err("too large");
    assert_eq!(err.kind(), Kind::TooLarge);
    assert!(
        err.message()
            .contains(&(spec::MAX_SPEC_BYTES + 1).to_string()),
        "{err}"
    );
    std::fs::remove_file(&path).unwrap();
    let endless = std::io::repeat(b' ');
    let err = spec::read(endless, "<stdin>").expect_err("too large");
    assert_eq!(err.kind(), Kind::TooLarge);
    let ok = spec::read(&b"Scene()"[..], "<stdin>").expect("a small spec");
    assert_eq!(ok, lightc::Scene::default());
}

/// Issue 10, case 7: "did you mean" for fields, variants and `dynamic`
/// paths, reasons for the names that cannot be parameters, and one
/// `error:` prefix in every rendering, `Debug` included.
#[test]
fn issue_10_case_7_suggestions_and_reasons() {
    let help = |text: &str| {
        let err = spec::parse(text.as_bytes(), "s.ron").expect_err(text);
        (err.help().map(str::to_owned), err.message().to_owned())
    };
    for (text, suggestion) in [
        ("Scene(front: (shinyness: 1))", "shininess"),
        ("Scene(lights: [(positon: (0, 0, 1, 0))])", "position"),
        ("Scene(shading: PerFragmnet)", "PerFragment"),
        ("Scene(model: blinnphong)", "BlinnPhong"),
        ("Scene(fog: (mode: Lineer))", "Linear"),
        (
            "Scene(lights: [()], dynamic: [\"lights[0].positon\"])",
            "lights[0].position",
        ),
        ("Scene(dynamic: [\"frnot.diffuse\"])", "front.diffuse"),
        ("Scene(dynamic: [\"scene_ambiant\"])", "scene_ambient"),
        ("Scene(scene_ambeint: (0, 0, 0, 1))", "scene_ambient"),
    ] {
        assert_eq!(
            help(text).0,
            Some(format!("did you mean `{suggestion}`?")),
            "{text}"
        );
    }
    // Nothing close, or two names as close: no guess.
    assert_eq!(help("Scene(fog: (mode: Exp3))").0, None);
    assert_eq!(help("Scene(front: (colour: (1, 1, 1, 1)))").0, None);
    // A light the scene lacks is not a misspelling.
    assert_eq!(
        help("Scene(lights: [()], dynamic: [\"lights[3].position\"])").0,
        None
    );
    for (path, reason) in [
        ("model_view", "always uniforms"),
        ("projection", "always uniforms"),
        ("fog.density", "fog is compile-time only"),
        ("fog", "fog is compile-time only"),
        ("textures.diffuse", "compile-time only"),
        ("shading", "fixed at compile time"),
        ("lights[0].shape", "shape is compile-time only"),
    ] {
        let (_, message) = help(&format!("Scene(lights: [()], dynamic: [\"{path}\"])"));
        assert!(message.contains(reason), "{path}: {message}");
    }
    let err = spec::parse(b"Scene(front: (shinyness: 1))", "s.ron").unwrap_err();
    let debug = format!("{err:?}");
    assert!(!debug.starts_with("error:"), "{debug}");
    assert_eq!(format!("Error: {debug}").matches("rror:").count(), 1);
    let compile_error = lightc::Error::from(err);
    assert_eq!(format!("{compile_error:?}").matches("error:").count(), 0);
}
