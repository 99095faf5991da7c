//! Bounds over the declared input ranges: what every input a scene
//! declares (`spec::Ranges`) can make each node, on every conforming GPU.
//!
//! [`Analysis`] evaluates the nodes of a program being built, forward and
//! once each, like [`eval_all`](super::eval_all), but with intervals for
//! the inputs: the object-space position's box, the normal's components,
//! the model-view's and normal matrix's entries. Each operation's
//! component intervals are the GPU rules of [`apply`](super::apply). Two
//! things the components cannot carry are tracked beside them:
//!
//! - **A vector's length**, an interval of `|v|` (each rule widened by
//!   2⁻¹⁸ relative for its roundings, 2⁻⁸ in f16): the declared
//!   `normal_length` and `eye_distance` are lengths, and a component box
//!   that holds 0 says nothing of how short a vector can be. The rules:
//!   `|N n| ∈ [|n|/s_max, |n|/s_min]` for the normal matrix `N` (its
//!   singular values are the inverses of the model-view's, in
//!   `[1/s_max, 1/s_min]`); `|a ± b| ∈ [||a| − |b||, |a| + |b|]`;
//!   `|v s| = |v| |s|`, `|v / s| = |v| / |s|`; `|normalize(v)| = 1` once
//!   `|v|` is proven above 0; `dot(v, v) ∈ |v|²` and `|dot(a, b)| ≤ |a| |b|`.
//! - **Where a value came from**, for the two declarations that speak of
//!   interpolated values. The eye-space position `(MV · (p, 1)).xyz`
//!   takes `eye_distance` and `eye_depth`, which hold at every point of
//!   every primitive, so they hold after interpolation too. A multiple
//!   `c · N n` of the transformed normal (`c` per vertex, in a known
//!   positive interval: 1, or `1/|N n|` once normalised, or GL's rescale
//!   factor) interpolates to `N Σ λᵢ cᵢ nᵢ`; when the vertex normals of a
//!   primitive are at most `θ = normal_spread` apart (θ < 90°), each lies
//!   within θ of the first, so `|Σ λᵢ cᵢ nᵢ| ≥ c_min |n|_min cos θ`, and
//!   `|N w| ≥ |w| / s_max`.
//!
//! An input left undeclared is any finite `f32` value, and the
//! model-view's translation is always free: the box of object-space
//! positions bounds eye space only through `eye_distance` and
//! `eye_depth`. The analysis implements [`opt::Facts`](crate::opt::Facts),
//! so the optimiser drops each guard it proves unnecessary, and
//! `lighting` asks it which normalisation a vector needs.

use crate::ir::{self, Binary, Builtin, Expr, Handle, Input, Type, Unary, Uniform};
use crate::spec::Ranges;

use super::{Bound, Interval, Truth};

/// Any finite `f32`: an undeclared input.
const FINITE: Interval = Interval {
    lo: -(f32::MAX as f64),
    hi: f32::MAX as f64,
};

/// The relative widening of a length rule for each operation's
/// roundings: 2⁻¹⁸ (a few hundred f32 ULPs: generous, and the proofs it
/// serves need orders of magnitude, not ULPs).
const LENGTH_SLACK_F32: f64 = 1.0 / 262_144.0;
/// The same for an `f16` node: 2⁻⁸.
const LENGTH_SLACK_F16: f64 = 1.0 / 256.0;
/// The absolute widening of a length rule: subnormal results may flush.
const LENGTH_FLOOR: f64 = 1e-37;
/// How far an interpolated value may stray from the hull of the vertex
/// values it interpolates, relatively: the rasterizer's barycentrics are
/// not exact (`validate::INTERPOLATION_ULPS` is 64 ULP; this is 2⁻¹⁴).
const INTERPOLATION_SLACK: f64 = 1.0 / 16384.0;

/// Where a node's value came from, as far as the interpolation rules need.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Origin {
    /// Nothing known.
    Other,
    /// The eye-space position (or its interpolation).
    Eye,
    /// `c · N n` for the vertex's own normal `n` and `c` in this interval
    /// (positive), per vertex.
    Normal(Interval),
}

/// One node's bound over the declared inputs.
#[derive(Clone, Copy, Debug)]
struct Range {
    bound: Bound,
    /// `|v|` for a float vector, where it is tighter than the components say.
    length: Option<Interval>,
    origin: Origin,
}

/// The declared ranges, resolved to what the rules read.
#[derive(Clone, Copy, Debug)]
struct Declared {
    position: [Interval; 3],
    /// The object-space normal's components and length.
    normal: [Interval; 3],
    normal_length: Interval,
    /// `cos(normal_spread)`, where the spread is below 90°.
    spread_cosine: Option<f64>,
    /// The model-view's singular values.
    scale: Interval,
    /// The eye-space position's components and length.
    eye: [Interval; 3],
    eye_length: Interval,
}

impl Declared {
    fn new(ranges: &Ranges) -> Declared {
        let interval = |r: Option<[f64; 2]>, default: Interval| {
            r.map_or(default, |[lo, hi]| Interval { lo, hi })
        };
        let position = match ranges.position {
            Some([lo, hi]) => std::array::from_fn(|i| Interval {
                lo: lo[i],
                hi: hi[i],
            }),
            None => [FINITE; 3],
        };
        // "Unit" normals are unit to f32 rounding: 2⁻²⁰ relative either way.
        let normal_length = ranges.normal_length.map_or(
            Interval {
                lo: 0.0,
                hi: FINITE.hi,
            },
            |[lo, hi]| Interval {
                lo: lo * (1.0 - 1.0 / 1_048_576.0),
                hi: hi * (1.0 + 1.0 / 1_048_576.0),
            },
        );
        let n = normal_length.hi;
        let spread_cosine = ranges
            .normal_spread
            .filter(|&degrees| degrees < 90.0)
            .map(|degrees| crate::spec::cos_degrees(degrees) * (1.0 - 1e-12));
        let scale = interval(
            ranges.model_view_scale,
            Interval {
                lo: 0.0,
                hi: f64::INFINITY,
            },
        );
        let scale = Interval {
            lo: scale.lo * (1.0 - 1e-6),
            hi: scale.hi * (1.0 + 1e-6),
        };
        let eye_length = interval(
            ranges.eye_distance,
            Interval {
                lo: 0.0,
                hi: f64::INFINITY,
            },
        );
        let far = eye_length.hi.min(FINITE.hi);
        let mut eye = [Interval { lo: -far, hi: far }; 3];
        if let Some([near, deepest]) = ranges.eye_depth {
            eye[2] = Interval {
                lo: (-deepest).max(-far),
                hi: (-near).min(far),
            };
        }
        Declared {
            position,
            normal: [Interval { lo: -n, hi: n }; 3],
            normal_length,
            spread_cosine,
            scale,
            eye,
            eye_length,
        }
    }
}

/// The bounds of the nodes of a program being built, over a scene's
/// declared input ranges; see the module documentation.
#[derive(Debug)]
pub struct Analysis {
    declared: Declared,
    values: Vec<Range>,
}

impl Analysis {
    /// An analysis over `ranges`.
    pub fn new(ranges: &Ranges) -> Analysis {
        Analysis {
            declared: Declared::new(ranges),
            values: Vec::new(),
        }
    }

    /// Bounds every node up to `h`, in arena order.
    fn extend(&mut self, program: &ir::Builder, h: Handle) {
        while self.values.len() <= h.index() {
            let i = Handle::new(self.values.len());
            let range = self.eval(program, i);
            self.values.push(range);
        }
    }

    fn eval(&self, program: &ir::Builder, h: Handle) -> Range {
        let node = program.node(h);
        let d = &self.declared;
        let plain = |bound: Bound| Range {
            bound,
            length: None,
            origin: Origin::Other,
        };
        let zero = Interval::point(0.0);
        match node.expr {
            Expr::Input(Input::Position) => plain(Bound::Float(
                [d.position[0], d.position[1], d.position[2], zero],
                3,
            )),
            Expr::Input(Input::Normal) => Range {
                bound: Bound::Float([d.normal[0], d.normal[1], d.normal[2], zero], 3),
                length: Some(d.normal_length),
                origin: Origin::Other,
            },
            Expr::Input(Input::TexCoord) => plain(Bound::Float([FINITE, FINITE, zero, zero], 2)),
            Expr::Input(Input::Tangent) => plain(Bound::Float([FINITE; 4], 4)),
            Expr::Builtin(Builtin::FrontFacing) => plain(Bound::Bool(Truth::Either)),
            Expr::Uniform(u) => plain(self.uniform(u)),
            // Whatever texture the application binds is sampled (issue
            // 12): its texels are known only to be finite.
            Expr::Sample { .. } => plain(Bound::Float([FINITE; 4], 4)),
            Expr::TextureSize(_) => plain(Bound::Float([FINITE, FINITE, zero, zero], 2)),
            Expr::Varying(inner) => self.varying(&self.values[inner.index()]),
            ref expr => {
                let args: Vec<&Bound> = expr
                    .operands()
                    .iter()
                    .map(|o| &self.values[o.index()].bound)
                    .collect();
                let bound = super::apply(expr, node.ty, &args);
                self.refine(program, expr, node.ty, bound)
            }
        }
    }

    /// A uniform's entries: the transforms within the declared scale (the
    /// translation and the projection free), the parameters any finite value.
    fn uniform(&self, u: Uniform) -> Bound {
        let d = &self.declared;
        let zero = Interval::point(0.0);
        let linear = |s: f64| {
            let s = s.min(FINITE.hi);
            Interval { lo: -s, hi: s }
        };
        match u {
            Uniform::ModelView => {
                // |a_ij| ≤ the largest singular value; the last row is (0, 0, 0, 1).
                let a = linear(d.scale.hi);
                let mut m = [[a; 4]; 4];
                for (c, column) in m.iter_mut().enumerate() {
                    column[3] = if c == 3 { Interval::point(1.0) } else { zero };
                }
                m[3][..3].copy_from_slice(&[FINITE; 3]);
                Bound::Mat(m, 4, 4)
            }
            Uniform::NormalMatrix => {
                let a = linear(1.0 / d.scale.lo);
                let mut m = [[zero; 4]; 4];
                for column in m.iter_mut().take(3) {
                    column[..3].copy_from_slice(&[a; 3]);
                }
                Bound::Mat(m, 3, 3)
            }
            Uniform::Projection => Bound::Mat([[FINITE; 4]; 4], 4, 4),
            Uniform::Param { width, .. } => Bound::Float([FINITE; 4], width),
        }
    }

    /// A varying: the hull of the values it interpolates (widened for the
    /// barycentrics' rounding), and a length only where a declaration
    /// speaks of interpolated values.
    fn varying(&self, inner: &Range) -> Range {
        let d = &self.declared;
        let bound = match inner.bound {
            Bound::Float(parts, n) => Bound::Float(
                parts.map(|c| {
                    let slack = INTERPOLATION_SLACK * c.magnitude() + LENGTH_FLOOR;
                    Interval {
                        lo: c.lo - slack,
                        hi: c.hi + slack,
                    }
                }),
                n,
            ),
            other => other,
        };
        let length = match inner.origin {
            Origin::Eye => inner.length,
            Origin::Normal(c) => {
                // |N Σ λᵢ cᵢ nᵢ| ≥ c_min |n|_min cos θ / s_max, ≤ c_max |n|_max / s_min.
                let lo = match d.spread_cosine {
                    Some(cosine) => c.lo * d.normal_length.lo * cosine / d.scale.hi,
                    None => 0.0,
                };
                let hi = c.hi * d.normal_length.hi / d.scale.lo;
                Some(widen(Interval { lo, hi }, LENGTH_SLACK_F32))
            }
            Origin::Other => None,
        };
        Range {
            bound,
            length,
            origin: match inner.origin {
                Origin::Eye => Origin::Eye,
                _ => Origin::Other,
            },
        }
    }

    /// The length bound of node `h`: its own, within the one its
    /// components give (a scalar's is its magnitude).
    fn length_of_node(&self, h: Handle) -> Option<Interval> {
        let r = &self.values[h.index()];
        match r.bound {
            Bound::Float(parts, n) if n >= 2 => {
                let from_parts = length_of(&parts[..n as usize]);
                Some(r.length.map_or(from_parts, |l| intersect(l, from_parts)))
            }
            Bound::Float(parts, 1) => Some(super::abs(parts[0])),
            _ => None,
        }
    }

    /// The component bound `bound` of `expr`, with the length and origin
    /// rules applied, and the eye position's declarations.
    fn refine(&self, program: &ir::Builder, expr: &Expr, ty: Type, bound: Bound) -> Range {
        let d = &self.declared;
        let slack = if ty.is_half() {
            LENGTH_SLACK_F16
        } else {
            LENGTH_SLACK_F32
        };
        let value = |h: Handle| &self.values[h.index()];
        let is_vector = ty.width().is_some_and(|w| w >= 2) && ty.is_float();
        let mut range = Range {
            bound,
            length: None,
            origin: Origin::Other,
        };
        match *expr {
            Expr::Swizzle(h4, ref pattern) if pattern == &[0, 1, 2] && is_eye4(program, h4) => {
                // The eye-space position: the declarations hold there.
                if let Bound::Float(parts, n) = bound {
                    let mut out = parts;
                    for i in 0..3 {
                        out[i] = intersect(parts[i], d.eye[i]);
                    }
                    range.bound = Bound::Float(out, n);
                }
                range.length = Some(d.eye_length);
                range.origin = Origin::Eye;
            }
            Expr::Unary(Unary::Neg, x) if is_vector => {
                range.length = value(x).length;
                if let Origin::Normal(c) = value(x).origin {
                    range.origin = Origin::Normal(c);
                }
            }
            Expr::Convert(x, _) if is_vector => {
                // Rounding each component moves the direction a little, so
                // the value is no longer an exact multiple of N n.
                range.length = value(x).length.map(|l| widen(l, slack));
                if value(x).origin == Origin::Eye {
                    range.origin = Origin::Eye;
                }
            }
            Expr::Unary(Unary::Normalize, x) => self.normalized(&mut range, x, slack),
            Expr::Unary(Unary::Length, x) => {
                if let (Some(l), Bound::Float(parts, n)) = (self.length_of_node(x), bound) {
                    let mut out = parts;
                    out[0] = intersect(parts[0], widen(l, slack));
                    range.bound = Bound::Float(out, n);
                }
            }
            Expr::Column(m, k) => {
                // A column of the model-view (k < 3) or of the normal matrix
                // has the length of that matrix applied to a unit axis.
                range.length = match program.node(m).expr {
                    Expr::Uniform(Uniform::NormalMatrix) => Some(Interval {
                        lo: 1.0 / d.scale.hi,
                        hi: 1.0 / d.scale.lo,
                    }),
                    Expr::Uniform(Uniform::ModelView) if k < 3 => Some(d.scale),
                    _ => None,
                }
                .map(|l| widen(l, slack));
            }
            Expr::Binary(op, a, b) => {
                self.binary(program, &mut range, op, (a, b), is_vector, slack)
            }
            Expr::Select {
                condition,
                accept,
                reject,
            } => {
                // A condition that may differ from vertex to vertex can mix
                // the arms within one primitive (n at one vertex, −n at the
                // next): then no interpolation rule holds for the result.
                let uniform = program.stage(condition) != crate::ir::Stage::Vertex;
                self.selected(&mut range, condition, accept, reject, uniform)
            }
            _ => {}
        }
        range
    }

    /// `normalize(x)`: unit where `|x|` is proven positive, each
    /// component `xᵢ / |x|`, and the normal's origin rescaled.
    fn normalized(&self, range: &mut Range, x: Handle, slack: f64) {
        let Some(l) = self.length_of_node(x).filter(|l| l.lo > LENGTH_FLOOR) else {
            return;
        };
        let value = &self.values[x.index()];
        range.length = Some(widen(Interval::point(1.0), slack));
        // Each component is vᵢ / |v|, at most 1 in magnitude.
        if let (Bound::Float(parts, n), Bound::Float(v, _)) = (range.bound, value.bound) {
            let mut out = parts;
            let limit = 1.0 + slack;
            for i in 0..n as usize {
                let q = [
                    v[i].lo / l.lo,
                    v[i].lo / l.hi,
                    v[i].hi / l.lo,
                    v[i].hi / l.hi,
                ];
                let lo = q.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = q.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                let grow = |x: f64| slack * x.abs() + LENGTH_FLOOR;
                let derived = Interval {
                    lo: (lo - grow(lo)).max(-limit),
                    hi: (hi + grow(hi)).min(limit),
                };
                out[i] = if parts[i].is_any() {
                    derived
                } else {
                    intersect(parts[i], derived)
                };
            }
            range.bound = Bound::Float(out, n);
        }
        if let Origin::Normal(c) = value.origin {
            // c N n / |c N n| = (1 / |N n|) N n, and |N n| = |v| / c.
            range.origin = Origin::Normal(widen(
                Interval {
                    lo: c.lo / l.hi,
                    hi: c.hi / l.lo,
                },
                slack,
            ));
        }
    }

    /// The length and origin rules of a two-operand operation.
    fn binary(
        &self,
        program: &ir::Builder,
        range: &mut Range,
        op: Binary,
        (a, b): (Handle, Handle),
        is_vector: bool,
        slack: f64,
    ) {
        let d = &self.declared;
        let value = |h: Handle| &self.values[h.index()];
        let (ta, tb) = (program.node(a).ty, program.node(b).ty);
        match op {
            Binary::Mul
                if matches!(program.node(a).expr, Expr::Uniform(Uniform::NormalMatrix))
                    && matches!(program.node(b).expr, Expr::Input(Input::Normal)) =>
            {
                let n = d.normal_length;
                range.length = Some(widen(
                    Interval {
                        lo: n.lo / d.scale.hi,
                        hi: n.hi / d.scale.lo,
                    },
                    slack,
                ));
                range.origin = Origin::Normal(Interval::point(1.0));
            }
            Binary::Mul | Binary::Div if is_vector => {
                // A vector times or over a scalar.
                let (v, s) = if ta.width() == Some(1) {
                    (b, a)
                } else {
                    (a, b)
                };
                let scalar = match value(s).bound {
                    Bound::Float(p, 1) if s != v => Some(p[0]),
                    _ => None,
                };
                if let (Some(sv), Some(l)) = (scalar, self.length_of_node(v)) {
                    self.scaled(range, op, value(v).origin, sv, l, slack);
                }
            }
            Binary::Add | Binary::Sub if is_vector && ta == tb => {
                if let (Some(x), Some(y)) = (self.length_of_node(a), self.length_of_node(b)) {
                    let lo = (x.lo - y.hi).max(y.lo - x.hi).max(0.0);
                    range.length = Some(widen(
                        Interval {
                            lo,
                            hi: x.hi + y.hi,
                        },
                        slack,
                    ));
                }
            }
            Binary::Dot => {
                let by_lengths = if a == b {
                    self.length_of_node(a).map(|l| Interval {
                        lo: l.lo * l.lo,
                        hi: l.hi * l.hi,
                    })
                } else {
                    match (self.length_of_node(a), self.length_of_node(b)) {
                        (Some(x), Some(y)) => {
                            let m = x.hi * y.hi;
                            Some(Interval { lo: -m, hi: m })
                        }
                        _ => None,
                    }
                };
                if let (Some(l), Bound::Float(parts, n)) = (by_lengths, range.bound) {
                    let mut out = parts;
                    let grow = |x: f64| 4.0 * slack * x.abs() + LENGTH_FLOOR;
                    let l = Interval {
                        lo: l.lo - grow(l.lo),
                        hi: l.hi + grow(l.hi),
                    };
                    out[0] = intersect(parts[0], l);
                    range.bound = Bound::Float(out, n);
                }
            }
            _ => {}
        }
    }

    /// A vector of length `l` and origin `origin` times (or over) a scalar `s`.
    fn scaled(
        &self,
        range: &mut Range,
        op: Binary,
        origin: Origin,
        s: Interval,
        l: Interval,
        slack: f64,
    ) {
        let m = super::abs(s);
        let scaled = if op == Binary::Mul {
            Interval {
                lo: l.lo * m.lo,
                hi: l.hi * m.hi,
            }
        } else if m.lo > 0.0 {
            Interval {
                lo: l.lo / m.hi,
                hi: l.hi / m.lo,
            }
        } else {
            Interval {
                lo: 0.0,
                hi: f64::INFINITY,
            }
        };
        if !(scaled.lo.is_nan() || scaled.hi.is_nan()) {
            range.length = Some(widen(scaled, slack));
        }
        if let (Origin::Normal(c), true) = (origin, s.lo > 0.0) {
            let c = if op == Binary::Mul {
                Interval {
                    lo: c.lo * s.lo,
                    hi: c.hi * s.hi,
                }
            } else {
                Interval {
                    lo: c.lo / s.hi,
                    hi: c.hi / s.lo,
                }
            };
            if c.lo > 0.0 && c.hi.is_finite() {
                range.origin = Origin::Normal(widen(c, slack));
            }
        }
    }

    /// A select: its branch's rules where the condition is decided, else
    /// the hull of both.
    fn selected(
        &self,
        range: &mut Range,
        condition: Handle,
        accept: Handle,
        reject: Handle,
        uniform: bool,
    ) {
        let value = |h: Handle| &self.values[h.index()];
        let pick = match value(condition).bound {
            Bound::Bool(Truth::True) => Some(value(accept)),
            Bound::Bool(Truth::False) => Some(value(reject)),
            _ => None,
        };
        if let Some(r) = pick {
            range.length = r.length;
            range.origin = r.origin;
            return;
        }
        let (x, y) = (value(accept), value(reject));
        range.length = match (x.length, y.length) {
            (Some(p), Some(q)) => Some(p.hull(q)),
            _ => None,
        };
        range.origin = match (x.origin, y.origin) {
            (Origin::Eye, Origin::Eye) => Origin::Eye,
            (Origin::Normal(p), Origin::Normal(q)) if uniform => Origin::Normal(p.hull(q)),
            _ => Origin::Other,
        };
    }
}

impl crate::opt::Facts for Analysis {
    fn interval(&mut self, program: &ir::Builder, h: Handle) -> Option<Vec<(f64, f64)>> {
        self.extend(program, h);
        match self.values[h.index()].bound {
            Bound::Float(parts, n) => {
                let parts = &parts[..n as usize];
                if parts
                    .iter()
                    .any(|c| c.lo.is_nan() || c.hi.is_nan() || c.is_any())
                {
                    return None;
                }
                Some(parts.iter().map(|c| (c.lo, c.hi)).collect())
            }
            _ => None,
        }
    }
}

/// Whether `h` is `MV · (p, 1)`, the eye-space position's `vec4`.
fn is_eye4(program: &ir::Builder, h: Handle) -> bool {
    let Expr::Binary(Binary::Mul, m, c) = program.node(h).expr else {
        return false;
    };
    if !matches!(program.node(m).expr, Expr::Uniform(Uniform::ModelView)) {
        return false;
    }
    let Expr::Compose(ref parts) = program.node(c).expr else {
        return false;
    };
    matches!(parts.as_slice(), &[p, one]
        if matches!(program.node(p).expr, Expr::Input(Input::Position))
            && matches!(program.node(one).expr, Expr::Const(k) if k.is_all(1.0)))
}

/// `|v|` from a box of components: from the least to the greatest
/// magnitudes (a component whose interval holds 0 contributes 0 below).
fn length_of(parts: &[Interval]) -> Interval {
    let mut lo = 0.0;
    let mut hi = 0.0;
    for c in parts {
        let m = super::abs(*c);
        lo += m.lo * m.lo;
        hi += m.hi * m.hi;
    }
    widen(
        Interval {
            lo: lo.sqrt(),
            hi: hi.sqrt(),
        },
        LENGTH_SLACK_F32,
    )
}

/// `x` widened by `relative` of itself, and by [`LENGTH_FLOOR`], never below 0.
fn widen(x: Interval, relative: f64) -> Interval {
    Interval {
        lo: (x.lo * (1.0 - relative) - LENGTH_FLOOR).max(0.0),
        hi: x.hi * (1.0 + relative) + LENGTH_FLOOR,
    }
}

/// The values in both intervals (the first where they do not meet: the
/// declared and the derived bound then disagree only by rounding slack).
fn intersect(a: Interval, b: Interval) -> Interval {
    let lo = a.lo.max(b.lo);
    let hi = a.hi.min(b.hi);
    if lo <= hi { Interval { lo, hi } } else { a }
}
