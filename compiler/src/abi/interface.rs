//! What one compiled scene binds under its [`Abi`]: its entry points, the
//! vertex attributes it declares, every resource with its slot, and, for
//! the module form, its functions and what each argument carries.
//!
//! The lowering declares exactly this; the GLSL backend numbers its units
//! from it, the bindings generate wgpu's layouts from it, and the runtime
//! builds its pipelines from it, so the four cannot disagree.

use super::{Abi, Attribute, AttributeKind, Form, Slot, UniformLayout};
use crate::ir::{Expr, Input, Program};

/// One resource the shaders declare.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Resource {
    /// Its bind group and binding.
    pub slot: Slot,
    /// The global's name in the WGSL.
    pub name: String,
    /// What it is.
    pub kind: ResourceKind,
}

/// What a [`Resource`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ResourceKind {
    /// lightc's uniform block ([`UniformLayout`]), this many bytes.
    Uniforms {
        /// The block's size in bytes.
        size: u32,
    },
    /// The application's transforms struct: 176 bytes.
    Transforms,
    /// A sampler, as a sampling declaration describes it.
    Sampler {
        /// Its index in `Program::samplers`.
        index: u16,
    },
    /// A texture map: `texture_2d<f32>`, or `texture_cube<f32>`.
    Texture {
        /// Its index in `Program::textures`.
        index: u16,
        /// Whether it is a cube map.
        cube: bool,
    },
}

impl ResourceKind {
    /// Whether it is a uniform buffer (lightc's block or the transforms).
    pub fn is_buffer(self) -> bool {
        matches!(
            self,
            ResourceKind::Uniforms { .. } | ResourceKind::Transforms
        )
    }
}

/// What one argument of a module-form function carries (`docs/abi.md`,
/// "Module form").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Port {
    /// `position_eye: vec3<f32>`: the eye-space position, `(model_view ×
    /// (position, 1)).xyz`.
    PositionEye,
    /// `normal_eye: vec3<f32>`: the eye-space normal, `normal_matrix ×
    /// normal` (per fragment: as the whole shader interpolates it).
    NormalEye,
    /// `front_facing: bool`: the rasterizer's facing.
    FrontFacing,
    /// `texcoord: vec2<f32>`: the interpolated texture coordinate.
    TexCoord,
    /// `tangent_eye: vec4<f32>`: `((model_view × (tangent.xyz, 0)).xyz,
    /// tangent.w)`, interpolated.
    TangentEye,
    /// `front: vec4<f32>`: the front colour the vertex function returned,
    /// interpolated.
    Front,
    /// `back: vec4<f32>`: the back colour, interpolated (two-sided scenes).
    Back,
}

impl Port {
    /// The argument's name.
    pub fn name(self) -> &'static str {
        match self {
            Port::PositionEye => "position_eye",
            Port::NormalEye => "normal_eye",
            Port::FrontFacing => "front_facing",
            Port::TexCoord => "texcoord",
            Port::TangentEye => "tangent_eye",
            Port::Front => "front",
            Port::Back => "back",
        }
    }

    /// The argument's WGSL type.
    pub fn wgsl_type(self) -> &'static str {
        match self {
            Port::PositionEye | Port::NormalEye => "vec3<f32>",
            Port::FrontFacing => "bool",
            Port::TexCoord => "vec2<f32>",
            Port::TangentEye | Port::Front | Port::Back => "vec4<f32>",
        }
    }
}

/// What a module-form function returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Returns {
    /// One colour, `vec4<f32>`.
    Color,
    /// The struct [`ModuleInterface::colors`] of two colours, `front` and
    /// `back` (the per-vertex function of a two-sided scene).
    Colors,
    /// An eye-space normal, `vec3<f32>` (`PREFIX_normal`).
    Normal,
}

/// One function of the module form.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ModuleFunction {
    /// Its name, `PREFIX_shade`, `PREFIX_vertex` or `PREFIX_fragment`.
    pub name: String,
    /// Its arguments, in order.
    pub params: Vec<Port>,
    /// Their names: each port's own ([`Port::name`]), or `STAGE_NAME`
    /// (`vertex_normal_eye`, `fragment_position_eye`) where an earlier
    /// function of the module has an argument of that name (naga's WGSL
    /// writer names every argument of a module in one scope).
    pub names: Vec<String>,
    /// What it returns.
    pub returns: Returns,
}

impl ModuleFunction {
    /// The WGSL signature, `fn NAME(a: T, ...) -> R`.
    pub fn signature(&self, colors: Option<&str>) -> String {
        let params: Vec<String> = self
            .params
            .iter()
            .zip(&self.names)
            .map(|(p, name)| format!("{name}: {}", p.wgsl_type()))
            .collect();
        let returns = match self.returns {
            Returns::Color => "vec4<f32>",
            Returns::Colors => colors.unwrap_or("Colors"),
            Returns::Normal => "vec3<f32>",
        };
        format!("fn {}({}) -> {returns}", self.name, params.join(", "))
    }
}

/// The module form's functions.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ModuleInterface {
    /// Per fragment: `PREFIX_shade`, then `PREFIX_normal`. Per vertex:
    /// `PREFIX_vertex`, then `PREFIX_fragment`.
    pub functions: Vec<ModuleFunction>,
    /// The name of the struct the per-vertex function of a two-sided
    /// scene returns (`PREFIX_Colors`, members `front` and `back`).
    pub colors: Option<String>,
}

impl ModuleInterface {
    /// The function called `PREFIX_suffix`, if the module has it.
    pub fn function(&self, suffix: &str) -> Option<&ModuleFunction> {
        self.functions
            .iter()
            .find(|f| f.name.rsplit_once('_').is_some_and(|(_, s)| s == suffix))
    }
}

/// What one compiled scene binds: everything an application must match.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Interface {
    /// The form it was compiled in.
    pub form: Form,
    /// The vertex and fragment entry points (whole shaders only).
    pub entry_points: Option<(String, String)>,
    /// The vertex attributes the vertex stage declares, in declaration
    /// order (whole shaders only).
    pub attributes: Vec<(AttributeKind, Attribute)>,
    /// Every resource, ordered by group, then binding.
    pub resources: Vec<Resource>,
    /// lightc's uniform block's struct name, when the block is declared.
    pub uniform_struct: Option<String>,
    /// The module form's functions.
    pub module: Option<ModuleInterface>,
}

impl Interface {
    /// The interface of `program` compiled in `form` under `abi`, with
    /// `layout` its uniform block's layout. `module` is the module form's
    /// functions, which the lowering works out.
    pub fn new(
        abi: &Abi,
        form: Form,
        program: &Program,
        layout: &UniformLayout,
        module: Option<ModuleInterface>,
    ) -> Interface {
        let mut resources = Vec::new();
        if !layout.is_empty() {
            resources.push(Resource {
                slot: abi.uniforms.slot,
                name: abi.uniforms_var(form),
                kind: ResourceKind::Uniforms { size: layout.size },
            });
        }
        if let (Form::Whole, Some(user)) = (form, abi.user_transforms()) {
            resources.push(Resource {
                slot: user.slot,
                name: USER_TRANSFORMS_VAR.into(),
                kind: ResourceKind::Transforms,
            });
        }
        if !program.textures.is_empty() {
            for (index, sampler) in program.samplers.iter().enumerate() {
                resources.push(Resource {
                    slot: Slot {
                        group: abi.textures.group,
                        binding: sampler.binding,
                    },
                    name: abi.global_name(form, &sampler.name),
                    kind: ResourceKind::Sampler {
                        index: index as u16,
                    },
                });
            }
            for (index, texture) in program.textures.iter().enumerate() {
                resources.push(Resource {
                    slot: Slot {
                        group: abi.textures.group,
                        binding: texture.binding,
                    },
                    name: abi.global_name(form, &texture.name),
                    kind: ResourceKind::Texture {
                        index: index as u16,
                        cube: texture.is_cube(),
                    },
                });
            }
        }
        resources.sort_by_key(|r| r.slot);
        let mut attributes = Vec::new();
        if form == Form::Whole {
            attributes.push((AttributeKind::Position, abi.attributes.position));
            attributes.push((AttributeKind::Normal, abi.attributes.normal));
            if program.uses(&Expr::Input(Input::TexCoord)) {
                attributes.push((AttributeKind::TexCoord, abi.attributes.texcoord));
            }
            if program.uses(&Expr::Input(Input::Tangent)) {
                attributes.push((AttributeKind::Tangent, abi.attributes.tangent));
            }
        }
        Interface {
            form,
            entry_points: (form == Form::Whole)
                .then(|| (abi.vertex_entry.clone(), abi.fragment_entry.clone())),
            attributes,
            resources,
            uniform_struct: (!layout.is_empty()).then(|| abi.uniform_struct(form)),
            module,
        }
    }

    /// The resource of a kind, when the shaders declare one.
    pub fn find(&self, pick: impl Fn(ResourceKind) -> bool) -> Option<&Resource> {
        self.resources.iter().find(|r| pick(r.kind))
    }

    /// lightc's uniform block, when declared.
    pub fn uniforms(&self) -> Option<&Resource> {
        self.find(|k| matches!(k, ResourceKind::Uniforms { .. }))
    }

    /// The application's transforms struct, when declared.
    pub fn transforms(&self) -> Option<&Resource> {
        self.find(|k| k == ResourceKind::Transforms)
    }

    /// The first sampler, for a textured scene (the ABI's sampler slot).
    pub fn sampler(&self) -> Option<&Resource> {
        self.find(|k| k == ResourceKind::Sampler { index: 0 })
    }

    /// The samplers, in binding order.
    pub fn samplers(&self) -> impl Iterator<Item = &Resource> {
        self.resources
            .iter()
            .filter(|r| matches!(r.kind, ResourceKind::Sampler { .. }))
    }

    /// The texture maps, in binding order.
    pub fn textures(&self) -> impl Iterator<Item = &Resource> {
        self.resources
            .iter()
            .filter(|r| matches!(r.kind, ResourceKind::Texture { .. }))
    }

    /// The bind groups used, in increasing order.
    pub fn groups(&self) -> Vec<u32> {
        let mut groups: Vec<u32> = self.resources.iter().map(|r| r.slot.group).collect();
        groups.dedup();
        groups
    }

    /// The resources of one group, in binding order.
    pub fn group(&self, group: u32) -> impl Iterator<Item = &Resource> {
        self.resources.iter().filter(move |r| r.slot.group == group)
    }

    /// Whether every group's bindings are 0, 1, 2, ... in order: what
    /// wgpu's Vulkan backend needs to run SPIR-V through passthrough, as
    /// it numbers a layout's entries densely and cannot rewrite the
    /// SPIR-V's bindings to match.
    pub fn is_dense(&self) -> bool {
        self.groups().into_iter().all(|g| {
            self.group(g)
                .enumerate()
                .all(|(i, r)| r.slot.binding == i as u32)
        })
    }

    /// The GL binding point of each resource, as wgpu's GL backend numbers
    /// a pipeline layout that holds exactly these resources: groups in
    /// order, bindings in order within each, one counter for uniform
    /// buffers and one for textures (a GLSL `sampler2D` takes its
    /// texture's unit; the sampler itself takes none).
    pub fn gl_units(&self) -> Vec<(Slot, u8)> {
        let (mut buffers, mut textures) = (0u8, 0u8);
        let mut units = Vec::new();
        for resource in &self.resources {
            let counter = match resource.kind {
                ResourceKind::Uniforms { .. } | ResourceKind::Transforms => &mut buffers,
                ResourceKind::Texture { .. } => &mut textures,
                ResourceKind::Sampler { .. } => continue,
            };
            units.push((resource.slot, *counter));
            *counter += 1;
        }
        units
    }
}

/// The application's transforms global's name in whole shaders.
pub const USER_TRANSFORMS_VAR: &str = "user_transforms";
