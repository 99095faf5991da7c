//! Peepholes: two-node patterns with a one-node form on every target.
//!
//! - `v · inverseSqrt(dot(v, v))` → `normalize(v)`;
//! - `dot(v, v) · inverseSqrt(dot(v, v))` → `length(v)`;
//! - `max(max(x, a), b)` → `max(x, max(a, b))` for constants `a` and `b`
//!   (the power's floor over GL's `max(n·h, 0)`): `max` is exact,
//!   associative and commutative.
//!
//! Both are the same real function, and the one-node form is what WGSL,
//! SPIR-V and GLSL have a built-in for (one instruction each, where the
//! pair is three). They differ only at the ends: at `v = 0` the pair is
//! `0 · ∞` (NaN) where `normalize` is NaN too and `length` is 0, and
//! where `dot(v, v)` overflows the pair is `∞ · 0` (NaN) where `length`
//! is `∞`. The pair appears once a guard (`max(v·v, 2⁻¹²⁶)`) has been
//! proven unnecessary (`ranged.rs`); the interval bounds of the result
//! follow the one-node form's definition (`docs/tolerances.md`).

use super::Builder;
use crate::ir::{Binary, Expr, Handle, Unary};

impl Builder {
    /// The peepholes; `None` keeps the expression as it is.
    pub(super) fn peephole(&mut self, expr: &Expr) -> Option<Handle> {
        if let &Expr::Binary(Binary::Max, a, b) = expr {
            return self.max_of_max(a, b);
        }
        let &Expr::Binary(Binary::Mul, a, b) = expr else {
            return None;
        };
        for (x, r) in [(a, b), (b, a)] {
            let Expr::Unary(Unary::InverseSqrt, d) = self.ir.node(r).expr else {
                continue;
            };
            let Expr::Binary(Binary::Dot, v, w) = self.ir.node(d).expr else {
                continue;
            };
            if v != w || self.ty(v).width().unwrap_or(1) < 2 {
                continue;
            }
            if x == v {
                return Some(self.push(Expr::Unary(Unary::Normalize, v)));
            }
            if x == d {
                return Some(self.push(Expr::Unary(Unary::Length, v)));
            }
        }
        None
    }

    /// `max(max(x, a), b)` → `max(x, max(a, b))` for constants `a`, `b` of
    /// one type.
    fn max_of_max(&mut self, outer: Handle, k2: Handle) -> Option<Handle> {
        let Expr::Binary(Binary::Max, x, k1) = self.ir.node(outer).expr else {
            return None;
        };
        if self.as_const(k1).is_none() || self.as_const(k2).is_none() || self.ty(k1) != self.ty(k2)
        {
            return None;
        }
        let k = self.push(Expr::Binary(Binary::Max, k1, k2));
        Some(self.push(Expr::Binary(Binary::Max, x, k)))
    }
}
