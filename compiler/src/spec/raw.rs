//! The spec exactly as written: every field optional, before defaults are applied.
//!
//! The serde names are the ones a spec may write before `(`: `Scene(...)`,
//! `Material(...)` and `Light(...)`. Writing no name at all is also accepted.

use serde::Deserialize;

/// A `Scene(...)` as written in RON.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Scene", deny_unknown_fields)]
pub struct RawScene {
    /// `PerVertex` or `PerFragment`.
    pub shading: Option<super::Shading>,
    /// `BlinnPhong`, `Phong` or `Lambert`.
    pub model: Option<super::Model>,
    /// `Exact`, `Fast`, `Approximate` or `Half`.
    pub accuracy: Option<super::Accuracy>,
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`.
    pub local_viewer: Option<bool>,
    /// `GL_LIGHT_MODEL_TWO_SIDE`.
    pub two_side: Option<bool>,
    /// `GL_SEPARATE_SPECULAR_COLOR`.
    pub separate_specular: Option<bool>,
    /// `GL_LIGHT_MODEL_AMBIENT`.
    pub scene_ambient: Option<[f64; 4]>,
    /// `GL_NORMALIZE` (`true`), or `GL_RESCALE_NORMAL` (`Rescale`).
    pub normalize: Option<RawNormalize>,
    /// The default model-view matrix, column-major.
    pub model_view: Option<[[f64; 4]; 4]>,
    /// The front material.
    pub front: Option<RawMaterial>,
    /// The back material.
    pub back: Option<RawMaterial>,
    /// The lights.
    pub lights: Option<Vec<RawLight>>,
    /// Field paths of the runtime parameters.
    pub dynamic: Option<Vec<String>>,
    /// `GL_FOG`, with its mode and parameters.
    pub fog: Option<RawFog>,
    /// The texture maps.
    pub textures: Option<RawTextures>,
    /// `Linear` or `Srgb`.
    pub output: Option<super::Output>,
    /// The declared input ranges.
    pub ranges: Option<RawRanges>,
    /// The shader ABI's choices.
    pub abi: Option<RawAbi>,
}

/// The ABI's choices as written (`abi: (...)`; `docs/abi.md`).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Abi", deny_unknown_fields)]
pub struct RawAbi {
    /// The module form's prefix.
    pub prefix: Option<String>,
    /// The module form's `#define_import_path`.
    pub import_path: Option<String>,
    /// The entry points' names.
    pub entry_points: Option<RawEntryPoints>,
    /// The vertex attributes.
    pub attributes: Option<RawAttributes>,
    /// lightc's uniform block.
    pub uniforms: Option<RawUniforms>,
    /// The sampler and the texture maps.
    pub textures: Option<RawTextureBindings>,
    /// `Block`, or `User(...)`.
    pub transforms: Option<RawTransforms>,
}

/// The entry points' names as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "EntryPoints", deny_unknown_fields)]
pub struct RawEntryPoints {
    /// The vertex entry point.
    pub vertex: Option<String>,
    /// The fragment entry point.
    pub fragment: Option<String>,
}

/// The vertex attributes as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Attributes", deny_unknown_fields)]
pub struct RawAttributes {
    /// The position.
    pub position: Option<RawAttribute>,
    /// The normal.
    pub normal: Option<RawAttribute>,
    /// The texture coordinate.
    pub texcoord: Option<RawAttribute>,
    /// The tangent.
    pub tangent: Option<RawAttribute>,
}

/// One attribute as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Attribute", deny_unknown_fields)]
pub struct RawAttribute {
    /// The shader location.
    pub location: Option<u32>,
    /// The buffer format.
    pub format: Option<crate::abi::VertexFormat>,
}

/// lightc's uniform block as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Uniforms", deny_unknown_fields)]
pub struct RawUniforms {
    /// The bind group.
    pub group: Option<u32>,
    /// The binding.
    pub binding: Option<u32>,
    /// The struct's name.
    pub struct_name: Option<String>,
    /// The prefix of every member's name.
    pub member_prefix: Option<String>,
}

/// The texture bindings as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "TextureBindings", deny_unknown_fields)]
pub struct RawTextureBindings {
    /// The bind group.
    pub group: Option<u32>,
    /// The sampler's binding.
    pub sampler: Option<u32>,
    /// The first map's binding.
    pub first_binding: Option<u32>,
}

/// Where the transforms come from, as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum RawTransforms {
    /// lightc's uniform block.
    Block,
    /// The application's struct.
    User {
        /// Its bind group.
        group: u32,
        /// Its binding.
        binding: u32,
        /// Its name.
        struct_name: String,
        /// The model-view member's name.
        model_view: Option<String>,
        /// The projection member's name.
        projection: Option<String>,
        /// The normal matrix member's name.
        normal_matrix: Option<String>,
    },
}

/// `normalize` as written: `true` or `false` (GL's `GL_NORMALIZE`), or
/// `Rescale` (`GL_RESCALE_NORMAL`). Untagged, so that ron hands the bare
/// name `Rescale` over as a string (it reads `true` and `false` as booleans).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(untagged)]
pub enum RawNormalize {
    /// `true` or `false`.
    Flag(bool),
    /// `Rescale`.
    Mode(NormalizeMode),
}

/// The named `normalize` choices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum NormalizeMode {
    /// `GL_RESCALE_NORMAL`.
    Rescale,
}

/// The declared input ranges as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Ranges", deny_unknown_fields)]
pub struct RawRanges {
    /// The object-space position box: least and greatest corners.
    pub position: Option<[[f64; 3]; 2]>,
    /// The object-space normal's length, `(lo, hi)`.
    pub normal_length: Option<[f64; 2]>,
    /// The largest angle between one primitive's normals, in degrees.
    pub normal_spread: Option<f64>,
    /// The model-view's scales, `(lo, hi)`.
    pub model_view_scale: Option<[f64; 2]>,
    /// The eye-space distance, `(lo, hi)`.
    pub eye_distance: Option<[f64; 2]>,
    /// The eye-space depth `−z`, `(lo, hi)`.
    pub eye_depth: Option<[f64; 2]>,
}

/// Fog as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Fog", deny_unknown_fields)]
pub struct RawFog {
    /// `GL_FOG_MODE`.
    pub mode: Option<super::FogMode>,
    /// `GL_FOG_DENSITY`.
    pub density: Option<f64>,
    /// `GL_FOG_START`.
    pub start: Option<f64>,
    /// `GL_FOG_END`.
    pub end: Option<f64>,
    /// `GL_FOG_COLOR`.
    pub color: Option<[f64; 4]>,
}

/// The texture maps as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Textures", deny_unknown_fields)]
pub struct RawTextures {
    /// The diffuse map.
    pub diffuse: Option<RawMap>,
    /// The specular map.
    pub specular: Option<RawMap>,
    /// The tangent-space normal map.
    pub normal: Option<RawMap>,
    /// The bump map's height field.
    pub bump: Option<RawMap>,
    /// The bump map's height scale.
    pub bump_scale: Option<f64>,
    /// The environment cube map.
    pub environment: Option<RawEnvironment>,
    /// The environment's reflectivity colour.
    pub reflectivity: Option<[f64; 4]>,
}

/// A 2D map as written: a bare pattern (the old form), or a declaration.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum RawMap {
    /// A bare checkerboard.
    Checker {
        /// `(width, height)`.
        size: [u32; 2],
        /// Texel (0, 0)'s colour.
        a: [f64; 4],
        /// The other colour.
        b: [f64; 4],
    },
    /// A bare ramp along `u`.
    Gradient {
        /// `(width, height)`.
        size: [u32; 2],
        /// Column 0's colour.
        from: [f64; 4],
        /// The last column's colour.
        to: [f64; 4],
    },
    /// Bare texels.
    Texels {
        /// `(width, height)`.
        size: [u32; 2],
        /// The colours, row by row.
        texels: Vec<[f64; 4]>,
    },
    /// A sampling declaration.
    Map {
        /// The default texels.
        source: Option<RawSource>,
        /// `Nearest` or `Linear`.
        filter: Option<super::Filter>,
        /// `None`, `Nearest` or `Linear`.
        #[serde(default)]
        mipmaps: RawMipmaps,
        /// Both address modes.
        address: Option<super::Address>,
        /// The address mode along `u`.
        address_u: Option<super::Address>,
        /// The address mode along `v`.
        address_v: Option<super::Address>,
        /// `Srgb` or `Linear`.
        color_space: Option<super::ColorSpace>,
    },
}

/// A map's source as written: a PNG path or a pattern.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum RawSource {
    /// A PNG file, relative to the spec file's folder.
    Image(String),
    /// A checkerboard.
    Checker {
        /// `(width, height)`.
        size: [u32; 2],
        /// Texel (0, 0)'s colour.
        a: [f64; 4],
        /// The other colour.
        b: [f64; 4],
    },
    /// A ramp along `u`.
    Gradient {
        /// `(width, height)`.
        size: [u32; 2],
        /// Column 0's colour.
        from: [f64; 4],
        /// The last column's colour.
        to: [f64; 4],
    },
    /// The texels.
    Texels {
        /// `(width, height)`.
        size: [u32; 2],
        /// The colours, row by row.
        texels: Vec<[f64; 4]>,
    },
}

/// `mipmaps` as written. `None` is a variant here, not an absent value
/// (RON's `IMPLICIT_SOME` would read a bare `None` as one), so the field
/// is not an `Option`; `Unset` is what a left-out field defaults to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
pub enum RawMipmaps {
    /// Level 0 only.
    None,
    /// The nearest level.
    Nearest,
    /// A blend of the two nearest.
    Linear,
    /// Left out.
    #[default]
    #[serde(skip)]
    Unset,
}

/// An environment map as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum RawEnvironment {
    /// The old form: six patterns, sampled nearest.
    Cube {
        /// `+x, −x, +y, −y, +z, −z`.
        faces: Vec<super::Texture>,
    },
    /// A sampling declaration.
    CubeMap {
        /// `+x, −x, +y, −y, +z, −z`.
        faces: Option<Vec<RawSource>>,
        /// `Nearest` or `Linear`.
        filter: Option<super::Filter>,
        /// `None`, `Nearest` or `Linear`.
        #[serde(default)]
        mipmaps: RawMipmaps,
        /// `Srgb` or `Linear`.
        color_space: Option<super::ColorSpace>,
    },
}

/// A material as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Material", deny_unknown_fields)]
pub struct RawMaterial {
    /// `GL_AMBIENT`.
    pub ambient: Option<[f64; 4]>,
    /// `GL_DIFFUSE`.
    pub diffuse: Option<[f64; 4]>,
    /// `GL_SPECULAR`.
    pub specular: Option<[f64; 4]>,
    /// `GL_EMISSION`.
    pub emission: Option<[f64; 4]>,
    /// `GL_SHININESS`.
    pub shininess: Option<f64>,
}

/// A light as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Light", deny_unknown_fields)]
pub struct RawLight {
    /// `GL_POSITION`.
    pub position: Option<[f64; 4]>,
    /// `GL_AMBIENT`.
    pub ambient: Option<[f64; 4]>,
    /// `GL_DIFFUSE`.
    pub diffuse: Option<[f64; 4]>,
    /// `GL_SPECULAR`.
    pub specular: Option<[f64; 4]>,
    /// `GL_SPOT_DIRECTION`.
    pub spot_direction: Option<[f64; 3]>,
    /// `GL_SPOT_EXPONENT`.
    pub spot_exponent: Option<f64>,
    /// `GL_SPOT_CUTOFF`.
    pub spot_cutoff: Option<f64>,
    /// `GL_CONSTANT_ATTENUATION`.
    pub constant_attenuation: Option<f64>,
    /// `GL_LINEAR_ATTENUATION`.
    pub linear_attenuation: Option<f64>,
    /// `GL_QUADRATIC_ATTENUATION`.
    pub quadratic_attenuation: Option<f64>,
    /// `Point`, `Area(...)` or `Linear(...)`.
    pub shape: Option<super::LightShape>,
}
