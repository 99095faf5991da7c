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
//!   that `k2 d²` cannot become `0 · ∞`, and bounded below by 2⁻¹⁰⁰
//!   (`MIN_ATTENUATION_DENOMINATOR` says why not 2⁻¹²⁶).
//!
//! A scene with declared input ranges (`spec::Ranges`) builds with
//! `opt::Facts` (`interp::bounds::ranges`): each guard whose reason the
//! bounds prove cannot occur over the ranges is left out, and a vector
//! whose `v·v` is proven moderate is a bare `normalize` in every tier.
//!
//! Every spec value reaches the IR through `Lighting::param` as a
//! `Term`: a node, and the value when it is known at compile time. A
//! *known* value lets the code specialise: a zero colour product drops its
//! term, a directional light gets a constant `VP`, cutoff 180 drops the
//! spot. A value is unknown when the spec makes it a runtime parameter
//! (`dynamic`), or when [`Specialize::None`] asks for the general shader,
//! which evaluates every term for every light and folds nothing: the
//! baseline the specialisation is measured against. Both compute the same
//! colours.
//!
//! The `Fast` accuracy tier (`docs/accuracy.md`) normalises with
//! `inverseSqrt` and no overflow scaling; `Approximate` also swaps
//! `schlick_pow` for `pow` and does not renormalise interpolated
//! per-fragment normals.
//!
//! The `Half` tier keeps `Exact`'s operations and moves each light's
//! unit-vector arithmetic into `f16` (`Lighting::work`): `n`, `VP`, the
//! eye vector and `−ŝ` are converted once they are unit vectors, and
//! `n ⊙ VP`, the half vector and its lobe, the specular power and the
//! spot's cosine and power are computed in `f16`; the three factors the
//! colours are scaled by come back to `f32`. Every `f16` value there is
//! bounded by a small constant, so none can overflow 65504.
//!
//! The files follow the terms: this one assembles the program (the
//! frequency, the faces and their materials); `lights.rs` shades each
//! light (its vector, attenuation and spot factor); `maps.rs` holds the
//! texture maps (diffuse and specular modulation, normal and bump
//! mapping); `environment.rs` the reflection; `fog.rs` GL's fog;
//! `output.rs` the output's sRGB encoding; `guarded.rs` the guarded maths
//! the others share.

mod environment;
mod fog;
mod guarded;
mod lights;
mod maps;

pub(crate) use maps::scene_texture_layout;
mod output;
mod uber;

pub use guarded::F16_MIN_NORMAL;
pub use lights::MIN_ATTENUATION_DENOMINATOR;
pub use uber::{LightKind, UberParams, build_uber};

use crate::ir::{Builtin, Const, Expr, Handle, Input, ParamDecl, Program, Scalar, Unary, Uniform};
use crate::opt::Builder;
use crate::spec::{Accuracy, MaterialField, Param, Scene, Shading, Side};
use guarded::normalize;
use maps::{Maps, declare_textures};

/// How much the shader is specialised to its scene.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Specialize {
    /// Fold constants and drop every term the scene makes zero or constant.
    #[default]
    Full,
    /// Everything on: every term of every light is evaluated, nothing is
    /// folded. The measurement baseline.
    None,
}

/// Options for building the IR.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct BuildOptions {
    /// How much to specialise.
    pub specialize: Specialize,
}

/// A value in the equation: its node and, when known at compile time, its value.
#[derive(Clone, Copy, Debug)]
struct Term {
    h: Handle,
    known: Option<[f64; 4]>,
}

impl Term {
    fn is_known_zero(&self, n: usize) -> bool {
        self.known.is_some_and(|v| v[..n].iter().all(|&x| x == 0.0))
    }
}

/// Builds the lighting program for a scene.
pub fn build(scene: &Scene, options: BuildOptions) -> Program {
    let mut l = Lighting::new(scene, options.specialize == Specialize::None);
    let (position, color) = l.program();
    l.b.finish(position, color, l.params)
}

impl<'a> Lighting<'a> {
    /// A build of `scene`; `general` is [`Specialize::None`].
    fn new(scene: &'a Scene, general: bool) -> Lighting<'a> {
        let mut b = Builder::new(!general);
        if !general && scene.ranges.any() {
            // The declared ranges prove guards away as the program is built.
            b = b.with_facts(Box::new(crate::interp::bounds::ranges::Analysis::new(
                &scene.ranges,
            )));
        }
        let maps = declare_textures(&mut b, scene);
        Lighting {
            b,
            maps,
            scene,
            general,
            uber: None,
            fast: matches!(scene.accuracy, Accuracy::Fast | Accuracy::Approximate),
            approximate: scene.accuracy == Accuracy::Approximate,
            work: if scene.accuracy == Accuracy::Half {
                Scalar::F16
            } else {
                Scalar::F32
            },
            params: scene
                .dynamic
                .iter()
                .map(|p| ParamDecl {
                    ident: p.ident(),
                    width: p.width(),
                })
                .collect(),
        }
    }
}

/// One build in progress: the builder, the scene, and the choices its
/// tier and specialisation make.
struct Lighting<'a> {
    b: Builder,
    maps: Maps,
    scene: &'a Scene,
    general: bool,
    /// The `Fast` and `Approximate` tiers' normalisation (`docs/accuracy.md`).
    fast: bool,
    /// The `Approximate` tier's: Schlick's power, normals normalised per
    /// vertex and interpolated without renormalising.
    approximate: bool,
    /// The precision of the per-light unit-vector arithmetic: `F16` in
    /// the `Half` tier, else `F32` (every conversion is then the identity).
    work: Scalar,
    params: Vec<ParamDecl>,
    /// The ubershader's switches (`uber.rs`), when this is one.
    uber: Option<UberParams>,
}

/// A structural choice: the scene's constant, a `Select` condition in the
/// general shader, a uniform switch in the ubershader.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Flag {
    LocalViewer,
    TwoSide,
    SeparateSpecular,
}

/// A material's terms: colours as RGB `vec3`s, shininess and alpha as scalars.
struct MaterialTerms {
    ambient: Term,
    diffuse: Term,
    specular: Term,
    emission: Term,
    shininess: Term,
    alpha: Handle,
}

impl Lighting<'_> {
    /// A spec value: a uniform when dynamic, else a constant that is known
    /// unless the general shader is being built.
    fn param(&mut self, param: Param) -> Term {
        let value = param.value(self.scene);
        let width = param.width();
        if let Ok(index) = self.scene.dynamic.binary_search(&param) {
            let index = u16::try_from(index).expect("parameters fit in u16");
            let h = self.b.push(Expr::Uniform(Uniform::Param { index, width }));
            return Term { h, known: None };
        }
        let h = self.b.push(Expr::Const(Const::vector(value, width)));
        Term {
            h,
            known: (!self.general).then_some(value),
        }
    }

    /// The RGB part of a colour parameter.
    fn rgb(&mut self, param: Param) -> Term {
        let t = self.param(param);
        let h = self.b.swizzle(t.h, &[0, 1, 2]);
        Term {
            h,
            known: t.known.map(|v| [v[0], v[1], v[2], 0.0]),
        }
    }

    /// A structural flag: `None` where the scene's value decides it at
    /// compile time; a constant `Select` condition in the general shader;
    /// a switch in the ubershader (whose sidedness is fixed).
    fn flag(&mut self, flag: Flag) -> Option<Handle> {
        let value = match flag {
            Flag::LocalViewer => self.scene.local_viewer,
            Flag::TwoSide => self.scene.two_side,
            Flag::SeparateSpecular => self.scene.separate_specular,
        };
        if self.uber.is_some() {
            return self.uber_flag(flag);
        }
        self.general.then(|| self.b.boolean(value))
    }

    fn material(&mut self, side: Side) -> MaterialTerms {
        // A scene without a back material lights back faces with the front one.
        let side = if self.scene.back.is_none() {
            Side::Front
        } else {
            side
        };
        let diffuse = self.param(Param::Material(side, MaterialField::Diffuse));
        let a = self.b.swizzle(diffuse.h, &[3]);
        let alpha = self.b.clamp(a, 0.0, 1.0);
        MaterialTerms {
            ambient: self.rgb(Param::Material(side, MaterialField::Ambient)),
            diffuse: self.rgb(Param::Material(side, MaterialField::Diffuse)),
            specular: self.rgb(Param::Material(side, MaterialField::Specular)),
            emission: self.rgb(Param::Material(side, MaterialField::Emission)),
            shininess: self.param(Param::Material(side, MaterialField::Shininess)),
            alpha,
        }
    }

    /// Per-component `select(c, front, back)` of two materials; a term
    /// stays known where both faces agree (the select folds away).
    fn select_material(
        &mut self,
        c: Handle,
        f: &MaterialTerms,
        k: &MaterialTerms,
    ) -> MaterialTerms {
        let pick = |b: &mut Builder, x: Term, y: Term| {
            let h = b.select(c, x.h, y.h);
            let same = x.known.is_some() && h == x.h;
            Term {
                h,
                known: if same { x.known } else { None },
            }
        };
        let b = &mut self.b;
        MaterialTerms {
            ambient: pick(b, f.ambient, k.ambient),
            diffuse: pick(b, f.diffuse, k.diffuse),
            specular: pick(b, f.specular, k.specular),
            emission: pick(b, f.emission, k.emission),
            shininess: pick(b, f.shininess, k.shininess),
            alpha: b.select(c, f.alpha, k.alpha),
        }
    }

    /// The clip position and the colour.
    fn program(&mut self) -> (Handle, Handle) {
        let b = &mut self.b;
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
        // GL_RESCALE_NORMAL: f = 1 / |(m₃₁, m₃₂, m₃₃)|, the third row of
        // the inverse of the model-view's 3×3, which is the normal matrix's
        // third column.
        let rescale = |b: &mut Builder| {
            let third = b.push(Expr::Column(normal_matrix, 2));
            let squared = b.dot(third, third);
            b.unary(Unary::InverseSqrt, squared)
        };
        if self.scene.rescale_normal && !self.scene.normalize {
            let f = rescale(b);
            n = b.mul(n, f);
        }
        // The Approximate tier normalises per-fragment normals once, per
        // vertex, and interpolates them without renormalising.
        let approximate_per_fragment =
            self.approximate && self.scene.shading == Shading::PerFragment;
        // The Half tier needs a unit normal per vertex too: a longer one
        // would let `(n ⊙ ĥ)^s` overflow f16 (1.1^128 > 65504).
        let half_per_vertex = self.work == Scalar::F16 && self.scene.shading == Shading::PerVertex;
        if self.scene.normalize || approximate_per_fragment || half_per_vertex {
            n = normalize(b, n, self.fast);
        } else if self.uber.is_some() {
            let f = rescale(b);
            n = self.uber_normalize(n, f);
        }

        let two_side = self.scene.two_side || self.general;
        let color = match self.scene.shading {
            Shading::PerVertex => {
                let material = self.material(Side::Front);
                let front = self.shade(eye, n, &material);
                let front = self.b.push(Expr::Varying(front));
                if two_side {
                    let back_material = self.material(Side::Back);
                    let flipped = self.b.unary(Unary::Neg, n);
                    let back_n = self.face_normal(n, flipped);
                    let back = self.shade(eye, back_n, &back_material);
                    let back = self.b.push(Expr::Varying(back));
                    let use_front = self.use_front();
                    self.b.select(use_front, front, back)
                } else {
                    front
                }
            }
            Shading::PerFragment => {
                let eye = self.b.push(Expr::Varying(eye));
                let mut n = self.b.push(Expr::Varying(n));
                if !self.approximate {
                    n = normalize(&mut self.b, n, self.fast);
                }
                if let Some(map) = self.maps.normal {
                    n = self.normal_mapped(n, model_view, map);
                }
                if let Some(map) = self.maps.bump {
                    n = self.bumped(n, model_view, map);
                }
                let reflected = self.maps.environment.map(|map| self.reflected(eye, n, map));
                let lit = if two_side {
                    // One evaluation with the face's normal and material, not two.
                    let use_front = self.use_front();
                    let flipped = self.b.unary(Unary::Neg, n);
                    let back_n = self.face_normal(n, flipped);
                    let n = self.b.select(use_front, n, back_n);
                    let front = self.material(Side::Front);
                    let back = self.material(Side::Back);
                    let material = self.select_material(use_front, &front, &back);
                    let material = self.textured(material);
                    self.shade(eye, n, &material)
                } else {
                    let material = self.material(Side::Front);
                    let material = self.textured(material);
                    self.shade(eye, n, &material)
                };
                match reflected {
                    Some(environment) => self.add_environment(lit, environment),
                    None => lit,
                }
            }
        };
        let color = match self.scene.fog {
            _ if self.uber.is_some() => {
                let eye = self.b.push(Expr::Varying(eye));
                self.uber_fog(eye, color)
            }
            Some(fog) => {
                // Per fragment, from the interpolated eye-space position.
                let eye = self.b.push(Expr::Varying(eye));
                self.fog(&fog, eye, color)
            }
            None => color,
        };
        let color = match self.scene.output {
            crate::spec::Output::Linear => color,
            crate::spec::Output::Srgb => self.srgb_encoded(color),
        };
        (clip, color)
    }

    /// The back face's normal: `−n` with `two_side`, else `n` (only the
    /// general shader asks when the scene is one-sided).
    fn face_normal(&mut self, n: Handle, flipped: Handle) -> Handle {
        match self.flag(Flag::TwoSide) {
            Some(two_side) => self.b.select(two_side, flipped, n),
            None => flipped,
        }
    }

    /// Whether the fragment takes the front colour: `front_facing`, or
    /// always for a one-sided scene.
    fn use_front(&mut self) -> Handle {
        let facing = self.b.push(Expr::Builtin(Builtin::FrontFacing));
        match self.flag(Flag::TwoSide) {
            Some(two_side) => {
                let yes = self.b.boolean(true);
                self.b.select(two_side, facing, yes)
            }
            None => facing,
        }
    }
}
