//! A renderer that has its own shaders, and takes only its lighting from
//! lightc: `build.rs` writes `own_renderer.ron` in the module form (WGSL
//! functions, no entry points) with an ABI that keeps lightc to bind group
//! 1, and this crate's own `shader.wgsl` calls them.
//!
//! ```text
//!  own_renderer.ron ─build.rs (form: Module)─▶ OUT_DIR/own_renderer.rs ─include!─▶ lighting::*
//!                                              WGSL: lit_shade, lit_normal         │
//!  shader.wgsl: its vertices (position, normal, uv at 3, 4, 5), an instance       │
//!  buffer of model matrices (step mode Instance), its camera at group 0 ──────────┤
//!                                                                                   ▼
//!                       Renderer (wgpu) ─▶ a grid of instanced spheres ─▶ PNG
//! ```
//!
//! What the renderer owns, lightc never sees: the vertex layout, the
//! instancing, the camera uniform and its bind group, the pipeline. What
//! it takes from the generated module: the lighting's text, its uniform
//! struct with typed setters, and the bind group 1 it reads (layout,
//! buffer, bind group, the checker's texels).

use glam::{Mat3, Mat4, Vec3, Vec4};

/// The lighting lightc generated for `own_renderer.ron` (see `build.rs`).
pub mod lighting {
    include!(concat!(env!("OUT_DIR"), "/own_renderer.rs"));
}

/// The renderer's own shader, which calls the lighting's functions.
pub const SHADER: &str = include_str!("shader.wgsl");

/// The side of the square image, in pixels.
pub const SIZE: u32 = 384;
/// The colour behind the spheres.
pub const BACKGROUND: [u8; 4] = [8, 8, 12, 255];
/// The vertex locations the renderer's shader chose.
pub const LOCATIONS: [u32; 3] = [3, 4, 5];
/// The instance locations: the model matrix's columns, then its normal
/// matrix's.
pub const INSTANCE_LOCATIONS: [u32; 7] = [8, 9, 10, 11, 12, 13, 14];

/// The shader wgpu compiles: lightc's module first (it may open with a
/// directive), then the renderer's.
pub fn source() -> String {
    format!("{}\n{SHADER}", lighting::WGSL)
}

/// One interleaved vertex: object-space position, normal and texture
/// coordinate (locations 3, 4 and 5), 32 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    /// The position.
    pub position: [f32; 3],
    /// The normal.
    pub normal: [f32; 3],
    /// The texture coordinate.
    pub uv: [f32; 2],
}

/// One instance: its model matrix and the inverse transpose of its upper
/// 3×3 (locations 8 to 14), 100 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Instance {
    /// Object → world.
    pub model: [[f32; 4]; 4],
    /// The normals' matrix.
    pub normal: [[f32; 3]; 3],
}

/// The renderer's camera uniform, at group 0: 176 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Camera {
    /// World → eye.
    pub view: [[f32; 4]; 4],
    /// Eye → clip (WebGPU's: depth 0 to 1).
    pub projection: [[f32; 4]; 4],
    /// The inverse transpose of the view's 3×3, columns padded to 16 bytes.
    pub normal_matrix: [[f32; 4]; 3],
}

impl Camera {
    /// The camera of `view` and `projection`.
    pub fn new(view: Mat4, projection: Mat4) -> Camera {
        let n = Mat3::from_mat4(view).inverse().transpose();
        Camera {
            view: view.to_cols_array_2d(),
            projection: projection.to_cols_array_2d(),
            normal_matrix: [
                n.x_axis.extend(0.0).to_array(),
                n.y_axis.extend(0.0).to_array(),
                n.z_axis.extend(0.0).to_array(),
            ],
        }
    }
}

/// The view: the eye above and in front of the grid, looking at its centre.
pub fn view() -> Mat4 {
    glam::camera::rh::view::look_at_mat4(Vec3::new(1.0, 1.5, 9.0), Vec3::ZERO, Vec3::Y)
}

/// The projection: 45° vertically, square, depth 0 to 1.
pub fn projection() -> Mat4 {
    glam::camera::rh::proj::directx::perspective(45f32.to_radians(), 1.0, 0.1, 100.0)
}

/// A 3 × 3 grid of spheres in the plane z = 0, each turned about y and
/// scaled (0.8 to 1.2) differently.
pub fn instances() -> Vec<Instance> {
    let mut out = Vec::new();
    for row in 0..3 {
        for column in 0..3 {
            let k = (row * 3 + column) as f32;
            let translation = Vec3::new(2.6 * (column as f32 - 1.0), 2.6 * (1.0 - row as f32), 0.0);
            let scale = 0.8 + 0.05 * k;
            let turn = Mat4::from_rotation_y(0.7 * k);
            let model =
                Mat4::from_translation(translation) * turn * Mat4::from_scale(Vec3::splat(scale));
            let normal = Mat3::from_mat4(model).inverse().transpose();
            out.push(Instance {
                model: model.to_cols_array_2d(),
                normal: normal.to_cols_array_2d(),
            });
        }
    }
    out
}

/// Light 0's eye-space position.
pub fn light() -> Vec4 {
    Vec4::new(3.0, 4.0, 3.0, 1.0)
}

/// An indexed triangle mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// The vertices.
    pub vertices: Vec<Vertex>,
    /// Three indices per triangle, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

/// A unit sphere: `stacks` bands of latitude, `slices` of longitude,
/// normals equal to positions, `(u, v)` its longitude and latitude in
/// [0, 1].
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
                uv: [j as f32 / slices as f32, i as f32 / stacks as f32],
            });
        }
    }
    let at = |i: u32, j: u32| i * (slices + 1) + j;
    let mut indices = Vec::new();
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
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

/// A failure to render.
#[derive(Debug)]
pub enum Error {
    /// No adapter exists: no GPU and no software driver.
    NoAdapter,
    /// The device could not be created.
    Device(String),
    /// wgpu rejected something.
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
                 `apt-get install -y mesa-vulkan-drivers libvulkan1`"
            ),
            Error::Device(e) => write!(f, "cannot create a device: {e}"),
            Error::Wgpu(e) => write!(f, "wgpu: {e}"),
            Error::Readback(e) => write!(f, "reading the frame back failed: {e}"),
        }
    }
}

impl std::error::Error for Error {}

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
    /// The pixel at `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let at = 4 * (y * self.width + x) as usize;
        [
            self.rgba[at],
            self.rgba[at + 1],
            self.rgba[at + 2],
            self.rgba[at + 3],
        ]
    }

    /// Writes the image as an 8-bit RGBA PNG, the colours as the shader
    /// wrote them (no sRGB encoding, as GL writes them).
    pub fn write_png(&self, path: &std::path::Path) -> Result<(), png::EncodingError> {
        let file = std::io::BufWriter::new(std::fs::File::create(path)?);
        let mut encoder = png::Encoder::new(file, self.width, self.height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(&self.rgba)?;
        writer.finish()
    }
}

/// The format of the target: unencoded 8-bit, as GL's framebuffer.
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Renders the grid: the renderer's own pipeline, with lightc's group 1.
pub fn render(mesh: &Mesh, uniforms: &lighting::Uniforms) -> Result<(Image, String), Error> {
    pollster::block_on(render_async(mesh, uniforms))
}

async fn render_async(
    mesh: &Mesh,
    uniforms: &lighting::Uniforms,
) -> Result<(Image, String), Error> {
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
    let buffer = |contents: &[u8], usage| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents,
            usage,
        })
    };

    // The renderer's own: its camera's group 0, its vertex and instance buffers.
    let camera_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("camera"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        }],
    });
    let camera = buffer(
        bytemuck::bytes_of(&Camera::new(view(), projection())),
        wgpu::BufferUsages::UNIFORM,
    );
    let camera_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("camera"),
        layout: &camera_layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: camera.as_entire_binding(),
        }],
    });
    let instances = instances();
    let vertices = buffer(
        bytemuck::cast_slice(&mesh.vertices),
        wgpu::BufferUsages::VERTEX,
    );
    let instance_buffer = buffer(bytemuck::cast_slice(&instances), wgpu::BufferUsages::VERTEX);
    let indices = buffer(
        bytemuck::cast_slice(&mesh.indices),
        wgpu::BufferUsages::INDEX,
    );

    // lightc's: its group 1 (the uniform block, the sampler, the checker).
    let lighting_uniforms = buffer(
        uniforms.as_bytes(),
        wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
    );
    // The spec's checker, in its own format (`DIFFUSE_MAP_FORMAT`), with
    // the descriptor the bindings give; any texture of any size would do.
    let checker = device
        .create_texture_with_data(
            &queue,
            &lighting::diffuse_map_descriptor(),
            wgpu::util::TextureDataOrder::LayerMajor,
            lighting::DIFFUSE_MAP_TEXELS,
        )
        .create_view(&Default::default());
    let lighting_group = lighting::create_bind_group(
        &device,
        &lighting_uniforms,
        &device.create_sampler(&lighting::sampler_descriptor()),
        &checker,
    );

    let attribute = |format, offset, shader_location| wgpu::VertexAttribute {
        format,
        offset,
        shader_location,
    };
    use wgpu::VertexFormat::{Float32x2, Float32x3, Float32x4};
    let vertex_attributes = [
        attribute(Float32x3, 0, LOCATIONS[0]),
        attribute(Float32x3, 12, LOCATIONS[1]),
        attribute(Float32x2, 24, LOCATIONS[2]),
    ];
    let i = INSTANCE_LOCATIONS;
    let instance_attributes = [
        attribute(Float32x4, 0, i[0]),
        attribute(Float32x4, 16, i[1]),
        attribute(Float32x4, 32, i[2]),
        attribute(Float32x4, 48, i[3]),
        attribute(Float32x3, 64, i[4]),
        attribute(Float32x3, 76, i[5]),
        attribute(Float32x3, 88, i[6]),
    ];
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("own renderer"),
        source: wgpu::ShaderSource::Wgsl(source().into()),
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("own renderer"),
        bind_group_layouts: &[
            Some(&camera_layout),
            Some(&lighting::create_bind_group_layout(&device)),
        ],
        immediate_size: 0,
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("own renderer"),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[
                Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &vertex_attributes,
                }),
                Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<Instance>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &instance_attributes,
                }),
            ],
        },
        primitive: wgpu::PrimitiveState {
            cull_mode: Some(wgpu::Face::Back),
            ..Default::default()
        },
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(FORMAT.into())],
        }),
        multiview_mask: None,
        cache: None,
    });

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
    let target_view = target.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let [r, g, b, a] = BACKGROUND.map(|c| f64::from(c) / 255.0);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("grid"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &camera_group, &[]);
        pass.set_bind_group(lighting::UNIFORMS_GROUP, &lighting_group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_vertex_buffer(1, instance_buffer.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..mesh.indices.len() as u32, 0, 0..instances.len() as u32);
    }
    queue.submit([encoder.finish()]);
    if let Some(e) = scope.pop().await {
        return Err(Error::Wgpu(e.to_string()));
    }
    let rgba = read_back(&device, &queue, &target)?;
    let image = Image {
        width: SIZE,
        height: SIZE,
        rgba,
    };
    Ok((image, format!("{} ({:?})", info.name, info.backend)))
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

/// The lighting's uniforms: the spec's, with light 0 at [`light`].
pub fn uniforms() -> lighting::Uniforms {
    let mut uniforms = lighting::Uniforms::new();
    uniforms
        .set_lights_0_position(light())
        .expect("the position is finite");
    uniforms
}

#[cfg(test)]
mod tests;
