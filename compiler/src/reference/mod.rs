//! An independent f64 reference model of the OpenGL 2.1 §2.14.1 lighting equation.
//!
//! This module is written straight from the equation (as reproduced in the
//! lecture in `seed/`), and it shares no code with the IR, the optimiser or the
//! interpreter. Its only job is to say what the right colour is, so that the
//! spec-to-IR step can be tested against it.
//!
//! The equation, for the material `*_cm`, the scene ambient `a_cs` and light
//! `i`'s colours `*_cli`, is
//!
//! ```text
//! c = e_cm
//!   + a_cm * a_cs
//!   + Σ_i att_i · spot_i · [ a_cm * a_cli
//!                          + (n ⊙ VP_pli) d_cm * d_cli
//!                          + f_i (n ⊙ ĥ_i)^s_rm s_cm * s_cli ]
//! ```
//!
//! where `x ⊙ y` is `max(x · y, 0)`. The guards that the equation leaves
//! implicit (zero-length vectors, zero attenuation denominators, `0^0`) are
//! the project's documented contract, and each one is called out where it is
//! applied.

pub mod texture;

use crate::Face;
use crate::spec::{Fog, FogMode, Light, LightShape, Material, Model, Output, Scene, Shading, Slot};
use crate::texture::Image;

/// A three-component f64 vector, the only vector type the reference uses.
type Vec3 = [f64; 3];

/// 2^-100, the floor on the `att_i` denominator (`lighting::MIN_ATTENUATION_DENOMINATOR`
/// says why it is not f32's least normal).
///
/// The floor makes a zero denominator (all three attenuation factors zero, or
/// a vertex on top of a light with only distance terms) give a huge but
/// finite `att_i` instead of infinity or NaN.
const MIN_ATTENUATION_DENOMINATOR: f64 = 7.888609052210118e-31;

/// Computes the lit colour `c` of the equation at one vertex (or fragment).
///
/// `position` and `normal` are in object space; `scene.model_view` carries the
/// position to the eye-space vertex `V`, and its inverse transpose carries the
/// normal to the eye-space `n`. `face` picks the front or back colour: with
/// `two_side`, the back colour uses `scene.back_material()` and `−n`; without
/// it, GL's one-sided lighting gives back faces exactly the front colour.
///
/// The result is RGBA: the rgb of `c` clamped to [0, 1] (or, with
/// `separate_specular`, the clamped primary plus the clamped specular sum,
/// clamped again), and the material's diffuse alpha clamped to [0, 1].
pub fn shade(scene: &Scene, position: [f64; 3], normal: [f64; 3], face: Face) -> [f64; 4] {
    shade_textured(scene, position, normal, &crate::Surface::default(), face)
}

/// [`shade`] at a texture coordinate, with the scene's own texels: the
/// texture maps modulate the material first. This is a fragment on its
/// own, as `lightc eval` evaluates one: its coordinate's derivatives are
/// zero, so every map is magnified and reads level 0 ([`shade_quad`]
/// evaluates fragments with derivatives).
///
/// The diffuse map's `T_d` multiplies `a_cm` and `d_cm` (RGB) and the
/// clamped alpha; the specular map's `T_s` multiplies `s_cm`. A normal map
/// replaces the (renormalised) normal `N̂` before the face is chosen:
/// with the eye-space tangent `T = MV₃ₓ₃ · t_obj` normalised to `T̂`, the
/// bitangent `B = w (N̂ × T̂)` (`w` the tangent's fourth component) and
/// the texel's tangent-space normal `t = 2 rgb − 1`,
/// `n′ = normalize(t.x T̂ + t.y B + t.z N̂)`.
pub fn shade_textured(
    scene: &Scene,
    position: [f64; 3],
    normal: [f64; 3],
    surface: &crate::Surface,
    face: Face,
) -> [f64; 4] {
    let textures = scene.textures.images();
    let fragment = Fragment {
        position,
        normal,
        surface: *surface,
    };
    shade_fragments(scene, &textures, &[fragment], face)[0]
}

/// One fragment's inputs: the object-space position, normal and surface
/// attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// The object-space position.
    pub position: [f64; 3],
    /// The object-space normal.
    pub normal: [f64; 3],
    /// The texture coordinate and tangent.
    pub surface: crate::Surface,
}

/// One fragment on its own (its derivatives zero: level 0, magnified)
/// with `textures` bound, as [`shade_quad`] takes them.
pub fn shade_fragment(
    scene: &Scene,
    textures: &[Image],
    fragment: &Fragment,
    face: Face,
) -> [f64; 4] {
    shade_fragments(scene, textures, std::slice::from_ref(fragment), face)[0]
}

/// The colours of a 2 × 2 quad of fragments (lane order `(x, y)`,
/// `(x + 1, y)`, `(x, y + 1)`, `(x + 1, y + 1)`) with `textures` bound (in
/// binding order: the scene's maps diffuse, specular, normal, bump,
/// environment, those it has). A map's coordinate has the screen-space
/// derivatives the lanes' differences give: `∂/∂x` along each lane's row,
/// `∂/∂y` along its column.
pub fn shade_quad(
    scene: &Scene,
    textures: &[Image],
    lanes: &[Fragment; 4],
    face: Face,
) -> [[f64; 4]; 4] {
    let out = shade_fragments(scene, textures, lanes, face);
    [out[0], out[1], out[2], out[3]]
}

/// A lane's derivatives of `values` (one per lane): zero for one lane,
/// else the row's and the column's differences.
fn lane_derivatives<const N: usize>(values: &[[f64; N]], k: usize) -> ([f64; N], [f64; N]) {
    if values.len() == 1 {
        return ([0.0; N], [0.0; N]);
    }
    let row = k & 2;
    let column = k & 1;
    (
        std::array::from_fn(|c| values[row | 1][c] - values[row][c]),
        std::array::from_fn(|c| values[column | 2][c] - values[column][c]),
    )
}

/// The bound maps: each slot's image and sampling declaration.
struct Maps<'a> {
    scene: &'a Scene,
    images: Vec<(Slot, &'a Image)>,
}

impl Maps<'_> {
    fn image(&self, slot: Slot) -> Option<&Image> {
        self.images
            .iter()
            .find(|(s, _)| *s == slot)
            .map(|(_, i)| *i)
    }

    /// The 2D map in `slot` sampled at `uv` with derivatives `duv`.
    fn sample(&self, slot: Slot, uv: [f64; 2], duv: ([f64; 2], [f64; 2])) -> Option<[f64; 4]> {
        let map = self.scene.textures.map(slot)?;
        let image = self.image(slot)?;
        Some(texture::map(image, &map.sampling, uv, duv.0, duv.1))
    }
}

/// The colours of one fragment or of a 2 × 2 quad.
fn shade_fragments(
    scene: &Scene,
    textures: &[Image],
    lanes: &[Fragment],
    face: Face,
) -> Vec<[f64; 4]> {
    let maps = Maps {
        scene,
        images: scene.textures.slots().into_iter().zip(textures).collect(),
    };
    let texcoords: Vec<[f64; 2]> = lanes.iter().map(|l| l.surface.texcoord).collect();
    let mut eye = Vec::with_capacity(lanes.len());
    let mut normals = Vec::with_capacity(lanes.len());
    for (k, lane) in lanes.iter().enumerate() {
        // The eye-space vertex V = (MV · (p, 1)).xyz; MV is affine, so w stays 1.
        eye.push(transform_point(&scene.model_view, lane.position));
        let duv = lane_derivatives(&texcoords, k);
        normals.push(eye_normal(scene, &maps, lane.normal, &lane.surface, duv));
    }
    // Mirror reflection, before the face flips n, which R does not see.
    let reflections: Vec<Vec3> = (0..lanes.len())
        .map(|k| {
            let i = safe_normalize(eye[k]);
            reflect(i, normals[k])
        })
        .collect();
    (0..lanes.len())
        .map(|k| {
            let mirror = scene.textures.environment.as_ref().map(|environment| {
                let (dx, dy) = lane_derivatives(&reflections, k);
                let image = maps.image(Slot::Environment).expect("bound with the scene");
                let e = texture::cube(image, &environment.sampling, reflections[k], dx, dy);
                mul(rgb(scene.textures.reflectivity), rgb(e))
            });
            let duv = lane_derivatives(&texcoords, k);
            let lit = lit_colour(
                scene,
                &maps,
                eye[k],
                normals[k],
                texcoords[k],
                duv,
                mirror,
                face,
            );
            match scene.output {
                Output::Linear => lit,
                Output::Srgb => {
                    let encode = |c: f64| {
                        if c > 0.003_130_8 {
                            1.055 * c.powf(1.0 / 2.4) - 0.055
                        } else {
                            12.92 * c
                        }
                    };
                    [encode(lit[0]), encode(lit[1]), encode(lit[2]), lit[3]]
                }
            }
        })
        .collect()
}

/// The lit, mirrored and fogged colour at one fragment.
#[allow(clippy::too_many_arguments)]
fn lit_colour(
    scene: &Scene,
    maps: &Maps<'_>,
    v: Vec3,
    n: Vec3,
    texcoord: [f64; 2],
    duv: ([f64; 2], [f64; 2]),
    mirror: Option<Vec3>,
    face: Face,
) -> [f64; 4] {
    let mut n = n;
    // Two-sided lighting lights back faces with the back material and −n;
    // one-sided lighting lights them exactly like front faces.
    let material: &Material = if face == Face::Back && scene.two_side {
        n = neg(n);
        scene.back_material()
    } else {
        &scene.front
    };
    let m = material_terms(material, maps, texcoord, duv);

    // The eye vector VP_e: towards the eye at the origin for a local viewer,
    // and (0, 0, 1) for the infinite viewer.
    let eye = if scene.local_viewer {
        safe_normalize(neg(v))
    } else {
        [0.0, 0.0, 1.0]
    };

    // The light-independent terms: emission e_cm plus global ambient a_cm * a_cs.
    let mut primary = add(m.e_cm, mul(m.a_cm, rgb(scene.scene_ambient)));
    let mut secondary = [0.0; 3];

    // Area and linear lights are many points ("12 point light sources
    // model an area light"), each with an equal share of the colours.
    let points: Vec<Light> = scene.lights.iter().flat_map(points_of).collect();
    for light in &points {
        let (lit, highlight) = light_term(scene.model, &m, light, v, n, eye);
        primary = add(primary, lit);
        secondary = add(secondary, highlight);
    }

    // c is clamped to [0, 1]; GL_SEPARATE_SPECULAR_COLOR clamps the primary
    // and specular sums apart and then their sum.
    let colour = if scene.separate_specular {
        clamp01(add(clamp01(primary), clamp01(secondary)))
    } else {
        clamp01(add(primary, secondary))
    };
    // The environment's ρ ⊙ E is added to the clamped colour, and the sum
    // clamped again.
    let colour = match mirror {
        Some(mirror) => clamp01(add(colour, mirror)),
        None => colour,
    };
    // Fog blends that towards the fog colour by the distance to the eye.
    let colour = match &scene.fog {
        Some(fog) => fogged(fog, colour, length(v)),
        None => colour,
    };

    // The alpha of c is the material's (and the diffuse map's).
    [colour[0], colour[1], colour[2], m.alpha]
}

/// The eye-space normal `n = (MV₃ₓ₃)^-T · n_obj`, rescaled when
/// GL_RESCALE_NORMAL is on, renormalised when GL_NORMALIZE is on, and
/// always per fragment; then replaced by the normal map's and perturbed by
/// the bump map's, where the scene has them (sampled at the texture
/// coordinate, with its derivatives `duv`).
fn eye_normal(
    scene: &Scene,
    maps: &Maps<'_>,
    normal: Vec3,
    surface: &crate::Surface,
    duv: ([f64; 2], [f64; 2]),
) -> Vec3 {
    let mv = &scene.model_view;
    let mut n = mul3(&inverse_transpose3(mv), normal);
    if scene.rescale_normal {
        n = scale(rescale_factor(mv), n);
    }
    if scene.normalize || scene.shading == Shading::PerFragment {
        n = safe_normalize(n);
    }
    if let Some(c) = maps.sample(Slot::Normal, surface.texcoord, duv) {
        n = normal_mapped(c, n, eye_tangent(mv, surface.tangent), surface);
    }
    if let Some(image) = maps.image(Slot::Bump) {
        let t_hat = eye_tangent(mv, surface.tangent);
        let [w, h] = image.size().map(f64::from);
        let [u, v] = surface.texcoord;
        let height = |du: f64, dv: f64| {
            maps.sample(Slot::Bump, [u + du, v + dv], duv)
                .expect("a bump map")[0]
        };
        let slopes = [
            height(1.0 / w, 0.0) - height(-1.0 / w, 0.0),
            height(0.0, 1.0 / h) - height(0.0, -1.0 / h),
        ];
        n = bumped(
            slopes,
            scene.textures.bump_scale,
            n,
            t_hat,
            surface.tangent[3],
        );
    }
    n
}

/// The unit eye-space tangent `T̂ = normalize(MV₃ₓ₃ · t_obj)`: the tangent
/// lies in the surface, so the model-view carries it.
fn eye_tangent(mv: &[[f64; 4]; 4], [tx, ty, tz, _]: [f64; 4]) -> Vec3 {
    let columns = [0, 1, 2].map(|c| [mv[c][0], mv[c][1], mv[c][2]]);
    safe_normalize(mul3(&columns, [tx, ty, tz]))
}

/// The normal map's `n′ = normalize(t.x T̂ + t.y B + t.z N̂)` for its
/// sample `c`, with the bitangent `B = w (N̂ × T̂)` and the texel's
/// tangent-space normal `t = 2 rgb − 1`.
fn normal_mapped(c: [f64; 4], n: Vec3, t_hat: Vec3, surface: &crate::Surface) -> Vec3 {
    let b = scale(surface.tangent[3], cross(n, t_hat));
    let t = [0, 1, 2].map(|k| 2.0 * c[k] - 1.0);
    safe_normalize(add(add(scale(t[0], t_hat), scale(t[1], b)), scale(t[2], n)))
}

/// Blinn's bump mapping, `N′ = N + h_u (N × T) + h_v (S × N)`, in the
/// right-handed frame `S = T̂`, `T = N̂ × T̂`, `N = N̂`; the slopes are
/// central differences of the height field's red channel one level-0
/// texel either side, scaled by `k`: `h_u` along `+u` and `h_v` along
/// `N̂ × T̂`, which is `−v` for `w = 1` (`B = w N̂ × T̂` points up the image)
/// and `+v` for `w = −1`. `slopes` holds the two differences
/// `h(u + 1/W) − h(u − 1/W)` and `h(v + 1/H) − h(v − 1/H)`.
fn bumped(slopes: [f64; 2], k: f64, n: Vec3, t_hat: Vec3, w: f64) -> Vec3 {
    let s = t_hat;
    let t = cross(n, s);
    let h_u = k * slopes[0] / 2.0;
    let h_v = -w * k * slopes[1] / 2.0;
    safe_normalize(add(
        add(n, scale(h_u, cross(n, t))),
        scale(h_v, cross(s, n)),
    ))
}

/// The material's terms at one point, modulated by the texture maps.
struct MaterialTerms {
    /// The ambient colour `a_cm`, times the diffuse map's rgb.
    a_cm: Vec3,
    /// The diffuse colour `d_cm`, times the diffuse map's rgb.
    d_cm: Vec3,
    /// The specular colour `s_cm`, times the specular map's rgb.
    s_cm: Vec3,
    /// The emission `e_cm`.
    e_cm: Vec3,
    /// The specular exponent `s_rm`.
    shininess: f64,
    /// The alpha of `c`: the diffuse alpha, clamped to [0, 1], times the
    /// diffuse map's alpha.
    alpha: f64,
}

/// The terms of `material` at `texcoord`, from the maps' samples there
/// (white where the scene has no map).
fn material_terms(
    material: &Material,
    maps: &Maps<'_>,
    texcoord: [f64; 2],
    duv: ([f64; 2], [f64; 2]),
) -> MaterialTerms {
    let t_d = maps
        .sample(Slot::Diffuse, texcoord, duv)
        .unwrap_or([1.0; 4]);
    let t_s = maps
        .sample(Slot::Specular, texcoord, duv)
        .unwrap_or([1.0; 4]);
    MaterialTerms {
        a_cm: mul(rgb(material.ambient), rgb(t_d)),
        d_cm: mul(rgb(material.diffuse), rgb(t_d)),
        s_cm: mul(rgb(material.specular), rgb(t_s)),
        e_cm: rgb(material.emission),
        shininess: material.shininess,
        alpha: material.diffuse[3].clamp(0.0, 1.0) * t_d[3],
    }
}

/// One point light's share of the sum, weighted by `att_i · spot_i`: its
/// ambient and diffuse terms for the primary colour, and its specular
/// term for the secondary.
fn light_term(
    model: Model,
    m: &MaterialTerms,
    light: &Light,
    v: Vec3,
    n: Vec3,
    eye: Vec3,
) -> (Vec3, Vec3) {
    let (vp, att) = direction_and_attenuation(light, v);
    let spot = spot_factor(light, vp);

    // The diffuse factor n ⊙ VP_pli, and f_i, which is 1 exactly when it
    // is non-zero (a surface facing away from the light has no highlight).
    let n_dot_vp = dot(n, vp).max(0.0);
    let f = if n_dot_vp > 0.0 { 1.0 } else { 0.0 };

    // The bracket's three terms: ambient a_cm * a_cli, diffuse
    // (n ⊙ VP_pli) d_cm * d_cli, and specular f_i (…)^s_rm s_cm * s_cli.
    let ambient = mul(m.a_cm, rgb(light.ambient));
    let diffuse = scale(n_dot_vp, mul(m.d_cm, rgb(light.diffuse)));
    let specular = if model == Model::Lambert {
        [0.0; 3]
    } else {
        let factor = specular_factor(model, n, vp, eye, m.shininess, n_dot_vp);
        scale(f * factor, mul(m.s_cm, rgb(light.specular)))
    };

    // Each light's bracket is weighted by att_i · spot_i.
    let weight = att * spot;
    (
        scale(weight, add(ambient, diffuse)),
        scale(weight, specular),
    )
}

/// The unit vector `VP_pli` from the vertex `v` to the light, and `att_i`:
/// 1 for a directional light (`w == 0`), otherwise the reciprocal of
/// `k0 + k1·d + k2·d²` with `d = ‖VP_pli‖`, floored against zero.
fn direction_and_attenuation(light: &Light, v: Vec3) -> (Vec3, f64) {
    let p = light.position;
    if light.is_directional() {
        return (safe_normalize([p[0], p[1], p[2]]), 1.0);
    }
    let pe = [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
    let to_light = sub(pe, v);
    let d = length(to_light);
    let denominator = light.constant_attenuation
        + light.linear_attenuation * d
        + light.quadratic_attenuation * d * d;
    (
        safe_normalize(to_light),
        1.0 / denominator.max(MIN_ATTENUATION_DENOMINATOR),
    )
}

/// `spot_i`: 1 without a spot (cutoff 180); otherwise `(PV ⊙ ŝ)^s_rl`
/// inside the cone, where `PV · ŝ ≥ cos(c_rl)` (the edge is inside), and 0
/// outside it.
fn spot_factor(light: &Light, vp: Vec3) -> f64 {
    if !light.is_spot() {
        return 1.0;
    }
    let pv = neg(vp);
    let s_hat = safe_normalize(light.spot_direction);
    let c = dot(pv, s_hat);
    if c >= light.cos_cutoff() {
        glpow(c.max(0.0), light.spot_exponent)
    } else {
        0.0
    }
}

/// The specular factor: `(n ⊙ ĥ_i)^s_rm` for Blinn-Phong (GL), with
/// `h_i = VP_pli + VP_e`; `(r ⊙ VP_e)^s_rm` for Phong, with `r` the mirror
/// of `−VP_pli` about `n`; and nothing for Lambert.
fn specular_factor(
    model: Model,
    n: Vec3,
    vp: Vec3,
    eye: Vec3,
    shininess: f64,
    n_dot_vp: f64,
) -> f64 {
    match model {
        Model::BlinnPhong => {
            let h_hat = safe_normalize(add(vp, eye));
            glpow(dot(n, h_hat).max(0.0), shininess)
        }
        Model::Phong => {
            let r = reflect(neg(vp), n);
            glpow(dot(r, eye).max(0.0), shininess)
        }
        Model::Lambert => 0.0,
        // π N(s) (n ⊙ ĥ)^s, weighted by n ⊙ VP like the diffuse term.
        Model::NormalizedBlinnPhong => {
            let h_hat = safe_normalize(add(vp, eye));
            let lobe = glpow(dot(n, h_hat).max(0.0), shininess);
            n_dot_vp * std::f64::consts::PI * crate::brdf::normalization(shininess) * lobe
        }
    }
}

/// Fog (GL 2.1 §3.10): `C′ = f C + (1 − f) C_f` on rgb, with `f` from the
/// eye-space distance `|V|` and `C_f` clamped to [0, 1] as glFog does.
fn fogged(fog: &Fog, colour: Vec3, distance: f64) -> Vec3 {
    let f = fog_factor(fog, distance);
    let c_f = clamp01(rgb(fog.color));
    add(scale(f, colour), scale(1.0 - f, c_f))
}

/// GL's fog factor at eye-space distance `c`, clamped to [0, 1]:
/// `(end − c)/(end − start)`, `exp(−density · c)` or `exp(−(density · c)²)`.
fn fog_factor(fog: &Fog, c: f64) -> f64 {
    let f = match fog.mode {
        FogMode::Linear => (fog.end - c) / (fog.end - fog.start),
        FogMode::Exp => (-fog.density * c).exp(),
        FogMode::Exp2 => (-(fog.density * c).powi(2)).exp(),
    };
    f.clamp(0.0, 1.0)
}

/// GL's power for `(n ⊙ ĥ)^s_rm` and `(PV ⊙ ŝ)^s_rl`: `x^0` is 1 for every
/// `x` (GL's `0^0 = 1`), a non-positive base with a positive exponent is 0,
/// and otherwise it is `x.powf(s)`.
fn glpow(x: f64, s: f64) -> f64 {
    if s == 0.0 {
        1.0
    } else if x <= 0.0 {
        0.0
    } else {
        x.powf(s)
    }
}

/// The vertex position transform `V = (MV · (p, 1)).xyz`, for a column-major
/// affine `MV` (`mv[c][r]` is column `c`, row `r`).
fn transform_point(mv: &[[f64; 4]; 4], p: Vec3) -> Vec3 {
    let mut out = [0.0; 3];
    for (r, slot) in out.iter_mut().enumerate() {
        *slot = mv[0][r] * p[0] + mv[1][r] * p[1] + mv[2][r] * p[2] + mv[3][r];
    }
    out
}

/// The normal matrix `(MV₃ₓ₃)^-T` that carries `n`, as three columns.
///
/// With `a0, a1, a2` the columns of the upper 3×3, the rows of its inverse are
/// `a1 × a2`, `a2 × a0` and `a0 × a1` over the determinant `a0 · (a1 × a2)`,
/// and those rows are the columns of the inverse transpose.
fn inverse_transpose3(mv: &[[f64; 4]; 4]) -> [Vec3; 3] {
    let a0 = [mv[0][0], mv[0][1], mv[0][2]];
    let a1 = [mv[1][0], mv[1][1], mv[1][2]];
    let a2 = [mv[2][0], mv[2][1], mv[2][2]];
    let c0 = cross(a1, a2);
    let c1 = cross(a2, a0);
    let c2 = cross(a0, a1);
    let det = dot(a0, c0);
    [
        scale(1.0 / det, c0),
        scale(1.0 / det, c1),
        scale(1.0 / det, c2),
    ]
}

/// A 3×3 matrix given as columns times a vector, for `n = Nm · n_obj`.
fn mul3(columns: &[Vec3; 3], x: Vec3) -> Vec3 {
    add(
        add(scale(x[0], columns[0]), scale(x[1], columns[1])),
        scale(x[2], columns[2]),
    )
}

/// The mirror direction `r = i − 2 (n · i) n`, for the Phong term and
/// the environment's reflection.
fn reflect(i: Vec3, n: Vec3) -> Vec3 {
    sub(i, scale(2.0 * dot(n, i), n))
}

/// GL_RESCALE_NORMAL's factor (GL 1.2 §2.10.3): `f = 1 / √(m₃₁² + m₃₂² +
/// m₃₃²)`, where `m_ij` are the entries (row `i`, column `j`) of the
/// inverse of the model-view's upper 3×3, `M⁻¹`. The third row of `M⁻¹`
/// is the cross product of `M`'s first two columns over `det M`
/// (`M⁻¹ = adj(M) / det M`).
fn rescale_factor(mv: &[[f64; 4]; 4]) -> f64 {
    let a0 = [mv[0][0], mv[0][1], mv[0][2]];
    let a1 = [mv[1][0], mv[1][1], mv[1][2]];
    let a2 = [mv[2][0], mv[2][1], mv[2][2]];
    let det = dot(a0, cross(a1, a2));
    let third_row = scale(1.0 / det, cross(a0, a1));
    1.0 / length(third_row)
}

/// The unit vectors `VP_pli`, `VP_e`, `ĥ_i` and `ŝ_dli`: `v / |v|`, or 0 when
/// `v` has zero length (a vertex on a light, or a half vector that cancels).
fn safe_normalize(v: Vec3) -> Vec3 {
    let len = length(v);
    if len == 0.0 {
        [0.0; 3]
    } else {
        scale(1.0 / len, v)
    }
}

/// The length `‖v‖`, as in the distance `‖VP_pli‖` of `att_i`.
fn length(v: Vec3) -> f64 {
    dot(v, v).sqrt()
}

/// The dot product behind every `⊙` of the equation (before its `max(·, 0)`).
fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The cross product, used for the cofactors of the normal matrix.
fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Component-wise sum, as in the `+` between the equation's terms.
fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// Component-wise difference, as in `VP_pli = P_pli − V`.
fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Component-wise product, the `*` of `a_cm * a_cli` and the other colour pairs.
fn mul(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// A scalar times a vector, as in `att_i · spot_i · […]`.
fn scale(k: f64, v: Vec3) -> Vec3 {
    [k * v[0], k * v[1], k * v[2]]
}

/// The negation used for `PV = −VP_pli`, the eye direction `−V` and the back face's `−n`.
fn neg(v: Vec3) -> Vec3 {
    [-v[0], -v[1], -v[2]]
}

/// The rgb part of an RGBA colour; the equation's colour terms are rgb only.
fn rgb(c: [f64; 4]) -> Vec3 {
    [c[0], c[1], c[2]]
}

/// The final clamp of `c` to [0, 1], per component.
fn clamp01(v: Vec3) -> Vec3 {
    [
        v[0].clamp(0.0, 1.0),
        v[1].clamp(0.0, 1.0),
        v[2].clamp(0.0, 1.0),
    ]
}

/// The point lights an area or linear light stands for: one per cell of
/// its grid, at the cell's centre, each with `1/N` of the light's ambient,
/// diffuse and specular colour (alpha untouched) and the light's own
/// spot and attenuation.
fn points_of(light: &Light) -> Vec<Light> {
    let centre = |light: &Light| {
        let p = light.position;
        [p[0] / p[3], p[1] / p[3], p[2] / p[3]]
    };
    let mut grid: Vec<[f64; 3]> = Vec::new();
    match light.shape {
        LightShape::Point => return vec![light.clone()],
        LightShape::Area {
            u,
            v,
            samples: (nu, nv),
        } => {
            let c = centre(light);
            for j in 0..nv {
                for i in 0..nu {
                    // Cell centres, from −½ to ½ of each edge.
                    let a = (f64::from(i) + 0.5) / f64::from(nu) - 0.5;
                    let b = (f64::from(j) + 0.5) / f64::from(nv) - 0.5;
                    grid.push([
                        c[0] + a * u[0] + b * v[0],
                        c[1] + a * u[1] + b * v[1],
                        c[2] + a * u[2] + b * v[2],
                    ]);
                }
            }
        }
        LightShape::Linear { axis, samples } => {
            let c = centre(light);
            for i in 0..samples {
                let a = (f64::from(i) + 0.5) / f64::from(samples) - 0.5;
                grid.push([c[0] + a * axis[0], c[1] + a * axis[1], c[2] + a * axis[2]]);
            }
        }
    }
    let share = 1.0 / grid.len() as f64;
    let part = |c: [f64; 4]| [c[0] * share, c[1] * share, c[2] * share, c[3]];
    grid.into_iter()
        .map(|p| Light {
            position: [p[0], p[1], p[2], 1.0],
            ambient: part(light.ambient),
            diffuse: part(light.diffuse),
            specular: part(light.specular),
            shape: LightShape::Point,
            ..light.clone()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::Light;

    /// The tolerance for hand-computed values, a few ulps of headroom at 1.
    const TOLERANCE: f64 = 1e-12;

    /// Asserts that two colours agree to within [`TOLERANCE`] per component.
    #[track_caller]
    fn assert_close(got: [f64; 4], want: [f64; 4]) {
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            assert!(
                g.is_finite() && (g - w).abs() <= TOLERANCE,
                "component {i}: got {got:?}, want {want:?}"
            );
        }
    }

    /// A scene with no ambient, emission or default light: only what a test adds shows.
    fn dark_scene() -> Scene {
        Scene {
            scene_ambient: [0.0, 0.0, 0.0, 1.0],
            front: Material {
                ambient: [0.0, 0.0, 0.0, 1.0],
                diffuse: [0.0, 0.0, 0.0, 1.0],
                specular: [0.0, 0.0, 0.0, 1.0],
                emission: [0.0, 0.0, 0.0, 1.0],
                shininess: 0.0,
            },
            lights: Vec::new(),
            ..Scene::default()
        }
    }

    /// A white light (diffuse and specular 1, no ambient) at `position`.
    fn white_light(position: [f64; 4]) -> Light {
        Light {
            position,
            ..Light::gl_default(0)
        }
    }

    #[test]
    fn gl_defaults_facing_the_light() {
        // 0 emission + 0.2·0.2 global ambient + 0.8·1·1 diffuse; no specular (s_cm = 0).
        let got = shade(&Scene::default(), [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
        assert_close(got, [0.84, 0.84, 0.84, 1.0]);
    }

    #[test]
    fn gl_defaults_facing_away() {
        // n ⊙ VP is 0, so only the global ambient 0.2·0.2 remains.
        let got = shade(&Scene::default(), [0.0; 3], [0.0, 0.0, -1.0], Face::Front);
        assert_close(got, [0.04, 0.04, 0.04, 1.0]);
    }

    #[test]
    fn lambert_has_diffuse_only() {
        let mut scene = dark_scene();
        scene.model = Model::Lambert;
        scene.front.diffuse = [0.4, 0.6, 0.8, 0.5];
        scene.front.specular = [1.0; 4];
        scene.front.shininess = 1.0;
        scene.lights.push(white_light([0.0, 0.0, 1.0, 0.0]));
        // n · VP = 0.5 exactly, and the white specular is ignored.
        let n = [0.0, 3.0f64.sqrt() / 2.0, 0.5];
        let got = shade(&scene, [0.0; 3], n, Face::Front);
        assert_close(got, [0.2, 0.3, 0.4, 0.5]);

        // The same scene under Blinn-Phong adds the highlight (n ⊙ ĥ)^1 = 0.5,
        // since ĥ = (0, 0, 1).
        scene.model = Model::BlinnPhong;
        let blinn = shade(&scene, [0.0; 3], n, Face::Front);
        assert_close(blinn, [0.7, 0.8, 0.9, 0.5]);
    }

    #[test]
    fn blinn_and_phong_lobes() {
        let mut scene = dark_scene();
        scene.front.specular = [1.0; 4];
        scene.front.shininess = 2.0;
        // VP = (0, 0.6, 0.8), n = E = (0, 0, 1).
        scene.lights.push(white_light([0.0, 3.0, 4.0, 0.0]));
        // Blinn: ĥ = (0, 0.6, 1.8)/√3.6, so (n ⊙ ĥ)² = 3.24/3.6 = 0.9.
        let blinn = shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
        assert_close(blinn, [0.9, 0.9, 0.9, 1.0]);
        // Phong: r = (0, −0.6, 0.8), so (r ⊙ E)² = 0.64.
        scene.model = Model::Phong;
        let phong = shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
        assert_close(phong, [0.64, 0.64, 0.64, 1.0]);
    }

    #[test]
    fn spot_edge_is_inside() {
        let mut scene = dark_scene();
        scene.front.ambient = [1.0; 4];
        // A 90° spot at the origin pointing down −z, whose only visible term is
        // its ambient (0.5): spot_i · att_i · 0.5 with att_i = 1.
        scene.lights.push(Light {
            position: [0.0, 0.0, 0.0, 1.0],
            ambient: [0.5, 0.5, 0.5, 1.0],
            spot_cutoff: 90.0,
            spot_exponent: 0.0,
            ..Light::gl_default(1)
        });
        // At (1, 0, 0) the vertex is in the spot's plane: PV · ŝ = 0 = cos(90°) exactly.
        let edge = shade(&scene, [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], Face::Front);
        assert_close(edge, [0.5, 0.5, 0.5, 1.0]);
        // Just behind the plane, PV · ŝ < 0 and the spot is dark.
        let outside = shade(&scene, [1.0, 0.0, 0.001], [0.0, 0.0, 1.0], Face::Front);
        assert_close(outside, [0.0, 0.0, 0.0, 1.0]);
        // Just in front, inside the cone.
        let inside = shade(&scene, [1.0, 0.0, -0.001], [0.0, 0.0, 1.0], Face::Front);
        assert_close(inside, [0.5, 0.5, 0.5, 1.0]);
    }

    #[test]
    fn spot_exponent_on_axis_and_off() {
        let mut scene = dark_scene();
        scene.front.ambient = [1.0; 4];
        scene.lights.push(Light {
            position: [0.0, 0.0, 0.0, 1.0],
            ambient: [1.0, 1.0, 1.0, 1.0],
            spot_cutoff: 60.0,
            spot_exponent: 2.0,
            spot_direction: [0.0, 0.0, -7.0],
            ..Light::gl_default(1)
        });
        // On the axis, PV · ŝ = 1 and 1² = 1.
        let on_axis = shade(&scene, [0.0, 0.0, -2.0], [0.0, 0.0, 1.0], Face::Front);
        assert_close(on_axis, [1.0, 1.0, 1.0, 1.0]);
        // At (0, 3, −4), PV · ŝ = 0.8 ≥ 0.5, and 0.8² = 0.64.
        let off_axis = shade(&scene, [0.0, 3.0, -4.0], [0.0, 0.0, 1.0], Face::Front);
        assert_close(off_axis, [0.64, 0.64, 0.64, 1.0]);
        // At (0, 4, −3), PV · ŝ = 0.6 still inside: 0.36.
        let wide = shade(&scene, [0.0, 4.0, -3.0], [0.0, 0.0, 1.0], Face::Front);
        assert_close(wide, [0.36, 0.36, 0.36, 1.0]);
        // At (0, 4, −2), PV · ŝ = 2/√20 ≈ 0.447 < 0.5: outside the 60° cone.
        let outside = shade(&scene, [0.0, 4.0, -2.0], [0.0, 0.0, 1.0], Face::Front);
        assert_close(outside, [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn shininess_zero_gives_full_specular_where_lit() {
        let mut scene = dark_scene();
        scene.front.specular = [0.3, 0.2, 0.1, 1.0];
        scene.lights.push(Light {
            specular: [0.5, 1.0, 1.0, 1.0],
            ..white_light([1.0, 0.0, 0.0, 0.0])
        });
        // n = (1, 0, −1): n · VP = 1 > 0 so f_i = 1, and n · ĥ = 0 exactly,
        // so the specular factor is GL's 0^0 = 1: s_cm * s_cli = (0.15, 0.2, 0.1).
        let lit = shade(&scene, [0.0; 3], [1.0, 0.0, -1.0], Face::Front);
        assert_close(lit, [0.15, 0.2, 0.1, 1.0]);
        // A normal facing away has f_i = 0, so no specular even with 0^0.
        let unlit = shade(&scene, [0.0; 3], [-1.0, 0.0, 0.0], Face::Front);
        assert_close(unlit, [0.0, 0.0, 0.0, 1.0]);
        // With a positive shininess, 0^s is 0.
        scene.front.shininess = 5.0;
        let shiny = shade(&scene, [0.0; 3], [1.0, 0.0, -1.0], Face::Front);
        assert_close(shiny, [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn half_vector_zero_when_light_opposes_the_infinite_eye() {
        let mut scene = dark_scene();
        scene.front.diffuse = [0.5, 0.5, 0.5, 1.0];
        scene.front.specular = [1.0; 4];
        scene.front.shininess = 10.0;
        // VP = (0, 0, −1) and E = (0, 0, 1): h = 0, so ĥ = 0 and (n ⊙ ĥ)^10 = 0.
        scene.lights.push(white_light([0.0, 0.0, -1.0, 0.0]));
        let got = shade(&scene, [0.0; 3], [0.0, 0.0, -1.0], Face::Front);
        assert_close(got, [0.5, 0.5, 0.5, 1.0]);
        // With shininess 0 the factor is 0^0 = 1 and the highlight is full.
        scene.front.shininess = 0.0;
        let got = shade(&scene, [0.0; 3], [0.0, 0.0, -1.0], Face::Front);
        assert_close(got, [1.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn light_at_the_vertex() {
        let mut scene = dark_scene();
        scene.local_viewer = true;
        scene.front.ambient = [1.0; 4];
        scene.front.diffuse = [1.0; 4];
        scene.front.specular = [1.0; 4];
        scene.lights.push(Light {
            ambient: [0.4, 0.4, 0.4, 1.0],
            constant_attenuation: 2.0,
            linear_attenuation: 3.0,
            ..white_light([1.0, 2.0, 3.0, 1.0])
        });
        // VP_pli = 0: no diffuse, f_i = 0 so no specular; att_i = 1/2 on the ambient 0.4.
        let got = shade(&scene, [1.0, 2.0, 3.0], [0.0, 0.0, 1.0], Face::Front);
        assert_close(got, [0.2, 0.2, 0.2, 1.0]);
    }

    #[test]
    fn zero_attenuation_denominator_is_finite() {
        let mut scene = dark_scene();
        scene.front.diffuse = [1.0; 4];
        scene.lights.push(Light {
            diffuse: [1.0, 0.0, 0.0, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            constant_attenuation: 0.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
            ..white_light([0.0, 0.0, 5.0, 1.0])
        });
        // att_i = 2^126: the lit red channel saturates, and 0 · att_i stays 0.
        let got = shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
        assert_close(got, [1.0, 0.0, 0.0, 1.0]);
        // The same at the light itself, where d = 0 as well (only ambient could show).
        scene.front.ambient = [1.0; 4];
        scene.lights[0].ambient = [0.0, 1.0, 0.0, 1.0];
        let got = shade(&scene, [0.0, 0.0, 5.0], [0.0, 0.0, 1.0], Face::Front);
        assert_close(got, [0.0, 1.0, 0.0, 1.0]);
    }

    #[test]
    fn huge_distances_are_finite() {
        for distance in [1e20, 1e30] {
            // A light far away with inverse-square fall-off: att_i ≈ 1/d², so only
            // the global ambient 0.2·0.2 is visible.
            let mut scene = Scene::default();
            scene.lights[0] = Light {
                quadratic_attenuation: 1.0,
                linear_attenuation: 1.0,
                ..white_light([0.0, 0.0, distance, 1.0])
            };
            let got = shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
            assert_close(got, [0.04, 0.04, 0.04, 1.0]);

            // A vertex far away, lit by an unattenuated light at the origin and
            // seen by a local viewer: VP_pli = VP_e = (−1, 0, 0) exactly.
            let mut scene = Scene {
                local_viewer: true,
                ..Scene::default()
            };
            scene.front.specular = [0.5, 0.5, 0.5, 1.0];
            scene.front.shininess = 64.0;
            scene.lights[0] = white_light([0.0, 0.0, 0.0, 1.0]);
            let got = shade(&scene, [distance, 0.0, 0.0], [-1.0, 0.0, 0.0], Face::Front);
            // 0.04 ambient + 0.8 diffuse + 0.5 specular, clamped.
            assert_close(got, [1.0, 1.0, 1.0, 1.0]);
            scene.front.specular = [0.1, 0.1, 0.1, 1.0];
            let got = shade(&scene, [distance, 0.0, 0.0], [-1.0, 0.0, 0.0], Face::Front);
            assert_close(got, [0.94, 0.94, 0.94, 1.0]);
        }
    }

    #[test]
    fn two_sided_back_face() {
        let mut scene = Scene {
            two_side: true,
            ..Scene::default()
        };
        scene.front.diffuse = [0.5, 0.0, 0.0, 0.75];
        scene.back = Some(Material {
            ambient: [0.0, 0.0, 1.0, 1.0],
            diffuse: [0.0, 0.5, 0.0, 0.25],
            ..Material::default()
        });
        // The normal faces away from the light (0, 0, 1): the front sees only ambient.
        let n = [0.0, 0.0, -1.0];
        let front = shade(&scene, [0.0; 3], n, Face::Front);
        assert_close(front, [0.04, 0.04, 0.04, 0.75]);
        // The back face uses −n, which faces the light, and the back material.
        let back = shade(&scene, [0.0; 3], n, Face::Back);
        assert_close(back, [0.0, 0.5, 0.2, 0.25]);
        // Without a back material, the back face uses the front material with −n.
        scene.back = None;
        let back = shade(&scene, [0.0; 3], n, Face::Back);
        assert_close(back, [0.54, 0.04, 0.04, 0.75]);
        // One-sided lighting gives back faces exactly the front colour.
        scene.two_side = false;
        assert_eq!(
            shade(&scene, [0.0; 3], n, Face::Back),
            shade(&scene, [0.0; 3], n, Face::Front)
        );
    }

    #[test]
    fn separate_specular_clamps_the_sums_apart() {
        let mut scene = dark_scene();
        scene.front.emission = [-0.5, 0.2, 0.0, 1.0];
        scene.front.specular = [0.8, 0.8, 0.8, 1.0];
        scene.lights.push(white_light([0.0, 0.0, 1.0, 0.0]));
        // The specular sum is 0.8 (shininess 0, f_i = 1); the primary is the emission.
        let combined = shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
        assert_close(combined, [0.3, 1.0, 0.8, 1.0]);
        // Separate: clamp(−0.5, 0.2, 0) + clamp(0.8) = (0.8, 1.0, 0.8).
        scene.separate_specular = true;
        let separate = shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
        assert_close(separate, [0.8, 1.0, 0.8, 1.0]);
    }

    #[test]
    fn scaled_model_view_with_and_without_normalize() {
        // MV scales x by 2 and translates by (5, 6, 7); the normal matrix scales x by 1/2.
        let model_view = [
            [2.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [5.0, 6.0, 7.0, 1.0],
        ];
        let mut scene = Scene {
            model_view,
            ..Scene::default()
        };
        scene.lights[0].position = [1.0, 0.0, 0.0, 0.0];
        // n = (0.5, 0, 0) unnormalised: n ⊙ VP = 0.5, so 0.04 + 0.8·0.5.
        let got = shade(&scene, [1.0, 1.0, 1.0], [1.0, 0.0, 0.0], Face::Front);
        assert_close(got, [0.44, 0.44, 0.44, 1.0]);
        // GL_NORMALIZE restores the unit length: 0.04 + 0.8.
        scene.normalize = true;
        let got = shade(&scene, [1.0, 1.0, 1.0], [1.0, 0.0, 0.0], Face::Front);
        assert_close(got, [0.84, 0.84, 0.84, 1.0]);
        // Per-fragment shading renormalises even without GL_NORMALIZE.
        scene.normalize = false;
        scene.shading = Shading::PerFragment;
        let got = shade(&scene, [1.0, 1.0, 1.0], [1.0, 0.0, 0.0], Face::Front);
        assert_close(got, [0.84, 0.84, 0.84, 1.0]);

        // The inverse transpose bends a slanted normal: (1, 1, 0) goes to
        // (0.5, 1, 0), so with light (0, 1, 0) n ⊙ VP is 1 raw and 1/√1.25 normalised.
        scene.shading = Shading::PerVertex;
        scene.lights[0].position = [0.0, 1.0, 0.0, 0.0];
        let got = shade(&scene, [0.0; 3], [1.0, 1.0, 0.0], Face::Front);
        assert_close(got, [0.84, 0.84, 0.84, 1.0]);
        scene.normalize = true;
        let want = 0.04 + 0.8 / 1.25f64.sqrt();
        let got = shade(&scene, [0.0; 3], [1.0, 1.0, 0.0], Face::Front);
        assert_close(got, [want, want, want, 1.0]);
    }

    #[test]
    fn model_view_translation_moves_the_vertex() {
        let mut scene = dark_scene();
        scene.front.diffuse = [1.0; 4];
        // A positional light at the eye-space origin with linear fall-off.
        scene.lights.push(Light {
            linear_attenuation: 1.0,
            constant_attenuation: 0.0,
            ..white_light([0.0, 0.0, 0.0, 2.0])
        });
        // MV translates by (0, 0, −4): the vertex at the object origin is at
        // V = (0, 0, −4), d = 4, att_i = 1/4, and n = (0, 0, 1) faces the light.
        scene.model_view[3] = [0.0, 0.0, -4.0, 1.0];
        let got = shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front);
        assert_close(got, [0.25, 0.25, 0.25, 1.0]);
    }

    #[test]
    fn alpha_is_the_clamped_diffuse_alpha() {
        let mut scene = Scene::default();
        scene.front.diffuse[3] = 1.5;
        assert_eq!(
            shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front)[3],
            1.0
        );
        scene.front.diffuse[3] = -0.5;
        assert_eq!(
            shade(&scene, [0.0; 3], [0.0, 0.0, 1.0], Face::Front)[3],
            0.0
        );
    }

    #[test]
    fn glpow_follows_gl() {
        assert_eq!(glpow(0.0, 0.0), 1.0);
        assert_eq!(glpow(-1.0, 0.0), 1.0);
        assert_eq!(glpow(0.0, 3.0), 0.0);
        assert_eq!(glpow(-0.5, 3.0), 0.0);
        assert_eq!(glpow(0.5, 2.0), 0.25);
    }

    #[test]
    fn normal_matrix_is_the_inverse_transpose() {
        // A rotation about z by 90° with scale (2, 3, 4) and a translation.
        let mv = [
            [0.0, 2.0, 0.0, 0.0],
            [-3.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 4.0, 0.0],
            [1.0, 2.0, 3.0, 1.0],
        ];
        let nm = inverse_transpose3(&mv);
        // (M^-T)ᵀ · M = I, that is, column i of M^-T dotted with column j of M is δ_ij.
        for (i, ci) in nm.iter().enumerate() {
            for (j, column) in mv.iter().take(3).enumerate() {
                let aj = [column[0], column[1], column[2]];
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((dot(*ci, aj) - want).abs() < 1e-15, "({i}, {j})");
            }
        }
    }
}
