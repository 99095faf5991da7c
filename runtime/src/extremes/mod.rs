//! The extremes suite (`lightc extremes`, `docs/accuracy.md`): each
//! numerical extreme of the lighting equation, in every accuracy tier,
//! with GL's value and the worst error on the GPU and in the interpreter.
//!
//! Each [`Case`] is a scene and one sample. For each tier in
//! [`trade::TIERS`] and both shading frequencies, GL's value is
//! [`lightc::reference::shade`] (f64) at the sample as the GPU receives it
//! (its coordinates rounded to f32); the interpreter's value is the tier's
//! own program in f32 ([`lightc::Precision::F32`]); the GPU's is the sample
//! drawn as a point (exact inputs, [`crate::Plan`]) on every
//! [`Target`] — WGSL and SPIR-V on Vulkan, GLSL on GL. A row's errors are
//! the largest `|value − GL|` over the RGBA components, both frequencies
//! and (for the GPU) every target. Each GPU value is also held to the
//! tier's interpreter within the specs' precision (`docs/tolerances.md`),
//! as `lightc validate` does.
//!
//! The cases are data, in `cases.rs`; this file measures and tabulates.

use std::fmt::Write as _;

use crate::progress::Progress;
use crate::trade::{self, ONE_STEP, error_text};
use crate::{Devices, Plan, PlanOptions, Target, ValidateError};
use lightc::{Accuracy, Face, Options, Precision, Sample, Scene};

mod cases;

pub use cases::cases;

/// One extreme: a scene and the sample it is lit at.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// What is extreme, as the table says it.
    pub name: String,
    /// The scene (its shading and tier are replaced by each row's).
    pub scene: Scene,
    /// The object-space sample.
    pub sample: Sample,
}

/// One case in one tier.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The case's name.
    pub case: String,
    /// The tier.
    pub tier: Accuracy,
    /// GL's value, per vertex and per fragment (they differ where the
    /// normal is not unit and `normalize` is off: per fragment always
    /// normalises).
    pub expected: [[f64; 4]; 2],
    /// The largest |GPU − GL| over components, frequencies and targets.
    pub gpu_error: f64,
    /// The largest |interpreter (f32) − GL| over components and frequencies.
    pub interp_error: f64,
    /// Whether every GPU value was finite.
    pub gpu_finite: bool,
    /// Whether every interpreter value was finite.
    pub interp_finite: bool,
    /// Whether every GPU value lay within its bound about the interpreter's.
    pub within_bound: bool,
    /// The targets the tier cannot be emitted for (a tier may refuse one,
    /// as f16 refuses GLSL), with the reason; the others still run.
    pub not_run: Vec<String>,
}

impl Row {
    /// Whether everything this row computed was finite.
    pub fn finite(&self) -> bool {
        self.gpu_finite && self.interp_finite
    }

    /// The table's verdict: `ok`, or what is wrong, plainly.
    pub fn verdict(&self) -> String {
        if !self.finite() {
            return "NOT FINITE".into();
        }
        let mut over = Vec::new();
        if self.gpu_error > ONE_STEP {
            over.push("GPU");
        }
        if self.interp_error > ONE_STEP {
            over.push("interpreter");
        }
        let mut out = if over.is_empty() {
            "ok".to_string()
        } else {
            format!("EXCEEDS 1/255 ({})", over.join(" and "))
        };
        if !self.within_bound {
            out.push_str("; GPU OUTSIDE ITS BOUND");
        }
        if !self.not_run.is_empty() {
            let targets: Vec<&str> = self
                .not_run
                .iter()
                .map(|t| t.split(':').next().unwrap_or(t))
                .collect();
            out.push_str(&format!("; not run on {}", targets.join(", ")));
        }
        out
    }
}

/// The whole suite.
#[derive(Clone, Debug, PartialEq)]
pub struct Extremes {
    /// The adapters, one line per backend.
    pub adapters: Vec<String>,
    /// One row per case and tier, cases in [`cases()`] order.
    pub rows: Vec<Row>,
}

/// The sample as the GPU receives it: every coordinate rounded to f32.
fn as_f32(sample: &Sample) -> Sample {
    let round = |v: [f64; 3]| v.map(|x| f64::from(x as f32));
    Sample {
        position: round(sample.position),
        normal: round(sample.normal),
    }
}

fn worst(got: [f64; 4], expected: [f64; 4]) -> (f64, bool) {
    let finite = got.iter().all(|x| x.is_finite());
    let error = got
        .iter()
        .zip(expected)
        .map(|(g, e)| (g - e).abs())
        .fold(0.0, f64::max);
    (if finite { error } else { f64::INFINITY }, finite)
}

/// Runs every case in every tier, both frequencies, on every target.
pub fn measure(devices: &Devices, progress: &mut Progress) -> Result<Extremes, ValidateError> {
    let cases = cases();
    progress.expect(cases.len() * trade::TIERS.len() * trade::SHADINGS.len());
    let mut adapters = Vec::new();
    for backend in [crate::Backend::Vulkan, crate::Backend::Gl] {
        let gpu = devices
            .get(backend)
            .map_err(|e| ValidateError::Runtime(crate::RuntimeError::Mismatch(e)))?;
        adapters.push(format!("{backend:?}: {}", gpu.adapter_name()));
    }
    let mut rows = Vec::new();
    for case in &cases {
        let sample = as_f32(&case.sample);
        for &tier in trade::TIERS {
            let mut row = Row {
                case: case.name.clone(),
                tier,
                expected: [[0.0; 4]; 2],
                gpu_error: 0.0,
                interp_error: 0.0,
                gpu_finite: true,
                interp_finite: true,
                within_bound: true,
                not_run: Vec::new(),
            };
            for (k, shading) in trade::SHADINGS.into_iter().enumerate() {
                progress.step(&format!("{} {}", trade::tier_name(tier), case.name));
                let scene = trade::variant(&case.scene, tier, shading);
                let expected =
                    lightc::reference::shade(&scene, sample.position, sample.normal, Face::Front);
                row.expected[k] = expected;
                let compiled = lightc::compile(&scene, &Options::default())
                    .map_err(|e| ValidateError::Setup(e.to_string()))?;
                let (e, finite) = worst(
                    compiled.eval(&sample, Face::Front, Precision::F32),
                    expected,
                );
                row.interp_error = row.interp_error.max(e);
                row.interp_finite &= finite;
                let plan = Plan::new(
                    &compiled,
                    &[sample],
                    &[compiled.default_uniforms()],
                    PlanOptions {
                        points: true,
                        triangles: 0,
                        ..PlanOptions::default()
                    },
                );
                for target in Target::ALL {
                    if let Err(e) = target.shaders(&compiled) {
                        let reason = format!("{}: {e}", target.name());
                        if !row.not_run.contains(&reason) {
                            row.not_run.push(reason);
                        }
                        continue;
                    }
                    let report = crate::validate(&compiled, &plan, devices, target)?;
                    row.within_bound &= report.passed();
                    for &(_, _, rgba) in &report.point_values {
                        let (e, finite) = worst(rgba.map(f64::from), expected);
                        row.gpu_error = row.gpu_error.max(e);
                        row.gpu_finite &= finite;
                    }
                    if report.point_values.is_empty() {
                        row.within_bound = false;
                    }
                }
            }
            rows.push(row);
        }
    }
    progress.finish();
    Ok(Extremes { adapters, rows })
}

/// A colour's RGB (and alpha when not 1) in at most 4 significant digits.
fn colour_text(c: [f64; 4]) -> String {
    let f = |x: f64| {
        let t = format!("{x:.4}");
        let t = t.trim_end_matches('0').trim_end_matches('.');
        if t.is_empty() {
            "0".to_string()
        } else {
            t.to_string()
        }
    };
    if c[3] == 1.0 {
        format!("({}, {}, {})", f(c[0]), f(c[1]), f(c[2]))
    } else {
        format!("({}, {}, {}, {})", f(c[0]), f(c[1]), f(c[2]), f(c[3]))
    }
}

impl Extremes {
    /// Whether every tier was finite on every row, on the GPU and in the
    /// interpreter.
    pub fn all_finite(&self) -> bool {
        self.rows.iter().all(Row::finite)
    }

    /// The rows whose verdict is not `ok`.
    pub fn flagged(&self) -> impl Iterator<Item = &Row> {
        self.rows.iter().filter(|r| r.verdict() != "ok")
    }

    /// The table as Markdown, with the adapters and a count of the flagged
    /// rows under it.
    pub fn table(&self) -> String {
        let mut out = String::from(
            "| case | GL value (f64 reference) | tier | worst error, GPU | worst error, interpreter | verdict |\n\
             |---|---|---|---:|---:|---|\n",
        );
        for row in &self.rows {
            let expected = if colour_text(row.expected[0]) == colour_text(row.expected[1]) {
                colour_text(row.expected[0])
            } else {
                format!(
                    "per vertex {}, per fragment {}",
                    colour_text(row.expected[0]),
                    colour_text(row.expected[1])
                )
            };
            let _ = writeln!(
                out,
                "| {} | {expected} | {} | {} | {} | {} |",
                row.case,
                trade::tier_name(row.tier),
                error_text(row.gpu_error, 1),
                error_text(row.interp_error, 1),
                row.verdict()
            );
        }
        let _ = writeln!(
            out,
            "\n{} rows ({} cases x {} tiers), each over both shading frequencies and (GPU) the wgsl, spirv and glsl targets; \
             {} not finite; {} over 1/255; {} outside the GPU check's bound. Adapters: {}.",
            self.rows.len(),
            self.rows.len() / trade::TIERS.len().max(1),
            trade::TIERS.len(),
            self.rows.iter().filter(|r| !r.finite()).count(),
            self.rows
                .iter()
                .filter(|r| r.gpu_error > ONE_STEP || r.interp_error > ONE_STEP)
                .count(),
            self.rows.iter().filter(|r| !r.within_bound).count(),
            self.adapters.join("; ")
        );
        for row in self.rows.iter().filter(|r| !r.not_run.is_empty()) {
            let _ = writeln!(
                out,
                "{} ({}) was not run on: {}.",
                row.case,
                trade::tier_name(row.tier),
                row.not_run.join("; ")
            );
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(gpu: f64, interp: f64) -> Row {
        Row {
            case: "c".into(),
            tier: Accuracy::Exact,
            expected: [[0.0; 4]; 2],
            gpu_error: gpu,
            interp_error: interp,
            gpu_finite: gpu.is_finite(),
            interp_finite: interp.is_finite(),
            within_bound: true,
            not_run: Vec::new(),
        }
    }

    #[test]
    fn the_verdict_says_plainly_what_exceeds_one_step() {
        assert_eq!(row(1e-6, 0.0).verdict(), "ok");
        assert_eq!(row(ONE_STEP, ONE_STEP).verdict(), "ok");
        assert_eq!(row(0.01, 0.0).verdict(), "EXCEEDS 1/255 (GPU)");
        assert_eq!(
            row(0.01, 0.5).verdict(),
            "EXCEEDS 1/255 (GPU and interpreter)"
        );
        assert_eq!(row(f64::INFINITY, 0.0).verdict(), "NOT FINITE");
        let mut r = row(0.0, 0.0);
        r.within_bound = false;
        assert_eq!(r.verdict(), "ok; GPU OUTSIDE ITS BOUND");
        let mut r = row(0.0, 0.0);
        r.not_run = vec!["glsl: f16 has no GLSL".into()];
        assert_eq!(r.verdict(), "ok; not run on glsl");
    }

    #[test]
    fn colours_print_short() {
        assert_eq!(colour_text([0.75, 0.0, 1.0, 1.0]), "(0.75, 0, 1)");
        assert_eq!(
            colour_text([0.123456, 0.5, 0.5, 0.5]),
            "(0.1235, 0.5, 0.5, 0.5)"
        );
    }
}
