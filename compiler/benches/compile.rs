//! Compile-speed benchmark: spec → every target, against naga's own
//! parse + validate + write of the WGSL we emit, measured in the same run.
//!
//! `cargo bench -p lightc --bench compile [-- SPEC]` (default
//! `specs/eight_lights.ron`). Both sides produce the same four outputs
//! (WGSL, SPIR-V, GLSL 330 vertex and fragment); lightc starts from the
//! RON text, naga from the WGSL text. Rounds alternate between the two so
//! that machine noise falls on both; the report is the ratio of medians.

use std::hint::black_box;
use std::time::{Duration, Instant};

use lightc::{GlslVersion, Options, Stage};

const ROUNDS: usize = 31;
const TARGET_ROUND: Duration = Duration::from_millis(60);

fn lightc_all(source: &[u8]) -> usize {
    let scene = lightc::spec::parse(source, "bench.ron").expect("spec parses");
    let compiled = lightc::compile(&scene, &Options::default()).expect("compiles");
    let wgsl = compiled.wgsl().unwrap();
    let spirv = compiled.spirv().unwrap();
    let vert = compiled
        .glsl(GlslVersion::Desktop(330), Stage::Vertex)
        .unwrap();
    let frag = compiled
        .glsl(GlslVersion::Desktop(330), Stage::Fragment)
        .unwrap();
    wgsl.len() + spirv.len() + vert.len() + frag.len()
}

fn naga_all(wgsl: &str) -> usize {
    use naga::back::{glsl, spv, wgsl as wgsl_out};
    let module = naga::front::wgsl::parse_str(wgsl).expect("our WGSL parses");
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .expect("our WGSL validates");
    let text = wgsl_out::write_string(&module, &info, wgsl_out::WriterFlags::empty()).unwrap();
    let spv_options = spv::Options {
        flags: spv::WriterFlags::LABEL_VARYINGS,
        ..spv::Options::default()
    };
    let words = spv::write_vec(&module, &info, &spv_options, None).unwrap();
    let mut total = text.len() + words.len();
    for (stage, entry) in [
        (naga::ShaderStage::Vertex, "vs_main"),
        (naga::ShaderStage::Fragment, "fs_main"),
    ] {
        let mut out = String::new();
        let options = glsl::Options {
            version: glsl::Version::Desktop(330),
            ..glsl::Options::default()
        };
        let pipeline = glsl::PipelineOptions {
            shader_stage: stage,
            entry_point: entry.into(),
            multiview: None,
        };
        glsl::Writer::new(
            &mut out,
            &module,
            &info,
            &options,
            &pipeline,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .unwrap()
        .write()
        .unwrap();
        total += out.len();
    }
    total
}

/// Runs `f` enough times to fill about `TARGET_ROUND`, returning time per call.
fn time_per_call(iterations: usize, mut f: impl FnMut() -> usize) -> Duration {
    let start = Instant::now();
    for _ in 0..iterations {
        black_box(f());
    }
    start.elapsed() / iterations as u32
}

fn calibrate(mut f: impl FnMut() -> usize) -> usize {
    let once = time_per_call(3, &mut f).max(Duration::from_micros(1));
    ((TARGET_ROUND.as_secs_f64() / once.as_secs_f64()) as usize).max(1)
}

fn median(mut xs: Vec<Duration>) -> Duration {
    xs.sort();
    xs[xs.len() / 2]
}

fn main() {
    let spec = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_else(|| {
            concat!(env!("CARGO_MANIFEST_DIR"), "/../specs/eight_lights.ron").to_string()
        });
    let source = std::fs::read(&spec).expect("read spec");
    let scene = lightc::spec::parse(&source, &spec).expect("spec parses");
    let wgsl = lightc::compile(&scene, &Options::default())
        .unwrap()
        .wgsl()
        .unwrap();

    let n_ours = calibrate(|| lightc_all(&source));
    let n_naga = calibrate(|| naga_all(&wgsl));
    let mut ours = Vec::new();
    let mut theirs = Vec::new();
    for _ in 0..ROUNDS {
        ours.push(time_per_call(n_ours, || lightc_all(&source)));
        theirs.push(time_per_call(n_naga, || naga_all(&wgsl)));
    }
    let (ours, theirs) = (median(ours), median(theirs));
    let ratio = ours.as_secs_f64() / theirs.as_secs_f64();
    println!("spec: {spec}");
    println!(
        "lightc  spec -> WGSL + SPIR-V + GLSL 330 (2 stages): {:>10.1} us",
        ours.as_secs_f64() * 1e6
    );
    println!(
        "naga    WGSL -> parse + validate + same 4 outputs:   {:>10.1} us",
        theirs.as_secs_f64() * 1e6
    );
    println!(
        "ratio lightc / naga = {ratio:.3} (goal <= 1.0; median of {ROUNDS} alternating rounds)"
    );
}
