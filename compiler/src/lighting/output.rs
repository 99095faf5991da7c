//! The output colour encoding (`output: Srgb`): the final colour's RGB
//! encoded with the sRGB OETF, for a UNORM framebuffer shown as sRGB.

use super::Lighting;
use crate::ir::{Binary, Handle};

impl Lighting<'_> {
    /// `color` with each of r, g, b encoded as sRGB (IEC 61966-2-1):
    /// `12.92 c` up to `c = 0.0031308`, else `1.055 c^(1/2.4) − 0.055`;
    /// alpha unchanged. `c` is in [0, 1] (the lit colour is clamped, and
    /// fog and the environment keep it there). The power reads
    /// `max(c, 0.0031308)`, which the linear piece's select makes no
    /// difference to, so that it never sees 0.
    pub(super) fn srgb_encoded(&mut self, color: Handle) -> Handle {
        let b = &mut self.b;
        let knee = b.scalar(0.003_130_8);
        let slope = b.scalar(12.92);
        let exponent = b.scalar(1.0 / 2.4);
        let scale = b.scalar(1.055);
        let offset = b.scalar(0.055);
        let mut parts = Vec::with_capacity(4);
        for k in 0..3u8 {
            let c = b.swizzle(color, &[k]);
            let linear = b.mul(c, slope);
            let above = b.binary(Binary::Max, c, knee);
            let power = b.binary(Binary::Pow, above, exponent);
            let curve = b.mul(power, scale);
            let curve = b.sub(curve, offset);
            let low = b.binary(Binary::LessEqual, c, knee);
            parts.push(b.select(low, linear, curve));
        }
        parts.push(b.swizzle(color, &[3]));
        b.compose(&parts)
    }
}
