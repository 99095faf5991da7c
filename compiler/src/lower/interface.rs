//! The shader interface in naga's terms: the bindings of attributes,
//! varyings and the colour output, and the declarations of the uniform
//! block, the application's transforms, the samplers and the textures, as
//! the scene's [`Abi`] places and names them.

use naga::{Binding, Handle, Interpolation, Module, Sampling, Span, StructMember, TypeInner};

use crate::abi::{Abi, Form, Slot, UniformLayout, UserTransforms};

/// The uniform block's names and slot.
pub(super) struct BlockNames {
    pub struct_name: String,
    pub var: String,
    pub slot: Slot,
}

fn resource_binding(slot: Slot) -> naga::ResourceBinding {
    naga::ResourceBinding {
        group: slot.group,
        binding: slot.binding,
    }
}

/// A perspective-correct varying at `location`.
pub fn varying_binding(location: u32) -> Binding {
    Binding::Location {
        location,
        interpolation: Some(Interpolation::Perspective),
        sampling: Some(Sampling::Center),
        blend_src: None,
        per_primitive: false,
    }
}

/// A vertex attribute at `location`.
pub fn attribute_binding(location: u32) -> Binding {
    Binding::Location {
        location,
        interpolation: None,
        sampling: None,
        blend_src: None,
        per_primitive: false,
    }
}

/// The colour output.
pub fn color_binding() -> Binding {
    attribute_binding(0)
}

/// Declares the uniform block with this layout.
pub(super) fn add_uniforms(
    module: &mut Module,
    layout: &UniformLayout,
    names: &BlockNames,
    type_of: impl Fn(crate::ir::Type) -> Handle<naga::Type>,
) -> Handle<naga::GlobalVariable> {
    let members = layout
        .members
        .iter()
        .map(|m| StructMember {
            name: Some(m.name.clone()),
            ty: type_of(m.uniform.ty()),
            binding: None,
            offset: m.offset,
        })
        .collect();
    let ty = module.types.insert(
        naga::Type {
            name: Some(names.struct_name.clone()),
            inner: TypeInner::Struct {
                members,
                span: layout.size,
            },
        },
        Span::UNDEFINED,
    );
    module.global_variables.append(
        naga::GlobalVariable {
            name: Some(names.var.clone()),
            space: naga::AddressSpace::Uniform,
            binding: Some(resource_binding(names.slot)),
            ty,
            init: None,
            memory_decorations: naga::MemoryDecorations::empty(),
        },
        Span::UNDEFINED,
    )
}

/// Declares the application's transforms struct: `model_view`,
/// `projection` and `normal_matrix` under its names, at offsets 0, 64
/// and 128 (176 bytes), at its slot. `types` are `mat4x4`, `mat4x4` and
/// `mat3x3` of `f32`.
pub(super) fn add_user_transforms(
    module: &mut Module,
    user: &UserTransforms,
    types: [Handle<naga::Type>; 3],
) -> Handle<naga::GlobalVariable> {
    let members = user
        .members()
        .into_iter()
        .zip(types)
        .zip(crate::abi::TRANSFORMS_MEMBERS)
        .map(|((name, ty), (_, offset))| StructMember {
            name: Some(name.into()),
            ty,
            binding: None,
            offset,
        })
        .collect();
    let ty = module.types.insert(
        naga::Type {
            name: Some(user.struct_name.clone()),
            inner: TypeInner::Struct {
                members,
                span: crate::abi::TRANSFORMS_SIZE,
            },
        },
        Span::UNDEFINED,
    );
    module.global_variables.append(
        naga::GlobalVariable {
            name: Some(crate::abi::USER_TRANSFORMS_VAR.into()),
            space: naga::AddressSpace::Uniform,
            binding: Some(resource_binding(user.slot)),
            ty,
            init: None,
            memory_decorations: naga::MemoryDecorations::empty(),
        },
        Span::UNDEFINED,
    )
}

/// The samplers' globals and the textures', each in binding order.
pub(super) type TextureGlobals = (
    Vec<Handle<naga::GlobalVariable>>,
    Vec<Handle<naga::GlobalVariable>>,
);

/// Declares each sampler, then one `texture_2d<f32>` (`texture_cube<f32>`
/// for a cube map) per texture, in the ABI's textures group at the
/// bindings `abi::texture_layout` gave them; nothing for a program without
/// textures.
pub(super) fn add_textures(
    module: &mut Module,
    samplers: &[crate::ir::SamplerDecl],
    textures: &[crate::ir::Texture],
    abi: &Abi,
    form: Form,
) -> Option<TextureGlobals> {
    if textures.is_empty() {
        return None;
    }
    let group = abi.textures.group;
    let resource = |module: &mut Module, name: &str, binding: u32, inner: TypeInner| {
        let ty = module
            .types
            .insert(naga::Type { name: None, inner }, Span::UNDEFINED);
        module.global_variables.append(
            naga::GlobalVariable {
                name: Some(abi.global_name(form, name)),
                space: naga::AddressSpace::Handle,
                binding: Some(naga::ResourceBinding { group, binding }),
                ty,
                init: None,
                memory_decorations: naga::MemoryDecorations::empty(),
            },
            Span::UNDEFINED,
        )
    };
    let samplers = samplers
        .iter()
        .map(|s| {
            resource(
                module,
                &s.name,
                s.binding,
                TypeInner::Sampler { comparison: false },
            )
        })
        .collect();
    let images = textures
        .iter()
        .map(|t| {
            resource(
                module,
                &t.name,
                t.binding,
                TypeInner::Image {
                    dim: if t.is_cube() {
                        naga::ImageDimension::Cube
                    } else {
                        naga::ImageDimension::D2
                    },
                    arrayed: false,
                    class: naga::ImageClass::Sampled {
                        kind: naga::ScalarKind::Float,
                        multi: false,
                    },
                },
            )
        })
        .collect();
    Some((samplers, images))
}
