//! The outcome of one target's check: counts, worst errors, and the table
//! of the worst samples on failure.

use std::fmt::Write as _;

use lightc::Shading;
use lightc::interp::bounds::{ColorBound, Interval};

use super::Target;

/// How many of the worst samples a report keeps.
pub const WORST: usize = 10;

/// The magnitude below which ULPs are counted at 2⁻¹⁰ rather than at the
/// interpreter's value: near 0 a colour's absolute error is what matters,
/// and one ULP of 0 is 2⁻¹⁴⁹.
pub const ULP_FLOOR: f64 = 1.0 / 1024.0;

/// A bound half-width above which a pixel counts as loose.
pub const LOOSE: f64 = 1e-3;

/// One checked pixel that failed, or one of the worst that passed.
#[derive(Clone, Debug)]
pub struct Failure {
    /// The sample's inputs, described.
    pub input: String,
    /// The colour component (0–3).
    pub component: usize,
    /// What the GPU wrote.
    pub gpu: f32,
    /// What the f32 interpreter computed.
    pub interp: f32,
    /// The bound's half-width about the interpreter value (the farther end).
    pub bound: f64,
    /// |gpu − interp|.
    pub error: f64,
    /// The error in ULPs of the interpreter value.
    pub ulps: f64,
    /// How far outside its bound the GPU value lies (≤ 0 within it).
    pub excess: f64,
}

/// One target's check of one scene.
#[derive(Clone, Debug)]
pub struct Report {
    /// The target.
    pub target: Target,
    /// The scene's shading frequency.
    pub shading: Shading,
    /// The adapter that ran it.
    pub adapter: String,
    /// Pixels checked.
    pub samples: usize,
    /// Of which points (the rest are triangle fragments).
    pub points: usize,
    /// Pixels whose bound had a comparison that could go either way.
    pub ambiguous: usize,
    /// Pixels without ambiguous comparisons whose bound is still wider than
    /// `LOOSE` (a vector that may round to zero, a divisor that may be
    /// 0): checked, but not pinned. Their errors count with the ambiguous.
    pub loose: usize,
    /// Pixels outside their bound.
    pub failed: usize,
    /// Expected pixels the GPU did not draw (off its pixel, or culled).
    pub missing: Vec<String>,
    /// Pixels drawn where nothing was expected: `(x, y, rgba)`.
    pub stray: Vec<(u32, u32, [f32; 4])>,
    /// Triangles the plan could not place.
    pub skipped_triangles: usize,
    /// Of the pixels checked, those of back-facing triangles (lit with the
    /// back material in two-sided scenes).
    pub back_faces: usize,
    /// Back-face pixels that a pass with back-face culling left undrawn,
    /// as it must (the consumers' culling check).
    pub culled: usize,
    /// Back-face pixels that a pass with back-face culling drew anyway.
    pub not_culled: Vec<String>,
    /// The largest |gpu − interp| over every component of the pixels
    /// without ambiguous comparisons.
    pub max_abs: f64,
    /// The largest error in ULPs, likewise.
    pub max_ulps: f64,
    /// The largest |gpu − interp| over the ambiguous and loose pixels.
    pub ambiguous_max_abs: f64,
    /// The largest |gpu − interp| and error in ULPs over every pixel,
    /// ambiguous and loose ones included (a filtered texture's bound is
    /// wider than `LOOSE` by design: its figures are these).
    pub overall_max_abs: f64,
    /// The largest error in ULPs over every pixel.
    pub overall_max_ulps: f64,
    /// The largest half-width of a bound about its interpreter value over
    /// every pixel.
    pub overall_max_bound: f64,
    /// The largest half-width of a bound about its interpreter value, over
    /// the pixels without ambiguous comparisons: how tight the check was.
    pub max_bound: f64,
    /// Each point's GPU colour: `(uniform set, sample, rgba)`.
    pub point_values: Vec<(usize, usize, [f32; 4])>,
    /// Every planned pixel's GPU colour, in the plan's order (`None` where
    /// nothing was drawn): two reports of one plan compare pixel by pixel
    /// ([`Plan::agreement`](super::Plan::agreement)).
    pub values: Vec<Option<[f32; 4]>>,
    /// What was drawn: `wgsl`, `spirv` or `glsl` (whole shaders), or
    /// `wgsl module` with the shader it was drawn through.
    pub label: String,
    /// Pixels where the interpreter itself lay outside the bound: a bug
    /// in the bound model, reported rather than hidden.
    pub model_errors: usize,
    /// The worst components (failures first, then the largest errors).
    pub worst: Vec<Failure>,
}

/// One ULP of `x` (2⁻²³ relative in `x`'s binade, 2⁻¹⁴⁹ below 2⁻¹²⁶).
pub fn ulp(x: f64) -> f64 {
    let x = x.abs();
    if x < f64::from(f32::MIN_POSITIVE) {
        return bounds_ulp_subnormal();
    }
    2f64.powi(x.log2().floor() as i32 - 23)
}

fn bounds_ulp_subnormal() -> f64 {
    lightc::interp::bounds::ULP_SUBNORMAL
}

impl Report {
    pub(super) fn new(target: Target, shading: Shading) -> Report {
        Report {
            target,
            shading,
            adapter: String::new(),
            samples: 0,
            points: 0,
            ambiguous: 0,
            loose: 0,
            failed: 0,
            missing: Vec::new(),
            stray: Vec::new(),
            skipped_triangles: 0,
            back_faces: 0,
            culled: 0,
            not_culled: Vec::new(),
            max_abs: 0.0,
            max_ulps: 0.0,
            ambiguous_max_abs: 0.0,
            overall_max_abs: 0.0,
            overall_max_ulps: 0.0,
            overall_max_bound: 0.0,
            max_bound: 0.0,
            point_values: Vec::new(),
            values: Vec::new(),
            label: target.name().to_owned(),
            model_errors: 0,
            worst: Vec::new(),
        }
    }

    /// Whether every pixel was where it belonged and within its bound.
    pub fn passed(&self) -> bool {
        self.failed == 0
            && self.missing.is_empty()
            && self.stray.is_empty()
            && self.not_culled.is_empty()
            && self.model_errors == 0
            && self.samples > 0
    }

    pub(super) fn stray(&mut self, x: u32, y: u32, rgba: [f32; 4]) {
        self.stray.push((x, y, rgba));
    }

    pub(super) fn missing(&mut self, input: String) {
        self.missing.push(input);
    }

    pub(super) fn add(
        &mut self,
        input: String,
        point: Option<(usize, usize)>,
        gpu: [f32; 4],
        interp: [f32; 4],
        bound: &ColorBound,
    ) {
        self.samples += 1;
        self.points += usize::from(point.is_some());
        if let Some((u, s)) = point {
            self.point_values.push((u, s, gpu));
        }
        self.ambiguous += usize::from(bound.ambiguous > 0);
        let inside = bound.matching(gpu).is_some();
        self.failed += usize::from(!inside);
        self.model_errors += usize::from(bound.matching(interp).is_none());
        let nearest: [Interval; 4] = bound.nearest(interp);
        let loose = bound.ambiguous == 0
            && (0..4).any(|c| nearest[c].radius_about(f64::from(interp[c])) > LOOSE);
        self.loose += usize::from(loose);
        for c in 0..4 {
            let (g, i) = (f64::from(gpu[c]), f64::from(interp[c]));
            let error = if g.is_nan() {
                f64::INFINITY
            } else {
                (g - i).abs()
            };
            let ulps = error / ulp(i.abs().max(ULP_FLOOR));
            self.overall_max_abs = self.overall_max_abs.max(error);
            self.overall_max_ulps = self.overall_max_ulps.max(ulps);
            self.overall_max_bound = self.overall_max_bound.max(nearest[c].radius_about(i));
            if bound.ambiguous > 0 || loose {
                self.ambiguous_max_abs = self.ambiguous_max_abs.max(error);
            } else {
                self.max_abs = self.max_abs.max(error);
                self.max_ulps = self.max_ulps.max(ulps);
                self.max_bound = self.max_bound.max(nearest[c].radius_about(i));
            }
            let range = nearest[c];
            let excess = if g.is_nan() {
                if range.is_any() { 0.0 } else { f64::INFINITY }
            } else {
                (range.lo - g).max(g - range.hi)
            };
            let failure = Failure {
                input: input.clone(),
                component: c,
                gpu: gpu[c],
                interp: interp[c],
                bound: range.radius_about(i),
                error,
                ulps,
                excess: if inside { excess.min(0.0) } else { excess },
            };
            self.keep(failure);
        }
    }

    /// Keeps the [`WORST`] components: those out of bounds first (most
    /// excess first), then the largest errors.
    fn keep(&mut self, f: Failure) {
        let key = |f: &Failure| {
            (
                f.excess > 0.0,
                if f.excess > 0.0 { f.excess } else { f.error },
            )
        };
        if self.worst.len() == WORST {
            let last = self.worst.last().expect("WORST > 0");
            let (a, b) = (key(&f), key(last));
            if (a.0, a.1) <= (b.0, b.1) {
                return;
            }
            self.worst.pop();
        }
        let at = self.worst.iter().position(|w| {
            let (a, b) = (key(&f), key(w));
            (a.0, a.1) > (b.0, b.1)
        });
        self.worst.insert(at.unwrap_or(self.worst.len()), f);
    }

    /// The one-line summary: `wgsl    PerVertex   samples  1234 (…)  max abs 1.2e-7  max ulp 3  …  ok`.
    pub fn summary(&self) -> String {
        let mut line = format!(
            "{:<7} {:<11} samples {:>5} ({} points, {} fragments, {} back-facing)  max abs {:.2e}  max ulp {:.0}  ambiguous {} loose {} (max abs {:.2e})  {}",
            self.label,
            format!("{:?}", self.shading),
            self.samples,
            self.points,
            self.samples - self.points,
            self.back_faces,
            self.max_abs,
            self.max_ulps,
            self.ambiguous,
            self.loose,
            self.ambiguous_max_abs,
            if self.passed() { "ok" } else { "FAILED" },
        );
        if self.failed > 0 {
            let _ = write!(line, "  ({} out of bound)", self.failed);
        }
        if !self.missing.is_empty() {
            let _ = write!(line, "  ({} not drawn)", self.missing.len());
        }
        if !self.stray.is_empty() {
            let _ = write!(line, "  ({} drawn off their pixel)", self.stray.len());
        }
        if self.culled > 0 {
            let _ = write!(line, "  culled {}", self.culled);
        }
        if !self.not_culled.is_empty() {
            let _ = write!(
                line,
                "  ({} back-face pixels drawn with culling on)",
                self.not_culled.len()
            );
        }
        if self.model_errors > 0 {
            let _ = write!(
                line,
                "  ({} interpreter values outside the bound: a bound-model bug)",
                self.model_errors
            );
        }
        line
    }

    /// The summary, and on failure the table of the worst samples and the
    /// first misplaced pixels.
    pub fn details(&self) -> String {
        let mut out = self.summary();
        out.push('\n');
        if !self.passed() {
            out.push_str(&format_table(&self.worst));
            for m in self.missing.iter().take(5) {
                let _ = writeln!(out, "  not drawn: {m}");
            }
            for (x, y, rgba) in self.stray.iter().take(5) {
                let _ = writeln!(out, "  drawn at unexpected pixel ({x}, {y}): {rgba:?}");
            }
            for m in self.not_culled.iter().take(5) {
                let _ = writeln!(out, "  drawn though culled: {m}");
            }
        }
        out
    }
}

/// The worst-samples table: inputs, GPU value, interpreter value, error
/// in ULPs, bound.
pub fn format_table(worst: &[Failure]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "  {:<3} {:>14} {:>14} {:>11} {:>10} {:>11}  input",
        "c", "gpu", "interp", "abs err", "ulps", "bound"
    );
    for f in worst {
        let _ = writeln!(
            out,
            "  {:<3} {:>14.9} {:>14.9} {:>11.3e} {:>10.1} {:>11.3e}  {}{}",
            ["r", "g", "b", "a"][f.component],
            f.gpu,
            f.interp,
            f.error,
            f.ulps,
            f.bound,
            f.input,
            if f.excess > 0.0 { "  OUT OF BOUND" } else { "" },
        );
    }
    out
}
