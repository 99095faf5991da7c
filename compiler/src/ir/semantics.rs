//! The semantics of one IR operation: what [`apply`] computes from its
//! operands' values.
//!
//! The interpreter and the optimiser's constant folder both call
//! [`apply`], so a folded constant is always the value evaluation gives.
//! Every step rounds to the chosen [`Real`], in the order the WGSL
//! built-in's definition gives (`dot` sums left to right, `normalize` is
//! `x / sqrt(dot(x, x))`); an operation whose result is `f16` rounds each
//! step once more, with [`Real::round_half`].

use super::{Binary, Expr, Real, Type, Unary, Value};

/// The semantics of one operation on already-evaluated operands.
///
/// `ty` is the node's result type. Inputs, built-ins, uniforms and varyings
/// have no operands to apply to; the interpreter's `eval_all` supplies them
/// from its environment, and here they are a logic error.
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
        | Expr::Sample { .. }
        | Expr::TextureSize(_) => {
            unreachable!("{expr:?} reads the environment or the bound textures")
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
        // Exact: the column's entries themselves.
        Expr::Column(_, k) => match args[0] {
            Value::Mat(m, _, rows) => Float(m[k as usize], *rows),
            other => unreachable!("column of {other:?}"),
        },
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
                // Exact: a power of two from the bits of `x` as f32 (the
                // reference's wider `x` rounds to f32 first, which may move
                // it by one binade: the scale stays a power of two).
                Unary::BinadeScale => Float(v.map(|x| R::of(binade_scale(x.to_f64()))), n as u8),
                Unary::MaxBinade => {
                    let m = v[..n]
                        .iter()
                        .map(|x| binade(x.to_f64()))
                        .fold(0.0, f64::max);
                    Float([R::of(m), R::ZERO, R::ZERO, R::ZERO], 1)
                }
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

/// The exponent field of `|x|` rounded to f32, as the GPU's
/// `bitcast<u32>(x) & 0x7F800000` reads it. A magnitude beyond f32's is
/// taken as f32's largest, so that the functions below are monotone over
/// every `f64` (interval bounds use them too).
fn exponent_field(x: f64) -> u32 {
    (x.abs().min(f64::from(f32::MAX)) as f32).to_bits() & 0x7F80_0000
}

/// [`Unary::BinadeScale`] of `x` rounded to f32, as the GPU computes it.
pub fn binade_scale(x: f64) -> f64 {
    f64::from(f32::from_bits(
        0x7F00_0000u32.wrapping_sub(exponent_field(x)),
    ))
}

/// The power of two `2ᵉ ≤ |x| < 2ᵉ⁺¹` of `x` rounded to f32, from its
/// exponent field ([`Unary::MaxBinade`] of a scalar; 0 for 0 and
/// subnormals).
pub fn binade(x: f64) -> f64 {
    f64::from(f32::from_bits(exponent_field(x)))
}

#[cfg(test)]
mod tests {
    use super::{binade, binade_scale};
    use crate::ir::{Expr, Type, Unary, Value, apply};

    const TWO_127: f64 = 1.7014118346046923e38;
    const SUBNORMAL: f64 = 1e-40;

    #[test]
    fn binade_scale_brings_every_normal_magnitude_into_one_to_two() {
        for x in [
            1.0,
            1.5,
            1.999_999_9,
            2.0,
            3.0,
            1e-30,
            1.2e-38,
            1e30,
            1.0e38,
            -5.0,
        ] {
            let s = binade_scale(x);
            assert!((1.0..2.0).contains(&(x.abs() * s)), "{x} * {s}");
            assert_eq!(s.log2().fract(), 0.0, "{s} is a power of two");
            assert_eq!(binade(x) * s, 1.0, "binade({x}) = 1 / {s}");
        }
    }

    #[test]
    fn max_binade_is_the_binade_of_the_largest_magnitude() {
        let expr = Expr::Unary(Unary::MaxBinade, crate::ir::Handle::new(0));
        let of = |v: [f64; 3]| {
            let x = Value::Float([v[0], v[1], v[2], 0.0], 3);
            match apply::<f64>(&expr, Type::Scalar(crate::ir::Scalar::F32), &[&x]) {
                Value::Float(out, 1) => out[0],
                other => panic!("{other:?}"),
            }
        };
        assert_eq!(of([3.0, -1e-3, 0.5]), 2.0);
        assert_eq!(of([0.1, -6e10, 5e10]), binade(6e10));
        assert_eq!(of([0.0, 0.0, 0.0]), 0.0);
        assert_eq!(of([SUBNORMAL, 0.0, -SUBNORMAL]), 0.0);
        for v in [
            [3.0f64, -1e-3, 0.5],
            [1e-30, -7e-31, 0.0],
            [1e38, 1.0, -1.7e38],
        ] {
            let m = v.iter().fold(0f64, |m, x| m.max(x.abs()));
            if m < TWO_127 {
                assert_eq!(binade_scale(of(v)), binade_scale(m), "{v:?}");
            }
        }
    }

    #[test]
    fn binade_scale_ends() {
        assert_eq!(binade_scale(0.0), TWO_127);
        assert_eq!(binade_scale(SUBNORMAL), TWO_127);
        assert_eq!(binade(0.0), 0.0);
        assert_eq!(binade(SUBNORMAL), 0.0);
        // Beyond the value range: 0, never a wrapped or negative scale.
        assert_eq!(binade_scale(TWO_127), 0.0);
        assert_eq!(binade_scale(f64::from(f32::MAX)), 0.0);
        assert_eq!(binade_scale(1e300), 0.0);
        assert_eq!(binade(1e300), TWO_127);
    }
}
