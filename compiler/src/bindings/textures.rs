//! A textured scene's texture ABI and texels: the second vertex buffer's
//! locations and stride, the sampler's and each map's binding, size and
//! texels (nothing for an untextured scene).

use super::literal::f32_array;
use super::template::render;
use crate::{Compiled, ir};

const TEXTURES: &str = include_str!("templates/textures.rs.in");
const SURFACE_CONSTS: &str = include_str!("templates/surface_consts.rs.in");
const TANGENT: &str = include_str!("templates/tangent.rs.in");
const TEXTURE: &str = include_str!("templates/texture.rs.in");
const TEXTURE_2D_DOC: &str = include_str!("templates/texture_2d_doc.rs.in");
const TEXTURE_CUBE_DOC: &str = include_str!("templates/texture_cube_doc.rs.in");

/// One texel of a `*_TEXELS` array.
const TEXEL: &str = "    {{texel}},\n";

/// The texture items, followed by a blank line; empty for an untextured scene.
pub(super) fn textures(compiled: &Compiled) -> String {
    let textures = &compiled.program().textures;
    if textures.is_empty() {
        return String::new();
    }
    let items: String = textures.iter().map(texture).collect();
    let slot = compiled.abi().textures;
    render(
        TEXTURES,
        &[
            ("surface_consts", &surface_consts(compiled)),
            ("textures_group", &slot.group.to_string()),
            ("sampler_binding", &slot.sampler.to_string()),
            ("textures", &items),
        ],
    )
}

/// The second vertex buffer's locations and stride, for whole shaders
/// that read the texture coordinate; empty otherwise.
fn surface_consts(compiled: &Compiled) -> String {
    if !uses_texcoord(compiled) {
        return String::new();
    }
    let attributes = compiled.abi().attributes;
    let (texcoord, tangent) = (attributes.texcoord, attributes.tangent);
    let mut stride = texcoord.format.size();
    let tangent = if uses_tangent(compiled) {
        stride += tangent.format.size();
        render(
            TANGENT,
            &[
                ("format", tangent.format.name()),
                ("location", &tangent.location.to_string()),
            ],
        )
    } else {
        String::new()
    };
    render(
        SURFACE_CONSTS,
        &[
            ("tangent", &tangent),
            ("texcoord_format", texcoord.format.name()),
            ("texcoord_location", &texcoord.location.to_string()),
            ("surface_stride", &stride.to_string()),
        ],
    )
}

/// One map's binding, size, layers (a cube map) and texels.
fn texture(texture: &ir::Texture) -> String {
    let name = texture.name.as_str();
    let upper = texture.name.to_uppercase();
    let texels_doc = if texture.is_cube() {
        let layers = texture.layers.to_string();
        let values = [("name", name), ("upper", &upper), ("layers", &layers)];
        render(TEXTURE_CUBE_DOC, &values)
    } else {
        render(TEXTURE_2D_DOC, &[("name", name)])
    };
    let texels: String = texture
        .texels
        .iter()
        .map(|texel| render(TEXEL, &[("texel", &f32_array(texel))]))
        .collect();
    render(
        TEXTURE,
        &[
            ("name", name),
            ("upper", &upper),
            ("binding", &texture.binding.to_string()),
            ("width", &texture.width.to_string()),
            ("height", &texture.height.to_string()),
            ("texels_doc", &texels_doc),
            ("texels", &texels),
        ],
    )
}

/// Whether the vertex stage declares the tangent attribute (a normal or
/// bump map, in whole shaders).
pub(super) fn uses_tangent(compiled: &Compiled) -> bool {
    declares(compiled, crate::abi::AttributeKind::Tangent)
}

/// Whether the vertex stage declares the texture coordinate.
pub(super) fn uses_texcoord(compiled: &Compiled) -> bool {
    declares(compiled, crate::abi::AttributeKind::TexCoord)
}

fn declares(compiled: &Compiled, kind: crate::abi::AttributeKind) -> bool {
    compiled
        .interface()
        .attributes
        .iter()
        .any(|&(k, _)| k == kind)
}
