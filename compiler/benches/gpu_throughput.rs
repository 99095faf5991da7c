//! Fragment throughput of lightc's generated shader against a hand-written
//! WGSL shader of the same scene, in the same run, on the same adapter.
//!
//! The scene is `specs/brass.ron` forced to per-fragment shading; the hand
//! shader is `benches/hand/brass_per_fragment.wgsl`, with the same ABI.
//! Both draw a full-screen grid (two triangles per cell, the viewport
//! covered exactly) whose normals vary like a hemisphere's, so the
//! lighting, highlight included, changes across the screen. Before timing,
//! the two images must agree within [`TOLERANCE`]: otherwise the
//! comparison would be meaningless.
//!
//! A round is one submission of `--draws` full-screen draws (no depth test:
//! every draw shades every pixel) followed by `device.poll(wait)`; rounds
//! alternate between the two shaders, and the medians are compared (and
//! the minima, the rounds least disturbed by other work on a busy machine).
//!
//! ```sh
//! cargo bench -p lightc --bench gpu_throughput [-- --size 1024 --draws 8 --rounds 15]
//! ```

use std::time::Duration;

use lightc::gpu::{Backend, Gpu, Shaders, Size, Topology, Vertex};
use lightc::interp::Uniforms;
use lightc::{Options, Shading};
use lightc_runtime::{CLEAR, Draw, Frame};

/// The hand-written shader of the scene.
const HAND: &str = include_str!("hand/brass_per_fragment.wgsl");
/// The spec, relative to the workspace root.
const SPEC: &str = "specs/brass.ron";
/// The largest colour difference allowed between the two shaders: a few
/// hundred f32 ulps at 1, far below one 8-bit step (the generated shader's
/// guarded normalisations round differently from a bare `normalize`).
const TOLERANCE: f32 = 1e-4;
/// Grid cells per side of the full-screen grid.
const GRID: u32 = 64;
/// How far the normals lean outwards at the screen's edge: the normal at
/// `(x, y)` is `(k x, k y, √(1 − k²(x² + y²)))`.
const LEAN: f32 = 0.7;

struct Args {
    size: u32,
    draws: u32,
    rounds: usize,
}

const USAGE: &str =
    "usage: cargo bench -p lightc --bench gpu_throughput [-- --size N --draws N --rounds N]";

fn args() -> Args {
    let mut args = Args {
        size: 1024,
        draws: 8,
        rounds: 15,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = |name: &str| -> u64 {
            let v = it.next().and_then(|v| v.parse().ok());
            v.filter(|&v| v > 0).unwrap_or_else(|| {
                eprintln!("{name} needs a positive integer\n{USAGE}");
                std::process::exit(2)
            })
        };
        match arg.as_str() {
            // `cargo bench` passes `--bench` to every harness.
            "--bench" => {}
            "--size" => args.size = value("--size").min(8192) as u32,
            "--draws" => args.draws = value("--draws") as u32,
            "--rounds" => args.rounds = value("--rounds") as usize,
            other => {
                eprintln!("unknown argument {other}\n{USAGE}");
                std::process::exit(2)
            }
        }
    }
    args
}

/// A `GRID`² grid over the square [−1, 1]² at z = 0, two counter-clockwise
/// triangles per cell, with hemisphere-like unit normals.
fn grid() -> (Vec<Vertex>, Vec<u32>) {
    let mut vertices = Vec::new();
    for i in 0..=GRID {
        for j in 0..=GRID {
            let x = -1.0 + 2.0 * j as f32 / GRID as f32;
            let y = -1.0 + 2.0 * i as f32 / GRID as f32;
            let (nx, ny) = (LEAN * x, LEAN * y);
            vertices.push(Vertex {
                position: [x, y, 0.0],
                normal: [nx, ny, (1.0 - nx * nx - ny * ny).sqrt()],
            });
        }
    }
    let at = |i: u32, j: u32| i * (GRID + 1) + j;
    let mut indices = Vec::new();
    for i in 0..GRID {
        for j in 0..GRID {
            let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
            indices.extend([a, b, c, a, c, d]);
        }
    }
    (vertices, indices)
}

fn median(times: &[Duration]) -> Duration {
    let mut sorted = times.to_vec();
    sorted.sort();
    sorted[sorted.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn main() {
    let args = args();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut scene = lightc::spec::load(&root.join(SPEC)).expect("the bench's spec loads");
    scene.shading = Shading::PerFragment;
    let compiled = lightc::compile(&scene, &Options::default()).expect("the spec compiles");
    let generated = compiled.wgsl().expect("WGSL");

    let gpu = match Gpu::new(Backend::Vulkan) {
        Ok(gpu) => gpu,
        Err(e) => {
            if std::env::var(lightc_runtime::SKIP_VAR).is_ok_and(|v| v == "1") {
                println!("SKIPPED: gpu_throughput ({e})");
                return;
            }
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };

    // The grid fills the viewport: an orthographic projection of [−1, 1]²,
    // the grid 3 units in front of the eye (the local viewer sees it at
    // that distance).
    let mut uniforms: Uniforms<f64> = compiled.default_uniforms();
    uniforms.set_model_view(
        glam::DMat4::from_translation(glam::DVec3::new(0.0, 0.0, -3.0)).to_cols_array_2d(),
    );
    uniforms.projection =
        glam::dcamera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.5, 10.0)
            .to_cols_array_2d();
    let block = compiled.uniform_bytes(&uniforms);
    assert_eq!(
        block.len(),
        lightc_runtime::TRANSFORMS_SIZE as usize,
        "the hand shader has no runtime parameters; the spec must not either"
    );
    let (vertices, indices) = grid();
    let size = Size {
        width: args.size,
        height: args.size,
    };
    let draw = Draw {
        uniforms: block,
        range: 0..indices.len() as u32,
    };
    let frame = |source: &str| -> Frame {
        let pipeline = gpu
            .pipeline(&Shaders::Wgsl(source.to_string()), Topology::Triangles)
            .expect("the pipeline builds");
        gpu.frame(
            &pipeline,
            size,
            &vertices,
            Some(&indices),
            std::slice::from_ref(&draw),
        )
        .expect("the frame sets up")
    };
    let frames = [("generated", frame(&generated)), ("hand", frame(HAND))];

    println!(
        "gpu_throughput: {SPEC} forced PerFragment, {w}x{h} full-screen grid ({GRID}x{GRID} cells, {t} triangles), \
         {d} draws per round, {r} rounds per shader, alternating",
        w = size.width,
        h = size.height,
        t = indices.len() / 3,
        d = args.draws,
        r = args.rounds,
    );
    println!("adapter Vulkan: {}", gpu.adapter_name());
    if gpu.adapter_name().contains("llvmpipe") {
        println!(
            "note: this adapter is lavapipe, a CPU rasteriser: the \"GPU\" is this machine's CPU cores, shared with \
             whatever else runs, so timings are noisy (a few % on an idle machine, tens of % on a busy one); \
             read the ratios, and the ratio of the fastest rounds when the machine is busy"
        );
    }

    // The two shaders must draw the same picture, or timing them compares nothing.
    let images: Vec<Vec<[f32; 4]>> = frames
        .iter()
        .map(|(_, f)| {
            gpu.draw(f, 1).expect("draws");
            gpu.read(f).expect("reads back")
        })
        .collect();
    let mut max_diff = 0f32;
    let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
    for (a, b) in images[0].iter().zip(&images[1]) {
        assert!(
            *a != CLEAR && *b != CLEAR,
            "the grid must cover every pixel"
        );
        for c in 0..4 {
            max_diff = max_diff.max((a[c] - b[c]).abs());
        }
        let l = a[0] + a[1] + a[2];
        (lo, hi) = (lo.min(l), hi.max(l));
    }
    println!(
        "agreement: max |generated - hand| = {max_diff:.2e} over {} pixels (tolerance {TOLERANCE:.0e}); r+g+b spans {lo:.3} to {hi:.3}",
        images[0].len()
    );
    assert!(
        max_diff <= TOLERANCE,
        "the hand-written shader draws different colours from lightc's ({max_diff:e} > {TOLERANCE:e})"
    );
    assert!(hi - lo > 1.0, "the lighting must vary across the screen");

    // Warm up (pipeline caches, first-touch of the targets), then alternate.
    for (_, f) in &frames {
        gpu.draw(f, args.draws).expect("draws");
    }
    let mut times: [Vec<Duration>; 2] = [Vec::new(), Vec::new()];
    for round in 0..args.rounds {
        let order = if round % 2 == 0 { [0, 1] } else { [1, 0] };
        for k in order {
            times[k].push(gpu.draw(&frames[k].1, args.draws).expect("draws"));
        }
    }

    let fragments = frames[0].1.pixels() * u64::from(args.draws);
    println!(
        "{:<10} {:>14} {:>12} {:>12} {:>16}",
        "shader", "median/round", "min/round", "max/round", "fragments/s"
    );
    let mut medians = [Duration::ZERO; 2];
    for (k, (name, _)) in frames.iter().enumerate() {
        let m = median(&times[k]);
        medians[k] = m;
        let min = times[k].iter().min().copied().unwrap_or_default();
        let max = times[k].iter().max().copied().unwrap_or_default();
        println!(
            "{name:<10} {:>11.2} ms {:>9.2} ms {:>9.2} ms {:>14.1} M",
            ms(m),
            ms(min),
            ms(max),
            fragments as f64 / m.as_secs_f64() / 1e6
        );
    }
    let ratio = medians[0].as_secs_f64() / medians[1].as_secs_f64();
    let fastest = |k: usize| times[k].iter().min().copied().unwrap_or_default();
    let fastest_ratio = fastest(0).as_secs_f64() / fastest(1).as_secs_f64();
    println!(
        "ratio generated/hand (median time per round): {ratio:.3} ({})",
        if ratio > 1.0 {
            format!(
                "the generated shader takes {:.1}% longer",
                (ratio - 1.0) * 100.0
            )
        } else {
            format!(
                "the generated shader takes {:.1}% less time",
                (1.0 - ratio) * 100.0
            )
        }
    );
    println!("ratio generated/hand (fastest round): {fastest_ratio:.3}");
}
