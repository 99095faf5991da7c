//! Typed Rust bindings for a compiled scene: the text of a Rust module that
//! a user crate brings in with `include!`.
//!
//! [`rust_module`] is a pure function of the [`Compiled`] scene and the
//! [`BindingsOptions`]: the same input gives the same bytes on every run and
//! every machine (no timestamps, no paths beyond the spec's file name). The
//! module holds, for the scene's uniform block (`docs/abi.md`):
//!
//! - `Uniforms`, `#[repr(C)]` and `bytemuck::Pod`, one field per member of
//!   the block plus explicit `_pad` fields, so that every field sits at its
//!   WGSL uniform-buffer offset (checked at compile time by `const`
//!   assertions in the module itself); `Uniforms::new()` holds the spec's
//!   values; setters take glam types and check the spec's ranges;
//! - the shaders as constants (`WGSL`, `SPIRV`, `GLSL_330_VERTEX`, ...);
//! - the ABI's names, locations and sizes (the scene's `abi` choices), a
//!   `Vertex` type, and (with [`BindingsOptions::wgpu`]) the wgpu setup:
//!   `create_shader_module`, each bind group's layout entries, layout and
//!   `create_*bind_group`, `create_pipeline_layout`, `vertex_state` and
//!   `fragment_state`, `create_uniform_buffer`.
//!
//! For the module form (`Options::form`), `WGSL` is the module's text and
//! the items are those a renderer with its own shaders needs: the
//! functions' names, the uniform block and the bind groups.
//!
//! The items sit in an inner module with `#[allow(dead_code)]`, re-exported,
//! so that a program that uses a few of them gets no warnings.
//!
//! `docs/bindings.md` documents the generated API. The build-script driver
//! is [`crate::build`]; the CLI's `lightc bindings` calls the same function.
//!
//! The fixed text comes from templates (`templates/*.rs.in`, and one-line
//! templates beside their callers), filled by the `{{name}}` substitution of
//! `template.rs`; what varies per scene (a field per member of the block, a
//! setter per runtime parameter, the texels) is a per-item template rendered
//! in a loop. Each file renders one part, in the module's order: the header
//! and the ABI items here, then `shaders.rs`, `uniforms.rs`, `textures.rs`
//! and `wgpu.rs`; `literal.rs` spells values as Rust literals.

mod literal;
mod shaders;
mod template;
mod textures;
mod uniforms;
mod wgpu;

use crate::{Compiled, EmitError, GlslVersion};
use template::render;

const HEADER: &str = include_str!("templates/header.rs.in");
const ABI: &str = include_str!("templates/abi.rs.in");
const ABI_MODULE: &str = include_str!("templates/abi_module.rs.in");
const MODULE_FUNCTION: &str = include_str!("templates/module_function.rs.in");
const UNIFORM_CONSTS: &str = include_str!("templates/uniform_consts.rs.in");
const TRANSFORMS_CONSTS: &str = include_str!("templates/transforms_consts.rs.in");

/// The start of the inner module that holds every item.
const OPEN: &str = "#[allow(dead_code, reason = \"a program uses some of these items, not all\")]\nmod generated {\n";
/// Its end, and the re-export that makes its items the including module's.
const CLOSE: &str = "}\n\n#[allow(unused_imports, reason = \"a program uses some of these items, not all\")]\npub use generated::*;\n";

/// A shader the generated module embeds as a constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// `WGSL: &str`, both entry points.
    Wgsl,
    /// `SPIRV: &[u32]`, both entry points, emitted with the compile
    /// [`Options`](crate::Options)' SPIR-V settings.
    Spirv,
    /// `GLSL_{VERSION}_VERTEX` and `GLSL_{VERSION}_FRAGMENT: &str`, e.g.
    /// `GLSL_330_VERTEX` or `GLSL_300ES_FRAGMENT`.
    Glsl(GlslVersion),
}

impl Target {
    /// WGSL, SPIR-V and GLSL 330: the default set.
    pub const DEFAULT: [Target; 3] = [
        Target::Wgsl,
        Target::Spirv,
        Target::Glsl(GlslVersion::Desktop(330)),
    ];

    /// The default set for a scene of this accuracy tier: [`Target::DEFAULT`],
    /// less GLSL for `Half`, which GLSL cannot express (asking for GLSL
    /// explicitly is still an error that says so).
    pub fn defaults_for(accuracy: crate::Accuracy) -> Vec<Target> {
        Target::DEFAULT
            .into_iter()
            .filter(|t| accuracy != crate::Accuracy::Half || !matches!(t, Target::Glsl(_)))
            .collect()
    }

    /// The default set for generated bindings: WGSL alone for a wgpu user
    /// (`wgpu`), and for the module form, which is WGSL only; otherwise
    /// [`Target::defaults_for`] the tier.
    pub fn defaults(wgpu: bool, form: crate::abi::Form, accuracy: crate::Accuracy) -> Vec<Target> {
        if wgpu || form == crate::abi::Form::Module {
            vec![Target::Wgsl]
        } else {
            Target::defaults_for(accuracy)
        }
    }
}

/// What [`rust_module`] generates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BindingsOptions {
    /// Generate the wgpu items (`create_shader_module`, `vertex_state`,
    /// `create_bind_group`, ...). They name `wgpu::`, so the crate that
    /// includes the module must depend on wgpu 30. On by default.
    pub wgpu: bool,
    /// The shaders to embed, in this order; repeats are ignored. The
    /// default is WGSL alone ([`Target::defaults`]).
    pub targets: Vec<Target>,
    /// The spec's file name for the header comment (`animated_lights.ron`);
    /// never a whole path, so that the output does not depend on where the
    /// project lives.
    pub source_name: Option<String>,
}

impl Default for BindingsOptions {
    fn default() -> Self {
        BindingsOptions {
            wgpu: true,
            targets: vec![Target::Wgsl],
            source_name: None,
        }
    }
}

/// The name of the generated uniform struct.
pub const UNIFORMS_STRUCT: &str = "Uniforms";

/// The Rust source of a module with typed bindings for `compiled`.
///
/// Fails only when a backend does (a lightc bug, reported rather than
/// panicking).
pub fn rust_module(compiled: &Compiled, options: &BindingsOptions) -> Result<String, EmitError> {
    let mut out = header(options);
    out.push_str(OPEN);
    out.push_str(&shaders::shaders(compiled, &options.targets)?);
    out.push_str(&abi_items(compiled));
    if !compiled.uniform_layout().is_empty() {
        out.push_str(&uniforms::uniforms(compiled));
    }
    out.push_str(&textures::textures(compiled));
    if options.wgpu {
        let embeds_wgsl = options.targets.contains(&Target::Wgsl);
        out.push_str(&wgpu::wgpu_items(compiled, embeds_wgsl));
    }
    out.push_str(CLOSE);
    Ok(out)
}

/// The header comment: what generated the module and what it needs.
fn header(options: &BindingsOptions) -> String {
    let from = match &options.source_name {
        Some(name) => format!(" from `{name}`"),
        None => String::new(),
    };
    let needs = if options.wgpu {
        "bytemuck 1 (feature \"derive\"), glam 0.34 and wgpu 30"
    } else {
        "bytemuck 1 (feature \"derive\") and glam 0.34"
    };
    render(
        HEADER,
        &[
            ("version", env!("CARGO_PKG_VERSION")),
            ("from", &from),
            ("needs", needs),
        ],
    )
}

/// The ABI's names, locations and sizes (`docs/abi.md`), and `Vertex`;
/// for the module form, its functions' names and the block's constants.
fn abi_items(compiled: &Compiled) -> String {
    let interface = compiled.interface();
    let mut block_consts = String::new();
    if let Some(block) = interface.uniforms() {
        block_consts.push_str(&render(
            UNIFORM_CONSTS,
            &[
                ("group", &block.slot.group.to_string()),
                ("binding", &block.slot.binding.to_string()),
                ("size", &compiled.uniform_layout().size.to_string()),
                (
                    "shader_name",
                    &format!("{:?}", interface.uniform_struct.as_deref().unwrap_or("")),
                ),
            ],
        ));
    }
    if let (Some(resource), Some(user)) = (interface.transforms(), compiled.abi().user_transforms())
    {
        block_consts.push_str(&render(
            TRANSFORMS_CONSTS,
            &[
                ("group", &resource.slot.group.to_string()),
                ("binding", &resource.slot.binding.to_string()),
                ("model_view", &user.model_view),
                ("projection", &user.projection),
                ("normal_matrix", &user.normal_matrix),
                ("shader_name", &format!("{:?}", user.struct_name)),
            ],
        ));
    }
    if let Some(module) = &interface.module {
        let functions: String = module
            .functions
            .iter()
            .map(|f| {
                let suffix = f
                    .name
                    .strip_prefix(&format!("{}_", compiled.abi().prefix))
                    .unwrap_or(&f.name);
                render(
                    MODULE_FUNCTION,
                    &[
                        ("signature", &f.signature(module.colors.as_deref())),
                        ("upper", &suffix.to_uppercase()),
                        ("name", &format!("{:?}", f.name)),
                    ],
                )
            })
            .collect();
        return render(
            ABI_MODULE,
            &[("functions", &functions), ("block_consts", &block_consts)],
        );
    }
    let abi = compiled.abi();
    let (position, normal) = (abi.attributes.position, abi.attributes.normal);
    let stride = position.format.size() + normal.format.size();
    let (vertex_entry, fragment_entry) = interface
        .entry_points
        .clone()
        .expect("whole shaders have entry points");
    render(
        ABI,
        &[
            ("vertex_entry", &format!("{vertex_entry:?}")),
            ("fragment_entry", &format!("{fragment_entry:?}")),
            ("position_format", position.format.name()),
            ("normal_format", normal.format.name()),
            ("position_location", &position.location.to_string()),
            ("normal_location", &normal.location.to_string()),
            ("vertex_stride", &stride.to_string()),
            ("block_consts", &block_consts),
            ("position_type", rust_type(position.format)),
            ("normal_type", rust_type(normal.format)),
            ("position_note", format_note(position.format)),
            ("normal_note", format_note(normal.format)),
        ],
    )
}

/// The Rust type of one attribute's value in a vertex buffer.
pub(super) fn rust_type(format: crate::abi::VertexFormat) -> &'static str {
    use crate::abi::VertexFormat as F;
    match format {
        F::Float32x2 => "[f32; 2]",
        F::Float32x3 => "[f32; 3]",
        F::Float32x4 => "[f32; 4]",
        F::Float16x2 => "[u16; 2]",
        F::Float16x4 => "[u16; 4]",
    }
}

/// What a field's doc adds about its format.
pub(super) fn format_note(format: crate::abi::VertexFormat) -> &'static str {
    use crate::abi::VertexFormat as F;
    match format {
        F::Float32x2 | F::Float32x3 => "",
        F::Float32x4 => "; `w` is not read",
        F::Float16x2 => ", as `f16` bits (`half::f16::to_bits`)",
        F::Float16x4 => ", as `f16` bits (`half::f16::to_bits`); the fourth is not read",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_without_paths() {
        let scene = crate::spec::parse(
            b"Scene(lights: [(spot_cutoff: 30.0)], dynamic: [\"lights[0]\", \"front.shininess\"])",
            "/some/absolute/dir/x.ron",
        )
        .unwrap();
        let compiled = crate::compile(&scene, &crate::Options::default()).unwrap();
        let options = BindingsOptions {
            source_name: Some("x.ron".into()),
            targets: Target::DEFAULT.to_vec(),
            ..BindingsOptions::default()
        };
        let a = rust_module(&compiled, &options).unwrap();
        let b = rust_module(&compiled, &options).unwrap();
        assert_eq!(a, b);
        assert!(a.starts_with("// Generated by lightc"));
        assert!(!a.contains("/some/absolute"));
        assert!(a.contains("pub fn set_lights_0_spot_cutoff(&mut self, degrees: f32)"));
        assert!(a.contains("fn cos_degrees"));
        assert!(a.contains("pub const SPIRV: &[u32] = &[\n    0x07230203,"));
        let no_wgpu = rust_module(
            &compiled,
            &BindingsOptions {
                wgpu: false,
                ..options
            },
        )
        .unwrap();
        let code = |text: &str| {
            text.lines()
                .filter(|l| !l.trim_start().starts_with("//"))
                .any(|l| l.contains("wgpu::"))
        };
        assert!(code(&a));
        assert!(!code(&no_wgpu));
    }

    /// Every template is rendered, and so checked against its values, by a
    /// textured scene with 2D maps, a normal map (the tangent) and a cube map.
    #[test]
    fn textured_scenes_render_every_template() {
        let checker = "Checker(size: (2, 2), a: (0.9, 0.5, 0.9, 1.0), b: (0.2, 0.5, 0.9, 1.0))";
        let faces = [checker; 6].join(", ");
        let textures = [
            format!("diffuse: {checker}, specular: {checker}, normal: {checker}"),
            format!("environment: Cube(faces: [{faces}]), reflectivity: (0.5, 0.5, 0.5, 1.0)"),
        ];
        for (textures, items) in textures.iter().zip([
            [
                "pub const TANGENT_LOCATION: u32 = 3;",
                "pub const NORMAL_MAP_TEXELS: &[u8] = b\"",
                "view_dimension: wgpu::TextureViewDimension::D2,",
            ],
            [
                "pub const ENVIRONMENT_MAP_LAYERS: u32 = 6;",
                "pub fn create_texture_bind_group(",
                "view_dimension: wgpu::TextureViewDimension::Cube,",
            ],
        ]) {
            let text = format!("Scene(shading: PerFragment, textures: ({textures}))");
            let scene = crate::spec::parse(text.as_bytes(), "t.ron").unwrap();
            let compiled = crate::compile(&scene, &crate::Options::default()).unwrap();
            let module = rust_module(&compiled, &BindingsOptions::default()).unwrap();
            assert!(module.contains("pub fn sampler_descriptor()"), "{textures}");
            for item in items {
                assert!(module.contains(item), "{textures}: no {item}");
            }
        }
    }

    /// The ABI's templates: the module form's functions and block, the
    /// application's transforms, groups shared by kinds of resource, f16
    /// vertex formats.
    #[test]
    fn chosen_abis_render_every_template() {
        let checker = "Checker(size: (2, 2), a: (0.9, 0.5, 0.9, 1.0), b: (0.2, 0.5, 0.9, 1.0))";
        let text = format!(
            "Scene(shading: PerFragment, two_side: true, dynamic: [\"front.shininess\"], \
             textures: (diffuse: {checker}, normal: {checker}), abi: (prefix: \"lit\", \
             attributes: (position: (location: 5, format: Float16x4), tangent: (location: 7, format: Float16x4)), \
             uniforms: (group: 1, binding: 3, member_prefix: \"u_\"), \
             textures: (group: 1, sampler: 0, first_binding: 1), \
             transforms: User(group: 0, binding: 0, struct_name: \"Camera\")))"
        );
        let scene = crate::spec::parse(text.as_bytes(), "abi.ron").unwrap();
        for (form, items) in [
            (
                crate::abi::Form::Whole,
                &[
                    "pub const TRANSFORMS_SHADER_NAME: &str = \"Camera\";",
                    "pub fn create_transforms_bind_group(",
                    "    pub position: [u16; 4],",
                    "pub const VERTEX_STRIDE: u64 = 20;",
                    "    sampler: &wgpu::Sampler,\n    diffuse_map: &wgpu::TextureView,",
                    "pub const SURFACE_STRIDE: u64 = 16;",
                ][..],
            ),
            (
                crate::abi::Form::Module,
                &[
                    "pub const SHADE_FUNCTION: &str = \"lit_shade\";",
                    "pub const NORMAL_FUNCTION: &str = \"lit_normal\";",
                    "pub const UNIFORMS_SHADER_NAME: &str = \"lit_Uniforms\";",
                    "name: \"u_front_shininess\",",
                    "pub fn create_bind_group(\n    device: &wgpu::Device,\n    sampler: &wgpu::Sampler,",
                ][..],
            ),
        ] {
            let options = crate::Options {
                form,
                ..crate::Options::default()
            };
            let compiled = crate::compile(&scene, &options).unwrap();
            let module = rust_module(&compiled, &BindingsOptions::default()).unwrap();
            for item in items {
                assert!(module.contains(item), "{form:?}: no {item}\n{module}");
            }
        }
        let per_vertex = crate::spec::parse(
            b"Scene(two_side: true, fog: (mode: Linear, start: 1.0, end: 5.0), abi: (prefix: \"pv\"))",
            "pv.ron",
        )
        .unwrap();
        let options = crate::Options {
            form: crate::abi::Form::Module,
            ..crate::Options::default()
        };
        let compiled = crate::compile(&per_vertex, &options).unwrap();
        let module = rust_module(&compiled, &BindingsOptions::default()).unwrap();
        assert!(
            module.contains(
                "fn pv_vertex(position_eye: vec3<f32>, normal_eye: vec3<f32>) -> pv_Colors"
            )
        );
        assert!(module.contains("fn pv_fragment(front: vec4<f32>, back: vec4<f32>, front_facing: bool, fragment_position_eye: vec3<f32>) -> vec4<f32>"));
        assert!(
            !module.contains("struct Uniforms"),
            "no parameters, no block"
        );
    }
}
