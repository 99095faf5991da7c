//! An interpreter of the IR, in f64 or, op by op, in f32 as a GPU computes.
//!
//! [`eval`] walks the arena once, forward. Every operation rounds to the
//! chosen [`Real`] after each step, in the order the WGSL built-in's
//! definition gives (`dot` sums left to right, `normalize` is
//! `x / sqrt(dot(x, x))`), so the f32 run is the reference the GPU is held
//! to, and the f64 run is held to the independent reference model.
//!
//! [`apply`] is the semantics of one operation. It lives in `ir`, with
//! [`Value`] and [`Real`], because the optimiser's constant folder calls it
//! too, so folding can never disagree with evaluation; they are re-exported
//! here.
//!
//! An operation whose result is `f16` (the `Half` tier) rounds every step
//! of it to `f16` in the `f32` run ([`Real::round_half`]): each product
//! and partial sum of a `dot`, each step of `normalize`. The `f64` run
//! does not round, and stays the exact model of the IR.

pub mod bounds;
pub mod texture;

pub use crate::ir::{Real, Value, apply};
pub use texture::Derivatives;

use crate::ir::{Builtin, Expr, Handle, Input, Node, Program, Uniform};

/// The textures bound to a program, indexed like `Program::textures`
/// (`Compiled::textures` gives the spec's; any others may be bound).
pub type Textures = std::sync::Arc<[crate::texture::Image]>;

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
    /// The bound textures (read only by textured scenes).
    pub textures: Textures,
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
///
/// A texture sample is evaluated as at a point: its coordinate's
/// derivatives are zero, so it reads level 0, magnified. [`eval_quad`]
/// evaluates the 2 × 2 fragments a GPU shades together, whose
/// differences are the derivatives.
pub fn eval_all<R: Real>(
    program: &Program,
    env: &Env<R>,
    varyings: &[(Handle, Value<R>)],
) -> Vec<Value<R>> {
    let mut values: Vec<Value<R>> = Vec::with_capacity(program.nodes.len());
    for (i, node) in program.nodes.iter().enumerate() {
        let value = match node.expr {
            Expr::Sample { texture, coord } => {
                let (c, _) = values[coord.index()].float();
                sample(program, env, texture, c, &Derivatives::default())
            }
            _ => node_value(node, i, env, varyings, &values),
        };
        values.push(value);
    }
    values
}

/// Evaluates a 2 × 2 quad of fragments, in lane order `(x, y)`,
/// `(x + 1, y)`, `(x, y + 1)`, `(x + 1, y + 1)`: each lane's environment
/// and varyings, as [`eval_all`] takes them.
///
/// Every node is evaluated in every lane; a texture sample then takes its
/// coordinate's derivatives from the lanes' values, as a GPU's implicit
/// derivatives do (the "fine" ones: `∂/∂x` from the lane's own row,
/// `∂/∂y` from its own column).
pub fn eval_quad<R: Real>(
    program: &Program,
    envs: &[Env<R>; 4],
    varyings: &[Vec<(Handle, Value<R>)>; 4],
) -> [Vec<Value<R>>; 4] {
    let mut lanes: [Vec<Value<R>>; 4] =
        std::array::from_fn(|_| Vec::with_capacity(program.nodes.len()));
    for (i, node) in program.nodes.iter().enumerate() {
        match node.expr {
            Expr::Sample { texture, coord } => {
                let c: [[f64; 4]; 4] =
                    std::array::from_fn(|k| lanes[k][coord.index()].float().0.map(|x| x.to_f64()));
                for k in 0..4 {
                    let (x0, x1) = (k & 2, (k & 2) | 1);
                    let (y0, y1) = (k & 1, (k & 1) | 2);
                    let d = Derivatives {
                        dx: std::array::from_fn(|j| c[x1][j] - c[x0][j]),
                        dy: std::array::from_fn(|j| c[y1][j] - c[y0][j]),
                    };
                    let (own, _) = lanes[k][coord.index()].float();
                    let value = sample(program, &envs[k], texture, own, &d);
                    lanes[k].push(value);
                }
            }
            _ => {
                for k in 0..4 {
                    let value = node_value(node, i, &envs[k], &varyings[k], &lanes[k]);
                    lanes[k].push(value);
                }
            }
        }
    }
    lanes
}

/// One node's value, other than a texture sample's.
fn node_value<R: Real>(
    node: &Node,
    i: usize,
    env: &Env<R>,
    varyings: &[(Handle, Value<R>)],
    values: &[Value<R>],
) -> Value<R> {
    match node.expr {
        Expr::Input(Input::Position) => Value::vec3(env.position),
        Expr::Input(Input::Normal) => Value::vec3(env.normal),
        Expr::Input(Input::TexCoord) => {
            Value::Float([env.texcoord[0], env.texcoord[1], R::ZERO, R::ZERO], 2)
        }
        Expr::Input(Input::Tangent) => Value::Float(env.tangent, 4),
        Expr::TextureSize(texture) => {
            let [w, h] = env.textures[texture as usize].size().map(f64::from);
            Value::Float([R::of(w), R::of(h), R::ZERO, R::ZERO], 2)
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
            let args: Vec<&Value<R>> = expr.operands().iter().map(|h| &values[h.index()]).collect();
            apply(expr, node.ty, &args)
        }
    }
}

/// The sample of `texture` at coordinate `c` with derivatives `d`, in
/// f64 (the filter is not arithmetic a shader does) and rounded to `R`.
fn sample<R: Real>(
    program: &Program,
    env: &Env<R>,
    texture: u16,
    c: [R; 4],
    d: &Derivatives,
) -> Value<R> {
    let declared = &program.textures[texture as usize];
    let sampler = &program.samplers[declared.sampler as usize].sampler;
    let image = &env.textures[texture as usize];
    let c = c.map(|x| x.to_f64());
    let texel = if declared.is_cube() {
        texture::sample_cube(image, sampler, [c[0], c[1], c[2]], d)
    } else {
        texture::sample_2d(image, sampler, [c[0], c[1]], d)
    };
    Value::Float(texel.map(R::of), 4)
}

/// Evaluates the program's colour.
pub fn eval<R: Real>(program: &Program, env: &Env<R>) -> [R; 4] {
    let values = eval_all(program, env, &[]);
    values[program.color.index()].as_vec4()
}
