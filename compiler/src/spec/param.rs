//! Runtime parameters: spec values that become uniforms instead of constants.
//!
//! A scene lists them by field path in `dynamic`:
//!
//! ```ron
//! dynamic: ["lights[0].position", "front.shininess", "lights[1]"],
//! ```
//!
//! A path names one numeric field, or a whole light or material (all its
//! numeric fields), or `scene_ambient`. The spec's value is the uniform's
//! initial value. A dynamic parameter is never folded, and the shader
//! guards every value its range allows (`docs/spec-format.md`).

use std::fmt;

use super::{Light, Material, Scene};

/// Which material a parameter belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Side {
    /// `front`.
    Front,
    /// `back`.
    Back,
}

/// A material field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MaterialField {
    /// `ambient`, RGBA.
    Ambient,
    /// `diffuse`, RGBA.
    Diffuse,
    /// `specular`, RGBA.
    Specular,
    /// `emission`, RGBA.
    Emission,
    /// `shininess`.
    Shininess,
}

/// A light field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum LightField {
    /// `position`, homogeneous.
    Position,
    /// `ambient`, RGBA.
    Ambient,
    /// `diffuse`, RGBA.
    Diffuse,
    /// `specular`, RGBA.
    Specular,
    /// `spot_direction`.
    SpotDirection,
    /// `spot_exponent`.
    SpotExponent,
    /// `spot_cutoff`; the uniform holds its cosine.
    SpotCutoff,
    /// `constant_attenuation`.
    ConstantAttenuation,
    /// `linear_attenuation`.
    LinearAttenuation,
    /// `quadratic_attenuation`.
    QuadraticAttenuation,
}

/// One runtime parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Param {
    /// `scene_ambient`.
    SceneAmbient,
    /// A material field.
    Material(Side, MaterialField),
    /// A field of the light at this index.
    Light(usize, LightField),
}

const MATERIAL_FIELDS: [(MaterialField, &str); 5] = [
    (MaterialField::Ambient, "ambient"),
    (MaterialField::Diffuse, "diffuse"),
    (MaterialField::Specular, "specular"),
    (MaterialField::Emission, "emission"),
    (MaterialField::Shininess, "shininess"),
];

const LIGHT_FIELDS: [(LightField, &str); 10] = [
    (LightField::Position, "position"),
    (LightField::Ambient, "ambient"),
    (LightField::Diffuse, "diffuse"),
    (LightField::Specular, "specular"),
    (LightField::SpotDirection, "spot_direction"),
    (LightField::SpotExponent, "spot_exponent"),
    (LightField::SpotCutoff, "spot_cutoff"),
    (LightField::ConstantAttenuation, "constant_attenuation"),
    (LightField::LinearAttenuation, "linear_attenuation"),
    (LightField::QuadraticAttenuation, "quadratic_attenuation"),
];

/// What a `dynamic` entry may be, in words.
pub const ALLOWED_PATHS: &str = "`scene_ambient`, `front` or `back` (a whole material), \
`front.FIELD` or `back.FIELD` (ambient, diffuse, specular, emission, shininess), \
`lights[N]` (a whole light) or `lights[N].FIELD` (position, ambient, diffuse, specular, \
spot_direction, spot_exponent, spot_cutoff, constant_attenuation, linear_attenuation, \
quadratic_attenuation)";

impl Param {
    /// The parameters a `dynamic` entry names, in field order, or why it
    /// names none. `lights` is the number of lights and `has_back` whether
    /// the scene has a back material, both needed to judge the path.
    pub fn parse_path(path: &str, lights: usize, has_back: bool) -> Result<Vec<Param>, String> {
        let written = super::error::quote(path);
        let unknown = || format!("`{written}` is not a parameter");
        if path == "scene_ambient" {
            return Ok(vec![Param::SceneAmbient]);
        }
        if let Some(reason) = not_a_parameter(path) {
            return Err(format!("`{written}` is not a parameter: {reason}"));
        }
        let (head, field) = match path.split_once('.') {
            Some((head, field)) => (head, Some(field)),
            None => (path, None),
        };
        if let Some(side) = match head {
            "front" => Some(Side::Front),
            "back" => Some(Side::Back),
            _ => None,
        } {
            if side == Side::Back && !has_back {
                return Err(format!(
                    "`{written}` names the back material, but the scene has none (back faces use `front`)"
                ));
            }
            return match field {
                None => Ok(MATERIAL_FIELDS
                    .iter()
                    .map(|&(f, _)| Param::Material(side, f))
                    .collect()),
                Some(name) => MATERIAL_FIELDS
                    .iter()
                    .find(|(_, n)| *n == name)
                    .map(|&(f, _)| vec![Param::Material(side, f)])
                    .ok_or_else(unknown),
            };
        }
        let index = head
            .strip_prefix("lights[")
            .and_then(|rest| rest.strip_suffix(']'))
            .and_then(|digits| digits.parse::<usize>().ok())
            .ok_or_else(unknown)?;
        if index >= lights {
            return Err(format!(
                "`{written}` names light {index}, but the scene has {lights} light(s)"
            ));
        }
        match field {
            None => Ok(LIGHT_FIELDS
                .iter()
                .map(|&(f, _)| Param::Light(index, f))
                .collect()),
            Some(name) => LIGHT_FIELDS
                .iter()
                .find(|(_, n)| *n == name)
                .map(|&(f, _)| vec![Param::Light(index, f)])
                .ok_or_else(unknown),
        }
    }

    /// The path a misspelt `dynamic` entry most likely meant, among every
    /// parameter path of a scene with `lights` lights (and a back material
    /// when `has_back`): `lights[0].position` for `lights[0].positon`.
    pub(crate) fn suggestion(path: &str, lights: usize, has_back: bool) -> Option<String> {
        let mut paths = vec!["scene_ambient".to_owned()];
        let sides: &[&str] = if has_back {
            &["front", "back"]
        } else {
            &["front"]
        };
        for side in sides {
            paths.push((*side).to_owned());
            paths.extend(MATERIAL_FIELDS.iter().map(|(_, n)| format!("{side}.{n}")));
        }
        for index in 0..lights {
            paths.push(format!("lights[{index}]"));
            paths.extend(
                LIGHT_FIELDS
                    .iter()
                    .map(|(_, n)| format!("lights[{index}].{n}")),
            );
        }
        super::suggest::closest(path, paths.iter().map(String::as_str)).map(str::to_owned)
    }

    /// An identifier for generated code: `lights_0_position`, `front_shininess`.
    pub fn ident(&self) -> String {
        self.to_string()
            .replace("[", "_")
            .replace("]", "")
            .replace('.', "_")
    }

    /// How many f32 components the uniform has: 4, 3 or 1.
    pub fn width(&self) -> u8 {
        match *self {
            Param::SceneAmbient => 4,
            Param::Material(_, MaterialField::Shininess) => 1,
            Param::Material(..) => 4,
            Param::Light(
                _,
                LightField::Position
                | LightField::Ambient
                | LightField::Diffuse
                | LightField::Specular,
            ) => 4,
            Param::Light(_, LightField::SpotDirection) => 3,
            Param::Light(..) => 1,
        }
    }

    /// The value the uniform holds for this scene's value of the field.
    ///
    /// Every field is passed as written, except `spot_cutoff`, whose uniform
    /// holds `cos(spot_cutoff)` (exact at 0°, 60°, 90°; −1 for 180°, no spot):
    /// the shader compares cosines and never evaluates a cosine itself.
    pub fn value(&self, scene: &Scene) -> [f64; 4] {
        let pad = |v: &[f64]| {
            let mut out = [0.0; 4];
            out[..v.len()].copy_from_slice(v);
            out
        };
        match *self {
            Param::SceneAmbient => scene.scene_ambient,
            Param::Material(side, field) => {
                let m: &Material = match side {
                    Side::Front => &scene.front,
                    Side::Back => scene.back_material(),
                };
                match field {
                    MaterialField::Ambient => m.ambient,
                    MaterialField::Diffuse => m.diffuse,
                    MaterialField::Specular => m.specular,
                    MaterialField::Emission => m.emission,
                    MaterialField::Shininess => pad(&[m.shininess]),
                }
            }
            Param::Light(index, field) => {
                let l: &Light = &scene.lights[index];
                match field {
                    LightField::Position => l.position,
                    LightField::Ambient => l.ambient,
                    LightField::Diffuse => l.diffuse,
                    LightField::Specular => l.specular,
                    LightField::SpotDirection => pad(&l.spot_direction),
                    LightField::SpotExponent => pad(&[l.spot_exponent]),
                    LightField::SpotCutoff => pad(&[l.cos_cutoff()]),
                    LightField::ConstantAttenuation => pad(&[l.constant_attenuation]),
                    LightField::LinearAttenuation => pad(&[l.linear_attenuation]),
                    LightField::QuadraticAttenuation => pad(&[l.quadratic_attenuation]),
                }
            }
        }
    }
}

/// Why a field of the spec that is not a parameter cannot be one, for the
/// fields where that is known.
fn not_a_parameter(path: &str) -> Option<&'static str> {
    let head = path.split(['.', '[']).next().unwrap_or(path);
    Some(match head {
        "model_view" | "projection" | "normal_matrix" => {
            "the transforms (model_view, the projection and the normal matrix) are always uniforms, set with every draw (docs/abi.md), and are never listed"
        }
        "fog" => {
            "fog is compile-time only: its mode and parameters are folded into the shader, so a change of fog is a new compile"
        }
        "textures" => {
            "texture maps are compile-time only: their texels are part of the spec and of the bindings"
        }
        "shading" | "model" | "accuracy" | "local_viewer" | "two_side" | "separate_specular"
        | "normalize" => "it chooses the shader's code, so it is fixed at compile time",
        "lights" if path.ends_with(".shape") => {
            "a light's shape is compile-time only: it decides how many point lights the shader sums"
        }
        "lights" if path == "lights" => "the lights are listed one by one, as `lights[N]`",
        _ => return None,
    })
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Param::SceneAmbient => f.write_str("scene_ambient"),
            Param::Material(side, field) => {
                let side = if side == Side::Front { "front" } else { "back" };
                let name = MATERIAL_FIELDS
                    .iter()
                    .find(|(m, _)| *m == field)
                    .map_or("?", |(_, n)| n);
                write!(f, "{side}.{name}")
            }
            Param::Light(index, field) => {
                let name = LIGHT_FIELDS
                    .iter()
                    .find(|(l, _)| *l == field)
                    .map_or("?", |(_, n)| n);
                write!(f, "lights[{index}].{name}")
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths() {
        assert_eq!(
            Param::parse_path("scene_ambient", 0, false),
            Ok(vec![Param::SceneAmbient])
        );
        assert_eq!(
            Param::parse_path("lights[1].position", 2, false),
            Ok(vec![Param::Light(1, LightField::Position)])
        );
        assert_eq!(Param::parse_path("lights[0]", 1, false).unwrap().len(), 10);
        assert_eq!(Param::parse_path("front", 1, false).unwrap().len(), 5);
        assert!(Param::parse_path("lights[2].position", 2, false).is_err());
        assert!(Param::parse_path("back.diffuse", 1, false).is_err());
        assert!(Param::parse_path("back.diffuse", 1, true).is_ok());
        assert!(Param::parse_path("front.colour", 1, false).is_err());
        assert!(Param::parse_path("model_view", 1, false).is_err());
        for p in Param::parse_path("lights[3]", 4, false).unwrap() {
            assert_eq!(Param::parse_path(&p.to_string(), 4, false), Ok(vec![p]));
        }
        assert_eq!(
            Param::Light(3, LightField::SpotCutoff).ident(),
            "lights_3_spot_cutoff"
        );
    }
}
