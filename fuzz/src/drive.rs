//! `lightc-fuzz`: the long fuzzing sweep, half generated specs and half
//! byte mutations of `specs/*.ron`, each held to `lightc_tests::fuzz::check`.
//!
//! ```text
//! cargo run --release --manifest-path fuzz/Cargo.toml --no-default-features \
//!     --bin lightc-fuzz -- [--inputs N] [--start I] [--seed S] [--threads T] \
//!     [--external-every K] [--findings DIR] [--seconds S]
//! ```
//!
//! It lives in `fuzz/` with the `cargo fuzz` target, and like it includes
//! the oracle's source from `tests/src/`, so that a release build of it
//! builds lightc and naga alone, not wgpu.
//!
//! `--inputs` is the total (default 10⁶), split evenly between generated and
//! mutated inputs; `--start I` begins at input `I` (an input's index is its
//! seed, so a range of a long sweep reruns alone). naga's WGSL and SPIR-V front ends and validator see every
//! accepted spec; `spirv-val` and `glslangValidator` see a stratified subset:
//! every K-th accepted spec of each half (default K = 200, 0 for none),
//! because one run of each tool costs milliseconds per shader. Each finding is
//! written to `--findings` (default `target/fuzz-findings`) as
//! `WHAT-N.ron` as soon as it is made, ready to become a regression fixture
//! in `tests/in/`. `--seconds` stops drawing new inputs after that much wall
//! time, so that a sweep with a time budget still ends with its exact counts.
//! Exits 1 when anything was found.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

#[allow(dead_code, missing_docs)]
#[path = "../../tests/src/fuzz.rs"]
mod fuzz;
#[allow(dead_code, missing_docs)]
#[path = "../../tests/src/random.rs"]
mod random;

use fuzz::{Outcome, Shaders};
use random::Rng;

/// The workspace root: `fuzz/`'s parent.
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fuzz/ has a parent")
        .to_path_buf()
}

/// Every `specs/*.ron`, the seeds of the mutated half.
fn seeds() -> Vec<Vec<u8>> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(workspace_root().join("specs"))
        .expect("specs/ is readable")
        .map(|entry| entry.expect("specs/ entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "ron"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|path| std::fs::read(path).expect("read a spec"))
        .collect()
}

struct Args {
    inputs: usize,
    start: usize,
    seed: u64,
    threads: usize,
    external_every: usize,
    findings: PathBuf,
    seconds: Option<f64>,
}

fn args() -> Result<Args, String> {
    let mut args = Args {
        inputs: 1_000_000,
        start: 0,
        seed: 0x11_9c7e,
        threads: std::thread::available_parallelism().map_or(1, usize::from),
        external_every: 200,
        findings: workspace_root().join("target/fuzz-findings"),
        seconds: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--inputs" => args.inputs = value()?.parse().map_err(|e| format!("--inputs: {e}"))?,
            "--start" => args.start = value()?.parse().map_err(|e| format!("--start: {e}"))?,
            "--seed" => args.seed = value()?.parse().map_err(|e| format!("--seed: {e}"))?,
            "--threads" => {
                args.threads = value()?.parse().map_err(|e| format!("--threads: {e}"))?;
            }
            "--external-every" => {
                args.external_every = value()?
                    .parse()
                    .map_err(|e| format!("--external-every: {e}"))?;
            }
            "--findings" => args.findings = PathBuf::from(value()?),
            "--seconds" => {
                args.seconds = Some(value()?.parse().map_err(|e| format!("--seconds: {e}"))?);
            }
            other => return Err(format!("unknown flag `{other}`")),
        }
    }
    Ok(args)
}

/// Counts, shared by the threads.
#[derive(Default)]
struct Counts {
    generated: AtomicUsize,
    mutated: AtomicUsize,
    accepted_generated: AtomicUsize,
    accepted_mutated: AtomicUsize,
    spirv_val: AtomicUsize,
    glslang: AtomicUsize,
    findings: AtomicUsize,
}

std::thread_local! {
    /// The index of the input this thread is on, for the panic hook.
    static CURRENT: std::cell::Cell<Option<usize>> = const { std::cell::Cell::new(None) };
}

fn main() -> std::process::ExitCode {
    // Every panic names the input it happened on (the oracle catches its
    // own, which are findings; the hook says where any other one was).
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if let Some(i) = CURRENT.with(std::cell::Cell::get) {
            eprintln!("panic on input {i}:");
        }
        hook(info);
    }));
    let args = match args() {
        Ok(args) => args,
        Err(e) => {
            eprintln!("error: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    let seeds = seeds();
    let counts = Counts::default();
    let found = Mutex::new(Vec::<(String, Vec<u8>)>::new());
    let scratch = std::env::temp_dir().join(format!("lightc-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("scratch directory");
    let started = Instant::now();
    let next = AtomicUsize::new(args.start);
    std::thread::scope(|scope| {
        for thread in 0..args.threads.max(1) {
            let (args, seeds, counts, found, next, scratch) =
                (&args, &seeds, &counts, &found, &next, &scratch);
            scope.spawn(move || {
                loop {
                    if args
                        .seconds
                        .is_some_and(|s| started.elapsed().as_secs_f64() >= s)
                    {
                        break;
                    }
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= args.inputs {
                        break;
                    }
                    // Input i is generated when even, mutated when odd; its
                    // own seed makes it reproducible alone.
                    CURRENT.with(|c| c.set(Some(i)));
                    let mut rng = Rng::new(args.seed ^ (i as u64).wrapping_mul(0x9e37_79b9));
                    let generated = i % 2 == 0;
                    // The oracle catches its own panics; one in making the
                    // input is a finding too, named by its index.
                    let made = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        if generated {
                            fuzz::generate(&mut rng).into_bytes()
                        } else {
                            fuzz::mutate(&seeds[rng.below(seeds.len())], &mut rng)
                        }
                    }));
                    let Ok(bytes) = made else {
                        record(
                            found,
                            &args.findings,
                            counts,
                            format!("panic: making input {i}"),
                            Vec::new(),
                        );
                        continue;
                    };
                    let half = if generated {
                        &counts.generated
                    } else {
                        &counts.mutated
                    };
                    let accepted_so_far = if generated {
                        &counts.accepted_generated
                    } else {
                        &counts.accepted_mutated
                    };
                    let n = half.fetch_add(1, Ordering::Relaxed);
                    let keep = args.external_every > 0;
                    match fuzz::check(&bytes, keep) {
                        Ok((Outcome::Accepted { .. }, shaders)) => {
                            let k = accepted_so_far.fetch_add(1, Ordering::Relaxed);
                            if keep && k % args.external_every == 0 {
                                let dir = scratch.join(format!("t{thread}"));
                                if let Err(e) = external(&dir, &shaders, counts) {
                                    record(
                                        found,
                                        &args.findings,
                                        counts,
                                        format!("external: input {i}: {e}"),
                                        bytes,
                                    );
                                }
                            }
                        }
                        Ok((Outcome::Rejected(_), _)) => {}
                        Err(finding) => record(
                            found,
                            &args.findings,
                            counts,
                            format!("{}: input {i}: {}", finding.what, finding.detail),
                            bytes,
                        ),
                    }
                    if n % 10_000 == 0 && n > 0 {
                        eprintln!(
                            "{} {} inputs ({} accepted), {} findings so far, {:.0} s",
                            n,
                            if generated { "generated" } else { "mutated" },
                            accepted_so_far.load(Ordering::Relaxed),
                            counts.findings.load(Ordering::Relaxed),
                            started.elapsed().as_secs_f64()
                        );
                    }
                }
            });
        }
    });
    let seconds = started.elapsed().as_secs_f64();
    let found = found.into_inner().unwrap();
    let load = |a: &AtomicUsize| a.load(Ordering::Relaxed);
    println!(
        "lightc-fuzz: seed {:#x}, {} inputs in {seconds:.0} s on {} threads",
        args.seed,
        load(&counts.generated) + load(&counts.mutated),
        args.threads
    );
    println!(
        "generated: {} ({} accepted); mutated: {} ({} accepted)",
        load(&counts.generated),
        load(&counts.accepted_generated),
        load(&counts.mutated),
        load(&counts.accepted_mutated)
    );
    println!(
        "naga WGSL and SPIR-V front ends + validator: every accepted spec; spirv-val: {} modules; glslangValidator: {} shaders (every {}th accepted spec of each half)",
        load(&counts.spirv_val),
        load(&counts.glslang),
        args.external_every
    );
    // Every kind of finding the oracle names, counted, zeros included.
    let kinds = [
        "panic",
        "internal_error",
        "wgsl_reread",
        "spirv_reread",
        "glsl_emit",
        "external",
        "nan",
        "non_finite",
        "unlocated",
        "long_message",
        "error_prefix",
    ];
    let by_kind: Vec<String> = kinds
        .iter()
        .map(|kind| {
            let n = found
                .iter()
                .filter(|(what, _)| what.split(':').next() == Some(kind))
                .count();
            format!("{kind} {n}")
        })
        .collect();
    println!("findings: {} ({})", found.len(), by_kind.join(", "));
    let _ = std::fs::remove_dir_all(&scratch);
    if found.is_empty() {
        std::process::ExitCode::SUCCESS
    } else {
        std::process::ExitCode::from(1)
    }
}

/// Keeps one finding: written to `dir` as `WHAT-K.ron` and reported at once,
/// so that a sweep cut short loses nothing it found.
fn record(
    found: &Mutex<Vec<(String, Vec<u8>)>>,
    dir: &Path,
    counts: &Counts,
    what: String,
    bytes: Vec<u8>,
) {
    let k = counts.findings.fetch_add(1, Ordering::Relaxed);
    let name = what
        .split(':')
        .next()
        .unwrap_or("finding")
        .replace(' ', "_");
    let _ = std::fs::create_dir_all(dir);
    let _ = std::fs::write(dir.join(format!("{name}-{k}.ron")), &bytes);
    eprintln!(
        "FINDING {k}: {}",
        what.chars().take(2000).collect::<String>()
    );
    found.lock().unwrap().push((what, bytes));
}

/// `spirv-val` on the SPIR-V, `glslangValidator` on each GLSL stage.
fn external(dir: &Path, shaders: &Shaders, counts: &Counts) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let spv = dir.join("shader.spv");
    let bytes: Vec<u8> = shaders.spirv.iter().flat_map(|w| w.to_le_bytes()).collect();
    std::fs::write(&spv, bytes).map_err(|e| e.to_string())?;
    run("spirv-val", &["--target-env", "vulkan1.1"], &spv)?;
    counts.spirv_val.fetch_add(1, Ordering::Relaxed);
    for (version, stage, text) in &shaders.glsl {
        let file = dir.join(format!("shader-{version}.{}", stage.extension()));
        std::fs::write(&file, text).map_err(|e| e.to_string())?;
        run("glslangValidator", &[], &file)?;
        counts.glslang.fetch_add(1, Ordering::Relaxed);
    }
    Ok(())
}

fn run(tool: &str, args: &[&str], file: &Path) -> Result<(), String> {
    let out = Command::new(tool)
        .args(args)
        .arg(file)
        .output()
        .map_err(|e| format!("{tool}: {e}"))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "{tool} rejected {}: {}{}",
            file.display(),
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}
