//! The texture maps of a scene: each slot's sampling declaration (filter,
//! mipmaps, address modes, the texels' colour space) and the source of
//! its default texels (a PNG file or one of the patterns).
//!
//! A declaration is what the shaders depend on: they sample whatever
//! texture the application binds, of any size, under the sampler the
//! declaration describes. The source only gives the texels the previews,
//! the GPU check and the generated bindings use by default
//! ([`Map::image`]).

use std::sync::Arc;

use crate::texture::{self, png};

/// How the texels within one level are filtered (Vulkan's `VkFilter`,
/// for both magnification and minification).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Deserialize)]
pub enum Filter {
    /// The texel the coordinate falls in.
    Nearest,
    /// The bilinear blend of the 2 × 2 texels around the coordinate.
    Linear,
}

/// Whether a map has mip levels, and how a sample blends them (Vulkan's
/// `VkSamplerMipmapMode`; `None` clamps the level of detail to 0).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mipmaps {
    /// Level 0 only.
    None,
    /// The nearest level.
    Nearest,
    /// The blend of the two nearest levels (with `filter: Linear`,
    /// trilinear filtering).
    Linear,
}

/// What a coordinate outside [0, 1] reads (Vulkan's `VkSamplerAddressMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Deserialize)]
pub enum Address {
    /// The texture repeats.
    Repeat,
    /// The edge texels extend outwards.
    ClampToEdge,
    /// The texture repeats, every other copy mirrored.
    MirroredRepeat,
}

/// How a map's texel values encode their colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Deserialize)]
pub enum ColorSpace {
    /// sRGB-encoded (IEC 61966-2-1), as colour images are: decoded to
    /// linear before filtering and lighting.
    Srgb,
    /// Linear values, as normal and height maps are.
    Linear,
}

/// The scene's colour output (`output`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Deserialize)]
pub enum Output {
    /// The linear colour, as GL's equation gives it (for a float or
    /// `*Srgb` target, which encodes on write).
    #[default]
    Linear,
    /// The colour's RGB encoded with the sRGB OETF in the shader, for a
    /// UNORM framebuffer that is displayed as sRGB.
    Srgb,
}

/// A map's slot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Slot {
    /// `textures.diffuse`.
    Diffuse,
    /// `textures.specular`.
    Specular,
    /// `textures.normal`.
    Normal,
    /// `textures.bump`.
    Bump,
    /// `textures.environment`.
    Environment,
}

impl Slot {
    /// Every slot, in binding order.
    pub const ALL: [Slot; 5] = [
        Slot::Diffuse,
        Slot::Specular,
        Slot::Normal,
        Slot::Bump,
        Slot::Environment,
    ];

    /// The field name in `textures`.
    pub fn field(self) -> &'static str {
        match self {
            Slot::Diffuse => "diffuse",
            Slot::Specular => "specular",
            Slot::Normal => "normal",
            Slot::Bump => "bump",
            Slot::Environment => "environment",
        }
    }

    /// The colour space a declaration takes when it names none: `Srgb`
    /// for the colour maps, `Linear` for the normal and height maps.
    pub fn default_color_space(self) -> ColorSpace {
        match self {
            Slot::Diffuse | Slot::Specular | Slot::Environment => ColorSpace::Srgb,
            Slot::Normal | Slot::Bump => ColorSpace::Linear,
        }
    }
}

/// A map's sampling declaration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sampling {
    /// The filter within a level.
    pub filter: Filter,
    /// The mip levels and their blend.
    pub mipmaps: Mipmaps,
    /// The address modes along `u` and `v` (a cube map ignores them, as
    /// Vulkan does).
    pub address: [Address; 2],
    /// The colour space of the texels.
    pub color_space: ColorSpace,
}

impl Sampling {
    /// What a map written as a bare pattern (`diffuse: Checker(...)`, the
    /// form before declarations) means: nearest, no mipmaps, repeating,
    /// linear texels.
    pub const PATTERN: Sampling = Sampling {
        filter: Filter::Nearest,
        mipmaps: Mipmaps::None,
        address: [Address::Repeat; 2],
        color_space: ColorSpace::Linear,
    };

    /// A `Map(...)` declaration's defaults in `slot`: trilinear,
    /// repeating, the slot's colour space.
    pub fn declared(slot: Slot) -> Sampling {
        Sampling {
            filter: Filter::Linear,
            mipmaps: Mipmaps::Linear,
            address: [Address::Repeat; 2],
            color_space: slot.default_color_space(),
        }
    }

    /// Whether a sample blends texels: linear within a level or between
    /// levels (a filtering sampler, and a filterable format).
    pub fn filters(&self) -> bool {
        self.filter == Filter::Linear || self.mipmaps == Mipmaps::Linear
    }

    /// How the default texels are stored for this declaration.
    pub fn storage(&self) -> texture::Storage {
        texture::Storage {
            srgb: self.color_space == ColorSpace::Srgb,
            filtered: self.filters(),
            mipmapped: self.mipmaps != Mipmaps::None,
        }
    }
}

/// A PNG file a map's texels come from.
#[derive(Clone, Debug, PartialEq)]
pub struct ImageFile {
    /// The path as the spec writes it (relative to the spec file's folder).
    pub path: String,
    /// The path it was read from.
    pub resolved: std::path::PathBuf,
    /// Its decoded pixels.
    pub decoded: Arc<png::Decoded>,
}

/// Where a map's default texels come from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// One of the spec's patterns.
    Pattern(Texture),
    /// A PNG file (`Image("maps/bricks.png")`).
    Image(ImageFile),
}

impl Source {
    /// `[width, height]` in texels.
    pub fn size(&self) -> [u32; 2] {
        match self {
            Source::Pattern(t) => t.size(),
            Source::Image(file) => [file.decoded.width, file.decoded.height],
        }
    }

    /// The texels, before they are stored in a format.
    fn texture(&self) -> texture::Texture {
        match self {
            Source::Pattern(t) => texture::Texture::Float(t.texels()),
            Source::Image(file) => texture::Texture::Unorm {
                bits: file.decoded.bits,
                texels: file.decoded.texels.clone(),
            },
        }
    }

    /// The image file, for a source that is one.
    pub fn file(&self) -> Option<&ImageFile> {
        match self {
            Source::Image(file) => Some(file),
            Source::Pattern(_) => None,
        }
    }
}

/// A 2D map: its sampling declaration and the source of its texels.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    /// The default texels.
    pub source: Source,
    /// How it is sampled.
    pub sampling: Sampling,
    /// Whether the spec writes it as a bare pattern (the old form,
    /// [`Sampling::PATTERN`]); it decides where the pattern's fields are.
    pub bare: bool,
}

impl Map {
    /// A bare pattern, with the old form's meaning ([`Sampling::PATTERN`]).
    pub fn pattern(texture: Texture) -> Map {
        Map {
            source: Source::Pattern(texture),
            sampling: Sampling::PATTERN,
            bare: true,
        }
    }

    /// A declaration of `source` sampled as `sampling`.
    pub fn declared(source: Source, sampling: Sampling) -> Map {
        Map {
            source,
            sampling,
            bare: false,
        }
    }

    /// The default texels as the GPU holds them, mip chain included.
    pub fn image(&self) -> texture::Image {
        let [width, height] = self.source.size();
        texture::Image::new(
            width,
            height,
            1,
            self.source.texture(),
            self.sampling.storage(),
        )
    }

    /// The field path of its source's fields: the slot itself for a bare
    /// pattern, else the slot's `source`.
    pub fn source_path(&self, slot: &str) -> String {
        if self.bare {
            slot.to_owned()
        } else {
            format!("{slot}.source")
        }
    }
}

/// An environment cube map (`textures.environment`): six square faces of
/// one size in Vulkan's layer order `+x, −x, +y, −y, +z, −z`, and how it is
/// sampled (its address modes are unused: a cube map's edges are seamless).
#[derive(Clone, Debug, PartialEq)]
pub struct Environment {
    /// The faces.
    pub faces: Vec<Source>,
    /// How it is sampled.
    pub sampling: Sampling,
    /// Whether the spec writes it as `Cube(faces: [...])` of patterns, the
    /// old form ([`Sampling::PATTERN`]), rather than `CubeMap(...)`.
    pub bare: bool,
}

impl Environment {
    /// The old form, `Cube(faces: [...])`: six patterns, nearest.
    pub fn cube(faces: Vec<Texture>) -> Environment {
        Environment {
            faces: faces.into_iter().map(Source::Pattern).collect(),
            sampling: Sampling {
                address: [Address::ClampToEdge; 2],
                ..Sampling::PATTERN
            },
            bare: true,
        }
    }

    /// The cube's faces, `+x, −x, +y, −y, +z, −z`.
    pub fn faces(&self) -> &[Source] {
        &self.faces
    }

    /// The default texels as the GPU holds them: 6 layers, mip chain included.
    pub fn image(&self) -> texture::Image {
        let [size, _] = self.faces[0].size();
        let texels = match self.faces.iter().map(Source::texture).collect::<Vec<_>>() {
            faces
                if faces
                    .iter()
                    .all(|f| matches!(f, texture::Texture::Float(_))) =>
            {
                texture::Texture::Float(
                    faces
                        .into_iter()
                        .flat_map(|f| match f {
                            texture::Texture::Float(t) => t,
                            texture::Texture::Unorm { .. } => unreachable!("all float"),
                        })
                        .collect(),
                )
            }
            faces => unorm_faces(faces),
        };
        texture::Image::new(size, size, 6, texels, self.sampling.storage())
    }
}

/// Six faces as one normalised source: faces of mixed kinds (a pattern
/// beside a PNG, 8 bits beside 16) are promoted to 16 bits.
fn unorm_faces(faces: Vec<texture::Texture>) -> texture::Texture {
    let bits = if faces
        .iter()
        .all(|f| matches!(f, texture::Texture::Unorm { bits: 8, .. }))
    {
        8
    } else {
        16
    };
    let texels = faces
        .into_iter()
        .flat_map(|f| match f {
            texture::Texture::Unorm { bits: 8, texels } if bits == 16 => texels
                .iter()
                .map(|t| t.map(|c| c * 257))
                .collect::<Vec<_>>(),
            texture::Texture::Unorm { texels, .. } => texels,
            texture::Texture::Float(t) => t
                .iter()
                .map(|c| c.map(|x| (x * 65535.0).round() as u16))
                .collect(),
        })
        .collect();
    texture::Texture::Unorm { bits, texels }
}

/// The texture maps that modulate the material (`textures: (...)`), each
/// optional. A scene with none compiles exactly as it would without the field.
#[derive(Clone, Debug, PartialEq)]
pub struct Textures {
    /// The diffuse ("decal") map: its RGB modulates `a_cm` and `d_cm`, its
    /// alpha the material's alpha.
    pub diffuse: Option<Map>,
    /// The specular map: its RGB modulates `s_cm`.
    pub specular: Option<Map>,
    /// The tangent-space normal map: its RGB encodes the normal as
    /// `2 · rgb − 1` in the (tangent, bitangent, normal) frame.
    pub normal: Option<Map>,
    /// A height field (its red channel) that perturbs the normal by
    /// Blinn's bump mapping, with slopes from texel differences.
    pub bump: Option<Map>,
    /// The bump map's height scale: a texel value of 1 is `bump_scale`
    /// texel widths (of level 0) high. Initially 1.
    pub bump_scale: f64,
    /// An environment cube map, sampled by the reflection vector
    /// `R = I − 2(I·N)N` and added to the lit colour.
    pub environment: Option<Environment>,
    /// The reflectivity colour that modulates the environment's RGB
    /// (its alpha is unused). Initially `(1, 1, 1, 1)`.
    pub reflectivity: [f64; 4],
}

impl Default for Textures {
    /// No maps, and a bump scale of 1.
    fn default() -> Self {
        Textures {
            diffuse: None,
            specular: None,
            normal: None,
            bump: None,
            bump_scale: 1.0,
            environment: None,
            reflectivity: [1.0; 4],
        }
    }
}

impl Textures {
    /// Whether the shaders read the texture coordinate: a diffuse,
    /// specular, normal or bump map (an environment map alone does not).
    pub fn uses_texcoord(&self) -> bool {
        self.diffuse.is_some() || self.specular.is_some() || self.uses_tangent()
    }

    /// Whether the shaders read the tangent: a normal or bump map.
    pub fn uses_tangent(&self) -> bool {
        self.normal.is_some() || self.bump.is_some()
    }

    /// How many maps the scene has, the environment included.
    pub fn count(&self) -> u32 {
        [
            self.diffuse.is_some(),
            self.specular.is_some(),
            self.normal.is_some(),
            self.bump.is_some(),
            self.environment.is_some(),
        ]
        .into_iter()
        .map(u32::from)
        .sum()
    }

    /// Whether the scene has any map.
    pub fn any(&self) -> bool {
        self.diffuse.is_some()
            || self.specular.is_some()
            || self.normal.is_some()
            || self.bump.is_some()
            || self.environment.is_some()
    }

    /// The 2D map in `slot` (`None` for the environment's).
    pub fn map(&self, slot: Slot) -> Option<&Map> {
        match slot {
            Slot::Diffuse => self.diffuse.as_ref(),
            Slot::Specular => self.specular.as_ref(),
            Slot::Normal => self.normal.as_ref(),
            Slot::Bump => self.bump.as_ref(),
            Slot::Environment => None,
        }
    }

    /// The slots that hold a map, in binding order.
    pub fn slots(&self) -> Vec<Slot> {
        Slot::ALL
            .into_iter()
            .filter(|&s| {
                self.map(s).is_some() || (s == Slot::Environment && self.environment.is_some())
            })
            .collect()
    }

    /// Each declared map's sampling, in binding order.
    pub fn samplings(&self) -> Vec<(Slot, Sampling)> {
        self.slots()
            .into_iter()
            .map(|s| match self.map(s) {
                Some(map) => (s, map.sampling),
                None => (s, self.environment.as_ref().expect("in slots").sampling),
            })
            .collect()
    }

    /// Each declared map's default texels as the GPU holds them, in
    /// binding order (the order of `ir::Program::textures`).
    pub fn images(&self) -> Vec<texture::Image> {
        self.slots()
            .into_iter()
            .map(|s| match self.map(s) {
                Some(map) => map.image(),
                None => self.environment.as_ref().expect("in slots").image(),
            })
            .collect()
    }

    /// The image files the maps read, in binding order (a cube's faces in
    /// layer order), for a build script's `rerun-if-changed`.
    pub fn files(&self) -> Vec<&ImageFile> {
        let mut out: Vec<&ImageFile> = [&self.diffuse, &self.specular, &self.normal, &self.bump]
            .into_iter()
            .flatten()
            .filter_map(|m| m.source.file())
            .collect();
        if let Some(e) = &self.environment {
            out.extend(e.faces.iter().filter_map(Source::file));
        }
        out
    }
}

/// The largest width or height of a pattern, in texels.
pub const MAX_TEXTURE_SIZE: u32 = 256;

/// A pattern's texels, described in the spec: a procedural pattern or the
/// texels themselves. Texel `(i, j)` is column `i` (along `u`) of row `j`
/// (along `v`); row 0 is at `v` in `[0, 1/height)`.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Texture {
    /// A checkerboard of single texels: texel `(i, j)` is `a` when `i + j`
    /// is even, else `b`.
    Checker {
        /// `(width, height)` in texels.
        size: [u32; 2],
        /// The colour of texel (0, 0).
        a: [f64; 4],
        /// The other colour.
        b: [f64; 4],
    },
    /// A ramp along `u`: texel `(i, j)` is `from + (to − from) · i / (width − 1)`
    /// (`from` when the width is 1), the same in every row.
    Gradient {
        /// `(width, height)` in texels.
        size: [u32; 2],
        /// The colour of column 0.
        from: [f64; 4],
        /// The colour of the last column.
        to: [f64; 4],
    },
    /// The texels themselves, row by row from row 0: `width × height` colours.
    Texels {
        /// `(width, height)` in texels.
        size: [u32; 2],
        /// The colours, `texels[j * width + i]` for texel `(i, j)`.
        texels: Vec<[f64; 4]>,
    },
}

impl Texture {
    /// `(width, height)` in texels.
    pub fn size(&self) -> [u32; 2] {
        match *self {
            Texture::Checker { size, .. }
            | Texture::Gradient { size, .. }
            | Texture::Texels { size, .. } => size,
        }
    }

    /// Every texel, row-major from row 0 (`width × height` of them).
    pub fn texels(&self) -> Vec<[f64; 4]> {
        let [width, height] = self.size().map(|n| n as usize);
        match self {
            Texture::Texels { texels, .. } => texels.clone(),
            Texture::Checker { a, b, .. } => (0..width * height)
                .map(|k| {
                    if (k % width + k / width) % 2 == 0 {
                        *a
                    } else {
                        *b
                    }
                })
                .collect(),
            Texture::Gradient { from, to, .. } => (0..width * height)
                .map(|k| {
                    let t = if width == 1 {
                        0.0
                    } else {
                        (k % width) as f64 / (width - 1) as f64
                    };
                    std::array::from_fn(|c| from[c] + (to[c] - from[c]) * t)
                })
                .collect(),
        }
    }
}
