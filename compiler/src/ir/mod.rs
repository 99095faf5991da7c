//! The lighting IR: a typed SSA expression DAG in one arena.
//!
//! A [`Program`] is a list of [`Node`]s. Each node is an [`Expr`] whose
//! operands are [`Handle`]s to *earlier* nodes, so the arena order is a
//! topological order and every pass is a single forward walk. There is no
//! control flow: the lighting equation is straight-line arithmetic, and its
//! branches (spot cutoff, `f_i`, facing) are [`Expr::Select`]s.
//!
//! Both shader stages live in one DAG. [`Expr::Varying`] marks the edge where
//! a value leaves the vertex stage and reaches the fragment stage
//! interpolated. [`Program::stages`] derives each node's stage from that,
//! and the lowering splits the DAG there into two entry points. The
//! interpreter treats a varying as the identity (one sample), or substitutes
//! interpolated values for it.
//!
//! It also holds what the stages above share about it: [`apply`], the
//! semantics of one operation on [`Value`]s, which the interpreter
//! evaluates with and the optimiser folds with, and the `f16` grid
//! ([`nearest16`]).
//!
//! Architecture invariant: this module knows nothing of naga, and imports
//! nothing from the stages above it (only `std`, `half` and itself).

mod builder;
mod print;
mod round;
mod semantics;
mod value;
mod verify;

pub use builder::Builder;
pub use round::{F16_MAX, down16, fits, nearest16, up16};
pub use semantics::{apply, binade, binade_scale};
pub use value::{Real, Value};
pub use verify::VerifyError;

use std::fmt;

/// A reference to a node of a [`Program`]: an index into its arena.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Handle(u32);

impl Handle {
    /// The node's index in the arena.
    pub fn index(self) -> usize {
        self.0 as usize
    }

    pub(crate) fn new(index: usize) -> Handle {
        Handle(u32::try_from(index).expect("IR arena exceeds u32"))
    }
}

impl fmt::Display for Handle {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "%{}", self.0)
    }
}

/// The scalar kinds a value can have.
///
/// `F32` is the float of every tier; the `Half` tier computes its
/// lighting in `F16` (`docs/accuracy.md`), reached through [`Expr::Convert`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    /// IEEE binary32.
    F32,
    /// IEEE binary16: 11 significant bits, largest finite 65504, smallest
    /// normal 2⁻¹⁴.
    F16,
    /// A boolean, from comparisons and `front_facing`.
    Bool,
}

/// The type of a node.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Type {
    /// One scalar.
    Scalar(Scalar),
    /// A vector of 2, 3 or 4 scalars.
    Vector(u8, Scalar),
    /// A float matrix with `columns` columns of `rows` rows.
    Matrix {
        /// Number of columns.
        columns: u8,
        /// Number of rows.
        rows: u8,
    },
}

impl Type {
    /// `f32`.
    pub const F32: Type = Type::Scalar(Scalar::F32);
    /// `bool`.
    pub const BOOL: Type = Type::Scalar(Scalar::Bool);
    /// `vec3<f32>`.
    pub const VEC3: Type = Type::Vector(3, Scalar::F32);
    /// `vec4<f32>`.
    pub const VEC4: Type = Type::Vector(4, Scalar::F32);
    /// `mat3x3<f32>`.
    pub const MAT3: Type = Type::Matrix {
        columns: 3,
        rows: 3,
    };
    /// `mat4x4<f32>`.
    pub const MAT4: Type = Type::Matrix {
        columns: 4,
        rows: 4,
    };

    /// The number of components of a scalar (1) or vector; `None` for matrices.
    pub fn width(self) -> Option<u8> {
        match self {
            Type::Scalar(_) => Some(1),
            Type::Vector(n, _) => Some(n),
            Type::Matrix { .. } => None,
        }
    }

    /// The scalar kind of a scalar or vector.
    pub fn scalar(self) -> Option<Scalar> {
        match self {
            Type::Scalar(s) | Type::Vector(_, s) => Some(s),
            Type::Matrix { .. } => Some(Scalar::F32),
        }
    }

    /// Whether this is a float scalar or vector, of either precision.
    pub fn is_float(self) -> bool {
        matches!(
            self,
            Type::Scalar(Scalar::F32 | Scalar::F16) | Type::Vector(_, Scalar::F32 | Scalar::F16)
        )
    }

    /// Whether this is an `f16` scalar or vector.
    pub fn is_half(self) -> bool {
        self.scalar() == Some(Scalar::F16)
    }

    /// The float precision of a float type (`F32` for anything else).
    pub fn float_scalar(self) -> Scalar {
        match self.scalar() {
            Some(Scalar::F16) => Scalar::F16,
            _ => Scalar::F32,
        }
    }

    /// An `f32` scalar (`n == 1`) or vector of `n` components.
    pub fn float(n: u8) -> Type {
        Type::float_of(n, Scalar::F32)
    }

    /// A float scalar (`n == 1`) or vector of `n` components of `scalar`.
    pub fn float_of(n: u8, scalar: Scalar) -> Type {
        if n == 1 {
            Type::Scalar(scalar)
        } else {
            Type::Vector(n, scalar)
        }
    }

    /// The same shape with another scalar (matrices stay `f32`).
    pub fn with_scalar(self, scalar: Scalar) -> Type {
        match self {
            Type::Scalar(_) => Type::Scalar(scalar),
            Type::Vector(n, _) => Type::Vector(n, scalar),
            m @ Type::Matrix { .. } => m,
        }
    }
}

impl fmt::Display for Type {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let scalar = |s: Scalar| match s {
            Scalar::F32 => "f32",
            Scalar::F16 => "f16",
            Scalar::Bool => "bool",
        };
        match *self {
            Type::Scalar(s) => f.write_str(scalar(s)),
            Type::Vector(n, s) => write!(f, "vec{n}<{}>", scalar(s)),
            Type::Matrix { columns, rows } => write!(f, "mat{columns}x{rows}<f32>"),
        }
    }
}

/// A constant value.
///
/// Floats are held in f64: the f64 interpreter sees the exact value the
/// spec gave, and the f32 interpreter and the lowering round it to f32, as
/// the emitted literal is.
#[derive(Clone, Copy, Debug)]
pub enum Const {
    /// A float scalar (`n == 1`) or vector; components past `n` are 0.
    Float {
        /// The components.
        value: [f64; 4],
        /// How many components are used.
        n: u8,
        /// Whether it is an `f16` constant (else `f32`).
        half: bool,
    },
    /// A boolean.
    Bool(bool),
}

impl Const {
    /// A float scalar.
    pub fn scalar(x: f64) -> Const {
        Const::vector([x, 0.0, 0.0, 0.0], 1)
    }

    /// An `f32` vector of the first `n` components of `value`.
    pub fn vector(value: [f64; 4], n: u8) -> Const {
        Const::float_of(value, n, Scalar::F32)
    }

    /// A float vector (or scalar, `n == 1`) of `scalar`, F32 or F16.
    pub fn float_of(value: [f64; 4], n: u8, scalar: Scalar) -> Const {
        let mut v = [0.0; 4];
        v[..n as usize].copy_from_slice(&value[..n as usize]);
        Const::Float {
            value: v,
            n,
            half: scalar == Scalar::F16,
        }
    }

    /// The constant's type.
    pub fn ty(&self) -> Type {
        match *self {
            Const::Float { n, half, .. } => {
                Type::float_of(n, if half { Scalar::F16 } else { Scalar::F32 })
            }
            Const::Bool(_) => Type::BOOL,
        }
    }

    /// Whether every component equals `x`.
    pub fn is_all(&self, x: f64) -> bool {
        match *self {
            Const::Float { value, n, .. } => value[..n as usize].iter().all(|&c| c == x),
            Const::Bool(_) => false,
        }
    }

    fn key(&self) -> ([u64; 4], u8) {
        match *self {
            // Normalise -0.0 apart from 0.0 by bits: they print differently
            // and must not be merged. An f16 constant is kept apart from the
            // f32 one of the same value.
            Const::Float { value, n, half } => (value.map(f64::to_bits), n | (u8::from(half) << 4)),
            Const::Bool(b) => ([b as u64, 0, 0, 0], 0),
        }
    }
}

impl PartialEq for Const {
    fn eq(&self, other: &Self) -> bool {
        self.key() == other.key()
    }
}

impl Eq for Const {}

impl std::hash::Hash for Const {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.key().hash(state);
    }
}

/// A per-vertex attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Input {
    /// Object-space position, `vec3<f32>` at location 0.
    Position,
    /// Object-space normal, `vec3<f32>` at location 1.
    Normal,
    /// Texture coordinate `(u, v)`, `vec2<f32>` at location 2.
    TexCoord,
    /// Object-space tangent along `+u` and, in `w`, the bitangent's sign
    /// (`B = w · (N × T)`, MikkTSpace's and glTF's convention),
    /// `vec4<f32>` at location 3.
    Tangent,
}

impl Input {
    /// The attribute's type.
    pub fn ty(self) -> Type {
        match self {
            Input::Position | Input::Normal => Type::VEC3,
            Input::TexCoord => Type::Vector(2, Scalar::F32),
            Input::Tangent => Type::VEC4,
        }
    }
}

/// How a sampler filters within one mip level (Vulkan's `VkFilter`,
/// for magnification and minification alike).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Filter {
    /// The texel the coordinate falls in.
    Nearest,
    /// The bilinear blend of the 2 × 2 texels around the coordinate.
    Linear,
}

/// What a sampler does with a coordinate outside [0, 1] (Vulkan's
/// `VkSamplerAddressMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Address {
    /// `i mod size`.
    Repeat,
    /// `clamp(i, 0, size − 1)`.
    ClampToEdge,
    /// `(size − 1) − mirror((i mod 2·size) − size)`.
    MirroredRepeat,
}

/// A sampler's state: what a sample does with a coordinate and its
/// derivatives (the level of detail).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sampler {
    /// The filter within a level.
    pub filter: Filter,
    /// How levels blend; `None` clamps the level of detail to 0, so only
    /// level 0 is read.
    pub mipmaps: Option<Filter>,
    /// The address modes along `u` and `v` (a cube map ignores them).
    pub address: [Address; 2],
}

impl Sampler {
    /// Whether a sample blends texels (a filtering sampler, which needs a
    /// filterable texture).
    pub fn filters(&self) -> bool {
        self.filter == Filter::Linear || self.mipmaps == Some(Filter::Linear)
    }
}

/// A sampler binding.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SamplerDecl {
    /// Its name in the shaders (`texture_sampler`).
    pub name: String,
    /// Its binding in the textures' bind group.
    pub binding: u32,
    /// Its state.
    pub sampler: Sampler,
}

/// A texture a program samples: its binding, its sampler, and its kind.
///
/// The program holds no texels and no size: the shaders sample whatever
/// texture is bound, under the sampler. The interpreter reads the texels
/// from its environment (`interp::Env::textures`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Texture {
    /// Its name in the shaders (`diffuse_map`).
    pub name: String,
    /// Its binding in the textures' bind group.
    pub binding: u32,
    /// The index into [`Program::samplers`] of the sampler it is sampled with.
    pub sampler: u16,
    /// A cube map (square faces in Vulkan's layer order `+x, −x, +y, −y,
    /// +z, −z`), sampled at a `vec3` direction with Vulkan's face
    /// selection ([`cube_face`]); else a 2D texture, sampled at a `vec2`.
    pub cube: bool,
}

impl Texture {
    /// Whether it is a cube map.
    pub fn is_cube(&self) -> bool {
        self.cube
    }
}

/// Vulkan's cube map face selection ("Cube Map Face Selection and
/// Transformations"): the face (layer) and the face coordinates `(s, t)`
/// of direction `r`.
///
/// The major axis is the component of largest magnitude; on a tie `z` wins
/// over `y` and `x`, and `y` over `x`. Then, from the spec's table,
///
/// | major | layer | sc | tc | ma |
/// |---|---|---|---|---|
/// | +x | 0 | −rz | −ry | rx |
/// | −x | 1 | +rz | −ry | rx |
/// | +y | 2 | +rx | +rz | ry |
/// | −y | 3 | +rx | −rz | ry |
/// | +z | 4 | +rx | −ry | rz |
/// | −z | 5 | −rx | −ry | rz |
///
/// and `s = ½(sc/|ma| + 1)`, `t = ½(tc/|ma| + 1)`. A zero direction
/// selects `+z` with `s = t = ½` (Vulkan leaves it undefined; every IR
/// direction sampled is a non-zero face centre).
pub fn cube_face(r: [f64; 3]) -> (u32, f64, f64) {
    let [x, y, z] = r;
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    let (layer, sc, tc, ma) = if az >= ax && az >= ay {
        if z >= 0.0 {
            (4, x, -y, z)
        } else {
            (5, -x, -y, z)
        }
    } else if ay >= ax {
        if y >= 0.0 {
            (2, x, z, y)
        } else {
            (3, x, -z, y)
        }
    } else if x >= 0.0 {
        (0, -z, -y, x)
    } else {
        (1, z, -y, x)
    };
    if ma == 0.0 {
        return (layer, 0.5, 0.5);
    }
    (
        layer,
        0.5 * (sc / ma.abs() + 1.0),
        0.5 * (tc / ma.abs() + 1.0),
    )
}

/// A fragment-stage built-in value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Builtin {
    /// Whether the fragment belongs to a front-facing primitive.
    FrontFacing,
}

/// A value the application supplies at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Uniform {
    /// Object → eye, `mat4x4<f32>`, affine.
    ModelView,
    /// Eye → clip, `mat4x4<f32>`.
    Projection,
    /// The inverse transpose of the model-view's upper 3×3, `mat3x3<f32>`.
    NormalMatrix,
    /// Runtime parameter `index` of [`Program::params`], a float scalar or
    /// vector of `width` components.
    Param {
        /// The index into [`Program::params`].
        index: u16,
        /// 1 for a scalar, else the vector width.
        width: u8,
    },
}

impl Uniform {
    /// The uniform's type.
    pub fn ty(self) -> Type {
        match self {
            Uniform::ModelView | Uniform::Projection => Type::MAT4,
            Uniform::NormalMatrix => Type::MAT3,
            Uniform::Param { width, .. } => Type::float(width),
        }
    }

    /// The name of a transform uniform in the shader ABI; parameters are
    /// named by their [`ParamDecl`].
    pub fn name(self) -> Option<&'static str> {
        match self {
            Uniform::ModelView => Some("model_view"),
            Uniform::Projection => Some("projection"),
            Uniform::NormalMatrix => Some("normal_matrix"),
            Uniform::Param { .. } => None,
        }
    }
}

/// One-operand operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Unary {
    /// `-x`.
    Neg,
    /// `|x|`, component-wise.
    Abs,
    /// `sqrt(x)`, component-wise.
    Sqrt,
    /// `inverseSqrt(x) = 1 / sqrt(x)`, component-wise.
    InverseSqrt,
    /// `exp2(x) = 2^x`, component-wise.
    Exp2,
    /// `x / length(x)` of a vector.
    Normalize,
    /// `length(x)` of a vector: a scalar.
    Length,
    /// `floor(x)`, component-wise: exact.
    Floor,
    /// The power of two `2⁻ᵉ` with `2ᵉ ≤ |x| < 2ᵉ⁺¹`, which scales `|x|`
    /// into [1, 2), component-wise and exactly: f32's
    /// `bitcast<f32>(0x7F000000 − (bitcast<u32>(x) & 0x7F800000))`, so
    /// `2¹²⁷` for 0 and for subnormal `x` (whether or not a GPU flushes
    /// them), and 0 for `|x| ≥ 2¹²⁷` (beyond the value range,
    /// [`fits`]). `f32` only. Overflow-safe normalisation scales by it
    /// (`lighting::guarded`): a product by a power of two rounds nothing,
    /// and costs two integer operations where `1 / m` costs a division.
    BinadeScale,
    /// The power of two `2ᵉ` with `2ᵉ ≤ m < 2ᵉ⁺¹` for `m` the largest
    /// `|component|` of an `f32` vector (or `|x|` of a scalar): a scalar,
    /// exactly, from the bits: the unsigned `max` of each component's
    /// `bitcast<u32>(xᵢ) & 0x7F800000` (the exponent field orders
    /// magnitudes as `max` of `|xᵢ|` would, to the binade), as f32. 0 where
    /// every component is 0 or subnormal. `1 / BinadeScale(MaxBinade(v))`
    /// below `2¹²⁷`: the overflow-safe normalisation scales by that and
    /// rescales the length by this, with no `abs` or float `max`.
    MaxBinade,
}

/// Two-operand operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Binary {
    /// `a + b`, same types.
    Add,
    /// `a - b`, same types.
    Sub,
    /// `a * b`: same types component-wise, or a vector and a scalar, or a
    /// matrix times a vector.
    Mul,
    /// `a / b`: same types, or a vector divided by a scalar.
    Div,
    /// `max(a, b)`, same types.
    Max,
    /// `min(a, b)`, same types.
    Min,
    /// `pow(a, b)`, same types; only reached with `a > 0` (see `lighting`).
    Pow,
    /// `dot(a, b)` of two vectors: a scalar.
    Dot,
    /// `reflect(a, b) = a - 2 dot(b, a) b` of two vectors.
    Reflect,
    /// `a < b` of two scalars.
    Less,
    /// `a <= b` of two scalars.
    LessEqual,
    /// `a > b` of two scalars.
    Greater,
    /// `a >= b` of two scalars.
    GreaterEqual,
    /// `a == b` of two scalars.
    Equal,
}

impl Binary {
    /// Whether this is a comparison yielding `bool`.
    pub fn is_comparison(self) -> bool {
        matches!(
            self,
            Binary::Less
                | Binary::LessEqual
                | Binary::Greater
                | Binary::GreaterEqual
                | Binary::Equal
        )
    }
}

/// An expression: one node's operation and operands.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Expr {
    /// A constant.
    Const(Const),
    /// A vertex attribute (vertex stage).
    Input(Input),
    /// A fragment built-in (fragment stage).
    Builtin(Builtin),
    /// A run-time uniform (either stage).
    Uniform(Uniform),
    /// A vertex-stage value, interpolated into the fragment stage.
    Varying(Handle),
    /// A vector built from scalars and vectors, in order.
    Compose(Vec<Handle>),
    /// A vector of `n` copies of a scalar.
    Splat(Handle, u8),
    /// Selected components of a vector, e.g. `.xyz` is `[0, 1, 2]`.
    Swizzle(Handle, Vec<u8>),
    /// Column `k` of a matrix: a vector of its rows, exact (GL's rescale
    /// factor reads the normal matrix's third column).
    Column(Handle, u8),
    /// A float value converted to another float precision (`f32` ↔ `f16`),
    /// correctly rounded; the `Half` tier's boundary.
    Convert(Handle, Scalar),
    /// A one-operand operation.
    Unary(Unary, Handle),
    /// A two-operand operation.
    Binary(Binary, Handle, Handle),
    /// `clamp(x, lo, hi)`, all the same type.
    Clamp(Handle, Handle, Handle),
    /// The filtered RGBA sample of texture `texture` (an index into
    /// [`Program::textures`]) at a `vec2` coordinate (`vec3` direction, for
    /// a cube map), under its sampler, at the level of detail its
    /// coordinate's screen-space derivatives give (WGSL's `textureSample`;
    /// fragment stage only).
    Sample {
        /// The index into [`Program::textures`].
        texture: u16,
        /// The `vec2<f32>` texture coordinate, or the `vec3<f32>` direction.
        coord: Handle,
    },
    /// Level 0's `(width, height)` of texture `texture`, as `vec2<f32>`
    /// (WGSL's `textureDimensions`): the bound texture's, whatever it is.
    TextureSize(u16),
    /// `condition ? accept : reject`, with a scalar `bool` condition.
    Select {
        /// The scalar condition.
        condition: Handle,
        /// The value when the condition holds.
        accept: Handle,
        /// The value otherwise.
        reject: Handle,
    },
}

impl Expr {
    /// The node's operands, in order.
    pub fn operands(&self) -> Vec<Handle> {
        match *self {
            Expr::Const(_)
            | Expr::Input(_)
            | Expr::Builtin(_)
            | Expr::Uniform(_)
            | Expr::TextureSize(_) => vec![],
            Expr::Varying(h)
            | Expr::Splat(h, _)
            | Expr::Swizzle(h, _)
            | Expr::Column(h, _)
            | Expr::Convert(h, _)
            | Expr::Unary(_, h)
            | Expr::Sample { coord: h, .. } => {
                vec![h]
            }
            Expr::Compose(ref parts) => parts.clone(),
            Expr::Binary(_, a, b) => vec![a, b],
            Expr::Clamp(x, lo, hi) => vec![x, lo, hi],
            Expr::Select {
                condition,
                accept,
                reject,
            } => vec![condition, accept, reject],
        }
    }
}

/// One node of the arena: an expression and its type.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// The operation.
    pub expr: Expr,
    /// The result type.
    pub ty: Type,
}

/// Where a node's value is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Stage {
    /// Depends on neither stage's inputs: constants, uniforms and what is
    /// computed from them alone. Lowered into whichever stage uses it.
    Any,
    /// Depends on vertex attributes.
    Vertex,
    /// Depends on varyings or fragment built-ins.
    Fragment,
}

/// A runtime parameter: a uniform the application sets.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ParamDecl {
    /// An identifier for it in generated code, e.g. `lights_0_position`.
    pub ident: String,
    /// 1 for a scalar, else the vector width.
    pub width: u8,
}

/// A lighting program: the arena and its two results.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// The arena, in topological order.
    pub nodes: Vec<Node>,
    /// The runtime parameters that [`Uniform::Param`] indexes, in uniform-block order.
    pub params: Vec<ParamDecl>,
    /// The textures that [`Expr::Sample`] indexes, in binding order; each is
    /// bound whether or not a live node samples it.
    pub textures: Vec<Texture>,
    /// The samplers that [`Texture::sampler`] indexes, in binding order.
    pub samplers: Vec<SamplerDecl>,
    /// The clip-space position, `vec4<f32>`, vertex stage.
    pub position: Handle,
    /// The fragment colour, `vec4<f32>`.
    pub color: Handle,
}

impl Program {
    /// The node behind a handle.
    pub fn node(&self, h: Handle) -> &Node {
        &self.nodes[h.index()]
    }

    /// Each node's stage, indexed like `nodes`.
    ///
    /// Stages only ever rise along an edge (`Any` < `Vertex` < `Fragment`),
    /// except through [`Expr::Varying`], which moves a vertex value into the
    /// fragment stage. [`Program::verify`] rejects nodes that mix stages any
    /// other way.
    pub fn stages(&self) -> Vec<Stage> {
        let mut stages: Vec<Stage> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let stage = match node.expr {
                Expr::Input(_) => Stage::Vertex,
                Expr::Builtin(_) | Expr::Varying(_) => Stage::Fragment,
                ref expr => expr
                    .operands()
                    .iter()
                    .map(|h| stages[h.index()])
                    .max()
                    .unwrap_or(Stage::Any),
            };
            stages.push(stage);
        }
        stages
    }

    /// Which nodes the results depend on, indexed like `nodes`.
    pub fn live(&self) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        live[self.position.index()] = true;
        live[self.color.index()] = true;
        for i in (0..self.nodes.len()).rev() {
            if live[i] {
                for h in self.nodes[i].expr.operands() {
                    live[h.index()] = true;
                }
            }
        }
        live
    }

    /// The varyings that reach the colour, in arena order.
    pub fn varyings(&self) -> Vec<Handle> {
        let live = self.live();
        (0..self.nodes.len())
            .filter(|&i| live[i] && matches!(self.nodes[i].expr, Expr::Varying(_)))
            .map(Handle::new)
            .collect()
    }

    /// Whether any live node reads `input`.
    pub fn uses(&self, expr: &Expr) -> bool {
        let live = self.live();
        self.nodes
            .iter()
            .zip(live)
            .any(|(node, live)| live && node.expr == *expr)
    }
}

impl Expr {
    /// Rewrites every operand handle through `f`.
    pub fn remap(&mut self, mut f: impl FnMut(Handle) -> Handle) {
        match self {
            Expr::Const(_)
            | Expr::Input(_)
            | Expr::Builtin(_)
            | Expr::Uniform(_)
            | Expr::TextureSize(_) => {}
            Expr::Varying(h)
            | Expr::Splat(h, _)
            | Expr::Swizzle(h, _)
            | Expr::Column(h, _)
            | Expr::Convert(h, _)
            | Expr::Unary(_, h)
            | Expr::Sample { coord: h, .. } => *h = f(*h),
            Expr::Compose(parts) => parts.iter_mut().for_each(|h| *h = f(*h)),
            Expr::Binary(_, a, b) => {
                *a = f(*a);
                *b = f(*b);
            }
            Expr::Clamp(x, lo, hi) => {
                *x = f(*x);
                *lo = f(*lo);
                *hi = f(*hi);
            }
            Expr::Select {
                condition,
                accept,
                reject,
            } => {
                *condition = f(*condition);
                *accept = f(*accept);
                *reject = f(*reject);
            }
        }
    }
}
