//! From a [`Scene`] to an IR [`Program`]: the lighting equation, term by term.
//!
//! This is OpenGL 2.1 §2.14.1, with the guards that keep every value finite
//! (documented, with their reasons, in `docs/spec-format.md`):
//!
//! - `glpow(x, s)`: GL's `0^0 = 1`; a bare `pow` is undefined at `x = 0`.
//! - `safe_normalize(v)`: zero for a zero vector (the light at the vertex,
//!   the half vector of a light opposite the eye), and scaled by the largest
//!   component first so that neither `|v|²` overflows (distances of 1e20 and
//!   more) nor underflows.
//! - the attenuation denominator, in Horner form `k0 + d (k1 + k2 d)` so
//!   that `k2 d²` cannot become `0 · ∞`, and bounded below by 2⁻¹²⁶.
//!
//! Scene values are baked in as constants, so the builder's folding removes
//! every term the scene makes zero or constant.

use crate::ir::{Binary, Builder, Builtin, Const, Expr, Handle, Input, Program, Unary, Uniform};
use crate::spec::{Light, Material, Model, Scene, Shading};

/// The smallest attenuation denominator: f32's least positive normal.
pub const MIN_ATTENUATION_DENOMINATOR: f64 = f32::MIN_POSITIVE as f64;

/// Options for building the IR.
#[derive(Clone, Copy, Debug)]
pub struct BuildOptions {
    /// Run the builder's folding and simplification rules.
    pub fold: bool,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions { fold: true }
    }
}

/// Builds the lighting program for a scene.
pub fn build(scene: &Scene, options: BuildOptions) -> Program {
    let mut b = Builder::new(options.fold);
    let position = b.push(Expr::Input(Input::Position));
    let normal = b.push(Expr::Input(Input::Normal));
    let model_view = b.push(Expr::Uniform(Uniform::ModelView));
    let projection = b.push(Expr::Uniform(Uniform::Projection));
    let normal_matrix = b.push(Expr::Uniform(Uniform::NormalMatrix));

    let one = b.scalar(1.0);
    let object = b.compose(&[position, one]);
    let eye4 = b.mul(model_view, object);
    let clip = b.mul(projection, eye4);
    let eye = b.swizzle(eye4, &[0, 1, 2]);
    let mut n = b.mul(normal_matrix, normal);
    if scene.normalize {
        n = safe_normalize(&mut b, n);
    }

    let color = match scene.shading {
        Shading::PerVertex => {
            let front = MaterialTerms::constant(&mut b, &scene.front);
            let front = shade(&mut b, scene, eye, n, &front);
            let front = b.push(Expr::Varying(front));
            if scene.two_side {
                let back = MaterialTerms::constant(&mut b, scene.back_material());
                let flipped = b.unary(Unary::Neg, n);
                let back = shade(&mut b, scene, eye, flipped, &back);
                let back = b.push(Expr::Varying(back));
                let facing = b.push(Expr::Builtin(Builtin::FrontFacing));
                b.select(facing, front, back)
            } else {
                front
            }
        }
        Shading::PerFragment => {
            let eye = b.push(Expr::Varying(eye));
            let n = b.push(Expr::Varying(n));
            let n = safe_normalize(&mut b, n);
            if scene.two_side {
                // One evaluation with the face's normal and material, not two.
                let facing = b.push(Expr::Builtin(Builtin::FrontFacing));
                let flipped = b.unary(Unary::Neg, n);
                let n = b.select(facing, n, flipped);
                let front = MaterialTerms::constant(&mut b, &scene.front);
                let back = MaterialTerms::constant(&mut b, scene.back_material());
                let material = MaterialTerms::select(&mut b, facing, &front, &back);
                shade(&mut b, scene, eye, n, &material)
            } else {
                let front = MaterialTerms::constant(&mut b, &scene.front);
                shade(&mut b, scene, eye, n, &front)
            }
        }
    };
    b.finish(clip, color)
}

/// A material's terms as IR values (constants, or selects by facing).
struct MaterialTerms {
    ambient: Handle,
    diffuse: Handle,
    specular: Handle,
    emission: Handle,
    shininess: Handle,
    alpha: Handle,
}

impl MaterialTerms {
    fn constant(b: &mut Builder, m: &Material) -> MaterialTerms {
        let rgb = |b: &mut Builder, c: [f64; 4]| b.vec3([c[0], c[1], c[2]]);
        MaterialTerms {
            ambient: rgb(b, m.ambient),
            diffuse: rgb(b, m.diffuse),
            specular: rgb(b, m.specular),
            emission: rgb(b, m.emission),
            shininess: b.scalar(m.shininess),
            alpha: b.scalar(m.diffuse[3].clamp(0.0, 1.0)),
        }
    }

    fn select(b: &mut Builder, c: Handle, f: &MaterialTerms, k: &MaterialTerms) -> MaterialTerms {
        MaterialTerms {
            ambient: b.select(c, f.ambient, k.ambient),
            diffuse: b.select(c, f.diffuse, k.diffuse),
            specular: b.select(c, f.specular, k.specular),
            emission: b.select(c, f.emission, k.emission),
            shininess: b.select(c, f.shininess, k.shininess),
            alpha: b.select(c, f.alpha, k.alpha),
        }
    }
}

/// The colour at eye-space point `eye` with normal `n`: the whole equation.
fn shade(b: &mut Builder, scene: &Scene, eye: Handle, n: Handle, m: &MaterialTerms) -> Handle {
    let rgb = |c: [f64; 4]| [c[0], c[1], c[2]];
    let zero3 = b.vec3([0.0; 3]);
    let zero = b.scalar(0.0);

    // e_cm + a_cm * a_cs
    let scene_ambient = b.vec3(rgb(scene.scene_ambient));
    let global = b.mul(m.ambient, scene_ambient);
    let mut primary = b.add(m.emission, global);
    let mut secondary = zero3;

    // The unit vector from the vertex to the eye: VP_e, or (0, 0, 1).
    let to_eye = if scene.local_viewer {
        let away = b.unary(Unary::Neg, eye);
        safe_normalize(b, away)
    } else {
        b.vec3([0.0, 0.0, 1.0])
    };

    for light in &scene.lights {
        let (vp, attenuation) = light_vector(b, light, eye);
        let spot = spot_factor(b, light, vp);
        let scale = match (attenuation, spot) {
            (Some(a), Some(s)) => Some(b.mul(a, s)),
            (a, s) => a.or(s),
        };

        // a_cm * a_cli + (n ⊙ VP) d_cm * d_cli
        let light_ambient = b.vec3(rgb(light.ambient));
        let ambient = b.mul(m.ambient, light_ambient);
        let n_dot_vp = b.dot(n, vp);
        let n_dot_vp = b.max(n_dot_vp, zero);
        let light_diffuse = b.vec3(rgb(light.diffuse));
        let diffuse_color = b.mul(m.diffuse, light_diffuse);
        let diffuse = b.mul(n_dot_vp, diffuse_color);
        let mut term = b.add(ambient, diffuse);

        // f_i (n ⊙ ĥ)^s s_cm * s_cli
        let light_specular = b.vec3(rgb(light.specular));
        let specular_color = b.mul(m.specular, light_specular);
        let has_specular = scene.model != Model::Lambert
            && b.as_const(specular_color).is_none_or(|c| !c.is_all(0.0));
        let mut specular = zero3;
        if has_specular {
            let lobe = match scene.model {
                Model::BlinnPhong => {
                    let h = b.add(vp, to_eye);
                    let h = safe_normalize(b, h);
                    b.dot(n, h)
                }
                Model::Phong => {
                    let minus_vp = b.unary(Unary::Neg, vp);
                    let r = b.binary(Binary::Reflect, minus_vp, n);
                    b.dot(r, to_eye)
                }
                Model::Lambert => unreachable!("Lambert has no specular term"),
            };
            let lobe = b.max(lobe, zero);
            let power = gl_pow(b, lobe, m.shininess);
            let lit = b.binary(Binary::Greater, n_dot_vp, zero);
            let f_power = b.select(lit, power, zero);
            specular = b.mul(f_power, specular_color);
        }
        if scene.separate_specular {
            let scaled = scale.map_or(specular, |s| b.mul(s, specular));
            secondary = b.add(secondary, scaled);
        } else {
            term = b.add(term, specular);
        }
        let scaled = scale.map_or(term, |s| b.mul(s, term));
        primary = b.add(primary, scaled);
    }

    let rgb = if scene.separate_specular {
        let primary = b.clamp(primary, 0.0, 1.0);
        let secondary = b.clamp(secondary, 0.0, 1.0);
        let sum = b.add(primary, secondary);
        b.clamp(sum, 0.0, 1.0)
    } else {
        b.clamp(primary, 0.0, 1.0)
    };
    b.compose(&[rgb, m.alpha])
}

/// `VP_pli`, the unit vector from the vertex to the light, and the
/// attenuation, `None` where it is exactly 1.
fn light_vector(b: &mut Builder, light: &Light, eye: Handle) -> (Handle, Option<Handle>) {
    let [x, y, z, w] = light.position;
    if light.is_directional() {
        let direction = b.vec3([x, y, z]);
        return (safe_normalize(b, direction), None);
    }
    let at = b.vec3([x / w, y / w, z / w]);
    let to_light = b.sub(at, eye);
    let (k0, k1, k2) = (
        light.constant_attenuation,
        light.linear_attenuation,
        light.quadratic_attenuation,
    );
    if k1 == 0.0 && k2 == 0.0 {
        let vp = safe_normalize(b, to_light);
        let attenuation = 1.0 / k0.max(MIN_ATTENUATION_DENOMINATOR);
        return (vp, (attenuation != 1.0).then(|| b.scalar(attenuation)));
    }
    let (vp, d) = safe_normalize_with_length(b, to_light);
    // k0 + d (k1 + k2 d)
    let k2 = b.scalar(k2);
    let k2d = b.mul(k2, d);
    let k1 = b.scalar(k1);
    let inner = b.add(k1, k2d);
    let outer = b.mul(d, inner);
    let k0h = b.scalar(k0);
    let mut denominator = b.add(k0h, outer);
    // Every term is non-negative, so the denominator is at least k0 and the
    // bound is only needed when k0 is below it.
    if k0 < MIN_ATTENUATION_DENOMINATOR {
        let floor = b.scalar(MIN_ATTENUATION_DENOMINATOR);
        denominator = b.max(denominator, floor);
    }
    let one = b.scalar(1.0);
    (vp, Some(b.div(one, denominator)))
}

/// The spotlight factor, `None` where it is exactly 1 (cutoff 180).
fn spot_factor(b: &mut Builder, light: &Light, vp: Handle) -> Option<Handle> {
    if !light.is_spot() {
        return None;
    }
    let [x, y, z] = light.spot_direction;
    let len = (x * x + y * y + z * z).sqrt();
    // P_pli V ⊙ ŝ = (−VP) · ŝ = VP · (−ŝ), with −ŝ folded.
    let minus_s = b.vec3([-x / len, -y / len, -z / len]);
    let cosine = b.dot(vp, minus_s);
    let cutoff = b.scalar(light.cos_cutoff());
    let inside = b.binary(Binary::GreaterEqual, cosine, cutoff);
    let exponent = b.scalar(light.spot_exponent);
    let zero = b.scalar(0.0);
    // Inside the cone the cosine is at least cos(cutoff) ≥ 0, and glpow's
    // own `x > 0` test covers the edge, so no clamp is needed.
    let power = gl_pow(b, cosine, exponent);
    Some(b.select(inside, power, zero))
}

/// `x^s` for `x ≥ 0`, with GL's `0^0 = 1` and `0^s = 0` for `s > 0`.
fn gl_pow(b: &mut Builder, x: Handle, s: Handle) -> Handle {
    let one = b.scalar(1.0);
    let zero = b.scalar(0.0);
    if let Some(c) = b.as_const(s) {
        if c.is_all(0.0) {
            return one;
        }
    }
    let positive = b.binary(Binary::Greater, x, zero);
    let power = b.binary(Binary::Pow, x, s);
    let power = b.select(positive, power, zero);
    if b.as_const(s).is_some() {
        return power;
    }
    // A shininess that differs by face may be 0 for one of them.
    let flat = b.binary(Binary::LessEqual, s, zero);
    b.select(flat, one, power)
}

/// `v / |v|`, or 0 for `v = 0`, computed without overflow or underflow.
fn safe_normalize(b: &mut Builder, v: Handle) -> Handle {
    let (u, m) = scaled(b, v);
    let unit = b.unary(Unary::Normalize, u);
    zero_if_zero(b, m, unit)
}

/// [`safe_normalize`] and `|v|`.
fn safe_normalize_with_length(b: &mut Builder, v: Handle) -> (Handle, Handle) {
    let (u, m) = scaled(b, v);
    let length = b.unary(Unary::Length, u);
    let unit = b.div(u, length);
    let unit = zero_if_zero(b, m, unit);
    // |v| = m |u|; exactly 0 for v = 0 (m = 0 and u = 0).
    (unit, b.mul(m, length))
}

/// `u = v / m` with `m` the largest `|component|` (or 1 when `v = 0`), so
/// that `1 ≤ |u| ≤ √3` and `dot(u, u)` can neither overflow nor underflow.
/// Returns `u` and `m`.
fn scaled(b: &mut Builder, v: Handle) -> (Handle, Handle) {
    let a = b.unary(Unary::Abs, v);
    let ax = b.swizzle(a, &[0]);
    let ay = b.swizzle(a, &[1]);
    let az = b.swizzle(a, &[2]);
    let m = b.max(ax, ay);
    let m = b.max(m, az);
    let zero = b.scalar(0.0);
    let one = b.scalar(1.0);
    let nonzero = b.binary(Binary::Greater, m, zero);
    let divisor = b.select(nonzero, m, one);
    (b.div(v, divisor), m)
}

/// `unit`, or the zero vector where the scale `m` is 0.
fn zero_if_zero(b: &mut Builder, m: Handle, unit: Handle) -> Handle {
    let zero = b.scalar(0.0);
    let nonzero = b.binary(Binary::Greater, m, zero);
    let zero3 = b.push(Expr::Const(Const::vector([0.0; 4], 3)));
    b.select(nonzero, unit, zero3)
}
