//! The ubershader's switches: the uniforms that make one program serve
//! every scene of a shape (`crate::uber`, `docs/variants.md`).
//!
//! The ubershader is the build of a template scene whose every parameter is
//! a runtime parameter (`N` point lights, the materials, the scene
//! ambient), plus the switches this file adds after them: the light count,
//! each light's type (0 off, 1 directional, 2 point, 3 spot), the local
//! viewer, separate specular, `normalize`, and the fog's mode, factors and
//! colour. A switch is an `f32` uniform holding a small integer, read by
//! comparisons; in WGSL the lowering may make the scalar switches
//! `override` constants instead (`lower::LowerOptions`), and the IR, and so
//! the interpreter, are the same either way.
//!
//! Light `i` adds to the sums through `select(on_i, sum + term, sum)`, with
//! `on_i = select(i < count, type_i, 0) > ½`: with the switches constant
//! (overrides), the driver folds the select and drops the light's code; as
//! uniforms it computes every light. The type picks the light's vector (a
//! directional light's `VP` is its normalised position, whatever `w`) and
//! whether its spot factor applies; a point light's `w = 0` divides by 1,
//! as the general shader's does, so every value stays finite.

use super::guarded::{normalize, normalize_parts};
use super::{Flag, Lighting};
use crate::ir::{Binary, Expr, Handle, ParamDecl, Program, Unary, Uniform};
use crate::spec::Scene;

/// A light slot's type, as its switch holds it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LightKind {
    /// The slot adds nothing.
    Off = 0,
    /// `VP` is the normalised position; no attenuation, no spot.
    Directional = 1,
    /// A positional light without a spot.
    Point = 2,
    /// A positional light with its spot factor.
    Spot = 3,
}

impl LightKind {
    /// The switch's value.
    pub fn value(self) -> f64 {
        f64::from(self as u8)
    }
}

/// Where the ubershader's own uniforms sit in [`Program::params`]: each an
/// index, after the template scene's parameters.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct UberParams {
    /// `light_count`: slots from this one on are off.
    pub light_count: u16,
    /// `lights_I_type`, one per slot: a [`LightKind`].
    pub light_types: Vec<u16>,
    /// `local_viewer`: 1 for `GL_LIGHT_MODEL_LOCAL_VIEWER`, else 0.
    pub local_viewer: u16,
    /// `separate_specular`: 1 for `GL_SEPARATE_SPECULAR_COLOR`, else 0.
    pub separate_specular: u16,
    /// `normalize_normals` (not `normalize`, a WGSL built-in): 1 for
    /// `GL_NORMALIZE`, 2 for `GL_RESCALE_NORMAL`, else 0.
    pub normalize: u16,
    /// `fog_mode`: 0 no fog, 1 linear, 2 exp, 3 exp2.
    pub fog_mode: u16,
    /// `fog`, a `vec4`: `(end, 1 / (end − start), −density · log₂e,
    /// density)`, the factors the specialised fog folds.
    pub fog: u16,
    /// `fog_color`, a `vec4`: the fog colour, its rgb clamped to [0, 1].
    pub fog_color: u16,
}

impl UberParams {
    /// The scalar switches, which may be pipeline constants.
    pub fn switches(&self) -> Vec<u16> {
        let mut out = vec![self.light_count];
        out.extend(&self.light_types);
        out.extend([
            self.local_viewer,
            self.separate_specular,
            self.normalize,
            self.fog_mode,
        ]);
        out
    }
}

/// Builds the ubershader of `template`, a scene whose lights are point
/// lights, one per slot, and whose every parameter is dynamic.
pub fn build_uber(template: &Scene) -> (Program, UberParams) {
    let mut l = Lighting::new(template, false);
    let mut declare = |ident: String, width: u8| {
        let index = u16::try_from(l.params.len()).expect("parameters fit in u16");
        l.params.push(ParamDecl { ident, width });
        index
    };
    let params = UberParams {
        light_count: declare("light_count".into(), 1),
        light_types: (0..template.lights.len())
            .map(|i| declare(format!("lights_{i}_type"), 1))
            .collect(),
        local_viewer: declare("local_viewer".into(), 1),
        separate_specular: declare("separate_specular".into(), 1),
        normalize: declare("normalize_normals".into(), 1),
        fog_mode: declare("fog_mode".into(), 1),
        fog: declare("fog".into(), 4),
        fog_color: declare("fog_color".into(), 4),
    };
    l.uber = Some(params.clone());
    let (position, color) = l.program();
    (l.b.finish(position, color, l.params), params)
}

impl Lighting<'_> {
    fn uber_uniform(&mut self, index: u16, width: u8) -> Handle {
        self.b.push(Expr::Uniform(Uniform::Param { index, width }))
    }

    /// `switch > ½`: a 0/1 switch read as a condition.
    fn uber_switch_on(&mut self, index: u16) -> Handle {
        let switch = self.uber_uniform(index, 1);
        let half = self.b.scalar(0.5);
        self.b.binary(Binary::Greater, switch, half)
    }

    fn uber(&self) -> &UberParams {
        self.uber.as_ref().expect("an ubershader build")
    }

    /// The switch for a flag; sidedness is the ubershader's shape, not a switch.
    pub(super) fn uber_flag(&mut self, flag: Flag) -> Option<Handle> {
        let index = match flag {
            Flag::TwoSide => return None,
            Flag::LocalViewer => self.uber().local_viewer,
            Flag::SeparateSpecular => self.uber().separate_specular,
        };
        Some(self.uber_switch_on(index))
    }

    /// `GL_NORMALIZE` or `GL_RESCALE_NORMAL` by its switch: 1 normalises,
    /// 2 rescales by `rescale` (the factor of `Lighting::program`), 0
    /// leaves the normal as the normal matrix gives it.
    pub(super) fn uber_normalize(&mut self, n: Handle, rescale: Handle) -> Handle {
        let mode = self.uber_uniform(self.uber().normalize, 1);
        let b = &mut self.b;
        let unit = normalize(b, n, self.fast);
        let rescaled = b.mul(n, rescale);
        let [one, two] = [1.0, 2.0].map(|x| b.scalar(x));
        let is_normalize = b.binary(Binary::Equal, mode, one);
        let is_rescale = b.binary(Binary::Equal, mode, two);
        let other = b.select(is_rescale, rescaled, n);
        b.select(is_normalize, unit, other)
    }

    /// Whether slot `index` adds to the sums: `None` outside an ubershader.
    pub(super) fn uber_light_on(&mut self, index: usize) -> Option<Handle> {
        let (count, kind) = {
            let p = self.uber.as_ref()?;
            (p.light_count, p.light_types[index])
        };
        let count = self.uber_uniform(count, 1);
        let kind = self.uber_uniform(kind, 1);
        let i = self.b.scalar(index as f64);
        let zero = self.b.scalar(0.0);
        let half = self.b.scalar(0.5);
        let counted = self.b.binary(Binary::Less, i, count);
        let kind = self.b.select(counted, kind, zero);
        Some(self.b.binary(Binary::Greater, kind, half))
    }

    /// Whether slot `index` has type `kind`: `None` outside an ubershader.
    pub(super) fn uber_light_is(&mut self, index: usize, kind: LightKind) -> Option<Handle> {
        let switch = self.uber.as_ref()?.light_types[index];
        let switch = self.uber_uniform(switch, 1);
        let value = self.b.scalar(kind.value());
        Some(self.b.binary(Binary::Equal, switch, value))
    }

    /// GL's fog by its switches: every mode's factor as `fog.rs` computes
    /// it from the folded constants, picked by `fog_mode`; mode 0 leaves
    /// the colour as it is.
    pub(super) fn uber_fog(&mut self, eye: Handle, color: Handle) -> Handle {
        let p = self.uber().clone();
        let mode = self.uber_uniform(p.fog_mode, 1);
        let fog = self.uber_uniform(p.fog, 4);
        let fog_color = self.uber_uniform(p.fog_color, 4);
        let b = &mut self.b;
        let c = normalize_parts(b, eye, self.fast).length;
        let largest = b.scalar(f64::from(f32::MAX));
        let c = b.binary(Binary::Min, c, largest);
        let [end, k_linear, k_exp, density] = [0, 1, 2, 3].map(|i| b.swizzle(fog, &[i]));
        // Linear: (end − c) · 1/(end − start).
        let left = b.sub(end, c);
        let linear = b.mul(left, k_linear);
        // Exp: 2^(c · (−d log₂e)).
        let x = b.mul(c, k_exp);
        let exp = b.unary(Unary::Exp2, x);
        // Exp2: 2^((d c)² · (−log₂e)).
        let t = b.mul(c, density);
        let t2 = b.mul(t, t);
        let k = b.scalar(-std::f64::consts::LOG2_E);
        let x = b.mul(t2, k);
        let exp2 = b.unary(Unary::Exp2, x);
        let [one, two, half] = [1.0, 2.0, 0.5].map(|x| b.scalar(x));
        let is_linear = b.binary(Binary::Equal, mode, one);
        let is_exp = b.binary(Binary::Equal, mode, two);
        let f = b.select(is_exp, exp, exp2);
        let f = b.select(is_linear, linear, f);
        let f = b.clamp(f, 0.0, 1.0);
        let fog_rgb = b.swizzle(fog_color, &[0, 1, 2]);
        let rgb = b.swizzle(color, &[0, 1, 2]);
        let alpha = b.swizzle(color, &[3]);
        let towards = b.sub(rgb, fog_rgb);
        let fogged = b.mul(towards, f);
        let out = b.add(fog_rgb, fogged);
        let fogged = b.compose(&[out, alpha]);
        let on = b.binary(Binary::Greater, mode, half);
        b.select(on, fogged, color)
    }
}
