//! ABIs the spec chooses, and the module form, on real drivers (issue 11).
//!
//! Whole shaders under random ABIs (locations, formats, groups, bindings,
//! names, an application's transforms struct) run on all three targets;
//! the module form under the same ABI runs through a generated shader of
//! an application's kind (interleaved vertices at its own locations, an
//! instance buffer, a camera uniform lightc does not own) on Vulkan and on
//! GL. Both are held to the interpreter within the same bounds, on the
//! same plan, and the module's pixels agree with the whole shaders'
//! within one alternative of each pixel's bound.

use std::collections::BTreeMap;

use lightc::abi::{Form, Slot};
use lightc::interp::Uniforms;
use lightc::{Options, Scene, Shading};
use lightc_runtime::{
    self as gpu, Backend, Devices, Plan, PlanOptions, Report, Target, UserChoice, UserShader,
    model_views, samples,
};
use lightc_tests::random::{self, Rng};

use crate::gpu::devices;

/// Counts over many runs, and the failures.
#[derive(Default)]
struct Tally {
    runs: usize,
    samples: usize,
    fragments: usize,
    module_samples: usize,
    /// Per backend: the module's pixels compared with the whole shaders'
    /// on that backend (WGSL on Vulkan, GLSL on GL), and the largest
    /// difference.
    compared: BTreeMap<&'static str, (usize, f64)>,
    skipped_spirv: usize,
    /// Per target (the report's label: `wgsl`, `spirv`, `glsl`, `wgsl
    /// module (vulkan)`, `wgsl module (gl)`): runs, samples, fragments.
    by_target: BTreeMap<String, [usize; 3]>,
    failures: Vec<String>,
}

impl Tally {
    fn add(&mut self, name: &str, report: &Report) {
        self.runs += 1;
        self.samples += report.samples;
        self.fragments += report.samples - report.points;
        if report.label.contains("module") {
            self.module_samples += report.samples;
        }
        let counts = self.by_target.entry(report.label.clone()).or_default();
        counts[0] += 1;
        counts[1] += report.samples;
        counts[2] += report.samples - report.points;
        if !report.passed() {
            self.failures.push(format!("{name}: {}", report.details()));
        }
    }

    fn finish(&self, what: &str) {
        eprintln!(
            "{what}: {} runs, {} samples checked ({} triangle fragments; {} through the module \
             form), {} SPIR-V runs left out for sparse bindings",
            self.runs, self.samples, self.fragments, self.module_samples, self.skipped_spirv
        );
        for (pair, (compared, max_difference)) in &self.compared {
            eprintln!(
                "  {pair}: {compared} pixels agree within the bound (max difference \
                 {max_difference:.2e})"
            );
        }
        for (target, [runs, samples, fragments]) in &self.by_target {
            eprintln!(
                "  {target}: {runs} runs, {samples} samples ({fragments} triangle fragments)"
            );
        }
        assert!(
            self.failures.is_empty(),
            "{} of {} runs failed:\n{}",
            self.failures.len(),
            self.runs,
            self.failures.join("\n")
        );
    }
}

/// A random user shader's choices around `compiled`'s module: distinct
/// vertex and instance locations, the camera in a group the module does
/// not use or at a free binding of one it does, its members in a random
/// order.
fn user_choice(rng: &mut Rng, compiled: &lightc::Compiled) -> UserChoice {
    let mut locations: Vec<u32> = (0..=lightc::abi::MAX_LOCATION).collect();
    let mut take = || locations.remove(rng.below(locations.len()));
    let vertex = [take(), take(), take(), take()];
    let instance = [take(), take(), take(), take(), take(), take(), take()];
    let interface = compiled.interface();
    let used = interface.groups();
    let camera = if !used.is_empty() && rng.chance(0.5) {
        let group = rng.pick(&used);
        let binding = interface
            .group(group)
            .map(|r| r.slot.binding)
            .max()
            .unwrap_or(0)
            + 1;
        Slot { group, binding }
    } else {
        let free: Vec<u32> = (0..=lightc::abi::MAX_GROUP)
            .filter(|g| !used.contains(g))
            .collect();
        Slot {
            group: rng.pick(&free),
            binding: rng.below(3) as u32,
        }
    };
    let orders = [
        [0, 1, 2],
        [1, 0, 2],
        [2, 0, 1],
        [0, 2, 1],
        [1, 2, 0],
        [2, 1, 0],
    ];
    UserChoice {
        vertex,
        instance,
        camera,
        order: rng.pick(&orders),
    }
}

/// Checks `scene` (with its ABI) whole on every target that takes it and as
/// a module through a user shader on Vulkan and GL, all on one plan.
fn check_scene(devices: &Devices, rng: &mut Rng, name: &str, scene: &Scene, tally: &mut Tally) {
    lightc::spec::check(scene).unwrap_or_else(|e| panic!("{name}: the ABI is refused: {e}"));
    let whole =
        lightc::compile(scene, &Options::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
    let module_options = Options {
        form: Form::Module,
        ..Options::default()
    };
    let module = lightc::compile(scene, &module_options).unwrap_or_else(|e| panic!("{name}: {e}"));
    let defaults = whole.default_uniforms();
    let uniforms: Vec<Uniforms<f64>> = model_views(scene, 2)
        .into_iter()
        .map(|mv| {
            let mut u = defaults.clone();
            u.set_model_view(mv);
            u
        })
        .collect();
    let plan = Plan::new(
        &whole,
        &samples(scene, 64),
        &uniforms,
        // The precision any conforming Vulkan or GL adapter may have: one
        // plan serves every backend, for the agreement.
        PlanOptions {
            points: true,
            triangles: 8,
            ..PlanOptions::default()
        },
    );
    // The whole shaders' reports on each backend, for the agreement.
    let mut wgsl = None;
    let mut glsl = None;
    for target in Target::accepting(scene.accuracy) {
        if target == Target::SpirV && !whole.interface().is_dense() {
            tally.skipped_spirv += 1;
            continue;
        }
        let report = gpu::validate(&whole, &plan, devices, target)
            .unwrap_or_else(|e| panic!("{name}, {}: {e}", target.name()));
        tally.add(&format!("{name} whole"), &report);
        match target {
            Target::Wgsl => wgsl = Some(report),
            Target::Glsl => glsl = Some(report),
            // `Target::accepting` gives the wgpu targets alone.
            Target::SpirV | Target::Gl330 | Target::Gles300 | Target::WebGl2 => {}
        }
    }
    let choice = user_choice(rng, &module);
    let user = UserShader::generate(&module, &choice).unwrap_or_else(|e| panic!("{name}: {e}"));
    for backend in [Backend::Vulkan, Backend::Gl] {
        if backend == Backend::Gl && scene.accuracy == lightc::Accuracy::Half {
            continue;
        }
        let report = gpu::validate_module(&module, &plan, devices, backend, &user)
            .unwrap_or_else(|e| panic!("{name}, module on {backend:?}: {e}\n{}", user.wgsl));
        tally.add(&format!("{name} module"), &report);
        let (pair, whole) = match backend {
            Backend::Vulkan => ("module on Vulkan vs whole WGSL", &wgsl),
            Backend::Gl => ("module on GL vs whole GLSL", &glsl),
        };
        if let Some(whole) = whole {
            let agreement = plan.agreement(whole, &report);
            let (compared, max_difference) = tally.compared.entry(pair).or_default();
            *compared += agreement.compared;
            *max_difference = max_difference.max(agreement.max_difference);
            if !agreement.all() {
                tally.failures.push(format!(
                    "{name}: {pair}: the module and the whole shaders disagree: {agreement:?}"
                ));
            }
        }
    }
}

/// Every spec under a random ABI each, in its own frequency or the other
/// one by turns (a textured spec in its own), with dense bindings for
/// every other spec, so SPIR-V runs too. (`gpu.rs` runs every spec in
/// both frequencies under the default ABI.)
#[test]
fn every_spec_under_a_random_abi_whole_and_as_a_module() {
    let Some(devices) = devices() else { return };
    let mut rng = Rng::new(0xab1_0011);
    let mut tally = Tally::default();
    for (i, path) in lightc_tests::spec_paths().into_iter().enumerate() {
        let scene = lightc::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let shading = match (scene.textures.any(), i % 4 < 2) {
            (true, _) => scene.shading,
            (false, true) => Shading::PerVertex,
            (false, false) => Shading::PerFragment,
        };
        let mut scene = Scene { shading, ..scene };
        scene.abi = random::abi(&mut rng, &scene, i % 2 == 0);
        let label = format!("{name} {shading:?}");
        check_scene(&devices, &mut rng, &label, &scene, &mut tally);
    }
    tally.finish("every spec under a random ABI");
}

/// Seeded random scenes, each under a random ABI.
#[test]
fn random_scenes_under_random_abis() {
    let Some(devices) = devices() else { return };
    let mut rng = Rng::new(0x5eed_ab11);
    let mut tally = Tally::default();
    for i in 0..12 {
        let mut scene = random::scene(&mut rng);
        if rng.chance(0.5) {
            scene.dynamic = random::all_params(&scene);
        }
        let dense = rng.chance(0.5);
        scene.abi = random::abi(&mut rng, &scene, dense);
        check_scene(
            &devices,
            &mut rng,
            &format!("random scene {i}"),
            &scene,
            &mut tally,
        );
    }
    tally.finish("random scenes under random ABIs");
}

/// The default ABI's interface is the constants `docs/abi.md` lists.
#[test]
fn the_default_interface_is_the_documented_one() {
    use lightc::abi::{self, AttributeKind, ResourceKind, VertexFormat};
    let compiled =
        lightc::compile(&lightc_tests::spec("textured.ron"), &Options::default()).unwrap();
    let interface = compiled.interface();
    assert_eq!(
        interface.entry_points,
        Some((abi::VERTEX_ENTRY.into(), abi::FRAGMENT_ENTRY.into()))
    );
    let attributes: Vec<(AttributeKind, u32, VertexFormat)> = interface
        .attributes
        .iter()
        .map(|&(k, a)| (k, a.location, a.format))
        .collect();
    assert_eq!(
        attributes,
        [
            (AttributeKind::Position, 0, VertexFormat::Float32x3),
            (AttributeKind::Normal, 1, VertexFormat::Float32x3),
            (AttributeKind::TexCoord, 2, VertexFormat::Float32x2),
        ]
    );
    let slots: Vec<(u32, u32, &str)> = interface
        .resources
        .iter()
        .map(|r| (r.slot.group, r.slot.binding, r.name.as_str()))
        .collect();
    assert_eq!(
        slots,
        [
            (0, 0, "transforms"),
            (1, 0, "texture_sampler"),
            (1, 1, "diffuse_map"),
            (1, 2, "specular_map"),
        ]
    );
    assert!(matches!(
        interface.resources[0].kind,
        ResourceKind::Uniforms { size: 176 }
    ));
    assert!(interface.is_dense());
    assert_eq!(
        interface.gl_units().iter().map(|u| u.1).collect::<Vec<_>>(),
        [0, 0, 1]
    );
}

/// A module whose text was changed (a colour constant) fails the check
/// through the user shader: the check sees what the module computes.
#[test]
fn a_changed_module_fails_the_check() {
    let Some(devices) = devices() else { return };
    let scene = lightc_tests::spec("gl_defaults.ron");
    let whole = lightc::compile(&scene, &Options::default()).unwrap();
    let module_options = Options {
        form: Form::Module,
        ..Options::default()
    };
    let module = lightc::compile(&scene, &module_options).unwrap();
    let plan = Plan::new(
        &whole,
        &samples(&scene, 32),
        &[whole.default_uniforms()],
        PlanOptions::default(),
    );
    let user = UserShader::generate(&module, &UserChoice::around(&module)).unwrap();
    let text = gpu::validate::module::composed(&module, &user).unwrap();
    let report =
        gpu::validate_module_source(&module, &plan, &devices, Backend::Vulkan, &user, &text)
            .unwrap();
    assert!(report.passed(), "{}", report.details());
    let changed = text.replacen("vec3(0.8f)", "vec3(0.79f)", 1);
    assert_ne!(changed, text, "the diffuse term is in the text");
    let report =
        gpu::validate_module_source(&module, &plan, &devices, Backend::Vulkan, &user, &changed)
            .unwrap();
    assert!(
        !report.passed(),
        "a changed constant passed: {}",
        report.summary()
    );
}

/// naga_oil (0.23, on naga 30) composes the module, imported by its
/// `#define_import_path`, into a user shader, and the composed shader
/// passes the GPU check on the same plan as the whole shaders.
#[test]
fn naga_oil_composes_the_module_into_a_user_shader() {
    use naga_oil::compose::{
        ComposableModuleDescriptor, Composer, NagaModuleDescriptor, ShaderLanguage, ShaderType,
    };
    let Some(devices) = devices() else { return };
    let mut rng = Rng::new(0x0117);
    let mut tally = Tally::default();
    for name in [
        "two_sided.ron",
        "textured.ron",
        "animated_lights.ron",
        "fog.ron",
    ] {
        let mut scene = lightc_tests::spec(name);
        scene.abi = random::abi(&mut rng, &scene, true);
        scene.abi.import_path = Some("scene::lighting".into());
        let whole = lightc::compile(&scene, &Options::default()).unwrap();
        let module_options = Options {
            form: Form::Module,
            ..Options::default()
        };
        let module = lightc::compile(&scene, &module_options).unwrap();
        let text = module.wgsl().unwrap();
        assert!(
            text.starts_with("#define_import_path scene::lighting\n"),
            "{text}"
        );
        let functions: Vec<&str> = module
            .interface()
            .module
            .as_ref()
            .unwrap()
            .functions
            .iter()
            .map(|f| f.name.as_str())
            .collect();
        let user = UserShader::generate(&module, &user_choice(&mut rng, &module)).unwrap();
        let source = format!(
            "#import scene::lighting::{{{}}}\n\n{}",
            functions.join(", "),
            user.wgsl
        );
        let mut composer = Composer::default();
        composer
            .add_composable_module(ComposableModuleDescriptor {
                source: &text,
                file_path: "lighting.wgsl",
                language: ShaderLanguage::Wgsl,
                ..Default::default()
            })
            .unwrap_or_else(|e| panic!("{name}: naga_oil refuses the module: {e:?}"));
        let composed = composer
            .make_naga_module(NagaModuleDescriptor {
                source: &source,
                file_path: "user.wgsl",
                shader_type: ShaderType::Wgsl,
                ..Default::default()
            })
            .unwrap_or_else(|e| panic!("{name}: naga_oil cannot compose: {e:?}"));
        let info = naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::empty(),
        )
        .validate(&composed)
        .unwrap_or_else(|e| panic!("{name}: the composed module is invalid: {e:?}"));
        let wgsl = naga::back::wgsl::write_string(
            &composed,
            &info,
            naga::back::wgsl::WriterFlags::empty(),
        )
        .unwrap();
        let plan = Plan::new(
            &whole,
            &samples(&scene, 32),
            &[whole.default_uniforms()],
            PlanOptions::default(),
        );
        let report =
            gpu::validate_module_source(&module, &plan, &devices, Backend::Vulkan, &user, &wgsl)
                .unwrap_or_else(|e| panic!("{name}: {e}\n{wgsl}"));
        tally.add(&format!("{name} through naga_oil"), &report);
    }
    tally.finish("naga_oil");
}
