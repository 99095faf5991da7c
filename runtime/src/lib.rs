//! lightc's wgpu runtime: it runs every shader lightc generates on a real
//! driver and holds each pixel to lightc's IR interpreter, within the
//! bounds the WGSL and Vulkan specs allow.
//!
//! ```text
//!  lightc::Compiled ─validate::Plan─▶ draws + bounds ─harness::Gpu─▶ pixels ─▶ Report
//!        │                          └─consumer::Job─▶ gl::Context, webgl::draw ─▶ pixels ─▶ Report
//!        │                                                  ▲
//!        ├─preview──▶ a lit sphere as a PNG                 │ wgpu 30: Vulkan (lavapipe),
//!        ├─trade────▶ error, size and speed per tier        │ GL over EGL (llvmpipe)
//!        ├─wobble───▶ the per-vertex highlight under motion │
//!        └─extremes─▶ every tier at every numerical extreme ┘
//! ```
//!
//! - [`harness`]: the headless wgpu device ([`Gpu`]), its pipelines,
//!   frames and textures; the only module that calls wgpu's API. It reads
//!   the shader ABI from [`lightc::abi`], the one copy.
//! - [`validate`](mod@validate): the GPU check (`lightc validate`, the GPU tests): the
//!   [`Plan`], the rasterizer's side of it, the [`Report`] and the samples;
//!   [`validate::consumer`] turns a plan into the [`validate::consumer::Job`]
//!   a GL-family consumer draws.
//! - [`gl`]: a GL 3.3 or GLES 3.0 context over EGL with no wgpu in front
//!   (glow, libEGL loaded at run time), which draws a job; the only module
//!   that calls GL.
//! - [`webgl`]: WebGL2 in headless Chromium: a page that draws jobs, run
//!   with `--dump-dom`.
//! - [`preview`], [`trade`], [`wobble`], [`extremes`]: the measurements
//!   `lightc preview`, `trade`, `wobble` and `extremes` print; [`plot`]
//!   and [`progress`] are theirs, and the preview's [`preview::Image`] and
//!   [`preview::font`] serve the plots too.
//! - [`throughput`]: the timed full-screen grid the benchmarks share.
//! - [`hybrid`]: drawing with the ubershader until a scene's specialised
//!   pipeline is compiled on a worker, and the compile-on-demand baseline.
//!
//! Its users are the `lightc` binary (`lightc-cli`), the integration tests
//! and the benches in `runtime/benches/`. A build script never needs it:
//! `lightc` alone compiles shaders and bindings.

pub mod extremes;
pub mod gl;
pub mod harness;
pub mod hybrid;
pub mod plot;
pub mod preview;
pub mod progress;
pub mod throughput;
pub mod trade;
pub mod validate;
pub mod webgl;
pub mod wobble;

pub use harness::*;
pub use validate::report::{Failure, Report, format_table};
pub use validate::samples::{model_views, samples, surfaces};
pub use validate::*;
