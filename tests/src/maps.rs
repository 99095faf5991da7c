//! Seeded random texture maps and quads of fragments, for the texture
//! tests: patterns, images (decoded PNGs made in memory, 8- or 16-bit),
//! sampling declarations of every filter, mipmap mode, address mode and
//! colour space, and 2 × 2 quads with known screen-space steps.

use std::sync::Arc;

use lightc::spec::{
    Address, ColorSpace, Environment, Filter, ImageFile, Map, Mipmaps, Sampling, Source, Texture,
};
use lightc::texture::png::{ColorType, Decoded};
use lightc::{Sample, Surface};

use crate::random::Rng;

/// A colour with every component in [0, 1].
pub fn texel(rng: &mut Rng) -> [f64; 4] {
    [rng.unit(), rng.unit(), rng.unit(), rng.unit()]
}

/// A power-of-two size from 1 to 16 a side.
pub fn size(rng: &mut Rng) -> [u32; 2] {
    [1 << rng.below(5), 1 << rng.below(5)]
}

/// A random pattern of `size`.
pub fn pattern(rng: &mut Rng, size: [u32; 2]) -> Texture {
    match rng.below(3) {
        0 => Texture::Checker {
            size,
            a: texel(rng),
            b: texel(rng),
        },
        1 => Texture::Gradient {
            size,
            from: texel(rng),
            to: texel(rng),
        },
        _ => {
            let texels = (0..size[0] * size[1]).map(|_| texel(rng)).collect();
            Texture::Texels { size, texels }
        }
    }
}

/// A decoded image of `width × height` with smooth random contents, 8 or
/// 16 bits, as if read from a PNG file.
pub fn image(rng: &mut Rng, width: u32, height: u32, bits: u8) -> ImageFile {
    let max = if bits == 16 { 65535.0 } else { 255.0 };
    let phase: [f64; 8] = std::array::from_fn(|_| rng.range(0.0, 6.3));
    let texels = (0..width * height)
        .map(|k| {
            let (x, y) = (f64::from(k % width), f64::from(k / width));
            std::array::from_fn(|c| {
                let v = 0.5
                    + 0.3 * (0.7 * x + phase[c]).sin() * (0.5 * y + phase[c + 4]).cos()
                    + 0.2 * rng.unit()
                    - 0.1;
                (v.clamp(0.0, 1.0) * max).round() as u16
            })
        })
        .collect();
    ImageFile {
        path: format!("random_{width}x{height}_{bits}.png"),
        resolved: format!("random_{width}x{height}_{bits}.png").into(),
        decoded: Arc::new(Decoded {
            width,
            height,
            bits,
            color_type: ColorType::Rgba,
            texels,
        }),
    }
}

/// A random sampling declaration.
pub fn sampling(rng: &mut Rng) -> Sampling {
    let address = [
        Address::Repeat,
        Address::ClampToEdge,
        Address::MirroredRepeat,
    ];
    Sampling {
        filter: rng.pick(&[Filter::Nearest, Filter::Linear]),
        mipmaps: rng.pick(&[Mipmaps::None, Mipmaps::Nearest, Mipmaps::Linear]),
        address: [rng.pick(&address), rng.pick(&address)],
        color_space: rng.pick(&[ColorSpace::Srgb, ColorSpace::Linear]),
    }
}

/// A random 2D map: a bare pattern (the old form), or a declaration of a
/// pattern or an image (any size, 8 or 16 bits).
pub fn map(rng: &mut Rng) -> Map {
    match rng.below(3) {
        0 => {
            let size = size(rng);
            Map::pattern(pattern(rng, size))
        }
        1 => {
            let size = size(rng);
            Map::declared(Source::Pattern(pattern(rng, size)), sampling(rng))
        }
        _ => {
            let (w, h) = (1 + rng.below(40) as u32, 1 + rng.below(40) as u32);
            let bits = if rng.chance(0.3) { 16 } else { 8 };
            Map::declared(Source::Image(image(rng, w, h, bits)), sampling(rng))
        }
    }
}

/// A random cube map: six square patterns (the old form, or declared), or
/// six square images, filtered any way.
pub fn cube(rng: &mut Rng) -> Environment {
    let n = 1 << rng.below(5);
    match rng.below(3) {
        0 => Environment::cube((0..6).map(|_| pattern(rng, [n, n])).collect()),
        1 => Environment {
            faces: (0..6)
                .map(|_| Source::Pattern(pattern(rng, [n, n])))
                .collect(),
            sampling: Sampling {
                address: [Address::ClampToEdge; 2],
                ..sampling(rng)
            },
            bare: false,
        },
        _ => {
            let n = 1 + rng.below(24) as u32;
            Environment {
                faces: (0..6).map(|_| Source::Image(image(rng, n, n, 8))).collect(),
                sampling: Sampling {
                    address: [Address::ClampToEdge; 2],
                    ..sampling(rng)
                },
                bare: false,
            }
        }
    }
}

/// A quad of fragments: `base` and its neighbours one screen pixel to the
/// right and down, where a pixel moves the position by `dp` and the
/// texture coordinate by `duv` (each `[∂/∂x, ∂/∂y]`), the normal with the
/// position (a slightly curved surface). Lane order `(x, y)`,
/// `(x + 1, y)`, `(x, y + 1)`, `(x + 1, y + 1)`.
pub fn quad(
    base: (Sample, Surface),
    dp: [[f64; 3]; 2],
    duv: [[f64; 2]; 2],
    curvature: f64,
) -> [(Sample, Surface); 4] {
    std::array::from_fn(|k| {
        let (sx, sy) = ((k & 1) as f64, (k >> 1) as f64);
        let (sample, surface) = base;
        let step = |c: usize| sx * dp[0][c] + sy * dp[1][c];
        let position = std::array::from_fn(|c| sample.position[c] + step(c));
        let normal = std::array::from_fn(|c| sample.normal[c] + curvature * step(c));
        let texcoord =
            std::array::from_fn(|c| surface.texcoord[c] + sx * duv[0][c] + sy * duv[1][c]);
        (
            Sample { position, normal },
            Surface {
                texcoord,
                tangent: surface.tangent,
            },
        )
    })
}
