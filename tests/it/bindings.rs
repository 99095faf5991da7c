//! Typed Rust bindings (`lightc::bindings`, `lightc::build`).
//!
//! `tests/build.rs` generates a module for every spec and for an
//! all-dynamic variant of each, so this binary compiles all of them. Each
//! lays its uniform struct out as naga lays out the shader's block, holds
//! the spec's values byte for byte, and is the same text on every run. The
//! build-script API writes only where it is told and only what changed,
//! tells cargo what to watch, and fails on a bad spec with the CLI's message.

use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use glam::{Vec3, Vec4};
use lightc::bindings::{BindingsOptions, Target};
use lightc::build::{BuildError, Builder};
use lightc::spec::{LightField, MaterialField, Param, Side};
use lightc::{Compiled, Options, Scene};

/// One generated module, as `tests/build.rs` lists it.
pub struct Module {
    /// The module's name: the spec's stem, or `STEM_all_dynamic`.
    pub name: &'static str,
    /// The spec's file name in `specs/`.
    pub spec: &'static str,
    /// Whether every parameter is dynamic.
    pub all_dynamic: bool,
    /// The module's `WGSL`.
    pub wgsl: &'static str,
    /// The module's `Uniforms::MEMBERS`: name, offset and size of each field.
    pub members: fn() -> Vec<(&'static str, usize, usize)>,
    /// `size_of::<Uniforms>()`.
    pub size: usize,
    /// `Uniforms::new().as_bytes()`.
    pub new: fn() -> Vec<u8>,
}

/// `VERTEX_STRIDE`, and each of `VERTEX_ATTRIBUTES`' location and offset.
pub type VertexItems = (u64, Vec<(u32, u64)>);

/// One module generated under a random ABI with its wgpu items, as
/// `tests/build.rs` lists it: what its items say, and what lightc's
/// interface says they should.
pub struct AbiModule {
    /// The module's name: `STEM_whole_abi` or `STEM_module_abi`.
    pub name: &'static str,
    /// The spec's file name in `specs/`.
    pub spec: &'static str,
    /// Whether it is the module form.
    pub module_form: bool,
    /// The module's `WGSL`.
    pub wgsl: &'static str,
    /// What lightc wrote for the same scene when the build ran.
    pub lightc_wgsl: &'static str,
    /// Each group's `*bind_group_layout_entries()` bindings, as the module says.
    pub groups: fn() -> Vec<(u32, Vec<u32>)>,
    /// Each group's resources' bindings, as the interface says.
    pub expected_groups: &'static [(u32, &'static [u32])],
    /// `VERTEX_STRIDE` and each of `VERTEX_ATTRIBUTES`' location and offset.
    pub vertex: fn() -> Option<VertexItems>,
    /// The position's and normal's locations and offsets, as the interface says.
    pub expected_vertex: &'static [(u32, u64)],
}

#[allow(
    dead_code,
    reason = "each module's items are used by some tests, not all"
)]
mod generated {
    use super::{AbiModule, Module};
    include!(concat!(env!("OUT_DIR"), "/bindings_index.rs"));
}

/// Modules included as `docs/bindings.md` shows (`mod scene {
/// include!(...) }`), with no `#[allow]` of the includer's, whole and as a
/// module, with the wgpu items: the generated `#[allow(dead_code)]` and
/// `#[allow(unused_imports)]` must hold, or this binary does not build
/// (the `deny`s), as an application that uses a few items must get no
/// warnings.
#[deny(dead_code, unused_imports)]
mod as_documented {
    pub mod whole {
        include!(concat!(env!("OUT_DIR"), "/gl_defaults_whole_abi.rs"));
    }
    pub mod module {
        include!(concat!(env!("OUT_DIR"), "/textured_module_abi.rs"));
    }
}

#[test]
fn modules_included_as_documented_need_no_allow() {
    assert!(as_documented::whole::WGSL.contains("fn "));
    assert!(as_documented::module::WGSL.contains("fn "));
}

/// The wgpu items of every module generated under a random ABI compile
/// (this binary holds them) and say what lightc's interface says: each
/// group's entries at the chosen bindings, the attributes at the chosen
/// locations and offsets; their `WGSL` is what lightc compiles.
#[test]
fn modules_under_random_abis_bind_what_the_interface_says() {
    assert_eq!(
        generated::WITH_ABI.len(),
        2 * lightc_tests::spec_paths().len()
    );
    for module in generated::WITH_ABI {
        assert_eq!(module.wgsl, module.lightc_wgsl, "{}", module.name);
        let expected: Vec<(u32, Vec<u32>)> = module
            .expected_groups
            .iter()
            .map(|(g, b)| (*g, b.to_vec()))
            .collect();
        assert_eq!(
            (module.groups)(),
            expected,
            "{} ({})",
            module.name,
            module.spec
        );
        match (module.vertex)() {
            Some((stride, attributes)) => {
                assert!(!module.module_form);
                assert_eq!(attributes, module.expected_vertex, "{}", module.name);
                let last = module.expected_vertex.last().map_or(0, |a| a.1);
                assert!(stride > last, "{}", module.name);
            }
            None => assert!(module.module_form, "{}", module.name),
        }
    }
}

fn scene_of(module: &Module) -> Scene {
    let path = lightc_tests::workspace_root()
        .join("specs")
        .join(module.spec);
    let scene = lightc::spec::load(&path).unwrap();
    if module.all_dynamic {
        Scene {
            dynamic: lightc_tests::random::all_params(&scene),
            ..scene
        }
    } else {
        scene
    }
}

fn compile(scene: &Scene) -> Compiled {
    lightc_tests::compile(scene, &Options::default()).unwrap()
}

#[test]
fn every_spec_and_variant_is_generated() {
    let specs = lightc_tests::spec_paths();
    assert_eq!(generated::ALL.len(), 2 * specs.len());
    for path in specs {
        let name = path.file_name().unwrap().to_str().unwrap();
        assert_eq!(
            generated::ALL.iter().filter(|m| m.spec == name).count(),
            2,
            "{name}"
        );
    }
}

/// rustc's layout of each generated struct (`offset_of!`, `size_of`)
/// against naga's layouter on the module's own WGSL.
#[test]
fn every_uniform_struct_is_laid_out_as_naga_lays_out_the_block() {
    for module in generated::ALL {
        let name = module.name;
        let parsed = naga::front::wgsl::parse_str(module.wgsl).unwrap();
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(parsed.to_ctx()).unwrap();
        let (_, ty) = parsed
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some("Transforms"))
            .unwrap_or_else(|| panic!("{name}: no Transforms"));
        let naga::TypeInner::Struct { members, span } = &ty.inner else {
            panic!("{name}: Transforms is not a struct");
        };
        assert_eq!(*span as usize, module.size, "{name}: size");
        let ours = (module.members)();
        assert_eq!(members.len(), ours.len(), "{name}: members");
        for (theirs, &(field, offset, size)) in members.iter().zip(&ours) {
            assert_eq!(theirs.name.as_deref(), Some(field), "{name}");
            assert_eq!(theirs.offset as usize, offset, "{name}: offset of {field}");
            assert_eq!(
                layouter[theirs.ty].size as usize, size,
                "{name}: size of {field}"
            );
        }
    }
}

#[test]
fn every_module_holds_the_specs_shader_and_values() {
    for module in generated::ALL {
        let compiled = compile(&scene_of(module));
        assert_eq!(module.wgsl, compiled.wgsl().unwrap(), "{}", module.name);
        assert_eq!(
            (module.new)(),
            compiled.uniform_bytes(&compiled.default_uniforms()),
            "{}: Uniforms::new()",
            module.name
        );
    }
}

/// The options `tests/build.rs` generates with.
fn build_options(module: &Module) -> BindingsOptions {
    BindingsOptions {
        wgpu: false,
        targets: vec![Target::Wgsl],
        source_name: (!module.all_dynamic).then(|| module.spec.to_owned()),
    }
}

#[test]
fn generation_is_deterministic_and_is_what_the_build_wrote() {
    let root = lightc_tests::workspace_root();
    let root = root.to_str().unwrap();
    for module in generated::ALL {
        let compiled = compile(&scene_of(module));
        let text = lightc::bindings::rust_module(&compiled, &build_options(module)).unwrap();
        assert_eq!(
            text,
            lightc::bindings::rust_module(&compiled, &build_options(module)).unwrap(),
            "{}",
            module.name
        );
        let written =
            std::fs::read_to_string(Path::new(env!("OUT_DIR")).join(format!("{}.rs", module.name)))
                .unwrap();
        assert_eq!(text, written, "{}", module.name);

        // The default embeds WGSL alone: what a wgpu program uses.
        assert_eq!(BindingsOptions::default().targets, [Target::Wgsl]);
        let mut full = BindingsOptions {
            source_name: Some(module.spec.into()),
            targets: Target::DEFAULT.to_vec(),
            ..BindingsOptions::default()
        };
        let half = compiled.scene().accuracy == lightc::Accuracy::Half;
        if half {
            // The default targets include GLSL, which the Half tier refuses
            // with its own error; without GLSL the module is complete.
            let error = lightc::bindings::rust_module(&compiled, &full).unwrap_err();
            assert!(error.to_string().contains("`Half`"), "{error}");
            full.targets
                .retain(|t| !matches!(t, lightc::bindings::Target::Glsl(_)));
        }
        let a = lightc::bindings::rust_module(&compiled, &full).unwrap();
        assert_eq!(a, lightc::bindings::rust_module(&compiled, &full).unwrap());
        assert!(a.starts_with("// Generated by lightc "), "{}", module.name);
        assert!(!a.contains(root), "{}: holds a path", module.name);
        for item in [
            "pub const WGSL: &str",
            "pub const SPIRV: &[u32]",
            "pub const GLSL_330_VERTEX: &str",
            "pub const GLSL_330_FRAGMENT: &str",
            "pub const fn vertex_buffer_layout()",
            "pub const fn bind_group_layout_entries()",
            "pub fn create_shader_module(device: &wgpu::Device) -> wgpu::ShaderModule",
            "pub fn create_bind_group_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout",
            "pub fn create_bind_group(\n    device: &wgpu::Device,\n    uniforms: &wgpu::Buffer,\n",
            "pub fn create_pipeline_layout(device: &wgpu::Device) -> wgpu::PipelineLayout",
            "pub fn vertex_state(module: &wgpu::ShaderModule) -> wgpu::VertexState<'_>",
            "pub fn fragment_state<'a>(",
            "pub fn create_uniform_buffer(device: &wgpu::Device) -> wgpu::Buffer",
            "#[allow(dead_code, reason = \"a program uses some of these items, not all\")]\nmod generated {\n",
        ] {
            if half && item.contains("GLSL") {
                assert!(!a.contains(item), "{}: {item}", module.name);
                continue;
            }
            assert!(a.contains(item), "{}: no {item}", module.name);
        }
    }
}

/// The index of `param` in the block's parameters.
fn index(compiled: &Compiled, param: Param) -> usize {
    compiled.params().iter().position(|&p| p == param).unwrap()
}

#[test]
fn setters_check_the_specs_ranges() {
    use generated::gl_defaults_all_dynamic::Uniforms;
    let mut u = Uniforms::new();
    let before = u;
    for (degrees, cos) in [(0.0, 1.0), (60.0, 0.5), (90.0, 0.0), (180.0, -1.0)] {
        u.set_lights_0_spot_cutoff(degrees).unwrap();
        assert_eq!(u.lights_0_spot_cutoff_cos(), cos, "cos({degrees}°)");
        assert_eq!(
            f64::from(cos),
            lightc::spec::cos_degrees(f64::from(degrees))
        );
    }
    u.set_lights_0_spot_cutoff(30.0).unwrap();
    assert_eq!(
        u.lights_0_spot_cutoff_cos(),
        lightc::spec::cos_degrees(30.0) as f32
    );
    let mut u = before;
    let e = u.set_lights_0_spot_cutoff(95.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "lights[0].spot_cutoff is 95, out of range (allowed: 0 to 90 inclusive, or exactly 180 (no spotlight))"
    );
    for bad in [-1.0, 90.5, 179.0, 181.0, f32::NAN, f32::INFINITY] {
        assert!(u.set_lights_0_spot_cutoff(bad).is_err(), "{bad}");
    }
    for bad in [-0.5, 128.5, f32::NAN, f32::INFINITY] {
        assert!(u.set_front_shininess(bad).is_err(), "shininess {bad}");
        assert!(u.set_lights_0_spot_exponent(bad).is_err(), "exponent {bad}");
    }
    let e = u.set_front_shininess(129.0).unwrap_err();
    assert_eq!((e.field, e.value), ("front.shininess", 129.0));
    assert_eq!(e.allowed, "0 to 128 inclusive");
    for bad in [-1e-30, f32::NAN, f32::INFINITY] {
        assert!(u.set_lights_0_constant_attenuation(bad).is_err(), "{bad}");
        assert!(u.set_lights_0_linear_attenuation(bad).is_err(), "{bad}");
        assert!(u.set_lights_0_quadratic_attenuation(bad).is_err(), "{bad}");
    }
    assert!(
        u.set_scene_ambient(Vec4::new(0.0, f32::NAN, 0.0, 1.0))
            .is_err()
    );
    assert!(u.set_lights_0_position(Vec4::splat(f32::INFINITY)).is_err());
    let e = u
        .set_lights_0_spot_direction(Vec3::new(0.0, 0.0, f32::NEG_INFINITY))
        .unwrap_err();
    assert_eq!(e.field, "lights[0].spot_direction");
    assert_eq!(u, before, "a refused value changes nothing");
    // The edges of each range are accepted.
    u.set_front_shininess(0.0).unwrap();
    u.set_front_shininess(128.0).unwrap();
    u.set_lights_0_spot_exponent(128.0).unwrap();
    u.set_lights_0_quadratic_attenuation(0.0).unwrap();
    u.set_lights_0_position(Vec4::new(0.0, 0.0, 0.0, 0.0))
        .unwrap();
}

/// After the same calls, the generated struct holds the bytes lightc's own
/// `uniform_bytes` writes.
#[test]
fn setters_write_what_lightc_writes() {
    use generated::two_sided_all_dynamic::Uniforms;
    let module = generated::ALL
        .iter()
        .find(|m| m.name == "two_sided_all_dynamic")
        .unwrap();
    let compiled = compile(&scene_of(module));
    let mut theirs = compiled.default_uniforms();
    let mut ours = Uniforms::new();

    let model_view = glam::Mat4::from_scale_rotation_translation(
        Vec3::new(1.0, 2.0, 0.5),
        glam::Quat::from_rotation_z(0.3),
        Vec3::new(0.0, 1.0, -4.0),
    );
    theirs.set_model_view(model_view.as_dmat4().to_cols_array_2d());
    ours.set_model_view(model_view).unwrap();
    let projection = glam::camera::rh::proj::directx::perspective(0.9, 1.25, 0.5, 20.0);
    theirs.projection = projection.as_dmat4().to_cols_array_2d();
    ours.set_projection(projection);
    let normal = glam::Mat3::from_mat4(model_view).inverse().transpose();
    assert!(ours.normal_matrix().abs_diff_eq(normal, 1e-6));

    let mut set = |param: Param, value: [f64; 4]| {
        theirs.params[index(&compiled, param)] = value;
    };
    set(Param::SceneAmbient, [0.1, 0.2, 0.3, 1.0]);
    set(
        Param::Material(Side::Back, MaterialField::Diffuse),
        [0.5, 0.25, 0.125, 0.75],
    );
    set(
        Param::Material(Side::Front, MaterialField::Shininess),
        [12.5, 0.0, 0.0, 0.0],
    );
    set(
        Param::Light(0, LightField::SpotDirection),
        [0.0, -1.0, -1.0, 0.0],
    );
    set(
        Param::Light(0, LightField::SpotCutoff),
        [0.5, 0.0, 0.0, 0.0],
    );
    set(
        Param::Light(0, LightField::QuadraticAttenuation),
        [0.25, 0.0, 0.0, 0.0],
    );
    ours.set_scene_ambient(Vec4::new(0.1, 0.2, 0.3, 1.0))
        .unwrap();
    ours.set_back_diffuse(Vec4::new(0.5, 0.25, 0.125, 0.75))
        .unwrap();
    ours.set_front_shininess(12.5).unwrap();
    ours.set_lights_0_spot_direction(Vec3::new(0.0, -1.0, -1.0))
        .unwrap();
    ours.set_lights_0_spot_cutoff(60.0).unwrap();
    ours.set_lights_0_quadratic_attenuation(0.25).unwrap();
    assert_eq!(ours.as_bytes(), compiled.uniform_bytes(&theirs));
}

/// A fresh scratch directory under cargo's per-target temporary folder.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("lightc-bindings-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every file under `dir`, relative to it, sorted.
fn files(dir: &Path) -> Vec<PathBuf> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                out.push(path.strip_prefix(base).unwrap().to_path_buf());
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

#[test]
fn a_bad_spec_fails_with_the_clis_message_and_writes_nothing() {
    let path = lightc_tests::workspace_root().join("tests/in/errors/spot_cutoff.ron");
    let dir = scratch("bad");
    let out = dir.join("out");
    let error = Builder::new()
        .spec(lightc_tests::workspace_root().join("specs/gl_defaults.ron"))
        .spec(&path)
        .out_dir(&out)
        .cargo_directives(false)
        .generate()
        .unwrap_err();
    let expected = lightc::spec::load(&path).unwrap_err().to_string();
    assert!(expected.contains("^^^^"), "{expected}");
    assert!(matches!(error, BuildError::Spec(_)));
    assert_eq!(error.to_string(), expected);
    // A build script that returns the error from main prints `Error: ` and
    // its Debug: the same message with one prefix (issue 10, case 7: it
    // was `Error: error:`).
    let debug = format!("{error:?}");
    assert_eq!(Some(debug.as_str()), expected.strip_prefix("error: "));
    assert_eq!(format!("Error: {debug}").matches("rror: ").count(), 1);
    assert_eq!(files(&dir), Vec::<PathBuf>::new(), "nothing is written");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_builder_watches_the_maps_image_files() {
    // tiles.ron reads two PNGs beside it: a build script reruns when
    // either changes, as when the spec does.
    let dir = scratch("images");
    let spec = lightc_tests::workspace_root().join("specs/tiles.ron");
    let generated = Builder::new()
        .spec(&spec)
        .out_dir(&dir)
        .cargo_directives(false)
        .generate()
        .unwrap();
    let maps = lightc_tests::workspace_root().join("specs/maps");
    assert_eq!(
        generated.rerun_if_changed,
        vec![
            spec.clone(),
            maps.join("tiles_diffuse.png"),
            maps.join("tiles_normal.png")
        ]
    );
    let text = std::fs::read_to_string(generated.path("tiles").unwrap()).unwrap();
    assert!(text.contains("pub const DIFFUSE_MAP_FORMAT_NAME: &str = \"Rgba8UnormSrgb\";"));
    assert!(text.contains("pub const DIFFUSE_MAP_MIP_LEVELS: u32 = 8;"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_builder_writes_only_into_its_out_dir_and_only_what_changed() {
    let dir = scratch("good");
    let specs = lightc_tests::workspace_root().join("specs");
    std::fs::create_dir_all(dir.join("in")).unwrap();
    let a = dir.join("in/animated.ron");
    let b = dir.join("in/spot.ron");
    std::fs::copy(specs.join("animated_lights.ron"), &a).unwrap();
    std::fs::copy(specs.join("spotlight.ron"), &b).unwrap();
    let out = dir.join("out");
    let builder = Builder::new()
        .spec(&a)
        .spec_as(&b, "other")
        .out_dir(&out)
        .cargo_directives(false);

    let first = builder.generate().unwrap();
    assert_eq!(first.rerun_if_changed, vec![a.clone(), b.clone()]);
    assert_eq!(
        files(&dir),
        [
            "in/animated.ron",
            "in/spot.ron",
            "out/animated.rs",
            "out/other.rs"
        ]
        .map(PathBuf::from)
    );
    assert!(first.modules.iter().all(|m| m.written));
    assert_eq!(first.path("other"), Some(out.join("other.rs").as_path()));
    for (spec, module) in [(&a, "animated"), (&b, "other")] {
        let compiled = lightc::compile_file(spec, &Options::default()).unwrap();
        let options = BindingsOptions {
            source_name: Some(spec.file_name().unwrap().to_str().unwrap().into()),
            ..BindingsOptions::default()
        };
        assert_eq!(
            std::fs::read_to_string(out.join(format!("{module}.rs"))).unwrap(),
            lightc::bindings::rust_module(&compiled, &options).unwrap()
        );
    }

    // A second run writes nothing: same bytes, mtimes untouched.
    let long_ago = SystemTime::UNIX_EPOCH + Duration::from_secs(1_000_000_000);
    let snapshot = |name: &str| {
        let path = out.join(name);
        (
            std::fs::read(&path).unwrap(),
            path.metadata().unwrap().modified().unwrap(),
        )
    };
    for name in ["animated.rs", "other.rs"] {
        let file = std::fs::File::options()
            .write(true)
            .open(out.join(name))
            .unwrap();
        file.set_modified(long_ago).unwrap();
    }
    let before = [snapshot("animated.rs"), snapshot("other.rs")];
    let second = builder.generate().unwrap();
    assert!(second.modules.iter().all(|m| !m.written));
    assert_eq!([snapshot("animated.rs"), snapshot("other.rs")], before);
    assert_eq!(before[0].1, long_ago);

    // A comment changes nothing; a value rewrites that spec's module only.
    let text = std::fs::read_to_string(&b).unwrap();
    std::fs::write(&b, format!("// A comment.\n{text}")).unwrap();
    let third = builder.generate().unwrap();
    assert!(third.modules.iter().all(|m| !m.written));
    assert!(text.contains("shininess: 48.0"));
    std::fs::write(&b, text.replace("shininess: 48.0", "shininess: 16.0")).unwrap();
    let fourth = builder.generate().unwrap();
    let written: Vec<bool> = fourth.modules.iter().map(|m| m.written).collect();
    assert_eq!(written, [false, true]);
    assert_eq!(snapshot("animated.rs"), before[0]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_output_does_not_depend_on_where_the_project_lives() {
    let here = scratch("here");
    let there = scratch("there/deeper");
    let spec = lightc_tests::workspace_root().join("specs/spotlight.ron");
    let mut texts = Vec::new();
    for dir in [&here, &there] {
        std::fs::copy(&spec, dir.join("scene.ron")).unwrap();
        let generated = Builder::new()
            .spec(dir.join("scene.ron"))
            .out_dir(dir.join("out"))
            .cargo_directives(false)
            .generate()
            .unwrap();
        texts.push(std::fs::read(generated.path("scene").unwrap()).unwrap());
    }
    assert_eq!(texts[0], texts[1]);
    let _ = std::fs::remove_dir_all(&here);
    let _ = std::fs::remove_dir_all(there.parent().unwrap());
}

#[test]
fn module_names_are_file_names_and_unique() {
    let spec = lightc_tests::workspace_root().join("specs/gl_defaults.ron");
    let dir = scratch("names");
    for bad in ["", "a/b", "..", "x.rs", "naïve"] {
        let error = Builder::new()
            .spec_as(&spec, bad)
            .out_dir(&dir)
            .cargo_directives(false)
            .generate()
            .unwrap_err();
        assert!(
            matches!(error, BuildError::BadName { .. }),
            "{bad}: {error}"
        );
    }
    let error = Builder::new()
        .spec(&spec)
        .spec_as(&spec, "gl_defaults")
        .out_dir(&dir)
        .cargo_directives(false)
        .generate()
        .unwrap_err();
    assert!(error.to_string().contains("two specs"), "{error}");
    assert_eq!(files(&dir), Vec::<PathBuf>::new());
    if std::env::var_os("OUT_DIR").is_none() {
        let error = Builder::new().spec(&spec).generate().unwrap_err();
        assert!(matches!(error, BuildError::NoOutDir), "{error}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 10, case 4 (and 7): a build script that asks for GLSL of a `Half` spec gets
/// the user's error with one prefix, not an internal compiler error.
#[test]
fn issue_10_case_4_half_glsl_in_a_build_script_is_the_users_error() {
    let dir = scratch("half-glsl");
    let error = Builder::new()
        .spec(lightc_tests::workspace_root().join("specs/half.ron"))
        .targets(&[lightc::build::Target::Glsl(lightc::GlslVersion::Desktop(
            330,
        ))])
        .out_dir(dir.join("out"))
        .cargo_directives(false)
        .generate()
        .unwrap_err();
    let message = error.to_string();
    assert!(
        message
            .starts_with("error: in `half`: the `Half` accuracy tier cannot be compiled to GLSL"),
        "{message}"
    );
    assert!(!message.contains("internal"), "{message}");
    assert_eq!(format!("Error: {error:?}").matches("rror: ").count(), 1);
    let _ = std::fs::remove_dir_all(&dir);
}
