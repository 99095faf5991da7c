//! The speed/accuracy trade (`lightc trade`): for each accuracy tier and
//! shading frequency, the error against GL's equation at the pixels of a
//! rendered sphere, the SPIR-V size, the GPU throughput relative to
//! `Exact` per fragment, and the compile time.
//!
//! ```text
//!  Scene ─for tier × shading─▶ Compiled ─render sphere(s)─▶ colour image ─┐
//!                                   │                                    ├─ |colour − reference| per pixel
//!  sphere(s) ─surface pass─▶ object-space point per pixel ─reference::shade┘
//!                                   └─ grid frame ─throughput::alternate─▶ time per round
//! ```
//!
//! **The per-pixel reference.** Each pixel is held to GL's equation
//! ([`lightc::reference::shade`], f64) evaluated at *the rasterised mesh's
//! surface point under the pixel centre*: the position interpolated
//! (perspective-correct) across the triangle that wins the depth test, and
//! the normal interpolated likewise and normalised to unit length. The
//! surface pass ([`SURFACE_WGSL`]) renders that point with the same mesh,
//! transforms and depth test as the colour pass; the sphere's normals equal
//! its positions, so one vector gives both. This is the smooth-shaded
//! mesh's exact colour: a per-fragment shader should meet it up to its
//! tier's arithmetic, and a per-vertex shader misses it by its
//! interpolation of colours, which is what the comparison is for. It is
//! *not* the true sphere's colour under the pixel: the chord-against-arc
//! difference of the mesh is the same for every row and is left out, so
//! the rows differ only by what the tier and the frequency do.
//!
//! Errors are `max(|r − r̂|, |g − ĝ|, |b − b̂|)` per pixel (the shaders clamp,
//! as GL does, and so does the reference), over every pixel both passes
//! drew; the table gives their maximum and mean. The tiers are [`TIERS`]:
//! a new tier is one more entry there.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use crate::preview::{self, View};
use crate::progress::Progress;
use crate::throughput::{self, ThroughputOptions};
use crate::{Gpu, RuntimeError, Shaders, Size};
use lightc::{Accuracy, Compiled, EmitError, Face, Options, Scene, Shading};

/// The accuracy tiers the trade measures, in table order. The first is the
/// baseline of the throughput ratio (with per-fragment shading).
pub const TIERS: &[Accuracy] = &Accuracy::ALL;

/// The shading frequencies, in table order.
pub const SHADINGS: [Shading; 2] = [Shading::PerVertex, Shading::PerFragment];

/// The tessellations measured by default, in segments of longitude.
pub const DEFAULT_SEGMENTS: [u32; 5] = [8, 16, 32, 64, 128];

/// The largest error a colour may have and still round to GL's 8-bit value
/// or its neighbour: one step of an 8-bit framebuffer.
pub const ONE_STEP: f64 = 1.0 / 255.0;

/// The fewest segments a sphere can have (4 segments, 2 bands).
pub const MIN_SEGMENTS: u32 = 4;
/// The most (1024 segments, 512 bands: about a million triangles).
pub const MAX_SEGMENTS: u32 = 1024;

/// The surface pass: the object-space position under each pixel, as the
/// lightc shaders' transforms place it (`Transforms` is the prefix of
/// every lightc uniform block, `docs/abi.md`).
pub const SURFACE_WGSL: &str = "\
struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

@group(0) @binding(0)
var<uniform> transforms: Transforms;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) object: vec3<f32>,
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let eye = transforms.model_view * vec4<f32>(position, 1.0);
    return VertexOutput(transforms.projection * eye, position);
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4<f32>(in.object, 1.0);
}
";

/// A measurement failure.
#[derive(Debug, thiserror::Error)]
pub enum MeasureError {
    /// The harness or driver failed.
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
    /// A backend failed to emit the shaders.
    #[error(transparent)]
    Emit(#[from] EmitError),
    /// A variant of the scene did not compile.
    #[error(transparent)]
    Compile(#[from] lightc::Error),
    /// The options cannot be measured.
    #[error("{0}")]
    Options(String),
}

/// What `trade` measures.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TradeOptions {
    /// The sphere's tessellations: `s` segments of longitude and `s / 2`
    /// bands of latitude ([`preview::sphere`]).
    pub segments: Vec<u32>,
    /// The side of the rendered image, in pixels.
    pub size: u32,
    /// The throughput measurement; `None` measures no times at all (no
    /// throughput, no compile time), which makes the output a pure
    /// function of the spec and the driver.
    pub timing: Option<ThroughputOptions>,
    /// How many times each variant is compiled; the median is reported.
    pub compile_runs: usize,
}

impl Default for TradeOptions {
    fn default() -> Self {
        TradeOptions {
            segments: DEFAULT_SEGMENTS.to_vec(),
            size: 256,
            timing: Some(ThroughputOptions::default()),
            compile_runs: 5,
        }
    }
}

/// The error of one row at one tessellation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorStats {
    /// The segments of the sphere.
    pub segments: u32,
    /// The largest per-pixel error.
    pub max: f64,
    /// The mean per-pixel error.
    pub mean: f64,
    /// The pixels compared.
    pub pixels: usize,
    /// Whether every compared pixel was finite.
    pub finite: bool,
}

/// One tier and frequency.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The tier.
    pub tier: Accuracy,
    /// The shading frequency.
    pub shading: Shading,
    /// The error at each tessellation, in [`TradeOptions::segments`] order.
    pub errors: Vec<ErrorStats>,
    /// SPIR-V instructions inside functions (both entry points).
    pub spirv_code: usize,
    /// The median time to compile the variant and emit SPIR-V and WGSL.
    pub compile: Option<Duration>,
    /// The median time of a throughput round.
    pub round: Option<Duration>,
    /// The baseline's median round time over this row's: above 1 is faster
    /// than `Exact` per fragment.
    pub speedup: Option<f64>,
    /// The same ratio of the fastest rounds (the least disturbed on a busy machine).
    pub fastest_speedup: Option<f64>,
    /// The same ratio of the median rounds' CPU time (every thread of the
    /// process: on lavapipe, the shader work itself, which other processes'
    /// load delays but does not add to), where the system reports it.
    pub cpu_speedup: Option<f64>,
}

impl Row {
    /// The largest error over every tessellation.
    pub fn max_error(&self) -> f64 {
        self.errors.iter().map(|e| e.max).fold(0.0, f64::max)
    }
}

/// The whole measurement.
#[derive(Clone, Debug, PartialEq)]
pub struct Trade {
    /// The spec's name, as given.
    pub spec: String,
    /// The adapter the shaders ran on.
    pub adapter: String,
    /// The options measured with.
    pub options: TradeOptions,
    /// One row per tier and frequency: [`TIERS`] × [`SHADINGS`].
    pub rows: Vec<Row>,
}

/// The name of a tier, as the spec writes it.
pub fn tier_name(tier: Accuracy) -> String {
    format!("{tier:?}")
}

/// The scene as measured: `tier` and `shading` imposed on it.
pub fn variant(scene: &Scene, tier: Accuracy, shading: Shading) -> Scene {
    Scene {
        accuracy: tier,
        shading,
        // The trade measures the lighting, which the ABI does not change;
        // its renders bind lightc's own.
        abi: lightc::abi::Abi::default(),
        ..scene.clone()
    }
}

/// The sphere of `segments` segments of longitude and half as many bands.
pub fn sphere(segments: u32) -> preview::Mesh {
    preview::sphere((segments / 2).max(2), segments)
}

/// Checks the options before anything is drawn.
pub fn check_options(options: &TradeOptions) -> Result<(), MeasureError> {
    if options.segments.is_empty() {
        return Err(MeasureError::Options("no tessellation to measure".into()));
    }
    if let Some(&s) = options
        .segments
        .iter()
        .find(|&&s| !(MIN_SEGMENTS..=MAX_SEGMENTS).contains(&s))
    {
        return Err(MeasureError::Options(format!(
            "a sphere has {MIN_SEGMENTS} to {MAX_SEGMENTS} segments, not {s}"
        )));
    }
    if !(preview::MIN_SIZE..=preview::MAX_SIZE).contains(&options.size) {
        return Err(MeasureError::Options(format!(
            "the image size must be {} to {} pixels, not {}",
            preview::MIN_SIZE,
            preview::MAX_SIZE,
            options.size
        )));
    }
    if let Some(t) = options.timing
        && (t.size == 0 || t.draws == 0 || t.rounds == 0)
    {
        return Err(MeasureError::Options(
            "throughput needs a size, draws and rounds of at least 1".into(),
        ));
    }
    Ok(())
}

/// The reference colour image of the smooth-shaded sphere: for each pixel
/// the surface pass drew, GL's equation at its point and unit normal.
/// `None` where nothing was drawn.
pub fn reference_image(
    scene: &Scene,
    gpu: &Gpu,
    mesh: &preview::Mesh,
    size: u32,
) -> Result<Vec<Option<[f64; 4]>>, MeasureError> {
    let transforms = crate::Transforms {
        model_view: preview::standard_model_view().map(|c| c.map(|x| x as f32)),
        projection: preview::projection().map(|c| c.map(|x| x as f32)),
        normal_matrix: lightc::interp::normal_matrix(preview::standard_model_view())
            .map(|c| c.map(|x| x as f32)),
    };
    let surface = gpu.render_triangles(
        &Shaders::Wgsl(SURFACE_WGSL.into()),
        &mesh.vertices,
        &mesh.indices,
        &transforms.to_bytes(),
        Size {
            width: size,
            height: size,
        },
    )?;
    // GL's equation for the sphere where the preview puts it; the normal
    // is normalised whatever the spec's shading or GL_NORMALIZE say.
    let scene = Scene {
        model_view: preview::standard_model_view(),
        shading: Shading::PerFragment,
        ..scene.clone()
    };
    Ok(surface
        .iter()
        .map(|p| {
            (*p != crate::CLEAR).then(|| {
                let q = [p[0], p[1], p[2]].map(f64::from);
                let length = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
                let n = q.map(|x| x / length);
                lightc::reference::shade(&scene, q, n, Face::Front)
            })
        })
        .collect())
}

/// Renders a compiled variant's sphere and compares it with the reference.
pub fn sphere_error(
    compiled: &Compiled,
    gpu: &Gpu,
    mesh: &preview::Mesh,
    reference: &[Option<[f64; 4]>],
    size: u32,
    segments: u32,
) -> Result<ErrorStats, MeasureError> {
    let colour = render_sphere(compiled, gpu, mesh, size)?;
    let mut stats = ErrorStats {
        segments,
        max: 0.0,
        mean: 0.0,
        pixels: 0,
        finite: true,
    };
    let mut sum = 0.0;
    for (c, r) in colour.iter().zip(reference) {
        let Some(r) = r else { continue };
        if *c == crate::CLEAR {
            continue;
        }
        let mut e = 0f64;
        for k in 0..3 {
            let g = f64::from(c[k]);
            if !g.is_finite() {
                stats.finite = false;
                e = f64::INFINITY;
            } else {
                e = e.max((g - r[k]).abs());
            }
        }
        stats.max = stats.max.max(e);
        sum += e;
        stats.pixels += 1;
    }
    stats.mean = if stats.pixels == 0 {
        0.0
    } else {
        sum / stats.pixels as f64
    };
    Ok(stats)
}

/// A compiled scene's sphere as the preview draws it (WGSL, depth test,
/// the sphere at z = −3), as float colours; [`crate::CLEAR`]
/// where nothing was drawn.
pub fn render_sphere(
    compiled: &Compiled,
    gpu: &Gpu,
    mesh: &preview::Mesh,
    size: u32,
) -> Result<Vec<[f32; 4]>, MeasureError> {
    let uniforms = compiled.uniform_bytes(&preview::uniforms(compiled, View::Standard));
    Ok(gpu.render_triangles(
        &Shaders::Wgsl(compiled.wgsl()?),
        &mesh.vertices,
        &mesh.indices,
        &uniforms,
        Size {
            width: size,
            height: size,
        },
    )?)
}

/// The median time to compile a scene and emit SPIR-V and WGSL.
fn compile_time(scene: &Scene, runs: usize) -> Result<Duration, MeasureError> {
    let mut times = Vec::with_capacity(runs);
    for _ in 0..runs.max(1) {
        let start = Instant::now();
        let compiled = lightc::compile(scene, &Options::default())?;
        let spirv = compiled.spirv()?;
        let wgsl = compiled.wgsl()?;
        times.push(start.elapsed());
        std::hint::black_box((spirv, wgsl));
    }
    Ok(throughput::median(&times))
}

/// Measures the trade for a scene on `gpu` (a Vulkan device: the WGSL
/// runs there).
pub fn measure(
    spec: &str,
    scene: &Scene,
    gpu: &Gpu,
    options: &TradeOptions,
    progress: &mut Progress,
) -> Result<Trade, MeasureError> {
    check_options(options)?;
    let variants: Vec<(Accuracy, Shading, Compiled)> = TIERS
        .iter()
        .flat_map(|&tier| SHADINGS.map(|shading| (tier, shading)))
        .map(|(tier, shading)| {
            let compiled = lightc::compile(&variant(scene, tier, shading), &Options::default())?;
            Ok((tier, shading, compiled))
        })
        .collect::<Result<_, MeasureError>>()?;
    let n = variants.len();
    progress.expect(options.segments.len() * (n + 1));
    if let Some(t) = options.timing {
        progress.expect(n * (t.rounds + 1));
    }

    let mut rows: Vec<Row> = Vec::with_capacity(n);
    for (tier, shading, compiled) in &variants {
        let spirv_code = lightc::emit::spirv_counts(&compiled.spirv()?).code;
        let compile = match options.timing {
            Some(_) => Some(compile_time(
                &variant(scene, *tier, *shading),
                options.compile_runs,
            )?),
            None => None,
        };
        rows.push(Row {
            tier: *tier,
            shading: *shading,
            errors: Vec::new(),
            spirv_code,
            compile,
            round: None,
            speedup: None,
            fastest_speedup: None,
            cpu_speedup: None,
        });
    }

    for &segments in &options.segments {
        let mesh = sphere(segments);
        progress.step(&format!("reference, {segments} segments"));
        let reference = reference_image(scene, gpu, &mesh, options.size)?;
        for (row, (tier, shading, compiled)) in rows.iter_mut().zip(&variants) {
            progress.step(&format!(
                "{} {shading:?}, {segments} segments",
                tier_name(*tier)
            ));
            let stats = sphere_error(compiled, gpu, &mesh, &reference, options.size, segments)?;
            row.errors.push(stats);
        }
    }

    if let Some(t) = options.timing {
        let frames = variants
            .iter()
            .map(|(tier, shading, compiled)| {
                progress.step(&format!("set up {} {shading:?}", tier_name(*tier)));
                throughput::scene_frame(gpu, compiled, t.size)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let refs: Vec<&crate::Frame> = frames.iter().collect();
        let rounds = throughput::alternate_rounds(gpu, &refs, t.draws, t.rounds, || {
            progress.step("throughput rounds");
        })?;
        let times: Vec<Vec<Duration>> = rounds
            .iter()
            .map(|r| r.iter().map(|r| r.wall).collect())
            .collect();
        let cpu: Option<Vec<Duration>> = rounds
            .iter()
            .map(|r| {
                let cpu: Option<Vec<Duration>> = r.iter().map(|r| r.cpu).collect();
                cpu.map(|c| throughput::median(&c))
            })
            .collect();
        let baseline = rows
            .iter()
            .position(|r| r.tier == TIERS[0] && r.shading == Shading::PerFragment)
            .expect("TIERS × SHADINGS holds the baseline");
        let base_median = throughput::median(&times[baseline]).as_secs_f64();
        let base_fastest = throughput::fastest(&times[baseline]).as_secs_f64();
        for (k, (row, times)) in rows.iter_mut().zip(&times).enumerate() {
            let median = throughput::median(times);
            row.round = Some(median);
            row.speedup = Some(base_median / median.as_secs_f64());
            row.fastest_speedup = Some(base_fastest / throughput::fastest(times).as_secs_f64());
            row.cpu_speedup = cpu
                .as_ref()
                .map(|c| c[baseline].as_secs_f64() / c[k].as_secs_f64());
        }
    }
    progress.finish();
    Ok(Trade {
        spec: spec.to_string(),
        adapter: gpu.adapter_name(),
        options: options.clone(),
        rows,
    })
}

/// An error in scientific notation with `digits` decimals, `0` for zero
/// and `NOT FINITE` for what is not.
pub fn error_text(e: f64, digits: usize) -> String {
    if e == 0.0 {
        "0".into()
    } else if e.is_finite() {
        format!("{e:.digits$e}")
    } else {
        "NOT FINITE".into()
    }
}

impl Trade {
    /// The table as Markdown: one row per tier and frequency, a
    /// `max / mean` cell per tessellation (a `*` where the max exceeds one
    /// 8-bit step), then the SPIR-V size, the speed-up and the compile time.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let _ = write!(out, "| tier | shading |");
        for s in &self.options.segments {
            let _ = write!(out, " max / mean, {s} seg |");
        }
        out.push_str(
            " SPIR-V instr | speed-up vs Exact PerFragment (median, fastest; CPU median) | compile |\n",
        );
        out.push_str("|---|---|");
        for _ in &self.options.segments {
            out.push_str("---:|");
        }
        out.push_str("---:|---:|---:|\n");
        for row in &self.rows {
            let _ = write!(out, "| {} | {:?} |", tier_name(row.tier), row.shading);
            for e in &row.errors {
                let star = if e.max > ONE_STEP { "*" } else { "" };
                let _ = write!(
                    out,
                    " {}{star} / {} |",
                    error_text(e.max, 2),
                    error_text(e.mean, 2)
                );
            }
            let speed = match (row.speedup, row.fastest_speedup, row.cpu_speedup) {
                (Some(m), Some(f), Some(c)) => format!("{m:.2}x, {f:.2}x; {c:.2}x"),
                (Some(m), Some(f), None) => format!("{m:.2}x, {f:.2}x; -"),
                _ => "-".into(),
            };
            let compile = row.compile.map_or_else(
                || "-".into(),
                |d| format!("{:.2} ms", d.as_secs_f64() * 1e3),
            );
            let _ = writeln!(out, " {} | {speed} | {compile} |", row.spirv_code);
        }
        out
    }

    /// What was measured, in a few lines under the table.
    pub fn notes(&self) -> String {
        let mut out = format!(
            "spec {}; adapter {}; errors: max over rgb of |GPU - GL (f64 reference)| per pixel, over the \
             pixels of a {size}x{size} sphere image (* = max above 1/255)\n",
            self.spec,
            self.adapter,
            size = self.options.size
        );
        if let Some(t) = self.options.timing {
            let _ = writeln!(
                out,
                "throughput: {s}x{s} full-screen grid, {d} draws per round, {r} rounds per row, alternating; \
                 speed-up = median round of Exact PerFragment / median round of the row, by the wall clock, \
                 then of the fastest rounds, then by the CPU time of every thread of the process",
                s = t.size,
                d = t.draws,
                r = t.rounds
            );
        }
        out
    }

    /// The measurement as CSV, one line per tier, frequency and
    /// tessellation. Time columns are empty when timing was off.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "tier,shading,segments,pixels,max_abs_error,mean_abs_error,finite,spirv_instructions,\
             speedup_vs_exact_per_fragment,fastest_speedup,cpu_speedup,median_round_ms,compile_ms\n",
        );
        let opt = |x: Option<f64>| x.map_or_else(String::new, |x| format!("{x:.4}"));
        for row in &self.rows {
            for e in &row.errors {
                let _ = writeln!(
                    out,
                    "{},{:?},{},{},{:e},{:e},{},{},{},{},{},{},{}",
                    tier_name(row.tier),
                    row.shading,
                    e.segments,
                    e.pixels,
                    e.max,
                    e.mean,
                    e.finite,
                    row.spirv_code,
                    opt(row.speedup),
                    opt(row.fastest_speedup),
                    opt(row.cpu_speedup),
                    opt(row.round.map(|d| d.as_secs_f64() * 1e3)),
                    opt(row.compile.map(|d| d.as_secs_f64() * 1e3)),
                );
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn surface_shader_is_valid_wgsl() {
        // The driver builds the surface pass at run time; parse and
        // validate it here so that a typo fails without one.
        let module = naga::front::wgsl::parse_str(SURFACE_WGSL).expect("parses");
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::empty(),
        )
        .validate(&module)
        .expect("validates");
        let names: Vec<&str> = module
            .entry_points
            .iter()
            .map(|e| e.name.as_str())
            .collect();
        assert_eq!(names, [crate::VERTEX_ENTRY, crate::FRAGMENT_ENTRY]);
    }

    #[test]
    fn bad_options_are_refused() {
        let with = |f: fn(&mut TradeOptions)| {
            let mut o = TradeOptions::default();
            f(&mut o);
            check_options(&o).is_err()
        };
        assert!(with(|o| o.segments.clear()));
        assert!(with(|o| o.segments = vec![2]));
        assert!(with(|o| o.segments = vec![8, 4096]));
        assert!(with(|o| o.size = 8));
        assert!(with(|o| {
            o.timing = Some(ThroughputOptions {
                rounds: 0,
                ..ThroughputOptions::default()
            })
        }));
        assert!(!with(|o| o.timing = None));
    }

    #[test]
    fn every_tier_and_frequency_is_a_row_once() {
        let mut seen = Vec::new();
        for &tier in TIERS {
            for shading in SHADINGS {
                assert!(!seen.contains(&(tier, shading)));
                seen.push((tier, shading));
            }
        }
        assert_eq!(TIERS[0], Accuracy::Exact, "the baseline is Exact");
    }
}
