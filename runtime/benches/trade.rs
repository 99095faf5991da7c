//! The speed/accuracy trade of the accuracy tiers: for each spec below,
//! every tier's throughput relative to `Exact` per fragment, measured in
//! the same run on the same adapter (`lightc_runtime::throughput`), beside
//! its largest error against GL's equation at the pixels of a sphere
//! (`lightc_runtime::trade`). It prints `lightc trade`'s table per spec, then
//! one line per spec for the issue's question: is `Fast` per fragment at
//! least 1.3 times as fast as `Exact` with a max error of at most 1/255?
//! (By the ratio of the median rounds' CPU time where the system reports
//! it, else of their wall-clock time.)
//!
//! The answer is reported, never asserted: on lavapipe the "GPU" is the
//! CPU, shared with whatever else runs, and the timings move with it.
//!
//! ```sh
//! cargo bench -p lightc-runtime --bench trade [-- --size 1024 --draws 8 --rounds 15 --segments 16,128]
//! ```

use lightc::{Accuracy, Shading};
use lightc_runtime::progress::Progress;
use lightc_runtime::throughput::ThroughputOptions;
use lightc_runtime::trade::{self, ONE_STEP, TradeOptions};
use lightc_runtime::{Backend, Gpu};

/// The specs measured, relative to the workspace root: a glossy
/// per-fragment scene (shininess 96), a metal (shininess 28), and a
/// diffuse-only scene (no power for `Fast` to approximate).
const SPECS: [&str; 3] = [
    "specs/per_fragment.ron",
    "specs/brass.ron",
    "specs/lambert.ron",
];

/// The speed-up the issue asks of `Fast`, at an error of at most [`ONE_STEP`].
const GOAL: f64 = 1.3;

const USAGE: &str = "usage: cargo bench -p lightc-runtime --bench trade [-- --size N --draws N --rounds N --segments A,B,...]";

fn usage(message: &str) -> ! {
    eprintln!("{message}\n{USAGE}");
    std::process::exit(2)
}

fn args() -> TradeOptions {
    let mut options = TradeOptions {
        segments: vec![16, 128],
        ..TradeOptions::default()
    };
    let mut timing = ThroughputOptions::default();
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = |name: &str| -> String {
            it.next()
                .unwrap_or_else(|| usage(&format!("{name} needs a value")))
        };
        let positive = |name: &str, v: String| -> u64 {
            v.parse()
                .ok()
                .filter(|&v| v > 0)
                .unwrap_or_else(|| usage(&format!("{name} needs a positive integer")))
        };
        match arg.as_str() {
            // `cargo bench` passes `--bench` to every harness.
            "--bench" => {}
            "--size" => timing.size = positive("--size", value("--size")).min(8192) as u32,
            "--draws" => timing.draws = positive("--draws", value("--draws")) as u32,
            "--rounds" => timing.rounds = positive("--rounds", value("--rounds")) as usize,
            "--segments" => {
                options.segments = value("--segments")
                    .split(',')
                    .map(|s| positive("--segments", s.to_string()) as u32)
                    .collect();
            }
            other => usage(&format!("unknown argument {other}")),
        }
    }
    options.timing = Some(timing);
    options
}

fn main() {
    let options = args();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let gpu = match Gpu::new(Backend::Vulkan) {
        Ok(gpu) => gpu,
        Err(e) => {
            if std::env::var(lightc_runtime::SKIP_VAR).is_ok_and(|v| v == "1") {
                println!("SKIPPED: trade ({e})");
                return;
            }
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    println!("adapter Vulkan: {}", gpu.adapter_name());
    let mut summary = Vec::new();
    for spec in SPECS {
        let scene = lightc::spec::load(&root.join(spec)).expect("the bench's specs load");
        let result = trade::measure(spec, &scene, &gpu, &options, &mut Progress::auto(false))
            .expect("measures");
        println!("\n{}\n{}", result.table(), result.notes());
        let row = |tier: Accuracy| {
            result
                .rows
                .iter()
                .find(|r| r.tier == tier && r.shading == Shading::PerFragment)
                .expect("every tier has a per-fragment row")
        };
        for &tier in &trade::TIERS[1..] {
            let r = row(tier);
            let (speedup, fastest) = (r.speedup.unwrap_or(0.0), r.fastest_speedup.unwrap_or(0.0));
            let cpu = r
                .cpu_speedup
                .map_or_else(|| "-".to_string(), |c| format!("{c:.2}x"));
            let finest = r.errors.last().map_or(f64::NAN, |e| e.max);
            // The CPU time's ratio where there is one: steadier than the
            // wall clock's on a shared machine (`throughput::alternate_rounds`).
            let decisive = r.cpu_speedup.unwrap_or(speedup);
            let met = decisive >= GOAL && r.max_error() <= ONE_STEP;
            summary.push(format!(
                "{spec}: {} / Exact per fragment: {speedup:.2}x (fastest rounds {fastest:.2}x, CPU time {cpu}), max error {:.2e} \
                 over {:?} segments ({finest:.2e} at the finest); goal >= {GOAL}x at <= 1/255: {}",
                trade::tier_name(tier),
                r.max_error(),
                options.segments,
                if met { "met" } else { "NOT met" }
            ));
        }
    }
    println!("\n{}", summary.join("\n"));
}
