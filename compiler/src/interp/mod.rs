//! An interpreter of the IR, in f64 or, op by op, in f32 as a GPU computes.
//!
//! [`eval`] walks the arena once, forward. Every operation rounds to the
//! chosen [`Real`] after each step, in the order the WGSL built-in's
//! definition gives (`dot` sums left to right, `normalize` is
//! `x / sqrt(dot(x, x))`), so the f32 run is the reference the GPU is held
//! to, and the f64 run is held to the independent reference model.
//!
//! [`apply`] is the semantics of one operation; the builder's constant
//! folder calls it too, so folding can never disagree with evaluation.
//!
//! An operation whose result is `f16` (the `Half` tier) rounds every step
//! of it to `f16` in the `f32` run ([`Real::round_half`]): each product
//! and partial sum of a `dot`, each step of `normalize`. The `f64` run
//! does not round, and stays the exact model of the IR.

pub mod bounds;
mod value;

pub use value::{Real, Value};

use crate::ir::{Binary, Builtin, Expr, Handle, Input, Program, Texture, Type, Unary, Uniform};

/// The values a program reads from outside: attributes, built-ins, uniforms.
#[derive(Clone, Debug)]
pub struct Env<R: Real> {
    /// The object-space position attribute.
    pub position: [R; 3],
    /// The object-space normal attribute.
    pub normal: [R; 3],
    /// The texture-coordinate attribute (read only by textured scenes).
    pub texcoord: [R; 2],
    /// The tangent attribute, `w` the bitangent sign (read only by
    /// normal-mapped scenes).
    pub tangent: [R; 4],
    /// The fragment's facing.
    pub front_facing: bool,
    /// The uniform values.
    pub uniforms: Uniforms<R>,
}

/// Uniform values, column-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Uniforms<R: Real> {
    /// Object → eye.
    pub model_view: [[R; 4]; 4],
    /// Eye → clip.
    pub projection: [[R; 4]; 4],
    /// Inverse transpose of the model-view's upper 3×3.
    pub normal_matrix: [[R; 3]; 3],
    /// The runtime parameters, indexed like `Program::params`; components
    /// past a parameter's width are ignored.
    pub params: Vec<[R; 4]>,
}

impl Uniforms<f64> {
    /// Uniforms for a model-view matrix, with its normal matrix, an
    /// identity projection and the given parameter values.
    pub fn for_model_view(model_view: [[f64; 4]; 4], params: Vec<[f64; 4]>) -> Uniforms<f64> {
        Uniforms {
            model_view,
            projection: crate::spec::IDENTITY,
            normal_matrix: normal_matrix(model_view),
            params,
        }
    }

    /// Replaces the model-view matrix, recomputing the normal matrix.
    pub fn set_model_view(&mut self, model_view: [[f64; 4]; 4]) {
        self.model_view = model_view;
        self.normal_matrix = normal_matrix(model_view);
    }

    /// The same values rounded to another precision.
    pub fn to<R: Real>(&self) -> Uniforms<R> {
        Uniforms {
            model_view: self.model_view.map(|c| c.map(R::of)),
            projection: self.projection.map(|c| c.map(R::of)),
            normal_matrix: self.normal_matrix.map(|c| c.map(R::of)),
            params: self.params.iter().map(|p| p.map(R::of)).collect(),
        }
    }
}

/// The inverse transpose of a model-view's upper 3×3, column-major.
pub fn normal_matrix(model_view: [[f64; 4]; 4]) -> [[f64; 3]; 3] {
    let mv = glam::DMat4::from_cols_array_2d(&model_view);
    glam::DMat3::from_mat4(mv)
        .inverse()
        .transpose()
        .to_cols_array_2d()
}

/// Evaluates every node and returns the whole arena's values.
///
/// `varyings`, when given, replaces the value of each [`Expr::Varying`]
/// node (keyed by its handle) — the interpolated value a fragment sees.
/// Without it a varying passes its vertex value through unchanged.
pub fn eval_all<R: Real>(
    program: &Program,
    env: &Env<R>,
    varyings: &[(Handle, Value<R>)],
) -> Vec<Value<R>> {
    let mut values: Vec<Value<R>> = Vec::with_capacity(program.nodes.len());
    for (i, node) in program.nodes.iter().enumerate() {
        let value = match node.expr {
            Expr::Input(Input::Position) => Value::vec3(env.position),
            Expr::Input(Input::Normal) => Value::vec3(env.normal),
            Expr::Input(Input::TexCoord) => {
                Value::Float([env.texcoord[0], env.texcoord[1], R::ZERO, R::ZERO], 2)
            }
            Expr::Input(Input::Tangent) => Value::Float(env.tangent, 4),
            Expr::Sample { texture, coord } => {
                let (uv, _) = values[coord.index()].float();
                let texture = &program.textures[texture as usize];
                let texel = if texture.is_cube() {
                    sample_cube(texture, [uv[0], uv[1], uv[2]])
                } else {
                    sample(texture, [uv[0], uv[1]])
                };
                Value::Float(texel, 4)
            }
            Expr::Builtin(Builtin::FrontFacing) => Value::Bool(env.front_facing),
            Expr::Uniform(Uniform::ModelView) => Value::mat4(env.uniforms.model_view),
            Expr::Uniform(Uniform::Projection) => Value::mat4(env.uniforms.projection),
            Expr::Uniform(Uniform::NormalMatrix) => Value::mat3(env.uniforms.normal_matrix),
            Expr::Uniform(Uniform::Param { index, width }) => {
                Value::Float(env.uniforms.params[index as usize], width)
            }
            Expr::Varying(inner) => varyings
                .iter()
                .find(|(h, _)| h.index() == i)
                .map(|(_, v)| *v)
                .unwrap_or(values[inner.index()]),
            ref expr => {
                let args: Vec<&Value<R>> =
                    expr.operands().iter().map(|h| &values[h.index()]).collect();
                apply(expr, node.ty, &args)
            }
        };
        values.push(value);
    }
    values
}

/// Evaluates the program's colour.
pub fn eval<R: Real>(program: &Program, env: &Env<R>) -> [R; 4] {
    let values = eval_all(program, env, &[]);
    values[program.color.index()].as_vec4()
}

/// The semantics of one operation on already-evaluated operands.
///
/// `ty` is the node's result type. Inputs, built-ins, uniforms and varyings
/// have no operands to apply to; [`eval_all`] supplies them from the
/// [`Env`], and here they are a logic error.
pub fn apply<R: Real>(expr: &Expr, ty: Type, args: &[&Value<R>]) -> Value<R> {
    use Value::{Bool, Float};
    // Each step's rounding beyond `R`'s own: to f16 for an f16 result.
    let q: fn(R) -> R = if ty.is_half() { R::round_half } else { |x| x };
    match *expr {
        Expr::Const(c) => Value::of_const(c),
        Expr::Input(_)
        | Expr::Builtin(_)
        | Expr::Uniform(_)
        | Expr::Varying(_)
        | Expr::Sample { .. } => {
            unreachable!("{expr:?} reads the environment or the program's textures")
        }
        Expr::Compose(_) => {
            let mut out = [R::ZERO; 4];
            let mut k = 0;
            for arg in args {
                let (v, n) = arg.float();
                out[k..k + n].copy_from_slice(&v[..n]);
                k += n;
            }
            Float(out, k as u8)
        }
        Expr::Splat(_, n) => {
            let (v, _) = args[0].float();
            Float([v[0]; 4], n)
        }
        // f32 → f16 rounds (`q`); f16 → f32 is exact.
        Expr::Convert(_, _) => {
            let (v, n) = args[0].float();
            Float(v.map(q), n as u8)
        }
        Expr::Swizzle(_, ref pattern) => {
            let (v, _) = args[0].float();
            let mut out = [R::ZERO; 4];
            for (o, &p) in out.iter_mut().zip(pattern) {
                *o = v[p as usize];
            }
            Float(out, pattern.len() as u8)
        }
        Expr::Unary(op, _) => {
            let (v, n) = args[0].float();
            match op {
                Unary::Neg => Float(v.map(|x| -x), n as u8),
                Unary::Abs => Float(v.map(R::abs), n as u8),
                Unary::Sqrt => Float(v.map(|x| q(R::sqrt(x))), n as u8),
                Unary::InverseSqrt => Float(v.map(|x| q(R::ONE / R::sqrt(x))), n as u8),
                Unary::Exp2 => Float(v.map(|x| q(R::exp2(x))), n as u8),
                // Exact in every precision: the integer below is representable.
                Unary::Floor => Float(v.map(|x| q(R::of(x.to_f64().floor()))), n as u8),
                Unary::Length => Float(
                    [
                        q(R::sqrt(dot(&v[..n], &v[..n], q))),
                        R::ZERO,
                        R::ZERO,
                        R::ZERO,
                    ],
                    1,
                ),
                Unary::Normalize => {
                    let len = q(R::sqrt(dot(&v[..n], &v[..n], q)));
                    Float(v.map(|x| q(x / len)), n as u8)
                }
            }
        }
        Expr::Binary(op, _, _) => binary(op, ty, q, args[0], args[1]),
        Expr::Clamp(..) => {
            let (x, n) = args[0].float();
            let (lo, _) = args[1].float();
            let (hi, _) = args[2].float();
            let mut out = [R::ZERO; 4];
            for i in 0..n {
                out[i] = x[i].max(lo[i]).min(hi[i]);
            }
            Float(out, n as u8)
        }
        Expr::Select { .. } => match args[0] {
            Bool(true) => *args[1],
            Bool(false) => *args[2],
            other => unreachable!("select condition {other:?}"),
        },
    }
}

/// The texel nearest `coord`, with repeat wrapping: column
/// `⌊u · width⌋ mod width`, row `⌊v · height⌋ mod height` (Vulkan's
/// `NEAREST` filter and `REPEAT` address mode), the product rounded to `R`
/// as the GPU's scaling to texel space is.
pub fn sample<R: Real>(texture: &Texture, coord: [R; 2]) -> [R; 4] {
    let index = |c: R, n: u32| {
        let scaled = (c * R::of(f64::from(n))).to_f64().floor();
        // Every IR value is finite, so the scaled coordinate is too.
        scaled.rem_euclid(f64::from(n)) as u32
    };
    let i = index(coord[0], texture.width);
    let j = index(coord[1], texture.height);
    texture.texel(i, j).map(R::of)
}

/// The texel of cube map `texture` in direction `r`: Vulkan's face
/// selection ([`crate::ir::cube_face`]), then the nearest texel
/// `(⌊s · n⌋, ⌊t · n⌋)` of that face, clamped to the edge (cube maps
/// sample with `CLAMP_TO_EDGE`).
pub fn sample_cube<R: Real>(texture: &Texture, r: [R; 3]) -> [R; 4] {
    let (layer, s, t) = crate::ir::cube_face(r.map(|x| x.to_f64()));
    let n = f64::from(texture.width);
    let index = |c: f64| (c * n).floor().clamp(0.0, n - 1.0) as u32;
    texture.layer_texel(layer, index(s), index(t)).map(R::of)
}

/// `Σ aᵢbᵢ` left to right, each product and partial sum rounded by `q`.
fn dot<R: Real>(a: &[R], b: &[R], q: fn(R) -> R) -> R {
    let mut sum = q(a[0] * b[0]);
    for i in 1..a.len() {
        sum = q(sum + q(a[i] * b[i]));
    }
    sum
}

fn binary<R: Real>(op: Binary, ty: Type, q: fn(R) -> R, a: &Value<R>, b: &Value<R>) -> Value<R> {
    use Value::{Bool, Float};
    if let (Value::Mat(m, columns, rows), Float(v, _)) = (a, b) {
        debug_assert_eq!(op, Binary::Mul);
        let mut out = [R::ZERO; 4];
        for (r, o) in out.iter_mut().enumerate().take(*rows as usize) {
            let mut sum = m[0][r] * v[0];
            for c in 1..*columns as usize {
                sum = sum + m[c][r] * v[c];
            }
            *o = sum;
        }
        return Float(out, *rows);
    }
    let (x, nx) = a.float();
    let (y, ny) = b.float();
    let n = ty.width().map_or(nx.max(ny), usize::from);
    // Broadcast a scalar operand against a vector one.
    let at = |v: &[R; 4], w: usize, i: usize| if w == 1 { v[0] } else { v[i] };
    let zip = |f: &dyn Fn(R, R) -> R| {
        let mut out = [R::ZERO; 4];
        for (i, o) in out.iter_mut().enumerate().take(n) {
            *o = f(at(&x, nx, i), at(&y, ny, i));
        }
        Float(out, n as u8)
    };
    match op {
        Binary::Add => zip(&|s, t| q(s + t)),
        Binary::Sub => zip(&|s, t| q(s - t)),
        Binary::Mul => zip(&|s, t| q(s * t)),
        Binary::Div => zip(&|s, t| q(s / t)),
        Binary::Max => zip(&|s, t| s.max(t)),
        Binary::Min => zip(&|s, t| s.min(t)),
        Binary::Pow => zip(&|s, t| q(s.powf(t))),
        Binary::Dot => Float([dot(&x[..nx], &y[..ny], q), R::ZERO, R::ZERO, R::ZERO], 1),
        Binary::Reflect => {
            let k = q(R::TWO * dot(&y[..ny], &x[..nx], q));
            let mut out = [R::ZERO; 4];
            for i in 0..nx {
                out[i] = q(x[i] - q(k * y[i]));
            }
            Float(out, nx as u8)
        }
        Binary::Less => Bool(x[0] < y[0]),
        Binary::LessEqual => Bool(x[0] <= y[0]),
        Binary::Greater => Bool(x[0] > y[0]),
        Binary::GreaterEqual => Bool(x[0] >= y[0]),
        Binary::Equal => Bool(x[0] == y[0]),
    }
}
