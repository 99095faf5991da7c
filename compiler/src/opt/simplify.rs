//! The local rewrite rules: identities, selects on known conditions, and
//! operations distributed over selects of constants.

use super::Builder;
use crate::ir::{Binary, Const, Expr, Handle, Stage, Unary};

impl Builder {
    /// The local rewrite rules; `None` keeps the expression as it is.
    pub(super) fn simplify(&mut self, expr: &Expr) -> Option<Handle> {
        let operands = expr.operands();
        let pure = !matches!(
            expr,
            Expr::Input(_)
                | Expr::Builtin(_)
                | Expr::Uniform(_)
                | Expr::Const(_)
                | Expr::Varying(_)
                | Expr::Sample { .. }
                | Expr::TextureSize(_)
        );
        if pure && !operands.is_empty() && operands.iter().all(|&h| self.as_const(h).is_some()) {
            return self.fold_const(expr);
        }
        if let Some(h) = self.peephole(expr) {
            return Some(h);
        }
        if let Some(h) = self.ranged(expr) {
            return Some(h);
        }
        let is = |b: &Self, h: Handle, x: f64| b.as_const(h).is_some_and(|c| c.is_all(x));
        match *expr {
            Expr::Varying(h) if self.ir.stage(h) == Stage::Any => return Some(h),
            Expr::Convert(h, scalar) if self.ty(h).scalar() == Some(scalar) => return Some(h),
            Expr::Binary(op, a, b) => {
                let result = self.ir.infer(expr);
                let same = |h: Handle| self.ty(h) == result;
                match op {
                    Binary::Add if is(self, b, 0.0) && same(a) => return Some(a),
                    Binary::Add if is(self, a, 0.0) && same(b) => return Some(b),
                    Binary::Sub if is(self, b, 0.0) && same(a) => return Some(a),
                    Binary::Mul if is(self, b, 1.0) && same(a) => return Some(a),
                    Binary::Mul if is(self, a, 1.0) && same(b) => return Some(b),
                    Binary::Mul if (is(self, a, 0.0) || is(self, b, 0.0)) && result.is_float() => {
                        let n = result.width().unwrap_or(1);
                        let zero = Const::float_of([0.0; 4], n, result.float_scalar());
                        return Some(self.ir.push(Expr::Const(zero)));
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
                if let Expr::Unary(Unary::Neg, inner) = self.ir.node(h).expr {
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
            match this.ir.node(h).expr {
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
}
