//! Fuzzing the whole compiler: structure-aware specs, byte mutations of
//! real ones, and the oracle every input is held to.
//!
//! - [`generate`] writes a spec's RON text from the documented grammar
//!   (`docs/spec-format.md`), with every field optional, formatting and
//!   spellings varied (`Some(...)`, struct names, integers for floats,
//!   comments), and numbers drawn towards the edges of the value range:
//!   0, ±1024 for colours, ±2¹²⁶ for the rest, subnormals, a `w` just
//!   large enough to keep a light's point in range.
//! - [`mutate`] corrupts the bytes of a seed spec (`specs/*.ron`): flips,
//!   deletions, duplications, and insertions of the tokens that matter.
//! - [`check`] is the oracle: parsing never panics, and an accepted spec
//!   compiles (specialised, and everything-on for some), emits WGSL, SPIR-V
//!   and GLSL (330, 300 es), and its WGSL and SPIR-V read back through
//!   naga's own front ends and pass naga's validator; the IR interpreter,
//!   in f32 as a GPU computes, gives a finite value at every node at
//!   sample points inside the documented domain (`docs/spec-format.md`,
//!   "Value range": eye-space vertices within `MAX_VERTEX`, unit normals).
//!
//! The suite runs a bounded slice (`tests/it/fuzz.rs`), `lightc-fuzz`
//! (`fuzz/src/drive.rs`) runs long sweeps, and the `cargo fuzz` target in
//! `fuzz/` drives the same [`check`] from libFuzzer. This file depends on
//! nothing but `lightc`, `naga` and [`crate::random`], so that the `fuzz/`
//! crate can include it without building wgpu.

use std::fmt::Write as _;

use crate::random::Rng;
use lightc::spec::SpecErrorKind;
use lightc::{Accuracy, Face, GlslVersion, Options, Precision, Stage};

/// What became of one input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The spec was refused with a diagnostic of this kind.
    Rejected(SpecErrorKind),
    /// The spec was accepted and every check passed. `glsl` is whether it
    /// has GLSL (every tier but `Half`).
    Accepted {
        /// Whether GLSL was emitted (and so can be given to glslangValidator).
        glsl: bool,
    },
}

/// A failure of the oracle: what broke, and the text that broke it.
#[derive(Clone, Debug)]
pub struct Finding {
    /// A short name for what broke, used to name the regression fixture:
    /// `panic`, `internal_error`, `wgsl_reread`, `spirv_reread`,
    /// `glsl_emit`, `nan`, `non_finite`, `unlocated`, `long_message`,
    /// `error_prefix`.
    pub what: &'static str,
    /// The details.
    pub detail: String,
}

/// The shaders of an accepted spec, for the external validators.
#[derive(Clone, Debug, Default)]
pub struct Shaders {
    /// The SPIR-V words.
    pub spirv: Vec<u32>,
    /// GLSL 330 and 300 es, vertex then fragment, when the tier has GLSL.
    pub glsl: Vec<(GlslVersion, Stage, String)>,
}

/// Runs the oracle on one input, keeping the shaders when `keep` is set.
pub fn check(bytes: &[u8], keep: bool) -> Result<(Outcome, Shaders), Finding> {
    match std::panic::catch_unwind(|| check_unguarded(bytes, keep)) {
        Ok(result) => result,
        Err(payload) => {
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_owned())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic with no message".to_owned());
            Err(Finding {
                what: "panic",
                detail: message,
            })
        }
    }
}

fn check_unguarded(bytes: &[u8], keep: bool) -> Result<(Outcome, Shaders), Finding> {
    let scene = match lightc::spec::parse(bytes, "fuzz.ron") {
        Ok(scene) => scene,
        Err(err) => {
            let rendered = err.to_string();
            if rendered.len() >= 4096 {
                return Err(finding("long_message", rendered));
            }
            if rendered.matches("error:").count() != 1 {
                return Err(finding("error_prefix", rendered));
            }
            let unlocated = err.line().is_none()
                && !matches!(
                    err.kind(),
                    SpecErrorKind::Empty | SpecErrorKind::TooLarge | SpecErrorKind::Io
                )
                && err.field().is_none();
            if unlocated {
                return Err(finding("unlocated", rendered));
            }
            return Ok((Outcome::Rejected(err.kind()), Shaders::default()));
        }
    };
    // The everything-on build of some scenes too: it computes every
    // constant at run time, in f32, rather than folding it.
    let general = bytes.iter().fold(0u8, |a, &b| a.wrapping_add(b)) % 8 == 0;
    let mut shaders = Shaders::default();
    for specialize in [lightc::Specialize::Full, lightc::Specialize::None] {
        if specialize == lightc::Specialize::None && !general {
            continue;
        }
        let options = Options {
            specialize,
            ..Options::default()
        };
        let compiled = lightc::compile(&scene, &options)
            .map_err(|e| finding("internal_error", format!("compile: {e}")))?;
        let shader = emit_and_reread(&compiled)?;
        if specialize == lightc::Specialize::Full && keep {
            shaders = shader;
        }
        finite_at_samples(&compiled)?;
    }
    let glsl = scene.accuracy != Accuracy::Half;
    Ok((Outcome::Accepted { glsl }, shaders))
}

fn finding(what: &'static str, detail: String) -> Finding {
    Finding { what, detail }
}

/// Every target; WGSL and SPIR-V back through naga's front ends and validator.
fn emit_and_reread(compiled: &lightc::Compiled) -> Result<Shaders, Finding> {
    let half = compiled.scene().accuracy == Accuracy::Half;
    let wgsl = compiled
        .wgsl()
        .map_err(|e| finding("internal_error", format!("WGSL: {e}")))?;
    reread_wgsl(&wgsl, compiled.lowered().half).map_err(|e| finding("wgsl_reread", e))?;
    let spirv = compiled
        .spirv()
        .map_err(|e| finding("internal_error", format!("SPIR-V: {e}")))?;
    reread_spirv(&spirv, compiled.lowered().half).map_err(|e| finding("spirv_reread", e))?;
    compiled
        .spirv_asm()
        .map_err(|e| finding("internal_error", format!("SPIR-V disassembly: {e}")))?;
    let mut glsl = Vec::new();
    for version in [GlslVersion::Desktop(330), GlslVersion::Es(300)] {
        for stage in Stage::ALL {
            match compiled.glsl(version, stage) {
                Ok(text) if !half => glsl.push((version, stage, text)),
                Err(lightc::EmitError::Unsupported { .. }) if half => {}
                Ok(_) => return Err(finding("glsl_emit", "GLSL for a Half scene".into())),
                Err(e) => return Err(finding("glsl_emit", format!("GLSL {version}: {e}"))),
            }
        }
    }
    Ok(Shaders { spirv, glsl })
}

fn capabilities(half: bool) -> naga::valid::Capabilities {
    if half {
        naga::valid::Capabilities::SHADER_FLOAT16
    } else {
        naga::valid::Capabilities::empty()
    }
}

/// Parses WGSL with naga's WGSL front end and validates the module: what
/// wgpu's `create_shader_module` does with it.
pub fn reread_wgsl(wgsl: &str, half: bool) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(wgsl)
        .map_err(|e| format!("{}\n{wgsl}", e.emit_to_string(wgsl)))?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities(half))
        .validate(&module)
        .map_err(|e| format!("{:?}\n{wgsl}", e.into_inner()))?;
    Ok(())
}

/// Parses SPIR-V with naga's SPIR-V front end and validates the module.
pub fn reread_spirv(words: &[u32], half: bool) -> Result<(), String> {
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    let module = naga::front::spv::parse_u8_slice(&bytes, &naga::front::spv::Options::default())
        .map_err(|e| format!("naga's SPIR-V front end: {e}"))?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities(half))
        .validate(&module)
        .map_err(|e| format!("naga's validator on the SPIR-V: {:?}", e.into_inner()))?;
    Ok(())
}

/// Whether a sample keeps a scene's declared ranges (all of them hold for
/// a scene that declares none): the eye-space distance and depth, the
/// object-space position box and the normal's length (to f32 rounding).
fn within_ranges(
    ranges: &lightc::spec::Ranges,
    eye: [f64; 3],
    position: [f64; 3],
    normal: [f64; 3],
) -> bool {
    let inside = |r: Option<[f64; 2]>, x: f64| r.is_none_or(|[lo, hi]| lo <= x && x <= hi);
    let distance = eye.iter().map(|x| x * x).sum::<f64>().sqrt();
    let length = normal.iter().map(|x| x * x).sum::<f64>().sqrt();
    let slack = |r: Option<[f64; 2]>| r.map(|[lo, hi]| [lo * (1.0 - 1e-6), hi * (1.0 + 1e-6)]);
    inside(ranges.eye_distance, distance)
        && inside(ranges.eye_depth, -eye[2])
        && inside(slack(ranges.normal_length), length)
        && ranges
            .position
            .is_none_or(|[lo, hi]| (0..3).all(|k| lo[k] <= position[k] && position[k] <= hi[k]))
}

/// No node's value is NaN and the colour is finite at each sample, in f32
/// (and the colour in f64), on both faces.
///
/// The samples lie in the domain the value range promises finiteness in:
/// eye-space points (at the origin, near it, 10³⁰ away, at each light's
/// point) and unit eye-space normals, mapped back to object space through
/// the spec's `model_view` (a normal `u` in eye space is `Mᵀ u` in object
/// space, since the normal matrix is `M⁻ᵀ`).
fn finite_at_samples(compiled: &lightc::Compiled) -> Result<(), Finding> {
    let scene = compiled.scene();
    let m = scene.model_view;
    let mut eyes: Vec<[f64; 3]> = vec![
        [0.0, 0.0, 0.0],
        [0.5, -1.0, -3.0],
        [-2.0, 1.5, 1.0],
        [0.0, 0.0, -1e30],
        [3e36, -2e36, 1e36],
    ];
    for light in scene.lights.iter().take(4) {
        if !light.is_directional() {
            let [x, y, z, w] = light.position;
            eyes.push([x / w, y / w, z / w]);
        }
    }
    // A scene with declared ranges promises nothing outside them
    // (`docs/spec-format.md`, "Declared input ranges"): its samples are
    // the ones inside, with one more straight ahead at a declared depth.
    let ranges = &scene.ranges;
    if ranges.any() {
        let [lo, hi] = match (ranges.eye_depth, ranges.eye_distance) {
            (Some([a, b]), Some([c, d])) => [a.max(c), b.min(d)],
            (Some(r), None) | (None, Some(r)) => r,
            (None, None) => [1.0, 1.0],
        };
        eyes.push([0.0, 0.0, -0.5 * (lo + hi)]);
    }
    let normals: [[f64; 3]; 4] = [
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
        [0.6, 0.0, 0.8],
        [-0.48, 0.6, -0.64],
    ];
    let uniforms = compiled.default_uniforms();
    let env_uniforms = uniforms.to::<f32>();
    for (k, eye) in eyes.iter().enumerate() {
        let Some(position) = object_point(&m, *eye) else {
            continue;
        };
        let u = normals[k % normals.len()];
        let normal: [f64; 3] = std::array::from_fn(|j| (0..3).map(|i| m[j][i] * u[i]).sum());
        if !within_ranges(ranges, *eye, position, normal) {
            continue;
        }
        for face in [Face::Front, Face::Back] {
            let env = lightc::interp::Env {
                position: position.map(|x| x as f32),
                normal: normal.map(|x| x as f32),
                texcoord: [0.3, 0.7],
                tangent: [1.0, 0.0, 0.0, 1.0],
                front_facing: face == Face::Front,
                uniforms: env_uniforms.clone(),
                textures: compiled.textures().clone(),
            };
            let values = lightc::interp::eval_all(compiled.program(), &env, &[]);
            // No node the colour depends on is NaN (a NaN is a 0 · ∞ or
            // ∞ − ∞ somewhere, which the interpreter's clamp would hide). A
            // guard's unselected arm may be NaN (`normalize(0)` beside its
            // zero), so a select's operands count only through the arm it
            // takes. An infinity is legitimate in one place, the
            // attenuation's denominator `k0 + d (k1 + k2 d)` far away, whose
            // reciprocal is GL's limit 0.
            let live = live_nodes(compiled.program(), &values);
            for (i, value) in values.iter().enumerate().filter(|(i, _)| live[*i]) {
                if let lightc::interp::Value::Float(v, n) = value {
                    if v[..usize::from(*n)].iter().any(|x| x.is_nan()) {
                        return Err(finding(
                            "nan",
                            format!(
                                "node %{i} is {v:?} at eye point {eye:?}, eye normal {u:?}, {face:?} face\n{}",
                                compiled.ir_text()
                            ),
                        ));
                    }
                }
            }
            let color = values[compiled.program().color.index()].as_vec4();
            if color.iter().any(|c| !c.is_finite()) {
                return Err(finding(
                    "non_finite",
                    format!("f32 colour {color:?} at eye point {eye:?}"),
                ));
            }
            let rgba = compiled.eval_with(
                &lightc::Sample { position, normal },
                face,
                Precision::F64,
                &uniforms,
            );
            if rgba.iter().any(|c| !c.is_finite()) {
                return Err(finding(
                    "non_finite",
                    format!("f64 colour {rgba:?} at eye point {eye:?}"),
                ));
            }
        }
    }
    Ok(())
}

/// The nodes whose values the colour depends on, following each select
/// through the arm its condition takes.
fn live_nodes(program: &lightc::ir::Program, values: &[lightc::interp::Value<f32>]) -> Vec<bool> {
    use lightc::ir::Expr;
    let mut live = vec![false; program.nodes.len()];
    live[program.color.index()] = true;
    for i in (0..program.nodes.len()).rev() {
        if !live[i] {
            continue;
        }
        match &program.nodes[i].expr {
            Expr::Select {
                condition,
                accept,
                reject,
            } => {
                live[condition.index()] = true;
                let taken = match values[condition.index()] {
                    lightc::interp::Value::Bool(true) => accept,
                    _ => reject,
                };
                live[taken.index()] = true;
            }
            expr => {
                for h in expr.operands() {
                    live[h.index()] = true;
                }
            }
        }
    }
    live
}

/// The object-space point that the affine `m` carries to `eye`, when the
/// upper 3×3 can be inverted well enough to hit it.
fn object_point(m: &[[f64; 4]; 4], eye: [f64; 3]) -> Option<[f64; 3]> {
    let a = |r: usize, c: usize| m[c][r];
    let d: [f64; 3] = std::array::from_fn(|r| eye[r] - m[3][r]);
    let det = a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1))
        - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0))
        + a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    // Cramer's rule.
    let column = |k: usize| -> f64 {
        let e = |r: usize, c: usize| if c == k { d[r] } else { a(r, c) };
        (e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1))
            - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0))
            + e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0)))
            / det
    };
    let p = [column(0), column(1), column(2)];
    // Only where the f32 position maps back near the eye point: a model-view
    // that scales by 1e30 has no f32 object point for every eye point.
    let back: [f64; 3] = std::array::from_fn(|r| {
        (0..3)
            .map(|c| a(r, c) * f64::from(p[c] as f32))
            .sum::<f64>()
            + m[3][r]
    });
    let close = (0..3).all(|r| (back[r] - eye[r]).abs() <= 1e-3 * eye[r].abs().max(1.0));
    (p.iter().all(|x| (*x as f32).is_finite()) && close).then_some(p)
}

// ---------------------------------------------------------------------------
// The generator.

/// 2¹²⁶, the largest magnitude of a number that is not a colour.
const MOST: f64 = lightc::spec::MAX_MAGNITUDE;

/// A random spec's RON text, from the documented grammar.
pub fn generate(rng: &mut Rng) -> String {
    let mut g = Gen {
        rng,
        out: String::new(),
    };
    g.scene();
    g.out
}

struct Gen<'a> {
    rng: &'a mut Rng,
    out: String,
}

impl Gen<'_> {
    fn chance(&mut self, p: f64) -> bool {
        self.rng.chance(p)
    }

    fn sep(&mut self) {
        match self.rng.below(12) {
            0 => self.out.push_str("\n    "),
            1 => self.out.push_str(" /* c */ "),
            2 => self.out.push_str("// line\n"),
            3 => {}
            _ => self.out.push(' '),
        }
    }

    /// A number as RON text: integers sometimes, exponents sometimes.
    fn write_number(&mut self, x: f64) {
        let text = if x == x.trunc() && x.abs() < 1e15 && self.chance(0.3) {
            format!("{}", x as i64)
        } else if self.chance(0.5) {
            format!("{x:e}")
        } else {
            format!("{x:?}")
        };
        self.out.push_str(&text);
    }

    /// A colour component: mostly ordinary, often at the edges of ±1024.
    fn colour_component(&mut self) -> f64 {
        match self.rng.below(12) {
            0 => 0.0,
            1 => 1024.0,
            2 => -1024.0,
            3 => 1e-45,
            4 => -self.rng.range(0.0, 2.0),
            5 => self.rng.range(-1024.0, 1024.0),
            6 => 1.0,
            _ => self.rng.unit(),
        }
    }

    /// Any other number: ordinary, or at the edges of ±2¹²⁶.
    fn any(&mut self) -> f64 {
        match self.rng.below(14) {
            0 => 0.0,
            1 => MOST,
            2 => -MOST,
            3 => 1e30,
            4 => -1e-30,
            5 => 1e-45,
            6 => 1e20,
            7 => self.rng.range(-1e6, 1e6),
            8 => f64::from(f32::MIN_POSITIVE),
            _ => self.rng.range(-4.0, 4.0),
        }
    }

    fn non_negative(&mut self) -> f64 {
        match self.rng.below(8) {
            0 => 0.0,
            1 => MOST,
            2 => 1e-30,
            3 => 1e-45,
            4 => 1.0,
            _ => self.rng.range(0.0, 2.0),
        }
    }

    fn tuple(&mut self, values: &[f64]) {
        self.out.push('(');
        for (i, &v) in values.iter().enumerate() {
            if i > 0 {
                self.out.push_str(", ");
            }
            self.write_number(v);
        }
        self.out.push(')');
    }

    fn colour(&mut self) {
        let c: Vec<f64> = (0..4).map(|_| self.colour_component()).collect();
        self.tuple(&c);
    }

    fn field(&mut self, name: &str) {
        self.sep();
        let _ = write!(self.out, "{name}: ");
    }

    fn scene(&mut self) {
        let shading_fragment = self.chance(0.5);
        let textured = shading_fragment && self.chance(0.2);
        if self.chance(0.8) {
            self.out.push_str("Scene");
        }
        self.out.push('(');
        if shading_fragment || self.chance(0.5) {
            self.field("shading");
            self.out.push_str(if shading_fragment {
                "PerFragment"
            } else {
                "PerVertex"
            });
            self.out.push(',');
        }
        let picks: [(&str, &[&str]); 3] = [
            (
                "model",
                &["BlinnPhong", "Phong", "Lambert", "NormalizedBlinnPhong"],
            ),
            ("accuracy", &["Exact", "Fast", "Approximate", "Half"]),
            ("local_viewer", &["true", "false"]),
        ];
        for (name, values) in picks {
            if self.chance(0.6) {
                self.field(name);
                let v = self.rng.pick(values);
                self.out.push_str(v);
                self.out.push(',');
            }
        }
        for flag in ["two_side", "separate_specular", "normalize"] {
            if self.chance(0.4) {
                self.field(flag);
                self.out.push_str(if self.rng.chance(0.5) {
                    "true"
                } else {
                    "false"
                });
                self.out.push(',');
            }
        }
        if self.chance(0.5) {
            self.field("scene_ambient");
            self.colour();
            self.out.push(',');
        }
        if self.chance(0.3) {
            self.field("model_view");
            self.model_view();
            self.out.push(',');
        }
        if self.chance(0.7) {
            self.field("front");
            self.material();
            self.out.push(',');
        }
        let has_back = self.chance(0.3);
        if has_back {
            self.field("back");
            if self.chance(0.3) {
                self.out.push_str("Some(");
                self.material();
                self.out.push(')');
            } else {
                self.material();
            }
            self.out.push(',');
        } else if self.chance(0.1) {
            self.field("back");
            self.out.push_str("None,");
        }
        let lights = if self.chance(0.1) {
            None
        } else if self.chance(0.03) {
            Some(32)
        } else {
            Some(self.rng.below(5))
        };
        let mut points = 0;
        if let Some(count) = lights {
            self.field("lights");
            self.out.push('[');
            for _ in 0..count {
                points += self.light(points);
                self.out.push(',');
            }
            self.out.push(']');
            self.out.push(',');
        }
        if self.chance(0.3) {
            self.dynamic(lights.unwrap_or(1), has_back);
        }
        if self.chance(0.25) {
            self.fog();
        }
        if textured {
            self.textures();
        }
        self.out.push(')');
    }

    fn material(&mut self) {
        if self.chance(0.2) {
            self.out.push_str("Material");
        }
        self.out.push('(');
        for name in ["ambient", "diffuse", "specular", "emission"] {
            if self.chance(0.5) {
                self.field(name);
                self.colour();
                self.out.push(',');
            }
        }
        if self.chance(0.6) {
            self.field("shininess");
            let s = match self.rng.below(4) {
                0 => 0.0,
                1 => 128.0,
                _ => self.rng.range(0.0, 128.0),
            };
            self.write_number(s);
        }
        self.out.push(')');
    }

    /// One light, after `points` point lights; returns how many points it
    /// expands into.
    fn light(&mut self, points: usize) -> usize {
        self.out.push('(');
        let directional = self.chance(0.35);
        let (x, y, z) = (self.any(), self.any(), self.any());
        let (x, y, z) = if directional && x == 0.0 && y == 0.0 && z == 0.0 {
            (0.0, 0.0, 1.0)
        } else {
            (x, y, z)
        };
        let largest = x.abs().max(y.abs()).max(z.abs());
        let w = if directional {
            0.0
        } else {
            match self.rng.below(5) {
                // The smallest w that keeps the point in range, and a little more.
                0 if largest > 0.0 => (largest / MOST * 1.0001).max(1e-38),
                1 => -1.0,
                2 => 0.5,
                _ => 1.0,
            }
        };
        // Keep the point inside the range (most of the time: a point past
        // it is a refusal, which is worth meeting too).
        let scale = if directional || largest / w.abs() <= MOST || self.chance(0.05) {
            1.0
        } else {
            MOST / 2.0 / (largest / w.abs())
        };
        let far = !directional && largest * scale / w.abs() > MOST / 4.0;
        self.field("position");
        self.tuple(&[x * scale, y * scale, z * scale, w]);
        self.out.push(',');
        for name in ["ambient", "diffuse", "specular"] {
            if self.chance(0.4) {
                self.field(name);
                self.colour();
                self.out.push(',');
            }
        }
        if self.chance(0.4) {
            let cutoff = match self.rng.below(5) {
                0 => 0.0,
                1 => 90.0,
                2 => 180.0,
                _ => self.rng.range(0.0, 90.0),
            };
            self.field("spot_cutoff");
            self.write_number(cutoff);
            self.out.push(',');
            self.field("spot_direction");
            let mut d = [self.any(), self.any(), self.any()];
            if d.iter().all(|c| (*c as f32) == 0.0) {
                d[2] = -1.0;
            }
            self.tuple(&d);
            self.out.push(',');
            self.field("spot_exponent");
            let e = if self.chance(0.3) {
                128.0
            } else {
                self.rng.range(0.0, 128.0)
            };
            self.write_number(e);
            self.out.push(',');
        }
        for name in [
            "constant_attenuation",
            "linear_attenuation",
            "quadratic_attenuation",
        ] {
            if self.chance(0.3) {
                self.field(name);
                let k = self.non_negative();
                self.write_number(k);
                self.out.push(',');
            }
        }
        let mut count = 1;
        if !directional && points < 40 && self.chance(0.15) {
            // Edges of a few units, or of 10^37 for a light far out.
            let edge = |g: &mut Gen<'_>| {
                let s = if far { 1e37 } else { 1.0 };
                [s * g.rng.range(-2.0, 2.0), s * g.rng.range(-1.0, 1.0), 0.0]
            };
            self.field("shape");
            if self.chance(0.5) {
                let (nu, nv) = (1 + self.rng.below(4), 1 + self.rng.below(4));
                count = nu * nv;
                let (u, v) = (edge(self), edge(self));
                let _ = write!(self.out, "Area(u: ");
                self.tuple(&u);
                self.out.push_str(", v: ");
                self.tuple(&v);
                let _ = write!(self.out, ", samples: ({nu}, {nv}))");
            } else {
                let n = 1 + self.rng.below(8);
                count = n;
                let axis = edge(self);
                self.out.push_str("Linear(axis: ");
                self.tuple(&axis);
                let _ = write!(self.out, ", samples: {n})");
            }
        }
        self.out.push(')');
        count
    }

    fn model_view(&mut self) {
        let (s, t) = match self.rng.below(5) {
            0 => (1e18, 1e20),
            1 => (1e-18, 0.0),
            2 => (-2.0, 3.0),
            _ => (self.rng.range(0.25, 4.0), self.rng.range(-10.0, 10.0)),
        };
        let angle = self.rng.range(0.0, std::f64::consts::TAU);
        let (c, sn) = (angle.cos(), angle.sin());
        let m = [
            [c * s, sn * s, 0.0, 0.0],
            [-sn * s, c * s, 0.0, 0.0],
            [0.0, 0.0, s, 0.0],
            [t, -t, t * 0.5, 1.0],
        ];
        self.out.push('(');
        for column in m {
            self.tuple(&column);
            self.out.push_str(", ");
        }
        self.out.push(')');
    }

    fn dynamic(&mut self, lights: usize, has_back: bool) {
        let mut paths = vec![
            "scene_ambient".to_owned(),
            "front".into(),
            "front.shininess".into(),
        ];
        if has_back {
            paths.push("back.diffuse".into());
        }
        for i in 0..lights.min(4) {
            paths.push(format!("lights[{i}]"));
            paths.push(format!("lights[{i}].position"));
            paths.push(format!("lights[{i}].spot_cutoff"));
        }
        self.field("dynamic");
        self.out.push('[');
        for _ in 0..1 + self.rng.below(3) {
            let p = paths[self.rng.below(paths.len())].clone();
            let _ = write!(self.out, "\"{p}\", ");
        }
        self.out.push_str("],");
    }

    fn fog(&mut self) {
        self.field("fog");
        let mode = self.rng.pick(&["Linear", "Exp", "Exp2"]);
        let _ = write!(self.out, "(mode: {mode}, ");
        let density = self.non_negative();
        self.out.push_str("density: ");
        self.write_number(density);
        let start = match self.rng.below(4) {
            0 => -MOST / 2.0,
            1 => 1e30,
            _ => self.rng.range(-1.0, 4.0),
        };
        let gap = match self.rng.below(4) {
            0 => start.abs().max(1.0) * 1e-6,
            1 => MOST / 2.0,
            _ => self.rng.range(0.5, 8.0),
        };
        self.out.push_str(", start: ");
        self.write_number(start);
        self.out.push_str(", end: ");
        self.write_number(start + gap);
        self.out.push_str(", color: ");
        self.colour();
        self.out.push_str("),");
    }

    fn texture(&mut self, size: (u32, u32)) {
        let (w, h) = size;
        let texel = |g: &mut Gen<'_>| -> [f64; 4] {
            std::array::from_fn(|_| match g.rng.below(4) {
                0 => 0.0,
                1 => 1.0,
                _ => g.rng.unit(),
            })
        };
        match self.rng.below(3) {
            0 => {
                let _ = write!(self.out, "Checker(size: ({w}, {h}), a: ");
                let a = texel(self);
                self.tuple(&a);
                self.out.push_str(", b: ");
                let b = texel(self);
                self.tuple(&b);
                self.out.push(')');
            }
            1 => {
                let _ = write!(self.out, "Gradient(size: ({w}, {h}), from: ");
                let a = texel(self);
                self.tuple(&a);
                self.out.push_str(", to: ");
                let b = texel(self);
                self.tuple(&b);
                self.out.push(')');
            }
            _ => {
                let _ = write!(self.out, "Texels(size: ({w}, {h}), texels: [");
                for _ in 0..w * h {
                    let t = texel(self);
                    self.tuple(&t);
                    self.out.push(',');
                }
                self.out.push_str("])");
            }
        }
    }

    fn textures(&mut self) {
        self.field("textures");
        self.out.push('(');
        let size = |g: &mut Gen<'_>| (1 << g.rng.below(3), 1 << g.rng.below(3));
        if self.chance(0.6) {
            self.out.push_str("diffuse: ");
            let s = size(self);
            self.texture(s);
            self.out.push_str(", ");
        }
        if self.chance(0.4) {
            self.out.push_str("specular: ");
            let s = size(self);
            self.texture(s);
            self.out.push_str(", ");
        }
        if self.chance(0.5) {
            self.out.push_str(if self.rng.chance(0.5) {
                "normal: "
            } else {
                "bump: "
            });
            let s = size(self);
            self.texture(s);
            self.out.push_str(", bump_scale: ");
            let k = self.any();
            self.write_number(k);
            self.out.push_str(", ");
        }
        if self.chance(0.3) {
            let n = 1 << self.rng.below(3);
            self.out.push_str("environment: Cube(faces: [");
            for _ in 0..6 {
                self.texture((n, n));
                self.out.push_str(", ");
            }
            self.out.push_str("]), reflectivity: ");
            let r: Vec<f64> = (0..4).map(|_| self.rng.unit()).collect();
            self.tuple(&r);
        }
        self.out.push_str("),");
    }
}

// ---------------------------------------------------------------------------
// The mutator.

/// The tokens a mutation inserts: brackets, punctuation, names the format
/// has, and numbers at and past the edges of the value range.
const TOKENS: &[&str] = &[
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ",",
    ":",
    "\"",
    "'",
    "/*",
    "*/",
    "//",
    "\n",
    " ",
    "-",
    ".",
    "e",
    "0",
    "1",
    "-0",
    "1e-45",
    "1e-46",
    "1024",
    "1025",
    "8.507059173023462e37",
    "8.6e37",
    "3.4028235e38",
    "1e39",
    "1e400",
    "inf",
    "NaN",
    "None",
    "Some(",
    "Scene(",
    "Material(",
    "true",
    "PerFragment",
    "Half",
    "Cube(faces: [",
    "Area(u: (1, 0, 0), v: (0, 1, 0), samples: (2, 2))",
    "position: (1, 0, 0, 1e-45)",
    "dynamic: [\"lights[0]\"]",
    "shininess: 128",
    "spot_cutoff: 90",
    "r#\"",
    "\u{feff}",
    "\u{e9}",
    "\u{ff}",
];

/// `seed` with one to four random mutations.
pub fn mutate(seed: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut bytes = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let len = bytes.len();
        let at = if len == 0 { 0 } else { rng.below(len + 1) };
        match rng.below(7) {
            0 if len > 0 => {
                let i = at.min(len - 1);
                bytes[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let end = (at + 1 + rng.below(16)).min(len);
                bytes.drain(at.min(end)..end);
            }
            2 if len > 0 => {
                let end = (at + 1 + rng.below(32)).min(len);
                let piece = bytes[at.min(end)..end].to_vec();
                let to = rng.below(bytes.len() + 1);
                bytes.splice(to..to, piece);
            }
            3 => {
                // A number replaced by one at an edge. Byte offsets, not a
                // lossy decoding's: a U+FFFD for an invalid byte is three
                // bytes long, and offsets into it ran past the input (the
                // sweep found it; `mutate_takes_invalid_utf8` below).
                let digits: Vec<usize> = bytes
                    .iter()
                    .enumerate()
                    .filter(|(_, b)| b.is_ascii_digit())
                    .map(|(i, _)| i)
                    .collect();
                if let Some(&i) = digits.get(rng.below(digits.len().max(1))) {
                    let end = bytes[i..]
                        .iter()
                        .position(|&b| !(b.is_ascii_alphanumeric() || b == b'.' || b == b'-'))
                        .map_or(bytes.len(), |n| i + n);
                    let token = rng.pick(&TOKENS[20..30]);
                    bytes.splice(i..end, token.bytes());
                }
            }
            _ => {
                let token = rng.pick(TOKENS);
                bytes.splice(at..at, token.bytes());
            }
        }
    }
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn object_points_map_back() {
        let m = lightc::spec::IDENTITY;
        assert_eq!(object_point(&m, [1.0, 2.0, 3.0]), Some([1.0, 2.0, 3.0]));
    }

    /// A finding of the sweep (input 465 555 of seed `0x119c7e`): the
    /// mutator took a number's offsets from a lossy decoding of the bytes,
    /// whose U+FFFD is three bytes for one invalid byte, and sliced past
    /// the end of a seed that an earlier mutation had made invalid UTF-8.
    #[test]
    fn mutate_takes_invalid_utf8() {
        let seeds: [&[u8]; 3] = [
            b"\xff\xff\xff\xff\xff\xff(1, 2.5, 3e4, 1)",
            b"Scene(\xc3 lights: [(position: (\xff1.0, 2.0, \xfe3.0, 1))])",
            b"\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff 1 2 3 4 5 6 7 8",
        ];
        let mut rng = Rng::new(0x465_555);
        for _ in 0..3000 {
            for seed in seeds {
                mutate(seed, &mut rng);
            }
        }
    }
}
