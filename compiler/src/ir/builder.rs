//! Building a [`Program`]: type inference, hash-consing and local folding.
//!
//! Every node goes through [`Builder::push`], which infers its type, then
//! (unless folding is off) rewrites it by the local rules below, then looks
//! it up so that an equal expression is never stored twice. Hash-consing is
//! the common-subexpression elimination; [`Program::compact`] is the
//! dead-code elimination. The rules:
//!
//! - an operation whose operands are all constants is evaluated, in f64,
//!   by [`interp::apply`], the interpreter's own semantics;
//! - `x + 0`, `x - 0`, `x * 1`, `x / 1`, `pow(x, 1)`, `max(x, x)`,
//!   `min(x, x)`, `--x` are `x`; `x * 0` is `0`; `dot(v, ±e_i)` is `±v[i]`;
//! - a select on a constant condition is its branch; a select of two equal
//!   values is that value;
//! - an operation on constants and selects-of-constants that share one
//!   condition becomes a select of folded constants, so a two-sided
//!   per-fragment scene still folds its material products;
//! - a varying of a value that needs no vertex input is that value itself.
//!
//! `x * 0 = 0` is sound here because every value in a lighting program is
//! finite: the guards in `lighting` exist to keep it so.

use std::collections::HashMap;

use super::{Binary, Const, Expr, Handle, Node, Program, Scalar, Stage, Type, Unary};
use crate::interp::{self, Value};

/// The largest finite `f16`.
pub const F16_MAX: f64 = 65504.0;

/// The float precision of a float type (`F32` for anything else).
fn float_scalar(ty: Type) -> Scalar {
    match ty.scalar() {
        Some(Scalar::F16) => Scalar::F16,
        _ => Scalar::F32,
    }
}

/// Builds a [`Program`] node by node.
#[derive(Debug)]
pub struct Builder {
    nodes: Vec<Node>,
    stages: Vec<Stage>,
    memo: HashMap<Expr, Handle>,
    fold: bool,
    textures: Vec<super::Texture>,
}

impl Default for Builder {
    fn default() -> Self {
        Builder::new(true)
    }
}

impl Builder {
    /// A builder; `fold` turns the local rewrite rules on.
    pub fn new(fold: bool) -> Builder {
        Builder {
            nodes: Vec::new(),
            stages: Vec::new(),
            memo: HashMap::new(),
            fold,
            textures: Vec::new(),
        }
    }

    /// Declares a texture for [`Expr::Sample`] to index, returning its index.
    pub fn texture(&mut self, texture: super::Texture) -> u16 {
        self.textures.push(texture);
        u16::try_from(self.textures.len() - 1).expect("textures fit in u16")
    }

    /// The type of a node built so far.
    pub fn ty(&self, h: Handle) -> Type {
        self.nodes[h.index()].ty
    }

    /// The constant behind a handle, if it is one.
    pub fn as_const(&self, h: Handle) -> Option<Const> {
        match self.nodes[h.index()].expr {
            Expr::Const(c) => Some(c),
            _ => None,
        }
    }

    /// Adds an expression, returning the handle of it or of its simplified form.
    pub fn push(&mut self, expr: Expr) -> Handle {
        if self.fold {
            if let Some(h) = self.simplify(&expr) {
                return h;
            }
        }
        self.intern(expr)
    }

    fn intern(&mut self, expr: Expr) -> Handle {
        if let Some(&h) = self.memo.get(&expr) {
            return h;
        }
        let ty = self.infer(&expr);
        let stage = match expr {
            Expr::Input(_) => Stage::Vertex,
            Expr::Builtin(_) | Expr::Varying(_) => Stage::Fragment,
            ref e => e
                .operands()
                .iter()
                .map(|h| self.stages[h.index()])
                .max()
                .unwrap_or(Stage::Any),
        };
        let h = Handle::new(self.nodes.len());
        self.nodes.push(Node {
            expr: expr.clone(),
            ty,
        });
        self.stages.push(stage);
        self.memo.insert(expr, h);
        h
    }

    /// Finishes the program, dropping nodes neither result needs.
    pub fn finish(self, position: Handle, color: Handle, params: Vec<super::ParamDecl>) -> Program {
        let mut program = Program {
            nodes: self.nodes,
            params,
            textures: self.textures,
            position,
            color,
        };
        program.compact();
        program
    }

    fn infer(&self, expr: &Expr) -> Type {
        let t = |h: &Handle| self.nodes[h.index()].ty;
        match expr {
            Expr::Const(c) => c.ty(),
            Expr::Input(input) => input.ty(),
            Expr::Sample { .. } => Type::VEC4,
            Expr::Builtin(_) => Type::BOOL,
            Expr::Uniform(u) => u.ty(),
            Expr::Varying(h) => t(h),
            Expr::Compose(parts) => {
                let n: u8 = parts.iter().map(|h| t(h).width().unwrap_or(0)).sum();
                Type::float_of(n, float_scalar(t(&parts[0])))
            }
            Expr::Splat(h, n) => Type::float_of(*n, float_scalar(t(h))),
            Expr::Swizzle(h, pattern) => Type::float_of(pattern.len() as u8, float_scalar(t(h))),
            Expr::Convert(h, scalar) => t(h).with_scalar(*scalar),
            Expr::Unary(Unary::Length, h) => Type::Scalar(float_scalar(t(h))),
            Expr::Unary(_, h) => t(h),
            Expr::Binary(op, a, b) => match op {
                _ if op.is_comparison() => Type::BOOL,
                Binary::Dot => Type::Scalar(float_scalar(t(a))),
                Binary::Mul => match (t(a), t(b)) {
                    (Type::Matrix { rows, .. }, _) => Type::float(rows),
                    (ta, tb) => {
                        if ta.width() >= tb.width() {
                            ta
                        } else {
                            tb
                        }
                    }
                },
                Binary::Div => t(a),
                _ => t(a),
            },
            Expr::Clamp(x, _, _) => t(x),
            Expr::Select { accept, .. } => t(accept),
        }
    }

    /// The local rewrite rules; `None` keeps the expression as it is.
    fn simplify(&mut self, expr: &Expr) -> Option<Handle> {
        let operands = expr.operands();
        let pure = !matches!(
            expr,
            Expr::Input(_)
                | Expr::Builtin(_)
                | Expr::Uniform(_)
                | Expr::Const(_)
                | Expr::Varying(_)
                | Expr::Sample { .. }
        );
        if pure && !operands.is_empty() && operands.iter().all(|&h| self.as_const(h).is_some()) {
            return self.fold_const(expr);
        }
        let is = |b: &Self, h: Handle, x: f64| b.as_const(h).is_some_and(|c| c.is_all(x));
        match *expr {
            Expr::Varying(h) if self.stages[h.index()] == Stage::Any => return Some(h),
            Expr::Convert(h, scalar) if self.ty(h).scalar() == Some(scalar) => return Some(h),
            Expr::Binary(op, a, b) => {
                let result = self.infer(expr);
                let same = |h: Handle| self.ty(h) == result;
                match op {
                    Binary::Add if is(self, b, 0.0) && same(a) => return Some(a),
                    Binary::Add if is(self, a, 0.0) && same(b) => return Some(b),
                    Binary::Sub if is(self, b, 0.0) && same(a) => return Some(a),
                    Binary::Mul if is(self, b, 1.0) && same(a) => return Some(a),
                    Binary::Mul if is(self, a, 1.0) && same(b) => return Some(b),
                    Binary::Mul if (is(self, a, 0.0) || is(self, b, 0.0)) && result.is_float() => {
                        let n = result.width().unwrap_or(1);
                        let zero = Const::float_of([0.0; 4], n, float_scalar(result));
                        return Some(self.intern(Expr::Const(zero)));
                    }
                    Binary::Div if is(self, b, 1.0) && same(a) => return Some(a),
                    Binary::Pow if is(self, b, 1.0) => return Some(a),
                    Binary::Max | Binary::Min if a == b => return Some(a),
                    Binary::Dot => {
                        if let Some(h) = self
                            .dot_with_axis(a, b)
                            .or_else(|| self.dot_with_axis(b, a))
                        {
                            return Some(h);
                        }
                    }
                    _ => {}
                }
                if let Some(h) = self.distribute_select(expr) {
                    return Some(h);
                }
            }
            Expr::Unary(Unary::Neg, h) => {
                if let Expr::Unary(Unary::Neg, inner) = self.nodes[h.index()].expr {
                    return Some(inner);
                }
            }
            Expr::Select {
                condition,
                accept,
                reject,
            } => {
                if let Some(Const::Bool(c)) = self.as_const(condition) {
                    return Some(if c { accept } else { reject });
                }
                if accept == reject {
                    return Some(accept);
                }
            }
            _ => {}
        }
        None
    }

    fn fold_const(&mut self, expr: &Expr) -> Option<Handle> {
        let ty = self.infer(expr);
        let args: Vec<Value<f64>> = expr
            .operands()
            .iter()
            .map(|&h| Value::of_const(self.as_const(h).expect("all constant")))
            .collect();
        let refs: Vec<&Value<f64>> = args.iter().collect();
        let c = interp::apply(expr, ty, &refs).to_const(ty)?;
        // A fold that would leave the finite world is left for the GPU to
        // compute, which keeps NaN and infinity out of emitted literals.
        if let Const::Float { value, half, .. } = c {
            let max = if half { F16_MAX } else { f32::MAX as f64 };
            if value.iter().any(|x| !x.is_finite() || x.abs() > max) {
                return None;
            }
        }
        Some(self.intern(Expr::Const(c)))
    }

    /// `dot(v, ±e_i)` → `±v[i]`: exact, since the other products are `0`.
    fn dot_with_axis(&mut self, v: Handle, axis: Handle) -> Option<Handle> {
        let Const::Float { value, n, .. } = self.as_const(axis)? else {
            return None;
        };
        let value = &value[..n as usize];
        let nonzero: Vec<usize> = (0..value.len()).filter(|&i| value[i] != 0.0).collect();
        let &[i] = nonzero.as_slice() else {
            return None;
        };
        let component = match value[i] {
            1.0 => self.swizzle(v, &[i as u8]),
            -1.0 => {
                let c = self.swizzle(v, &[i as u8]);
                self.push(Expr::Unary(Unary::Neg, c))
            }
            _ => return None,
        };
        Some(component)
    }

    /// `op(select(c, k1, k2), k3)` → `select(c, op(k1, k3), op(k2, k3))`, and
    /// likewise when both operands are selects on the same condition.
    fn distribute_select(&mut self, expr: &Expr) -> Option<Handle> {
        let Expr::Binary(op, a, b) = *expr else {
            return None;
        };
        let split = |this: &Self, h: Handle| -> Option<(Option<Handle>, Handle, Handle)> {
            match this.nodes[h.index()].expr {
                Expr::Const(_) => Some((None, h, h)),
                Expr::Select {
                    condition,
                    accept,
                    reject,
                } if this.as_const(accept).is_some() && this.as_const(reject).is_some() => {
                    Some((Some(condition), accept, reject))
                }
                _ => None,
            }
        };
        let (ca, a1, a2) = split(self, a)?;
        let (cb, b1, b2) = split(self, b)?;
        let condition = match (ca, cb) {
            (Some(x), Some(y)) if x == y => x,
            (Some(x), None) | (None, Some(x)) => x,
            _ => return None,
        };
        let accept = self.push(Expr::Binary(op, a1, b1));
        let reject = self.push(Expr::Binary(op, a2, b2));
        Some(self.push(Expr::Select {
            condition,
            accept,
            reject,
        }))
    }

    // Convenience constructors, used by `lighting`.

    /// A float scalar constant.
    pub fn scalar(&mut self, x: f64) -> Handle {
        self.push(Expr::Const(Const::scalar(x)))
    }

    /// A float scalar constant of the same precision as `like`.
    pub fn scalar_like(&mut self, x: f64, like: Handle) -> Handle {
        let scalar = float_scalar(self.ty(like));
        self.push(Expr::Const(Const::float_of([x, 0.0, 0.0, 0.0], 1, scalar)))
    }

    /// `x` converted to `scalar` precision: itself when it already is,
    /// with folding on or off, so that a tier without `f16` gets no node.
    pub fn convert(&mut self, x: Handle, scalar: Scalar) -> Handle {
        if self.ty(x).scalar() == Some(scalar) {
            return x;
        }
        self.push(Expr::Convert(x, scalar))
    }

    /// A `vec3` constant.
    pub fn vec3(&mut self, v: [f64; 3]) -> Handle {
        self.push(Expr::Const(Const::vector([v[0], v[1], v[2], 0.0], 3)))
    }

    /// A boolean constant.
    pub fn boolean(&mut self, b: bool) -> Handle {
        self.push(Expr::Const(Const::Bool(b)))
    }

    /// A binary operation.
    pub fn binary(&mut self, op: Binary, a: Handle, b: Handle) -> Handle {
        self.push(Expr::Binary(op, a, b))
    }

    /// `a + b`.
    pub fn add(&mut self, a: Handle, b: Handle) -> Handle {
        self.binary(Binary::Add, a, b)
    }

    /// `a - b`.
    pub fn sub(&mut self, a: Handle, b: Handle) -> Handle {
        self.binary(Binary::Sub, a, b)
    }

    /// `a * b`.
    pub fn mul(&mut self, a: Handle, b: Handle) -> Handle {
        self.binary(Binary::Mul, a, b)
    }

    /// `a / b`.
    pub fn div(&mut self, a: Handle, b: Handle) -> Handle {
        self.binary(Binary::Div, a, b)
    }

    /// `max(a, b)`.
    pub fn max(&mut self, a: Handle, b: Handle) -> Handle {
        self.binary(Binary::Max, a, b)
    }

    /// `dot(a, b)`.
    pub fn dot(&mut self, a: Handle, b: Handle) -> Handle {
        self.binary(Binary::Dot, a, b)
    }

    /// A unary operation.
    pub fn unary(&mut self, op: Unary, x: Handle) -> Handle {
        self.push(Expr::Unary(op, x))
    }

    /// `c ? a : b`.
    pub fn select(&mut self, condition: Handle, accept: Handle, reject: Handle) -> Handle {
        self.push(Expr::Select {
            condition,
            accept,
            reject,
        })
    }

    /// `clamp(x, lo, hi)` with scalar bounds splatted to `x`'s width.
    pub fn clamp(&mut self, x: Handle, lo: f64, hi: f64) -> Handle {
        let n = self.ty(x).width().unwrap_or(1);
        let scalar = float_scalar(self.ty(x));
        let lo = self.push(Expr::Const(Const::float_of([lo; 4], n, scalar)));
        let hi = self.push(Expr::Const(Const::float_of([hi; 4], n, scalar)));
        self.push(Expr::Clamp(x, lo, hi))
    }

    /// Components of a vector.
    pub fn swizzle(&mut self, x: Handle, pattern: &[u8]) -> Handle {
        if pattern.len() == 1 {
            if let Expr::Compose(ref parts) = self.nodes[x.index()].expr {
                if parts
                    .iter()
                    .all(|&p| matches!(self.ty(p), Type::Scalar(Scalar::F32 | Scalar::F16)))
                {
                    return parts[pattern[0] as usize];
                }
            }
        }
        self.push(Expr::Swizzle(x, pattern.to_vec()))
    }

    /// A vector of the given parts.
    pub fn compose(&mut self, parts: &[Handle]) -> Handle {
        self.push(Expr::Compose(parts.to_vec()))
    }

    /// A scalar repeated `n` times.
    pub fn splat(&mut self, x: Handle, n: u8) -> Handle {
        self.push(Expr::Splat(x, n))
    }
}
