//! The `f16` grid, in `f64`: rounding down, up and to nearest, exactly.
//!
//! The `Half` tier's constants, its interpreter run and its interval
//! bounds all round onto this grid, so it lives with the IR that they share.

/// The largest finite `f16`.
pub const F16_MAX: f64 = 65504.0;

/// `x` rounded toward −∞ (`up == false`) or +∞ onto the `f16` grid: 11
/// significant bits, exponents down to −14 (subnormals below), and
/// 65504 the largest finite value. Exact in `f64`: the scaling is by a
/// power of two and the floor of an `f64` is exact.
fn round16(x: f64, up: bool) -> f64 {
    if x.is_nan() || x.is_infinite() {
        return x;
    }
    if x > F16_MAX {
        return if up { f64::INFINITY } else { F16_MAX };
    }
    if x < -F16_MAX {
        return if up { -F16_MAX } else { f64::NEG_INFINITY };
    }
    if x == 0.0 {
        return x;
    }
    // The exponent of |x| (x is a normal f64 here: |x| ≤ 65504 and not 0,
    // or a subnormal f64, which lies on the f16 grid's lowest step anyway).
    let exponent = (((x.to_bits() >> 52) & 0x7ff) as i32 - 1023).max(-14);
    let step = 2f64.powi(exponent - 10);
    let q = x / step;
    let q = if up { q.ceil() } else { q.floor() };
    q * step
}

/// Whether a float constant can hold `x`: `x` is finite and stays finite
/// when rounded to the nearest value of the constant's type, `f16` when
/// `half`, else `f32` (ties to even, as an emitted literal is rounded).
///
/// This is the one definition of "a finite f32 (f16) constant": the
/// verifier checks every constant with it, the folder keeps a fold only
/// when it holds, and the spec's value range (`spec::check`) lies inside
/// it, so a checked scene's numbers always pass. `3.4028235e38`, the
/// shortest decimal that reads back as `f32::MAX`, is a little above
/// `f32::MAX` and holds; `3.4028236e38` rounds to infinity and does not.
pub fn fits(x: f64, half: bool) -> bool {
    if !x.is_finite() {
        return false;
    }
    if half {
        nearest16(x).is_finite()
    } else {
        (x as f32).is_finite()
    }
}

/// The largest `f16` value at most `x`.
pub fn down16(x: f64) -> f64 {
    round16(x, false)
}

/// The smallest `f16` value at least `x`.
pub fn up16(x: f64) -> f64 {
    round16(x, true)
}

/// `x` rounded to the nearest `f16` value, ties to even (IEEE's default
/// rounding, and what `OpFConvert` and an f16 literal do), as an `f64`;
/// ±∞ from ±65520 (the midpoint between 65504 and 2¹⁶) on.
///
/// Exact: the two neighbours come from [`down16`] and [`up16`], and their
/// distances to `x` are exact `f64` differences (Sterbenz). The `half`
/// crate's `f16::from_f64` is not used for this: it rounds twice (through
/// `f32`) and so misses ties in `f32` below f16's subnormal step
/// (`tests/it/half.rs`, `f16_rounding_is_round_to_nearest_even`).
pub fn nearest16(x: f64) -> f64 {
    if x.is_nan() || x.is_infinite() {
        return x;
    }
    if x.abs() >= 65520.0 {
        return f64::INFINITY.copysign(x);
    }
    let (lo, hi) = (down16(x), up16(x));
    if lo == hi {
        return lo;
    }
    let (below, above) = (x - lo, hi - x);
    if below != above {
        return if below < above { lo } else { hi };
    }
    // A tie: the neighbour whose last significand bit is 0, an even
    // multiple of the step between them.
    if (lo / (hi - lo)).rem_euclid(2.0) == 0.0 {
        lo
    } else {
        hi
    }
}
