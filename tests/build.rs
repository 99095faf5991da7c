//! Generates typed bindings with `lightc::build` for every spec in `specs/`
//! and for an all-dynamic variant of each (every parameter a uniform), so
//! that the `it` binary compiles every one of them (`it/bindings.rs`).
//!
//! The modules are generated without the wgpu items and with WGSL only.
//! Each spec also gets two modules under a random ABI (seeded) with the
//! wgpu items, whole and in the module form, so that the wgpu setup
//! compiles for every kind of group, format and name the ABI allows.
//! `OUT_DIR/bindings_index.rs` declares one module per spec and the tables
//! `ALL` and `WITH_ABI` that the tests walk.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use lightc::build::{Builder, Target};

/// The modules generated under a random ABI, in the index: one `pub mod`
/// each and the table `WITH_ABI` of what each one's items say.
fn index_with_abi(index: &mut String, modules: &[(String, String, &str, lightc::Compiled)]) {
    for (name, _, _, _) in modules {
        let _ = writeln!(
            index,
            "/// Bindings for `{name}`, with the wgpu items.\npub mod {name} {{\n    include!(concat!(env!(\"OUT_DIR\"), \"/{name}.rs\"));\n}}\n"
        );
    }
    index.push_str(
        "/// Every module generated under a random ABI.\npub const WITH_ABI: &[AbiModule] = &[\n",
    );
    for (name, stem, form, compiled) in modules {
        let interface = compiled.interface();
        // Each group's `*bind_group_layout_entries`, named as the generator names them.
        let groups: Vec<String> = interface
            .groups()
            .into_iter()
            .map(|g| {
                let kinds: Vec<_> = interface.group(g).map(|r| r.kind).collect();
                let role = if kinds.iter().any(|k| matches!(k, lightc::abi::ResourceKind::Uniforms { .. })) {
                    ""
                } else if kinds.contains(&lightc::abi::ResourceKind::Transforms) {
                    "transforms_"
                } else {
                    "texture_"
                };
                format!("({g}, {name}::{role}bind_group_layout_entries().iter().map(|e| e.binding).collect())")
            })
            .collect();
        let expected_groups: Vec<String> = interface
            .groups()
            .into_iter()
            .map(|g| {
                let bindings: Vec<String> = interface
                    .group(g)
                    .map(|r| r.slot.binding.to_string())
                    .collect();
                format!("({g}, &[{}])", bindings.join(", "))
            })
            .collect();
        let mut offset = 0;
        let expected_vertex: Vec<String> = interface
            .attributes
            .iter()
            .filter(|(k, _)| {
                matches!(
                    k,
                    lightc::abi::AttributeKind::Position | lightc::abi::AttributeKind::Normal
                )
            })
            .map(|(_, a)| {
                let entry = format!("({}, {offset})", a.location);
                offset += u64::from(a.format.size());
                entry
            })
            .collect();
        let vertex = if *form == "whole" {
            format!(
                "Some(({name}::VERTEX_STRIDE, {name}::VERTEX_ATTRIBUTES.iter().map(|a| (a.shader_location, a.offset)).collect()))"
            )
        } else {
            "None".to_owned()
        };
        let _ = writeln!(
            index,
            "    AbiModule {{\n        name: {name:?},\n        spec: \"{stem}.ron\",\n        module_form: {},\n        wgsl: {name}::WGSL,\n        lightc_wgsl: {:?},\n        groups: || vec![{}],\n        expected_groups: &[{}],\n        vertex: || {vertex},\n        expected_vertex: &[{}],\n    }},",
            *form == "module",
            compiled.wgsl().expect("the WGSL is written"),
            groups.join(", "),
            expected_groups.join(", "),
            expected_vertex.join(", ")
        );
    }
    index.push_str("];\n");
}

/// The seeded scenes' helpers, for `all_params` (shared with the tests'
/// library, which a build script cannot depend on).
#[allow(dead_code, reason = "only all_params, abi and Rng are used here")]
#[path = "src/random.rs"]
mod random;

fn main() -> Result<(), lightc::build::BuildError> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf();
    let specs = root.join("specs");
    println!("cargo:rerun-if-changed={}", specs.display());
    println!("cargo:rerun-if-changed=src/random.rs");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&specs)
        .expect("specs/ is readable")
        .map(|entry| entry.expect("specs/ entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "ron"))
        .collect();
    paths.sort();

    let mut builder = Builder::new().targets(&[Target::Wgsl]).wgpu(false);
    let mut modules = Vec::new();
    for path in &paths {
        let stem = path
            .file_stem()
            .expect("a spec has a name")
            .to_string_lossy()
            .into_owned();
        let scene = lightc::spec::load(path)?;
        let dynamic = lightc::Scene {
            dynamic: random::all_params(&scene),
            ..scene
        };
        let all = format!("{stem}_all_dynamic");
        builder = builder.spec_as(path, &stem).scene(&all, dynamic);
        modules.push((stem.clone(), stem.clone(), false));
        modules.push((all, stem, true));
    }
    builder.generate()?;

    // Each spec under a random ABI, whole and as a module, with the wgpu items.
    let mut rng = random::Rng::new(0xb1d_ab11);
    let mut whole = Builder::new().wgpu(true);
    let mut module = Builder::new().wgpu(true).form(lightc::abi::Form::Module);
    let mut with_abi = Vec::new();
    for path in &paths {
        let stem = path
            .file_stem()
            .expect("a spec has a name")
            .to_string_lossy()
            .into_owned();
        let mut scene = lightc::spec::load(path)?;
        if rng.chance(0.5) {
            scene.dynamic = random::all_params(&scene);
        }
        let dense = rng.chance(0.5);
        scene.abi = random::abi(&mut rng, &scene, dense);
        lightc::spec::check(&scene)?;
        for (form, builder) in [("whole", &mut whole), ("module", &mut module)] {
            let name = format!("{stem}_{form}_abi");
            let options = lightc::Options {
                form: if form == "whole" {
                    lightc::abi::Form::Whole
                } else {
                    lightc::abi::Form::Module
                },
                ..lightc::Options::default()
            };
            let compiled = lightc::compile(&scene, &options).map_err(|e| {
                lightc::build::BuildError::Compile {
                    name: name.clone(),
                    source: e,
                }
            })?;
            *builder = std::mem::take(builder).scene(&name, scene.clone());
            with_abi.push((name, stem.clone(), form, compiled));
        }
    }
    whole.generate()?;
    module.generate()?;

    let mut index =
        String::from("// Generated by tests/build.rs: one module per spec and variant.\n\n");
    for (name, _, _) in &modules {
        let _ = writeln!(
            index,
            "/// Bindings for `{name}`.\npub mod {name} {{\n    include!(concat!(env!(\"OUT_DIR\"), \"/{name}.rs\"));\n}}\n"
        );
    }
    index.push_str("/// Every generated module.\npub const ALL: &[Module] = &[\n");
    for (name, stem, all_dynamic) in &modules {
        let _ = writeln!(
            index,
            "    Module {{\n        name: {name:?},\n        spec: \"{stem}.ron\",\n        all_dynamic: {all_dynamic},\n        wgsl: {name}::WGSL,\n        members: || {name}::Uniforms::MEMBERS.iter().map(|m| (m.name, m.offset, m.size)).collect(),\n        size: core::mem::size_of::<{name}::Uniforms>(),\n        new: || {name}::Uniforms::new().as_bytes().to_vec(),\n    }},"
        );
    }
    index.push_str("];\n");
    index_with_abi(&mut index, &with_abi);
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let path = out.join("bindings_index.rs");
    if std::fs::read_to_string(&path).ok().as_deref() != Some(index.as_str()) {
        std::fs::write(&path, index).expect("OUT_DIR is writable");
    }
    Ok(())
}
