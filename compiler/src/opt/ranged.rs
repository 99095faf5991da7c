//! Rewrites by [`Facts`](super::Facts): a guard the bounds prove
//! unnecessary is dropped.
//!
//! - a comparison the bounds decide is a boolean constant, so a `select`
//!   on it becomes its branch (the existing rule);
//! - `max(a, b)` is `a` where `a ≥ b` (every component, every value), and
//!   `min(a, b)` is `a` where `a ≤ b`;
//! - `clamp(x, lo, hi)` is `x` where `lo ≤ x ≤ hi`, `min(x, hi)` where
//!   only `x ≥ lo` is proven, `max(x, lo)` where only `x ≤ hi` is.
//!
//! Each is an identity on every value the bounds admit, so it changes no
//! result a conforming GPU may give for an input the facts admit.

use super::Builder;
use crate::ir::{Binary, Const, Expr, Handle};

impl Builder {
    /// The range-driven rules; `None` keeps the expression as it is.
    pub(super) fn ranged(&mut self, expr: &Expr) -> Option<Handle> {
        self.facts.as_ref()?;
        match *expr {
            Expr::Binary(op, a, b) if op.is_comparison() => {
                let (x, y) = (self.interval(a)?, self.interval(b)?);
                let ((xl, xh), (yl, yh)) = (x[0], y[0]);
                let truth = match op {
                    Binary::Less => decided(xh < yl, xl >= yh),
                    Binary::LessEqual => decided(xh <= yl, xl > yh),
                    Binary::Greater => decided(xl > yh, xh <= yl),
                    Binary::GreaterEqual => decided(xl >= yh, xh < yl),
                    Binary::Equal => decided(xl == xh && yl == yh && xl == yl, xh < yl || xl > yh),
                    _ => None,
                }?;
                Some(self.ir.push(Expr::Const(Const::Bool(truth))))
            }
            Expr::Binary(op @ (Binary::Max | Binary::Min), a, b) => {
                let result = self.ir.infer(expr);
                let (x, y) = (self.interval(a)?, self.interval(b)?);
                let at_least =
                    |p: &[(f64, f64)], q: &[(f64, f64)]| pairs(p, q).all(|(p, q)| p.0 >= q.1);
                let (keep_a, keep_b) = match op {
                    Binary::Max => (at_least(&x, &y), at_least(&y, &x)),
                    _ => (at_least(&y, &x), at_least(&x, &y)),
                };
                if keep_a && self.ty(a) == result {
                    Some(a)
                } else if keep_b && self.ty(b) == result {
                    Some(b)
                } else {
                    None
                }
            }
            Expr::Clamp(x, lo, hi) => {
                let (v, l, h) = (self.interval(x)?, self.interval(lo)?, self.interval(hi)?);
                let above = pairs(&v, &l).all(|(v, l)| v.0 >= l.1);
                let below = pairs(&v, &h).all(|(v, h)| v.1 <= h.0);
                match (above, below) {
                    (true, true) => Some(x),
                    (true, false) => Some(self.push(Expr::Binary(Binary::Min, x, hi))),
                    (false, true) => Some(self.push(Expr::Binary(Binary::Max, x, lo))),
                    (false, false) => None,
                }
            }
            _ => None,
        }
    }
}

/// `Some(true)` where `always`, `Some(false)` where `never`, else `None`.
fn decided(always: bool, never: bool) -> Option<bool> {
    match (always, never) {
        (true, _) => Some(true),
        (false, true) => Some(false),
        _ => None,
    }
}

/// The components of two bounds side by side, a scalar's repeated
/// against a vector's.
fn pairs<'a>(
    p: &'a [(f64, f64)],
    q: &'a [(f64, f64)],
) -> impl Iterator<Item = ((f64, f64), (f64, f64))> + 'a {
    let n = p.len().max(q.len());
    (0..n).map(move |i| (p[i.min(p.len() - 1)], q[i.min(q.len() - 1)]))
}
