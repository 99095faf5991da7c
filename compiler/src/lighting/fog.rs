//! GL's fog on the lit colour (2.1 §3.10): linear, exponential and
//! squared exponential.

use super::Lighting;
use super::guarded::normalize_parts;
use crate::ir::{Binary, Handle, Unary};
use crate::spec::{Fog, FogMode};

impl Lighting<'_> {
    /// GL's fog (2.1 §3.10) on a lit colour: `C′ = f·C + (1 − f)·C_f` on
    /// rgb, computed as `C_f + f·(C − C_f)`, alpha unchanged, with `f`
    /// clamped to [0, 1] from the eye-space distance `c = |eye|` (GL allows
    /// `|z_e|` instead; this is the exact distance). `c` is capped at
    /// f32's largest finite value, so that `c · k` is never `∞ · 0`.
    pub(super) fn fog(&mut self, fog: &Fog, eye: Handle, color: Handle) -> Handle {
        // Density 0 makes exponential fog f = 1: no fog at all.
        if fog.mode != FogMode::Linear && fog.density == 0.0 {
            return color;
        }
        let b = &mut self.b;
        let c = normalize_parts(b, eye, self.fast).length;
        let largest = b.scalar(f64::from(f32::MAX));
        let c = b.binary(Binary::Min, c, largest);
        let f = match fog.mode {
            FogMode::Linear => {
                // (end − c) / (end − start), by the reciprocal.
                let end = b.scalar(fog.end);
                let k = b.scalar(1.0 / (fog.end - fog.start));
                let left = b.sub(end, c);
                b.mul(left, k)
            }
            FogMode::Exp => {
                // exp(−d c) = 2^(c · (−d log₂e)).
                let k = b.scalar(-fog.density * std::f64::consts::LOG2_E);
                let x = b.mul(c, k);
                b.unary(Unary::Exp2, x)
            }
            FogMode::Exp2 => {
                // exp(−(d c)²) = 2^((d c)² · (−log₂e)).
                let d = b.scalar(fog.density);
                let t = b.mul(c, d);
                let t2 = b.mul(t, t);
                let k = b.scalar(-std::f64::consts::LOG2_E);
                let x = b.mul(t2, k);
                b.unary(Unary::Exp2, x)
            }
        };
        let f = b.clamp(f, 0.0, 1.0);
        // GL clamps the fog colour to [0, 1] when it is given.
        let fog_rgb = b.vec3(std::array::from_fn(|k| fog.color[k].clamp(0.0, 1.0)));
        let rgb = b.swizzle(color, &[0, 1, 2]);
        let alpha = b.swizzle(color, &[3]);
        let towards = b.sub(rgb, fog_rgb);
        let fogged = b.mul(towards, f);
        let out = b.add(fog_rgb, fogged);
        b.compose(&[out, alpha])
    }
}
