//! A headless wgpu harness: runs a vertex/fragment shader pair on a real
//! driver and reads the colours back as `f32`.
//!
//! It knows wgpu and, of lightc, only the shader ABI ([`lightc::abi`]): the
//! shaders come in as text or words ([`Shaders`]), read through a
//! [`Layout`] (lightc's default, a compiled scene's [`Layout::of`] its
//! interface, or a user shader's own), the uniforms as raw bytes
//! ([`Draw`]) or matrices ([`Transforms`]), and the result goes out as one
//! `[f32; 4]` per pixel of an `Rgba32Float` target. The
//! [`crate::validate`](mod@crate::validate) module places samples, calls this, and holds the
//! result to the interpreter.
//!
//! ```text
//!  Shaders ──Gpu::pipeline──▶ Pipeline ──Gpu::render(vertices, draws)──▶ Vec<[f32; 4]>
//!  (WGSL / SPIR-V / GLSL)      explicit layout:       one draw per Transforms,
//!                              group 0 binding 0,     dynamic uniform offset
//!                              dynamic offset,
//!                              depth test or not      = Gpu::frame ─▶ Frame ─Gpu::draw(repeats)─▶ time
//!                                                                         └─Gpu::read─▶ Vec<[f32; 4]>
//! ```
//!
//! [`Gpu::render`] is one [`Gpu::frame`], one [`Gpu::draw`] and one
//! [`Gpu::read`]; a benchmark keeps the [`Frame`] and draws it many times.
//!
//! Every path runs the exact bytes it is given: WGSL through wgpu's WGSL
//! front end, SPIR-V through [`wgpu::Features::PASSTHROUGH_SHADERS`] on
//! Vulkan, and GLSL through passthrough on the GL backend (EGL surfaceless
//! on Mesa's llvmpipe).
//!
//! This file holds the types, errors and constants. The `impl Gpu` blocks
//! are spread by job: opening the device, and the Mesa workaround
//! (`device.rs`); pipelines (`pipeline.rs`); frames, draws and readback
//! (`frame.rs`); texture upload and samplers (`texture.rs`).

use std::ops::Range;

mod device;
mod frame;
pub mod layout;
mod pipeline;
mod texture;

pub use device::MESA_FLOAT_EXTENSION;
pub(crate) use device::enable_mesa_float_color_buffers;
pub use layout::{Attribute, Block, Buffer, Layout, Source, Step};

// The default ABI's names; a compiled scene's own come with its layout (`Layout::of`).
pub use lightc::abi::{
    FRAGMENT_ENTRY, NORMAL_LOCATION, POSITION_LOCATION, TANGENT_LOCATION, TEXCOORD_LOCATION,
    TEXTURES_GROUP, TRANSFORMS_BINDING, TRANSFORMS_GROUP, TRANSFORMS_SIZE, VERTEX_ENTRY,
};
pub use texture::{GlSampling, descriptor as sampler_descriptor, texture_format};

/// The one entry point of each GLSL stage.
pub const GLSL_ENTRY: &str = "main";
/// The byte stride of one [`Vertex`]: two `Float32x3`.
pub const VERTEX_STRIDE: u64 = 24;
/// The byte stride of one [`Surface`]: a `Float32x2` and a `Float32x4`.
pub const SURFACE_STRIDE: u64 = 24;

/// One vertex's texture-space attributes, in the second vertex buffer of a
/// textured pipeline: the texture coordinate (location 2) and the tangent
/// with its bitangent sign in `w` (location 3). Shaders that read no
/// tangent ignore it.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Surface {
    /// The texture coordinate `(u, v)`.
    pub texcoord: [f32; 2],
    /// The object-space tangent and the bitangent sign.
    pub tangent: [f32; 4],
}
/// The textures' bind group ([`TEXTURES_GROUP`]): each sampler and each
/// texture at its binding (`lightc::abi::texture_layout`), and the images
/// the textures hold.
#[derive(Clone, Debug)]
pub struct TextureSet {
    /// The samplers.
    pub samplers: Vec<SamplerBinding>,
    /// The textures, in increasing binding order.
    pub textures: Vec<TextureBinding>,
    /// The images the textures index.
    pub images: lightc::interp::Textures,
}

/// A sampler at a binding, with a map declaration's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SamplerBinding {
    /// Its binding.
    pub binding: u32,
    /// Its filters, mipmap filter and address modes.
    pub sampler: lightc::ir::Sampler,
}

/// A texture at a binding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureBinding {
    /// Its binding.
    pub binding: u32,
    /// The binding of the sampler the shaders sample it with.
    pub sampler_binding: u32,
    /// Its index in [`TextureSet::images`]: uploaded in the image's
    /// format with every level it has.
    pub image: usize,
    /// Whether it is bound as a cube view (6 layers, `+x, −x, +y, −y, +z,
    /// −z`) rather than a 2D one.
    pub cube: bool,
}

impl TextureSet {
    /// A compiled program's textures and samplers, with `images` (in the
    /// program's texture order) bound.
    pub fn of_program(
        program: &lightc::ir::Program,
        images: lightc::interp::Textures,
    ) -> TextureSet {
        TextureSet {
            samplers: program
                .samplers
                .iter()
                .map(|s| SamplerBinding {
                    binding: s.binding,
                    sampler: s.sampler,
                })
                .collect(),
            textures: program
                .textures
                .iter()
                .enumerate()
                .map(|(k, t)| TextureBinding {
                    binding: t.binding,
                    sampler_binding: program.samplers[t.sampler as usize].binding,
                    image: k,
                    cube: t.is_cube(),
                })
                .collect(),
            images,
        }
    }

    /// No samplers and no textures: what an untextured shader binds.
    pub fn none() -> TextureSet {
        TextureSet {
            samplers: Vec::new(),
            textures: Vec::new(),
            images: std::sync::Arc::from(Vec::new()),
        }
    }

    /// The sampler state texture `t` is sampled with: its sampler's
    /// declaration, `None` when the set holds no sampler at that binding.
    pub fn sampler_of(&self, t: &TextureBinding) -> Option<&lightc::ir::Sampler> {
        self.samplers
            .iter()
            .find(|s| s.binding == t.sampler_binding)
            .map(|s| &s.sampler)
    }

    /// Whether it binds nothing.
    pub fn is_empty(&self) -> bool {
        self.textures.is_empty()
    }
}

/// The colour every pixel is cleared to. Lighting outputs are clamped to
/// [0, 1], so a pixel that still holds it was not drawn.
pub const CLEAR: [f32; 4] = [-1.0, -1.0, -1.0, -1.0];

/// The environment variable that, set to `1`, lets tests skip when no adapter exists.
pub const SKIP_VAR: &str = "LIGHTC_SKIP_GPU";

/// A harness failure.
#[derive(Debug, thiserror::Error)]
pub enum RuntimeError {
    /// No adapter of the asked-for backend exists on this machine.
    #[error("{}", no_adapter_message(*.0))]
    NoAdapter(Backend),
    /// The adapter lacks something the harness needs.
    #[error("the {backend:?} adapter `{adapter}` lacks {what}")]
    Unsupported {
        /// The backend.
        backend: Backend,
        /// The adapter's name.
        adapter: String,
        /// What is missing.
        what: String,
    },
    /// The device could not be created.
    #[error("cannot create a {0:?} device: {1}")]
    Device(Backend, String),
    /// wgpu or the driver rejected a shader, pipeline or draw.
    #[error("{stage}: {message}")]
    Wgpu {
        /// What was being done.
        stage: &'static str,
        /// wgpu's message.
        message: String,
    },
    /// The shaders do not suit the backend (e.g. GLSL on Vulkan).
    #[error("{0}")]
    Mismatch(String),
    /// Mapping the readback buffer failed.
    #[error("readback failed: {0}")]
    Readback(String),
}

fn no_adapter_message(backend: Backend) -> String {
    match backend {
        Backend::Vulkan => format!(
            "no Vulkan adapter found: install Mesa's lavapipe with `apt-get install -y mesa-vulkan-drivers libvulkan1` (or set {SKIP_VAR}=1 to skip GPU checks)"
        ),
        Backend::Gl => format!(
            "no GL adapter found: install Mesa's llvmpipe over EGL with `apt-get install -y libegl1 libegl-mesa0 libgl1-mesa-dri` (or set {SKIP_VAR}=1 to skip GPU checks)"
        ),
    }
}

/// The graphics API a [`Gpu`] drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// Vulkan: lavapipe here. Runs WGSL and SPIR-V.
    Vulkan,
    /// OpenGL through EGL: llvmpipe here. Runs GLSL (and WGSL, through naga).
    Gl,
}

impl Backend {
    fn wgpu(self) -> wgpu::Backends {
        match self {
            Backend::Vulkan => wgpu::Backends::VULKAN,
            Backend::Gl => wgpu::Backends::GL,
        }
    }
}

/// A vertex/fragment shader pair, as a compiler emitted it.
#[derive(Clone, Debug)]
pub enum Shaders {
    /// One WGSL module with [`VERTEX_ENTRY`] and [`FRAGMENT_ENTRY`].
    Wgsl(String),
    /// One SPIR-V module with [`VERTEX_ENTRY`] and [`FRAGMENT_ENTRY`], run
    /// as these exact words (Vulkan only).
    SpirV(Vec<u32>),
    /// One GLSL source per stage, each with `void main()`, run as this
    /// exact text (GL only). The uniform block must be bound explicitly
    /// (`layout(binding = 0)`, GLSL 420 and up), since passthrough does no
    /// reflection.
    Glsl {
        /// The vertex stage.
        vertex: String,
        /// The fragment stage.
        fragment: String,
    },
}

/// Whether a pipeline tests depth. Neither kind culls: both faces of a
/// triangle are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Depth {
    /// No depth buffer: each fragment overwrites what an earlier draw left
    /// (validation, whose primitives never overlap, and benchmarks, whose
    /// repeated draws must all be shaded).
    #[default]
    Off,
    /// A `Depth32Float` buffer cleared to 1 and a `Less` test: the nearest
    /// fragment wins, whatever the drawing order. A closed mesh (a preview
    /// sphere) needs it, or its far side shows through.
    Test,
}

/// The depth buffer's format when [`Depth::Test`] is on.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// What primitives a draw makes of its vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Topology {
    /// One point (one pixel) per vertex.
    Points,
    /// One triangle per three vertices (or indices), drawn with culling off
    /// and counter-clockwise front faces.
    Triangles,
}

/// One vertex: object-space position and normal (locations 0 and 1).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Vertex {
    /// The position attribute.
    pub position: [f32; 3],
    /// The normal attribute.
    pub normal: [f32; 3],
}

/// The values of the `Transforms` uniform block, column-major.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transforms {
    /// Object → eye.
    pub model_view: [[f32; 4]; 4],
    /// Eye → clip.
    pub projection: [[f32; 4]; 4],
    /// Inverse transpose of the model-view's upper 3×3.
    pub normal_matrix: [[f32; 3]; 3],
}

impl Transforms {
    /// The block's bytes in the WGSL uniform layout (176 bytes, `mat3x3`
    /// columns padded to 16), for shaders without runtime parameters.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = vec![0u8; TRANSFORMS_SIZE as usize];
        let mut put =
            |offset: usize, x: f32| out[offset..offset + 4].copy_from_slice(&x.to_le_bytes());
        for c in 0..4 {
            for r in 0..4 {
                put(16 * c + 4 * r, self.model_view[c][r]);
                put(64 + 16 * c + 4 * r, self.projection[c][r]);
            }
        }
        for c in 0..3 {
            for r in 0..3 {
                put(128 + 16 * c + 4 * r, self.normal_matrix[c][r]);
            }
        }
        out
    }
}

/// One draw call: a range of vertices (or of indices, when the render is
/// indexed), with its own uniform blocks.
#[derive(Clone, Debug, PartialEq)]
pub struct Draw {
    /// The bytes of the uniform blocks this draw sees, one after another
    /// in the pipeline's [`Layout::blocks`] order; the last takes what the
    /// others leave, at least its size (lightc's default layout: one
    /// block of at least [`TRANSFORMS_SIZE`]). Every draw of a render has
    /// the same size.
    pub uniforms: Vec<u8>,
    /// The vertices (or indices) it draws.
    pub range: Range<u32>,
}

/// A render target's size in pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Size {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
}

/// A device on one backend, reused across many renders.
#[derive(Debug)]
pub struct Gpu {
    backend: Backend,
    info: wgpu::AdapterInfo,
    device: wgpu::Device,
    queue: wgpu::Queue,
    uniform_alignment: u64,
}

/// A render pipeline built from one [`Shaders`] pair and its [`Layout`].
#[derive(Debug)]
pub struct Pipeline {
    pipeline: wgpu::RenderPipeline,
    topology: Topology,
    depth: Depth,
    layout: Layout,
    /// Each bind group's layout, in group order.
    groups: Vec<(u32, wgpu::BindGroupLayout)>,
    /// The textures' bindings, in increasing order, for a textured pipeline.
    textures: Option<Vec<u32>>,
}

/// A render set up once and drawn any number of times: its pipeline,
/// vertex, index and uniform buffers, colour target (and depth buffer) and
/// readback buffer ([`Gpu::frame`]).
#[derive(Debug)]
pub struct Frame {
    pipeline: wgpu::RenderPipeline,
    size: Size,
    vertex_buffers: Vec<wgpu::Buffer>,
    index_buffer: Option<wgpu::Buffer>,
    /// Each bind group, with the strides of its dynamic-offset buffers in
    /// binding order: draw `i` binds them at `i · stride`.
    bind_groups: Vec<(u32, wgpu::BindGroup, Vec<usize>)>,
    ranges: Vec<Range<u32>>,
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    depth_view: Option<wgpu::TextureView>,
    readback: wgpu::Buffer,
    row_bytes: u32,
}

impl Pipeline {
    /// How the pipeline reads its inputs.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The primitive topology the pipeline draws.
    pub fn topology(&self) -> Topology {
        self.topology
    }

    /// Whether the pipeline tests depth.
    pub fn depth(&self) -> Depth {
        self.depth
    }
}

impl Frame {
    /// The target's size.
    pub fn size(&self) -> Size {
        self.size
    }

    /// How many pixels the target has: the fragments one full-screen draw shades.
    pub fn pixels(&self) -> u64 {
        u64::from(self.size.width) * u64::from(self.size.height)
    }
}
