//! Highlight wobble (`lightc wobble`): a light orbits the sphere, and the
//! specular highlight's peak and centroid are tracked frame by frame, per
//! vertex against per fragment, at each tessellation.
//!
//! **The setup.** The scene is reduced to its highlight: light 0 alone,
//! with its spot removed, and a material whose ambient, diffuse and
//! emission are black (the scene ambient too), so the image is the
//! specular term alone (the spec's model, shininess, specular colours,
//! viewer and attenuation are kept). The sphere is the preview's, at
//! z = −3 in front of GL's eye. Over `frames` frames the light turns once
//! around the view axis, at [`TILT_DEGREES`] from it: frame k's direction is
//! `(sin α cos θ, sin α sin θ, cos α)` with `θ = 2πk / frames`. A
//! directional light points that way; a positional one sits that way from
//! the sphere's centre, at its own distance from it (at least 1.5). The
//! light's position is a runtime parameter, so each series compiles once.
//!
//! **The measures.** Per frame, with `I = (r + g + b) / 3` per pixel:
//!
//! - the *peak* is the largest `I`;
//! - the *centroid* is the mean pixel centre weighted by
//!   `max(I − peak / 2, 0)` (the highlight above half its peak; the weight
//!   is continuous in `I`, so the centroid does not jump when a pixel
//!   crosses a threshold).
//!
//! The scene is symmetric about the view axis but for the mesh and the
//! pixel grid, so an ideal highlight keeps its peak, and its centroid
//! runs on a circle about the image centre at angle θ (y down on screen).
//! Over one series:
//!
//! - **peak wobble** = std-dev of the peak over the frames / its mean;
//! - **centroid deviation** = the distance from each frame's centroid to
//!   `centre + R (cos θ, −sin θ)`, with R the mean of the centroids'
//!   projections on those directions; reported as RMS and maximum, in
//!   pixels.

use std::fmt::Write as _;

use crate::plot::{self, Panel, Series};
use crate::preview::{self, Image, View};
use crate::progress::Progress;
use crate::trade::{self, MeasureError};
use crate::{Gpu, Shaders, Size, Topology};
use lightc::spec::{LightField, Param};
use lightc::{Material, Model, Options, Scene, Shading};

/// The light's angle from the view axis, in degrees.
pub const TILT_DEGREES: f64 = 60.0;
/// The closest a positional light comes to the sphere's centre.
pub const MIN_LIGHT_DISTANCE: f64 = 1.5;
/// The most frames a run may have.
pub const MAX_FRAMES: u32 = 10_000;

/// What `wobble` measures.
#[derive(Clone, Debug, PartialEq)]
pub struct WobbleOptions {
    /// Frames over one orbit.
    pub frames: u32,
    /// The tessellations, in segments of longitude ([`trade::sphere`]).
    pub segments: Vec<u32>,
    /// The image's side, in pixels.
    pub size: u32,
}

impl Default for WobbleOptions {
    fn default() -> Self {
        WobbleOptions {
            frames: 120,
            segments: vec![16, 128],
            size: 256,
        }
    }
}

/// One frame's highlight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameStats {
    /// The orbit's angle θ, in radians.
    pub theta: f64,
    /// The largest intensity.
    pub peak: f64,
    /// The highlight's centroid, in pixels from the top-left corner.
    pub centroid: [f64; 2],
    /// Its distance from the smooth path, in pixels.
    pub deviation: f64,
}

/// One tessellation and frequency over the orbit.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesStats {
    /// The segments.
    pub segments: u32,
    /// The shading frequency.
    pub shading: Shading,
    /// Each frame.
    pub frames: Vec<FrameStats>,
    /// The peak's mean over the frames.
    pub peak_mean: f64,
    /// The peak's standard deviation over its mean.
    pub peak_wobble: f64,
    /// The smooth path's radius R, in pixels.
    pub radius: f64,
    /// The centroid's RMS deviation from the smooth path, in pixels.
    pub deviation_rms: f64,
    /// Its largest deviation, in pixels.
    pub deviation_max: f64,
}

/// The whole measurement.
#[derive(Clone, Debug, PartialEq)]
pub struct Wobble {
    /// The spec's name, as given.
    pub spec: String,
    /// The adapter.
    pub adapter: String,
    /// The options.
    pub options: WobbleOptions,
    /// One series per tessellation and frequency (tessellation-major).
    pub series: Vec<SeriesStats>,
}

/// Checks the scene and options before anything is drawn.
pub fn check_options(scene: &Scene, options: &WobbleOptions) -> Result<(), MeasureError> {
    trade::check_options(&trade::TradeOptions {
        segments: options.segments.clone(),
        size: options.size,
        timing: None,
        compile_runs: 1,
    })?;
    if !(2..=MAX_FRAMES).contains(&options.frames) {
        return Err(MeasureError::Options(format!(
            "an orbit has 2 to {MAX_FRAMES} frames, not {}",
            options.frames
        )));
    }
    let light = scene
        .lights
        .first()
        .ok_or_else(|| MeasureError::Options("the scene has no light to orbit".into()))?;
    let specular = |c: [f64; 4]| c[..3].iter().any(|&x| x > 0.0);
    if scene.model == Model::Lambert || !specular(scene.front.specular) || !specular(light.specular)
    {
        return Err(MeasureError::Options(
            "light 0 makes no specular highlight on the front material (Lambert, or a black specular)"
                .into(),
        ));
    }
    Ok(())
}

/// The sphere's centre in eye space.
fn centre() -> [f64; 3] {
    [0.0, 0.0, -preview::DISTANCE]
}

/// The scene reduced to light 0's highlight, its position a runtime
/// parameter.
pub fn highlight_scene(scene: &Scene, shading: Shading) -> Scene {
    let black = [0.0, 0.0, 0.0, 1.0];
    let material = |m: &Material| Material {
        ambient: black,
        diffuse: [0.0, 0.0, 0.0, m.diffuse[3]],
        emission: black,
        ..m.clone()
    };
    let mut light = scene.lights[0].clone();
    light.spot_cutoff = 180.0;
    light.ambient = black;
    Scene {
        shading,
        scene_ambient: black,
        front: material(&scene.front),
        back: scene.back.as_ref().map(material),
        lights: vec![light],
        dynamic: vec![Param::Light(0, LightField::Position)],
        // The ABI does not change the lighting; the wobble binds lightc's own.
        abi: lightc::abi::Abi::default(),
        ..scene.clone()
    }
}

/// Light 0's position at orbit angle `theta`.
pub fn orbit_position(scene: &Scene, theta: f64) -> [f64; 4] {
    let alpha = TILT_DEGREES.to_radians();
    let dir = [
        alpha.sin() * theta.cos(),
        alpha.sin() * theta.sin(),
        alpha.cos(),
    ];
    let p = scene.lights[0].position;
    if p[3] == 0.0 {
        return [dir[0], dir[1], dir[2], 0.0];
    }
    let c = centre();
    let at = [p[0] / p[3] - c[0], p[1] / p[3] - c[1], p[2] / p[3] - c[2]];
    let r = (at[0] * at[0] + at[1] * at[1] + at[2] * at[2])
        .sqrt()
        .max(MIN_LIGHT_DISTANCE);
    [c[0] + r * dir[0], c[1] + r * dir[1], c[2] + r * dir[2], 1.0]
}

/// The peak and centroid of one frame's float image.
pub fn highlight(pixels: &[[f32; 4]], size: u32) -> (f64, [f64; 2]) {
    let intensity = |p: &[f32; 4]| {
        if *p == crate::CLEAR {
            0.0
        } else {
            (f64::from(p[0]) + f64::from(p[1]) + f64::from(p[2])) / 3.0
        }
    };
    let peak = pixels.iter().map(intensity).fold(0.0, f64::max);
    let (mut w, mut x, mut y) = (0.0, 0.0, 0.0);
    for (i, p) in pixels.iter().enumerate() {
        let weight = (intensity(p) - peak / 2.0).max(0.0);
        w += weight;
        x += weight * ((i as u32 % size) as f64 + 0.5);
        y += weight * ((i as u32 / size) as f64 + 0.5);
    }
    let half = f64::from(size) / 2.0;
    if w > 0.0 {
        (peak, [x / w, y / w])
    } else {
        (peak, [half, half])
    }
}

/// The series' summary from its frames' peaks and centroids.
pub fn summarise(
    segments: u32,
    shading: Shading,
    mut frames: Vec<FrameStats>,
    size: u32,
) -> SeriesStats {
    let n = frames.len().max(1) as f64;
    let half = f64::from(size) / 2.0;
    let dir = |t: f64| [t.cos(), -t.sin()];
    let peak_mean = frames.iter().map(|f| f.peak).sum::<f64>() / n;
    let variance = frames
        .iter()
        .map(|f| (f.peak - peak_mean).powi(2))
        .sum::<f64>()
        / n;
    let radius = frames
        .iter()
        .map(|f| {
            let u = dir(f.theta);
            (f.centroid[0] - half) * u[0] + (f.centroid[1] - half) * u[1]
        })
        .sum::<f64>()
        / n;
    for f in &mut frames {
        let u = dir(f.theta);
        let ideal = [half + radius * u[0], half + radius * u[1]];
        f.deviation =
            ((f.centroid[0] - ideal[0]).powi(2) + (f.centroid[1] - ideal[1]).powi(2)).sqrt();
    }
    let deviation_rms = (frames.iter().map(|f| f.deviation.powi(2)).sum::<f64>() / n).sqrt();
    let deviation_max = frames.iter().map(|f| f.deviation).fold(0.0, f64::max);
    SeriesStats {
        segments,
        shading,
        frames,
        peak_mean,
        peak_wobble: if peak_mean > 0.0 {
            variance.sqrt() / peak_mean
        } else {
            0.0
        },
        radius,
        deviation_rms,
        deviation_max,
    }
}

/// Measures the wobble on `gpu` (a Vulkan device: the WGSL runs there).
pub fn measure(
    spec: &str,
    scene: &Scene,
    gpu: &Gpu,
    options: &WobbleOptions,
    progress: &mut Progress,
) -> Result<Wobble, MeasureError> {
    check_options(scene, options)?;
    let shadings = trade::SHADINGS;
    progress.expect(options.segments.len() * shadings.len() * options.frames as usize);
    let size = Size {
        width: options.size,
        height: options.size,
    };
    let mut series = Vec::new();
    for &segments in &options.segments {
        let mesh = trade::sphere(segments);
        for shading in shadings {
            let reduced = highlight_scene(scene, shading);
            let compiled = lightc::compile(&reduced, &Options::default())?;
            let pipeline = gpu.pipeline_with(
                &Shaders::Wgsl(compiled.wgsl()?),
                Topology::Triangles,
                crate::Depth::Test,
            )?;
            let base = preview::uniforms(&compiled, View::Standard);
            let mut frames = Vec::with_capacity(options.frames as usize);
            for k in 0..options.frames {
                let theta = std::f64::consts::TAU * f64::from(k) / f64::from(options.frames);
                let mut moved = reduced.clone();
                moved.lights[0].position = orbit_position(scene, theta);
                let mut uniforms = base.clone();
                uniforms.params = compiled.params().iter().map(|p| p.value(&moved)).collect();
                let draw = crate::Draw {
                    uniforms: compiled.uniform_bytes(&uniforms),
                    range: 0..mesh.indices.len() as u32,
                };
                let pixels = gpu.render(
                    &pipeline,
                    size,
                    &mesh.vertices,
                    Some(&mesh.indices),
                    &[draw],
                )?;
                let (peak, centroid) = highlight(&pixels, options.size);
                frames.push(FrameStats {
                    theta,
                    peak,
                    centroid,
                    deviation: 0.0,
                });
                progress.step(&format!("{shading:?}, {segments} segments, frame {k}"));
            }
            series.push(summarise(segments, shading, frames, options.size));
        }
    }
    progress.finish();
    Ok(Wobble {
        spec: spec.to_string(),
        adapter: gpu.adapter_name(),
        options: options.clone(),
        series,
    })
}

/// The colours of the plot's lines: per vertex warm, per fragment cool,
/// lighter for finer meshes.
const COLOURS: [[[u8; 3]; 2]; 4] = [
    [[240, 80, 60], [70, 140, 250]],
    [[250, 190, 60], [90, 220, 230]],
    [[250, 120, 200], [120, 230, 120]],
    [[200, 200, 120], [190, 160, 250]],
];

fn short(shading: Shading) -> &'static str {
    match shading {
        Shading::PerVertex => "PER VERTEX",
        Shading::PerFragment => "PER FRAGMENT",
    }
}

impl Wobble {
    /// The figures as Markdown.
    pub fn table(&self) -> String {
        let mut out = String::from(
            "| segments | shading | peak mean | peak wobble (std/mean) | peak min .. max | path radius | centroid deviation RMS | centroid deviation max |\n\
             |---:|---|---:|---:|---:|---:|---:|---:|\n",
        );
        for s in &self.series {
            let (lo, hi) = s
                .frames
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), f| {
                    (l.min(f.peak), h.max(f.peak))
                });
            let _ = writeln!(
                out,
                "| {} | {:?} | {:.4} | {:.2}% | {:.4} .. {:.4} | {:.1} px | {:.3} px | {:.3} px |",
                s.segments,
                s.shading,
                s.peak_mean,
                100.0 * s.peak_wobble,
                lo,
                hi,
                s.radius,
                s.deviation_rms,
                s.deviation_max
            );
        }
        let _ = writeln!(
            out,
            "\nspec {}; adapter {}; {} frames over one orbit, light {TILT_DEGREES} degrees off the view axis; {}x{} px",
            self.spec, self.adapter, self.options.frames, self.options.size, self.options.size
        );
        out
    }

    /// The per-frame series as CSV.
    pub fn csv(&self) -> String {
        let mut out =
            String::from("segments,shading,frame,theta,peak,centroid_x,centroid_y,deviation_px\n");
        for s in &self.series {
            for (k, f) in s.frames.iter().enumerate() {
                let _ = writeln!(
                    out,
                    "{},{:?},{k},{:.6},{:e},{:.4},{:.4},{:.4}",
                    s.segments,
                    s.shading,
                    f.theta,
                    f.peak,
                    f.centroid[0],
                    f.centroid[1],
                    f.deviation
                );
            }
        }
        out
    }

    /// The plot: the peak per frame over its series' mean, and the
    /// centroid's deviation from the smooth path per frame.
    pub fn plot(&self) -> Image {
        let mut peak = Vec::new();
        let mut deviation = Vec::new();
        let segments = &self.options.segments;
        for s in &self.series {
            let i = segments.iter().position(|&x| x == s.segments).unwrap_or(0) % COLOURS.len();
            let j = usize::from(s.shading == Shading::PerFragment);
            let label = format!("{} {}", short(s.shading), s.segments);
            let color = COLOURS[i][j];
            let mean = if s.peak_mean > 0.0 { s.peak_mean } else { 1.0 };
            peak.push(Series {
                label: label.clone(),
                color,
                values: s.frames.iter().map(|f| f.peak / mean).collect(),
            });
            deviation.push(Series {
                label,
                color,
                values: s.frames.iter().map(|f| f.deviation).collect(),
            });
        }
        plot::plot(
            &[
                Panel {
                    title: "HIGHLIGHT PEAK / ITS MEAN".into(),
                    x_label: "FRAME".into(),
                    series: peak,
                },
                Panel {
                    title: "CENTROID OFF THE ORBIT (PX)".into(),
                    x_label: "FRAME".into(),
                    series: deviation,
                },
            ],
            900,
            320,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_steady_circling_highlight_has_no_wobble() {
        let size = 100;
        let frames: Vec<FrameStats> = (0..12)
            .map(|k| {
                let theta = std::f64::consts::TAU * f64::from(k) / 12.0;
                FrameStats {
                    theta,
                    peak: 0.8,
                    centroid: [50.0 + 20.0 * theta.cos(), 50.0 - 20.0 * theta.sin()],
                    deviation: f64::NAN,
                }
            })
            .collect();
        let s = summarise(16, Shading::PerFragment, frames, size);
        assert!(s.peak_wobble.abs() < 1e-12);
        assert!((s.radius - 20.0).abs() < 1e-9);
        assert!(s.deviation_max < 1e-9);
    }

    #[test]
    fn a_jumping_highlight_wobbles() {
        let frames: Vec<FrameStats> = (0..4)
            .map(|k| FrameStats {
                theta: 0.0,
                peak: if k % 2 == 0 { 1.0 } else { 0.5 },
                centroid: [60.0 + if k % 2 == 0 { 3.0 } else { -3.0 }, 50.0],
                deviation: 0.0,
            })
            .collect();
        let s = summarise(16, Shading::PerVertex, frames, 100);
        // Peaks 1 and 0.5: mean 0.75, std 0.25.
        assert!((s.peak_wobble - 1.0 / 3.0).abs() < 1e-12);
        assert!((s.radius - 10.0).abs() < 1e-12);
        assert!((s.deviation_rms - 3.0).abs() < 1e-12);
    }

    #[test]
    fn highlight_weights_the_pixels_above_half_the_peak() {
        let mut pixels = vec![crate::CLEAR; 16];
        pixels[5] = [1.0; 4];
        pixels[6] = [0.75; 4];
        pixels[0] = [0.4; 4];
        let (peak, c) = highlight(&pixels, 4);
        assert_eq!(peak, 1.0);
        // Weights 0.5 at (1.5, 1.5) and 0.25 at (2.5, 1.5); 0.4 < 0.5.
        assert!((c[0] - (0.5 * 1.5 + 0.25 * 2.5) / 0.75).abs() < 1e-12);
        assert!((c[1] - 1.5).abs() < 1e-12);
    }

    #[test]
    fn the_orbit_keeps_the_tilt_and_the_distance() {
        let mut scene = Scene::default();
        for theta in [0.0, 1.0, 4.0] {
            let p = orbit_position(&scene, theta);
            assert_eq!(p[3], 0.0);
            assert!((p[2] - TILT_DEGREES.to_radians().cos()).abs() < 1e-12);
        }
        scene.lights[0].position = [0.0, 0.0, 2.0, 2.0];
        let p = orbit_position(&scene, 2.0);
        let d = (p[0].powi(2) + p[1].powi(2) + (p[2] + preview::DISTANCE).powi(2)).sqrt();
        assert!((d - 4.0).abs() < 1e-12, "{d}");
    }

    #[test]
    fn scenes_without_a_highlight_are_refused() {
        let options = WobbleOptions::default();
        let mut scene = Scene::default();
        assert!(
            check_options(&scene, &options).is_err(),
            "GL's default material has no specular"
        );
        scene.front.specular = [1.0; 4];
        assert!(check_options(&scene, &options).is_ok());
        scene.model = Model::Lambert;
        assert!(check_options(&scene, &options).is_err());
    }
}
