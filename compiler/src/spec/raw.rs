//! The spec exactly as written: every field optional, before defaults are applied.

use serde::Deserialize;

/// A `Scene(...)` as written in RON.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename = "Scene", deny_unknown_fields)]
pub struct RawScene {
    pub shading: Option<super::Shading>,
    pub model: Option<super::Model>,
    pub local_viewer: Option<bool>,
    pub two_side: Option<bool>,
    pub separate_specular: Option<bool>,
    pub scene_ambient: Option<[f64; 4]>,
    pub normalize: Option<bool>,
    pub model_view: Option<[[f64; 4]; 4]>,
    pub front: Option<RawMaterial>,
    pub back: Option<RawMaterial>,
    pub lights: Option<Vec<RawLight>>,
}

/// A material as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterial {
    pub ambient: Option<[f64; 4]>,
    pub diffuse: Option<[f64; 4]>,
    pub specular: Option<[f64; 4]>,
    pub emission: Option<[f64; 4]>,
    pub shininess: Option<f64>,
}

/// A light as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLight {
    pub position: Option<[f64; 4]>,
    pub ambient: Option<[f64; 4]>,
    pub diffuse: Option<[f64; 4]>,
    pub specular: Option<[f64; 4]>,
    pub spot_direction: Option<[f64; 3]>,
    pub spot_exponent: Option<f64>,
    pub spot_cutoff: Option<f64>,
    pub constant_attenuation: Option<f64>,
    pub linear_attenuation: Option<f64>,
    pub quadratic_attenuation: Option<f64>,
}
