//! What a conforming GPU may compute for each node: a rigorous interval.
//!
//! [`eval_all`] walks the arena like [`super::eval_all`], but each float
//! component is an [`Interval`] of `f32` values that holds every result a
//! GPU may produce under the precision rules of the WGSL and Vulkan specs,
//! given the same `f32` inputs and uniforms. The per-operation rules, with
//! their sources, are in `docs/tolerances.md`; in short:
//!
//! - `+`, `-`, `*` are correctly rounded, and may be contracted into `fma`:
//!   the exact range, rounded outward to the `f32` grid, covers both.
//! - `/` is 2.5 ULP for divisors in [2⁻¹²⁶, 2¹²⁶]; `inverseSqrt` 2 ULP;
//!   `sqrt` is inherited from `1 / inverseSqrt`; `length`, `normalize`,
//!   `dot`, `reflect` from their definitions, summed in any order.
//! - `pow` is inherited from `exp2(y · log2(x))`; `exp2` is 3 + 2|x| ULP;
//!   `log2` 3 ULP outside [0.5, 2] and 2⁻²¹ absolute inside.
//! - `max`, `min`, `clamp`, `abs`, negation, selects are exact.
//! - Any subnormal input or result may be flushed to zero.
//!
//! Each rule is stated for a [`Format`]: [`F32`] for `f32` nodes, [`F16`]
//! for the `Half` tier's `f16` nodes, whose allowances the specs give
//! separately (`docs/tolerances.md`, "f16").
//!
//! A comparison whose operands' intervals overlap may go either way on a
//! GPU: it is [`Truth::Either`]. A select on it takes the hull of both
//! branches, unless the caller forces the condition ([`color`] does, for up
//! to [`MAX_FORCED`] such comparisons, so the check stays tight).
//!
//! The interval model is one compliant evaluation's superset, so the f32
//! interpreter's value (which is one compliant evaluation) always lies
//! inside; the tests check that.
//!
//! This file is the evaluation over the IR. The formats, their grids and
//! directed rounding are in `format.rs`, the interval type and the
//! arithmetic on it in `interval.rs`, and texture samples (levels of
//! detail, filtering, the sampler's precision) in `texture.rs`; all of it
//! is re-exported here.

use crate::ir::{Binary, Builtin, Expr, Handle, Input, Program, Type, Unary, Uniform};

use super::Env;

mod format;
mod interval;
pub mod ranges;
mod texture;

pub use format::{
    DIV_ULP, EXP2_ULP, F16, F32, Format, INVERSE_SQRT_ULP, LOG2_ABSOLUTE, LOG2_ULP, MIN_NORMAL,
    ULP_RELATIVE, ULP_SUBNORMAL, UNIT_ROUNDOFF, down16, down32, nearest16, up16, up32,
};
pub use interval::{Interval, Truth, abs, max, min, neg};
pub use texture::{
    Derivatives, FILTER_STEP_UNITS, Limits, SAMPLER_RELATIVE, SRGB_DECODE_STEPS, filter_error,
    lod_bounds, sample_2d, sample_cube, srgb_decode_tolerance,
};

/// One fragment of a quad, as [`eval_quad`] takes it: its environment and
/// its varyings' bounds.
pub type Lane<'a> = (&'a Env<f32>, &'a [(Handle, Bound)]);

/// How many ambiguous comparisons [`color`] enumerates before it falls back
/// to hulls.
pub const MAX_FORCED: usize = 4;

/// One node's set of possible GPU values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// A float scalar (`n == 1`) or vector of `n` components.
    Float([Interval; 4], u8),
    /// A column-major matrix, `columns` × `rows`.
    Mat([[Interval; 4]; 4], u8, u8),
    /// A boolean.
    Bool(Truth),
}

impl Bound {
    /// The components and count of a float scalar or vector.
    pub fn float(&self) -> ([Interval; 4], usize) {
        match *self {
            Bound::Float(v, n) => (v, n as usize),
            ref other => unreachable!("expected a float, found {other:?}"),
        }
    }

    /// The four components of a `vec4`.
    pub fn as_vec4(&self) -> [Interval; 4] {
        self.float().0
    }

    /// The inputs as a GPU reads them.
    fn vec3(v: [f32; 3]) -> Bound {
        let zero = Interval::point(0.0);
        Bound::Float(
            [
                Interval::input(v[0]),
                Interval::input(v[1]),
                Interval::input(v[2]),
                zero,
            ],
            3,
        )
    }

    fn mat<const C: usize>(m: [[f32; C]; C]) -> Bound {
        let mut out = [[Interval::point(0.0); 4]; 4];
        for c in 0..C {
            for r in 0..C {
                out[c][r] = Interval::input(m[c][r]);
            }
        }
        Bound::Mat(out, C as u8, C as u8)
    }

    fn hull(self, other: Bound) -> Bound {
        match (self, other) {
            (Bound::Float(a, n), Bound::Float(b, _)) => {
                let mut out = a;
                for i in 0..n as usize {
                    out[i] = a[i].hull(b[i]);
                }
                Bound::Float(out, n)
            }
            (Bound::Bool(a), Bound::Bool(b)) => Bound::Bool(if a == b { a } else { Truth::Either }),
            (a, _) => a,
        }
    }
}

/// The result of [`eval_all`]: every node's bound, and the comparisons
/// that could go either way and were not forced.
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// Each node's bound, indexed like the arena.
    pub values: Vec<Bound>,
    /// The ambiguous comparisons, in arena order.
    pub ambiguous: Vec<Handle>,
}

/// Bounds every node, given the GPU's `f32` inputs.
///
/// `varyings` replaces the bound of each [`Expr::Varying`] node (the
/// interpolated values a fragment may see); `forced` fixes the outcome of
/// ambiguous comparisons (a select on an unforced one takes the hull of
/// both branches). A texture sample is bounded as at a point (its
/// derivatives zero); [`eval_quad`] bounds a fragment of a 2 × 2 quad.
/// `limits` is the adapter's sampler precision.
pub fn eval_all(
    program: &Program,
    env: &Env<f32>,
    varyings: &[(Handle, Bound)],
    forced: &[(Handle, bool)],
    limits: &Limits,
) -> Evaluation {
    evaluate(program, &[(env, varyings)], forced, 0, limits)
}

/// [`eval_all`] for lane `lane` of a 2 × 2 quad of fragments (lane order
/// `(x, y)`, `(x + 1, y)`, `(x, y + 1)`, `(x + 1, y + 1)`), each lane with
/// its environment and varyings: every lane is bounded, and a texture
/// sample's derivatives are the lanes' differences ([`Derivatives::of_quad`]).
/// `forced` applies to `lane`, whose comparisons alone are reported.
pub fn eval_quad(
    program: &Program,
    lanes: &[Lane<'_>; 4],
    forced: &[(Handle, bool)],
    lane: usize,
    limits: &Limits,
) -> Evaluation {
    evaluate(program, lanes, forced, lane, limits)
}

fn evaluate(
    program: &Program,
    lanes: &[Lane<'_>],
    forced: &[(Handle, bool)],
    lane: usize,
    limits: &Limits,
) -> Evaluation {
    let mut values: Vec<Vec<Bound>> = lanes
        .iter()
        .map(|_| Vec::with_capacity(program.nodes.len()))
        .collect();
    let mut ambiguous = Vec::new();
    for (i, node) in program.nodes.iter().enumerate() {
        if let Expr::Sample { texture, coord } = node.expr {
            let derivatives = if lanes.len() == 4 {
                let c: [[Interval; 4]; 4] =
                    std::array::from_fn(|k| values[k][coord.index()].float().0);
                Derivatives::of_quad(c)
            } else {
                Derivatives::ZERO
            };
            for (k, (env, _)) in lanes.iter().enumerate() {
                let (c, _) = values[k][coord.index()].float();
                let value = sample(program, env, texture, c, &derivatives, limits);
                values[k].push(value);
            }
            continue;
        }
        for (k, (env, varyings)) in lanes.iter().enumerate() {
            let value = node_bound(node, i, env, varyings, &values[k]);
            let value = match value {
                Bound::Bool(Truth::Either) if k == lane => {
                    match forced.iter().find(|(h, _)| h.index() == i) {
                        Some(&(_, b)) => Bound::Bool(if b { Truth::True } else { Truth::False }),
                        None => {
                            ambiguous.push(Handle::new(i));
                            value
                        }
                    }
                }
                other => other,
            };
            values[k].push(value);
        }
    }
    Evaluation {
        values: values.swap_remove(lane),
        ambiguous,
    }
}

/// One node's bound, other than a texture sample's.
fn node_bound(
    node: &crate::ir::Node,
    i: usize,
    env: &Env<f32>,
    varyings: &[(Handle, Bound)],
    values: &[Bound],
) -> Bound {
    match node.expr {
        Expr::Input(Input::Position) => Bound::vec3(env.position),
        Expr::Input(Input::Normal) => Bound::vec3(env.normal),
        Expr::Input(Input::TexCoord) => {
            let [u, v] = env.texcoord;
            let zero = Interval::point(0.0);
            Bound::Float([Interval::input(u), Interval::input(v), zero, zero], 2)
        }
        Expr::Input(Input::Tangent) => Bound::Float(env.tangent.map(Interval::input), 4),
        Expr::TextureSize(texture) => {
            let [w, h] = env.textures[texture as usize].size().map(f64::from);
            let zero = Interval::point(0.0);
            Bound::Float([Interval::point(w), Interval::point(h), zero, zero], 2)
        }
        Expr::Builtin(Builtin::FrontFacing) => Bound::Bool(if env.front_facing {
            Truth::True
        } else {
            Truth::False
        }),
        Expr::Uniform(Uniform::ModelView) => Bound::mat(env.uniforms.model_view),
        Expr::Uniform(Uniform::Projection) => Bound::mat(env.uniforms.projection),
        Expr::Uniform(Uniform::NormalMatrix) => Bound::mat(env.uniforms.normal_matrix),
        Expr::Uniform(Uniform::Param { index, width }) => Bound::Float(
            env.uniforms.params[index as usize].map(Interval::input),
            width,
        ),
        Expr::Varying(inner) => varyings
            .iter()
            .find(|(h, _)| h.index() == i)
            .map(|(_, v)| *v)
            .unwrap_or(values[inner.index()]),
        ref expr => {
            let args: Vec<&Bound> = expr.operands().iter().map(|h| &values[h.index()]).collect();
            apply(expr, node.ty, &args)
        }
    }
}

/// The bound of a sample of `texture` at a coordinate in `c`.
fn sample(
    program: &Program,
    env: &Env<f32>,
    texture: u16,
    c: [Interval; 4],
    d: &Derivatives,
    limits: &Limits,
) -> Bound {
    let declared = &program.textures[texture as usize];
    let sampler = &program.samplers[declared.sampler as usize].sampler;
    let image = &env.textures[texture as usize];
    let texel = if declared.is_cube() {
        sample_cube(image, sampler, [c[0], c[1], c[2]], d, limits)
    } else {
        sample_2d(image, sampler, [c[0], c[1]], d, limits)
    };
    Bound::Float(texel, 4)
}

/// The bound of one operation on bounded operands.
pub fn apply(expr: &Expr, ty: Type, args: &[&Bound]) -> Bound {
    use Bound::{Bool, Float};
    let zero = Interval::point(0.0);
    // The format the operation rounds to: its result's, or for a
    // comparison (exact either way) its operands'.
    let f = Format::of(ty);
    match *expr {
        Expr::Const(c) => match super::Value::<f32>::of_const(c) {
            super::Value::Float(v, n) => {
                Float(v.map(|x| f.flushed(Interval::point(f64::from(x)))), n)
            }
            super::Value::Bool(b) => Bool(if b { Truth::True } else { Truth::False }),
            super::Value::Mat(..) => unreachable!("no matrix constants"),
        },
        Expr::Input(_)
        | Expr::Builtin(_)
        | Expr::Uniform(_)
        | Expr::Varying(_)
        | Expr::Sample { .. }
        | Expr::TextureSize(_) => {
            unreachable!("{expr:?} reads the environment or the bound textures")
        }
        Expr::Compose(_) => {
            let mut out = [zero; 4];
            let mut k = 0;
            for arg in args {
                let (v, n) = arg.float();
                out[k..k + n].copy_from_slice(&v[..n]);
                k += n;
            }
            Float(out, k as u8)
        }
        Expr::Splat(_, n) => Float([args[0].float().0[0]; 4], n),
        // Correctly rounded; f16 to f32 is exact, f32 to f16 rounds each
        // end to the f16 grid (and may flush an f16 subnormal).
        Expr::Convert(_, _) => {
            let (v, n) = args[0].float();
            let mut out = [zero; 4];
            for i in 0..n {
                out[i] = f.rounded(v[i].lo, v[i].hi);
            }
            Float(out, n as u8)
        }
        Expr::Swizzle(_, ref pattern) => {
            let (v, _) = args[0].float();
            let mut out = [zero; 4];
            for (o, &p) in out.iter_mut().zip(pattern) {
                *o = v[p as usize];
            }
            Float(out, pattern.len() as u8)
        }
        // Exact.
        Expr::Column(_, k) => match args[0] {
            Bound::Mat(m, _, rows) => Float(m[k as usize], *rows),
            other => unreachable!("column of {other:?}"),
        },
        Expr::Unary(op, _) => {
            let (v, n) = args[0].float();
            let mut out = [zero; 4];
            match op {
                Unary::Neg => (0..n).for_each(|i| out[i] = neg(v[i])),
                Unary::Abs => (0..n).for_each(|i| out[i] = abs(v[i])),
                Unary::Sqrt => (0..n).for_each(|i| out[i] = f.sqrt(v[i])),
                Unary::InverseSqrt => (0..n).for_each(|i| out[i] = f.inverse_sqrt(v[i])),
                Unary::Exp2 => (0..n).for_each(|i| out[i] = f.exp2(v[i])),
                // Exact and monotone.
                Unary::Floor => (0..n).for_each(|i| {
                    out[i] = Interval {
                        lo: v[i].lo.floor(),
                        hi: v[i].hi.floor(),
                    }
                }),
                // Exact, and falling as |x| grows.
                Unary::BinadeScale => (0..n).for_each(|i| {
                    let a = abs(v[i]);
                    out[i] = Interval {
                        lo: crate::ir::binade_scale(a.hi),
                        hi: crate::ir::binade_scale(a.lo),
                    }
                }),
                // Exact, and rising with each |xᵢ|.
                Unary::MaxBinade => {
                    let (mut lo, mut hi) = (0.0f64, 0.0f64);
                    for x in &v[..n] {
                        let a = abs(*x);
                        lo = lo.max(crate::ir::binade(a.lo));
                        hi = hi.max(crate::ir::binade(a.hi));
                    }
                    return Float([Interval { lo, hi }, zero, zero, zero], 1);
                }
                Unary::Length => return Float([f.length(&v[..n]), zero, zero, zero], 1),
                Unary::Normalize => out[..n].copy_from_slice(&f.normalize(&v[..n])),
            }
            Float(out, n as u8)
        }
        Expr::Binary(op, _, _) => binary(op, ty, args[0], args[1]),
        Expr::Clamp(..) => {
            let (x, n) = args[0].float();
            let (lo, _) = args[1].float();
            let (hi, _) = args[2].float();
            let mut out = [zero; 4];
            for i in 0..n {
                out[i] = min(max(x[i], lo[i]), hi[i]);
            }
            Float(out, n as u8)
        }
        Expr::Select { .. } => match args[0] {
            Bool(Truth::True) => *args[1],
            Bool(Truth::False) => *args[2],
            Bool(Truth::Either) => args[1].hull(*args[2]),
            other => unreachable!("select condition {other:?}"),
        },
    }
}

fn binary(op: Binary, ty: Type, a: &Bound, b: &Bound) -> Bound {
    use Bound::{Bool, Float};
    let zero = Interval::point(0.0);
    let f = Format::of(ty);
    if let (Bound::Mat(m, columns, rows), Float(v, _)) = (a, b) {
        let mut out = [zero; 4];
        for (r, o) in out.iter_mut().enumerate().take(*rows as usize) {
            let row: Vec<Interval> = (0..*columns as usize).map(|c| m[c][r]).collect();
            *o = f.dot(&row, &v[..*columns as usize]);
        }
        return Float(out, *rows);
    }
    let (x, nx) = a.float();
    let (y, ny) = b.float();
    let n = ty.width().map_or(nx.max(ny), usize::from);
    let at = |v: &[Interval; 4], w: usize, i: usize| if w == 1 { v[0] } else { v[i] };
    let zip = |f: &dyn Fn(Interval, Interval) -> Interval| {
        let mut out = [zero; 4];
        for (i, o) in out.iter_mut().enumerate().take(n) {
            *o = f(at(&x, nx, i), at(&y, ny, i));
        }
        Float(out, n as u8)
    };
    match op {
        Binary::Add => zip(&|p, q| f.add(p, q)),
        Binary::Sub => zip(&|p, q| f.sub(p, q)),
        Binary::Mul => zip(&|p, q| f.mul(p, q)),
        Binary::Div => zip(&|p, q| f.div(p, q)),
        Binary::Max => zip(&max),
        Binary::Min => zip(&min),
        Binary::Pow => zip(&|p, q| f.pow(p, q)),
        Binary::Dot => Float([f.dot(&x[..nx], &y[..ny]), zero, zero, zero], 1),
        Binary::Reflect => {
            // e1 − 2 dot(e2, e1) e2, op by op.
            let k = f.mul(Interval::point(2.0), f.dot(&y[..ny], &x[..nx]));
            let mut out = [zero; 4];
            for i in 0..nx {
                out[i] = f.sub(x[i], f.mul(k, y[i]));
            }
            Float(out, nx as u8)
        }
        Binary::Less => Bool(Truth::of(x[0].hi < y[0].lo, x[0].lo >= y[0].hi)),
        Binary::LessEqual => Bool(Truth::of(x[0].hi <= y[0].lo, x[0].lo > y[0].hi)),
        Binary::Greater => Bool(Truth::of(x[0].lo > y[0].hi, x[0].hi <= y[0].lo)),
        Binary::GreaterEqual => Bool(Truth::of(x[0].lo >= y[0].hi, x[0].hi < y[0].lo)),
        Binary::Equal => Bool(Truth::of(
            x[0].lo == x[0].hi && y[0].lo == y[0].hi && x[0].lo == y[0].lo,
            x[0].hi < y[0].lo || x[0].lo > y[0].hi,
        )),
    }
}

/// The colours a GPU may produce: a value passes when it lies in one of
/// the alternatives, each component in its interval.
#[derive(Clone, Debug)]
pub struct ColorBound {
    /// One interval per component, per combination of ambiguous outcomes.
    pub alternatives: Vec<[Interval; 4]>,
    /// How many comparisons could go either way.
    pub ambiguous: usize,
}

impl ColorBound {
    /// The alternative that holds `rgba`, if any.
    pub fn matching(&self, rgba: [f32; 4]) -> Option<&[Interval; 4]> {
        self.alternatives
            .iter()
            .find(|alt| alt.iter().zip(rgba).all(|(i, c)| i.contains(f64::from(c))))
    }

    /// The alternative nearest `rgba`: the one holding `reference`, else the first.
    pub fn nearest(&self, reference: [f32; 4]) -> [Interval; 4] {
        *self.matching(reference).unwrap_or(&self.alternatives[0])
    }
}

/// The bound of the program's colour, enumerating up to [`MAX_FORCED`]
/// ambiguous comparisons (2ᴺ evaluations) and taking hulls beyond that.
pub fn color(
    program: &Program,
    env: &Env<f32>,
    varyings: &[(Handle, Bound)],
    limits: &Limits,
) -> ColorBound {
    enumerate(program, |forced| {
        eval_all(program, env, varyings, forced, limits)
    })
}

/// [`color`] for lane `lane` of a 2 × 2 quad ([`eval_quad`]).
pub fn color_quad(
    program: &Program,
    lanes: &[Lane<'_>; 4],
    lane: usize,
    limits: &Limits,
) -> ColorBound {
    enumerate(program, |forced| {
        eval_quad(program, lanes, forced, lane, limits)
    })
}

fn enumerate(program: &Program, eval: impl Fn(&[(Handle, bool)]) -> Evaluation) -> ColorBound {
    let first = eval(&[]);
    let color = |e: &Evaluation| e.values[program.color.index()].as_vec4();
    let ambiguous = first.ambiguous.len();
    if ambiguous == 0 || ambiguous > MAX_FORCED {
        return ColorBound {
            alternatives: vec![color(&first)],
            ambiguous,
        };
    }
    let alternatives = (0..1u32 << ambiguous)
        .map(|mask| {
            let forced: Vec<(Handle, bool)> = first
                .ambiguous
                .iter()
                .enumerate()
                .map(|(k, &h)| (h, mask & (1 << k) != 0))
                .collect();
            color(&eval(&forced))
        })
        .collect();
    ColorBound {
        alternatives,
        ambiguous,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64) -> Interval {
        Interval::point(x)
    }

    #[test]
    fn comparisons_overlapping_are_either() {
        let a = Bound::Float([Interval { lo: 0.0, hi: 1e-7 }, p(0.0), p(0.0), p(0.0)], 1);
        let zero = Bound::Float([p(0.0); 4], 1);
        assert_eq!(
            binary(Binary::Greater, Type::BOOL, &a, &zero),
            Bound::Bool(Truth::Either)
        );
        let b = Bound::Float([Interval { lo: 1e-7, hi: 2e-7 }, p(0.0), p(0.0), p(0.0)], 1);
        assert_eq!(
            binary(Binary::Greater, Type::BOOL, &b, &zero),
            Bound::Bool(Truth::True)
        );
    }
}
