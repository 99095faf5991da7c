//! lightc's user journey, end to end: `build.rs` turns `animated_lights.ron`
//! into typed bindings, and this crate renders a lit sphere headlessly with
//! wgpu through them, moving one dynamic light from frame to frame.
//!
//! ```text
//!  animated_lights.ron ─build.rs (lightc::build)─▶ OUT_DIR/animated_lights.rs ─include!─▶ scene::*
//!                                                   WGSL, Uniforms, layouts         │
//!                               Renderer (wgpu, Rgba8Unorm) ◀─ Uniforms::set_* ◀────┘
//!                                        │
//!                                        ▼
//!                                 Image ─▶ frame_N.png, highlight centroid
//! ```
//!
//! Everything the pipeline binds comes from the generated module: the
//! shader module, the vertex and fragment states, the pipeline layout, the
//! uniform buffer and its bind group, and the uniform block's bytes; what
//! is left is what any headless wgpu program writes (the device, the
//! target, the pass, the readback).

use glam::{Mat4, Vec3, Vec4};

/// The bindings lightc generated for `animated_lights.ron` (see `build.rs`).
pub mod scene {
    include!(concat!(env!("OUT_DIR"), "/animated_lights.rs"));
}

use scene::{Uniforms, Vertex};

/// The side of the square image, in pixels.
pub const SIZE: u32 = 256;
/// How many frames `main` renders by default.
pub const FRAMES: usize = 6;
/// The colour behind the sphere.
pub const BACKGROUND: wgpu::Color = wgpu::Color {
    r: 0.02,
    g: 0.02,
    b: 0.03,
    a: 1.0,
};

/// A failure to render.
#[derive(Debug)]
pub enum Error {
    /// No adapter exists: no GPU and no software driver.
    NoAdapter,
    /// The device could not be created.
    Device(String),
    /// wgpu rejected something (a lightc or example bug).
    Wgpu(String),
    /// Reading the image back failed.
    Readback(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::NoAdapter => write!(
                f,
                "no GPU adapter found. Without a GPU, install Mesa's software drivers: \
                 `apt-get install -y mesa-vulkan-drivers libvulkan1` (Vulkan, lavapipe) \
                 or `apt-get install -y libegl1 libegl-mesa0 libgl1-mesa-dri` (GL, llvmpipe)"
            ),
            Error::Device(e) => write!(f, "cannot create a device: {e}"),
            Error::Wgpu(e) => write!(f, "wgpu: {e}"),
            Error::Readback(e) => write!(f, "reading the frame back failed: {e}"),
        }
    }
}

impl std::error::Error for Error {}

/// An indexed triangle mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// The vertices: position and normal.
    pub vertices: Vec<Vertex>,
    /// Three indices per triangle, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

/// A unit sphere at the origin: `stacks` bands of latitude, `slices` of
/// longitude, normals equal to positions, front faces counter-clockwise.
pub fn sphere(stacks: u32, slices: u32) -> Mesh {
    use std::f32::consts::{PI, TAU};
    let mut vertices = Vec::new();
    for i in 0..=stacks {
        let theta = PI * i as f32 / stacks as f32;
        for j in 0..=slices {
            let phi = TAU * j as f32 / slices as f32;
            let p = [
                theta.sin() * phi.cos(),
                theta.cos(),
                -theta.sin() * phi.sin(),
            ];
            vertices.push(Vertex {
                position: p,
                normal: p,
            });
        }
    }
    let at = |i: u32, j: u32| i * (slices + 1) + j;
    let mut indices = Vec::new();
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            // The poles' quads are triangles: skip the one that is a point.
            if i != 0 {
                indices.extend([a, b, d]);
            }
            if i + 1 != stacks {
                indices.extend([b, c, d]);
            }
        }
    }
    Mesh { vertices, indices }
}

/// Light 0's eye-space position in `frame` of `frames`: a circle of radius
/// 3 around the line of sight, in the plane of the eye, so the light always
/// shines on the side of the sphere the camera sees.
pub fn light_position(frame: usize, frames: usize) -> Vec4 {
    let angle = std::f32::consts::TAU * frame as f32 / frames.max(1) as f32;
    Vec4::new(3.0 * angle.cos(), 3.0 * angle.sin(), 0.0, 1.0)
}

/// The uniforms of one frame: the spec's values, a perspective camera, the
/// sphere 3 units in front of it, and light 0 on its circle.
pub fn frame_uniforms(frame: usize, frames: usize) -> Uniforms {
    let mut uniforms = Uniforms::new();
    uniforms.set_projection(glam::camera::rh::proj::directx::perspective(
        50f32.to_radians(),
        1.0,
        0.1,
        100.0,
    ));
    uniforms
        .set_model_view(Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)))
        .expect("a translation is affine and invertible");
    uniforms
        .set_lights_0_position(light_position(frame, frames))
        .expect("the position is finite");
    uniforms
}

/// An 8-bit RGBA image, rows from the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 4` bytes.
    pub rgba: Vec<u8>,
}

impl Image {
    /// Writes the image as an 8-bit RGBA PNG. The bytes are the shader's
    /// colours as they are, as GL's fixed-function pipeline writes them to
    /// a non-sRGB framebuffer.
    pub fn write_png(&self, path: &std::path::Path) -> Result<(), png::EncodingError> {
        let file = std::io::BufWriter::new(std::fs::File::create(path)?);
        let mut encoder = png::Encoder::new(file, self.width, self.height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(&self.rgba)?;
        writer.finish()
    }

    /// The centroid `(x, y)` in pixels of the brightest pixels: those whose
    /// luminance is within 4% of the image's brightest. On this scene that
    /// is light 0's specular highlight (light 1's is dimmer). `None` for an
    /// empty image.
    pub fn highlight_centroid(&self) -> Option<(f32, f32)> {
        let luminance: Vec<f32> = self
            .rgba
            .chunks_exact(4)
            .map(|p| 0.2126 * f32::from(p[0]) + 0.7152 * f32::from(p[1]) + 0.0722 * f32::from(p[2]))
            .collect();
        let max = luminance.iter().copied().fold(0.0, f32::max);
        if max <= 0.0 {
            return None;
        }
        let (mut sx, mut sy, mut n) = (0.0, 0.0, 0.0);
        for (i, &l) in luminance.iter().enumerate() {
            if l >= 0.96 * max {
                sx += (i as u32 % self.width) as f32 + 0.5;
                sy += (i as u32 / self.width) as f32 + 0.5;
                n += 1.0;
            }
        }
        Some((sx / n, sy / n))
    }
}

/// A headless device with the scene's pipeline and a `SIZE`² target.
pub struct Renderer {
    adapter: String,
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
    target: wgpu::Texture,
}

/// The target's format. Not an sRGB format: GL's lighting colours go to
/// the framebuffer as they are, and the PNG stores them so.
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

impl Renderer {
    /// Opens an adapter (any backend; `WGPU_BACKEND` picks one) and builds
    /// the pipeline with the generated module's helpers.
    pub fn new(mesh: &Mesh) -> Result<Renderer, Error> {
        pollster::block_on(Renderer::new_async(mesh))
    }

    async fn new_async(mesh: &Mesh) -> Result<Renderer, Error> {
        use wgpu::util::DeviceExt as _;
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions::default())
            .await
            .map_err(|_| Error::NoAdapter)?;
        let info = adapter.get_info();
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor::default())
            .await
            .map_err(|e| Error::Device(e.to_string()))?;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);

        // Everything the shaders bind comes from the generated module.
        let module = scene::create_shader_module(&device);
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("animated-lights"),
            layout: Some(&scene::create_pipeline_layout(&device)),
            vertex: scene::vertex_state(&module),
            primitive: wgpu::PrimitiveState {
                cull_mode: Some(wgpu::Face::Back),
                ..Default::default()
            },
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(scene::fragment_state(&module, &[Some(FORMAT.into())])),
            multiview_mask: None,
            cache: None,
        });
        let uniforms = scene::create_uniform_buffer(&device);
        let bind_group = scene::create_bind_group(&device, &uniforms);

        let buffer = |contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents,
                usage,
            })
        };
        let vertices = buffer(
            bytemuck::cast_slice(&mesh.vertices),
            wgpu::BufferUsages::VERTEX,
        );
        let indices = buffer(
            bytemuck::cast_slice(&mesh.indices),
            wgpu::BufferUsages::INDEX,
        );
        let target = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("frame"),
            size: wgpu::Extent3d {
                width: SIZE,
                height: SIZE,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        if let Some(e) = scope.pop().await {
            return Err(Error::Wgpu(e.to_string()));
        }
        Ok(Renderer {
            adapter: format!("{} ({:?})", info.name, info.backend),
            device,
            queue,
            pipeline,
            uniforms,
            bind_group,
            vertices,
            indices,
            index_count: mesh.indices.len() as u32,
            target,
        })
    }

    /// The adapter's name and backend, e.g. `llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)`.
    pub fn adapter(&self) -> &str {
        &self.adapter
    }

    /// Renders one frame with these uniforms and reads it back.
    pub fn render(&self, uniforms: &Uniforms) -> Result<Image, Error> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        self.queue
            .write_buffer(&self.uniforms, 0, uniforms.as_bytes());
        let view = self.target.create_view(&Default::default());
        let mut encoder = self.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("frame"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(BACKGROUND),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                ..Default::default()
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(scene::UNIFORMS_GROUP, &self.bind_group, &[]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.index_count, 0, 0..1);
        }
        self.queue.submit([encoder.finish()]);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Wgpu(e.to_string()));
        }
        let rgba = read_back(&self.device, &self.queue, &self.target)?;
        Ok(Image {
            width: SIZE,
            height: SIZE,
            rgba,
        })
    }
}

/// Copies an `Rgba8Unorm` texture into a mapped buffer and returns its
/// rows from the top, 4 bytes a pixel, without wgpu's row padding.
fn read_back(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
) -> Result<Vec<u8>, Error> {
    let (width, height) = (texture.width(), texture.height());
    let row_bytes = wgpu::util::align_to(width * 4, wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(row_bytes) * u64::from(height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row_bytes),
                rows_per_image: None,
            },
        },
        texture.size(),
    );
    queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| Error::Readback(e.to_string()))?;
    let data = slice
        .get_mapped_range()
        .map_err(|e| Error::Readback(format!("{e:?}")))?;
    Ok(data
        .chunks_exact(row_bytes as usize)
        .flat_map(|row| &row[..(width * 4) as usize])
        .copied()
        .collect())
}

/// One rendered frame and where its highlight is.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Light 0's eye-space position.
    pub light: Vec4,
    /// The image.
    pub image: Image,
    /// [`Image::highlight_centroid`].
    pub centroid: Option<(f32, f32)>,
}

/// Renders `frames` frames with light 0 moving around its circle.
pub fn render_frames(renderer: &Renderer, frames: usize) -> Result<Vec<Frame>, Error> {
    (0..frames)
        .map(|frame| {
            let uniforms = frame_uniforms(frame, frames);
            let image = renderer.render(&uniforms)?;
            Ok(Frame {
                light: uniforms.lights_0_position(),
                centroid: image.highlight_centroid(),
                image,
            })
        })
        .collect()
}

/// The least distance in pixels between the highlights of consecutive
/// frames (`None` when a frame has none, or there are fewer than two).
pub fn least_step(frames: &[Frame]) -> Option<f32> {
    let centroids: Option<Vec<(f32, f32)>> = frames.iter().map(|f| f.centroid).collect();
    centroids?
        .windows(2)
        .map(|w| ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt())
        .reduce(f32::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The generated struct's layout (`offset_of!`, `size_of`, computed by
    /// rustc) against naga's layouter on the generated WGSL: the two can
    /// never drift.
    #[test]
    fn uniform_offsets_match_nagas_layouter() {
        let module = naga::front::wgsl::parse_str(scene::WGSL).expect("the WGSL parses");
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(module.to_ctx()).expect("naga lays it out");
        let (_, ty) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some(scene::UNIFORMS_SHADER_NAME))
            .expect("the uniform block's struct");
        let naga::TypeInner::Struct { members, span } = &ty.inner else {
            panic!("Transforms is not a struct");
        };
        assert_eq!(*span as usize, std::mem::size_of::<Uniforms>());
        assert_eq!(*span as u64, scene::UNIFORMS_SIZE);
        assert_eq!(members.len(), Uniforms::MEMBERS.len());
        for (theirs, ours) in members.iter().zip(Uniforms::MEMBERS) {
            assert_eq!(theirs.name.as_deref(), Some(ours.name));
            assert_eq!(
                theirs.offset as usize, ours.offset,
                "offset of {}",
                ours.name
            );
            assert_eq!(
                layouter[theirs.ty].size as usize, ours.size,
                "size of {}",
                ours.name
            );
        }
    }

    fn compiled() -> lightc::Compiled {
        let spec = concat!(env!("CARGO_MANIFEST_DIR"), "/animated_lights.ron");
        lightc::compile_file(spec, &lightc::Options::default()).unwrap()
    }

    #[test]
    fn the_module_holds_what_lightc_compiles() {
        let compiled = compiled();
        assert_eq!(scene::WGSL, compiled.wgsl().unwrap());
        assert_eq!(scene::SPIRV, compiled.spirv().unwrap());
        let glsl = |stage| {
            compiled
                .glsl(lightc::GlslVersion::Desktop(330), stage)
                .unwrap()
        };
        assert_eq!(scene::GLSL_330_VERTEX, glsl(lightc::Stage::Vertex));
        assert_eq!(scene::GLSL_330_FRAGMENT, glsl(lightc::Stage::Fragment));
        // new() is the spec's values, byte for byte as lightc lays them out.
        assert_eq!(
            Uniforms::new().as_bytes(),
            compiled.uniform_bytes(&compiled.default_uniforms())
        );
    }

    #[test]
    fn setters_write_what_lightc_writes() {
        let compiled = compiled();
        let mut theirs = compiled.default_uniforms();
        let model_view =
            Mat4::from_rotation_y(0.5) * Mat4::from_translation(Vec3::new(0.5, -1.0, -3.0));
        theirs.set_model_view(model_view.as_dmat4().to_cols_array_2d());
        theirs.projection = glam::camera::rh::proj::directx::perspective(1.0, 1.5, 0.1, 10.0)
            .as_dmat4()
            .to_cols_array_2d();
        theirs.params[0] = [1.0, -2.0, 0.25, 0.0];
        theirs.params[3] = [0.1, 0.2, 0.3, 0.5];
        let mut ours = Uniforms::new();
        ours.set_model_view(model_view).unwrap();
        ours.set_projection(glam::camera::rh::proj::directx::perspective(
            1.0, 1.5, 0.1, 10.0,
        ));
        ours.set_lights_0_position(Vec4::new(1.0, -2.0, 0.25, 0.0))
            .unwrap();
        ours.set_lights_1_diffuse(Vec4::new(0.1, 0.2, 0.3, 0.5))
            .unwrap();
        assert_eq!(ours.as_bytes(), compiled.uniform_bytes(&theirs));
    }

    #[test]
    fn setters_refuse_what_the_spec_refuses() {
        let mut u = Uniforms::new();
        let before = u;
        let e = u.set_lights_0_position(Vec4::new(0.0, f32::NAN, 0.0, 1.0));
        assert_eq!(e.unwrap_err().field, "lights[0].position");
        let e = u
            .set_lights_1_diffuse(Vec4::splat(f32::INFINITY))
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "lights[1].diffuse is inf, out of range (allowed: a finite number in every component)"
        );
        let mut not_affine = Mat4::IDENTITY;
        not_affine.x_axis.w = 0.5;
        assert_eq!(u.set_model_view(not_affine).unwrap_err().value, 0.5);
        assert!(
            u.set_model_view(Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0)))
                .is_err()
        );
        assert_eq!(u, before, "a refused value changes nothing");
    }

    #[test]
    fn the_sphere_faces_outwards_counter_clockwise() {
        let mesh = sphere(24, 48);
        assert_eq!(mesh.indices.len() % 3, 0);
        for t in mesh.indices.chunks_exact(3) {
            let p = |i: u32| Vec3::from_array(mesh.vertices[i as usize].position);
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let normal = (b - a).cross(c - a);
            assert!(normal.length() > 0.0, "degenerate triangle {t:?}");
            assert!(normal.dot(a + b + c) > 0.0, "triangle {t:?} faces inwards");
        }
    }

    /// The whole journey on a real driver: the highlight moves.
    #[test]
    fn the_light_visibly_moves() {
        let renderer = match Renderer::new(&sphere(48, 96)) {
            Err(Error::NoAdapter) if std::env::var("LIGHTC_SKIP_GPU").as_deref() == Ok("1") => {
                eprintln!("skipped: no adapter, and LIGHTC_SKIP_GPU=1");
                return;
            }
            other => other.unwrap(),
        };
        let frames = render_frames(&renderer, 4).unwrap();
        let step = least_step(&frames).expect("every frame has a highlight");
        assert!(
            step > 20.0,
            "the highlight moved only {step} px between frames"
        );
        // Light 0 starts on the right (+x) and turns towards +y (up): its
        // highlight starts right of the centre, then goes above it.
        let (x0, y0) = frames[0].centroid.unwrap();
        let (x1, y1) = frames[1].centroid.unwrap();
        let centre = SIZE as f32 / 2.0;
        assert!(
            x0 > centre + 10.0 && (y0 - centre).abs() < 15.0,
            "frame 0: {x0}, {y0}"
        );
        assert!(
            y1 < centre - 10.0 && (x1 - centre).abs() < 15.0,
            "frame 1: {x1}, {y1}"
        );
    }
}
