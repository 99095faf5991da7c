//! Each light's share of the colour: the vector to it, its attenuation and
//! spot factor, and the per-light terms `shade` sums.

use super::guarded::{
    convert_term, cosine_to_short, normalization, normalize, normalize_parts, power,
};
use super::{Flag, Lighting, MaterialTerms, Term};
use crate::ir::{Binary, Handle, Scalar, Unary};
use crate::opt::Builder;
use crate::spec::{LightField, Model, Param};

/// The smallest attenuation denominator, 2⁻¹⁰⁰, so the largest
/// attenuation is 2¹⁰⁰ ≈ 1.3e30.
///
/// Not f32's least normal 2⁻¹²⁶: GL drivers may reassociate products of
/// constants (Mesa's GLSL compiler turns `2¹²⁶ · (x · 13.6)` into
/// `(2¹²⁶ · 13.6) · x`, which overflows to ∞, and `∞ · 0` is NaN), and
/// 2¹⁰⁰ leaves room for constant factors up to 2²⁷ before that can
/// happen. A term that 2¹²⁶ would saturate and 2¹⁰⁰ would not is below
/// 2⁻¹⁰⁰, far below what a colour channel shows.
pub const MIN_ATTENUATION_DENOMINATOR: f64 = 7.888609052210118e-31;

/// The point being shaded, as every light's term there reads it: the
/// eye-space position, and in the working precision the unit normal, the
/// unit vector to the eye and 0; and the `vec3` zero.
struct Point {
    eye: Handle,
    n: Handle,
    to_eye: Handle,
    zero: Handle,
    zero3: Handle,
}

/// One point light's contribution before it is summed.
struct LightTerms {
    /// Attenuation times spot factor, `None` where it is exactly 1.
    scale: Option<Handle>,
    /// `a_cm * a_cli + (n ⊙ VP) d_cm * d_cli`.
    term: Handle,
    /// The specular term, the zero `vec3` where there is none.
    specular: Handle,
}

impl Lighting<'_> {
    /// A light's colour times its sample's share (1 for a point light).
    fn light_rgb(&mut self, param: Param, share: f64) -> Term {
        let t = self.rgb(param);
        if share == 1.0 {
            return t;
        }
        let k = self.b.scalar(share);
        Term {
            h: self.b.mul(k, t.h),
            known: t.known.map(|v| v.map(|c| c * share)),
        }
    }

    /// The colour at eye-space point `eye` with normal `n`: the whole equation.
    pub(super) fn shade(&mut self, eye: Handle, n: Handle, m: &MaterialTerms) -> Handle {
        let zero3 = self.b.vec3([0.0; 3]);
        let work = self.work;
        // The unit normal in the working precision, and that precision's 0.
        let n = self.b.convert(n, work);
        let zero = self.b.scalar_like(0.0, n);

        // e_cm + a_cm * a_cs
        let scene_ambient = self.rgb(Param::SceneAmbient);
        let global = self.b.mul(m.ambient.h, scene_ambient.h);
        let mut primary = self.b.add(m.emission.h, global);
        let mut secondary = zero3;

        let to_eye = self.eye_direction(eye);
        let at = Point {
            eye,
            n,
            to_eye,
            zero,
            zero3,
        };
        for (index, offset, share) in self.light_points() {
            let light = self.light(&at, m, index, offset, share);
            // The ubershader's light `index` adds only while it is on.
            let on = self.uber_light_on(index);
            let b = &mut self.b;
            let mut term = light.term;
            let add = |b: &mut Builder, sum: Handle, x: Handle| {
                let added = b.add(sum, x);
                on.map_or(added, |on| b.select(on, added, sum))
            };
            // The general shader and the ubershader keep both sums and
            // pick by the flag below.
            if self.scene.separate_specular || self.general || self.uber.is_some() {
                let specular = light.specular;
                let scaled = light.scale.map_or(specular, |s| b.mul(s, specular));
                secondary = add(b, secondary, scaled);
            } else {
                term = b.add(term, light.specular);
            }
            let scaled = light.scale.map_or(term, |s| b.mul(s, term));
            primary = add(b, primary, scaled);
        }
        self.clamped_sum(primary, secondary, m.alpha)
    }

    /// The unit vector from the vertex to the eye, in the working
    /// precision: `VP_e`, or `(0, 0, 1)` without a local viewer.
    fn eye_direction(&mut self, eye: Handle) -> Handle {
        let infinite = self.b.vec3([0.0, 0.0, 1.0]);
        let to_eye = match (self.scene.local_viewer, self.flag(Flag::LocalViewer)) {
            (_, Some(local)) => {
                let away = self.b.unary(Unary::Neg, eye);
                let local_eye = normalize(&mut self.b, away, self.fast);
                self.b.select(local, local_eye, infinite)
            }
            (true, None) => {
                let away = self.b.unary(Unary::Neg, eye);
                normalize(&mut self.b, away, self.fast)
            }
            (false, None) => infinite,
        };
        self.b.convert(to_eye, self.work)
    }

    /// Every point light to sum, as (light index, eye-space offset, share
    /// of the light's colours). Area and linear lights are many points,
    /// each with an equal share (`spec::LightShape`).
    fn light_points(&self) -> Vec<(usize, [f64; 3], f64)> {
        (0..self.scene.lights.len())
            .flat_map(|index| {
                let offsets = self.scene.lights[index].shape.offsets();
                let share = 1.0 / offsets.len() as f64;
                offsets
                    .into_iter()
                    .map(move |offset| (index, offset, share))
            })
            .collect()
    }

    /// One point light's terms at `at`: its attenuation and spot factor,
    /// `a_cm * a_cli + (n ⊙ VP) d_cm * d_cli`, and its specular term.
    fn light(
        &mut self,
        at: &Point,
        m: &MaterialTerms,
        index: usize,
        offset: [f64; 3],
        share: f64,
    ) -> LightTerms {
        let (vp, attenuation) = self.light_vector(index, at.eye, offset);
        let vp = self.b.convert(vp, self.work);
        let spot = self.spot_factor(index, vp);
        let b = &mut self.b;
        let scale = match (attenuation, spot) {
            (Some(a), Some(s)) => Some(b.mul(a, s)),
            (a, s) => a.or(s),
        };

        // a_cm * a_cli + (n ⊙ VP) d_cm * d_cli
        let light_ambient = self.light_rgb(Param::Light(index, LightField::Ambient), share);
        let ambient = self.product(m.ambient, light_ambient);
        let b = &mut self.b;
        let n_dot_vp = b.dot(at.n, vp);
        let n_dot_vp = b.max(n_dot_vp, at.zero);
        let light_diffuse = self.light_rgb(Param::Light(index, LightField::Diffuse), share);
        let diffuse_color = self.product(m.diffuse, light_diffuse);
        let b = &mut self.b;
        let diffuse_factor = b.convert(n_dot_vp, Scalar::F32);
        let diffuse = b.mul(diffuse_factor, diffuse_color.h);
        let term = b.add(ambient.h, diffuse);

        // f_i (n ⊙ ĥ)^s s_cm * s_cli
        let light_specular = self.light_rgb(Param::Light(index, LightField::Specular), share);
        let specular_color = self.product(m.specular, light_specular);
        let specular = if self.scene.model != Model::Lambert && !specular_color.is_known_zero(3) {
            self.specular(at, m, vp, n_dot_vp, specular_color.h)
        } else {
            at.zero3
        };
        LightTerms {
            scale,
            term,
            specular,
        }
    }

    /// `f_i (n ⊙ ĥ)^s s_cm * s_cli` (the lobe `r ⊙ VP_e` for Phong), with
    /// `color` the product `s_cm * s_cli`.
    fn specular(
        &mut self,
        at: &Point,
        m: &MaterialTerms,
        vp: Handle,
        n_dot_vp: Handle,
        color: Handle,
    ) -> Handle {
        let work = self.work;
        let (n, zero) = (at.n, at.zero);
        let b = &mut self.b;
        let lobe = match self.scene.model {
            Model::BlinnPhong | Model::NormalizedBlinnPhong => {
                // |h| ≤ 2 (two unit vectors), so h·h cannot overflow
                // and the scene proves the scaling unnecessary: the
                // cheap zero-safe form serves both tiers. Below
                // |h| ≈ 1e-19, where it differs, h's direction is
                // rounding noise of VP and E anyway.
                let h = b.add(vp, at.to_eye);
                cosine_to_short(b, n, h)
            }
            Model::Phong => {
                let minus_vp = b.unary(Unary::Neg, vp);
                let r = b.binary(Binary::Reflect, minus_vp, n);
                b.dot(r, at.to_eye)
            }
            Model::Lambert => unreachable!("Lambert has no specular term"),
        };
        let lobe = b.max(lobe, zero);
        let shininess = convert_term(b, m.shininess, work);
        let power = power(b, lobe, shininess, self.fast, self.approximate, None);
        let f_power = if self.scene.model == Model::NormalizedBlinnPhong {
            // (n ⊙ VP) π N(s) (n ⊙ ĥ)^s: the weight is 0 where f_i is.
            // The weight depends on s alone, and is computed in f32.
            let weight = normalization(b, m.shininess);
            let weight = b.convert(weight, work);
            let weighted = b.mul(n_dot_vp, weight);
            b.mul(weighted, power)
        } else {
            let lit = b.binary(Binary::Greater, n_dot_vp, zero);
            b.select(lit, power, zero)
        };
        let f_power = b.convert(f_power, Scalar::F32);
        b.mul(f_power, color)
    }

    /// The lit rgb from the primary and secondary sums, clamped as GL
    /// clamps them (apart with `separate_specular`, else together), and
    /// `alpha`.
    fn clamped_sum(&mut self, primary: Handle, secondary: Handle, alpha: Handle) -> Handle {
        let separate = self.flag(Flag::SeparateSpecular);
        let b = &mut self.b;
        let split = |b: &mut Builder| {
            let p = b.clamp(primary, 0.0, 1.0);
            let s = b.clamp(secondary, 0.0, 1.0);
            let sum = b.add(p, s);
            b.clamp(sum, 0.0, 1.0)
        };
        let rgb = match separate {
            Some(flag) => {
                let apart = split(b);
                let sum = b.add(primary, secondary);
                let together = b.clamp(sum, 0.0, 1.0);
                b.select(flag, apart, together)
            }
            None if self.scene.separate_specular => split(b),
            None => b.clamp(primary, 0.0, 1.0),
        };
        b.compose(&[rgb, alpha])
    }

    /// `x * y` of two colours, known when both are.
    fn product(&mut self, x: Term, y: Term) -> Term {
        let h = self.b.mul(x.h, y.h);
        let known = match (x.known, y.known) {
            (Some(a), Some(b)) => Some([a[0] * b[0], a[1] * b[1], a[2] * b[2], 0.0]),
            // A known zero times anything is zero.
            (Some(a), _) | (_, Some(a)) if a[..3].iter().all(|&c| c == 0.0) => Some([0.0; 4]),
            _ => None,
        };
        Term { h, known }
    }

    /// `VP_pli`, the unit vector from the vertex to the light, and the
    /// attenuation, `None` where it is exactly 1.
    /// `offset` moves a positional light's point (an area or linear light's
    /// sample, in eye space); a directional light ignores it.
    fn light_vector(
        &mut self,
        index: usize,
        eye: Handle,
        offset: [f64; 3],
    ) -> (Handle, Option<Handle>) {
        let position = self.param(Param::Light(index, LightField::Position));
        let k0 = self.param(Param::Light(index, LightField::ConstantAttenuation));
        let k1 = self.param(Param::Light(index, LightField::LinearAttenuation));
        let k2 = self.param(Param::Light(index, LightField::QuadraticAttenuation));
        // The ubershader's light type says whether it is directional.
        let typed_directional = self.uber_light_is(index, super::uber::LightKind::Directional);
        let b = &mut self.b;
        let xyz = b.swizzle(position.h, &[0, 1, 2]);

        if let Some(p) = position.known {
            if p[3] == 0.0 {
                return (normalize(b, xyz, self.fast), None);
            }
        }
        let w = b.swizzle(position.h, &[3]);
        let zero = b.scalar(0.0);
        let one = b.scalar(1.0);
        // A directional light's w is 0: divide by 1 instead, and pick below.
        let directional = position
            .known
            .is_none()
            .then(|| b.binary(Binary::Equal, w, zero));
        let divisor = match directional {
            Some(d) => b.select(d, one, w),
            None => w,
        };
        let directional = typed_directional.or(directional);
        let mut at = b.div(xyz, divisor);
        if offset != [0.0; 3] {
            let offset = b.vec3(offset);
            at = b.add(at, offset);
        }
        let to_light = b.sub(at, eye);

        let constant_only = k1.is_known_zero(1) && k2.is_known_zero(1);
        let (vp, attenuation) = if constant_only {
            let vp = normalize(b, to_light, self.fast);
            let attenuation = match k0.known {
                Some(k) => {
                    let a = 1.0 / k[0].max(MIN_ATTENUATION_DENOMINATOR);
                    (a != 1.0).then(|| b.scalar(a))
                }
                None => {
                    let floor = b.scalar(MIN_ATTENUATION_DENOMINATOR);
                    let denominator = b.max(k0.h, floor);
                    Some(b.div(one, denominator))
                }
            };
            (vp, attenuation)
        } else {
            let parts = normalize_parts(b, to_light, self.fast);
            let (vp, d) = (parts.unit, parts.length);
            let mut denominator = match parts.squared {
                // k0 + k2 d², with the d² the normalisation computed, when
                // k1 is 0. Where the bounds proved the bare form, d² is
                // below 2⁶⁰; in `Fast`'s form it overflows to ∞ beyond
                // |v| ≈ 1.8e19 (where `Fast` has lost VP already), and a
                // known k2 > 0 then makes the attenuation 0, never `0 · ∞`.
                Some(squared) if k1.is_known_zero(1) && k2.known.is_some_and(|k| k[0] > 0.0) => {
                    let k2d2 = b.mul(k2.h, squared);
                    b.add(k0.h, k2d2)
                }
                // k0 + d (k1 + k2 d)
                _ => {
                    let k2d = b.mul(k2.h, d);
                    let inner = b.add(k1.h, k2d);
                    let outer = b.mul(d, inner);
                    b.add(k0.h, outer)
                }
            };
            // Every term is non-negative, so the denominator is at least k0,
            // and the floor is only needed when k0 may be below it.
            if k0.known.is_none_or(|k| k[0] < MIN_ATTENUATION_DENOMINATOR) {
                let floor = b.scalar(MIN_ATTENUATION_DENOMINATOR);
                denominator = b.max(denominator, floor);
            }
            (vp, Some(b.div(one, denominator)))
        };
        match directional {
            Some(d) => {
                let direction = normalize(b, xyz, self.fast);
                let vp = b.select(d, direction, vp);
                let attenuation = attenuation.map(|a| b.select(d, one, a));
                (vp, attenuation)
            }
            None => (vp, attenuation),
        }
    }

    /// The spotlight factor, `None` where it is exactly 1 (cutoff 180).
    fn spot_factor(&mut self, index: usize, vp: Handle) -> Option<Handle> {
        let cutoff = self.param(Param::Light(index, LightField::SpotCutoff));
        // The cutoff term holds cos(spot_cutoff): −1 for 180, else in [0, 1].
        if cutoff.known.is_some_and(|c| c[0] == -1.0) {
            return None;
        }
        let direction = self.param(Param::Light(index, LightField::SpotDirection));
        let exponent = self.param(Param::Light(index, LightField::SpotExponent));
        let typed_spot = self.uber_light_is(index, super::uber::LightKind::Spot);
        let work = self.work;
        let b = &mut self.b;
        // P_pli V ⊙ ŝ = (−VP) · ŝ = VP · (−ŝ).
        let minus_s = match direction.known {
            Some([x, y, z, _]) => {
                let len = (x * x + y * y + z * z).sqrt();
                b.vec3([-x / len, -y / len, -z / len])
            }
            None => {
                let s = normalize(b, direction.h, self.fast);
                b.unary(Unary::Neg, s)
            }
        };
        // `vp` is in the working precision already.
        let minus_s = b.convert(minus_s, work);
        let cosine = b.dot(vp, minus_s);
        let cutoff_cosine = b.convert(cutoff.h, work);
        let inside = b.binary(Binary::GreaterEqual, cosine, cutoff_cosine);
        let zero = b.scalar_like(0.0, cosine);
        // Inside the cone the cosine is at least cos(cutoff) ≥ 0, so no
        // clamp is needed; and where cos(cutoff) > 0 (a known cutoff
        // below 90°) the power is used only for a positive base, which
        // then needs no guard at 0. (glpow's own guards cover the rest.)
        let exponent = convert_term(b, exponent, work);
        let least = cutoff
            .known
            .map(|c| c[0])
            .filter(|&c| c > 0.0 && work == Scalar::F32);
        let power = power(b, cosine, exponent, self.fast, self.approximate, least);
        let spot = b.select(inside, power, zero);
        let spot = b.convert(spot, Scalar::F32);
        if cutoff.known.is_some() {
            return Some(spot);
        }
        // The ubershader's light type says whether it is a spot.
        if let Some(is_spot) = typed_spot {
            let one = b.scalar(1.0);
            return Some(b.select(is_spot, spot, one));
        }
        // A run-time cutoff may be 180 (cosine −1): no spot at all then.
        let zero = b.scalar(0.0);
        let one = b.scalar(1.0);
        let none = b.binary(Binary::Less, cutoff.h, zero);
        Some(b.select(none, one, spot))
    }
}
