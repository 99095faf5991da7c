//! The shader ABI: names, locations and the uniform block layout.
//!
//! Everything an application binds is fixed here and documented in
//! `docs/abi.md`:
//!
//! | what | where | type |
//! |---|---|---|
//! | object-space position | vertex input, location 0 | `vec3<f32>` |
//! | object-space normal | vertex input, location 1 | `vec3<f32>` |
//! | `Transforms` | `@group(0) @binding(0)`, uniform | struct below |
//! | colour | fragment output, location 0 | `vec4<f32>` |
//!
//! `Transforms` (WGSL uniform layout, 176 bytes):
//!
//! | member | offset | type |
//! |---|---|---|
//! | `model_view` | 0 | `mat4x4<f32>` |
//! | `projection` | 64 | `mat4x4<f32>` |
//! | `normal_matrix` | 128 | `mat3x3<f32>` (three 16-byte columns) |
//!
//! Varyings between the stages are internal: `PerVertex` passes the
//! colour (and the back colour when two-sided), `PerFragment` the
//! eye-space position and normal, each at the next location from 0.

use naga::{Binding, Handle, Interpolation, Module, Sampling, Span, StructMember, TypeInner};

use crate::ir::Uniform;

/// The vertex entry point's name.
pub const VERTEX_ENTRY: &str = "vs_main";
/// The fragment entry point's name.
pub const FRAGMENT_ENTRY: &str = "fs_main";
/// The position attribute's name.
pub const POSITION: &str = "position";
/// The normal attribute's name.
pub const NORMAL: &str = "normal";
/// The position attribute's location.
pub const POSITION_LOCATION: u32 = 0;
/// The normal attribute's location.
pub const NORMAL_LOCATION: u32 = 1;
/// The vertex output struct's name.
pub const VERTEX_OUTPUT: &str = "VertexOutput";
/// The clip-position member's name.
pub const CLIP_POSITION: &str = "clip_position";
/// The front-facing argument's name.
pub const FRONT_FACING: &str = "front_facing";
/// The uniform block's struct name.
pub const TRANSFORMS: &str = "Transforms";
/// The uniform block's variable name.
pub const TRANSFORMS_VAR: &str = "transforms";
/// The uniform block's bind group.
pub const TRANSFORMS_GROUP: u32 = 0;
/// The uniform block's binding.
pub const TRANSFORMS_BINDING: u32 = 0;
/// The uniform block's size in bytes.
pub const TRANSFORMS_SIZE: u32 = 176;
/// The uniforms in block order, with their byte offsets.
pub const TRANSFORMS_MEMBERS: [(Uniform, u32); 3] = [
    (Uniform::ModelView, 0),
    (Uniform::Projection, 64),
    (Uniform::NormalMatrix, 128),
];

/// The member index of a uniform in `Transforms`.
pub fn member_index(u: Uniform) -> u32 {
    TRANSFORMS_MEMBERS
        .iter()
        .position(|&(m, _)| m == u)
        .expect("every uniform is a member") as u32
}

/// The name of the varying at `location`.
pub fn varying_name(location: usize) -> String {
    format!("varying{location}")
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

/// Matrix types `add_transforms` needs.
pub(super) struct AbiTypes {
    pub mat3: Handle<naga::Type>,
    pub mat4: Handle<naga::Type>,
}

/// Declares the `Transforms` uniform block.
pub(super) fn add_transforms(
    module: &mut Module,
    types: &AbiTypes,
) -> Handle<naga::GlobalVariable> {
    let members = TRANSFORMS_MEMBERS
        .iter()
        .map(|&(u, offset)| StructMember {
            name: Some(u.name().into()),
            ty: if u == Uniform::NormalMatrix {
                types.mat3
            } else {
                types.mat4
            },
            binding: None,
            offset,
        })
        .collect();
    let ty = module.types.insert(
        naga::Type {
            name: Some(TRANSFORMS.into()),
            inner: TypeInner::Struct {
                members,
                span: TRANSFORMS_SIZE,
            },
        },
        Span::UNDEFINED,
    );
    module.global_variables.append(
        naga::GlobalVariable {
            name: Some(TRANSFORMS_VAR.into()),
            space: naga::AddressSpace::Uniform,
            binding: Some(naga::ResourceBinding {
                group: TRANSFORMS_GROUP,
                binding: TRANSFORMS_BINDING,
            }),
            ty,
            init: None,
            memory_decorations: naga::MemoryDecorations::empty(),
        },
        Span::UNDEFINED,
    )
}
