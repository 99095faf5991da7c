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
    /// `GL_NORMALIZE`.
    pub normalize: Option<bool>,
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
    pub diffuse: Option<super::Texture>,
    /// The specular map.
    pub specular: Option<super::Texture>,
    /// The tangent-space normal map.
    pub normal: Option<super::Texture>,
    /// The bump map's height field.
    pub bump: Option<super::Texture>,
    /// The bump map's height scale.
    pub bump_scale: Option<f64>,
    /// The environment cube map.
    pub environment: Option<super::Environment>,
    /// The environment's reflectivity colour.
    pub reflectivity: Option<[f64; 4]>,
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
