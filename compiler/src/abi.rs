//! The shader ABI: names, locations and the uniform block layout.
//!
//! Everything an application binds is fixed here and documented in
//! `docs/abi.md`:
//!
//! | what | where | type |
//! |---|---|---|
//! | object-space position | vertex input, location 0 | `vec3<f32>` |
//! | object-space normal | vertex input, location 1 | `vec3<f32>` |
//! | texture coordinate (textured scenes) | vertex input, location 2 | `vec2<f32>` |
//! | tangent, w = bitangent sign (normal-mapped scenes) | vertex input, location 3 | `vec4<f32>` |
//! | `Transforms` | `@group(0) @binding(0)`, uniform | struct below |
//! | `texture_sampler` (textured scenes) | `@group(1) @binding(0)` | `sampler`: the first map's |
//! | each texture map (textured scenes) | `@group(1) @binding(1..=n)`, dense | `texture_2d<f32>` (`texture_cube<f32>`) |
//! | each further sampler (maps sampled differently) | `@group(1) @binding(n + 1..)`, dense | `sampler` |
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
//!
//! The constants are the default ABI. A spec may choose another
//! (`abi: (...)`): [`Abi`] holds the choices (`choice.rs`), and
//! [`Interface`] what one compiled scene binds under them
//! (`interface.rs`), which the lowering, the bindings and the runtime read.

mod choice;
pub(crate) mod interface;

pub use choice::{
    Abi, Attribute, AttributeKind, Attributes, Form, IDENTIFIER_ALLOWED, MAX_BINDING, MAX_GROUP,
    MAX_LOCATION, Slot, TextureBindings, TransformSource, UniformBlock, UserTransforms,
    VertexFormat, identifier_problem,
};
pub use interface::{
    Interface, ModuleFunction, ModuleInterface, Port, Resource, ResourceKind, Returns,
    USER_TRANSFORMS_VAR,
};

use crate::ir::{Sampler, SamplerDecl, Texture, Uniform};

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
/// The texture-coordinate attribute's name.
pub const TEXCOORD: &str = "texcoord";
/// The texture-coordinate attribute's location (declared only by textured scenes).
pub const TEXCOORD_LOCATION: u32 = 2;
/// The tangent attribute's name.
pub const TANGENT: &str = "tangent";
/// The tangent attribute's location (declared only by normal-mapped scenes).
pub const TANGENT_LOCATION: u32 = 3;
/// The bind group of the sampler and the textures.
pub const TEXTURES_GROUP: u32 = 1;
/// The sampler's binding in [`TEXTURES_GROUP`].
pub const SAMPLER_BINDING: u32 = 0;
/// The sampler's variable name.
pub const SAMPLER_VAR: &str = "texture_sampler";
/// The first texture's binding in [`TEXTURES_GROUP`]: the maps a scene has
/// take the bindings from here on, densely, in the order diffuse, specular,
/// normal, bump, environment. Dense bindings matter: wgpu's Vulkan backend renumbers a
/// bind group layout's entries densely and rewrites the shaders it
/// translates to match, which it cannot do for passthrough SPIR-V.
pub const FIRST_TEXTURE_BINDING: u32 = 1;
/// The suffix of a further sampler's name: `normal_map_sampler` is the
/// sampler first used by `normal_map`.
pub const SAMPLER_SUFFIX: &str = "_sampler";
/// The diffuse map's variable name.
pub const DIFFUSE_MAP: &str = "diffuse_map";
/// The specular map's variable name.
pub const SPECULAR_MAP: &str = "specular_map";
/// The normal map's variable name.
pub const NORMAL_MAP: &str = "normal_map";
/// The bump map's variable name.
pub const BUMP_MAP: &str = "bump_map";
/// The environment cube map's variable name (a `texture_cube<f32>`).
pub const ENVIRONMENT_MAP: &str = "environment_map";
/// The GLSL names of the sampler uniform of the texture at `binding` of
/// the textures' bind group `group` (the ABI's, [`TEXTURES_GROUP`] by
/// default): in the vertex stage, then in the fragment stage (naga's GLSL
/// writer names them `_group_G_binding_B_vs` and `_fs`). GLSL 330 and ES
/// 300 have no `layout(binding)`, so an application sets each one's
/// texture unit by name (`docs/abi.md`).
pub fn glsl_texture_names(group: u32, binding: u32) -> [String; 2] {
    ["vs", "fs"].map(|stage| format!("_group_{group}_binding_{binding}_{stage}"))
}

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
/// The size in bytes of the block's transforms; runtime parameters follow
/// them (see [`uniform_layout`]).
pub const TRANSFORMS_SIZE: u32 = 176;
/// The uniforms in block order, with their byte offsets.
pub const TRANSFORMS_MEMBERS: [(Uniform, u32); 3] = [
    (Uniform::ModelView, 0),
    (Uniform::Projection, 64),
    (Uniform::NormalMatrix, 128),
];

/// The member index of a uniform in `Transforms` under the default ABI:
/// the three transforms, then the parameters in order
/// ([`UniformLayout::index_of`] for any layout).
pub fn member_index(u: Uniform) -> u32 {
    if let Uniform::Param { index, .. } = u {
        return TRANSFORMS_MEMBERS.len() as u32 + u32::from(index);
    }
    TRANSFORMS_MEMBERS
        .iter()
        .position(|&(m, _)| m == u)
        .expect("every uniform is a member") as u32
}

/// The name of the varying at `location`.
pub fn varying_name(location: usize) -> String {
    format!("varying{location}")
}

/// One member of the uniform block.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UniformMember {
    /// The member's name in the shader (`model_view`, `lights_0_position`),
    /// after the ABI's member prefix.
    pub name: String,
    /// What it holds.
    pub uniform: Uniform,
    /// Its byte offset in WGSL's uniform-buffer layout.
    pub offset: u32,
    /// Its size in bytes (a `mat3x3<f32>` is three 16-byte columns: 48).
    pub size: u32,
}

/// The uniform block's layout: the transforms (when the block holds
/// them), then each runtime parameter.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UniformLayout {
    /// The members in block order.
    pub members: Vec<UniformMember>,
    /// The block's size in bytes, a multiple of 16; 0 for a block with no
    /// members, which the shaders do not declare.
    pub size: u32,
}

impl UniformLayout {
    /// The member index of a uniform, when the block holds it.
    pub fn index_of(&self, uniform: Uniform) -> Option<u32> {
        self.members
            .iter()
            .position(|m| m.uniform == uniform)
            .map(|i| i as u32)
    }

    /// Whether the block has no members (and is not declared).
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }
}

/// Lays out the default ABI's uniform block for these parameters
/// ([`layout`] with the transforms and no member prefix).
pub fn uniform_layout(params: &[crate::ir::ParamDecl]) -> UniformLayout {
    layout(params, true, "")
}

/// Lays out a uniform block, by WGSL's rules for the uniform address
/// space: `f32` aligns to 4, `vec3<f32>` and `vec4<f32>` to 16 (a `vec3`
/// is 12 bytes, so a following `f32` may sit in its last 4), and the
/// struct to 16. With `transforms`, the three transforms come first
/// (176 bytes); every member's name starts with `member_prefix`.
pub fn layout(
    params: &[crate::ir::ParamDecl],
    transforms: bool,
    member_prefix: &str,
) -> UniformLayout {
    let transform_members = if transforms {
        &TRANSFORMS_MEMBERS[..]
    } else {
        &[]
    };
    let mut members: Vec<UniformMember> = transform_members
        .iter()
        .map(|&(uniform, offset)| UniformMember {
            name: format!(
                "{member_prefix}{}",
                uniform.name().expect("transforms are named")
            ),
            uniform,
            offset,
            size: if uniform == Uniform::NormalMatrix {
                48
            } else {
                64
            },
        })
        .collect();
    let mut end = if transforms { TRANSFORMS_SIZE } else { 0 };
    for (index, param) in params.iter().enumerate() {
        let (size, align) = match param.width {
            1 => (4, 4),
            2 => (8, 8),
            3 => (12, 16),
            _ => (16, 16),
        };
        let offset = end.div_ceil(align) * align;
        members.push(UniformMember {
            name: format!("{member_prefix}{}", param.ident),
            uniform: Uniform::Param {
                index: index as u16,
                width: param.width,
            },
            offset,
            size,
        });
        end = offset + size;
    }
    UniformLayout {
        members,
        size: end.div_ceil(16) * 16,
    }
}

/// The textures' bind group: every sampler and every texture, with their
/// bindings. [`texture_layout`] is the one place these are decided.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TextureLayout {
    /// The samplers, in binding order.
    pub samplers: Vec<SamplerDecl>,
    /// The textures, in binding order, each naming its sampler.
    pub textures: Vec<Texture>,
}

/// One map as the layout sees it: its variable name, its sampler's
/// state, and whether it is a cube map.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapInterface {
    /// The texture's variable name ([`DIFFUSE_MAP`], …).
    pub name: String,
    /// How it is sampled.
    pub sampler: Sampler,
    /// Whether it is a cube map.
    pub cube: bool,
}

/// The bindings of a scene's maps (given in the order diffuse, specular,
/// normal, bump, environment):
///
/// - maps sampled the same way share one sampler; a cube map shares any
///   sampler of its filter and mipmaps (a cube ignores address modes);
/// - the first sampler is [`SAMPLER_VAR`] at the ABI's sampler binding
///   (`bindings.sampler`, [`SAMPLER_BINDING`] by default), the textures
///   take the bindings from `bindings.first` ([`FIRST_TEXTURE_BINDING`])
///   densely, and each further sampler (named after the first map that
///   uses it, with [`SAMPLER_SUFFIX`]) the bindings after the last texture
///   (and after the first sampler, where the ABI put that one after the
///   textures).
///
/// A scene whose maps are all sampled one way (every scene written before
/// declarations: all nearest and repeating) thus binds exactly as before:
/// one sampler at 0 and the textures at 1, 2, … under the default ABI.
pub fn texture_layout(maps: &[MapInterface], bindings: &TextureBindings) -> TextureLayout {
    let mut samplers: Vec<(String, Sampler)> = Vec::new();
    let mut users: Vec<u16> = Vec::new();
    for map in maps {
        let same = |s: &Sampler| {
            s.filter == map.sampler.filter
                && s.mipmaps == map.sampler.mipmaps
                && (map.cube || s.address == map.sampler.address)
        };
        let index = match samplers.iter().position(|(_, s)| same(s)) {
            Some(k) => k,
            None => {
                let name = if samplers.is_empty() {
                    SAMPLER_VAR.to_owned()
                } else {
                    format!("{}{SAMPLER_SUFFIX}", map.name)
                };
                samplers.push((name, map.sampler));
                samplers.len() - 1
            }
        };
        users.push(u16::try_from(index).expect("five maps at most"));
    }
    let count = maps.len() as u32;
    let extra = (bindings.first + count).max(bindings.sampler + 1);
    let textures = maps
        .iter()
        .zip(&users)
        .enumerate()
        .map(|(k, (map, &sampler))| Texture {
            name: map.name.clone(),
            binding: bindings.map(k as u32),
            sampler,
            cube: map.cube,
        })
        .collect();
    let samplers = samplers
        .into_iter()
        .enumerate()
        .map(|(k, (name, sampler))| SamplerDecl {
            name,
            binding: if k == 0 {
                bindings.sampler
            } else {
                extra + k as u32 - 1
            },
            sampler,
        })
        .collect();
    TextureLayout { samplers, textures }
}
