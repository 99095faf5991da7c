//! The ubershader: one shader for every scene of a [`Shape`] with up to
//! `max_lights` point lights, the scene written into its uniforms.
//!
//! A shape is what the ubershader's code depends on: the shading
//! frequency, the model, the accuracy tier, the sidedness and the texture
//! slots (which maps, their sizes, the bump scale and the reflectivity;
//! their texels are bound data). Everything else is a uniform: each light
//! slot's position, colours, attenuation and spot (as the runtime
//! parameters `lights_I_*` are), the materials and the scene ambient, and
//! the switches `lighting::uber` adds: the light count, each slot's type
//! (off, directional, point, spot), the local viewer, separate specular,
//! `normalize` and the fog. An area or linear light takes one slot per
//! sample point.
//!
//! [`Switches::Overrides`] makes the scalar switches WGSL `override`
//! constants, which a pipeline fixes when it is created (wgpu's
//! `PipelineCompilationOptions::constants`; [`Uber::constants`] gives
//! them); the driver then folds them and drops the code of the lights that
//! are off. That form is WGSL only: naga's SPIR-V and GLSL writers refuse
//! overrides, and wgpu 30 passes no specialisation constants to a
//! passthrough SPIR-V module, so SPIR-V and GLSL take the switches as
//! uniforms ([`Switches::Uniforms`], every target). Both forms have the
//! same IR and the same uniform block, so [`Uber::uniforms`] serves both
//! and the interpreter evaluates either exactly (`docs/variants.md`).

use crate::interp::Uniforms;
use crate::lighting::{LightKind, UberParams};
use crate::spec::{self, Light, LightShape, Material, Param, Scene, Textures};
use crate::{Accuracy, Compiled, Model, Options, Shading};

/// The light slots an ubershader has unless told otherwise: GL's eight.
pub const DEFAULT_MAX_LIGHTS: usize = 8;

/// How the ubershader's scalar switches reach it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Switches {
    /// Uniforms in the block: one compiled pipeline serves every scene of
    /// the shape. Every target.
    #[default]
    Uniforms,
    /// WGSL `override` constants: a pipeline per switch setting, each
    /// folded by the driver. WGSL only.
    Overrides,
}

/// Ubershader options.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct UberOptions {
    /// Light slots: the most point lights a scene may have (1 to
    /// [`spec::MAX_POINT_LIGHTS`]).
    pub max_lights: usize,
    /// How the switches are bound.
    pub switches: Switches,
}

impl Default for UberOptions {
    fn default() -> Self {
        UberOptions {
            max_lights: DEFAULT_MAX_LIGHTS,
            switches: Switches::Uniforms,
        }
    }
}

/// What an ubershader's code depends on (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// The shading frequency.
    pub shading: Shading,
    /// The specular model.
    pub model: Model,
    /// The accuracy tier.
    pub accuracy: Accuracy,
    /// `two_side`.
    pub two_side: bool,
    /// The texture maps; their texels are not part of the shape.
    pub textures: Textures,
    /// The output's colour encoding (`output: Linear | Srgb`).
    pub output: spec::Output,
}

impl Shape {
    /// The shape of a scene.
    pub fn of(scene: &Scene) -> Shape {
        Shape {
            shading: scene.shading,
            model: scene.model,
            accuracy: scene.accuracy,
            two_side: scene.two_side,
            textures: scene.textures.clone(),
            output: scene.output,
        }
    }

    /// Which field of `scene` does not match this shape, if one does not.
    fn mismatch(&self, scene: &Scene) -> Option<&'static str> {
        let other = Shape::of(scene);
        if other.shading != self.shading {
            Some("shading")
        } else if other.model != self.model {
            Some("model")
        } else if other.accuracy != self.accuracy {
            Some("accuracy")
        } else if other.two_side != self.two_side {
            Some("two_side")
        } else if !same_slots(&other.textures, &self.textures) {
            Some("textures")
        } else if other.output != self.output {
            Some("output")
        } else {
            None
        }
    }
}

/// Whether two scenes' maps compile to the same code: the same slots with
/// the same sampling declarations, bump scale and reflectivity, whatever
/// their texels and sizes (the shaders sample whatever is bound).
fn same_slots(a: &Textures, b: &Textures) -> bool {
    let sampling = |m: &Option<spec::Map>| m.as_ref().map(|m| m.sampling);
    let cube = |t: &Textures| t.environment.as_ref().map(|e| e.sampling);
    sampling(&a.diffuse) == sampling(&b.diffuse)
        && sampling(&a.specular) == sampling(&b.specular)
        && sampling(&a.normal) == sampling(&b.normal)
        && sampling(&a.bump) == sampling(&b.bump)
        && cube(a) == cube(b)
        && a.bump_scale == b.bump_scale
        && a.reflectivity == b.reflectivity
}

/// Why a scene cannot be drawn with an ubershader, or it cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum UberError {
    /// More point lights than slots.
    #[error(
        "the scene has {points} point lights (area and linear lights counted by their samples), and the ubershader has {max} slots"
    )]
    TooManyLights {
        /// The scene's point lights.
        points: usize,
        /// The ubershader's slots.
        max: usize,
    },
    /// The scene is of another shape.
    #[error("the scene's `{0}` differs from the ubershader's")]
    Shape(&'static str),
    /// The slot count is out of range.
    #[error("an ubershader has 1 to {max} light slots, not {0}", max = spec::MAX_POINT_LIGHTS)]
    MaxLights(usize),
    /// Compiling the ubershader failed (a lightc bug).
    #[error(transparent)]
    Compile(#[from] crate::Error),
}

/// A compiled ubershader.
#[derive(Debug)]
pub struct Uber {
    shape: Shape,
    options: UberOptions,
    params: UberParams,
    template: Scene,
    compiled: Compiled,
}

/// Builds and lowers the ubershader of a shape.
pub fn compile(shape: &Shape, options: &UberOptions) -> Result<Uber, UberError> {
    if !(1..=spec::MAX_POINT_LIGHTS).contains(&options.max_lights) {
        return Err(UberError::MaxLights(options.max_lights));
    }
    let template = template(shape, options.max_lights);
    let (program, params) = crate::lighting::build_uber(&template);
    let lowering = crate::lower::LowerOptions {
        overrides: match options.switches {
            Switches::Uniforms => Vec::new(),
            Switches::Overrides => params.switches(),
        },
        abi: template.abi.clone(),
        shading: template.shading,
        ..crate::lower::LowerOptions::default()
    };
    let lowered = crate::lower::lower_with(&program, &lowering).map_err(crate::Error::from)?;
    let compiled = Compiled {
        scene: template.clone(),
        options: Options::default(),
        program,
        lowered,
        lowering,
        textures: std::sync::OnceLock::new(),
        gl_lowered: std::sync::OnceLock::new(),
    };
    Ok(Uber {
        shape: shape.clone(),
        options: *options,
        params,
        template,
        compiled,
    })
}

/// The scene the ubershader is built from: `max_lights` point lights and
/// a back material when two-sided, every parameter dynamic.
fn template(shape: &Shape, max_lights: usize) -> Scene {
    let mut scene = Scene {
        shading: shape.shading,
        model: shape.model,
        accuracy: shape.accuracy,
        two_side: shape.two_side,
        back: shape.two_side.then(Material::default),
        lights: (0..max_lights).map(Light::gl_default).collect(),
        textures: shape.textures.clone(),
        output: shape.output,
        ..Scene::default()
    };
    scene.dynamic = every_param(&scene);
    scene
}

/// Every parameter of a scene, sorted (as `Scene::dynamic` is).
fn every_param(scene: &Scene) -> Vec<Param> {
    let mut out = Vec::new();
    let mut add = |path: &str| {
        out.extend(
            Param::parse_path(path, scene.lights.len(), scene.back.is_some())
                .expect("the template's own paths"),
        )
    };
    add("scene_ambient");
    add("front");
    if scene.back.is_some() {
        add("back");
    }
    for i in 0..scene.lights.len() {
        add(&format!("lights[{i}]"));
    }
    out.sort();
    out
}

impl Uber {
    /// The compiled shader: its IR, module, targets and interpreter.
    pub fn compiled(&self) -> &Compiled {
        &self.compiled
    }

    /// The compiled shader, taken out.
    pub fn into_compiled(self) -> Compiled {
        self.compiled
    }

    /// The shape it serves.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The options it was built with.
    pub fn options(&self) -> &UberOptions {
        &self.options
    }

    /// Where its switches sit among the uniforms.
    pub fn params(&self) -> &UberParams {
        &self.params
    }

    /// Whether `scene` can be drawn with it, and if not why.
    pub fn fits(&self, scene: &Scene) -> Result<(), UberError> {
        if let Some(field) = self.shape.mismatch(scene) {
            return Err(UberError::Shape(field));
        }
        let points: usize = scene.lights.iter().map(|l| l.shape.sample_count()).sum();
        if points > self.options.max_lights {
            return Err(UberError::TooManyLights {
                points,
                max: self.options.max_lights,
            });
        }
        Ok(())
    }

    /// The uniform values that draw `scene`: its `model_view`, its lights in
    /// the first slots (an area or linear light's samples each in one, at
    /// their eye-space points with their share of the colours), the other
    /// slots off, the materials, and the switches.
    pub fn uniforms(&self, scene: &Scene) -> Result<Uniforms<f64>, UberError> {
        self.fits(scene)?;
        let slots = slots(scene);
        let used = slots.len();
        let mut filled = self.template.clone();
        filled.scene_ambient = scene.scene_ambient;
        filled.front = scene.front.clone();
        if filled.back.is_some() {
            filled.back = Some(scene.back_material().clone());
        }
        for (i, light) in slots.into_iter().enumerate() {
            filled.lights[i] = light;
        }
        let mut params: Vec<[f64; 4]> = self
            .template
            .dynamic
            .iter()
            .map(|p| p.value(&filled))
            .collect();
        params.resize(self.compiled.program.params.len(), [0.0; 4]);
        let p = &self.params;
        let mut set = |index: u16, value: [f64; 4]| params[index as usize] = value;
        let scalar = |x: f64| [x, 0.0, 0.0, 0.0];
        let flag = |b: bool| scalar(f64::from(u8::from(b)));
        set(p.light_count, scalar(used as f64));
        for (i, &index) in p.light_types.iter().enumerate() {
            let kind = match filled.lights.get(i) {
                _ if i >= used => LightKind::Off,
                Some(l) if l.is_directional() => LightKind::Directional,
                Some(l) if l.is_spot() => LightKind::Spot,
                _ => LightKind::Point,
            };
            set(index, scalar(kind.value()));
        }
        set(p.local_viewer, flag(scene.local_viewer));
        set(p.separate_specular, flag(scene.separate_specular));
        set(
            p.normalize,
            scalar(match (scene.normalize, scene.rescale_normal) {
                (true, _) => 1.0,
                (false, true) => 2.0,
                (false, false) => 0.0,
            }),
        );
        let (mode, fog, color) = fog_uniforms(scene);
        set(p.fog_mode, scalar(mode));
        set(p.fog, fog);
        set(p.fog_color, color);
        Ok(Uniforms::for_model_view(scene.model_view, params))
    }

    /// The pipeline constants for the [`Switches::Overrides`] form: each
    /// switch's name and value in `uniforms` (from [`Uber::uniforms`]).
    pub fn constants(&self, uniforms: &Uniforms<f64>) -> Vec<(String, f64)> {
        self.params
            .switches()
            .into_iter()
            .map(|index| {
                let ident = self.compiled.program.params[index as usize].ident.clone();
                (ident, uniforms.params[index as usize][0])
            })
            .collect()
    }
}

/// A scene's point lights, one per slot: a point or directional light as
/// it is; each sample of an area or linear light at its eye-space point
/// (`w = 1`), with its share of the colours, as `lighting` expands it.
fn slots(scene: &Scene) -> Vec<Light> {
    let mut out = Vec::new();
    for light in &scene.lights {
        if light.shape == LightShape::Point || light.is_directional() {
            out.push(Light {
                shape: LightShape::Point,
                ..light.clone()
            });
            continue;
        }
        let offsets = light.shape.offsets();
        let share = 1.0 / offsets.len() as f64;
        let w = light.position[3];
        for offset in offsets {
            let mut sample = light.clone();
            sample.shape = LightShape::Point;
            sample.position = [
                light.position[0] / w + offset[0],
                light.position[1] / w + offset[1],
                light.position[2] / w + offset[2],
                1.0,
            ];
            for colour in [
                &mut sample.ambient,
                &mut sample.diffuse,
                &mut sample.specular,
            ] {
                for c in &mut colour[..3] {
                    *c *= share;
                }
            }
            out.push(sample);
        }
    }
    out
}

/// The fog switches: the mode (0 for none, and for exponential fog of
/// density 0, which the specialised shader leaves out too), the factors
/// the specialised shader folds, and the clamped colour.
fn fog_uniforms(scene: &Scene) -> (f64, [f64; 4], [f64; 4]) {
    let Some(fog) = scene.fog else {
        return (0.0, [0.0; 4], [0.0; 4]);
    };
    let mode = match fog.mode {
        spec::FogMode::Linear => 1.0,
        _ if fog.density == 0.0 => return (0.0, [0.0; 4], [0.0; 4]),
        spec::FogMode::Exp => 2.0,
        spec::FogMode::Exp2 => 3.0,
    };
    let factors = [
        fog.end,
        if fog.mode == spec::FogMode::Linear {
            1.0 / (fog.end - fog.start)
        } else {
            0.0
        },
        -fog.density * std::f64::consts::LOG2_E,
        fog.density,
    ];
    let mut color = fog.color;
    for c in &mut color[..3] {
        *c = c.clamp(0.0, 1.0);
    }
    (mode, factors, color)
}
