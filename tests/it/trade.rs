//! `lightc trade`, `lightc wobble` and `lightc extremes` on lavapipe: the
//! speed/accuracy trade's error columns say what the tiers and frequencies
//! do, the wobble figure separates per vertex from per fragment, and the
//! extremes suite is finite in every tier on every row, on the GPU and in
//! the interpreter (`docs/accuracy.md`).
//!
//! The device and its lock are `gpu.rs`'s: one GPU test at a time, and
//! `LIGHTC_SKIP_GPU=1` skips these too. Nothing here asserts on a time.

use lightc::{Accuracy, Options, Scene, Shading};
use lightc_runtime::progress::Progress;
use lightc_runtime::trade::{self, ONE_STEP, TradeOptions};
use lightc_runtime::wobble::{self, WobbleOptions};
use lightc_runtime::{Backend, extremes};
use lightc_tests::spec;

fn options(segments: &[u32]) -> TradeOptions {
    TradeOptions {
        segments: segments.to_vec(),
        size: 128,
        timing: None,
        compile_runs: 1,
    }
}

#[test]
fn trade_errors_follow_the_tier_and_the_frequency() {
    let Some(devices) = crate::gpu::devices() else {
        return;
    };
    let gpu = devices.get(Backend::Vulkan).expect("devices() opened it");
    let scene = spec("per_fragment.ron");
    let options = options(&[8, 32]);
    let run = || {
        trade::measure(
            "per_fragment.ron",
            &scene,
            gpu,
            &options,
            &mut Progress::hidden(),
        )
        .expect("measures")
    };
    let result = run();
    eprintln!("{}", result.table());
    assert_eq!(
        result.rows.len(),
        trade::TIERS.len() * trade::SHADINGS.len()
    );
    let row = |tier: Accuracy, shading: Shading| {
        result
            .rows
            .iter()
            .find(|r| r.tier == tier && r.shading == shading)
            .expect("every tier and frequency has a row")
    };
    for r in &result.rows {
        for e in &r.errors {
            assert!(e.finite && e.max.is_finite(), "{r:?}");
            // The sphere covers about 45% of the image.
            assert!(e.pixels > 128 * 128 / 3, "{r:?}");
        }
        assert!(r.spirv_code > 0 && r.speedup.is_none() && r.compile.is_none());
    }
    // Exact per fragment meets GL's equation at every pixel up to f32
    // arithmetic and pow's inherited log2 error (docs/tolerances.md).
    let exact_pf = row(Accuracy::Exact, Shading::PerFragment);
    for e in &exact_pf.errors {
        assert!(e.max < 1e-4, "Exact per fragment: {e:?}");
    }
    // Per vertex misses the shininess-96 highlight between vertices, by
    // less on the finer mesh.
    let exact_pv = row(Accuracy::Exact, Shading::PerVertex);
    assert!(exact_pv.errors[0].max > 0.1, "{exact_pv:?}");
    assert!(
        exact_pv.errors[1].mean < exact_pv.errors[0].mean / 2.0,
        "{exact_pv:?}"
    );
    // Fast keeps GL's powers and renormalises: per fragment it is within
    // a step of GL. Approximate's Schlick power is broader than pow at
    // s = 96, by far more than a step.
    let fast_pf = row(Accuracy::Fast, Shading::PerFragment);
    assert!(fast_pf.max_error() < ONE_STEP, "{fast_pf:?}");
    let approximate_pf = row(Accuracy::Approximate, Shading::PerFragment);
    assert!(approximate_pf.max_error() > ONE_STEP, "{approximate_pf:?}");
    // Without timing, the output is the same from run to run.
    let csv = result.csv();
    assert_eq!(csv.lines().count(), 1 + result.rows.len() * 2);
    assert_eq!(run().csv(), csv);
}

#[test]
fn trade_error_sees_a_wrong_colour() {
    // The measurement can fail: a shader whose diffuse is 0.1 off, held to
    // the reference of the scene as written, is off by about that much.
    let Some(devices) = crate::gpu::devices() else {
        return;
    };
    let gpu = devices.get(Backend::Vulkan).expect("devices() opened it");
    let scene = Scene {
        shading: Shading::PerFragment,
        ..spec("gl_defaults.ron")
    };
    let mut off = scene.clone();
    off.front.diffuse[1] -= 0.1;
    let mesh = trade::sphere(32);
    let reference = trade::reference_image(&scene, gpu, &mesh, 96).expect("renders");
    let error = |s: &Scene| {
        let compiled = lightc_tests::compile(s, &Options::default()).expect("compiles");
        trade::sphere_error(&compiled, gpu, &mesh, &reference, 96, 32).expect("renders")
    };
    let right = error(&scene);
    let wrong = error(&off);
    assert!(right.max < 1e-5, "{right:?}");
    assert!(wrong.max > 0.09 && wrong.max < 0.1 + 1e-5, "{wrong:?}");
}

#[test]
fn per_vertex_highlights_wobble_and_per_fragment_ones_do_not() {
    let Some(devices) = crate::gpu::devices() else {
        return;
    };
    let gpu = devices.get(Backend::Vulkan).expect("devices() opened it");
    let scene = spec("per_fragment.ron");
    let options = WobbleOptions {
        frames: 24,
        segments: vec![16, 64],
        size: 128,
    };
    let result = wobble::measure(
        "per_fragment.ron",
        &scene,
        gpu,
        &options,
        &mut Progress::hidden(),
    )
    .expect("measures");
    eprintln!("{}", result.table());
    assert_eq!(result.series.len(), 4);
    let series = |segments: u32, shading: Shading| {
        result
            .series
            .iter()
            .find(|s| s.segments == segments && s.shading == shading)
            .expect("every tessellation and frequency has a series")
    };
    for s in &result.series {
        assert_eq!(s.frames.len(), 24);
        assert!(
            s.frames.iter().all(|f| f.peak > 0.0 && f.peak.is_finite()),
            "{s:?}"
        );
        // The highlight circles the centre, at about half the disc's radius.
        assert!(s.radius > 10.0 && s.radius < 60.0, "{s:?}");
    }
    let (pv, pf) = (
        series(16, Shading::PerVertex),
        series(16, Shading::PerFragment),
    );
    assert!(pf.peak_wobble < 0.01, "{pf:?}");
    assert!(pv.peak_wobble > 10.0 * pf.peak_wobble, "{pv:?}");
    assert!(pv.deviation_rms > 4.0 * pf.deviation_rms, "{pv:?}");
    // A finer mesh wobbles less.
    assert!(series(64, Shading::PerVertex).peak_wobble < pv.peak_wobble / 2.0);
    let plot = result.plot();
    assert_eq!((plot.width, plot.height), (900, 640));
    assert_eq!(result.csv().lines().count(), 1 + 4 * 24);
}

#[test]
fn every_tier_is_finite_at_every_extreme() {
    let Some(devices) = crate::gpu::devices() else {
        return;
    };
    let result = extremes::measure(&devices, &mut Progress::hidden()).expect("runs");
    let table = result.table();
    eprintln!("{table}");
    assert_eq!(
        result.rows.len(),
        extremes::cases().len() * trade::TIERS.len()
    );
    for row in &result.rows {
        assert!(row.finite(), "not finite: {row:?}");
        // The GPU computes what the tier's interpreter computes, within
        // the specs' precision, in every tier (the extremes are where a
        // driver would differ).
        assert!(row.within_bound, "outside its bound: {row:?}");
        // These tiers emit for every target, so they run on all three.
        if matches!(
            row.tier,
            Accuracy::Exact | Accuracy::Fast | Accuracy::Approximate
        ) {
            assert!(row.not_run.is_empty(), "{row:?}");
        }
        // The table says plainly where a tier misses GL by more than a step.
        let over = row.gpu_error > ONE_STEP || row.interp_error > ONE_STEP;
        assert_eq!(row.verdict().starts_with("EXCEEDS 1/255"), over, "{row:?}");
    }
    assert!(result.all_finite());
    // Exact misses GL by more than a step only where f32 cannot see the
    // input. In the interpreter (which keeps subnormals): only at a cutoff
    // one f32 ulp inside the vertex's angle. On the GPU, also at subnormal
    // inputs where the driver flushes them to 0, as lavapipe does and the
    // specs allow.
    let over = |on_gpu: bool| -> Vec<&str> {
        result
            .rows
            .iter()
            .filter(|r| r.tier == Accuracy::Exact)
            .filter(|r| (if on_gpu { r.gpu_error } else { r.interp_error }) > ONE_STEP)
            .map(|r| r.case.as_str())
            .collect()
    };
    let edge = "spot cutoff 30 - 1 ulp, vertex on the 30 deg edge";
    assert_eq!(over(false), [edge], "{table}");
    let flushed = [
        "n.l = 1e-40 (grazing, subnormal)",
        edge,
        "subnormal normal (0, 0, 1e-39), normalize on",
    ];
    let on_gpu = over(true);
    assert!(on_gpu.contains(&edge), "{table}");
    assert!(on_gpu.iter().all(|c| flushed.contains(c)), "{table}");
}

#[test]
fn the_docs_list_every_extreme() {
    // docs/accuracy.md quotes `lightc extremes`; a case added to the suite
    // must be in the quoted table too.
    let docs = std::fs::read_to_string(lightc_tests::workspace_root().join("docs/accuracy.md"))
        .expect("docs/accuracy.md");
    for case in extremes::cases() {
        for tier in trade::TIERS {
            let row = format!("| {} |", case.name);
            assert!(
                docs.lines()
                    .any(|l| l.starts_with(&row) && l.contains(&format!("| {tier:?} |"))),
                "docs/accuracy.md lacks the row {row} {tier:?}; regenerate it with `lightc extremes`"
            );
        }
    }
}
