//! Texture samples on intervals: every value a conforming GPU's sampler
//! may return for a coordinate box and its derivatives' box, under
//! Vulkan's rules ("Image Operations") and the precision an adapter
//! states (`docs/tolerances.md`, "Textures").
//!
//! A sample is bounded in four steps:
//!
//! 1. **Level of detail.** The scale factors may be any `f_x` with
//!    `max(|m_ux|, |m_vx|) ≤ f_x ≤ √2 (|m_ux| + |m_vx|)` (Vulkan; GL's
//!    `max(m_u, m_v) ≤ f ≤ m_u + m_v` is inside the hull taken too), and
//!    `λ = log₂ ρ_max` is computed with `mipmapPrecisionBits` of
//!    accuracy: `λ` is widened by `2^−bits` at each end.
//! 2. **Levels.** The clamped `d′` interval selects every level either
//!    nearest rule may pick, or every pair of levels a linear blend may
//!    read, with the blend weight `δ` over its range, quantised outward to
//!    `2^−bits`.
//! 3. **Within a level.** The coordinate box in texel space, widened by
//!    the scaling's `f32` rounding and by one step of the sub-texel grid
//!    (`subTexelPrecisionBits`: the weights are that coordinate's
//!    fraction, so snapping the weights is moving the coordinate), is cut
//!    at texel centres; on each piece the bilinear blend of four fixed
//!    texels is bilinear in the weights, so its extremes lie at the
//!    piece's corners. Nearest filtering takes the hull of the texels the
//!    box reaches.
//! 4. **Texels and arithmetic.** Each texel is its stored value (sRGB
//!    decoded, give or take [`srgb_decode_tolerance`]; on GL the decode
//!    may also follow the filter), and the weighted sums may round to the
//!    texel format's precision ([`filter_error`]).

use super::format::ULP_RELATIVE;
use super::interval::Interval;
use crate::interp::texture::{across_edge, wrap};
use crate::ir::{Address, Filter, Sampler};
use crate::texture::{Format, Image, srgb};

/// What the adapter states of its sampler's precision.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// `VkPhysicalDeviceLimits::subTexelPrecisionBits`: the fraction bits
    /// of a texel-space coordinate, and so of the filter's weights.
    pub sub_texel_bits: u32,
    /// `VkPhysicalDeviceLimits::mipmapPrecisionBits`: the accuracy of the
    /// level of detail and the fraction bits of the blend between levels.
    pub mipmap_bits: u32,
    /// Whether an sRGB texel may be decoded after filtering rather than
    /// before: OpenGL allows it (4.6 §8.24, "preferably prior to
    /// filtering"); Vulkan decodes every texel first.
    pub srgb_after_filter: bool,
}

impl Limits {
    /// The least a conforming Vulkan implementation states: 4 and 4
    /// (Vulkan 1.3, "Required Limits").
    pub const VULKAN_MINIMUM: Limits = Limits {
        sub_texel_bits: 4,
        mipmap_bits: 4,
        srgb_after_filter: false,
    };

    /// Mesa's lavapipe (Mesa 22.3, `lvp_device.c`, as `vulkaninfo`
    /// reports it): 8 sub-texel bits, 4 mipmap bits.
    pub const LAVAPIPE: Limits = Limits {
        sub_texel_bits: 8,
        mipmap_bits: 4,
        srgb_after_filter: false,
    };

    /// Mesa's llvmpipe under OpenGL: the same sampler code as lavapipe
    /// (gallivm), whose precision GL does not report, and GL's leave to
    /// decode sRGB after filtering.
    pub const LLVMPIPE_GL: Limits = Limits {
        sub_texel_bits: 8,
        mipmap_bits: 4,
        srgb_after_filter: true,
    };
}

/// How far a GPU's sRGB decode of an 8-bit texel may be from the exact
/// EOTF, as a fraction of the distance to the neighbouring code values'
/// decodes (the larger of the two): half, so a decoded texel is nearer
/// its own code's value than any other's. Neither Vulkan nor the Khronos
/// Data Format Specification states a precision for the decode; llvmpipe
/// (a polynomial, not a table) is measured at 0.32 of a step.
pub const SRGB_DECODE_STEPS: f64 = 0.5;

/// The error the filter's arithmetic may add, in units of the texel
/// format's precision, per linear step (the bilinear blend's two steps and
/// the blend between levels): Vulkan lets "the format of texel data
/// consumed" limit the precision of the operations on it, and fixed-point
/// filter hardware (llvmpipe's, for 8-bit formats) rounds each step to it.
/// llvmpipe is measured at 0.93 units for the bilinear blend's two.
pub const FILTER_STEP_UNITS: f64 = 1.0;

/// The relative accuracy of the sampler's own floating-point steps (the
/// scale factors and their logarithm, and a float format's weighted
/// sums): Vulkan's "about 1 part in 10⁵" for computation outside shaders.
pub const SAMPLER_RELATIVE: f64 = 1e-5;

/// The error a filtered value of `format` may carry from the filter's
/// arithmetic under `sampler`: [`FILTER_STEP_UNITS`] units of the format
/// (`1 / (2ᵇ − 1)` for a `b`-bit normalised or sRGB format,
/// [`SAMPLER_RELATIVE`] for a float one, whose values are at most 1) per
/// linear step: two for linear filtering within a level, one for a linear
/// blend between levels, none for nearest filtering, which blends nothing.
pub fn filter_error(format: Format, sampler: &Sampler) -> f64 {
    let unit = match format.unorm_bits() {
        Some(bits) => 1.0 / f64::from((1u32 << bits) - 1),
        None => SAMPLER_RELATIVE,
    };
    let steps = if sampler.filter == Filter::Linear {
        2.0
    } else {
        0.0
    } + if sampler.mipmaps == Some(Filter::Linear) {
        1.0
    } else {
        0.0
    };
    steps * FILTER_STEP_UNITS * unit
}

/// The tolerance on the decode of an 8-bit sRGB code value `c` (stored as
/// `k / 255`): [`SRGB_DECODE_STEPS`] of the larger step to a neighbour.
pub fn srgb_decode_tolerance(c: f64) -> f64 {
    let k = (c * 255.0).round();
    let at = |k: f64| srgb::decode(k.clamp(0.0, 255.0) / 255.0);
    let step = (at(k + 1.0) - at(k)).max(at(k) - at(k - 1.0));
    SRGB_DECODE_STEPS * step
}

/// The screen-space derivatives of a sample's coordinate, as boxes:
/// every difference a GPU's implicit derivatives may take (fine or
/// coarse, any row or column of the quad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivatives {
    /// `∂c/∂x`, per component.
    pub dx: [Interval; 3],
    /// `∂c/∂y`, per component.
    pub dy: [Interval; 3],
}

impl Derivatives {
    /// A point's: all zero (a point's fragments share their inputs).
    pub const ZERO: Derivatives = Derivatives {
        dx: [Interval { lo: 0.0, hi: 0.0 }; 3],
        dy: [Interval { lo: 0.0, hi: 0.0 }; 3],
    };

    /// The derivatives of a 2 × 2 quad's coordinates (lanes `(x, y)`,
    /// `(x + 1, y)`, `(x, y + 1)`, `(x + 1, y + 1)`): `∂/∂x` is a row's
    /// difference, either row; `∂/∂y` a column's, either column; each
    /// difference rounded as an `f32` subtraction.
    pub fn of_quad(c: [[Interval; 4]; 4]) -> Derivatives {
        let difference = |a: Interval, b: Interval| {
            let (lo, hi) = (a.lo - b.hi, a.hi - b.lo);
            let e = ULP_RELATIVE * a.magnitude().max(b.magnitude());
            Interval {
                lo: lo - e,
                hi: hi + e,
            }
        };
        let along = |(p, q): (usize, usize), (r, s): (usize, usize), k: usize| {
            difference(c[q][k], c[p][k]).hull(difference(c[s][k], c[r][k]))
        };
        Derivatives {
            dx: std::array::from_fn(|k| along((0, 1), (2, 3), k)),
            dy: std::array::from_fn(|k| along((0, 2), (1, 3), k)),
        }
    }
}

/// Every value a GPU may sample from 2D `image` under `sampler` at a
/// coordinate in `coord` with derivatives in `d`.
pub fn sample_2d(
    image: &Image,
    sampler: &Sampler,
    coord: [Interval; 2],
    d: &Derivatives,
    limits: &Limits,
) -> [Interval; 4] {
    if coord.iter().any(|c| !c.lo.is_finite() || !c.hi.is_finite()) {
        return finish(image.format(), sampler, everything(image));
    }
    let [w, h] = image.size().map(f64::from);
    let m = |c: Interval, n: f64| scaled(c, n);
    let scales = [
        [m(d.dx[0], w), m(d.dx[1], h)],
        [m(d.dy[0], w), m(d.dy[1], h)],
    ];
    let filtered = blend_levels(
        image,
        sampler,
        lod_bounds(scales, limits),
        limits,
        |level| level_2d(image, sampler, level, coord, limits),
    );
    finish(image.format(), sampler, filtered)
}

/// Every value a GPU may sample from cube map `image` under `sampler` in
/// a direction in `r` with derivatives in `d`: each face whose axis may be
/// the major one, with that face's coordinates and derivatives.
pub fn sample_cube(
    image: &Image,
    sampler: &Sampler,
    r: [Interval; 3],
    d: &Derivatives,
    limits: &Limits,
) -> [Interval; 4] {
    if r.iter().any(|c| !c.lo.is_finite() || !c.hi.is_finite()) {
        return finish(image.format(), sampler, everything(image));
    }
    let low = |c: Interval| {
        if c.lo > 0.0 {
            c.lo
        } else if c.hi < 0.0 {
            -c.hi
        } else {
            0.0
        }
    };
    let mut out: Option<[Interval; 4]> = None;
    for axis in 0..3 {
        let others = [(axis + 1) % 3, (axis + 2) % 3];
        if others.iter().any(|&o| r[axis].magnitude() < low(r[o])) {
            continue;
        }
        for positive in [true, false] {
            if (positive && r[axis].hi < 0.0) || (!positive && r[axis].lo > 0.0) {
                continue;
            }
            let layer = 2 * axis as u32 + u32::from(!positive);
            let value = face_bound(image, sampler, layer, r, d, limits);
            out = Some(match out {
                None => value,
                Some(o) => std::array::from_fn(|c| o[c].hull(value[c])),
            });
        }
    }
    finish(
        image.format(),
        sampler,
        out.unwrap_or_else(|| everything(image)),
    )
}

/// One face's share of [`sample_cube`]: the face coordinates of the
/// directions in `r` (whose major axis may be this face's), the face's
/// derivatives, and the filter with seamless edges.
fn face_bound(
    image: &Image,
    sampler: &Sampler,
    layer: u32,
    r: [Interval; 3],
    d: &Derivatives,
    limits: &Limits,
) -> [Interval; 4] {
    let neg = |a: Interval| Interval {
        lo: -a.hi,
        hi: -a.lo,
    };
    let pick = |v: [Interval; 3]| -> (Interval, Interval, Interval) {
        let [x, y, z] = v;
        match layer {
            0 => (neg(z), neg(y), x),
            1 => (z, neg(y), x),
            2 => (x, z, y),
            3 => (x, neg(z), y),
            4 => (x, neg(y), z),
            _ => (neg(x), neg(y), z),
        }
    };
    let (sc, tc, rc) = pick(r);
    // |r_c| on this face: its sign is the face's.
    let positive = layer % 2 == 0;
    let ma = if positive { rc } else { neg(rc) };
    let ma = Interval {
        lo: ma.lo.max(0.0),
        hi: ma.hi,
    };
    if ma.lo <= 0.0 {
        return everything(image);
    }
    // s = ½ (s_c / |r_c| + 1), with the GPU's own rounding of the steps.
    let coordinate = |c: Interval| {
        let q = quotient(c, ma);
        let e = 4.0 * ULP_RELATIVE * q.magnitude().max(1.0);
        Interval {
            lo: 0.5 * (q.lo - e + 1.0),
            hi: 0.5 * (q.hi + e + 1.0),
        }
    };
    let (s, t) = (coordinate(sc), coordinate(tc));
    // ∂s = ½ (|r_c| ∂s_c − s_c ∂|r_c|) / r_c², on intervals.
    let n = f64::from(image.size()[0]);
    let face_derivative = |dr: [Interval; 3]| {
        let (dsc, dtc, drc) = pick(dr);
        let dma = if positive { drc } else { neg(drc) };
        let square = product(ma, ma);
        let ds = quotient(sub(product(ma, dsc), product(sc, dma)), square);
        let dt = quotient(sub(product(ma, dtc), product(tc, dma)), square);
        [scaled(ds, 0.5 * n), scaled(dt, 0.5 * n)]
    };
    let scales = [face_derivative(d.dx), face_derivative(d.dy)];
    blend_levels(
        image,
        sampler,
        lod_bounds(scales, limits),
        limits,
        |level| level_cube(image, sampler, level, layer, [s, t], limits),
    )
}

/// `|c| · n` as an interval of magnitudes.
fn scaled(c: Interval, n: f64) -> Interval {
    let (lo, hi) = if c.lo > 0.0 {
        (c.lo, c.hi)
    } else if c.hi < 0.0 {
        (-c.hi, -c.lo)
    } else {
        (0.0, c.magnitude())
    };
    Interval {
        lo: lo * n,
        hi: hi * n,
    }
}

fn product(a: Interval, b: Interval) -> Interval {
    let p = [a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi];
    Interval {
        lo: p.iter().copied().fold(f64::INFINITY, f64::min),
        hi: p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    }
}

fn sub(a: Interval, b: Interval) -> Interval {
    Interval {
        lo: a.lo - b.hi,
        hi: a.hi - b.lo,
    }
}

/// `a / b` for a positive `b`.
fn quotient(a: Interval, b: Interval) -> Interval {
    let q = [a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi];
    Interval {
        lo: q.iter().copied().fold(f64::INFINITY, f64::min),
        hi: q.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    }
}

/// The level of detail's interval from the scale factors' boxes
/// `[[m_ux, m_vx], [m_uy, m_vy]]` (magnitudes, in texels): step 1 of the
/// module docs. `lo` is `−∞` when every derivative may be zero.
pub fn lod_bounds(m: [[Interval; 2]; 2], limits: &Limits) -> Interval {
    let [[ux, vx], [uy, vy]] = m;
    let rho_lo = ux.lo.max(vx.lo).max(uy.lo).max(vy.lo);
    let sqrt2 = std::f64::consts::SQRT_2;
    let rho_hi = (sqrt2 * (ux.hi + vx.hi))
        .max(sqrt2 * (uy.hi + vy.hi))
        .max(ux.hi.max(uy.hi) + vx.hi.max(vy.hi));
    let e = 2f64.powi(-(limits.mipmap_bits as i32));
    Interval {
        lo: (rho_lo * (1.0 - SAMPLER_RELATIVE)).log2() - e,
        hi: (rho_hi * (1.0 + SAMPLER_RELATIVE)).log2() + e,
    }
}

/// Every value the level selection and the blend between levels may
/// give, for `lambda` in its interval: step 2 of the module docs.
/// `at_level` bounds one level's filtered value.
fn blend_levels(
    image: &Image,
    sampler: &Sampler,
    lambda: Interval,
    limits: &Limits,
    mut at_level: impl FnMut(u32) -> [Interval; 4],
) -> [Interval; 4] {
    let q = f64::from(image.level_count() - 1);
    let clamp = |x: f64| if x.is_nan() { 0.0 } else { x.clamp(0.0, q) };
    let (lo, hi) = (clamp(lambda.lo), clamp(lambda.hi));
    let mut out: Option<[Interval; 4]> = None;
    let mut add = |value: [Interval; 4]| {
        out = Some(match out {
            None => value,
            Some(o) => std::array::from_fn(|c| o[c].hull(value[c])),
        });
    };
    match sampler.mipmaps {
        None => add(at_level(0)),
        Some(Filter::Nearest) => {
            // The preferred ⌈d′ + ½⌉ − 1 and the alternative ⌊d′ + ½⌋.
            let first = ((lo + 0.5).ceil() - 1.0).max(0.0) as u32;
            let last = ((hi + 0.5).floor()).min(q) as u32;
            for level in first..=last {
                add(at_level(level));
            }
        }
        Some(Filter::Linear) => {
            let steps = f64::from(1u32 << limits.mipmap_bits);
            for d_hi in (lo.floor() as u32)..=(hi.floor() as u32) {
                let base = f64::from(d_hi);
                let upper = at_level(d_hi);
                if base >= q {
                    add(upper);
                    continue;
                }
                let lower = at_level(d_hi + 1);
                // δ's range on this pair, quantised outward.
                let a = ((lo.max(base) - base) * steps).floor() / steps;
                let b = ((hi.min(base + 1.0) - base) * steps).ceil() / steps;
                for delta in [a.clamp(0.0, 1.0), b.clamp(0.0, 1.0)] {
                    add(std::array::from_fn(|c| Interval {
                        lo: (1.0 - delta) * upper[c].lo + delta * lower[c].lo,
                        hi: (1.0 - delta) * upper[c].hi + delta * lower[c].hi,
                    }));
                }
            }
        }
    }
    out.unwrap_or_else(|| at_level(0))
}

/// The filtered values of one level of a 2D image for a coordinate in
/// `coord`: step 3 of the module docs.
fn level_2d(
    image: &Image,
    sampler: &Sampler,
    level: u32,
    [s, t]: [Interval; 2],
    limits: &Limits,
) -> [Interval; 4] {
    let [w, h] = image.level_size(level);
    let u = texel_space(s, w, limits);
    let v = texel_space(t, h, limits);
    let fetch = |i: i64, j: i64| {
        texel_bound(
            image,
            level,
            0,
            wrap(i, w, sampler.address[0]),
            wrap(j, h, sampler.address[1]),
        )
    };
    let whole = || level_hull(image, level, &[0]);
    let value = filter_box(sampler.filter, u, v, &fetch, &whole);
    if limits.srgb_after_filter && image.format().is_srgb() {
        let encoded = |i: i64, j: i64| {
            stored_bound(
                image,
                level,
                0,
                wrap(i, w, sampler.address[0]),
                wrap(j, h, sampler.address[1]),
            )
        };
        let later = decode_after(filter_box(sampler.filter, u, v, &encoded, &whole));
        return std::array::from_fn(|c| value[c].hull(later[c]));
    }
    value
}

/// The filtered values of one level of cube face `layer` for face
/// coordinates in `st`: nearest clamps to the face, linear reads across
/// its edges (Vulkan's "Cube Map Edge Handling"; a corner texel is any
/// value in the hull of its three neighbours).
fn level_cube(
    image: &Image,
    sampler: &Sampler,
    level: u32,
    layer: u32,
    [s, t]: [Interval; 2],
    limits: &Limits,
) -> [Interval; 4] {
    let [n, _] = image.level_size(level);
    let u = texel_space(s, n, limits);
    let v = texel_space(t, n, limits);
    let whole = || level_hull(image, level, &[0, 1, 2, 3, 4, 5]);
    let value = |stored: bool| {
        let fetch = |i: i64, j: i64| cube_texel_bound(image, level, layer, i, j, stored);
        match sampler.filter {
            Filter::Nearest => {
                let clamp = |x: Interval| Interval {
                    lo: f64::from(wrap(x.lo.floor() as i64, n, Address::ClampToEdge)),
                    hi: f64::from(wrap(x.hi.floor() as i64, n, Address::ClampToEdge)),
                };
                filter_box(Filter::Nearest, clamp(u), clamp(v), &fetch, &whole)
            }
            Filter::Linear => filter_box(Filter::Linear, u, v, &fetch, &whole),
        }
    };
    let decoded = value(false);
    if limits.srgb_after_filter && image.format().is_srgb() {
        let later = decode_after(value(true));
        return std::array::from_fn(|c| decoded[c].hull(later[c]));
    }
    decoded
}

/// A normalised coordinate's box in texel space (`c · n`), widened by
/// the scaling's `f32` rounding (`n · 2⁻²² · max(|c|, 1)`, as for the
/// wrap applied before or after the scale) and one step of the sub-texel
/// grid.
fn texel_space(c: Interval, n: u32, limits: &Limits) -> Interval {
    let n = f64::from(n);
    let slack =
        2f64.powi(-(limits.sub_texel_bits as i32)) + n * 2f64.powi(-22) * c.magnitude().max(1.0);
    Interval {
        lo: c.lo * n - slack,
        hi: c.hi * n + slack,
    }
}

/// The filter over a texel-space box (`u`, `v`): nearest is the hull of
/// the texels the box reaches; linear cuts the box at texel centres and
/// takes each piece's bilinear extremes at its corners. A box wider than
/// [`MAX_PIECES`] texels along an axis takes `whole`, the hull of the
/// level's texels (a blend never leaves its texels' hull).
fn filter_box(
    filter: Filter,
    u: Interval,
    v: Interval,
    fetch: &dyn Fn(i64, i64) -> [Interval; 4],
    whole: &dyn Fn() -> [Interval; 4],
) -> [Interval; 4] {
    let hull = |a: Option<[Interval; 4]>, t: [Interval; 4]| match a {
        None => t,
        Some(o) => std::array::from_fn(|c| o[c].hull(t[c])),
    };
    let shift = if filter == Filter::Linear { 0.5 } else { 0.0 };
    let (x, y) = (
        Interval {
            lo: u.lo - shift,
            hi: u.hi - shift,
        },
        Interval {
            lo: v.lo - shift,
            hi: v.hi - shift,
        },
    );
    let (i0, i1) = (x.lo.floor(), x.hi.floor());
    let (j0, j1) = (y.lo.floor(), y.hi.floor());
    if !(i1 - i0 < MAX_PIECES as f64 && j1 - j0 < MAX_PIECES as f64) {
        return whole();
    }
    let (i0, i1, j0, j1) = (i0 as i64, i1 as i64, j0 as i64, j1 as i64);
    let mut out: Option<[Interval; 4]> = None;
    for j in j0..=j1 {
        for i in i0..=i1 {
            let piece = match filter {
                Filter::Nearest => fetch(i, j),
                Filter::Linear => {
                    let (fi, fj) = (i as f64, j as f64);
                    let alpha = (x.lo.max(fi) - fi, x.hi.min(fi + 1.0) - fi);
                    let beta = (y.lo.max(fj) - fj, y.hi.min(fj + 1.0) - fj);
                    let t = [
                        fetch(i, j),
                        fetch(i + 1, j),
                        fetch(i, j + 1),
                        fetch(i + 1, j + 1),
                    ];
                    bilinear_extremes(&t, alpha, beta)
                }
            };
            out = Some(hull(out, piece));
        }
    }
    out.expect("at least one piece")
}

/// The most texels along an axis a box is cut into.
const MAX_PIECES: i64 = 8;

/// The extremes of `Σ wₖ tₖ` with the bilinear weights of `α` and `β`
/// over their ranges: the lower ends' blend is least, and the upper
/// ends' greatest, at a corner of the weights' box.
fn bilinear_extremes(t: &[[Interval; 4]; 4], alpha: (f64, f64), beta: (f64, f64)) -> [Interval; 4] {
    let blend = |a: f64, b: f64, c: usize, hi: bool| {
        let v = |k: usize| if hi { t[k][c].hi } else { t[k][c].lo };
        (1.0 - a) * (1.0 - b) * v(0) + a * (1.0 - b) * v(1) + (1.0 - a) * b * v(2) + a * b * v(3)
    };
    std::array::from_fn(|c| {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for a in [alpha.0, alpha.1] {
            for b in [beta.0, beta.1] {
                lo = lo.min(blend(a, b, c, false));
                hi = hi.max(blend(a, b, c, true));
            }
        }
        Interval { lo, hi }
    })
}

/// A texel's contribution: its stored value, sRGB decoded (within
/// [`srgb_decode_tolerance`]), as the GPU reads it in `f32`.
fn texel_bound(image: &Image, level: u32, layer: u32, i: u32, j: u32) -> [Interval; 4] {
    let stored = image.stored(level, layer, i, j);
    if image.format().is_srgb() {
        let mut out = stored.map(|x| Interval::input(x as f32));
        for c in 0..3 {
            let e = srgb_decode_tolerance(stored[c]);
            let d = srgb::decode(stored[c]);
            out[c] = Interval {
                lo: (d - e).max(0.0),
                hi: (d + e).min(1.0),
            };
        }
        out
    } else {
        stored.map(|x| {
            // A normalised value is `k / (2ᵇ − 1)` rounded to f32 either way.
            let f = x as f32;
            Interval {
                lo: f64::from(f) * (1.0 - ULP_RELATIVE),
                hi: f64::from(f) * (1.0 + ULP_RELATIVE),
            }
        })
    }
}

/// A texel's stored (sRGB still encoded) value, for a decode after the filter.
fn stored_bound(image: &Image, level: u32, layer: u32, i: u32, j: u32) -> [Interval; 4] {
    image.stored(level, layer, i, j).map(Interval::point)
}

/// A cube texel that may lie one texel beyond its face's edge.
fn cube_texel_bound(
    image: &Image,
    level: u32,
    layer: u32,
    i: i64,
    j: i64,
    stored: bool,
) -> [Interval; 4] {
    let [n, _] = image.level_size(level);
    let size = i64::from(n);
    let fetch = |l: u32, a: u32, b: u32| {
        if stored {
            stored_bound(image, level, l, a, b)
        } else {
            texel_bound(image, level, l, a, b)
        }
    };
    let inside = |k: i64| (0..size).contains(&k);
    match (inside(i), inside(j)) {
        (true, true) => fetch(layer, i as u32, j as u32),
        (false, false) => {
            let (ci, cj) = (i.clamp(0, size - 1), j.clamp(0, size - 1));
            let a = fetch(layer, ci as u32, cj as u32);
            let (l1, i1, j1) = across_edge(n, layer, i, cj);
            let b = fetch(l1, i1, j1);
            let (l2, i2, j2) = across_edge(n, layer, ci, j);
            let c = fetch(l2, i2, j2);
            std::array::from_fn(|k| a[k].hull(b[k]).hull(c[k]))
        }
        _ => {
            let (l, a, b) = across_edge(n, layer, i, j);
            fetch(l, a, b)
        }
    }
}

/// Filtered encoded values decoded (RGB; the EOTF is increasing), each
/// end within the decode's tolerance.
fn decode_after(v: [Interval; 4]) -> [Interval; 4] {
    let mut out = v;
    for c in 0..3 {
        let (lo, hi) = (v[c].lo.clamp(0.0, 1.0), v[c].hi.clamp(0.0, 1.0));
        out[c] = Interval {
            lo: (srgb::decode(lo) - srgb_decode_tolerance(lo)).max(0.0),
            hi: (srgb::decode(hi) + srgb_decode_tolerance(hi)).min(1.0),
        };
    }
    out
}

/// The hull of every texel of every level and layer.
fn everything(image: &Image) -> [Interval; 4] {
    let layers: Vec<u32> = (0..image.layers()).collect();
    let mut out = level_hull(image, 0, &layers);
    for level in 1..image.level_count() {
        let l = level_hull(image, level, &layers);
        out = std::array::from_fn(|c| out[c].hull(l[c]));
    }
    out
}

/// The hull of every texel of `layers` in `level`, sRGB decoded either
/// before or after a filter (the hull is the same).
fn level_hull(image: &Image, level: u32, layers: &[u32]) -> [Interval; 4] {
    let [w, h] = image.level_size(level);
    let mut out: Option<[Interval; 4]> = None;
    for &layer in layers {
        for j in 0..h {
            for i in 0..w {
                let t = texel_bound(image, level, layer, i, j);
                out = Some(match out {
                    None => t,
                    Some(o) => std::array::from_fn(|c| o[c].hull(t[c])),
                });
            }
        }
    }
    out.expect("a level has a texel")
}

/// The filter's arithmetic error added, and the ends rounded outward to
/// `f32` (a subnormal may flush).
fn finish(format: Format, sampler: &Sampler, v: [Interval; 4]) -> [Interval; 4] {
    let e = filter_error(format, sampler);
    v.map(|c| Interval::rounded(c.lo - e, c.hi + e))
}
