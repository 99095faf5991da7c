//! Environment mapping: the mirror reflection, the cube map sampled in
//! its direction, and the sample added to the lit colour.

use super::Lighting;
use super::guarded::normalize;
use crate::ir::{Binary, Expr, Handle};

impl Lighting<'_> {
    /// The environment's texel in the mirror direction at eye-space point
    /// `eye` with shading normal `n`: `R = I − 2(I·N)N` with `I` the unit
    /// eye-to-surface direction and `N` the unit normal (the sign of `N`
    /// does not change `R`, so either face's normal gives it), the cube
    /// sampled in direction `R` under its sampler (the GPU selects the
    /// face, Vulkan's table).
    pub(super) fn reflected(&mut self, eye: Handle, n: Handle, texture: u16) -> Handle {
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
        b.push(Expr::Sample { texture, coord: r })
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
