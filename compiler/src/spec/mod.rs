//! The scene spec: the RON format users write, resolved to OpenGL's initial values.
//!
//! [`Scene`] is the checked, fully defaulted form every later stage reads. It is
//! produced only by [`parse`](fn@parse) (from text) or [`load`] (from a file), which run
//! [`check`](fn@check) so that every `Scene` obeys the invariants listed on [`check`](fn@check).

mod check;
mod error;
mod limits;
mod locate;
mod maps;
mod param;
mod parse;
mod raw;
pub(crate) mod schema;
mod suggest;

pub use check::check;
pub use error::{EXCERPT_CHARS, SpecError, SpecErrorKind};
pub use limits::{MAX_DEPTH, MAX_ELEMENTS, MAX_SPEC_BYTES};
pub use maps::{
    Address, ColorSpace, Environment, Filter, ImageFile, MAX_TEXTURE_SIZE, Map, Mipmaps, Output,
    Sampling, Slot, Source, Texture, Textures,
};
pub use param::{LightField, MaterialField, Param, Side};
pub use parse::{load, parse, parse_in, read};
pub use raw::{
    NormalizeMode, RawAbi, RawAttribute, RawAttributes, RawEntryPoints, RawFog, RawLight,
    RawMaterial, RawNormalize, RawRanges, RawScene, RawTextureBindings, RawTextures, RawTransforms,
    RawUniforms,
};

/// How often the lighting equation is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Deserialize)]
pub enum Shading {
    /// Gouraud: the colour is computed in the vertex stage and interpolated.
    #[default]
    PerVertex,
    /// The eye-space position and normal are interpolated, the normal is
    /// renormalised, and the colour is computed in the fragment stage.
    PerFragment,
}

/// The specular model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Deserialize)]
pub enum Model {
    /// OpenGL's fixed-function model: `(n ⊙ ĥ)^s` with the half vector.
    #[default]
    BlinnPhong,
    /// Phong's mirror lobe: `(reflect(−L, n) ⊙ V)^s`.
    Phong,
    /// Diffuse only: no specular term at all.
    Lambert,
    /// An energy-conserving Blinn-Phong: the specular lobe is weighted by
    /// `n ⊙ VP` like the diffuse term, and normalised by
    /// `π N(s)` (`lightc::brdf::normalization`), so the BRDF is
    /// reciprocal and reflects at most what arrives.
    NormalizedBlinnPhong,
}

/// How the shader trades accuracy for speed (`docs/accuracy.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Deserialize)]
pub enum Accuracy {
    /// Full f32 with every guard: GL's value to within f32 rounding
    /// everywhere, at every extreme the guards cover.
    #[default]
    Exact,
    /// `inverseSqrt` normalisation without overflow scaling, everything
    /// else as `Exact`: within 1/255 of GL except at extreme distances.
    Fast,
    /// `Fast`, plus Schlick's rational approximation of the powers and no
    /// renormalisation of the interpolated normal: the cheapest shader,
    /// with a broader highlight.
    Approximate,
    /// `Exact`'s operations with the per-light lighting arithmetic (the
    /// dot products of unit vectors, the half vector, the powers) in
    /// `f16`, for adapters with `SHADER_F16`; transforms, distances,
    /// attenuation and colours stay `f32`. WGSL and SPIR-V only.
    Half,
}

impl Accuracy {
    /// Every tier, in the order the docs list them.
    pub const ALL: [Accuracy; 4] = [
        Accuracy::Exact,
        Accuracy::Fast,
        Accuracy::Approximate,
        Accuracy::Half,
    ];

    /// The tier's name as the spec writes it.
    pub fn name(self) -> &'static str {
        match self {
            Accuracy::Exact => "Exact",
            Accuracy::Fast => "Fast",
            Accuracy::Approximate => "Approximate",
            Accuracy::Half => "Half",
        }
    }
}

/// A material: GL's `glMaterialfv` state for one face.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// `GL_AMBIENT`, initially (0.2, 0.2, 0.2, 1).
    pub ambient: [f64; 4],
    /// `GL_DIFFUSE`, initially (0.8, 0.8, 0.8, 1). Its alpha is the result's alpha.
    pub diffuse: [f64; 4],
    /// `GL_SPECULAR`, initially (0, 0, 0, 1).
    pub specular: [f64; 4],
    /// `GL_EMISSION`, initially (0, 0, 0, 1).
    pub emission: [f64; 4],
    /// `GL_SHININESS`, in [0, 128], initially 0.
    pub shininess: f64,
}

impl Material {
    /// A material that reflects nothing and emits nothing (alphas 1): the
    /// start for a case that lights one term at a time.
    pub const BLACK: Material = Material {
        ambient: [0.0, 0.0, 0.0, 1.0],
        diffuse: [0.0, 0.0, 0.0, 1.0],
        specular: [0.0, 0.0, 0.0, 1.0],
        emission: [0.0, 0.0, 0.0, 1.0],
        shininess: 0.0,
    };
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

/// What a light is: GL's point, or an area or line modelled as many points
/// ("an area light source modeled as many points").
#[derive(Clone, Debug, PartialEq, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub enum LightShape {
    /// One point at `position` (or a direction, with `w = 0`): GL's light.
    #[default]
    Point,
    /// A rectangle centred on `position`, with edges `u` and `v` (full
    /// lengths, eye space), sampled at the centres of a `samples.0 ×
    /// samples.1` grid.
    Area {
        /// The first edge.
        u: [f64; 3],
        /// The second edge.
        v: [f64; 3],
        /// Samples along `u` and along `v`.
        samples: (u32, u32),
    },
    /// A segment centred on `position` along `axis` (its full length),
    /// sampled at the centres of `samples` equal parts.
    Linear {
        /// The segment, end to end.
        axis: [f64; 3],
        /// Samples along it.
        samples: u32,
    },
}

impl LightShape {
    /// How many point lights it expands into.
    pub fn sample_count(&self) -> usize {
        match *self {
            LightShape::Point => 1,
            LightShape::Area {
                samples: (a, b), ..
            } => a as usize * b as usize,
            LightShape::Linear { samples, .. } => samples as usize,
        }
    }

    /// The offset of each sample from `position`, in eye space: cell
    /// centres, `((i + ½)/n − ½)` along each edge.
    pub fn offsets(&self) -> Vec<[f64; 3]> {
        let along = |i: u32, n: u32| (f64::from(i) + 0.5) / f64::from(n) - 0.5;
        match *self {
            LightShape::Point => vec![[0.0; 3]],
            LightShape::Area {
                u,
                v,
                samples: (nu, nv),
            } => {
                let mut out = Vec::new();
                for j in 0..nv {
                    for i in 0..nu {
                        let (a, b) = (along(i, nu), along(j, nv));
                        out.push([0, 1, 2].map(|k| a * u[k] + b * v[k]));
                    }
                }
                out
            }
            LightShape::Linear { axis, samples } => (0..samples)
                .map(|i| axis.map(|c| along(i, samples) * c))
                .collect(),
        }
    }
}

/// The most point lights one area or linear light may expand into.
pub const MAX_SAMPLES_PER_LIGHT: usize = 64;

/// The most point lights a scene may have once its area and linear lights
/// are expanded: each is a block of shader code, like a light.
pub const MAX_POINT_LIGHTS: usize = 64;

/// A light: GL's `glLightfv` state, in eye space.
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    /// `GL_POSITION`, homogeneous; `w == 0` is a directional light.
    pub position: [f64; 4],
    /// `GL_AMBIENT`, initially (0, 0, 0, 1).
    pub ambient: [f64; 4],
    /// `GL_DIFFUSE`: (1, 1, 1, 1) for light 0, (0, 0, 0, 1) otherwise.
    pub diffuse: [f64; 4],
    /// `GL_SPECULAR`: (1, 1, 1, 1) for light 0, (0, 0, 0, 1) otherwise.
    pub specular: [f64; 4],
    /// `GL_SPOT_DIRECTION`, initially (0, 0, −1).
    pub spot_direction: [f64; 3],
    /// `GL_SPOT_EXPONENT`, in [0, 128], initially 0.
    pub spot_exponent: f64,
    /// `GL_SPOT_CUTOFF` in degrees, in [0, 90] or exactly 180 (no spot), initially 180.
    pub spot_cutoff: f64,
    /// `GL_CONSTANT_ATTENUATION`, ≥ 0, initially 1.
    pub constant_attenuation: f64,
    /// `GL_LINEAR_ATTENUATION`, ≥ 0, initially 0.
    pub linear_attenuation: f64,
    /// `GL_QUADRATIC_ATTENUATION`, ≥ 0, initially 0.
    pub quadratic_attenuation: f64,
    /// A point (GL), or an area or linear light of many points whose
    /// ambient, diffuse and specular colours are shared out equally, so that
    /// together they carry this light's own.
    pub shape: LightShape,
}

impl Light {
    /// GL's initial state for light number `index`: light 0 alone is white.
    pub fn gl_default(index: usize) -> Light {
        let white = if index == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        Light {
            position: [0.0, 0.0, 1.0, 0.0],
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: white,
            specular: white,
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
            shape: LightShape::Point,
        }
    }

    /// Whether this is a directional light (`position.w == 0`).
    pub fn is_directional(&self) -> bool {
        self.position[3] == 0.0
    }

    /// Whether this light is a spotlight (`spot_cutoff != 180`).
    pub fn is_spot(&self) -> bool {
        self.spot_cutoff != 180.0
    }

    /// `cos(spot_cutoff)`, exact at the angles whose cosine is exact.
    ///
    /// `f64::cos(90°)` is 6.1e-17, not 0, which would move the edge of a
    /// 90° spot off the plane it belongs on; 0°, 60° and 90° are therefore
    /// returned exactly (1, 0.5 and 0).
    pub fn cos_cutoff(&self) -> f64 {
        cos_degrees(self.spot_cutoff)
    }
}

/// A checked scene with every field resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Where the colour is computed.
    pub shading: Shading,
    /// The specular model.
    pub model: Model,
    /// The accuracy tier.
    pub accuracy: Accuracy,
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`.
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE`.
    pub two_side: bool,
    /// `GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR`.
    pub separate_specular: bool,
    /// `GL_LIGHT_MODEL_AMBIENT`, initially (0.2, 0.2, 0.2, 1).
    pub scene_ambient: [f64; 4],
    /// `GL_NORMALIZE`: the eye-space normal is renormalised to unit length.
    pub normalize: bool,
    /// `GL_RESCALE_NORMAL` (GL 1.2 §2.10.3), written `normalize: Rescale`:
    /// the eye-space normal is multiplied by `f = 1 / |(m₃₁, m₃₂, m₃₃)|`,
    /// the third row of the inverse of the model-view's upper 3×3, which
    /// makes it unit again when the model-view scales uniformly. With
    /// `normalize` also set, normalising wins, as in GL.
    pub rescale_normal: bool,
    /// The default model-view matrix, column-major. Its last row is (0, 0, 0, 1)
    /// and its upper 3×3 is invertible.
    pub model_view: [[f64; 4]; 4],
    /// The front material.
    pub front: Material,
    /// The back material; `None` means the front material is used for back faces.
    pub back: Option<Material>,
    /// The lights, at most [`MAX_LIGHTS`].
    pub lights: Vec<Light>,
    /// The runtime parameters, sorted and without repeats: these fields
    /// become uniforms, and the values above are their initial values.
    pub dynamic: Vec<Param>,
    /// `GL_FOG`: `None` is GL's initial state, fog disabled.
    pub fog: Option<Fog>,
    /// The texture maps; none by default.
    pub textures: Textures,
    /// The shader ABI (`abi: (...)`); lightc's own by default.
    pub abi: crate::abi::Abi,
    /// How the colour is encoded on output: `Linear` (GL's, the default)
    /// or `Srgb`.
    pub output: Output,
    /// The declared input ranges (`ranges: (...)`); none by default, and
    /// then the shader assumes nothing about its inputs.
    pub ranges: Ranges,
}

/// The declared input ranges (`ranges: (...)`, `docs/spec-format.md`,
/// "Declared input ranges"): what the application promises about the
/// inputs it draws with, so that the compiler may drop each guard the
/// interval bounds prove unnecessary over them. Every field is optional; a
/// field left out promises nothing. Inputs outside a declared range are
/// the application's mistake: the shader is exact over the ranges, and
/// may be anything outside them.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Ranges {
    /// The object-space position attribute lies in this box: its least
    /// and greatest corners.
    pub position: Option<[[f64; 3]; 2]>,
    /// The object-space normal attribute's length lies in `[lo, hi]`
    /// (`(1, 1)`: unit normals, to f32 rounding).
    pub normal_length: Option<[f64; 2]>,
    /// The largest angle, in degrees, between the normals of the vertices
    /// of one primitive: what bounds the interpolated normal away from 0.
    pub normal_spread: Option<f64>,
    /// Every singular value of the model-view's upper 3×3 (its scale along
    /// any direction) lies in `[lo, hi]`.
    pub model_view_scale: Option<[f64; 2]>,
    /// The eye-space distance `|V|` of every point of every primitive
    /// drawn lies in `[lo, hi]`.
    pub eye_distance: Option<[f64; 2]>,
    /// The eye-space depth `−V.z` of every point of every primitive drawn
    /// lies in `[lo, hi]`.
    pub eye_depth: Option<[f64; 2]>,
}

impl Ranges {
    /// Whether the scene declares any range at all.
    pub fn any(&self) -> bool {
        *self != Ranges::default()
    }
}

/// How the fog factor `f` falls with the eye-space distance `c` (GL 2.1 §3.10).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Deserialize)]
pub enum FogMode {
    /// `GL_LINEAR`: `f = (end − c) / (end − start)`.
    Linear,
    /// `GL_EXP`, GL's initial mode: `f = exp(−density · c)`.
    #[default]
    Exp,
    /// `GL_EXP2`: `f = exp(−(density · c)²)`.
    Exp2,
}

/// GL's fog state (`glFog`): the colour a fragment fades into with distance.
///
/// The fog factor `f`, clamped to [0, 1], blends `C′ = f·C + (1 − f)·C_f`
/// on the rgb of the lit colour; alpha is unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    /// `GL_FOG_MODE`, initially `Exp`.
    pub mode: FogMode,
    /// `GL_FOG_DENSITY`, ≥ 0, initially 1 (`Exp`, `Exp2`).
    pub density: f64,
    /// `GL_FOG_START`, initially 0 (`Linear`).
    pub start: f64,
    /// `GL_FOG_END`, initially 1, not equal to `start` (`Linear`).
    pub end: f64,
    /// `GL_FOG_COLOR`, **C_f**, initially (0, 0, 0, 0); its alpha is unused.
    pub color: [f64; 4],
}

impl Default for Fog {
    /// GL's initial fog parameters.
    fn default() -> Self {
        Fog {
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
        }
    }
}

/// The most lights one scene may have.
///
/// OpenGL guarantees 8. Each light adds a fixed block of code to the shader,
/// and 32 keeps the worst-case shader comfortably inside every driver's limits.
pub const MAX_LIGHTS: usize = 32;

/// The largest magnitude of any number in a spec: 2¹²⁶ ≈ 8.5e37, a
/// quarter of `f32`'s range (`docs/spec-format.md`, "Value range").
///
/// Every value the shaders compute from spec values is a sum, difference
/// or product of a few of them; inside 2¹²⁶ the sums and differences
/// that matter (a light's point minus a vertex within [`MAX_VERTEX`], the
/// scaled normalisations, fog's `end − c`) stay finite in `f32`, as do the
/// constants the folder makes from them.
pub const MAX_MAGNITUDE: f64 = 8.507_059_173_023_462e37;

/// The largest magnitude of a colour component: 2¹⁰ = 1024, the range
/// OpenGL 2.1 §2.1.1 requires for colours ("only up to 2¹⁰").
///
/// A product of two colours is then at most 2²⁰, and times the largest
/// attenuation (2¹⁰⁰, [`MIN_ATTENUATION_DENOMINATOR`](crate::lighting::MIN_ATTENUATION_DENOMINATOR))
/// and the largest lobe weight still far inside `f32`, so no light's term
/// can be infinite and no `0 · ∞` can reach the sum.
pub const MAX_COLOUR: f64 = 1024.0;

/// The largest eye-space vertex coordinate for which lightc promises
/// finite intermediate values: 2¹²⁵ ≈ 4.3e37 (`docs/spec-format.md`,
/// "Value range"). A light's point within [`MAX_MAGNITUDE`] minus such a
/// vertex, and that vector's length, stay finite in `f32`.
pub const MAX_VERTEX: f64 = 4.253_529_586_511_731e37;

/// The identity matrix, the default `model_view`.
pub const IDENTITY: [[f64; 4]; 4] = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

impl Default for Scene {
    /// GL's initial lighting state: one white directional light along +z.
    fn default() -> Self {
        Scene {
            shading: Shading::PerVertex,
            model: Model::BlinnPhong,
            accuracy: Accuracy::Exact,
            local_viewer: false,
            two_side: false,
            separate_specular: false,
            scene_ambient: [0.2, 0.2, 0.2, 1.0],
            normalize: false,
            rescale_normal: false,
            model_view: IDENTITY,
            front: Material::default(),
            back: None,
            lights: vec![Light::gl_default(0)],
            dynamic: Vec::new(),
            fog: None,
            textures: Textures::default(),
            abi: crate::abi::Abi::default(),
            output: Output::Linear,
            ranges: Ranges::default(),
        }
    }
}

impl Scene {
    /// The material lighting back faces: `back`, or `front` when there is none.
    pub fn back_material(&self) -> &Material {
        self.back.as_ref().unwrap_or(&self.front)
    }

    /// Whether a field is a runtime parameter.
    pub fn is_dynamic(&self, param: Param) -> bool {
        self.dynamic.binary_search(&param).is_ok()
    }
}

/// `cos(degrees)`, exact at 0°, 60°, 90° and 180°.
pub fn cos_degrees(degrees: f64) -> f64 {
    match degrees {
        0.0 => 1.0,
        60.0 => 0.5,
        90.0 => 0.0,
        180.0 => -1.0,
        _ => degrees.to_radians().cos(),
    }
}
