//! Fragment throughput: a full-screen grid drawn many times over, timed in
//! alternating rounds so that shaders compared in one run see the same
//! machine. `benches/gpu_throughput.rs` (generated against hand-written
//! WGSL) and `lightc trade` (each tier and frequency against `Exact` per
//! fragment) share it.
//!
//! The grid covers the viewport exactly under an orthographic projection,
//! with no depth test, so every draw shades every pixel once; its normals
//! lean outwards like a hemisphere's, so the diffuse term and the
//! highlight vary across the screen. A round is one [`Gpu::draw`] of
//! `draws` full-screen draws in one submission, waited for; rounds
//! alternate between the shaders after one warm-up round each, in an order
//! that gives every shader every place in the round ([`round_order`]).

use std::time::Duration;

use crate::{Draw, Frame};

use crate::{Gpu, RuntimeError, Shaders, Size, Topology, Vertex};
use lightc::Compiled;
use lightc::interp::Uniforms;

/// Grid cells per side of the full-screen grid.
pub const GRID: u32 = 64;
/// How far the normals lean outwards at the screen's edge: the normal at
/// `(x, y)` is `(k x, k y, √(1 − k²(x² + y²)))`.
pub const LEAN: f32 = 0.7;

/// How much to draw and time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ThroughputOptions {
    /// The target's side, in pixels.
    pub size: u32,
    /// Full-screen draws per round.
    pub draws: u32,
    /// Timed rounds per shader.
    pub rounds: usize,
}

impl Default for ThroughputOptions {
    fn default() -> Self {
        ThroughputOptions {
            size: 1024,
            draws: 8,
            rounds: 15,
        }
    }
}

/// A `GRID`² grid over the square [−1, 1]² at z = 0, two counter-clockwise
/// triangles per cell, with hemisphere-like unit normals.
pub fn grid() -> (Vec<Vertex>, Vec<u32>) {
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

/// The uniforms the grid is drawn with: the grid 3 units in front of the
/// eye (a local viewer sees it at that distance), and an orthographic
/// projection of [−1, 1]² that makes it fill the viewport.
pub fn grid_uniforms(compiled: &Compiled) -> Uniforms<f64> {
    let mut uniforms: Uniforms<f64> = compiled.default_uniforms();
    uniforms.set_model_view(
        glam::DMat4::from_translation(glam::DVec3::new(0.0, 0.0, -3.0)).to_cols_array_2d(),
    );
    uniforms.projection =
        glam::dcamera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.5, 10.0)
            .to_cols_array_2d();
    uniforms
}

/// Sets up the grid for one shader: its pipeline (no depth test), buffers
/// and `size`² target, with one full-screen draw of `uniforms`.
pub fn grid_frame(
    gpu: &Gpu,
    shaders: &Shaders,
    uniforms: Vec<u8>,
    size: u32,
) -> Result<Frame, RuntimeError> {
    let (vertices, indices) = grid();
    let pipeline = gpu.pipeline(shaders, Topology::Triangles)?;
    let draw = Draw {
        uniforms,
        range: 0..indices.len() as u32,
    };
    gpu.frame(
        &pipeline,
        Size {
            width: size,
            height: size,
        },
        &vertices,
        Some(&indices),
        std::slice::from_ref(&draw),
    )
}

/// The grid frame of a compiled scene, drawn with its WGSL.
pub fn scene_frame(gpu: &Gpu, compiled: &Compiled, size: u32) -> Result<Frame, RuntimeError> {
    let wgsl = compiled
        .wgsl()
        .map_err(|e| RuntimeError::Mismatch(e.to_string()))?;
    grid_frame(
        gpu,
        &Shaders::Wgsl(wgsl),
        compiled.uniform_bytes(&grid_uniforms(compiled)),
        size,
    )
}

/// Each frame's round times: one warm-up round each, then `rounds` timed
/// rounds each, in [`round_order`].
/// `step` is called after each timed round (for a progress bar).
pub fn alternate(
    gpu: &Gpu,
    frames: &[&Frame],
    draws: u32,
    rounds: usize,
    step: impl FnMut(),
) -> Result<Vec<Vec<Duration>>, RuntimeError> {
    let rounds = alternate_rounds(gpu, frames, draws, rounds, step)?;
    Ok(rounds
        .into_iter()
        .map(|r| r.into_iter().map(|r| r.wall).collect())
        .collect())
}

/// One timed round: its wall-clock time, and the CPU time the process (all
/// its threads: lavapipe's rasteriser threads too) spent in it, where the
/// system reports it ([`process_cpu_time`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Round {
    /// Wall-clock time, submission to completion.
    pub wall: Duration,
    /// CPU time of every thread of the process over the round.
    pub cpu: Option<Duration>,
}

/// [`alternate`], with each round's CPU time beside its wall time.
///
/// On a CPU rasteriser (lavapipe) the CPU time is the shader's work, and
/// other processes' load delays a round without adding to its CPU time, so
/// its ratios are steadier on a shared machine than the wall clock's.
pub fn alternate_rounds(
    gpu: &Gpu,
    frames: &[&Frame],
    draws: u32,
    rounds: usize,
    step: impl FnMut(),
) -> Result<Vec<Vec<Round>>, RuntimeError> {
    let copies: Vec<Vec<&Frame>> = frames.iter().map(|&f| vec![f]).collect();
    alternate_copies(gpu, &copies, draws, rounds, step)
}

/// [`alternate_rounds`] for shaders that each have several frames (copies
/// with targets and buffers of their own): round `r` draws copy
/// `r mod copies` of each. Where a frame's memory lands can make it a few
/// per cent faster or slower than another of the same shader on a CPU
/// rasteriser; rotating the copies spreads that over every shader.
pub fn alternate_copies(
    gpu: &Gpu,
    shaders: &[Vec<&Frame>],
    draws: u32,
    rounds: usize,
    mut step: impl FnMut(),
) -> Result<Vec<Vec<Round>>, RuntimeError> {
    for f in shaders.iter().flatten() {
        gpu.draw(f, draws)?;
    }
    let n = shaders.len();
    let mut times = vec![Vec::with_capacity(rounds); n];
    for round in 0..rounds {
        for k in round_order(n, round) {
            let frame = shaders[k][round % shaders[k].len()];
            let before = process_cpu_time();
            let wall = gpu.draw(frame, draws)?;
            let cpu = match (before, process_cpu_time()) {
                (Some(a), Some(b)) => Some(b.saturating_sub(a)),
                _ => None,
            };
            times[k].push(Round { wall, cpu });
            step();
        }
    }
    Ok(times)
}

/// The order in which round `round` draws `n` shaders: the list rotated
/// by one place every two rounds, and reversed every other round.
///
/// A fixed order reversed every other round keeps the first shader (the
/// benches' baseline) at an end of every round, so whatever a round's end
/// costs falls on it alone: in one run with that order the baseline timed
/// against its own copy gave 0.96–0.97 in every scene. Rotated, every
/// shader takes every place equally often over `2n` rounds, and each pair
/// of neighbours is drawn in both orders.
pub fn round_order(n: usize, round: usize) -> Vec<usize> {
    let shift = (round / 2) % n.max(1);
    let mut order: Vec<usize> = (0..n).map(|i| (i + shift) % n).collect();
    if round % 2 == 1 {
        order.reverse();
    }
    order
}

/// The CPU time every thread of this process has run for, in nanoseconds,
/// from Linux's `/proc/self/task/*/schedstat` (its first field); `None`
/// where the system has no such files.
pub fn process_cpu_time() -> Option<Duration> {
    let mut total: u64 = 0;
    for entry in std::fs::read_dir("/proc/self/task").ok()? {
        let path = entry.ok()?.path().join("schedstat");
        // A thread may end between the listing and the read: skip it.
        let Ok(text) = std::fs::read_to_string(path) else {
            continue;
        };
        total += text.split_whitespace().next()?.parse::<u64>().ok()?;
    }
    Some(Duration::from_nanos(total))
}

/// The median of some round times (zero for none).
pub fn median(times: &[Duration]) -> Duration {
    let mut sorted = times.to_vec();
    sorted.sort();
    sorted.get(sorted.len() / 2).copied().unwrap_or_default()
}

/// The fastest of some round times (zero for none).
pub fn fastest(times: &[Duration]) -> Duration {
    times.iter().min().copied().unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_has_unit_normals_and_covers_the_square() {
        let (vertices, indices) = grid();
        assert_eq!(vertices.len(), ((GRID + 1) * (GRID + 1)) as usize);
        assert_eq!(indices.len(), (6 * GRID * GRID) as usize);
        for v in &vertices {
            let n = glam::Vec3::from(v.normal);
            assert!((n.length() - 1.0).abs() < 1e-6);
        }
        let area: f32 = indices
            .chunks_exact(3)
            .map(|t| {
                let p = [t[0], t[1], t[2]].map(|i| glam::Vec3::from(vertices[i as usize].position));
                (p[1] - p[0]).cross(p[2] - p[0]).z / 2.0
            })
            .sum();
        assert!((area - 4.0).abs() < 1e-4, "counter-clockwise area {area}");
    }

    #[test]
    fn the_process_cpu_time_grows_with_work() {
        let Some(before) = process_cpu_time() else {
            return;
        };
        let mut x = 0u64;
        for i in 0..20_000_000u64 {
            x = x.wrapping_mul(31).wrapping_add(i);
        }
        std::hint::black_box(x);
        let after = process_cpu_time().expect("still there");
        assert!(after > before, "{before:?} {after:?}");
    }

    #[test]
    fn round_order_gives_every_shader_every_place() {
        for n in 1..9 {
            let mut places = vec![vec![0; n]; n];
            for round in 0..2 * n {
                let order = round_order(n, round);
                let mut sorted = order.clone();
                sorted.sort();
                assert_eq!(sorted, (0..n).collect::<Vec<_>>(), "{order:?}");
                for (place, &k) in order.iter().enumerate() {
                    places[k][place] += 1;
                }
            }
            for (k, p) in places.iter().enumerate() {
                assert!(
                    p.iter().all(|&c| c == 2),
                    "n = {n}: shader {k} at places {p:?}"
                );
            }
        }
    }

    #[test]
    fn median_and_fastest() {
        let ms = Duration::from_millis;
        assert_eq!(median(&[ms(3), ms(1), ms(2)]), ms(2));
        assert_eq!(fastest(&[ms(3), ms(1), ms(2)]), ms(1));
        assert_eq!(median(&[]), Duration::ZERO);
    }
}
