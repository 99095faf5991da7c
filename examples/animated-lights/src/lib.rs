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

/// The bindings lightc generated for the workspace's `specs/tiles.ron`: a
/// colour map and a normal map, each with its format, mip levels, texel
/// bytes and texture descriptor, and the sampler their declarations
/// describe.
pub mod tiles {
    include!(concat!(env!("OUT_DIR"), "/tiles.rs"));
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

    /// The textured bindings on a real driver: the maps uploaded with the
    /// generated descriptors and bytes, the sampler, the group's layout and
    /// a pipeline of the WGSL with both vertex buffers make no wgpu error,
    /// and a draw of a quad facing the light shows both tile colours.
    #[test]
    fn the_textured_bindings_build_a_pipeline_that_draws_the_tiles() {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let Ok(adapter) =
            pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
        else {
            assert_eq!(
                std::env::var("LIGHTC_SKIP_GPU").as_deref(),
                Ok("1"),
                "no adapter"
            );
            return;
        };
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default())).unwrap();
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        assert_eq!(
            tiles::DIFFUSE_MAP_FORMAT,
            wgpu::TextureFormat::Rgba8UnormSrgb
        );
        assert_eq!(tiles::DIFFUSE_MAP_MIP_LEVELS, 8);
        let (layouts, groups) = tiles_groups(&device, &queue);
        let pipeline = tiles_pipeline(&device, &layouts);
        let pixels = draw_quad(&device, &queue, &pipeline, &groups);
        let error = pollster::block_on(scope.pop());
        assert!(error.is_none(), "{error:?}");
        let r = |p: &[u8]| i32::from(p[0]);
        let g = |p: &[u8]| i32::from(p[1]);
        let terracotta = pixels.chunks(4).filter(|p| r(p) > g(p) + 50).count();
        let sand = pixels
            .chunks(4)
            .filter(|p| r(p) > 60 && (r(p) - g(p)).abs() < 35)
            .count();
        let n = pixels.len() / 4;
        assert!(
            terracotta > n / 4 && sand > n / 4,
            "{terracotta} and {sand} of {n}"
        );
    }

    /// The tiles' two groups and their layouts: the uniforms, and the maps
    /// uploaded with their generated descriptors and bytes, with the sampler.
    fn tiles_groups(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> ([wgpu::BindGroupLayout; 2], [wgpu::BindGroup; 2]) {
        use wgpu::util::DeviceExt as _;
        let upload = |descriptor: &wgpu::TextureDescriptor, texels: &[u8]| {
            device
                .create_texture_with_data(
                    queue,
                    descriptor,
                    wgpu::util::TextureDataOrder::LayerMajor,
                    texels,
                )
                .create_view(&Default::default())
        };
        let diffuse = upload(&tiles::diffuse_map_descriptor(), tiles::DIFFUSE_MAP_TEXELS);
        let normal = upload(&tiles::normal_map_descriptor(), tiles::NORMAL_MAP_TEXELS);
        let sampler = device.create_sampler(&tiles::sampler_descriptor());
        let group0 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &tiles::bind_group_layout_entries(),
        });
        let group1 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &tiles::texture_bind_group_layout_entries(),
        });
        let uniforms = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: tiles::Uniforms::new().as_bytes(),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let bind0 = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &group0,
            entries: &[wgpu::BindGroupEntry {
                binding: tiles::UNIFORMS_BINDING,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let bind1 = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &group1,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: tiles::SAMPLER_BINDING,
                    resource: wgpu::BindingResource::Sampler(&sampler),
                },
                wgpu::BindGroupEntry {
                    binding: tiles::DIFFUSE_MAP_BINDING,
                    resource: wgpu::BindingResource::TextureView(&diffuse),
                },
                wgpu::BindGroupEntry {
                    binding: tiles::NORMAL_MAP_BINDING,
                    resource: wgpu::BindingResource::TextureView(&normal),
                },
            ],
        });
        ([group0, group1], [bind0, bind1])
    }

    /// A pipeline of the tiles' WGSL with both generated vertex buffer
    /// layouts, drawing a triangle strip into `Rgba8Unorm`.
    fn tiles_pipeline(
        device: &wgpu::Device,
        layouts: &[wgpu::BindGroupLayout; 2],
    ) -> wgpu::RenderPipeline {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: None,
            source: wgpu::ShaderSource::Wgsl(tiles::WGSL.into()),
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &[Some(&layouts[0]), Some(&layouts[1])],
            immediate_size: 0,
        });
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: None,
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some(tiles::VERTEX_ENTRY),
                compilation_options: Default::default(),
                buffers: &[
                    Some(tiles::vertex_buffer_layout()),
                    Some(tiles::surface_buffer_layout()),
                ],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleStrip,
                ..Default::default()
            },
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some(tiles::FRAGMENT_ENTRY),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::TextureFormat::Rgba8Unorm.into())],
            }),
            multiview_mask: None,
            cache: None,
        })
    }

    /// Draws a full-screen quad (a strip) at z = ½ (inside the identity
    /// projection's depth range) facing +z, its texture coordinate over
    /// one repeat of the maps and its tangent along +x, into a 64 × 64
    /// `Rgba8Unorm` target, and reads it back.
    fn draw_quad(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        pipeline: &wgpu::RenderPipeline,
        groups: &[wgpu::BindGroup; 2],
    ) -> Vec<u8> {
        use wgpu::util::DeviceExt as _;
        let corners = [[-1.0f32, -1.0], [1.0, -1.0], [-1.0, 1.0], [1.0, 1.0]];
        let vertices: Vec<tiles::Vertex> = corners
            .iter()
            .map(|&[x, y]| tiles::Vertex {
                position: [x, y, 0.5],
                normal: [0.0, 0.0, 1.0],
            })
            .collect();
        let surfaces: Vec<f32> = corners
            .iter()
            .flat_map(|&[x, y]| [0.5 * (x + 1.0), 0.5 * (1.0 - y), 1.0, 0.0, 0.0, 1.0])
            .collect();
        let buffer = |contents: &[u8]| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents,
                usage: wgpu::BufferUsages::VERTEX,
            })
        };
        let (vertex_buffer, surface_buffer) = (
            buffer(bytemuck::cast_slice(&vertices)),
            buffer(bytemuck::cast_slice(&surfaces)),
        );
        let size = 64u32;
        let extent = wgpu::Extent3d {
            width: size,
            height: size,
            depth_or_array_layers: 1,
        };
        let target = device.create_texture(&wgpu::TextureDescriptor {
            label: None,
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: u64::from(size * size * 4),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let view = target.create_view(&Default::default());
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: None,
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                ..Default::default()
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &groups[0], &[]);
            pass.set_bind_group(1, &groups[1], &[]);
            pass.set_vertex_buffer(0, vertex_buffer.slice(..));
            pass.set_vertex_buffer(1, surface_buffer.slice(..));
            pass.draw(0..4, 0..1);
        }
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &target,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(size * 4),
                    rows_per_image: None,
                },
            },
            extent,
        );
        queue.submit([encoder.finish()]);
        readback
            .slice(..)
            .map_async(wgpu::MapMode::Read, |r| r.unwrap());
        device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
        readback.slice(..).get_mapped_range().unwrap().to_vec()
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
