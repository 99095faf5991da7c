//! The uniform block as Rust: `RangeError`, the `Uniforms` struct with its
//! explicit padding, layout assertions, constructor, setters and getters,
//! and the helpers the setters call.

use super::literal::{f32_array, f32_literal};
use super::template::{doc, render};
use crate::Compiled;
use crate::abi::UniformMember;
use crate::interp::Uniforms;
use crate::ir::Uniform;
use crate::spec::schema::Range;
use crate::spec::{LightField, MaterialField, Param, Scene};

const RANGE_ERROR: &str = include_str!("templates/range_error.rs.in");
const UNIFORMS: &str = include_str!("templates/uniforms.rs.in");
const UNIFORM_MEMBER: &str = include_str!("templates/uniform_member.rs.in");
const PARAMETER: &str = include_str!("templates/parameter.rs.in");
const SPOT_CUTOFF_DOC: &str = include_str!("templates/spot_cutoff_doc.rs.in");
const RANGE_CHECK: &str = include_str!("templates/range_check.rs.in");
const FINITE_CHECK: &str = include_str!("templates/finite_check.rs.in");
const HELPERS: &str = include_str!("templates/helpers.rs.in");
const COS_DEGREES: &str = include_str!("templates/cos_degrees.rs.in");
const TRANSFORM_METHODS: &str = include_str!("templates/transform_methods.rs.in");

// One line per member (or padding field) of the block, in these places.

/// A row of the struct doc's layout table.
const TABLE_ROW: &str = "/// | `{{name}}` | `{{wgsl_type}}` | {{offset}} | {{size}} |\n";
/// A field of the struct.
const FIELD: &str = "    {{name}}: {{rust_type}},\n";
/// The compile-time check of a field's offset.
const OFFSET_ASSERT: &str =
    "const _: () = assert!(core::mem::offset_of!(Uniforms, {{name}}) == {{offset}});\n";
/// A field's value in `new()`.
const VALUE: &str = "            {{name}}: {{value}},\n";
/// A field in the `Debug` impl.
const DEBUG_FIELD: &str = "            .field({{name_literal}}, &self.{{name}})\n";

/// `RangeError`, `Uniforms` with its impls, and the setters' helpers.
pub(super) fn uniforms(compiled: &Compiled) -> String {
    let layout = compiled.uniform_layout();
    let defaults = compiled.default_uniforms();
    let mut table = String::new();
    let mut fields = String::new();
    let mut offset_asserts = String::new();
    let mut members = String::new();
    let mut values = String::new();
    let mut debug_fields = String::new();
    let mut parameters = String::new();
    let mut pads = Vec::new();
    let mut end = 0;
    for member in &layout.members {
        if member.offset > end {
            fields.push_str(&pad(&mut pads, member.offset - end));
        }
        end = member.offset + member.size;
        let (rust_type, size) = field_type(member.uniform);
        assert_eq!(size, member.size, "the field type of {}", member.name);
        // The Rust field is the member's name before the ABI's prefix, so
        // that the setters' names do not depend on it; `MEMBERS` names the
        // shader's member.
        let name = member
            .name
            .strip_prefix(compiled.abi().uniforms.member_prefix.as_str())
            .expect("every member starts with the prefix");
        let name_literal = format!("{:?}", member.name);
        let offset = member.offset.to_string();
        let table_row = [
            ("name", name),
            ("wgsl_type", &wgsl_type(member.uniform)),
            ("offset", &offset),
            ("size", &member.size.to_string()),
        ];
        table.push_str(&render(TABLE_ROW, &table_row));
        fields.push_str(&render(FIELD, &[("name", name), ("rust_type", &rust_type)]));
        offset_asserts.push_str(&render(
            OFFSET_ASSERT,
            &[("name", name), ("offset", &offset)],
        ));
        let member_values = [
            ("name", name),
            ("name_literal", &name_literal),
            ("rust_type", &rust_type),
        ];
        members.push_str(&render(UNIFORM_MEMBER, &member_values));
        let value = initial_value(member, &defaults);
        values.push_str(&render(VALUE, &[("name", name), ("value", &value)]));
        debug_fields.push_str(&render(
            DEBUG_FIELD,
            &[("name", name), ("name_literal", &name_literal)],
        ));
        if let Uniform::Param { index, .. } = member.uniform {
            let param = compiled.params()[usize::from(index)];
            assert_eq!(param.ident(), name, "parameter {index}'s name");
            parameters.push_str(&parameter(compiled.scene(), param));
        }
    }
    if layout.size > end {
        fields.push_str(&pad(&mut pads, layout.size - end));
    }
    for (name, bytes) in &pads {
        let value = format!("[0; {bytes}]");
        values.push_str(&render(VALUE, &[("name", name), ("value", &value)]));
    }
    let transforms = layout.index_of(Uniform::ModelView).is_some();
    let new_doc = if transforms {
        "    /// The spec's values: its `model_view` with the normal matrix, an identity\n    /// projection, and every runtime parameter's value from the spec.\n"
    } else {
        "    /// The spec's values: every runtime parameter's value from the spec.\n"
    };
    let interface = compiled.interface();
    let block = interface
        .uniforms()
        .expect("a block with members is declared");
    let block = render(
        UNIFORMS,
        &[
            (
                "shader_name",
                interface.uniform_struct.as_deref().unwrap_or_default(),
            ),
            ("group", &block.slot.group.to_string()),
            ("binding", &block.slot.binding.to_string()),
            ("new_doc", new_doc),
            (
                "transform_methods",
                if transforms { TRANSFORM_METHODS } else { "" },
            ),
            ("size", &layout.size.to_string()),
            ("table", &table),
            ("fields", &fields),
            ("offset_asserts", &offset_asserts),
            ("count", &layout.members.len().to_string()),
            ("members", &members),
            ("values", &values),
            ("parameters", &parameters),
            ("debug_fields", &debug_fields),
        ],
    );
    [RANGE_ERROR, &block, &helpers(compiled)].concat()
}

/// The next padding field, of `bytes` bytes: its line in the struct.
fn pad(pads: &mut Vec<(String, u32)>, bytes: u32) -> String {
    let name = format!("_pad{}", pads.len());
    let rust_type = format!("[u8; {bytes}]");
    let field = render(FIELD, &[("name", &name), ("rust_type", &rust_type)]);
    pads.push((name, bytes));
    field
}

/// A member's field type in the struct, and its size in bytes.
fn field_type(uniform: Uniform) -> (String, u32) {
    match uniform {
        Uniform::ModelView | Uniform::Projection => ("[[f32; 4]; 4]".to_owned(), 64),
        Uniform::NormalMatrix => ("[[f32; 4]; 3]".to_owned(), 48),
        Uniform::Param { width: 1, .. } => ("f32".to_owned(), 4),
        Uniform::Param { width, .. } => (format!("[f32; {width}]"), 4 * u32::from(width)),
    }
}

/// A member's type in the shader, for the layout table.
fn wgsl_type(uniform: Uniform) -> String {
    match uniform {
        Uniform::ModelView | Uniform::Projection => "mat4x4<f32>".to_owned(),
        Uniform::NormalMatrix => "mat3x3<f32>".to_owned(),
        Uniform::Param { width: 1, .. } => "f32".to_owned(),
        Uniform::Param { width, .. } => format!("vec{width}<f32>"),
    }
}

/// A member's value in `new()`: the spec's, as `Compiled::default_uniforms` holds it.
fn initial_value(member: &UniformMember, defaults: &Uniforms<f64>) -> String {
    match member.uniform {
        Uniform::ModelView => matrix_literal(&defaults.model_view),
        Uniform::Projection => matrix_literal(&defaults.projection),
        Uniform::NormalMatrix => {
            let columns: Vec<String> = defaults
                .normal_matrix
                .iter()
                .map(|c| f32_array(&[c[0], c[1], c[2], 0.0]))
                .collect();
            format!("[{}]", columns.join(", "))
        }
        Uniform::Param { index, width } => {
            let value = &defaults.params[usize::from(index)][..usize::from(width)];
            if width == 1 {
                f32_literal(value[0] as f32)
            } else {
                f32_array(value)
            }
        }
    }
}

fn matrix_literal(m: &[[f64; 4]; 4]) -> String {
    let columns: Vec<String> = m.iter().map(|c| f32_array(c)).collect();
    format!("[{}]", columns.join(", "))
}

/// A runtime parameter's setter and getter, after a blank line.
fn parameter(scene: &Scene, param: Param) -> String {
    let ident = param.ident();
    let path = param.to_string();
    let width = param.width();
    let cutoff = matches!(param, Param::Light(_, LightField::SpotCutoff));
    let arg_type = match width {
        1 => "f32",
        3 => "glam::Vec3",
        _ => "glam::Vec4",
    };
    let arg = if cutoff { "degrees" } else { "value" };
    let allowed = match scalar_range(param) {
        Some(Range::NonNegative) => "a finite number, 0 or more",
        Some(range) => range.allowed(),
        None => "a finite number in every component",
    };
    let check = check(param, arg, allowed);
    let (getter, getter_doc, getter_type, read) = if cutoff {
        (
            format!("{ident}_cos"),
            format!("`cos({path})`: what the uniform holds (−1 for 180°, no spotlight)."),
            "f32",
            format!("self.{ident}"),
        )
    } else {
        let read = match width {
            1 => format!("self.{ident}"),
            _ => format!("{arg_type}::from_array(self.{ident})"),
        };
        (ident.clone(), format!("`{path}`."), arg_type, read)
    };
    let values = [
        ("path", path.as_str()),
        ("meaning", &doc(1, meaning(param))),
        ("initial", &doc_value(&spec_value(param, scene))),
        ("cutoff_doc", if cutoff { SPOT_CUTOFF_DOC } else { "" }),
        ("allowed", allowed),
        ("ident", &ident),
        ("arg", arg),
        ("arg_type", arg_type),
        ("check", &check),
        ("getter_doc", &getter_doc),
        ("getter", &getter),
        ("getter_type", getter_type),
        ("read", &read),
    ];
    render(PARAMETER, &values)
}

/// A setter's body before its `Ok(())`: the range check (or the finiteness
/// check of a vector) on `arg`, then the store.
fn check(param: Param, arg: &str, allowed: &str) -> String {
    let ident = param.ident();
    let path_literal = format!("{:?}", param.to_string());
    let cutoff = matches!(param, Param::Light(_, LightField::SpotCutoff));
    match scalar_range(param) {
        Some(range) => {
            let test = match range {
                Range::Exponent => format!("!(0.0..=128.0).contains(&{arg})"),
                Range::Cutoff => format!("!((0.0..=90.0).contains(&{arg}) || {arg} == 180.0)"),
                Range::NonNegative => format!("!{arg}.is_finite() || {arg} < 0.0"),
                Range::Any => format!("!{arg}.is_finite()"),
                Range::Colour
                | Range::Unit
                | Range::TextureSize
                | Range::Positive
                | Range::Spread
                | Range::Location
                | Range::Group
                | Range::Binding => {
                    unreachable!(
                        "no scalar runtime parameter is a colour, a texel, a texture size, a declared range or an ABI number"
                    )
                }
            };
            let (value, stored) = if cutoff {
                ("value: degrees,", "cos_degrees(f64::from(degrees)) as f32")
            } else {
                ("value,", "value")
            };
            let check = [
                ("test", test.as_str()),
                ("field", &path_literal),
                ("value", value),
                ("allowed", &format!("{allowed:?}")),
                ("ident", &ident),
                ("stored", stored),
            ];
            render(RANGE_CHECK, &check)
        }
        None => {
            let (to_array, values) = if param.width() == 1 {
                ("", "&[value]")
            } else {
                ("        let value = value.to_array();\n", "&value")
            };
            let check = [
                ("to_array", to_array),
                ("field", &path_literal),
                ("values", values),
                ("ident", &ident),
            ];
            render(FINITE_CHECK, &check)
        }
    }
}

/// A value for a doc comment: a number, or a tuple of them.
fn doc_value(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(|&v| format!("{}", v as f32)).collect();
    if parts.len() == 1 {
        parts[0].clone()
    } else {
        format!("({})", parts.join(", "))
    }
}

/// What a parameter means, for its setter's doc comment.
fn meaning(param: Param) -> &'static str {
    match param {
        Param::SceneAmbient => "The scene's ambient colour (`GL_LIGHT_MODEL_AMBIENT`), RGBA.",
        Param::Material(_, field) => match field {
            MaterialField::Ambient => "The material's ambient colour, RGBA.",
            MaterialField::Diffuse => {
                "The material's diffuse colour, RGBA; its alpha is the output's alpha."
            }
            MaterialField::Specular => "The material's specular colour, RGBA.",
            MaterialField::Emission => "The material's emitted colour, RGBA.",
            MaterialField::Shininess => "The material's specular exponent.",
        },
        Param::Light(_, field) => match field {
            LightField::Position => {
                "The light's eye-space position, homogeneous `(x, y, z, w)`; `w = 0` is a\ndirectional light, `(x, y, z)` pointing towards it."
            }
            LightField::Ambient => "The light's ambient colour, RGBA.",
            LightField::Diffuse => "The light's diffuse colour, RGBA.",
            LightField::Specular => "The light's specular colour, RGBA.",
            LightField::SpotDirection => {
                "The spotlight's eye-space direction `(x, y, z)`, not necessarily unit."
            }
            LightField::SpotExponent => "The spotlight's exponent.",
            LightField::SpotCutoff => {
                "The spotlight's cutoff angle, in degrees; 180 is no spotlight."
            }
            LightField::ConstantAttenuation => "The light's constant attenuation `k0`.",
            LightField::LinearAttenuation => "The light's linear attenuation `k1`.",
            LightField::QuadraticAttenuation => "The light's quadratic attenuation `k2`.",
        },
    }
}

/// The range a scalar parameter allows, or `None` for a vector (any finite value).
fn scalar_range(param: Param) -> Option<Range> {
    match param {
        Param::Material(_, MaterialField::Shininess)
        | Param::Light(_, LightField::SpotExponent) => Some(Range::Exponent),
        Param::Light(_, LightField::SpotCutoff) => Some(Range::Cutoff),
        Param::Light(
            _,
            LightField::ConstantAttenuation
            | LightField::LinearAttenuation
            | LightField::QuadraticAttenuation,
        ) => Some(Range::NonNegative),
        _ => None,
    }
}

/// The spec's own value of a parameter, as written (degrees for `spot_cutoff`).
fn spec_value(param: Param, scene: &Scene) -> Vec<f64> {
    let value = param.value(scene);
    match param {
        Param::Light(index, LightField::SpotCutoff) => vec![scene.lights[index].spot_cutoff],
        _ => value[..usize::from(param.width())].to_vec(),
    }
}

/// `finite`, and `cos_degrees` when a spot cutoff is a runtime parameter.
fn helpers(compiled: &Compiled) -> String {
    let cutoff = compiled
        .params()
        .iter()
        .any(|p| matches!(p, Param::Light(_, LightField::SpotCutoff)));
    let cos_degrees = if cutoff { COS_DEGREES } else { "" };
    render(HELPERS, &[("cos_degrees", cos_degrees)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_templates_name_the_struct_as_the_api_does() {
        let name = super::super::UNIFORMS_STRUCT;
        assert!(UNIFORMS.contains(&format!("pub struct {name} {{")));
        assert!(UNIFORMS.contains(&format!("f.debug_struct({name:?})")));
    }
}
