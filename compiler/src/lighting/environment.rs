//! Environment mapping: the mirror reflection, Vulkan's cube-map face
//! selection in IR (`cube_centre`), and the reflected texel added to the
//! lit colour.

use super::Lighting;
use super::guarded::normalize;
use crate::ir::{Binary, Const, Expr, Handle, Unary};
use crate::opt::Builder;

impl Lighting<'_> {
    /// The environment's texel in the mirror direction at eye-space point
    /// `eye` with shading normal `n`: `R = I − 2(I·N)N` with `I` the unit
    /// eye-to-surface direction and `N` the unit normal (the sign of `N`
    /// does not change `R`, so either face's normal gives it), sampled at
    /// the centre of the texel Vulkan's face selection picks for `R`.
    pub(super) fn reflected(
        &mut self,
        eye: Handle,
        n: Handle,
        (texture, size): (u16, u32),
    ) -> Handle {
        let fast = self.fast;
        let b = &mut self.b;
        // The Approximate tier does not renormalise the interpolated normal.
        let n = if self.approximate {
            normalize(b, n, fast)
        } else {
            n
        };
        let i = normalize(b, eye, fast);
        let i_dot_n = b.binary(Binary::Dot, i, n);
        let two = b.scalar(2.0);
        let twice = b.mul(two, i_dot_n);
        let along = b.mul(twice, n);
        let r = b.sub(i, along);
        let d = cube_centre(b, r, size);
        b.push(Expr::Sample { texture, coord: d })
    }

    /// `C′ = clamp(C + ρ ⊙ E, 0, 1)` on rgb, alpha unchanged: the
    /// reflectivity `ρ` times the environment texel `E`, added to the lit
    /// (already clamped) colour `C`, and clamped again.
    pub(super) fn add_environment(&mut self, lit: Handle, environment: Handle) -> Handle {
        let rho = self.scene.textures.reflectivity;
        let b = &mut self.b;
        let rho = b.vec3([rho[0], rho[1], rho[2]]);
        let e = b.swizzle(environment, &[0, 1, 2]);
        let term = b.mul(rho, e);
        let rgb = b.swizzle(lit, &[0, 1, 2]);
        let sum = b.add(rgb, term);
        let rgb = b.clamp(sum, 0.0, 1.0);
        let alpha = b.swizzle(lit, &[3]);
        b.compose(&[rgb, alpha])
    }
}

/// The direction of the centre of the texel that Vulkan's face selection
/// (`ir::cube_face`) picks for `r` on a cube of `size`² texels per face.
///
/// The major axis is the largest `|r_k|`, ties to `z`, then `y`; `sc`,
/// `tc` and `ma` come from the spec's table, `s = ½(sc/|ma| + 1)` and
/// likewise `t`. The texel is `k = clamp(⌊(s, t) · size⌋, 0, size − 1)`,
/// its centre in face coordinates `c = (k + ½) · (2 / size) − 1` (exact:
/// `size` is a power of two), and the result is the face's basis at `c`:
/// for `+x`, `(1, −c_t, −c_s)`, and so on by the table. Its major
/// component is `±1` and the others are at most `1 − 1/size`, so the
/// GPU's own face selection picks the same face, and its `(s, t)` are the
/// texel centre: half a texel from every edge.
fn cube_centre(b: &mut Builder, r: Handle, size: u32) -> Handle {
    let [x, y, z] = [0u8, 1, 2].map(|k| b.swizzle(r, &[k]));
    let neg_r = b.unary(Unary::Neg, r);
    let [nx, ny, nz] = [0u8, 1, 2].map(|k| b.swizzle(neg_r, &[k]));
    let [ax, ay, az] = [x, y, z].map(|c| b.unary(Unary::Abs, c));
    let xy = b.binary(Binary::Max, ax, ay);
    let z_major = b.binary(Binary::GreaterEqual, az, xy);
    let y_major = b.binary(Binary::GreaterEqual, ay, ax);
    let ma = {
        let yx = b.select(y_major, y, x);
        b.select(z_major, z, yx)
    };
    let zero = b.scalar(0.0);
    let positive = b.binary(Binary::GreaterEqual, ma, zero);
    // Picks among the six faces' values, `[+x, −x, +y, −y, +z, −z]`.
    let by_face = |b: &mut Builder, v: [Handle; 6]| {
        let xs = b.select(positive, v[0], v[1]);
        let ys = b.select(positive, v[2], v[3]);
        let zs = b.select(positive, v[4], v[5]);
        let yx = b.select(y_major, ys, xs);
        b.select(z_major, zs, yx)
    };
    let sc = by_face(b, [nz, z, x, x, x, nx]);
    let tc = by_face(b, [ny, ny, z, nz, ny, ny]);
    let st = b.compose(&[sc, tc]);
    // |ma| is 0 only for r = 0 (a fragment at the eye, where I and so R
    // are 0): there the floor makes s = t = ½, the centre of the +z face,
    // where 0 / 0 would be NaN (`tests/in/fuzz/environment_at_the_eye_nan.ron`).
    let m = b.unary(Unary::Abs, ma);
    let least = b.scalar(f64::from(f32::MIN_POSITIVE));
    let m = b.binary(Binary::Max, m, least);
    let m = b.splat(m, 2);
    let q = b.binary(Binary::Div, st, m);
    let one = b.push(Expr::Const(Const::vector([1.0, 1.0, 0.0, 0.0], 2)));
    let q1 = b.add(q, one);
    let half = b.push(Expr::Const(Const::vector([0.5, 0.5, 0.0, 0.0], 2)));
    let st = b.mul(q1, half);
    let n = f64::from(size);
    let scale = b.push(Expr::Const(Const::vector([n, n, 0.0, 0.0], 2)));
    let scaled = b.mul(st, scale);
    let k = b.unary(Unary::Floor, scaled);
    let k = b.clamp(k, 0.0, n - 1.0);
    let half = b.push(Expr::Const(Const::vector([0.5, 0.5, 0.0, 0.0], 2)));
    let centre = b.add(k, half);
    let step = b.push(Expr::Const(Const::vector([2.0 / n, 2.0 / n, 0.0, 0.0], 2)));
    let c = b.mul(centre, step);
    let c = b.sub(c, one);
    let cs = b.swizzle(c, &[0]);
    let ct = b.swizzle(c, &[1]);
    let ncs = b.unary(Unary::Neg, cs);
    let nct = b.unary(Unary::Neg, ct);
    let p1 = b.scalar(1.0);
    let m1 = b.scalar(-1.0);
    let faces = [
        [p1, nct, ncs],
        [m1, nct, cs],
        [cs, p1, ct],
        [cs, m1, nct],
        [cs, nct, p1],
        [ncs, nct, m1],
    ]
    .map(|v| b.compose(&v));
    by_face(b, faces)
}
