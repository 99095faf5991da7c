//! The module form on the GPU: the validation samples drawn through a
//! shader of the application's kind, which calls the module's functions,
//! and held to the same bounds as the whole shaders.
//!
//! A [`UserShader`] is the application's side: its WGSL (entry points,
//! vertex inputs, an instance buffer, a camera uniform lightc does not
//! own), its [`Layout`], and where its camera keeps the three
//! transforms. [`UserShader::generate`] writes one from a [`UserChoice`]
//! (the tests draw random ones); an application may describe its own (the
//! `own-renderer` example does).
//!
//! The bounds hold for such a shader because it computes the eye-space
//! values with the operations the whole shaders use (`view × (model ×
//! (p, 1))` with an identity model is `model_view × (p, 1)` to the bit,
//! `normal_matrix × (model_normal × n)` likewise) and interpolates the
//! same varyings; the module's functions are the rest of the same program.

use std::fmt::Write as _;

use lightc::Compiled;
use lightc::abi::{Port, Returns, Slot, VertexFormat};
use lightc::interp::Uniforms;

use super::report::Report;
use super::{Devices, Plan, Target, ValidateError};
use crate::{Attribute, Backend, Block, Buffer, Layout, RuntimeError, Shaders, Source, Step};

/// Where a user shader's camera uniform keeps the transforms: its slot,
/// its size, and each matrix's byte offset (`mat4x4<f32>`, `mat4x4<f32>`,
/// `mat3x3<f32>` with 16-byte columns).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Camera {
    /// Its group and binding.
    pub slot: Slot,
    /// Its size in bytes.
    pub size: u32,
    /// The view matrix's offset: the validation's model-view.
    pub view: u32,
    /// The projection's offset.
    pub projection: u32,
    /// The normal matrix's offset: the inverse transpose of the view's 3×3.
    pub normal_matrix: u32,
}

impl Camera {
    /// The camera's bytes for one draw's uniform values.
    pub fn bytes(&self, uniforms: &Uniforms<f64>) -> Vec<u8> {
        let mut bytes = vec![0u8; self.size as usize];
        let mut put = |offset: u32, values: &[f64]| {
            for (i, &v) in values.iter().enumerate() {
                let at = offset as usize + 4 * i;
                bytes[at..at + 4].copy_from_slice(&(v as f32).to_le_bytes());
            }
        };
        put(self.view, uniforms.model_view.as_flattened());
        put(self.projection, uniforms.projection.as_flattened());
        for (c, column) in uniforms.normal_matrix.iter().enumerate() {
            put(self.normal_matrix + 16 * c as u32, column);
        }
        bytes
    }
}

/// An application's shader that draws a module: its own WGSL, which the
/// module's text is put in front of ([`composed`]).
#[derive(Clone, Debug, PartialEq)]
pub struct UserShader {
    /// The application's WGSL: its entry points call the module's functions.
    pub wgsl: String,
    /// How it reads its inputs. Its blocks are the camera and, when the
    /// module declares one, lightc's uniform block.
    pub layout: Layout,
    /// Its camera.
    pub camera: Camera,
}

/// The choices a generated user shader makes.
#[derive(Clone, Debug, PartialEq)]
pub struct UserChoice {
    /// The locations of the interleaved position, normal and texture
    /// coordinate (and tangent, when the module reads one).
    pub vertex: [u32; 4],
    /// The locations of the instance's model matrix columns and its
    /// normal matrix's columns.
    pub instance: [u32; 7],
    /// The camera's slot.
    pub camera: Slot,
    /// The order of the camera's members: a permutation of view (0),
    /// projection (1) and normal matrix (2).
    pub order: [usize; 3],
}

impl UserChoice {
    /// A choice that collides with nothing the module declares: the
    /// camera in the first group the module does not use.
    pub fn around(compiled: &Compiled) -> UserChoice {
        let used = compiled.interface().groups();
        let group = (0..4).find(|g| !used.contains(g)).unwrap_or(3);
        UserChoice {
            vertex: [0, 1, 2, 3],
            instance: [4, 5, 6, 7, 8, 9, 10],
            camera: Slot { group, binding: 0 },
            order: [0, 1, 2],
        }
    }
}

const MEMBERS: [(&str, &str, u32); 3] = [
    ("view", "mat4x4<f32>", 64),
    ("projection", "mat4x4<f32>", 64),
    ("normal_matrix", "mat3x3<f32>", 48),
];

impl UserShader {
    /// A user shader for `compiled`'s module: one interleaved vertex
    /// buffer (position, normal, texture coordinate and, when read, the
    /// tangent), an instance buffer of a model matrix and a normal matrix
    /// (identities: step mode `Instance`), a camera uniform at the
    /// choice's slot, and the varyings the module's functions take.
    pub fn generate(compiled: &Compiled, choice: &UserChoice) -> Result<UserShader, ValidateError> {
        let module = compiled.interface().module.as_ref().ok_or_else(|| {
            ValidateError::Setup("whole shaders have no module functions to call".into())
        })?;
        let setup = |what: &str| ValidateError::Setup(format!("the module has no {what}"));
        let per_fragment = module.function("shade").is_some();
        let tangent = module
            .function("shade")
            .is_some_and(|f| f.params.contains(&Port::TangentEye));
        let mut out = String::new();
        let mut offset = 0;
        let mut offsets = [0; 3];
        let _ = writeln!(out, "struct Camera {{");
        for &m in &choice.order {
            let (name, ty, size) = MEMBERS[m];
            let _ = writeln!(out, "    {name}: {ty},");
            offsets[m] = offset;
            offset += size;
        }
        let _ = writeln!(out, "}}\n");
        let Slot { group, binding } = choice.camera;
        let _ = writeln!(
            out,
            "@group({group}) @binding({binding}) var<uniform> camera: Camera;\n"
        );
        let [p, n, uv, t] = choice.vertex;
        let _ = writeln!(
            out,
            "struct VertexIn {{\n    @location({p}) position: vec3<f32>,\n    @location({n}) normal: vec3<f32>,\n    @location({uv}) uv: vec2<f32>,"
        );
        if tangent {
            let _ = writeln!(out, "    @location({t}) tangent: vec4<f32>,");
        }
        let _ = writeln!(out, "}}\n");
        let i = choice.instance;
        let _ = writeln!(
            out,
            "struct Instance {{\n    @location({}) model_0: vec4<f32>,\n    @location({}) model_1: vec4<f32>,\n    @location({}) model_2: vec4<f32>,\n    @location({}) model_3: vec4<f32>,\n    @location({}) normal_0: vec3<f32>,\n    @location({}) normal_1: vec3<f32>,\n    @location({}) normal_2: vec3<f32>,\n}}\n",
            i[0], i[1], i[2], i[3], i[4], i[5], i[6]
        );
        let mut varyings = vec![("clip", "@builtin(position)", "vec4<f32>")];
        let mut vertex_body = String::from(
            "    let model = mat4x4<f32>(i.model_0, i.model_1, i.model_2, i.model_3);\n    \
             let model_normal = mat3x3<f32>(i.normal_0, i.normal_1, i.normal_2);\n    \
             let eye4 = camera.view * (model * vec4<f32>(v.position, 1.0));\n    \
             let position_eye = eye4.xyz;\n    \
             let normal_eye = camera.normal_matrix * (model_normal * v.normal);\n    \
             var out: Varyings;\n    \
             out.clip = camera.projection * eye4;\n",
        );
        if compiled.scene().rescale_normal && !compiled.scene().normalize {
            // GL_RESCALE_NORMAL is the transforms' (the module takes the
            // rescaled normal): f = 1 / |third column of the normal matrix|.
            vertex_body = vertex_body.replace(
                "let normal_eye = camera.normal_matrix * (model_normal * v.normal);",
                "let nm = camera.normal_matrix * model_normal;\n    \
                 let normal_eye = (camera.normal_matrix * (model_normal * v.normal)) \
                 * inverseSqrt(dot(nm[2], nm[2]));",
            );
        }
        let shade_call = if per_fragment {
            let shade = module
                .function("shade")
                .ok_or_else(|| setup("shade function"))?;
            let normal = module
                .function("normal")
                .ok_or_else(|| setup("normal function"))?;
            varyings.push(("position_eye", "@location(0)", "vec3<f32>"));
            varyings.push(("normal_eye", "@location(1)", "vec3<f32>"));
            varyings.push(("uv", "@location(2)", "vec2<f32>"));
            let _ = write!(
                vertex_body,
                "    out.position_eye = position_eye;\n    out.normal_eye = {}(normal_eye);\n    out.uv = v.uv;\n",
                normal.name
            );
            if tangent {
                varyings.push(("tangent_eye", "@location(3)", "vec4<f32>"));
                vertex_body.push_str(
                    "    out.tangent_eye = vec4<f32>((camera.view * (model * vec4<f32>(v.tangent.xyz, 0.0))).xyz, v.tangent.w);\n",
                );
            }
            let args: Vec<&str> = shade
                .params
                .iter()
                .map(|p| match p {
                    Port::PositionEye => "in.position_eye",
                    Port::NormalEye => "in.normal_eye",
                    Port::FrontFacing => "front_facing",
                    Port::TexCoord => "in.uv",
                    Port::TangentEye => "in.tangent_eye",
                    Port::Front | Port::Back => "vec4<f32>(0.0)",
                })
                .collect();
            format!("{}({})", shade.name, args.join(", "))
        } else {
            let vertex = module
                .function("vertex")
                .ok_or_else(|| setup("vertex function"))?;
            let fragment = module
                .function("fragment")
                .ok_or_else(|| setup("fragment function"))?;
            varyings.push(("front", "@location(0)", "vec4<f32>"));
            let _ = writeln!(
                vertex_body,
                "    let colors = {}(position_eye, normal_eye);",
                vertex.name
            );
            if vertex.returns == Returns::Colors {
                varyings.push(("back", "@location(1)", "vec4<f32>"));
                vertex_body
                    .push_str("    out.front = colors.front;\n    out.back = colors.back;\n");
            } else {
                vertex_body.push_str("    out.front = colors;\n");
            }
            if fragment.params.contains(&Port::PositionEye) {
                varyings.push(("position_eye", "@location(2)", "vec3<f32>"));
                vertex_body.push_str("    out.position_eye = position_eye;\n");
            }
            let args: Vec<&str> = fragment
                .params
                .iter()
                .map(|p| match p {
                    Port::Front => "in.front",
                    Port::Back => "in.back",
                    Port::FrontFacing => "front_facing",
                    Port::PositionEye => "in.position_eye",
                    _ => "0.0",
                })
                .collect();
            format!("{}({})", fragment.name, args.join(", "))
        };
        let _ = writeln!(out, "struct Varyings {{");
        for (name, binding, ty) in &varyings {
            let _ = writeln!(out, "    {binding} {name}: {ty},");
        }
        let _ = writeln!(out, "}}\n");
        let _ = writeln!(
            out,
            "@vertex\nfn user_vs(v: VertexIn, i: Instance) -> Varyings {{\n{vertex_body}    return out;\n}}\n"
        );
        let _ = writeln!(
            out,
            "@fragment\nfn user_fs(in: Varyings, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {{\n    return {shade_call};\n}}\n"
        );

        let mut vertex = vec![
            attribute(Source::Position, VertexFormat::Float32x3, p),
            attribute(Source::Normal, VertexFormat::Float32x3, n),
            attribute(Source::TexCoord, VertexFormat::Float32x2, uv),
        ];
        if tangent {
            vertex.push(attribute(Source::Tangent, VertexFormat::Float32x4, t));
        }
        let identity4 = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let mut instance: Vec<Attribute> = (0..4)
            .map(|c| {
                attribute(
                    Source::Constant(identity4[c]),
                    VertexFormat::Float32x4,
                    i[c],
                )
            })
            .collect();
        instance.extend((0..3).map(|c| {
            attribute(
                Source::Constant(identity4[c]),
                VertexFormat::Float32x3,
                i[4 + c],
            )
        }));
        let camera = Camera {
            slot: choice.camera,
            size: offset.div_ceil(16) * 16,
            view: offsets[0],
            projection: offsets[1],
            normal_matrix: offsets[2],
        };
        Ok(UserShader {
            wgsl: out,
            layout: user_layout(compiled, camera, "user_vs", "user_fs", vertex, instance),
            camera,
        })
    }
}

fn attribute(source: Source, format: VertexFormat, location: u32) -> Attribute {
    Attribute {
        source,
        format,
        location,
    }
}

/// A user shader's layout: its interleaved vertex buffer and its instance
/// buffer, its camera, then lightc's uniform block (when the module
/// declares one), and the module's textures.
pub fn user_layout(
    compiled: &Compiled,
    camera: Camera,
    vertex_entry: &str,
    fragment_entry: &str,
    vertex: Vec<Attribute>,
    instance: Vec<Attribute>,
) -> Layout {
    let mut blocks = vec![Block {
        slot: camera.slot,
        size: camera.size,
    }];
    if let Some(r) = compiled.interface().uniforms() {
        blocks.push(Block {
            slot: r.slot,
            size: compiled.uniform_layout().size,
        });
    }
    Layout {
        vertex_entry: vertex_entry.into(),
        fragment_entry: fragment_entry.into(),
        buffers: vec![
            Buffer {
                step: Step::Vertex,
                attributes: vertex,
            },
            Buffer {
                step: Step::Instance,
                attributes: instance,
            },
        ],
        blocks,
        textures: compiled.interface().sampler().map(|r| r.slot),
    }
}

/// The module's text, then the user shader's: what a wgpu application
/// compiles. The module goes first because it may open with a directive
/// (`enable f16;` in the `Half` tier), which WGSL allows only before every
/// declaration. A `#define_import_path` line, which is naga_oil's and not
/// WGSL, is left out.
pub fn composed(compiled: &Compiled, user: &UserShader) -> Result<String, ValidateError> {
    let module = compiled.wgsl()?;
    let module = match module.strip_prefix("#define_import_path ") {
        Some(rest) => rest
            .split_once('\n')
            .map_or("", |(_, text)| text)
            .to_owned(),
        None => module,
    };
    Ok(format!("{module}\n{}", user.wgsl))
}

/// Validates a module-form scene on `backend` (WGSL on Vulkan, or WGSL
/// through wgpu's GL backend, which translates it with naga) by drawing
/// `plan` through `user`, held to the same bounds as the whole shaders.
pub fn validate_module(
    compiled: &Compiled,
    plan: &Plan,
    devices: &Devices,
    backend: Backend,
    user: &UserShader,
) -> Result<Report, ValidateError> {
    validate_module_source(
        compiled,
        plan,
        devices,
        backend,
        user,
        &composed(compiled, user)?,
    )
}

/// [`validate_module`] with the composed WGSL given: text a shader
/// composer (naga_oil) wrote from the user shader and the module.
pub fn validate_module_source(
    compiled: &Compiled,
    plan: &Plan,
    devices: &Devices,
    backend: Backend,
    user: &UserShader,
    wgsl: &str,
) -> Result<Report, ValidateError> {
    if compiled.interface().module.is_none() {
        return Err(ValidateError::Setup(
            "whole shaders are validated with `validate`".into(),
        ));
    }
    let gpu = devices
        .get(backend)
        .map_err(|e| ValidateError::Runtime(RuntimeError::Mismatch(e)))?;
    if compiled.lowered().half && !gpu.has_f16() {
        return Err(ValidateError::Setup(format!(
            "the `Half` accuracy tier computes in f16, and the adapter {} has no \
             `Features::SHADER_F16`",
            gpu.adapter_name()
        )));
    }
    let shaders = Shaders::Wgsl(wgsl.to_owned());
    let mut report = Report::new(Target::Wgsl, compiled.scene().shading);
    report.label = match backend {
        Backend::Vulkan => "wgsl module (vulkan)".into(),
        Backend::Gl => "wgsl module (gl)".into(),
    };
    let camera = user.camera;
    let lightc_block = compiled.interface().uniforms().is_some();
    let pack = |u: &Uniforms<f64>| {
        let mut bytes = camera.bytes(u);
        if lightc_block {
            bytes.extend(compiled.uniform_bytes(u));
        }
        bytes
    };
    let textures = crate::TextureSet::of_program(compiled.program(), plan.textures.clone());
    plan.draw_and_check(
        gpu,
        &shaders,
        &user.layout,
        &pack,
        &textures,
        &[],
        &mut report,
    )?;
    report.adapter = gpu.adapter_name();
    report.skipped_triangles = plan.skipped_triangles;
    Ok(report)
}
