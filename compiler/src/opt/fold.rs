//! Constant folding: an operation on constants becomes the constant that
//! evaluating it gives, by the IR's own semantics ([`ir::apply`]).

use super::Builder;
use crate::ir::{self, Const, Expr, Handle, Value};

impl Builder {
    /// `expr`, whose operands are all constants, as the constant it
    /// evaluates to in f64; `None` when the value is not a finite constant
    /// of its type (a matrix, or a value out of range).
    pub(super) fn fold_const(&mut self, expr: &Expr) -> Option<Handle> {
        let ty = self.ir.infer(expr);
        let args: Vec<Value<f64>> = expr
            .operands()
            .iter()
            .map(|&h| Value::of_const(self.as_const(h).expect("all constant")))
            .collect();
        let refs: Vec<&Value<f64>> = args.iter().collect();
        let c = ir::apply(expr, ty, &refs).to_const(ty)?;
        // A fold that would leave the finite world is left for the GPU to
        // compute, which keeps NaN and infinity out of emitted literals.
        // The test is the verifier's own, `ir::fits`. A checked scene's
        // folds never fail it (`spec::check` bounds the values they start
        // from); the refusal is for programs built by hand.
        if let Const::Float { value, half, .. } = c {
            if !value.iter().all(|&x| ir::fits(x, half)) {
                return None;
            }
        }
        Some(self.ir.push(Expr::Const(c)))
    }
}
