//! The uniform block's layout, checked against naga's own layouter for
//! the emitted module, so `docs/abi.md`, `uniform_bytes` and the shaders
//! can never drift apart.

use lightc::abi;
use lightc::{Options, Scene};

fn check_against_naga(name: &str, compiled: &lightc::Compiled) {
    let lowered = compiled.lowered();
    let module = &lowered.module;
    let mut layouter = naga::proc::Layouter::default();
    layouter
        .update(module.to_ctx())
        .expect("naga lays the module out");
    let (_, var) = module
        .global_variables
        .iter()
        .find(|(_, v)| v.name.as_deref() == Some(abi::TRANSFORMS_VAR))
        .expect("the uniform block is declared");
    let naga::TypeInner::Struct { ref members, span } = module.types[var.ty].inner else {
        panic!("{name}: the uniform block is not a struct");
    };
    let ours = compiled.uniform_layout();
    assert_eq!(span, ours.size, "{name}: block size");
    assert_eq!(members.len(), ours.members.len(), "{name}: member count");
    let mut end = 0;
    for (theirs, ours) in members.iter().zip(&ours.members) {
        assert_eq!(theirs.name.as_deref(), Some(ours.name.as_str()), "{name}");
        assert_eq!(
            theirs.offset, ours.offset,
            "{name}: offset of {}",
            ours.name
        );
        let layout = layouter[theirs.ty];
        assert_eq!(layout.size, ours.size, "{name}: size of {}", ours.name);
        assert_eq!(
            ours.offset % layout.alignment.round_up(1),
            0,
            "{name}: {} misaligned",
            ours.name
        );
        assert!(ours.offset >= end, "{name}: {} overlaps", ours.name);
        end = ours.offset + ours.size;
    }
    assert!(end <= ours.size);
    // The bytes are as long as the block.
    assert_eq!(
        compiled.uniform_bytes(&compiled.default_uniforms()).len(),
        ours.size as usize
    );
}

#[test]
fn layout_matches_naga_for_every_spec_and_every_parameter() {
    for path in lightc_tests::spec_paths() {
        let scene = lightc::spec::load(&path).unwrap();
        let name = path.display().to_string();
        check_against_naga(
            &name,
            &lightc_tests::compile(&scene, &Options::default()).unwrap(),
        );
        let dynamic = Scene {
            dynamic: lightc_tests::random::all_params(&scene),
            ..scene.clone()
        };
        check_against_naga(
            &format!("{name}, all dynamic"),
            &lightc_tests::compile(&dynamic, &Options::default()).unwrap(),
        );
    }
}

#[test]
fn the_documented_example() {
    // docs/abi.md, "Runtime parameters".
    let path = lightc_tests::workspace_root().join("specs/animated_lights.ron");
    let compiled = lightc::compile_file(&path, &Options::default()).unwrap();
    let table: Vec<(&str, u32)> = compiled
        .uniform_layout()
        .members
        .iter()
        .map(|m| (m.name.as_str(), m.offset))
        .collect();
    assert_eq!(
        table,
        [
            ("model_view", 0),
            ("projection", 64),
            ("normal_matrix", 128),
            ("lights_0_position", 176),
            ("lights_0_diffuse", 192),
            ("lights_1_position", 208),
            ("lights_1_diffuse", 224),
        ]
    );
    assert_eq!(compiled.uniform_layout().size, 240);
}

#[test]
fn scalars_pack_after_a_vec3() {
    // spot_direction (vec3, 12 bytes) then spot_exponent (f32) share 16 bytes.
    let scene = lightc::spec::parse(
        br#"Scene(lights: [(spot_cutoff: 30)], dynamic: ["lights[0].spot_direction", "lights[0].spot_exponent"])"#,
        "inline.ron",
    )
    .unwrap();
    let compiled = lightc_tests::compile(&scene, &Options::default()).unwrap();
    let members = &compiled.uniform_layout().members;
    assert_eq!((members[3].offset, members[3].size), (176, 12));
    assert_eq!((members[4].offset, members[4].size), (188, 4));
    assert_eq!(compiled.uniform_layout().size, 192);
    check_against_naga("inline", &compiled);
}

#[test]
fn uniform_bytes_put_each_value_at_its_offset() {
    let path = lightc_tests::workspace_root().join("specs/animated_lights.ron");
    let compiled = lightc::compile_file(&path, &Options::default()).unwrap();
    let bytes = compiled.uniform_bytes(&compiled.default_uniforms());
    let f = |offset: usize| f32::from_le_bytes(bytes[offset..offset + 4].try_into().unwrap());
    // Identity model-view, projection and normal matrix.
    assert_eq!((f(0), f(4), f(20), f(60)), (1.0, 0.0, 1.0, 1.0));
    assert_eq!(
        (f(128), f(144 + 4), f(160 + 8), f(140)),
        (1.0, 1.0, 1.0, 0.0)
    );
    // lights[0].position = (2, 2, 3, 1), lights[1].diffuse = (0.3, 0.5, 1, 1).
    assert_eq!([f(176), f(180), f(184), f(188)], [2.0, 2.0, 3.0, 1.0]);
    assert_eq!([f(224), f(228), f(232), f(236)], [0.3, 0.5, 1.0, 1.0]);
}
