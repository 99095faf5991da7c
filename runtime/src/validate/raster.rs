//! Triangle rasterization as the check predicts it: each triangle's pixel
//! corners, the pixel centres it covers with their exact barycentrics, and
//! the interpolated varyings' values and bounds, with the rasterizer's own
//! error ([`interpolation_error`]).

use crate::Size;
use lightc::interp::Value;
use lightc::interp::bounds::{self, Bound, Interval};

/// The rasterizer's interpolation error, in units of 2⁻²⁴ times the
/// attribute plane's magnitude over the target (see [`interpolation_error`]).
/// Measured at 2.66 on lavapipe and llvmpipe; this allows three times that.
pub const INTERPOLATION_ULPS: f64 = 8.0;

/// The centre of pixel `(x, y)` in normalised device coordinates (y up).
pub(super) fn pixel_ndc(x: f64, y: f64, size: Size) -> (f64, f64) {
    (
        2.0 * x / f64::from(size.width) - 1.0,
        1.0 - 2.0 * y / f64::from(size.height),
    )
}

/// A triangle's three pixel corners inside its tile, varied with `t`.
/// `front` triangles wind counter-clockwise in NDC (y up), which is
/// clockwise in window coordinates (y down).
pub(super) fn triangle_corners(t: usize, front: bool, tx: u32, ty: u32) -> [(i64, i64); 3] {
    let shapes: [[(i64, i64); 3]; 4] = [
        [(1, 1), (2, 14), (14, 5)],
        [(0, 0), (15, 2), (5, 15)],
        [(3, 2), (1, 13), (13, 15)],
        [(14, 1), (2, 3), (9, 14)],
    ];
    let [a, b, c] = shapes[(t / 2) % shapes.len()];
    let at = |(x, y): (i64, i64)| (i64::from(tx) + x, i64::from(ty) + y);
    let (a, b, c) = (at(a), at(b), at(c));
    // Window-space signed area: negative is counter-clockwise in NDC.
    let area = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
    if (area < 0) == front {
        [a, b, c]
    } else {
        [a, c, b]
    }
}

/// Whether a vertex's clip position, as a GPU may compute it, lands within
/// 2⁻¹⁰ pixel of its corner, so that snapping to any subpixel grid of at
/// least 8 bits (rounding to nearest) puts it exactly there.
pub(super) fn on_corner(clip: &Bound, corner: (i64, i64), size: Size) -> bool {
    let (c, _) = clip.float();
    if !(c[3].lo == 1.0 && c[3].hi == 1.0) {
        return false;
    }
    let (w, h) = (f64::from(size.width), f64::from(size.height));
    let margin = 1.0 / 1024.0;
    let x_ok = [c[0].lo, c[0].hi]
        .iter()
        .all(|&x| ((x + 1.0) * w / 2.0 - corner.0 as f64).abs() < margin);
    let y_ok = [c[1].lo, c[1].hi]
        .iter()
        .all(|&y| ((1.0 - y) * h / 2.0 - corner.1 as f64).abs() < margin);
    x_ok && y_ok
}

/// The exact barycentrics of pixel `(x, y)`'s centre, inside the triangle
/// or not (a helper fragment of a quad, whose attributes a GPU
/// extrapolates from the same plane).
pub(super) fn barycentrics_at(corners: [(i64, i64); 3], (x, y): (i64, i64)) -> [f64; 3] {
    let v = corners.map(|(x, y)| (2 * x, 2 * y));
    let edge = |a: (i64, i64), b: (i64, i64), p: (i64, i64)| {
        (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)
    };
    let area = edge(v[0], v[1], v[2]);
    let p = (2 * x + 1, 2 * y + 1);
    [
        edge(v[1], v[2], p),
        edge(v[2], v[0], p),
        edge(v[0], v[1], p),
    ]
    .map(|k| k as f64 / area as f64)
}

/// Every pixel whose centre lies in the closed triangle, with its exact
/// barycentrics and whether it is on an edge.
pub(super) fn covered_pixels(corners: [(i64, i64); 3]) -> Vec<((u32, u32), [f64; 3], bool)> {
    // Doubled coordinates, so that pixel centres are integers and the
    // edge functions are exact.
    let v = corners.map(|(x, y)| (2 * x, 2 * y));
    let edge = |a: (i64, i64), b: (i64, i64), p: (i64, i64)| {
        (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)
    };
    let area = edge(v[0], v[1], v[2]);
    let (x0, x1) = (
        corners.iter().map(|c| c.0).min().unwrap_or(0),
        corners.iter().map(|c| c.0).max().unwrap_or(0),
    );
    let (y0, y1) = (
        corners.iter().map(|c| c.1).min().unwrap_or(0),
        corners.iter().map(|c| c.1).max().unwrap_or(0),
    );
    let mut out = Vec::new();
    for y in y0..y1 {
        for x in x0..x1 {
            let p = (2 * x + 1, 2 * y + 1);
            let e = [
                edge(v[1], v[2], p),
                edge(v[2], v[0], p),
                edge(v[0], v[1], p),
            ];
            let inside = e.iter().all(|&k| if area > 0 { k >= 0 } else { k <= 0 });
            if inside {
                let b = e.map(|k| k as f64 / area as f64);
                out.push(((x as u32, y as u32), b, e.contains(&0)));
            }
        }
    }
    out
}

/// The rasterizer's error bound for one interpolated component.
///
/// A plane-equation rasterizer (llvmpipe's, and many GPUs') sets up
/// `∂a/∂x = (Δa₁ Δy₂ − Δa₂ Δy₁) / A` (and `∂a/∂y` alike) from the vertex
/// differences, then evaluates `a₀ + x ∂a/∂x + y ∂a/∂y` from the window
/// origin. Each step rounds, so the error is bounded, Higham-style, by the
/// same sums taken without cancellation:
///
/// - the gradients' terms, `G = (|Δa₁ Δy₂| + |Δa₂ Δy₁| + |Δa₂ Δx₁| + |Δa₁ Δx₂|) / |A|`,
///   carried across the target: `T · G`;
/// - the differences `Δaᵢ` themselves, each off by up to one rounding of
///   `max|vᵢ|`, carried by `(|Δx| + |Δy|) / |A|` across the target:
///   `max|vᵢ| · T · S` with `S = (|Δx₁| + |Δx₂| + |Δy₁| + |Δy₂|) / |A|`;
/// - the values: `max|vᵢ|`.
///
/// The bound is `INTERPOLATION_ULPS · 2⁻²⁴ · (max|vᵢ| (1 + T S) + T G)`,
/// plus `(1 + 2T) 2⁻¹²⁶` for flushed subnormal plane coefficients, with T
/// the target's larger side. The Vulkan spec leaves interpolation
/// precision unspecified; the shape is this derivation, the constant
/// covers the handful of roundings in it (`docs/tolerances.md`).
pub fn interpolation_error(values: [f64; 3], corners: [(i64, i64); 3], size: Size) -> f64 {
    let [(x0, y0), (x1, y1), (x2, y2)] = corners.map(|(x, y)| (x as f64, y as f64));
    let (dx1, dy1, dx2, dy2) = (x1 - x0, y1 - y0, x2 - x0, y2 - y0);
    let area = (dx1 * dy2 - dy1 * dx2).abs();
    let [v0, v1, v2] = values;
    let (da1, da2) = ((v1 - v0).abs(), (v2 - v0).abs());
    let gradient_terms =
        (da1 * dy2.abs() + da2 * dy1.abs() + da2 * dx1.abs() + da1 * dx2.abs()) / area;
    let spread = (dx1.abs() + dx2.abs() + dy1.abs() + dy2.abs()) / area;
    let magnitude = v0.abs().max(v1.abs()).max(v2.abs());
    let t = f64::from(size.width.max(size.height));
    // The plane's coefficients may be subnormal and flushed, like any
    // value on a GPU: that is up to 2⁻¹²⁶ in each of a₀, ∂a/∂x and ∂a/∂y.
    let flush = bounds::MIN_NORMAL * (1.0 + 2.0 * t);
    INTERPOLATION_ULPS
        * bounds::UNIT_ROUNDOFF
        * (magnitude * (1.0 + t * spread) + t * gradient_terms)
        + flush
}

/// One varying at a fragment: the interpreter's value (the exact
/// interpolation of the vertices' values, rounded) and its bound.
pub(super) fn interpolate(
    per_vertex: &[(Value<f32>, Bound); 3],
    corners: [(i64, i64); 3],
    b: [f64; 3],
    size: Size,
) -> (Value<f32>, Bound) {
    let (v, n) = match per_vertex[0].0 {
        Value::Float(_, n) => (
            [
                per_vertex[0].0.float().0,
                per_vertex[1].0.float().0,
                per_vertex[2].0.float().0,
            ],
            n,
        ),
        ref other => unreachable!("varyings are floats, found {other:?}"),
    };
    let bounds = [
        per_vertex[0].1.float().0,
        per_vertex[1].1.float().0,
        per_vertex[2].1.float().0,
    ];
    let mut value = [0f32; 4];
    let mut bound = [Interval::point(0.0); 4];
    for c in 0..n as usize {
        let exact: f64 = (0..3).map(|i| b[i] * f64::from(v[i][c])).sum();
        value[c] = exact as f32;
        let lo: f64 = (0..3).map(|i| b[i] * bounds[i][c].lo).sum();
        let hi: f64 = (0..3).map(|i| b[i] * bounds[i][c].hi).sum();
        if !(lo.is_finite() && hi.is_finite()) {
            bound[c] = Interval::ANY;
            continue;
        }
        // The plane through the interval ends bounds the one through any
        // values inside them; take the larger error of the two, plus the
        // interval's own width for the gradient's share.
        let radius = (0..3)
            .map(|i| bounds[i][c].hi - bounds[i][c].lo)
            .fold(0.0, f64::max);
        let e_lo = interpolation_error([0, 1, 2].map(|i| bounds[i][c].lo), corners, size);
        let e_hi = interpolation_error([0, 1, 2].map(|i| bounds[i][c].hi), corners, size);
        let f64_slack = 1e-15 * (lo.abs() + hi.abs());
        let e = e_lo.max(e_hi) + INTERPOLATION_ULPS * bounds::UNIT_ROUNDOFF * radius + f64_slack;
        bound[c] = Interval::rounded(lo - e, hi + e);
    }
    (Value::Float(value, n), Bound::Float(bound, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_corners_wind_as_asked() {
        for t in 0..8 {
            for front in [true, false] {
                let [a, b, c] = triangle_corners(t, front, 16, 0);
                let area = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
                assert_eq!(area < 0, front);
            }
        }
    }

    #[test]
    fn barycentrics_outside_extrapolate_the_plane() {
        let corners = [(0, 0), (0, 8), (8, 0)];
        for (pixel, b, _) in covered_pixels(corners) {
            let (x, y) = (i64::from(pixel.0), i64::from(pixel.1));
            assert_eq!(barycentrics_at(corners, (x, y)), b);
        }
        let b = barycentrics_at(corners, (9, 9));
        assert!(b.iter().any(|&x| x < 0.0));
        assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn barycentrics_are_exact_and_sum_to_one() {
        let pixels = covered_pixels([(0, 0), (0, 8), (8, 0)]);
        assert!(pixels.len() > 20);
        for (_, b, _) in pixels {
            assert!(b.iter().all(|&x| x >= 0.0));
            assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        }
    }
}
