//! The sRGB transfer functions of IEC 61966-2-1 (the Khronos Data Format
//! Specification's "sRGB EOTF" and its inverse), in f64.

/// The sRGB-encoded value `c` in [0, 1] as a linear value:
/// `c / 12.92` up to `0.04045`, else `((c + 0.055) / 1.055)^2.4`.
pub fn decode(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The linear value `l` in [0, 1] encoded as sRGB:
/// `12.92 l` up to `0.0031308`, else `1.055 l^(1/2.4) − 0.055`.
pub fn encode(l: f64) -> f64 {
    if l <= 0.003_130_8 {
        12.92 * l
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    }
}

/// [`decode`] of every 8-bit value `k / 255`, exact in f64.
pub fn decode8(k: u8) -> f64 {
    decode(f64::from(k) / 255.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_two_pieces_meet_and_invert() {
        assert_eq!(decode(0.0), 0.0);
        assert!((decode(1.0) - 1.0).abs() < 1e-15);
        // The linear segment and the power meet (to the standard's rounding).
        let below = 0.04045 / 12.92;
        let above = ((0.04045f64 + 0.055) / 1.055).powf(2.4);
        assert!((below - above).abs() < 1e-7);
        for k in 0..=255u8 {
            let c = f64::from(k) / 255.0;
            assert!((encode(decode(c)) - c).abs() < 1e-12, "{k}");
        }
        // Known values: sRGB 0.5 is about 21.4 % linear.
        assert!((decode(0.5) - 0.214_041_140_5).abs() < 1e-9);
    }
}
