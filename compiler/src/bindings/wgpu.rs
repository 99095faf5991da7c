//! The wgpu items: for whole shaders the vertex buffer layouts,
//! `create_shader_module`, `vertex_state`, `fragment_state` and
//! `create_pipeline_layout`; for both forms each bind group's layout
//! entries, layout and `create_*bind_group`, the uniform buffer, and for a
//! textured scene each sampler's descriptor and each map's format and
//! texture descriptor.
//!
//! A bind group's functions are named after what it holds: the group of
//! lightc's uniform block has `bind_group_layout_entries`,
//! `create_bind_group_layout` and `create_bind_group`; a group without it
//! but with the application's transforms takes `transforms_` after
//! `create_`, and a group of textures alone `texture_`.

use super::literal::string_literal;
use super::template::{doc, render};
use super::textures::{describe, sampler_constant, uses_tangent, uses_texcoord};
use crate::abi::{Resource, ResourceKind};
use crate::{Compiled, ir};

const WGPU: &str = include_str!("templates/wgpu.rs.in");
const SHADER_MODULE: &str = include_str!("templates/shader_module.rs.in");
const UNIFORM_BUFFER: &str = include_str!("templates/uniform_buffer.rs.in");
const BIND_GROUP: &str = include_str!("templates/bind_group.rs.in");
const BUFFER_ENTRY: &str = include_str!("templates/buffer_entry.rs.in");
const SAMPLER_ENTRY: &str = include_str!("templates/sampler_entry.rs.in");
const BIND_ENTRY: &str = include_str!("templates/bind_entry.rs.in");
const WGPU_TEXTURES: &str = include_str!("templates/wgpu_textures.rs.in");
const SURFACE_ITEMS: &str = include_str!("templates/surface_items.rs.in");
const VERTEX_ATTRIBUTES: &str = include_str!("templates/vertex_attributes.rs.in");
const VERTEX_ATTRIBUTE: &str = include_str!("templates/vertex_attribute.rs.in");
const VERTEX_BUFFER_LAYOUT: &str = include_str!("templates/vertex_buffer_layout.rs.in");
const TEXTURE_ENTRY: &str = include_str!("templates/texture_entry.rs.in");
const SAMPLER_DESCRIPTOR: &str = include_str!("templates/sampler_descriptor.rs.in");
const TEXTURE_DESCRIPTOR: &str = include_str!("templates/texture_descriptor.rs.in");

/// The doc of `SURFACE_ATTRIBUTES`, one attribute.
const SURFACE_DOC: &str =
    "The second vertex buffer's attribute: the texture coordinate at [`TEXCOORD_LOCATION`].";
/// The doc of `SURFACE_ATTRIBUTES` with the tangent.
const SURFACE_DOC_TANGENT: &str = "The second vertex buffer's attributes: the texture coordinate at\n[`TEXCOORD_LOCATION`], then the tangent at [`TANGENT_LOCATION`].";

/// A vertex buffer's attributes: a `wgpu::VertexFormat` variant, the byte
/// offset and the location constant of each.
type Attributes<'a> = &'a [(&'a str, u32, &'a str)];

/// The wgpu items; `embeds_wgsl` says whether `WGSL` is there for
/// `create_shader_module` to use.
pub(super) fn wgpu_items(compiled: &Compiled, embeds_wgsl: bool) -> String {
    let label = string_literal("lightc");
    let mut out = String::new();
    if compiled.interface().module.is_none() {
        out.push_str(&vertex_items(compiled, embeds_wgsl, &label));
    }
    for group in compiled.interface().groups() {
        out.push_str(&bind_group(compiled, group));
    }
    if compiled.interface().uniforms().is_some() {
        out.push_str(&render(UNIFORM_BUFFER, &[("label", &label)]));
    }
    out + &texture_items(compiled)
}

/// The name a group's functions take after `create_`, from what it holds.
fn role(resources: &[&Resource]) -> &'static str {
    let has = |pick: fn(ResourceKind) -> bool| resources.iter().any(|r| pick(r.kind));
    if has(|k| matches!(k, ResourceKind::Uniforms { .. })) {
        ""
    } else if has(|k| k == ResourceKind::Transforms) {
        "transforms_"
    } else {
        "texture_"
    }
}

/// The vertex attributes and buffers, the shader module, the stages and
/// the pipeline layout of whole shaders.
fn vertex_items(compiled: &Compiled, embeds_wgsl: bool, label: &str) -> String {
    let abi = compiled.abi();
    let (position, normal) = (abi.attributes.position, abi.attributes.normal);
    let attributes = [
        (position.format.name(), 0, "POSITION_LOCATION"),
        (
            normal.format.name(),
            position.format.size(),
            "NORMAL_LOCATION",
        ),
    ];
    let textured = uses_texcoord(compiled);
    let mut buffers = String::from("    Some(vertex_buffer_layout()),\n");
    if textured {
        buffers.push_str("    Some(surface_buffer_layout()),\n");
    }
    let interface = compiled.interface();
    let groups = interface.groups();
    let mut layouts = String::new();
    let mut refs = Vec::new();
    let mut groups_doc = Vec::new();
    for g in 0..=groups.last().copied().unwrap_or(0) {
        if groups.contains(&g) {
            let resources: Vec<&Resource> = interface.group(g).collect();
            let role = role(&resources);
            layouts.push_str(&format!(
                "    let group_{g} = create_{role}bind_group_layout(device);\n"
            ));
            refs.push(format!("Some(&group_{g})"));
            groups_doc.push(format!("group {g}: {}", what(&resources)));
        } else {
            refs.push("None".into());
        }
    }
    let shader_module = if embeds_wgsl {
        render(SHADER_MODULE, &[("label", label)])
    } else {
        String::new()
    };
    render(
        WGPU,
        &[
            ("position_format", position.format.name()),
            ("normal_format", normal.format.name()),
            (
                "vertex_attributes",
                &vertex_attributes("VERTEX_ATTRIBUTES", &attributes),
            ),
            (
                "vertex_buffer_layout",
                &vertex_buffer_layout("vertex_buffer_layout", "VERTEX_STRIDE", "VERTEX_ATTRIBUTES"),
            ),
            (
                "surface_doc",
                if textured {
                    ", then [`surface_buffer_layout`]"
                } else {
                    ""
                },
            ),
            ("buffer_count", if textured { "2" } else { "1" }),
            ("buffers", &buffers),
            ("shader_module", &shader_module),
            ("label", label),
            ("groups_doc", &groups_doc.join("; ")),
            ("layouts", &layouts),
            ("layout_refs", &refs.join(", ")),
        ],
    )
}

/// What a group holds, in words.
fn what(resources: &[&Resource]) -> String {
    let parts: Vec<String> = resources
        .iter()
        .map(|r| match r.kind {
            ResourceKind::Uniforms { .. } => "the uniform block".to_owned(),
            ResourceKind::Transforms => "the transforms struct".to_owned(),
            ResourceKind::Sampler { index } => format!("sampler {index}"),
            ResourceKind::Texture { index, .. } => format!("texture {index}"),
        })
        .collect();
    parts.join(", ")
}

/// One bind group's layout entries, layout and bind group.
fn bind_group(compiled: &Compiled, group: u32) -> String {
    let resources: Vec<&Resource> = compiled.interface().group(group).collect();
    let textures = &compiled.program().textures;
    let samplers = &compiled.program().samplers;
    let mut entries = String::new();
    let mut params = String::new();
    let mut bind_entries = String::new();
    let mut described = Vec::new();
    for resource in &resources {
        let (binding, resource_expr, param) = match resource.kind {
            ResourceKind::Uniforms { .. } => {
                entries.push_str(&render(
                    BUFFER_ENTRY,
                    &[("binding", "UNIFORMS_BINDING"), ("size", "UNIFORMS_SIZE")],
                ));
                described.push("the uniform block at [`UNIFORMS_BINDING`]".to_owned());
                (
                    "UNIFORMS_BINDING".to_owned(),
                    "uniforms.as_entire_binding()".to_owned(),
                    "    uniforms: &wgpu::Buffer,\n".to_owned(),
                )
            }
            ResourceKind::Transforms => {
                entries.push_str(&render(
                    BUFFER_ENTRY,
                    &[
                        ("binding", "TRANSFORMS_BINDING"),
                        ("size", "TRANSFORMS_SIZE"),
                    ],
                ));
                described.push("the transforms struct at [`TRANSFORMS_BINDING`]".to_owned());
                (
                    "TRANSFORMS_BINDING".to_owned(),
                    "transforms.as_entire_binding()".to_owned(),
                    "    transforms: &wgpu::Buffer,\n".to_owned(),
                )
            }
            ResourceKind::Sampler { index } => {
                let k = usize::from(index);
                let sampler = &samplers[k];
                let constant = sampler_constant(k, sampler);
                let (kind, what) = if sampler.sampler.filters() {
                    ("Filtering", "filtering")
                } else {
                    ("NonFiltering", "non-filtering")
                };
                entries.push_str(&render(
                    SAMPLER_ENTRY,
                    &[("constant", &constant), ("kind", kind)],
                ));
                described.push(format!("the {what} sampler at [`{constant}`]"));
                // The first is `sampler`, each further one its own name
                // (`normal_map_sampler`).
                let param = if k == 0 { "sampler" } else { &sampler.name };
                (
                    constant,
                    format!("wgpu::BindingResource::Sampler({param})"),
                    format!("    {param}: &wgpu::Sampler,\n"),
                )
            }
            ResourceKind::Texture { index, cube } => {
                let texture = &textures[usize::from(index)];
                let name = &texture.name;
                let upper = name.to_uppercase();
                let dimension = if cube { "Cube" } else { "D2" };
                let filterable = samplers[usize::from(texture.sampler)]
                    .sampler
                    .filters()
                    .to_string();
                entries.push_str(&render(
                    TEXTURE_ENTRY,
                    &[
                        ("upper", &upper),
                        ("dimension", dimension),
                        ("filterable", &filterable),
                    ],
                ));
                described.push(format!("`{name}` at [`{upper}_BINDING`]"));
                (
                    format!("{upper}_BINDING"),
                    format!("wgpu::BindingResource::TextureView({name})"),
                    format!("    {name}: &wgpu::TextureView,\n"),
                )
            }
        };
        params.push_str(&param);
        bind_entries.push_str(&render(
            BIND_ENTRY,
            &[("binding", &binding), ("resource", &resource_expr)],
        ));
    }
    let group_label = string_literal(&format!("lightc group {group}"));
    render(
        BIND_GROUP,
        &[
            ("group", &group.to_string()),
            ("what", &described.join(", ")),
            ("role", role(&resources)),
            ("count", &resources.len().to_string()),
            ("entries", &entries),
            ("label", &group_label),
            ("params", &params),
            ("bind_entries", &bind_entries),
        ],
    )
}

/// A vertex buffer's attributes as a `const` array called `name`.
fn vertex_attributes(name: &str, attributes: Attributes<'_>) -> String {
    let entries: String = attributes
        .iter()
        .map(|&(format, offset, location)| {
            let offset = offset.to_string();
            let values = [
                ("format", format),
                ("offset", &offset),
                ("location", location),
            ];
            render(VERTEX_ATTRIBUTE, &values)
        })
        .collect();
    let count = attributes.len().to_string();
    let values = [("name", name), ("count", &count), ("attributes", &entries)];
    render(VERTEX_ATTRIBUTES, &values)
}

/// The `const fn` called `name` that returns a vertex buffer's layout.
fn vertex_buffer_layout(name: &str, stride: &str, attributes: &str) -> String {
    let values = [
        ("name", name),
        ("stride", stride),
        ("attributes", attributes),
    ];
    render(VERTEX_BUFFER_LAYOUT, &values)
}

/// A textured scene's second vertex buffer (whole shaders that read the
/// texture coordinate), texture format and sampler, after a blank line;
/// empty for an untextured scene.
fn texture_items(compiled: &Compiled) -> String {
    if compiled.program().textures.is_empty() {
        return String::new();
    }
    let surface = if uses_texcoord(compiled) {
        let abi = compiled.abi();
        let (texcoord, tangent) = (abi.attributes.texcoord, abi.attributes.tangent);
        let with_tangent = uses_tangent(compiled);
        let mut attributes = vec![(texcoord.format.name(), 0, "TEXCOORD_LOCATION")];
        if with_tangent {
            attributes.push((
                tangent.format.name(),
                texcoord.format.size(),
                "TANGENT_LOCATION",
            ));
        }
        let attributes_doc = doc(
            0,
            if with_tangent {
                SURFACE_DOC_TANGENT
            } else {
                SURFACE_DOC
            },
        );
        render(
            SURFACE_ITEMS,
            &[
                ("surface_attributes_doc", &attributes_doc),
                (
                    "surface_attributes",
                    &vertex_attributes("SURFACE_ATTRIBUTES", &attributes),
                ),
                (
                    "surface_buffer_layout",
                    &vertex_buffer_layout(
                        "surface_buffer_layout",
                        "SURFACE_STRIDE",
                        "SURFACE_ATTRIBUTES",
                    ),
                ),
            ],
        )
    } else {
        "\n".to_owned()
    };
    let program = compiled.program();
    let samplers: String = program
        .samplers
        .iter()
        .enumerate()
        .map(|(k, s)| sampler_descriptor(k, s))
        .collect();
    let descriptors: String = program
        .textures
        .iter()
        .zip(compiled.textures().iter())
        .map(|(t, image)| {
            let upper = t.name.to_uppercase();
            let function = format!("{}_descriptor", t.name);
            let layers = image.layers().to_string();
            let view_note = if t.is_cube() {
                ", viewed with `dimension: Some(wgpu::TextureViewDimension::Cube)`"
            } else {
                ""
            };
            let values = [
                ("name", t.name.as_str()),
                ("upper", upper.as_str()),
                ("function", &function),
                ("format", image.format().name()),
                ("layers", &layers),
                ("view_note", view_note),
            ];
            render(TEXTURE_DESCRIPTOR, &values)
        })
        .collect();
    render(
        WGPU_TEXTURES,
        &[
            ("surface_items", &surface),
            ("samplers", &samplers),
            ("textures", &descriptors),
        ],
    )
}

/// Sampler `k`'s `wgpu::SamplerDescriptor` function: `sampler_descriptor`
/// for the first, `NAME_descriptor` for the others.
fn sampler_descriptor(k: usize, s: &ir::SamplerDecl) -> String {
    let function = if k == 0 {
        "sampler_descriptor".to_owned()
    } else {
        format!("{}_descriptor", s.name)
    };
    let address = |a: ir::Address| match a {
        ir::Address::Repeat => "Repeat",
        ir::Address::ClampToEdge => "ClampToEdge",
        ir::Address::MirroredRepeat => "MirrorRepeat",
    };
    let filter = |f: ir::Filter| match f {
        ir::Filter::Nearest => "Nearest",
        ir::Filter::Linear => "Linear",
    };
    let sampler = &s.sampler;
    let constant = sampler_constant(k, s);
    let description = describe(sampler);
    let values = [
        ("name", s.name.as_str()),
        ("constant", &constant),
        ("description", &description),
        ("function", &function),
        ("address_u", address(sampler.address[0])),
        ("address_v", address(sampler.address[1])),
        ("filter", filter(sampler.filter)),
        (
            "mipmap_filter",
            filter(sampler.mipmaps.unwrap_or(ir::Filter::Nearest)),
        ),
        (
            "lod_max",
            if sampler.mipmaps.is_some() {
                "32.0"
            } else {
                "0.0"
            },
        ),
    ];
    render(SAMPLER_DESCRIPTOR, &values)
}
