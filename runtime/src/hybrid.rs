//! Hybrid drawing: the ubershader until the scene's specialised shader is
//! compiled, then the specialised one (Dolphin's "hybrid ubershaders").
//!
//! [`Hybrid::choose`] never compiles: it keys the scene
//! ([`lightc::VariantKey`]) and asks a [`lightc::Cache`] of render
//! pipelines, whose worker thread does both compiles of a miss (lightc's,
//! and the driver's at pipeline creation). Until the variant is ready it
//! returns the ubershader's pipeline, built once at start, with the scene
//! written into its uniforms. [`OnDemand`] is the baseline it is measured
//! against: it compiles a missing variant in the frame that first needs it.

use std::sync::Arc;

use lightc::cache::{CacheOptions, CacheStats, Lookup};
use lightc::interp::Uniforms;
use lightc::key::Target as KeyTarget;
use lightc::uber::{self, Shape, Uber, UberOptions};
use lightc::{Cache, Compiled, Options, Scene};

use crate::validate::Target;
use crate::{Depth, Gpu, Pipeline, RuntimeError, Topology};

/// A compiled variant: lightc's shader and its render pipeline.
#[derive(Debug)]
pub struct Variant {
    /// The compiled shader.
    pub compiled: Compiled,
    /// Its pipeline on the hybrid's device.
    pub pipeline: Arc<Pipeline>,
}

/// What to draw a frame with.
#[derive(Clone, Debug)]
pub struct Choice {
    /// The pipeline.
    pub pipeline: Arc<Pipeline>,
    /// The uniform block's bytes for the scene.
    pub uniforms: Vec<u8>,
    /// Whether it is the ubershader (the specialised shader is not ready).
    pub uber: bool,
}

/// How a hybrid renderer is set up.
#[derive(Clone, Copy, Debug)]
pub struct HybridOptions {
    /// The ubershader's light slots.
    pub max_lights: usize,
    /// Specialised pipelines held (least recently used evicted).
    pub capacity: usize,
    /// The target the shaders are emitted for (WGSL or SPIR-V, on Vulkan).
    pub target: Target,
    /// The pipelines' topology.
    pub topology: Topology,
    /// The pipelines' depth test.
    pub depth: Depth,
}

impl Default for HybridOptions {
    fn default() -> Self {
        HybridOptions {
            max_lights: uber::DEFAULT_MAX_LIGHTS,
            capacity: 64,
            target: Target::Wgsl,
            topology: Topology::Triangles,
            depth: Depth::Off,
        }
    }
}

/// The key target of a runtime target.
fn key_target(target: Target) -> KeyTarget {
    match target {
        Target::Wgsl => KeyTarget::Wgsl,
        Target::SpirV => KeyTarget::Spirv,
        Target::Glsl | Target::Gl330 | Target::Gles300 | Target::WebGl2 => {
            KeyTarget::Glsl(target.glsl_version().expect("a GLSL target has a version"))
        }
    }
}

/// Compiles a variant's pipeline: the shaders for `target`, then the driver.
fn pipeline(
    gpu: &Gpu,
    compiled: &Compiled,
    options: &HybridOptions,
) -> Result<Pipeline, RuntimeError> {
    if options.target.backend() != Some(gpu.backend()) {
        return Err(RuntimeError::Mismatch(format!(
            "{} does not run on wgpu's {:?} backend",
            options.target.name(),
            gpu.backend()
        )));
    }
    let shaders = options
        .target
        .shaders(compiled)
        .map_err(|e| RuntimeError::Mismatch(e.to_string()))?;
    let pipeline = gpu.pipeline_with(&shaders, options.topology, options.depth)?;
    if options.topology == Topology::Triangles {
        warm_up(gpu, compiled, &pipeline)?;
    }
    Ok(pipeline)
}

/// Draws one triangle over a 1 × 1 target with `pipeline`: drivers that
/// compile a shader at its first draw (lavapipe's llvmpipe JIT-compiles
/// its variants then) compile it here, on the thread that built it, and
/// not in the first frame that uses it.
fn warm_up(gpu: &Gpu, compiled: &Compiled, pipeline: &Pipeline) -> Result<(), RuntimeError> {
    let corner = |x: f32, y: f32| crate::Vertex {
        position: [x, y, 0.0],
        normal: [0.0, 0.0, 1.0],
    };
    let uniforms = compiled.uniform_bytes(&compiled.default_uniforms());
    gpu.render(
        pipeline,
        crate::Size {
            width: 1,
            height: 1,
        },
        &[corner(-1.0, -1.0), corner(3.0, -1.0), corner(-1.0, 3.0)],
        None,
        &[crate::Draw {
            uniforms,
            range: 0..3,
        }],
    )?;
    Ok(())
}

/// The uniform bytes a specialised variant takes for `scene`: the scene's
/// own `model_view` and values of its runtime parameters (the variant may
/// have been compiled from another scene of the same key).
fn specialised_uniforms(compiled: &Compiled, scene: &Scene, projection: [[f64; 4]; 4]) -> Vec<u8> {
    let params = scene.dynamic.iter().map(|p| p.value(scene)).collect();
    let mut uniforms = Uniforms::for_model_view(scene.model_view, params);
    uniforms.projection = projection;
    compiled.uniform_bytes(&uniforms)
}

/// The hybrid renderer of one shape (see the module docs).
pub struct Hybrid {
    uber: Uber,
    uber_pipeline: Arc<Pipeline>,
    cache: Cache<Variant>,
    /// The projection every frame uses.
    pub projection: [[f64; 4]; 4],
}

impl Hybrid {
    /// Compiles the ubershader of `shape` and its pipeline, warmed up with
    /// one draw (once, before the first frame), and starts the cache's
    /// worker, which warms each specialised pipeline up the same way.
    pub fn new(gpu: Arc<Gpu>, shape: &Shape, options: HybridOptions) -> Result<Hybrid, String> {
        let uber = uber::compile(
            shape,
            &UberOptions {
                max_lights: options.max_lights,
                ..UberOptions::default()
            },
        )
        .map_err(|e| e.to_string())?;
        let uber_pipeline =
            Arc::new(pipeline(&gpu, uber.compiled(), &options).map_err(|e| e.to_string())?);
        let worker_gpu = Arc::clone(&gpu);
        let cache = Cache::new(
            CacheOptions {
                capacity: options.capacity,
                workers: 1,
                options: Options::default(),
                target: key_target(options.target),
            },
            move |scene, program| {
                let compiled = lightc::compile_program(scene, &Options::default(), program)
                    .map_err(|e| e.to_string())?;
                let pipeline =
                    pipeline(&worker_gpu, &compiled, &options).map_err(|e| e.to_string())?;
                Ok(Variant {
                    compiled,
                    pipeline: Arc::new(pipeline),
                })
            },
        );
        Ok(Hybrid {
            uber,
            uber_pipeline,
            cache,
            projection: lightc::spec::IDENTITY,
        })
    }

    /// What to draw `scene` with this frame, at once: its specialised
    /// pipeline if compiled, else the ubershader (queueing the compile).
    /// A scene the ubershader cannot draw (too many lights, another shape)
    /// is an error while its specialised shader is not ready.
    pub fn choose(&self, scene: &Scene) -> Result<Choice, String> {
        match self.cache.get(scene) {
            Lookup::Ready(variant) => {
                let uniforms = specialised_uniforms(&variant.compiled, scene, self.projection);
                Ok(Choice {
                    pipeline: Arc::clone(&variant.pipeline),
                    uniforms,
                    uber: false,
                })
            }
            Lookup::Failed(e) => Err(e.to_string()),
            Lookup::Pending => self.uber_choice(scene),
        }
    }

    /// The ubershader with `scene` in its uniforms, whatever the cache
    /// holds: drawing with the ubershader alone, as Godot and PPSSPP do.
    pub fn uber_choice(&self, scene: &Scene) -> Result<Choice, String> {
        let mut uniforms = self.uber.uniforms(scene).map_err(|e| e.to_string())?;
        uniforms.projection = self.projection;
        Ok(Choice {
            pipeline: Arc::clone(&self.uber_pipeline),
            uniforms: self.uber.compiled().uniform_bytes(&uniforms),
            uber: true,
        })
    }

    /// Blocks until the cache's worker is idle (warm-up, tests).
    pub fn wait_idle(&self) {
        self.cache.wait_idle();
    }

    /// The cache's counts.
    pub fn stats(&self) -> CacheStats {
        self.cache.stats()
    }

    /// The ubershader.
    pub fn uber(&self) -> &Uber {
        &self.uber
    }
}

/// The baseline: compiles a missing variant (lightc, then the driver) in
/// the frame that first needs it, and keeps every variant it compiled.
pub struct OnDemand {
    gpu: Arc<Gpu>,
    options: HybridOptions,
    variants: Vec<(lightc::VariantKey, Arc<Variant>)>,
    /// The projection every frame uses.
    pub projection: [[f64; 4]; 4],
}

impl OnDemand {
    /// No variant compiled yet.
    pub fn new(gpu: Arc<Gpu>, options: HybridOptions) -> OnDemand {
        OnDemand {
            gpu,
            options,
            variants: Vec::new(),
            projection: lightc::spec::IDENTITY,
        }
    }

    /// What to draw `scene` with, compiling it first if it is new; the
    /// flag says whether this frame compiled.
    pub fn choose(&mut self, scene: &Scene) -> Result<(Choice, bool), String> {
        let program = lightc::build_program(scene, &Options::default());
        let key = lightc::VariantKey::of_program(
            scene,
            &program,
            &Options::default(),
            key_target(self.options.target),
        );
        let (variant, compiled_now) = match self.variants.iter().find(|(k, _)| *k == key) {
            Some((_, v)) => (Arc::clone(v), false),
            None => {
                let compiled = lightc::compile_program(scene, &Options::default(), program)
                    .map_err(|e| e.to_string())?;
                let pipeline =
                    pipeline(&self.gpu, &compiled, &self.options).map_err(|e| e.to_string())?;
                let v = Arc::new(Variant {
                    compiled,
                    pipeline: Arc::new(pipeline),
                });
                self.variants.push((key, Arc::clone(&v)));
                (v, true)
            }
        };
        let uniforms = specialised_uniforms(&variant.compiled, scene, self.projection);
        Ok((
            Choice {
                pipeline: Arc::clone(&variant.pipeline),
                uniforms,
                uber: false,
            },
            compiled_now,
        ))
    }
}
