//! Texture data: the texels a map's source gives (a PNG file or one of the
//! spec's patterns), in the format they are uploaded in, with their mip
//! chain.
//!
//! A map's declaration (`spec::Map`) says how it is sampled; its source
//! gives the texels the previews, the GPU check and the generated
//! bindings use by default. [`Image`] is those texels as a GPU holds
//! them: a [`Format`], and every level of every layer in it. The shaders
//! do not depend on any of it: whatever texture the application binds is
//! sampled under the declaration's sampler.
//!
//! The format follows the source and the declaration (`docs/abi.md`,
//! "Texture formats"):
//!
//! | source | `color_space` | format |
//! |---|---|---|
//! | 8-bit PNG | `Srgb` | `Rgba8UnormSrgb`: the GPU decodes each texel before filtering |
//! | 8-bit PNG | `Linear` | `Rgba8Unorm` |
//! | 16-bit PNG | `Linear` | `Rgba16Unorm` |
//! | 16-bit PNG, a pattern | `Srgb` | decoded to linear here, then as a float source |
//! | a pattern | `Linear` | `Rgba32Float` when nothing filters, else `Rgba16Float` |
//!
//! Float texels are exact in `Rgba32Float`, which is not filterable
//! without an optional feature; `Rgba16Float` is filterable everywhere
//! (WebGL2 included), and the texels are rounded to it here, so the
//! interpreter reads what the GPU reads.
//!
//! Mip levels (`mipmaps: Nearest | Linear`) are generated on the CPU
//! ([`mips`]): each level is a box filter of the one above it, in linear
//! space (an sRGB map is decoded, averaged and encoded again), rounded to
//! the format. PNG carries no mip levels.

pub mod mips;
pub mod png;
pub mod srgb;

#[cfg(test)]
mod png_tests;

use std::fmt;

/// How a GPU stores the texels (the `wgpu::TextureFormat` of the same name).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// 8-bit unsigned normalised RGBA: `k / 255`.
    Rgba8Unorm,
    /// 8-bit sRGB-encoded RGB and linear alpha; the GPU decodes RGB with
    /// the sRGB EOTF before it filters.
    Rgba8UnormSrgb,
    /// 16-bit unsigned normalised RGBA: `k / 65535` (wgpu's
    /// `Features::TEXTURE_FORMAT_16BIT_NORM`).
    Rgba16Unorm,
    /// `f16` RGBA, filterable on every backend.
    Rgba16Float,
    /// `f32` RGBA, exact, not filterable (without wgpu's
    /// `Features::FLOAT32_FILTERABLE`).
    Rgba32Float,
}

impl Format {
    /// Its name in `wgpu::TextureFormat`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Rgba8Unorm => "Rgba8Unorm",
            Format::Rgba8UnormSrgb => "Rgba8UnormSrgb",
            Format::Rgba16Unorm => "Rgba16Unorm",
            Format::Rgba16Float => "Rgba16Float",
            Format::Rgba32Float => "Rgba32Float",
        }
    }

    /// Bytes per texel.
    pub fn texel_bytes(self) -> u32 {
        match self {
            Format::Rgba8Unorm | Format::Rgba8UnormSrgb => 4,
            Format::Rgba16Unorm | Format::Rgba16Float => 8,
            Format::Rgba32Float => 16,
        }
    }

    /// Whether its RGB is sRGB-encoded.
    pub fn is_srgb(self) -> bool {
        self == Format::Rgba8UnormSrgb
    }

    /// Whether a filtering sampler may read it without optional features.
    pub fn filterable(self) -> bool {
        self != Format::Rgba32Float
    }

    /// The bits of a normalised format (8 or 16), `None` for a float one.
    pub fn unorm_bits(self) -> Option<u32> {
        match self {
            Format::Rgba8Unorm | Format::Rgba8UnormSrgb => Some(8),
            Format::Rgba16Unorm => Some(16),
            Format::Rgba16Float | Format::Rgba32Float => None,
        }
    }
}

/// Texels as stored, layer by layer, each row-major from row 0.
#[derive(Clone, PartialEq)]
enum Texels {
    /// `Rgba8Unorm` and `Rgba8UnormSrgb`.
    U8(Vec<[u8; 4]>),
    /// `Rgba16Unorm`.
    U16(Vec<[u16; 4]>),
    /// `Rgba16Float` (values on the f16 grid) and `Rgba32Float` (the
    /// spec's exact values; the upload rounds them to f32).
    Float(Vec<[f64; 4]>),
}

impl Texels {
    fn len(&self) -> usize {
        match self {
            Texels::U8(t) => t.len(),
            Texels::U16(t) => t.len(),
            Texels::Float(t) => t.len(),
        }
    }
}

/// One mip level: every layer's texels at one size.
#[derive(Clone, PartialEq)]
pub struct Level {
    width: u32,
    height: u32,
    texels: Texels,
}

impl Level {
    /// `[width, height]` in texels.
    pub fn size(&self) -> [u32; 2] {
        [self.width, self.height]
    }
}

/// A texture's texels as a GPU holds them: a format, the layers (1, or a
/// cube's 6), and every mip level from level 0 (the full size) down.
#[derive(Clone, PartialEq)]
pub struct Image {
    format: Format,
    layers: u32,
    levels: Vec<Level>,
}

impl fmt::Debug for Image {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [w, h] = self.size();
        write!(
            f,
            "Image({w}×{h}, {} layer(s), {} level(s), {})",
            self.layers,
            self.levels.len(),
            self.format.name()
        )
    }
}

/// A map's texels before storage: a PNG's integers, or exact values.
#[derive(Clone, Debug, PartialEq)]
pub enum Texture {
    /// Normalised integers of `bits` (8 or 16), `0..2^bits`, as decoded.
    Unorm {
        /// 8 or 16.
        bits: u8,
        /// RGBA per texel, layer after layer, each row-major.
        texels: Vec<[u16; 4]>,
    },
    /// Values in [0, 1], exact.
    Float(Vec<[f64; 4]>),
}

/// How the texels are to be stored, from the declaration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Storage {
    /// Whether the source's RGB is sRGB-encoded (`color_space: Srgb`).
    pub srgb: bool,
    /// Whether the sampler filters (linear within a level or between
    /// levels): a float source is then stored as `Rgba16Float`.
    pub filtered: bool,
    /// Whether to generate the mip chain.
    pub mipmapped: bool,
}

impl Image {
    /// The image for texels of `width × height` in `layers` layers, stored
    /// as `storage` says (the format table in the module docs), with its
    /// mip chain when asked.
    pub fn new(width: u32, height: u32, layers: u32, texels: Texture, storage: Storage) -> Image {
        let n = (width * height * layers) as usize;
        let (format, texels) = match texels {
            Texture::Unorm { bits: 8, texels } if storage.srgb => (
                Format::Rgba8UnormSrgb,
                Texels::U8(texels.iter().map(|t| t.map(|c| c as u8)).collect()),
            ),
            Texture::Unorm { bits: 8, texels } => (
                Format::Rgba8Unorm,
                Texels::U8(texels.iter().map(|t| t.map(|c| c as u8)).collect()),
            ),
            Texture::Unorm { texels, .. } if !storage.srgb => {
                (Format::Rgba16Unorm, Texels::U16(texels))
            }
            Texture::Unorm { texels, .. } => {
                let values = texels
                    .iter()
                    .map(|t| t.map(|c| f64::from(c) / 65535.0))
                    .collect();
                float_texels(values, storage)
            }
            Texture::Float(values) => float_texels(values, storage),
        };
        assert_eq!(texels.len(), n, "one texel per pixel and layer");
        let base = Level {
            width,
            height,
            texels,
        };
        let mut image = Image {
            format,
            layers,
            levels: vec![base],
        };
        if storage.mipmapped {
            image.levels = mips::chain(&image);
        }
        image
    }

    /// An image from its stored levels, for tests that bind their own
    /// texels: each level `(width, height, texels)` holding every layer.
    ///
    /// # Panics
    ///
    /// When a level's texel count is not `width · height · layers`.
    pub fn from_levels(
        format: Format,
        layers: u32,
        levels: Vec<(u32, u32, Vec<[f64; 4]>)>,
    ) -> Image {
        let levels = levels
            .into_iter()
            .map(|(width, height, values)| {
                assert_eq!(values.len(), (width * height * layers) as usize);
                Level {
                    width,
                    height,
                    texels: store(format, values),
                }
            })
            .collect();
        Image {
            format,
            layers,
            levels,
        }
    }

    /// The format.
    pub fn format(&self) -> Format {
        self.format
    }

    /// 1, or 6 for a cube map.
    pub fn layers(&self) -> u32 {
        self.layers
    }

    /// Whether it is a cube map.
    pub fn is_cube(&self) -> bool {
        self.layers == 6
    }

    /// Level 0's `[width, height]`.
    pub fn size(&self) -> [u32; 2] {
        self.levels[0].size()
    }

    /// The number of mip levels.
    pub fn level_count(&self) -> u32 {
        self.levels.len() as u32
    }

    /// Level `level`'s `[width, height]`.
    pub fn level_size(&self, level: u32) -> [u32; 2] {
        self.levels[level as usize].size()
    }

    /// The texel at column `i`, row `j` of `layer` in `level`, as the
    /// format holds it: a normalised integer `k` as `k / (2ᵇ − 1)` (sRGB
    /// RGB still encoded), a float as its value.
    pub fn stored(&self, level: u32, layer: u32, i: u32, j: u32) -> [f64; 4] {
        let l = &self.levels[level as usize];
        let k = ((layer * l.height + j) * l.width + i) as usize;
        match &l.texels {
            Texels::U8(t) => t[k].map(|c| f64::from(c) / 255.0),
            Texels::U16(t) => t[k].map(|c| f64::from(c) / 65535.0),
            Texels::Float(t) => t[k],
        }
    }

    /// [`Image::stored`] with sRGB RGB decoded (exactly, in f64): the
    /// linear value a texel contributes to a filtered sample.
    pub fn texel(&self, level: u32, layer: u32, i: u32, j: u32) -> [f64; 4] {
        let c = self.stored(level, layer, i, j);
        if self.format.is_srgb() {
            [
                srgb::decode(c[0]),
                srgb::decode(c[1]),
                srgb::decode(c[2]),
                c[3],
            ]
        } else {
            c
        }
    }

    /// Replaces one stored texel (its value rounded to the format): for
    /// tests that bind a texture with one texel changed.
    pub fn set_stored(&mut self, level: u32, layer: u32, i: u32, j: u32, value: [f64; 4]) {
        let l = &mut self.levels[level as usize];
        let k = ((layer * l.height + j) * l.width + i) as usize;
        match &mut l.texels {
            Texels::U8(t) => t[k] = value.map(|c| (c * 255.0).round().clamp(0.0, 255.0) as u8),
            Texels::U16(t) => {
                t[k] = value.map(|c| (c * 65535.0).round().clamp(0.0, 65535.0) as u16)
            }
            Texels::Float(t) => t[k] = round_float(self.format, value),
        }
    }

    /// The bytes to upload, little-endian, in wgpu's
    /// `TextureDataOrder::LayerMajor`: each layer's levels from level 0,
    /// each level row-major from row 0, no row padding.
    pub fn bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        for layer in 0..self.layers {
            for l in &self.levels {
                let per_layer = (l.width * l.height) as usize;
                let range = layer as usize * per_layer..(layer as usize + 1) * per_layer;
                match &l.texels {
                    Texels::U8(t) => t[range].iter().for_each(|c| out.extend_from_slice(c)),
                    Texels::U16(t) => t[range]
                        .iter()
                        .flatten()
                        .for_each(|c| out.extend_from_slice(&c.to_le_bytes())),
                    Texels::Float(t) if self.format == Format::Rgba16Float => {
                        t[range].iter().flatten().for_each(|&c| {
                            out.extend_from_slice(&half::f16::from_f64(c).to_le_bytes())
                        })
                    }
                    Texels::Float(t) => t[range]
                        .iter()
                        .flatten()
                        .for_each(|&c| out.extend_from_slice(&(c as f32).to_le_bytes())),
                }
            }
        }
        out
    }
}

/// A float source in [`Format::Rgba32Float`] or, filtered,
/// [`Format::Rgba16Float`]; sRGB RGB decoded first.
fn float_texels(values: Vec<[f64; 4]>, storage: Storage) -> (Format, Texels) {
    let format = if storage.filtered {
        Format::Rgba16Float
    } else {
        Format::Rgba32Float
    };
    let values = values
        .into_iter()
        .map(|c| {
            let linear = if storage.srgb {
                [
                    srgb::decode(c[0]),
                    srgb::decode(c[1]),
                    srgb::decode(c[2]),
                    c[3],
                ]
            } else {
                c
            };
            round_float(format, linear)
        })
        .collect();
    (format, Texels::Float(values))
}

/// `value` on `format`'s grid: f16 for `Rgba16Float`, unchanged (exact)
/// for `Rgba32Float`.
fn round_float(format: Format, value: [f64; 4]) -> [f64; 4] {
    if format == Format::Rgba16Float {
        value.map(|c| half::f16::from_f64(c).to_f64())
    } else {
        value
    }
}

/// Stored values in `format`: normalised integers rounded to nearest.
fn store(format: Format, values: Vec<[f64; 4]>) -> Texels {
    match format.unorm_bits() {
        Some(8) => Texels::U8(
            values
                .iter()
                .map(|t| t.map(|c| (c * 255.0).round().clamp(0.0, 255.0) as u8))
                .collect(),
        ),
        Some(_) => Texels::U16(
            values
                .iter()
                .map(|t| t.map(|c| (c * 65535.0).round().clamp(0.0, 65535.0) as u16))
                .collect(),
        ),
        None => Texels::Float(values.into_iter().map(|c| round_float(format, c)).collect()),
    }
}
