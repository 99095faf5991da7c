//! A textured scene's texture ABI and default texels: the second vertex
//! buffer's locations and stride, each sampler's binding, and each map's
//! binding, sampler, size, mip levels, format and texels (nothing for an
//! untextured scene).

use super::literal::bytes_literal;
use super::template::render;
use crate::{Compiled, ir};

const TEXTURES: &str = include_str!("templates/textures.rs.in");
const SURFACE_CONSTS: &str = include_str!("templates/surface_consts.rs.in");
const TANGENT: &str = include_str!("templates/tangent.rs.in");
const SAMPLER: &str = include_str!("templates/sampler.rs.in");
const TEXTURE: &str = include_str!("templates/texture.rs.in");
const TEXTURE_CUBE_DOC: &str = include_str!("templates/texture_cube_doc.rs.in");

/// The texture items, followed by a blank line; empty for an untextured scene.
pub(super) fn textures(compiled: &Compiled) -> String {
    let program = compiled.program();
    if program.textures.is_empty() {
        return String::new();
    }
    let samplers: String = program
        .samplers
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let binding = s.binding.to_string();
            let constant = sampler_constant(k, s);
            let description = describe(&s.sampler);
            let values = [
                ("name", s.name.as_str()),
                ("constant", &constant),
                ("binding", &binding),
                ("description", &description),
            ];
            render(SAMPLER, &values)
        })
        .collect();
    let images = compiled.textures();
    let items: String = program
        .textures
        .iter()
        .zip(images.iter())
        .map(|(t, image)| texture(t, &program.samplers[t.sampler as usize], image))
        .collect();
    render(
        TEXTURES,
        &[
            ("surface_consts", &surface_consts(compiled)),
            ("textures_group", &compiled.abi().textures.group.to_string()),
            ("samplers", &samplers),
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

/// The binding constant of sampler `k`: `SAMPLER_BINDING` for the first
/// (`texture_sampler`), `NAME_BINDING` for the others.
pub(super) fn sampler_constant(k: usize, s: &ir::SamplerDecl) -> String {
    if k == 0 {
        "SAMPLER_BINDING".to_owned()
    } else {
        format!("{}_BINDING", s.name.to_uppercase())
    }
}

/// A sampler's state in words.
pub(super) fn describe(s: &ir::Sampler) -> String {
    let filter = |f: ir::Filter| match f {
        ir::Filter::Nearest => "nearest",
        ir::Filter::Linear => "linear",
    };
    let address = |a: ir::Address| match a {
        ir::Address::Repeat => "repeat",
        ir::Address::ClampToEdge => "clamp to edge",
        ir::Address::MirroredRepeat => "mirrored repeat",
    };
    let mipmaps = match s.mipmaps {
        None => "no mipmaps (level 0 only)".to_owned(),
        Some(f) => format!("{} mipmaps", filter(f)),
    };
    format!(
        "{} filtering, {mipmaps}, {} along u and {} along v",
        filter(s.filter),
        address(s.address[0]),
        address(s.address[1])
    )
}

/// One map's binding, sampler, size, levels, format and texels.
fn texture(
    texture: &ir::Texture,
    sampler: &ir::SamplerDecl,
    image: &crate::texture::Image,
) -> String {
    let name = texture.name.as_str();
    let upper = texture.name.to_uppercase();
    let [width, height] = image.size();
    let layers = if texture.is_cube() {
        let layers = image.layers().to_string();
        let values = [
            ("name", name),
            ("upper", upper.as_str()),
            ("layers", &layers),
        ];
        render(TEXTURE_CUBE_DOC, &values)
    } else {
        String::new()
    };
    let levels = image.level_count();
    let levels_doc = if levels == 1 {
        "level 0 only".to_owned()
    } else {
        format!(
            "level 0 and {} levels generated below it (each a box filter of the one above, in linear space)",
            levels - 1
        )
    };
    let format = image.format();
    let format_doc = match format {
        crate::texture::Format::Rgba8UnormSrgb => {
            "sRGB-encoded RGB, which the GPU decodes before filtering"
        }
        crate::texture::Format::Rgba8Unorm => "8-bit linear values",
        crate::texture::Format::Rgba16Unorm => {
            "16-bit linear values (wgpu's `Features::TEXTURE_FORMAT_16BIT_NORM`)"
        }
        crate::texture::Format::Rgba16Float => "linear `f16` values",
        crate::texture::Format::Rgba32Float => "linear `f32` values, exact",
    };
    let texels_doc = match format.texel_bytes() {
        4 => "4 bytes a texel (RGBA),",
        8 => "8 bytes a texel (RGBA, 2 each),",
        _ => "16 bytes a texel (RGBA, 4 each),",
    };
    let texels = bytes_literal(&image.bytes());
    render(
        TEXTURE,
        &[
            ("name", name),
            ("upper", &upper),
            ("binding", &texture.binding.to_string()),
            ("sampler_binding", &sampler.binding.to_string()),
            ("width", &width.to_string()),
            ("height", &height.to_string()),
            ("layers", &layers),
            ("levels", &levels.to_string()),
            ("levels_doc", &levels_doc),
            ("format", format.name()),
            ("format_doc", format_doc),
            ("texels_doc", texels_doc),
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
