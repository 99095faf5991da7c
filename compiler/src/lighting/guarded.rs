//! The guarded maths the terms share: normalisation that is safe at zero
//! and at the extremes of f32, GL's `pow` with `0^0 = 1` and the tiers'
//! cheaper powers, and the small vector helpers, all built so that every
//! value stays finite.

use super::Term;
use crate::ir::{Binary, Handle, Scalar, Unary};
use crate::opt::Builder;

/// The floor under a squared length before `inverseSqrt`: f32's least
/// positive normal, 2⁻¹²⁶, so that a zero vector normalises to zero.
const MIN_SQUARED_LENGTH: f64 = f32::MIN_POSITIVE as f64;

/// f16's least positive normal, 2⁻¹⁴: the `Half` tier's floor under `h·h`.
pub const F16_MIN_NORMAL: f64 = 1.0 / 16384.0;

/// `π N(s)`, the normalised Blinn-Phong lobe's weight
/// (`lightc::brdf::normalization`): folded for a known shininess, else
/// its closed form `1 / (8 (a − b))` with `a = 2/(s+4) − 1/(s+2)` and
/// `b = 2·2^{−(s+4)/2}/(s+4) − 2^{−(s+2)/2}/(s+2)`, which is 1 at `s = 0`
/// and has no cancellation there (`b` dominates).
pub(super) fn normalization(b: &mut Builder, s: Term) -> Handle {
    if let Some(v) = s.known {
        return b.scalar(std::f64::consts::PI * crate::brdf::normalization(v[0]));
    }
    let k = |b: &mut Builder, x: f64| b.scalar(x);
    let (two, one, four, half) = (k(b, 2.0), k(b, 1.0), k(b, 4.0), k(b, -0.5));
    let s_plus_4 = b.add(s.h, four);
    let s_plus_2 = b.add(s.h, two);
    let a1 = b.div(two, s_plus_4);
    let a2 = b.div(one, s_plus_2);
    let a = b.sub(a1, a2);
    let e4 = b.mul(s_plus_4, half);
    let e4 = b.unary(Unary::Exp2, e4);
    let e2 = b.mul(s_plus_2, half);
    let e2 = b.unary(Unary::Exp2, e2);
    let b1 = b.mul(two, e4);
    let b1 = b.div(b1, s_plus_4);
    let b2 = b.div(e2, s_plus_2);
    let bb = b.sub(b1, b2);
    let difference = b.sub(a, bb);
    let eight = k(b, 8.0);
    let denominator = b.mul(eight, difference);
    b.div(one, denominator)
}

/// `a × b` of two `vec3`s: `a.yzx * b.zxy − a.zxy * b.yzx`.
pub(super) fn cross(b: &mut Builder, x: Handle, y: Handle) -> Handle {
    let x_yzx = b.swizzle(x, &[1, 2, 0]);
    let y_zxy = b.swizzle(y, &[2, 0, 1]);
    let x_zxy = b.swizzle(x, &[2, 0, 1]);
    let y_yzx = b.swizzle(y, &[1, 2, 0]);
    let p = b.mul(x_yzx, y_zxy);
    let q = b.mul(x_zxy, y_yzx);
    b.sub(p, q)
}

/// A term in another precision; its known value, if any, is unchanged.
pub(super) fn convert_term(b: &mut Builder, t: Term, scalar: Scalar) -> Term {
    Term {
        h: b.convert(t.h, scalar),
        known: t.known,
    }
}

/// `x^s` for `x ≥ 0`, by the tier's method. `least`, when given, is a
/// positive constant that `x` is at least wherever the caller uses the
/// result (the spot's `cos(cutoff)` under its `inside` select): `pow`
/// then needs no guard at 0.
pub(super) fn power(
    b: &mut Builder,
    x: Handle,
    s: Term,
    fast: bool,
    approximate: bool,
    least: Option<f64>,
) -> Handle {
    if approximate {
        return schlick_pow(b, x, s);
    }
    match s.known.map(|v| v[0]) {
        Some(n) if fast && (1.0..=MAX_SQUARING_EXPONENT).contains(&n) && n.fract() == 0.0 => {
            integer_pow(b, x, n as u32)
        }
        _ => gl_pow(b, x, s, least),
    }
}

/// The largest whole exponent [`integer_pow`] computes by multiplying
/// (GL's largest shininess): at most 7 squarings and 7 products.
const MAX_SQUARING_EXPONENT: f64 = 128.0;

/// `x^n` for a whole `n ≥ 1` by repeated squaring: `x^96 = x^64 · x^32`.
///
/// The `Fast` tier's power for a known whole exponent. Each product
/// rounds once, so the relative error is at most about `n · 2⁻²⁴` (6e-6
/// at n = 96), below `pow`'s own: `pow` inherits `exp2(n · log2 x)`'s
/// error, `n` times `log2`'s absolute 2⁻²¹. It needs no guard: `0^n` is
/// 0, and `x ≥ 0` keeps every product non-negative.
fn integer_pow(b: &mut Builder, x: Handle, n: u32) -> Handle {
    let mut result: Option<Handle> = None;
    let mut square = x;
    let mut rest = n;
    loop {
        if rest & 1 == 1 {
            result = Some(match result {
                Some(r) => b.mul(r, square),
                None => square,
            });
        }
        rest >>= 1;
        if rest == 0 {
            break;
        }
        square = b.mul(square, square);
    }
    result.expect("n >= 1 has a set bit")
}

/// `x^s` for `x ≥ 0`, with GL's `0^0 = 1` and `0^s = 0` for `s > 0`.
///
/// `pow(0, s)` is undefined in WGSL and SPIR-V, so the base must be kept
/// off 0, by the cheapest means that is exact:
///
/// - `max(x, least)` where the caller uses the result only for
///   `x ≥ least > 0` (it changes nothing there);
/// - `max(x, 2⁻¹²⁶)` for a known `s ≥ 1` (in `f32`): below 2⁻¹²⁶ both
///   `x^s` and `(2⁻¹²⁶)^s` are at most 2⁻¹²⁶, so the result is GL's to
///   within f32's least normal;
/// - otherwise `select(x > 0, pow(x, s), 0)`.
fn gl_pow(b: &mut Builder, x: Handle, s: Term, least: Option<f64>) -> Handle {
    let one = b.scalar_like(1.0, x);
    let zero = b.scalar_like(0.0, x);
    if s.is_known_zero(1) {
        return one;
    }
    let whole = s.known.is_some_and(|v| v[0] >= 1.0) && !b.ty(x).is_half();
    let power = match least {
        Some(least) => {
            let floor = b.scalar_like(least, x);
            let base = b.max(x, floor);
            b.binary(Binary::Pow, base, s.h)
        }
        None if whole => {
            let floor = b.scalar_like(MIN_SQUARED_LENGTH, x);
            let base = b.max(x, floor);
            b.binary(Binary::Pow, base, s.h)
        }
        None => {
            let positive = b.binary(Binary::Greater, x, zero);
            let power = b.binary(Binary::Pow, x, s.h);
            b.select(positive, power, zero)
        }
    };
    if s.known.is_some() {
        return power;
    }
    // An exponent not known here (a parameter, or a face-dependent one)
    // may be 0.
    let flat = b.binary(Binary::LessEqual, s.h, zero);
    b.select(flat, one, power)
}

/// Schlick's rational approximation of `x^s` on [0, 1]:
/// `x / (s − s x + x)`, computed as `x / (s + x (1 − s))`.
///
/// It is exact at `x = 0` and `x = 1`, keeps `0^0 = 1` (for `s = 0` it is
/// `x / x`), and costs a multiply-add and a division instead of `pow`'s
/// `exp2` and `log2`. `x` is first limited to 1: above it the denominator
/// can vanish for `s > 1`, and a non-unit normal (GL without `normalize`)
/// can give `x > 1`; the tier's error tables measure what that costs.
fn schlick_pow(b: &mut Builder, x: Handle, s: Term) -> Handle {
    let one = b.scalar_like(1.0, x);
    let zero = b.scalar_like(0.0, x);
    if s.is_known_zero(1) {
        return one;
    }
    let x = b.binary(Binary::Min, x, one);
    let one_minus_s = b.sub(one, s.h);
    let slope = b.mul(x, one_minus_s);
    let denominator = b.add(s.h, slope);
    let power = b.div(x, denominator);
    if s.known.is_some() {
        return power;
    }
    // A run-time exponent may be 0, where 0 / 0 stands for 0^0 = 1.
    let flat = b.binary(Binary::LessEqual, s.h, zero);
    b.select(flat, one, power)
}

/// A normalised vector: its direction, its length, and `v·v` where the
/// form computed it (it is then finite wherever the form is exact).
#[derive(Clone, Copy, Debug)]
pub(super) struct Normalized {
    /// `v / |v|`, or 0 for `v = 0`.
    pub unit: Handle,
    /// `|v|`.
    pub length: Handle,
    /// `v·v`, where the form has it.
    pub squared: Option<Handle>,
}

/// The least and greatest `v·v` for which a bare `normalize(v)` and
/// `length(v)` are GL's values to f32 rounding: 2⁻⁶⁰ and 2⁶⁰. Within
/// them `v·v` neither overflows nor comes near f32's subnormals (a
/// flushed subnormal square moves it by at most 2⁻⁶⁴ relative), and the
/// vector is not zero.
const PLAIN_SQUARED_LENGTH: (f64, f64) = (8.673_617_379_884_035e-19, 1.152_921_504_606_847e18);

/// [`normalize_parts`]`.unit`.
pub(super) fn normalize(b: &mut Builder, v: Handle, fast: bool) -> Handle {
    normalize_parts(b, v, fast).unit
}

/// `v / |v|` (0 for `v = 0`) and `|v|`, in the cheapest form exact over
/// the scene's declared ranges: a bare `normalize` and `length` where the
/// bounds prove `v·v` within [`PLAIN_SQUARED_LENGTH`] (in every tier:
/// they are then exact), else the tier's guarded form, `Exact`'s overflow
/// scaling or `Fast`'s `inverseSqrt` with its floor.
pub(super) fn normalize_parts(b: &mut Builder, v: Handle, fast: bool) -> Normalized {
    let squared = b.dot(v, v);
    if plain(b, squared) {
        return Normalized {
            unit: b.unary(Unary::Normalize, v),
            length: b.unary(Unary::Length, v),
            squared: Some(squared),
        };
    }
    if fast {
        let (unit, length) = fast_normalize_with_length(b, v);
        Normalized {
            unit,
            length,
            squared: Some(squared),
        }
    } else {
        let (unit, length) = safe_normalize_with_length(b, v);
        Normalized {
            unit,
            length,
            squared: None,
        }
    }
}

/// Whether the bounds prove `squared` (an `f32` `v·v`) within
/// [`PLAIN_SQUARED_LENGTH`].
fn plain(b: &mut Builder, squared: Handle) -> bool {
    let (lo, hi) = PLAIN_SQUARED_LENGTH;
    !b.ty(squared).is_half()
        && b.interval(squared)
            .is_some_and(|i| i[0].0 >= lo && i[0].1 <= hi)
}

/// `n · v / |v|` for a vector whose length is at most a small constant
/// (the half vector, `|h| ≤ 2`), so that no overflow scaling is needed:
/// `dot(n, v) · inverseSqrt(v·v)` where the bounds prove `v` away from 0,
/// else the zero-safe `dot(n, v) · inverseSqrt(max(v·v, 2⁻¹²⁶))` (2⁻¹⁴ in
/// `f16`), which is 0 for `v = 0`; in every tier. Either scales one scalar
/// where `dot(n, normalize(v))` scales three components: `normalize` is
/// one SPIR-V instruction, but drivers expand it to `v · inverseSqrt(v·v)`
/// (lavapipe drew brass 2–3% faster this way).
pub(super) fn cosine_to_short(b: &mut Builder, n: Handle, v: Handle) -> Handle {
    let squared = b.dot(v, v);
    if plain(b, squared) {
        let inverse = b.unary(Unary::InverseSqrt, squared);
        let along = b.dot(n, v);
        return b.mul(along, inverse);
    }
    let least = if b.ty(v).is_half() {
        F16_MIN_NORMAL
    } else {
        MIN_SQUARED_LENGTH
    };
    let floor = b.scalar_like(least, v);
    let squared_floored = b.max(squared, floor);
    let inverse = b.unary(Unary::InverseSqrt, squared_floored);
    let along = b.dot(n, v);
    b.mul(along, inverse)
}

/// `v · inverseSqrt(max(v·v, 2⁻¹²⁶))` and `|v| = sqrt(v·v)`.
///
/// Zero for `v = 0` (0 times a finite number), but without the overflow
/// scaling of [`safe_normalize_with_length`]: `v·v` overflows f32 for `|v|` above
/// about 1.8e19 (the direction then becomes 0) and underflows below about
/// 1e-19; the `Fast` tier trades those extremes for two operations fewer.
/// The length is `sqrt(min(v·v, f32::MAX))`, not `(v·v) · inverseSqrt(v·v)`:
/// past the overflow that product is `∞ · 0`, a NaN distance (and
/// attenuation) that the fuzzing found
/// (`tests/in/fuzz/fast_distance_overflow_nan.ron`). Capped, the distance
/// stays finite (at most 1.8e19), so `k2 · d` is never `0 · ∞` either, and
/// a light that far gets an attenuation of about 0 through `k1` or `k2`.
///
/// For an `f16` vector the floor is f16's least normal, 2⁻¹⁴: the result
/// is then shorter than 1 for `|v| < 2⁻⁷` (`docs/accuracy.md`, `Half`).
pub(super) fn fast_normalize_with_length(b: &mut Builder, v: Handle) -> (Handle, Handle) {
    let unit = fast_normalize(b, v);
    let squared = b.dot(v, v);
    let most = b.scalar_like(f64::from(f32::MAX), v);
    let capped = b.binary(Binary::Min, squared, most);
    let length = b.unary(Unary::Sqrt, capped);
    (unit, length)
}

/// The unit vector of [`fast_normalize_with_length`] alone.
pub(super) fn fast_normalize(b: &mut Builder, v: Handle) -> Handle {
    let squared = b.dot(v, v);
    let least = if b.ty(v).is_half() {
        F16_MIN_NORMAL
    } else {
        MIN_SQUARED_LENGTH
    };
    let floor = b.scalar_like(least, v);
    let squared_floored = b.max(squared, floor);
    let inverse = b.unary(Unary::InverseSqrt, squared_floored);
    b.mul(v, inverse)
}

/// `v / |v|` (0 for `v = 0`) and `|v|`, computed without overflow or
/// underflow, from the scaled `u = v · 2⁻ᵉ` ([`scaled`]): the unit
/// vector is `u · inverseSqrt(max(u·u, 2⁻¹²⁶))` (`u·u` is in [1, 12), or 0
/// for `v = 0`, which the floor turns into 0) and the length
/// `(u·u) · inverseSqrt(u·u) · 2ᵉ` (exactly 0 for `v = 0`).
///
/// The scaling keeps `u·u` away from both ends of f32, so the direction is
/// exact to rounding for every `|v|` below 2¹²⁷, and the scalings round
/// nothing. Where the largest component is subnormal, `u` is `v · 2¹²⁷`
/// (the direction is exact, or 0 where a GPU flushes `v`) and the length
/// 0, as flushing allows; beyond 2¹²⁷, outside the value range, both are 0.
fn safe_normalize_with_length(b: &mut Builder, v: Handle) -> (Handle, Handle) {
    let (u, binade) = scaled(b, v);
    // `u·u` is in [1, 12) or 0, so `(u·u) · inverseSqrt(…)` cannot be the
    // `∞ · 0` that the unscaled Fast form must avoid: one product, not
    // `sqrt(min(…))`.
    let squared = b.dot(u, u);
    let floor = b.scalar_like(MIN_SQUARED_LENGTH, u);
    let squared_floored = b.max(squared, floor);
    let inverse = b.unary(Unary::InverseSqrt, squared_floored);
    let unit = b.mul(u, inverse);
    let length = b.mul(squared, inverse);
    (unit, b.mul(length, binade))
}

/// `u = v · 2⁻ᵉ` with `2ᵉ ≤ m < 2ᵉ⁺¹` for `m` the largest `|component|`
/// ([`Unary::MaxBinade`], [`Unary::BinadeScale`]), so that
/// `1 ≤ |u| < 2√3` and `u·u` can neither overflow nor underflow, or
/// `u = 0` for `v = 0`. Returns `u` and `2ᵉ`.
///
/// The scale is a power of two, so `u` is `v` to the bit, shifted in
/// exponent. It is read from the exponent fields alone (an `and` per
/// component, two unsigned `max` and a subtraction), where
/// `1 / max(max(|x|, |y|, |z|), 2⁻¹²⁶)` took an `abs` per component, three
/// float `max` and a division. Where every component is subnormal the
/// scale is `2¹²⁷` (`u` then below 2, or 0 where a GPU flushes `v`) and
/// `2ᵉ` is 0; for `m ≥ 2¹²⁷`, outside the value range, the scale is 0.
fn scaled(b: &mut Builder, v: Handle) -> (Handle, Handle) {
    let binade = b.unary(Unary::MaxBinade, v);
    let scale = b.unary(Unary::BinadeScale, binade);
    (b.mul(v, scale), binade)
}
