//! Scenes that change at run time, headless: 200 frames in which lights are
//! toggled and their count changes, drawn twice, each frame timed.
//!
//! - **hybrid**: `lightc_runtime::hybrid::Hybrid` draws with the
//!   ubershader until the specialised pipeline of the current scene is
//!   compiled on a worker thread, then with that; no frame compiles.
//! - **on demand**: `OnDemand` compiles a new scene's shader and pipeline
//!   in the frame that first needs it (keeping every one it compiled).
//! - **uber only**: the ubershader for every frame, never a compile.
//!
//! Writes `target/hybrid/frames.csv` (frame, mode, milliseconds, which
//! shader drew, whether the scene changed, whether the frame compiled) and
//! prints each mode's median and maximum frame time and their ratio.
//! `cargo run --release -p lightc-example-hybrid [-- --frames N --size N]`.

use std::sync::Arc;
use std::time::{Duration, Instant};

use lightc::uber::Shape;
use lightc::{Light, Scene, Shading};
use lightc_runtime::hybrid::{Choice, Hybrid, HybridOptions, OnDemand};
use lightc_runtime::{Backend, Draw, Gpu, Size, throughput};

/// Eight lights to pick from: directional, point and spot, coloured.
fn palette() -> Vec<Light> {
    (0..8)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / 8.0;
            let mut l = Light::gl_default(0);
            l.position = [
                2.0 * a.cos(),
                2.0 * a.sin(),
                1.0,
                if i % 3 == 0 { 0.0 } else { 1.0 },
            ];
            l.diffuse = [0.3 + 0.1 * (i % 4) as f64, 0.5, 0.9 - 0.1 * i as f64, 1.0];
            l.specular = [0.6, 0.6, 0.6, 1.0];
            if i % 3 == 2 {
                l.spot_direction = [-a.cos(), -a.sin(), -1.0];
                l.spot_cutoff = 40.0;
                l.spot_exponent = 8.0;
            }
            if i % 3 == 1 {
                l.quadratic_attenuation = 0.05;
            }
            l
        })
        .collect()
}

/// The lights on in frame `f`: a bit mask that changes every 10 frames,
/// toggling single lights and changing the count between 1 and 8.
fn mask(f: usize) -> u8 {
    const MASKS: [u8; 20] = [
        0b1,
        0b11,
        0b111,
        0b101,
        0b1111_1111,
        0b1101,
        0b1,
        0b1001,
        0b1_1001,
        0b111_1001,
        0b11,
        0b1111,
        0b1110,
        0b1_0110,
        0b1111_0110,
        0b1,
        0b101,
        0b111,
        0b1111_1111,
        0b11,
    ];
    MASKS[(f / 10) % MASKS.len()]
}

fn scene(f: usize, palette: &[Light]) -> Scene {
    let mut s = Scene {
        shading: Shading::PerFragment,
        lights: (0..8)
            .filter(|i| mask(f) & (1 << i) != 0)
            .map(|i| palette[i].clone())
            .collect(),
        model_view: glam::DMat4::from_translation(glam::DVec3::new(0.0, 0.0, -3.0))
            .to_cols_array_2d(),
        ..Scene::default()
    };
    s.front.specular = [0.8, 0.8, 0.8, 1.0];
    s.front.shininess = 32.0;
    s
}

struct Row {
    ms: f64,
    uber: bool,
    changed: bool,
    compiled: bool,
}

fn arg(name: &str, default: usize) -> usize {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn draw(gpu: &Gpu, choice: &Choice, size: u32) -> Result<(), String> {
    let (vertices, indices) = throughput::grid();
    let frame = gpu
        .frame(
            &choice.pipeline,
            Size {
                width: size,
                height: size,
            },
            &vertices,
            Some(&indices),
            &[Draw {
                uniforms: choice.uniforms.clone(),
                range: 0..indices.len() as u32,
            }],
        )
        .map_err(|e| e.to_string())?;
    gpu.draw(&frame, 1).map_err(|e| e.to_string())?;
    Ok(())
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn summary(name: &str, rows: &[Row]) -> (f64, f64) {
    let mut times: Vec<f64> = rows.iter().map(|r| r.ms).collect();
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    let max_change = rows
        .iter()
        .enumerate()
        .filter(|(i, _)| rows[i.saturating_sub(2)..=*i].iter().any(|r| r.changed))
        .map(|(_, r)| r.ms)
        .fold(0.0, f64::max);
    println!(
        "{name:>9}: median {median:.2} ms, max during light changes {max_change:.2} ms, ratio {:.2}; \
         {} frames drew the ubershader, {} frames compiled",
        max_change / median,
        rows.iter().filter(|r| r.uber).count(),
        rows.iter().filter(|r| r.compiled).count(),
    );
    (median, max_change)
}

fn main() -> Result<(), String> {
    let frames = arg("--frames", 200);
    let size = arg("--size", 256) as u32;
    let gpu = Arc::new(Gpu::new(Backend::Vulkan).map_err(|e| e.to_string())?);
    println!("adapter: {}", gpu.adapter_name());
    let palette = palette();
    let projection =
        glam::dcamera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.5, 10.0)
            .to_cols_array_2d();

    let mut rows: Vec<(&str, Row)> = Vec::new();
    let mut on_demand = OnDemand::new(Arc::clone(&gpu), HybridOptions::default());
    on_demand.projection = projection;
    for f in 0..frames {
        let s = scene(f, &palette);
        let t = Instant::now();
        let (choice, compiled) = on_demand.choose(&s)?;
        draw(&gpu, &choice, size)?;
        rows.push((
            "on demand",
            Row {
                ms: ms(t.elapsed()),
                uber: false,
                changed: f == 0 || mask(f) != mask(f - 1),
                compiled,
            },
        ));
    }

    let start = Instant::now();
    let mut hybrid = Hybrid::new(
        Arc::clone(&gpu),
        &Shape::of(&scene(0, &palette)),
        HybridOptions::default(),
    )?;
    hybrid.projection = projection;
    println!(
        "ubershader and its pipeline: {:.0} ms (before the first frame)",
        ms(start.elapsed())
    );

    for f in 0..frames {
        let s = scene(f, &palette);
        let t = Instant::now();
        let choice = hybrid.choose(&s)?;
        draw(&gpu, &choice, size)?;
        rows.push((
            "hybrid",
            Row {
                ms: ms(t.elapsed()),
                uber: choice.uber,
                changed: f == 0 || mask(f) != mask(f - 1),
                compiled: false,
            },
        ));
    }
    hybrid.wait_idle();
    for f in 0..frames {
        let s = scene(f, &palette);
        let t = Instant::now();
        let choice = hybrid.uber_choice(&s)?;
        draw(&gpu, &choice, size)?;
        rows.push((
            "uber only",
            Row {
                ms: ms(t.elapsed()),
                uber: true,
                changed: f == 0 || mask(f) != mask(f - 1),
                compiled: false,
            },
        ));
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/hybrid");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let mut csv = String::from("frame,mode,ms,shader,changed,compiled\n");
    for (i, (mode, r)) in rows.iter().enumerate() {
        csv += &format!(
            "{},{mode},{:.3},{},{},{}\n",
            i % frames,
            r.ms,
            if r.uber { "uber" } else { "specialised" },
            r.changed,
            r.compiled
        );
    }
    std::fs::write(dir.join("frames.csv"), csv).map_err(|e| e.to_string())?;
    let split = |mode: &str| -> Vec<Row> {
        rows.iter()
            .filter(|(m, _)| *m == mode)
            .map(|(_, r)| Row { ..*r })
            .collect()
    };
    let (hm, hx) = summary("hybrid", &split("hybrid"));
    let (om, ox) = summary("on demand", &split("on demand"));
    let (um, ux) = summary("uber only", &split("uber only"));
    println!(
        "max/median: hybrid {:.2}, on demand {:.2}, uber only {:.2}; medians hybrid/on demand {:.2}, \
         uber only/on demand {:.2}; cache {:?}",
        hx / hm,
        ox / om,
        ux / um,
        hm / om,
        um / om,
        hybrid.stats()
    );
    Ok(())
}
