//! The lighting models as BRDFs, in f64, and the physical properties the
//! lecture asks of a BRDF: non-negative, reciprocal, energy-conserving.
//!
//! GL's equation is not written as a BRDF. Reading it as one: a light of
//! colour `E` (irradiance at normal incidence, GL's `d_cli`/`s_cli`) adds
//! `E (n·l) π f(l, v)` to the colour, so each model's BRDF is its per-light
//! term divided by `π (n·l)`:
//!
//! | model | per-light term (no ambient) | BRDF `f(l, v)` |
//! |---|---|---|
//! | `Lambert` | `d (n·l)` | `d / π` |
//! | `BlinnPhong` (GL) | `d (n·l) + s (n·h)^m` | `d / π + s (n·h)^m / (π (n·l))` |
//! | `Phong` | `d (n·l) + s (r·v)^m` | `d / π + s (r·v)^m / (π (n·l))` |
//! | `NormalizedBlinnPhong` | `(n·l) (d + s π N(m) (n·h)^m)` | `d / π + s N(m) (n·h)^m` |
//!
//! GL's specular term is not weighted by `n·l`, so its BRDF has `1 / (n·l)`
//! in it: it is not reciprocal (`l` and `v` play different parts), and it
//! reflects more energy than arrives (at `m = 0` the lobe's albedo is `2s`).
//! `NormalizedBlinnPhong` is reciprocal (`h` is symmetric in `l` and `v`)
//! and uses the normalisation [`normalization`], chosen so that its lobe's
//! directional albedo is exactly 1 at normal incidence, its maximum; the
//! common `(m + 8) / (8π)` overshoots that by up to 6.7% (at `m ≈ 16`).

use std::f64::consts::PI;

/// A BRDF's colour-independent shape: diffuse and specular weights `d`, `s`
/// (one channel) and the exponent `m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lobe {
    /// The diffuse reflectance `d`.
    pub diffuse: f64,
    /// The specular reflectance `s`.
    pub specular: f64,
    /// The exponent `m` (GL's shininess), in [0, 128].
    pub shininess: f64,
}

/// The lighting models, as BRDFs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Brdf {
    /// `d / π`.
    Lambert,
    /// GL's Blinn-Phong: `d / π + s (n·h)^m / (π (n·l))`.
    BlinnPhong,
    /// Phong: `d / π + s (r·v)^m / (π (n·l))`, `r = reflect(−l, n)`.
    Phong,
    /// `d / π + s N(m) (n·h)^m`.
    NormalizedBlinnPhong,
}

impl Brdf {
    /// Every model, for tables.
    pub const ALL: [Brdf; 4] = [
        Brdf::Lambert,
        Brdf::BlinnPhong,
        Brdf::Phong,
        Brdf::NormalizedBlinnPhong,
    ];

    /// `f(l, v)` for unit `l`, `v` above the surface `n = (0, 0, 1)`;
    /// 0 when either is at or below the horizon.
    pub fn eval(self, lobe: Lobe, l: [f64; 3], v: [f64; 3]) -> f64 {
        let (nl, nv) = (l[2], v[2]);
        if nl <= 0.0 || nv <= 0.0 {
            return 0.0;
        }
        let diffuse = lobe.diffuse / PI;
        let pow = |x: f64| {
            if lobe.shininess == 0.0 {
                1.0
            } else {
                x.max(0.0).powf(lobe.shininess)
            }
        };
        let half = || {
            let h = [l[0] + v[0], l[1] + v[1], l[2] + v[2]];
            let len = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
            h[2] / len
        };
        match self {
            Brdf::Lambert => diffuse,
            Brdf::BlinnPhong => diffuse + lobe.specular * pow(half()) / (PI * nl),
            Brdf::Phong => {
                // r = reflect(−l, n) = 2 (n·l) n − l
                let r = [-l[0], -l[1], 2.0 * nl - l[2]];
                let rv = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
                diffuse + lobe.specular * pow(rv) / (PI * nl)
            }
            Brdf::NormalizedBlinnPhong => {
                diffuse + lobe.specular * normalization(lobe.shininess) * pow(half())
            }
        }
    }
}

/// `N(m)`, the factor that makes `∫ N (n·h)^m (n·l) dω_l = 1` for `v = n`.
///
/// With `v = n`, `n·h = cos(θ/2)` and the integral is `8π N I(m)` with
/// `I(m) = ∫_{1/√2}^{1} c^{m+1} (2c² − 1) dc`
/// `= 2/(m+4) − 1/(m+2) − 2·2^{−(m+4)/2}/(m+4) + 2^{−(m+2)/2}/(m+2)`,
/// so `N(m) = 1 / (8π I(m))`: `1/π` at `m = 0`, about `(m+2)(m+4)/(8πm)`
/// for large `m`. Normal incidence is where the lobe's albedo peaks (the
/// property tests check every other angle by quadrature).
pub fn normalization(m: f64) -> f64 {
    let a = 2.0 / (m + 4.0) - 1.0 / (m + 2.0);
    let b = 2.0 * (-(m + 4.0) / 2.0).exp2() / (m + 4.0) - (-(m + 2.0) / 2.0).exp2() / (m + 2.0);
    1.0 / (8.0 * PI * (a - b))
}

/// The unit vector at polar angle `theta` from `n` and azimuth `phi`.
pub fn direction(theta: f64, phi: f64) -> [f64; 3] {
    [
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    ]
}

/// Gauss–Legendre nodes and weights on [0, 1], by Newton's iteration on
/// the Legendre recurrence.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut derivative = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            derivative = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let step = p1 / derivative;
            x -= step;
            if step.abs() < 1e-15 {
                break;
            }
        }
        let weight = 2.0 / ((1.0 - x * x) * derivative * derivative);
        out.push(((1.0 - x) / 2.0, weight / 2.0));
    }
    out
}

/// The directional albedo `∫ f(l, v) (n·l) dω_l` for `v` at polar angle
/// `theta_v`, by a product rule: Gauss–Legendre in `cos θ_l` (`n` nodes)
/// and the trapezoid rule in `φ` (`2n` nodes, spectrally accurate for a
/// periodic integrand). Returns the value and an error estimate: the
/// difference from the same rule at half the nodes.
pub fn albedo(brdf: Brdf, lobe: Lobe, theta_v: f64, n: usize) -> (f64, f64) {
    let rule = |n: usize| {
        let v = direction(theta_v, 0.0);
        let nodes = gauss_legendre(n);
        let phis = 2 * n;
        let mut sum = 0.0;
        for &(mu, w) in &nodes {
            let theta = mu.acos();
            for j in 0..phis {
                let phi = 2.0 * PI * j as f64 / phis as f64;
                let l = direction(theta, phi);
                // dω = d(cos θ) dφ; the cos θ weight is n·l = mu.
                sum += w * (2.0 * PI / phis as f64) * brdf.eval(lobe, l, v) * mu;
            }
        }
        sum
    };
    let fine = rule(n);
    let coarse = rule(n / 2);
    (fine, (fine - coarse).abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalization_is_one_over_pi_at_zero_and_matches_quadrature() {
        assert!((normalization(0.0) - 1.0 / PI).abs() < 1e-15);
        for m in [1.0, 8.0, 32.0, 128.0] {
            let lobe = Lobe {
                diffuse: 0.0,
                specular: 1.0,
                shininess: m,
            };
            let (a, err) = albedo(Brdf::NormalizedBlinnPhong, lobe, 0.0, 256);
            assert!(
                (a - 1.0).abs() <= err.max(1e-9) * 10.0,
                "m = {m}: albedo {a} ± {err}"
            );
        }
    }

    #[test]
    fn lambert_albedo_is_its_reflectance() {
        let lobe = Lobe {
            diffuse: 0.7,
            specular: 0.0,
            shininess: 0.0,
        };
        let (a, _) = albedo(Brdf::Lambert, lobe, 0.8, 64);
        assert!((a - 0.7).abs() < 1e-12, "{a}");
    }
}
