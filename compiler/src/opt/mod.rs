//! The optimiser: constant folding, local simplification and dead-code
//! elimination over the IR.
//!
//! [`Builder`] wraps the IR's own builder ([`ir::Builder`], which stores
//! and hash-conses nodes) and, unless folding is off, rewrites every node
//! by the local rules below before it is stored. Hash-consing is the
//! common-subexpression elimination; [`compact`] is the dead-code
//! elimination, run by [`Builder::finish`]. The rules:
//!
//! - an operation whose operands are all constants is evaluated, in f64,
//!   by [`ir::apply`], the interpreter's own semantics (`fold.rs`);
//! - `x + 0`, `x - 0`, `x * 1`, `x / 1`, `pow(x, 1)`, `max(x, x)`,
//!   `min(x, x)`, `--x` are `x`; `x * 0` is `0`; `dot(v, ±e_i)` is `±v[i]`;
//! - a select on a constant condition is its branch; a select of two equal
//!   values is that value;
//! - an operation on constants and selects-of-constants that share one
//!   condition becomes a select of folded constants, so a two-sided
//!   per-fragment scene still folds its material products;
//! - a varying of a value that needs no vertex input is that value itself
//!   (`simplify.rs`);
//! - `v · inverseSqrt(v·v)` is `normalize(v)`, and `(v·v) · inverseSqrt(v·v)`
//!   is `length(v)` (`peephole.rs`).
//!
//! A builder may also be given [`Facts`]: bounds on the values nodes take
//! over the inputs a scene declares (`interp::bounds::ranges`). Then a
//! comparison those bounds decide is a constant (so a `select` on it is
//! its branch), a `max` or `min` that cannot change its operand is the
//! operand, and a `clamp` that cannot bind is its operand, or the one
//! `min` or `max` that can (`ranged.rs`). Each is an identity over every
//! input the facts admit, on every conforming GPU.
//!
//! `x * 0 = 0` is sound here because every value in a lighting program is
//! finite: the guards in `lighting` exist to keep it so.
//!
//! Architecture invariant: this module imports nothing but `ir`.

mod dce;
mod fold;
mod peephole;
mod ranged;
mod simplify;

pub use dce::compact;

use crate::ir::{self, Binary, Const, Expr, Handle, ParamDecl, Program, Scalar, Texture, Type};

/// What is known of the values nodes take beyond their expressions.
///
/// An implementation bounds each component of a float node over every
/// input it admits, as every conforming GPU may compute it; the builder
/// rewrites only what those bounds prove. `interp::bounds::ranges` is the
/// one over a scene's declared input ranges.
pub trait Facts: std::fmt::Debug {
    /// The `[lo, hi]` of each component of float node `h` (built in
    /// `program`), or `None` where nothing is known (or `h` is not a float
    /// scalar or vector). An end may be infinite; NaN is never in a bound
    /// that is returned.
    fn interval(&mut self, program: &ir::Builder, h: Handle) -> Option<Vec<(f64, f64)>>;
}

/// Builds a [`Program`] node by node, folding and simplifying as it goes.
#[derive(Debug)]
pub struct Builder {
    ir: ir::Builder,
    fold: bool,
    facts: Option<Box<dyn Facts>>,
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
            ir: ir::Builder::new(),
            fold,
            facts: None,
        }
    }

    /// The same builder, rewriting also by what `facts` prove (when folding
    /// is on).
    pub fn with_facts(mut self, facts: Box<dyn Facts>) -> Builder {
        self.facts = Some(facts);
        self
    }

    /// The bounds the facts give node `h`, one `(lo, hi)` per component;
    /// `None` without facts or where they know nothing.
    pub fn interval(&mut self, h: Handle) -> Option<Vec<(f64, f64)>> {
        let facts = self.facts.as_mut()?;
        facts.interval(&self.ir, h)
    }

    /// Declares a texture for [`Expr::Sample`] to index, returning its index.
    pub fn texture(&mut self, texture: Texture) -> u16 {
        self.ir.texture(texture)
    }

    /// Declares a sampler for a texture to name, returning its index.
    pub fn sampler(&mut self, sampler: crate::ir::SamplerDecl) -> u16 {
        self.ir.sampler(sampler)
    }

    /// The type of a node built so far.
    pub fn ty(&self, h: Handle) -> Type {
        self.ir.ty(h)
    }

    /// The constant behind a handle, if it is one.
    pub fn as_const(&self, h: Handle) -> Option<Const> {
        match self.ir.node(h).expr {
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
        self.ir.push(expr)
    }

    /// Finishes the program, dropping nodes neither result needs.
    pub fn finish(self, position: Handle, color: Handle, params: Vec<ParamDecl>) -> Program {
        let mut program = self.ir.finish(position, color, params);
        compact(&mut program);
        program
    }

    // Convenience constructors, used by `lighting`.

    /// A float scalar constant.
    pub fn scalar(&mut self, x: f64) -> Handle {
        self.push(Expr::Const(Const::scalar(x)))
    }

    /// A float scalar constant of the same precision as `like`.
    pub fn scalar_like(&mut self, x: f64, like: Handle) -> Handle {
        let scalar = self.ty(like).float_scalar();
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
    pub fn unary(&mut self, op: ir::Unary, x: Handle) -> Handle {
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
        let scalar = self.ty(x).float_scalar();
        let lo = self.push(Expr::Const(Const::float_of([lo; 4], n, scalar)));
        let hi = self.push(Expr::Const(Const::float_of([hi; 4], n, scalar)));
        self.push(Expr::Clamp(x, lo, hi))
    }

    /// Components of a vector; one component of a composition of scalars
    /// is that scalar, with folding on or off.
    pub fn swizzle(&mut self, x: Handle, pattern: &[u8]) -> Handle {
        if pattern.len() == 1 {
            if let Expr::Compose(ref parts) = self.ir.node(x).expr {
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
