//! Fragment throughput of lightc's generated shaders against hand-written
//! WGSL shaders of the same scenes, in one run, on one adapter.
//!
//! The scenes and the hand-written shaders are `benches/hand/` (one
//! directional light on brass, shininess not whole; Lambert with a
//! directional and an attenuated positional light; a positional light
//! with quadratic attenuation and a local viewer; a spotlight), with the
//! same ABI as lightc's output. For each scene the hand-written shader and
//! four of lightc's are drawn: `Fast` and `Exact`, each with the scene's
//! declared ranges and without them. All draw a full-screen grid (two
//! triangles per cell, the viewport covered exactly) whose normals vary
//! like a hemisphere's, so the lighting, highlight included, changes
//! across the screen; the grid lies within every scene's declared ranges.
//! Before timing, every shader's image must agree with the hand-written
//! one within [`TOLERANCE`], and the largest difference is printed beside
//! its ratio. The hand-written shader is timed twice, as two shaders: the
//! second one's ratio to the first is the run's noise floor. Last comes the
//! pipeline floor (`hand/floor.wgsl`: the same vertex stage and varyings,
//! no lighting; its colours are not compared): what a shader costs above it
//! is its lighting, and no shader of the scene can be faster. Each shader
//! draws into three frames of its own in turn, so that where a frame's
//! memory lands is spread over every shader.
//!
//! A round is one submission of `--draws` full-screen draws (no depth test:
//! every draw shades every pixel) followed by `device.poll(wait)`; rounds
//! alternate between the shaders, every shader taking every place in the
//! round equally often (`throughput::round_order`).
//! Each round is timed twice: by the wall clock, and by the CPU time all
//! the process's threads spent in it (`throughput::alternate_rounds`; on
//! lavapipe that is the shader work itself, which other processes' load
//! delays but does not add to). Each shader's median round, and its
//! fastest, is compared with the hand-written one's. The summary says for
//! each of lightc's shaders whether it meets the issue's goal by the median
//! rounds' CPU time, the steadier measure on a shared machine (`Fast` and
//! `Exact` with ranges at most 1.00 × the hand-written, `Exact` without
//! ranges at most 1.05 ×; `Fast` without ranges is held to 1.00 too):
//! "met", "within the run's noise" where it misses by no more than the
//! hand-written shader timed again differs from itself, else "NOT met".
//! The figures are reported, never asserted.
//!
//! ```sh
//! cargo bench -p lightc-runtime --bench gpu_throughput [-- --size 1024 --draws 8 --rounds 15 --only NAME]
//! ```

mod hand;

use std::time::Duration;

use hand::{BASELINES, FLOOR_WGSL, Variant};
use lightc_runtime::throughput::{self, GRID};
use lightc_runtime::{Backend, Gpu, Shaders};
use lightc_runtime::{CLEAR, Frame};

/// The largest colour difference allowed between a generated shader and
/// the hand-written one: a few hundred f32 ulps at 1, far below one 8-bit
/// step (the shaders round differently: guarded normalisations, powers by
/// squaring in `Fast`).
const TOLERANCE: f32 = 1e-4;

/// How many frames (targets and buffers of their own) each shader draws
/// into, one per round in turn (`throughput::alternate_copies`).
const COPIES: usize = 3;

struct Args {
    size: u32,
    draws: u32,
    rounds: usize,
    only: Option<String>,
}

const USAGE: &str = "usage: cargo bench -p lightc-runtime --bench gpu_throughput [-- --size N --draws N --rounds N --only NAME]";

fn args() -> Args {
    let mut args = Args {
        size: 1024,
        draws: 8,
        rounds: 15,
        only: None,
    };
    let mut it = std::env::args().skip(1);
    let fail = |message: String| -> ! {
        eprintln!("{message}\n{USAGE}");
        std::process::exit(2)
    };
    while let Some(arg) = it.next() {
        let mut value = |name: &str| -> u64 {
            let v = it.next().and_then(|v| v.parse().ok());
            v.filter(|&v| v > 0)
                .unwrap_or_else(|| fail(format!("{name} needs a positive integer")))
        };
        match arg.as_str() {
            // `cargo bench` passes `--bench` to every harness.
            "--bench" => {}
            "--size" => args.size = value("--size").min(8192) as u32,
            "--draws" => args.draws = value("--draws") as u32,
            "--rounds" => args.rounds = value("--rounds") as usize,
            "--only" => {
                let name = it
                    .next()
                    .unwrap_or_else(|| fail("--only needs a baseline's name".into()));
                if !BASELINES.iter().any(|b| b.name == name) {
                    let names: Vec<&str> = BASELINES.iter().map(|b| b.name).collect();
                    fail(format!(
                        "no baseline {name}; there are {}",
                        names.join(", ")
                    ));
                }
                args.only = Some(name);
            }
            other => fail(format!("unknown argument {other}")),
        }
    }
    args
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// The largest component difference between two images, and the span of
/// `r + g + b` over the first.
fn difference(a: &[[f32; 4]], b: &[[f32; 4]]) -> (f32, f32, f32) {
    let mut max_diff = 0f32;
    let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
    for (p, q) in a.iter().zip(b) {
        assert!(
            *p != CLEAR && *q != CLEAR,
            "the grid must cover every pixel"
        );
        for c in 0..4 {
            max_diff = max_diff.max((p[c] - q[c]).abs());
        }
        let l = p[0] + p[1] + p[2];
        (lo, hi) = (lo.min(l), hi.max(l));
    }
    (max_diff, lo, hi)
}

fn main() {
    let args = args();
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
    println!(
        "gpu_throughput: {w}x{h} full-screen grid ({GRID}x{GRID} cells, {t} triangles), \
         {d} draws per round, {r} rounds per shader, alternating",
        w = args.size,
        h = args.size,
        t = 2 * GRID * GRID,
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
    let mut summary = Vec::new();
    for baseline in BASELINES
        .iter()
        .filter(|b| args.only.as_deref().is_none_or(|n| n == b.name))
    {
        let compiled: Vec<(Variant, lightc::Compiled)> = Variant::ALL
            .iter()
            .map(|&v| (v, baseline.compile(v)))
            .collect();
        // The grid fills the viewport (`throughput::grid_uniforms`); every
        // variant has the hand shader's uniform block (no parameters).
        let block = compiled[0]
            .1
            .uniform_bytes(&throughput::grid_uniforms(&compiled[0].1));
        assert_eq!(
            block.len(),
            lightc_runtime::TRANSFORMS_SIZE as usize,
            "the hand shaders have no runtime parameters; the specs must not either"
        );
        let frame = |source: String| -> Frame {
            throughput::grid_frame(&gpu, &Shaders::Wgsl(source), block.clone(), args.size)
                .expect("the frame sets up")
        };
        // The hand-written shader twice: the second copy's ratio to the
        // first is the run's own noise floor.
        let mut names = vec![
            "hand-written".to_string(),
            "hand-written (again)".to_string(),
        ];
        let mut sources = vec![baseline.wgsl.to_string(), baseline.wgsl.to_string()];
        for (variant, c) in &compiled {
            names.push(format!("lightc {}", variant.label()));
            sources.push(c.wgsl().expect("WGSL"));
        }
        // The pipeline floor, last; its colours are not the scene's.
        names.push("pipeline floor (no lighting)".to_string());
        sources.push(FLOOR_WGSL.to_string());
        let floor = names.len() - 1;
        // Each shader draws into COPIES frames of its own in turn.
        // Made copy by copy, every shader's first, then every shader's
        // second, …: made shader by shader, the first shader's frames were
        // the first memory the driver handed out (and, with the old fixed
        // round order, the hand-written shader timed against itself gave
        // 0.96–0.97 in every scene of one run).
        let mut copies: Vec<Vec<Frame>> = sources.iter().map(|_| Vec::new()).collect();
        for _ in 0..COPIES {
            for (c, source) in copies.iter_mut().zip(&sources) {
                c.push(frame(source.clone()));
            }
        }
        let frames: Vec<&Frame> = copies.iter().map(|c| &c[0]).collect();

        // The shaders must draw the same picture, or timing them compares nothing.
        let images: Vec<Vec<[f32; 4]>> = frames
            .iter()
            .map(|&f| {
                gpu.draw(f, 1).expect("draws");
                gpu.read(f).expect("reads back")
            })
            .collect();
        let (_, lo, hi) = difference(&images[0], &images[0]);
        assert!(hi - lo > 1.0, "the lighting must vary across the screen");
        let diffs: Vec<f32> = images
            .iter()
            .map(|image| difference(image, &images[0]).0)
            .collect();
        for (name, &d) in names.iter().zip(&diffs).take(floor) {
            assert!(
                d <= TOLERANCE,
                "{}: {name} draws different colours from the hand-written shader ({d:e} > {TOLERANCE:e})",
                baseline.name
            );
        }

        let refs: Vec<Vec<&Frame>> = copies.iter().map(|c| c.iter().collect()).collect();
        let rounds = throughput::alternate_copies(&gpu, &refs, args.draws, args.rounds, || {})
            .expect("draws");
        let fragments = frames[0].pixels() * u64::from(args.draws);
        println!(
            "\n{} (r+g+b spans {lo:.3} to {hi:.3} over {} pixels)",
            baseline.name,
            images[0].len()
        );
        println!(
            "| shader | wall, median | wall, fastest | CPU, median | fragments per CPU-s | ÷ hand: wall median | wall fastest | CPU median | CPU fastest | max \\|colour − hand\\| |"
        );
        println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
        let stats = |k: usize| {
            let wall: Vec<Duration> = rounds[k].iter().map(|r| r.wall).collect();
            let cpu: Option<Vec<Duration>> = rounds[k].iter().map(|r| r.cpu).collect();
            (
                throughput::median(&wall),
                throughput::fastest(&wall),
                cpu.as_ref().map(|c| throughput::median(c)),
                cpu.as_ref().map(|c| throughput::fastest(c)),
            )
        };
        let (hand_median, hand_fastest, hand_cpu, hand_cpu_fastest) = stats(0);
        // What the goals read: shader `k`'s median round over the
        // hand-written one's, by CPU time where the system reports it,
        // else by the wall clock.
        let goal_ratio = |k: usize| {
            let (median, _, cpu, _) = stats(k);
            match (cpu, hand_cpu) {
                (Some(c), Some(h)) => c.as_secs_f64() / h.as_secs_f64(),
                _ => median.as_secs_f64() / hand_median.as_secs_f64(),
            }
        };
        // The run's noise: how far the hand-written shader timed again is
        // from itself.
        let noise = (goal_ratio(1) - 1.0).abs();
        for (k, name) in names.iter().enumerate() {
            let (median, fastest, cpu, cpu_fastest) = stats(k);
            let ratio = median.as_secs_f64() / hand_median.as_secs_f64();
            let fastest_ratio = fastest.as_secs_f64() / hand_fastest.as_secs_f64();
            let cpu_ratio = match (cpu, hand_cpu) {
                (Some(c), Some(h)) => Some(c.as_secs_f64() / h.as_secs_f64()),
                _ => None,
            };
            let cpu_fastest_ratio = match (cpu_fastest, hand_cpu_fastest) {
                (Some(c), Some(h)) => Some(c.as_secs_f64() / h.as_secs_f64()),
                _ => None,
            };
            let or_dash = |x: Option<String>| x.unwrap_or_else(|| "—".into());
            let diff = if k == floor {
                "—".to_string()
            } else {
                format!("{:.1e}", diffs[k])
            };
            println!(
                "| {name} | {:.2} ms | {:.2} ms | {} | {} | {ratio:.3} | {fastest_ratio:.3} | {} | {} | {diff} |",
                ms(median),
                ms(fastest),
                or_dash(cpu.map(|c| format!("{:.2} ms", ms(c)))),
                or_dash(cpu.map(|c| format!("{:.1} M", fragments as f64 / c.as_secs_f64() / 1e6))),
                or_dash(cpu_ratio.map(|r| format!("{r:.3}"))),
                or_dash(cpu_fastest_ratio.map(|r| format!("{r:.3}"))),
            );
            if k > 0 {
                // The issue's goal for lightc's shaders, by the CPU median.
                let goal = (2..floor).contains(&k).then(|| {
                    let variant = compiled[k - 2].0;
                    let limit = if variant.ranges || variant.tier == lightc::Accuracy::Fast {
                        1.00
                    } else {
                        1.05
                    };
                    let r = goal_ratio(k);
                    let verdict = if r <= limit {
                        "met".to_string()
                    } else if r <= limit + noise {
                        format!("within the run's noise ({:.1}%) of it", 100.0 * noise)
                    } else {
                        "NOT met".to_string()
                    };
                    format!("; goal <= {limit:.2}: {verdict}")
                });
                summary.push(format!(
                    "{}: {name} / hand = {ratio:.3} wall median, {fastest_ratio:.3} wall fastest, {} CPU median, {} CPU fastest; max colour difference {diff}{}",
                    baseline.name,
                    or_dash(cpu_ratio.map(|r| format!("{r:.3}"))),
                    or_dash(cpu_fastest_ratio.map(|r| format!("{r:.3}"))),
                    goal.unwrap_or_default(),
                ));
            }
        }
    }
    println!("\n{}", summary.join("\n"));
}
