//! Seeded random scenes and samples, for tests that compare evaluators over many inputs.
//!
//! Everything here is deterministic: the same seed gives the same scenes on
//! every machine, so a failure can be reproduced from the seed alone. The
//! scenes are built directly as [`lightc::Scene`] values and always satisfy the
//! spec's invariants (cutoffs in [0, 90] or 180, exponents and shininess in
//! [0, 128], non-negative attenuation, an affine and well-conditioned
//! model-view, 1 to 8 lights). [`Coverage`] records which features a set of
//! scenes reached, so a test can assert that none was missed.

use lightc::spec::{Fog, FogMode, LightField, MaterialField, Param, Side};
use lightc::{Light, LightShape, Material, Model, Scene, Shading};

/// A seed whose first 500 scenes are known (by this module's tests) to reach
/// every feature that [`Coverage`] counts.
pub const COVERAGE_SEED: u64 = 0x1d6e_c0de;

/// A small deterministic random number generator (SplitMix64).
///
/// It is not cryptographic and not meant to be; it is fast, has no
/// dependencies, and passes the usual statistical tests well enough for
/// generating test inputs.
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
}

impl Rng {
    /// A generator whose whole sequence is fixed by `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform f64 in [0, 1), from the top 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform f64 in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A uniform integer in [0, n); `n` must be positive.
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// `true` with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// A uniformly chosen element of a non-empty slice.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A vector with each component uniform in [lo, hi).
    pub fn vec3(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [self.range(lo, hi), self.range(lo, hi), self.range(lo, hi)]
    }

    /// A uniformly distributed unit vector.
    pub fn unit_vec3(&mut self) -> [f64; 3] {
        loop {
            let v = self.vec3(-1.0, 1.0);
            let len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            if len2 > 1e-4 && len2 <= 1.0 {
                let len = len2.sqrt();
                return [v[0] / len, v[1] / len, v[2] / len];
            }
        }
    }
}

/// A random valid scene; see the module documentation for what it may contain.
pub fn scene(rng: &mut Rng) -> Scene {
    let two_side = rng.chance(0.5);
    let light_count = 1 + rng.below(8);
    Scene {
        dynamic: Vec::new(),
        shading: rng.pick(&[Shading::PerVertex, Shading::PerFragment]),
        model: rng.pick(&[
            Model::BlinnPhong,
            Model::Phong,
            Model::Lambert,
            Model::NormalizedBlinnPhong,
        ]),
        accuracy: lightc::Accuracy::Exact,
        local_viewer: rng.chance(0.5),
        two_side,
        separate_specular: rng.chance(0.5),
        scene_ambient: colour(rng),
        normalize: rng.chance(0.5),
        model_view: model_view(rng),
        front: material(rng),
        back: if rng.chance(0.5) {
            Some(material(rng))
        } else {
            None
        },
        lights: (0..light_count).map(|_| light(rng)).collect(),
        textures: Default::default(),
        abi: Default::default(),
        output: lightc::spec::Output::Linear,
        fog: if rng.chance(0.25) {
            Some(fog(rng))
        } else {
            None
        },
        ranges: Default::default(),
        // Last, so that the draws before it are the ones they always were.
        rescale_normal: rng.chance(0.25),
    }
}

/// Random fog of any mode; samples lie at eye distances up to about 8.
pub fn fog(rng: &mut Rng) -> Fog {
    let start = rng.range(-1.0, 4.0);
    Fog {
        mode: rng.pick(&[FogMode::Linear, FogMode::Exp, FogMode::Exp2]),
        density: if rng.chance(0.1) {
            0.0
        } else {
            rng.range(0.01, 1.5)
        },
        start,
        end: start + rng.range(0.5, 8.0),
        color: colour(rng),
    }
}

/// A random object-space position and normal to shade.
///
/// The position lies in [−3, 3]³; the normal is non-zero but deliberately not
/// unit length (its length is in [0.25, 4)), so that scenes without
/// `normalize` see non-unit normals.
pub fn sample(rng: &mut Rng) -> ([f64; 3], [f64; 3]) {
    let position = rng.vec3(-3.0, 3.0);
    let length = rng.range(0.25, 4.0);
    let direction = rng.unit_vec3();
    let normal = [
        direction[0] * length,
        direction[1] * length,
        direction[2] * length,
    ];
    (position, normal)
}

/// A random RGBA colour: mostly in [0, 1], sometimes zero, sometimes above 1.
pub fn colour(rng: &mut Rng) -> [f64; 4] {
    let mut c = [0.0; 4];
    for slot in &mut c[..3] {
        *slot = match rng.below(10) {
            0 => 0.0,
            1 => rng.range(1.0, 3.0),
            _ => rng.unit(),
        };
    }
    c[3] = if rng.chance(0.8) {
        1.0
    } else {
        rng.range(0.0, 1.5)
    };
    if rng.chance(0.05) {
        c = [0.0, 0.0, 0.0, c[3]];
    }
    c
}

/// A random material, with shininess sometimes exactly 0 or 128.
pub fn material(rng: &mut Rng) -> Material {
    Material {
        ambient: colour(rng),
        diffuse: colour(rng),
        specular: colour(rng),
        emission: if rng.chance(0.3) {
            colour(rng)
        } else {
            [0.0, 0.0, 0.0, 1.0]
        },
        shininess: match rng.below(8) {
            0 => 0.0,
            1 => 128.0,
            _ => rng.range(0.0, 128.0),
        },
    }
}

/// A random light: directional, positional or a spot, with random attenuation.
pub fn light(rng: &mut Rng) -> Light {
    let mut light = Light {
        position: [0.0; 4],
        ambient: if rng.chance(0.5) {
            colour(rng)
        } else {
            [0.0, 0.0, 0.0, 1.0]
        },
        diffuse: colour(rng),
        specular: colour(rng),
        spot_direction: [0.0, 0.0, -1.0],
        spot_exponent: 0.0,
        spot_cutoff: 180.0,
        constant_attenuation: 1.0,
        linear_attenuation: 0.0,
        quadratic_attenuation: 0.0,
        shape: LightShape::Point,
    };
    match rng.below(3) {
        0 => {
            // Directional: w = 0, and the xyz length does not matter.
            let d = rng.unit_vec3();
            let len = rng.range(0.5, 10.0);
            light.position = [d[0] * len, d[1] * len, d[2] * len, 0.0];
        }
        kind => {
            // Positional, with w sometimes other than 1.
            let p = rng.vec3(-8.0, 8.0);
            let w = if rng.chance(0.7) {
                1.0
            } else {
                rng.range(0.25, 4.0)
            };
            light.position = [p[0] * w, p[1] * w, p[2] * w, w];
            // Now and then an area or a line of a few points (a scene of 8
            // such lights stays within MAX_POINT_LIGHTS).
            light.shape = match rng.below(8) {
                0 => LightShape::Area {
                    u: rng.vec3(-1.5, 1.5),
                    v: rng.vec3(-1.5, 1.5),
                    samples: (1 + rng.below(2) as u32, 1 + rng.below(2) as u32),
                },
                1 => LightShape::Linear {
                    axis: rng.vec3(-2.0, 2.0),
                    samples: 1 + rng.below(3) as u32,
                },
                _ => LightShape::Point,
            };
            if kind == 2 {
                // A spot, with a direction that is not normalised.
                let d = rng.unit_vec3();
                let len = rng.range(0.5, 3.0);
                light.spot_direction = [d[0] * len, d[1] * len, d[2] * len];
                light.spot_cutoff = match rng.below(10) {
                    0 => 90.0,
                    1 => 0.0,
                    _ => rng.range(1.0, 89.0),
                };
                light.spot_exponent = match rng.below(5) {
                    0 => 0.0,
                    1 => 128.0,
                    _ => rng.range(0.0, 64.0),
                };
            }
        }
    }
    match rng.below(8) {
        // GL's default: no attenuation.
        0..=2 => {}
        // All three factors zero: the guarded denominator.
        3 if rng.chance(0.2) => {
            light.constant_attenuation = 0.0;
        }
        _ => {
            light.constant_attenuation = if rng.chance(0.2) {
                0.0
            } else {
                rng.range(0.1, 2.0)
            };
            light.linear_attenuation = if rng.chance(0.3) {
                0.0
            } else {
                rng.range(0.01, 1.0)
            };
            light.quadratic_attenuation = if rng.chance(0.3) {
                0.0
            } else {
                rng.range(0.001, 0.5)
            };
            if light.constant_attenuation + light.linear_attenuation + light.quadratic_attenuation
                == 0.0
            {
                light.constant_attenuation = 1.0;
            }
        }
    }
    light
}

/// A random affine, well-conditioned model-view: translation · rotation · scale.
///
/// The scale factors are in [0.5, 2] in magnitude (so the condition number
/// is at most 4), and one of them is sometimes negative (a mirror). Some
/// matrices are the identity or a uniform scale, to keep those cases common.
pub fn model_view(rng: &mut Rng) -> [[f64; 4]; 4] {
    let scale = match rng.below(6) {
        0 => return lightc::spec::IDENTITY,
        1 => [rng.range(0.5, 2.0); 3],
        _ => {
            let mut s = [
                rng.range(0.5, 2.0),
                rng.range(0.5, 2.0),
                rng.range(0.5, 2.0),
            ];
            if rng.chance(0.2) {
                s[rng.below(3)] *= -1.0;
            }
            s
        }
    };
    let rotation = rotation(rng);
    let translation = rng.vec3(-4.0, 4.0);
    let mut m = [[0.0; 4]; 4];
    for (c, column) in m.iter_mut().take(3).enumerate() {
        for (r, slot) in column.iter_mut().take(3).enumerate() {
            *slot = rotation[c][r] * scale[c];
        }
    }
    m[3] = [translation[0], translation[1], translation[2], 1.0];
    m
}

/// A random rotation matrix (column-major), from a random unit quaternion.
fn rotation(rng: &mut Rng) -> [[f64; 3]; 3] {
    let (w, x, y, z) = loop {
        let q = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        ];
        let len2: f64 = q.iter().map(|v| v * v).sum();
        if len2 > 1e-3 && len2 <= 1.0 {
            let len = len2.sqrt();
            break (q[0] / len, q[1] / len, q[2] / len, q[3] / len);
        }
    };
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y + w * z),
            2.0 * (x * z - w * y),
        ],
        [
            2.0 * (x * y - w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + w * x),
        ],
        [
            2.0 * (x * z + w * y),
            2.0 * (y * z - w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// How many of a set of scenes reached each feature, to show a random test covered them all.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Coverage {
    /// Scenes counted.
    pub scenes: usize,
    /// Directional lights (`w == 0`).
    pub directional: usize,
    /// Positional lights that are not spots.
    pub positional: usize,
    /// Spotlights with a cutoff strictly between 0 and 90.
    pub spot: usize,
    /// Spotlights with a cutoff of exactly 90.
    pub spot_90: usize,
    /// Spotlights with a cutoff of exactly 0.
    pub spot_0: usize,
    /// Positional lights with attenuation other than GL's default (1, 0, 0).
    pub attenuated: usize,
    /// Positional lights whose three attenuation factors are all zero.
    pub zero_attenuation: usize,
    /// Positional lights with `w` other than 0 and 1.
    pub homogeneous_w: usize,
    /// Area lights (`shape: Area`).
    pub area: usize,
    /// Linear lights (`shape: Linear`).
    pub linear: usize,
    /// Scenes with linear fog.
    pub fog_linear: usize,
    /// Scenes with `exp` fog.
    pub fog_exp: usize,
    /// Scenes with `exp2` fog.
    pub fog_exp2: usize,
    /// Scenes with `two_side` and a back material.
    pub two_side_with_back: usize,
    /// Scenes with `two_side` and no back material.
    pub two_side_without_back: usize,
    /// Scenes without `two_side`.
    pub one_side: usize,
    /// Scenes with a local viewer.
    pub local_viewer: usize,
    /// Scenes with the infinite viewer.
    pub infinite_viewer: usize,
    /// Scenes with the Blinn-Phong model.
    pub blinn_phong: usize,
    /// Scenes with the Phong model.
    pub phong: usize,
    /// Scenes with the Lambert model.
    pub lambert: usize,
    /// Scenes with `model: NormalizedBlinnPhong`.
    pub normalized_blinn_phong: usize,
    /// Scenes shaded per vertex.
    pub per_vertex: usize,
    /// Scenes shaded per fragment.
    pub per_fragment: usize,
    /// Scenes with `separate_specular`.
    pub separate_specular: usize,
    /// Scenes without `separate_specular`.
    pub combined_specular: usize,
    /// Scenes with `normalize`.
    pub normalize: usize,
    /// Scenes without `normalize`.
    pub no_normalize: usize,
    /// Scenes with `GL_RESCALE_NORMAL` (`normalize: Rescale`) and not `normalize`.
    pub rescale: usize,
    /// Scenes whose model-view is not a rotation (it scales).
    pub scaled_model_view: usize,
    /// Scenes with a single light.
    pub one_light: usize,
    /// Scenes with eight lights.
    pub eight_lights: usize,
    /// Materials with shininess exactly 0.
    pub shininess_0: usize,
    /// Materials with shininess exactly 128.
    pub shininess_128: usize,
    /// Scenes with some colour component above 1.
    pub colour_above_1: usize,
    /// Scenes with some colour component exactly 0.
    pub colour_zero: usize,
}

impl Coverage {
    /// Counts the features of one scene.
    pub fn add(&mut self, scene: &Scene) {
        self.scenes += 1;
        for light in &scene.lights {
            let attenuation = [
                light.constant_attenuation,
                light.linear_attenuation,
                light.quadratic_attenuation,
            ];
            if light.is_directional() {
                self.directional += 1;
            } else {
                if attenuation != [1.0, 0.0, 0.0] {
                    self.attenuated += 1;
                }
                if attenuation == [0.0; 3] {
                    self.zero_attenuation += 1;
                }
                if light.position[3] != 1.0 {
                    self.homogeneous_w += 1;
                }
                match light.shape {
                    LightShape::Point => {}
                    LightShape::Area { .. } => self.area += 1,
                    LightShape::Linear { .. } => self.linear += 1,
                }
                match light.spot_cutoff {
                    180.0 => self.positional += 1,
                    90.0 => self.spot_90 += 1,
                    0.0 => self.spot_0 += 1,
                    _ => self.spot += 1,
                }
            }
        }
        match scene.fog.map(|f| f.mode) {
            Some(FogMode::Linear) => self.fog_linear += 1,
            Some(FogMode::Exp) => self.fog_exp += 1,
            Some(FogMode::Exp2) => self.fog_exp2 += 1,
            None => {}
        }
        match (scene.two_side, scene.back.is_some()) {
            (true, true) => self.two_side_with_back += 1,
            (true, false) => self.two_side_without_back += 1,
            (false, _) => self.one_side += 1,
        }
        if scene.local_viewer {
            self.local_viewer += 1;
        } else {
            self.infinite_viewer += 1;
        }
        match scene.model {
            Model::BlinnPhong => self.blinn_phong += 1,
            Model::Phong => self.phong += 1,
            Model::Lambert => self.lambert += 1,
            Model::NormalizedBlinnPhong => self.normalized_blinn_phong += 1,
        }
        match scene.shading {
            Shading::PerVertex => self.per_vertex += 1,
            Shading::PerFragment => self.per_fragment += 1,
        }
        if scene.separate_specular {
            self.separate_specular += 1;
        } else {
            self.combined_specular += 1;
        }
        if scene.rescale_normal && !scene.normalize {
            self.rescale += 1;
        }
        if scene.normalize {
            self.normalize += 1;
        } else {
            self.no_normalize += 1;
        }
        let mv = &scene.model_view;
        let scales = (0..3).any(|c| {
            let len2 = mv[c][0] * mv[c][0] + mv[c][1] * mv[c][1] + mv[c][2] * mv[c][2];
            (len2 - 1.0).abs() > 1e-9
        });
        if scales {
            self.scaled_model_view += 1;
        }
        match scene.lights.len() {
            1 => self.one_light += 1,
            8 => self.eight_lights += 1,
            _ => {}
        }
        let materials = std::iter::once(&scene.front).chain(scene.back.as_ref());
        let mut colours = vec![scene.scene_ambient];
        for material in materials {
            match material.shininess {
                0.0 => self.shininess_0 += 1,
                128.0 => self.shininess_128 += 1,
                _ => {}
            }
            colours.extend([
                material.ambient,
                material.diffuse,
                material.specular,
                material.emission,
            ]);
        }
        for light in &scene.lights {
            colours.extend([light.ambient, light.diffuse, light.specular]);
        }
        let components = || colours.iter().flat_map(|c| c[..3].iter().copied());
        if components().any(|x| x > 1.0) {
            self.colour_above_1 += 1;
        }
        if components().any(|x| x == 0.0) {
            self.colour_zero += 1;
        }
    }

    /// The names of the features no counted scene reached; empty when all were.
    pub fn missing(&self) -> Vec<&'static str> {
        let counts = [
            ("directional light", self.directional),
            ("positional light", self.positional),
            ("spot light", self.spot),
            ("90° spot", self.spot_90),
            ("0° spot", self.spot_0),
            ("attenuated light", self.attenuated),
            ("zero attenuation", self.zero_attenuation),
            ("homogeneous w", self.homogeneous_w),
            ("area light", self.area),
            ("linear light", self.linear),
            ("linear fog", self.fog_linear),
            ("exp fog", self.fog_exp),
            ("exp2 fog", self.fog_exp2),
            ("two-sided with back material", self.two_side_with_back),
            (
                "two-sided without back material",
                self.two_side_without_back,
            ),
            ("one-sided", self.one_side),
            ("local viewer", self.local_viewer),
            ("infinite viewer", self.infinite_viewer),
            ("Blinn-Phong", self.blinn_phong),
            ("Phong", self.phong),
            ("Lambert", self.lambert),
            ("NormalizedBlinnPhong", self.normalized_blinn_phong),
            ("per-vertex", self.per_vertex),
            ("per-fragment", self.per_fragment),
            ("separate specular", self.separate_specular),
            ("combined specular", self.combined_specular),
            ("normalize", self.normalize),
            ("no normalize", self.no_normalize),
            ("rescale", self.rescale),
            ("scaled model-view", self.scaled_model_view),
            ("one light", self.one_light),
            ("eight lights", self.eight_lights),
            ("shininess 0", self.shininess_0),
            ("shininess 128", self.shininess_128),
            ("colour above 1", self.colour_above_1),
            ("zero colour", self.colour_zero),
        ];
        counts
            .into_iter()
            .filter(|&(_, n)| n == 0)
            .map(|(name, _)| name)
            .collect()
    }
}

/// Every parameter a scene could make dynamic.
pub fn all_params(scene: &Scene) -> Vec<Param> {
    let mut out = vec![Param::SceneAmbient];
    let sides: &[Side] = if scene.back.is_some() {
        &[Side::Front, Side::Back]
    } else {
        &[Side::Front]
    };
    for &side in sides {
        for field in [
            MaterialField::Ambient,
            MaterialField::Diffuse,
            MaterialField::Specular,
            MaterialField::Emission,
            MaterialField::Shininess,
        ] {
            out.push(Param::Material(side, field));
        }
    }
    for index in 0..scene.lights.len() {
        for field in [
            LightField::Position,
            LightField::Ambient,
            LightField::Diffuse,
            LightField::Specular,
            LightField::SpotDirection,
            LightField::SpotExponent,
            LightField::SpotCutoff,
            LightField::ConstantAttenuation,
            LightField::LinearAttenuation,
            LightField::QuadraticAttenuation,
        ] {
            out.push(Param::Light(index, field));
        }
    }
    out
}

/// A random ABI for `scene` that passes `spec::check`: distinct locations
/// with random formats wide enough, random names, the uniform block, the
/// transforms (lightc's block, or an application struct half the time)
/// and the textures (their samplers, the further ones after the maps
/// included) in random groups. With `dense`, each group's bindings
/// are 0, 1, 2, ... (what passthrough SPIR-V on wgpu needs); otherwise
/// some are left with gaps.
pub fn abi(rng: &mut Rng, scene: &Scene, dense: bool) -> lightc::abi::Abi {
    use lightc::abi::{Abi, AttributeKind, Slot, TransformSource, UserTransforms};
    let mut abi = Abi {
        prefix: rng.pick(&["lit", "scene_light", "shading", "fx"]).into(),
        vertex_entry: rng.pick(&["vertex_main", "vs_lit", "main_vertex"]).into(),
        fragment_entry: rng
            .pick(&["fragment_main", "fs_lit", "main_fragment"])
            .into(),
        ..Abi::default()
    };
    abi.uniforms.struct_name = rng
        .chance(0.5)
        .then(|| rng.pick(&["Lighting", "SceneBlock", "LitUniforms"]).into());
    abi.uniforms.member_prefix = rng.pick(&["", "u_", "lit_"]).into();
    let mut locations: Vec<u32> = (0..=lightc::abi::MAX_LOCATION).collect();
    for kind in AttributeKind::ALL {
        let location = locations.remove(rng.below(locations.len()));
        let formats: Vec<_> = kind.formats().collect();
        *abi.attributes.get_mut(kind) = lightc::abi::Attribute {
            location,
            format: rng.pick(&formats),
        };
    }
    let user = rng.chance(0.5);
    let block = !user || !scene.dynamic.is_empty();
    let maps = scene.textures.count();
    // Maps sampled another way than the first take further samplers after
    // the maps (`abi::texture_layout`): the textures' run holds them too.
    let samplers = if maps > 0 {
        lightc::build_program(scene, &lightc::Options::default())
            .samplers
            .len() as u32
    } else {
        0
    };
    // Each resource, by group; then bindings in a random order per group.
    let mut group = || rng.below(lightc::abi::MAX_GROUP as usize + 1) as u32;
    let (block_group, transforms_group, textures_group) = (group(), group(), group());
    #[derive(Clone, Copy, PartialEq)]
    enum Item {
        Block,
        Transforms,
        Textures,
    }
    let mut slots: Vec<(Item, Slot)> = Vec::new();
    for g in 0..=lightc::abi::MAX_GROUP {
        let mut items = Vec::new();
        if block && block_group == g {
            items.push(Item::Block);
        }
        if user && transforms_group == g {
            items.push(Item::Transforms);
        }
        if maps > 0 && textures_group == g {
            items.push(Item::Textures);
        }
        let mut next = 0;
        while !items.is_empty() {
            let item = items.remove(rng.below(items.len()));
            if !dense {
                next += rng.below(3) as u32;
            }
            slots.push((
                item,
                Slot {
                    group: g,
                    binding: next,
                },
            ));
            next += if item == Item::Textures {
                maps + samplers
            } else {
                1
            };
        }
    }
    let slot = |item| slots.iter().find(|(i, _)| *i == item).map(|(_, s)| *s);
    if let Some(s) = slot(Item::Block) {
        abi.uniforms.slot = s;
    }
    if let Some(s) = slot(Item::Textures) {
        let sampler_first = rng.chance(0.5);
        abi.textures.group = s.group;
        abi.textures.sampler = if sampler_first {
            s.binding
        } else {
            s.binding + maps
        };
        abi.textures.first = if sampler_first {
            s.binding + 1
        } else {
            s.binding
        };
    }
    if user {
        abi.transforms = TransformSource::User(UserTransforms {
            slot: slot(Item::Transforms).expect("placed above"),
            struct_name: rng.pick(&["Camera", "ViewBlock", "Matrices"]).into(),
            model_view: rng.pick(&["model_view", "view_model", "mv"]).into(),
            projection: rng.pick(&["projection", "proj", "clip_from_view"]).into(),
            normal_matrix: rng.pick(&["normal_matrix", "normals", "nm"]).into(),
        });
    }
    abi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_scenes() {
        let mut a = Rng::new(7);
        let mut b = Rng::new(7);
        for _ in 0..20 {
            assert_eq!(scene(&mut a), scene(&mut b));
            assert_eq!(sample(&mut a), sample(&mut b));
        }
    }

    #[test]
    fn scenes_are_valid() {
        let mut rng = Rng::new(1);
        for _ in 0..2000 {
            let scene = scene(&mut rng);
            assert!((1..=8).contains(&scene.lights.len()));
            let finite = |c: &[f64]| c.iter().all(|x| x.is_finite());
            for material in std::iter::once(&scene.front).chain(scene.back.as_ref()) {
                assert!((0.0..=128.0).contains(&material.shininess));
                for c in [
                    material.ambient,
                    material.diffuse,
                    material.specular,
                    material.emission,
                ] {
                    assert!(finite(&c));
                }
            }
            for light in &scene.lights {
                assert!(finite(&light.position) && finite(&light.spot_direction));
                assert!((0.0..=90.0).contains(&light.spot_cutoff) || light.spot_cutoff == 180.0);
                assert!((0.0..=128.0).contains(&light.spot_exponent));
                assert!(light.spot_direction != [0.0; 3]);
                assert!(light.constant_attenuation >= 0.0);
                assert!(light.linear_attenuation >= 0.0);
                assert!(light.quadratic_attenuation >= 0.0);
            }
            let mv = scene.model_view;
            assert_eq!(
                [mv[0][3], mv[1][3], mv[2][3], mv[3][3]],
                [0.0, 0.0, 0.0, 1.0]
            );
            let column = |c: usize| [mv[c][0], mv[c][1], mv[c][2]];
            let (a, b, c) = (column(0), column(1), column(2));
            let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
                + c[0] * (a[1] * b[2] - a[2] * b[1]);
            assert!(det.abs() > 0.1, "{det}");
        }
    }

    #[test]
    fn samples_have_non_zero_normals() {
        let mut rng = Rng::new(2);
        for _ in 0..1000 {
            let (_, n) = sample(&mut rng);
            assert!(n.iter().map(|x| x * x).sum::<f64>() > 0.0);
        }
    }

    #[test]
    fn five_hundred_scenes_cover_every_feature() {
        let mut rng = Rng::new(COVERAGE_SEED);
        let mut coverage = Coverage::default();
        for _ in 0..500 {
            coverage.add(&scene(&mut rng));
        }
        assert_eq!(coverage.missing(), Vec::<&str>::new(), "{coverage:#?}");
    }
}
