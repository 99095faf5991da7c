//! The variant-count-for-speed trade, measured on one adapter in one run
//! (`docs/variants.md`): per light count and shading frequency, the
//! ubershader's throughput against the specialised shader's (alternating
//! rounds of the full-screen grid), with its switches as uniforms and as
//! WGSL overrides; a specialised variant's compile time (p50, p99 over
//! random scenes); the SPIR-V sizes; the cache-hit cost; and batch
//! compilation at 1 and 2 threads.
//!
//! `cargo bench -p lightc-tests --bench variants [-- --scenes N --batch N --size N --rounds N]`
//! (`-- --only-batch --batch 10000` is the 10^4 run, without the GPU table).

use std::time::{Duration, Instant};

use lightc::uber::{self, Shape, Switches, UberOptions};
use lightc::{Cache, CacheOptions, Lookup, Model, Options, Scene, Shading};
use lightc_runtime::throughput::{self, grid_uniforms};
use lightc_runtime::{
    Backend, Depth, Draw, Frame, Gpu, Layout, Shaders, Size, TextureSet, Topology,
};
use lightc_tests::random::{self, Rng};

fn arg(name: &str, default: usize) -> usize {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// A one-sided Blinn-Phong scene with `n` random point, spot or directional lights.
fn scene(rng: &mut Rng, n: usize, shading: Shading) -> Scene {
    let mut s = random::scene(rng);
    s.shading = shading;
    s.model = Model::BlinnPhong;
    s.two_side = false;
    s.back = None;
    s.fog = None;
    s.lights = (0..n)
        .map(|_| {
            let mut l = random::light(rng);
            l.shape = lightc::LightShape::Point;
            l
        })
        .collect();
    s
}

fn frame(
    gpu: &Gpu,
    shaders: &Shaders,
    uniforms: Vec<u8>,
    size: u32,
    constants: &[(String, f64)],
) -> Frame {
    let (vertices, indices) = throughput::grid();
    let pipeline = gpu
        .pipeline_for(
            shaders,
            &Layout::lightc(lightc::abi::TRANSFORMS_SIZE, false),
            Topology::Triangles,
            Depth::Off,
            &TextureSet::none(),
            constants,
        )
        .unwrap();
    let draw = Draw {
        uniforms,
        range: 0..indices.len() as u32,
    };
    gpu.frame(
        &pipeline,
        Size {
            width: size,
            height: size,
        },
        &vertices,
        Some(&indices),
        &[draw],
    )
    .unwrap()
}

fn percentile(times: &mut [Duration], p: f64) -> Duration {
    times.sort();
    times[((times.len() - 1) as f64 * p).round() as usize]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn main() {
    let scenes = arg("--scenes", 1000);
    let batch = arg("--batch", 1000);
    let size = arg("--size", 256) as u32;
    let rounds = arg("--rounds", 9);
    if std::env::args().any(|a| a == "--only-batch") {
        return batch_compile(batch);
    }
    let gpu = Gpu::new(Backend::Vulkan).expect("a Vulkan adapter (lavapipe)");
    println!(
        "adapter: {}; grid {size}², {rounds} alternating rounds of 4 draws\n",
        gpu.adapter_name()
    );
    println!(
        "| lights | shading | uber ÷ specialised throughput (uniforms) | (overrides) | compile p50 / p99 (ms) | pipeline p50 (ms) | SPIR-V bytes uber / specialised |"
    );
    println!("|---|---|---|---|---|---|---|");
    let mut rng = Rng::new(0x07ad_e0ff);
    for shading in [Shading::PerVertex, Shading::PerFragment] {
        let shape = Shape::of(&Scene {
            shading,
            ..Scene::default()
        });
        let u = uber::compile(&shape, &UberOptions::default()).unwrap();
        let o = uber::compile(
            &shape,
            &UberOptions {
                switches: Switches::Overrides,
                ..UberOptions::default()
            },
        )
        .unwrap();
        for n in [1, 2, 8] {
            let s = scene(&mut rng, n, shading);
            let spec = lightc::compile(&s, &Options::default()).unwrap();
            let mut grid_scene = s.clone();
            grid_scene.model_view = grid_uniforms(&spec).model_view;
            let projection = grid_uniforms(&spec).projection;
            let mut uu = u.uniforms(&grid_scene).unwrap();
            uu.projection = projection;
            let ou = uu.clone();
            let f_spec = frame(
                &gpu,
                &Shaders::Wgsl(spec.wgsl().unwrap()),
                spec.uniform_bytes(&grid_uniforms(&spec)),
                size,
                &[],
            );
            let f_uber = frame(
                &gpu,
                &Shaders::Wgsl(u.compiled().wgsl().unwrap()),
                u.compiled().uniform_bytes(&uu),
                size,
                &[],
            );
            let f_over = frame(
                &gpu,
                &Shaders::Wgsl(o.compiled().wgsl().unwrap()),
                o.compiled().uniform_bytes(&ou),
                size,
                &o.constants(&ou),
            );
            let times = throughput::alternate(&gpu, &[&f_spec, &f_uber, &f_over], 4, rounds, || {})
                .unwrap();
            let [ts, tu, to] = [0, 1, 2].map(|i| throughput::median(&times[i]).as_secs_f64());
            // Compile time of a specialised variant: lightc, spec to SPIR-V.
            let mut compile_times: Vec<Duration> = (0..scenes)
                .map(|_| {
                    let s = scene(&mut rng, n, shading);
                    let t = Instant::now();
                    let c = lightc::compile(&s, &Options::default()).unwrap();
                    std::hint::black_box(c.spirv().unwrap());
                    t.elapsed()
                })
                .collect();
            // The driver's compile: the pipeline of a new variant.
            let mut pipeline_times: Vec<Duration> = (0..10)
                .map(|_| {
                    let s = scene(&mut rng, n, shading);
                    let c = lightc::compile(&s, &Options::default()).unwrap();
                    let shaders = Shaders::Wgsl(c.wgsl().unwrap());
                    let t = Instant::now();
                    std::hint::black_box(gpu.pipeline(&shaders, Topology::Triangles).unwrap());
                    t.elapsed()
                })
                .collect();
            println!(
                "| {n} | {shading:?} | {:.2} | {:.2} | {:.2} / {:.2} | {:.1} | {} / {} |",
                ts / tu,
                ts / to,
                ms(percentile(&mut compile_times, 0.5)),
                ms(percentile(&mut compile_times, 0.99)),
                ms(percentile(&mut pipeline_times, 0.5)),
                4 * u.compiled().spirv().unwrap().len(),
                4 * spec.spirv().unwrap().len(),
            );
        }
    }

    // The cache: a hit is the key (the IR built and hashed) and a lookup.
    let cache = Cache::compiler(CacheOptions::default());
    let s = scene(&mut rng, 8, Shading::PerFragment);
    cache.get(&s);
    cache.wait_idle();
    let mut hits: Vec<Duration> = (0..1000)
        .map(|_| {
            let t = Instant::now();
            assert!(matches!(cache.get(&s), Lookup::Ready(_)));
            t.elapsed()
        })
        .collect();
    let (key, _) = cache.key(&s);
    let mut lookups: Vec<Duration> = (0..1000)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(cache.get_key(&key));
            t.elapsed()
        })
        .collect();
    let mut full: Vec<Duration> = (0..100)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(
                lightc::compile(&s, &Options::default())
                    .unwrap()
                    .spirv()
                    .unwrap(),
            );
            t.elapsed()
        })
        .collect();
    println!(
        "\ncache hit (8 lights, per fragment): {:.1} µs median (key {:.1} µs of it; lookup by key {:.2} µs); \
         a compile to SPIR-V {:.2} ms: a hit costs {:.1}% of a compile",
        percentile(&mut hits, 0.5).as_secs_f64() * 1e6,
        (percentile(&mut hits, 0.5) - percentile(&mut lookups, 0.5)).as_secs_f64() * 1e6,
        percentile(&mut lookups, 0.5).as_secs_f64() * 1e6,
        ms(percentile(&mut full, 0.5)),
        100.0 * percentile(&mut hits, 0.5).as_secs_f64() / percentile(&mut full, 0.5).as_secs_f64(),
    );

    batch_compile(batch);
}

/// Batch compilation across cores: `batch` random scenes to SPIR-V at 1
/// and 2 threads.
fn batch_compile(batch: usize) {
    let mut rng = Rng::new(0xba7c4);
    let all: Vec<Scene> = (0..batch).map(|_| random::scene(&mut rng)).collect();
    let mut walls = Vec::new();
    for jobs in [1, 2] {
        let t = Instant::now();
        let out = lightc::batch::map(&all, jobs, |s| {
            let c = lightc::compile(s, &Options::default()).unwrap();
            c.spirv().unwrap().len()
        });
        std::hint::black_box(out);
        walls.push(t.elapsed());
    }
    println!(
        "batch: {batch} random scenes to SPIR-V: 1 thread {:.2} s, 2 threads {:.2} s, speed-up {:.2}",
        walls[0].as_secs_f64(),
        walls[1].as_secs_f64(),
        walls[0].as_secs_f64() / walls[1].as_secs_f64()
    );
}
