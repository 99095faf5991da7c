//! The ABI a spec chooses (`abi: (...)`, `docs/abi.md`): attribute
//! locations and formats, the bind groups and bindings of the uniform
//! block, the textures and the transforms, and the names the shaders use.
//!
//! [`Abi::default`] is lightc's ABI before the choice existed, exactly:
//! a spec that leaves `abi` out compiles to the same bytes as before.
//! `spec::check` checks every choice (ranges, names, collisions) and
//! points its errors into the spec; this file is the data alone.

/// How lightc writes a scene's shaders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Form {
    /// Whole shaders: a vertex and a fragment entry point, lightc's own
    /// vertex inputs and uniform block (WGSL, SPIR-V, GLSL).
    #[default]
    Whole,
    /// The lighting as WGSL functions with no entry points, for a
    /// renderer that has its own shaders (`docs/abi.md`, "Module form").
    /// WGSL only.
    Module,
}

impl Form {
    /// The name the CLI and the docs use: `whole` or `module`.
    pub fn name(self) -> &'static str {
        match self {
            Form::Whole => "whole",
            Form::Module => "module",
        }
    }
}

/// A vertex attribute's format: how the buffer stores it. The shader
/// reads every one as `f32`s (`vecN<f32>`, N the format's components);
/// it uses the first three (two for the texture coordinate) and ignores
/// the rest, except the tangent, which uses all four.
///
/// Only formats whose values reach the shader exactly are offered: an
/// `f16` widens to `f32` without rounding, so the interpreter sees what
/// the GPU sees. Normalised integer formats (`Snorm8x4`, ...) are not:
/// their decoding divides, and the GPU's rounding of it is not specified.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Deserialize)]
pub enum VertexFormat {
    /// Two `f32`s (8 bytes).
    Float32x2,
    /// Three `f32`s (12 bytes).
    Float32x3,
    /// Four `f32`s (16 bytes).
    Float32x4,
    /// Two `f16`s (4 bytes).
    Float16x2,
    /// Four `f16`s (8 bytes).
    Float16x4,
}

impl VertexFormat {
    /// Every format, in the order the docs list them.
    pub const ALL: [VertexFormat; 5] = [
        VertexFormat::Float32x2,
        VertexFormat::Float32x3,
        VertexFormat::Float32x4,
        VertexFormat::Float16x2,
        VertexFormat::Float16x4,
    ];

    /// The name as the spec and `wgpu::VertexFormat` spell it.
    pub fn name(self) -> &'static str {
        match self {
            VertexFormat::Float32x2 => "Float32x2",
            VertexFormat::Float32x3 => "Float32x3",
            VertexFormat::Float32x4 => "Float32x4",
            VertexFormat::Float16x2 => "Float16x2",
            VertexFormat::Float16x4 => "Float16x4",
        }
    }

    /// How many components the shader sees: 2, 3 or 4.
    pub fn components(self) -> u8 {
        match self {
            VertexFormat::Float32x2 | VertexFormat::Float16x2 => 2,
            VertexFormat::Float32x3 => 3,
            VertexFormat::Float32x4 | VertexFormat::Float16x4 => 4,
        }
    }

    /// Whether each component is an `f16` in the buffer.
    pub fn is_half(self) -> bool {
        matches!(self, VertexFormat::Float16x2 | VertexFormat::Float16x4)
    }

    /// The size in bytes of one value.
    pub fn size(self) -> u32 {
        u32::from(self.components()) * if self.is_half() { 2 } else { 4 }
    }
}

/// One vertex attribute's location and format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Attribute {
    /// The shader location, 0 to [`MAX_LOCATION`].
    pub location: u32,
    /// The buffer format.
    pub format: VertexFormat,
}

/// Which vertex attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum AttributeKind {
    /// The object-space position.
    Position,
    /// The object-space normal.
    Normal,
    /// The texture coordinate (textured scenes).
    TexCoord,
    /// The tangent, `w` the bitangent's sign (normal- and bump-mapped scenes).
    Tangent,
}

impl AttributeKind {
    /// Every attribute, in declaration order.
    pub const ALL: [AttributeKind; 4] = [
        AttributeKind::Position,
        AttributeKind::Normal,
        AttributeKind::TexCoord,
        AttributeKind::Tangent,
    ];

    /// The field name in `abi.attributes`, and the shader argument's name.
    pub fn name(self) -> &'static str {
        match self {
            AttributeKind::Position => "position",
            AttributeKind::Normal => "normal",
            AttributeKind::TexCoord => "texcoord",
            AttributeKind::Tangent => "tangent",
        }
    }

    /// How many components the lighting reads: 3, 3, 2 and 4.
    pub fn components(self) -> u8 {
        match self {
            AttributeKind::Position | AttributeKind::Normal => 3,
            AttributeKind::TexCoord => 2,
            AttributeKind::Tangent => 4,
        }
    }

    /// The formats with at least the components the lighting reads.
    pub fn formats(self) -> impl Iterator<Item = VertexFormat> {
        VertexFormat::ALL
            .into_iter()
            .filter(move |f| f.components() >= self.components())
    }
}

/// The vertex attributes: each one's location and format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Attributes {
    /// The object-space position (default: location 0, `Float32x3`).
    pub position: Attribute,
    /// The object-space normal (default: location 1, `Float32x3`).
    pub normal: Attribute,
    /// The texture coordinate (default: location 2, `Float32x2`).
    pub texcoord: Attribute,
    /// The tangent (default: location 3, `Float32x4`).
    pub tangent: Attribute,
}

impl Attributes {
    /// One attribute's choice.
    pub fn get(&self, kind: AttributeKind) -> Attribute {
        match kind {
            AttributeKind::Position => self.position,
            AttributeKind::Normal => self.normal,
            AttributeKind::TexCoord => self.texcoord,
            AttributeKind::Tangent => self.tangent,
        }
    }

    /// One attribute's choice, to change.
    pub fn get_mut(&mut self, kind: AttributeKind) -> &mut Attribute {
        match kind {
            AttributeKind::Position => &mut self.position,
            AttributeKind::Normal => &mut self.normal,
            AttributeKind::TexCoord => &mut self.texcoord,
            AttributeKind::Tangent => &mut self.tangent,
        }
    }
}

/// A bind group and a binding in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Slot {
    /// The bind group, 0 to [`MAX_GROUP`].
    pub group: u32,
    /// The binding, 0 to [`MAX_BINDING`].
    pub binding: u32,
}

impl std::fmt::Display for Slot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "group {}, binding {}", self.group, self.binding)
    }
}

/// lightc's uniform block: where it is bound and what it is called.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct UniformBlock {
    /// Its group and binding (default: group 0, binding 0).
    pub slot: Slot,
    /// The struct's name; `None` takes the form's default
    /// ([`Abi::uniform_struct`]).
    pub struct_name: Option<String>,
    /// Put before every member's name (default: none): `u_` makes
    /// `u_model_view`, `u_lights_0_position`.
    pub member_prefix: String,
}

/// Where the sampler and the texture maps are bound. The maps a scene
/// has take the bindings from `first` on, densely, in the order diffuse,
/// specular, normal, bump, environment (`docs/abi.md`, "Textures").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TextureBindings {
    /// The bind group of the sampler and the maps (default: 1).
    pub group: u32,
    /// The sampler's binding (default: 0).
    pub sampler: u32,
    /// The first map's binding (default: 1).
    pub first: u32,
}

impl TextureBindings {
    /// The binding of the map at `index` (0 for the first map the scene has).
    pub fn map(&self, index: u32) -> u32 {
        self.first + index
    }

    /// The sampler's slot.
    pub fn sampler_slot(&self) -> Slot {
        Slot {
            group: self.group,
            binding: self.sampler,
        }
    }
}

/// Where the shaders read `model_view`, `projection` and `normal_matrix`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Default)]
pub enum TransformSource {
    /// The first three members of lightc's uniform block (the default).
    #[default]
    Block,
    /// A struct of the application's, at a binding of its own.
    User(UserTransforms),
}

/// The application's struct that holds the transforms: three members,
/// `mat4x4<f32>`, `mat4x4<f32>` and `mat3x3<f32>`, at offsets 0, 64 and
/// 128 (176 bytes; a buffer bound there may be longer).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct UserTransforms {
    /// Its group and binding.
    pub slot: Slot,
    /// The struct's name.
    pub struct_name: String,
    /// The model-view member's name (default `model_view`).
    pub model_view: String,
    /// The projection member's name (default `projection`).
    pub projection: String,
    /// The normal matrix member's name (default `normal_matrix`).
    pub normal_matrix: String,
}

impl UserTransforms {
    /// The member names, in block order.
    pub fn members(&self) -> [&str; 3] {
        [&self.model_view, &self.projection, &self.normal_matrix]
    }
}

/// Every ABI choice of a scene (`abi: (...)` in the spec).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Abi {
    /// The module form's prefix: its functions are `PREFIX_shade`, ...,
    /// and every global and type it declares starts with `PREFIX_`
    /// (default `lightc`).
    pub prefix: String,
    /// The module form's `#define_import_path` for naga_oil, if any.
    pub import_path: Option<String>,
    /// The vertex entry point's name (default `vs_main`).
    pub vertex_entry: String,
    /// The fragment entry point's name (default `fs_main`).
    pub fragment_entry: String,
    /// The vertex attributes.
    pub attributes: Attributes,
    /// lightc's uniform block.
    pub uniforms: UniformBlock,
    /// The sampler and the maps.
    pub textures: TextureBindings,
    /// Where the transforms come from.
    pub transforms: TransformSource,
}

/// The largest vertex location: WebGPU guarantees 16 attributes.
pub const MAX_LOCATION: u32 = 15;
/// The largest bind group: WebGPU guarantees 4.
pub const MAX_GROUP: u32 = 3;
/// The largest binding: WebGPU guarantees 1000 per bind group.
pub const MAX_BINDING: u32 = 999;

impl Default for Abi {
    /// lightc's ABI before it could be chosen (`docs/abi.md`).
    fn default() -> Self {
        use super::*;
        let attribute = |location, format| Attribute { location, format };
        Abi {
            prefix: "lightc".into(),
            import_path: None,
            vertex_entry: VERTEX_ENTRY.into(),
            fragment_entry: FRAGMENT_ENTRY.into(),
            attributes: Attributes {
                position: attribute(POSITION_LOCATION, VertexFormat::Float32x3),
                normal: attribute(NORMAL_LOCATION, VertexFormat::Float32x3),
                texcoord: attribute(TEXCOORD_LOCATION, VertexFormat::Float32x2),
                tangent: attribute(TANGENT_LOCATION, VertexFormat::Float32x4),
            },
            uniforms: UniformBlock {
                slot: Slot {
                    group: TRANSFORMS_GROUP,
                    binding: TRANSFORMS_BINDING,
                },
                struct_name: None,
                member_prefix: String::new(),
            },
            textures: TextureBindings {
                group: TEXTURES_GROUP,
                sampler: SAMPLER_BINDING,
                first: FIRST_TEXTURE_BINDING,
            },
            transforms: TransformSource::Block,
        }
    }
}

impl Abi {
    /// The uniform struct's name in `form`: the chosen one, else
    /// `Transforms` for whole shaders and `PREFIX_Uniforms` for the module.
    pub fn uniform_struct(&self, form: Form) -> String {
        match (&self.uniforms.struct_name, form) {
            (Some(name), _) => name.clone(),
            (None, Form::Whole) => super::TRANSFORMS.into(),
            (None, Form::Module) => format!("{}_Uniforms", self.prefix),
        }
    }

    /// The name of a global (or type) the shaders declare: as it is in
    /// whole shaders, `PREFIX_NAME` in the module form, whose text sits
    /// beside the application's own.
    pub fn global_name(&self, form: Form, name: &str) -> String {
        match form {
            Form::Whole => name.into(),
            Form::Module => format!("{}_{name}", self.prefix),
        }
    }

    /// The uniform block's global: `transforms` in whole shaders (its
    /// name before the ABI could be chosen), `PREFIX_uniforms` in the
    /// module form.
    pub fn uniforms_var(&self, form: Form) -> String {
        match form {
            Form::Whole => super::TRANSFORMS_VAR.into(),
            Form::Module => format!("{}_uniforms", self.prefix),
        }
    }

    /// Whether the transforms are members of lightc's block.
    pub fn transforms_in_block(&self) -> bool {
        self.transforms == TransformSource::Block
    }

    /// The application's transforms struct, when it has one.
    pub fn user_transforms(&self) -> Option<&UserTransforms> {
        match &self.transforms {
            TransformSource::User(user) => Some(user),
            TransformSource::Block => None,
        }
    }
}

/// Why `name` cannot be an identifier that naga's WGSL writer keeps as
/// written, or `None` when it can: ASCII letters, digits and `_`,
/// starting with a letter, ending with neither a digit nor `_` (naga
/// appends `_` to both), and no `__` (naga merges it). Keywords are
/// checked apart, against naga's own list (`lower::reserved`).
pub fn identifier_problem(name: &str) -> Option<&'static str> {
    let mut chars = name.chars();
    match chars.next() {
        None => return Some("it is empty"),
        Some(c) if !c.is_ascii_alphabetic() => return Some("it does not start with a letter"),
        Some(_) => {}
    }
    if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Some("it has a character other than an ASCII letter, digit or `_`");
    }
    if name.ends_with(|c: char| c.is_ascii_digit()) {
        return Some("it ends with a digit, to which naga's WGSL writer appends `_`");
    }
    if name.ends_with('_') {
        return Some("it ends with `_`, which naga's WGSL writer drops");
    }
    if name.contains("__") {
        return Some("it has `__`, which naga's WGSL writer merges into one `_`");
    }
    None
}

/// What an identifier choice allows, for error messages.
pub const IDENTIFIER_ALLOWED: &str = "ASCII letters, digits and `_`, starting with a letter, \
     ending with a letter, without `__`, and not a WGSL keyword or built-in name";
