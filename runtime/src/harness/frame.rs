//! Frames: a render's buffers and targets, set up once ([`Gpu::frame`]),
//! drawn any number of times ([`Gpu::draw`]) and read back
//! ([`Gpu::read`]); [`Gpu::render`] and [`Gpu::render_triangles`] do all
//! three.

use super::texture::Uploaded;
use super::{
    CLEAR, DEPTH_FORMAT, Depth, Draw, Frame, Gpu, Pipeline, RuntimeError, Shaders, Size, Surface,
    TextureSet, Topology, Vertex,
};

/// A frame's colour target, its depth buffer (when the pipeline tests
/// depth) and the buffer the target is read back into.
struct Targets {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    depth_view: Option<wgpu::TextureView>,
    readback: wgpu::Buffer,
    row_bytes: u32,
}

impl Gpu {
    /// Draws `draws` in order into a `size` target cleared to [`CLEAR`] and
    /// reads it back, row by row from the top (pixel `(x, y)` is at
    /// `y * width + x`; y grows downwards, as in wgpu's framebuffer
    /// coordinates).
    ///
    /// With `indices`, each draw's range indexes them; without, it names
    /// vertices directly. It is [`Gpu::frame`], one [`Gpu::draw`] and
    /// [`Gpu::read`].
    pub fn render(
        &self,
        pipeline: &Pipeline,
        size: Size,
        vertices: &[Vertex],
        indices: Option<&[u32]>,
        draws: &[Draw],
    ) -> Result<Vec<[f32; 4]>, RuntimeError> {
        let frame = self.frame(pipeline, size, vertices, indices, draws)?;
        self.draw(&frame, 1)?;
        self.read(&frame)
    }

    /// Sets up a render once: uploads the vertices, indices and each draw's
    /// uniform block, and creates the `size` colour target (a depth buffer
    /// too, when the pipeline tests depth) and its readback buffer. Nothing
    /// is drawn until [`Gpu::draw`].
    pub fn frame(
        &self,
        pipeline: &Pipeline,
        size: Size,
        vertices: &[Vertex],
        indices: Option<&[u32]>,
        draws: &[Draw],
    ) -> Result<Frame, RuntimeError> {
        self.textured_frame(pipeline, size, vertices, &[], indices, draws, None)
    }

    /// [`Gpu::frame`] for a [`Gpu::textured_pipeline_for`]: one [`Surface`]
    /// per vertex, and the textures, one per texture binding the pipeline
    /// was built with, each uploaded in its image's format with all its
    /// levels and sampled with its sampler.
    #[expect(
        clippy::too_many_arguments,
        reason = "one frame's whole input, as `frame` takes it"
    )]
    pub fn textured_frame(
        &self,
        pipeline: &Pipeline,
        size: Size,
        vertices: &[Vertex],
        surfaces: &[Surface],
        indices: Option<&[u32]>,
        draws: &[Draw],
        textures: Option<&TextureSet>,
    ) -> Result<Frame, RuntimeError> {
        let uploaded = self.frame_textures(pipeline, vertices.len(), surfaces, textures)?;
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let vertex_buffers = pipeline
            .layout
            .buffers
            .iter()
            .map(|buffer| {
                let mut bytes = buffer.bytes(vertices, surfaces);
                // wgpu refuses zero-sized buffers, and copies need 4-byte multiples.
                bytes.resize(bytes.len().max(buffer.stride().max(4) as usize), 0);
                self.buffer("vertices", &bytes, wgpu::BufferUsages::VERTEX)
            })
            .collect();
        let index_buffer = indices.map(|indices| {
            let mut bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
            bytes.resize(bytes.len().max(4), 0);
            self.buffer("indices", &bytes, wgpu::BufferUsages::INDEX)
        });
        let bind_groups = self.bind_groups(pipeline, draws, uploaded.as_ref())?;
        let Targets {
            texture,
            view,
            depth_view,
            readback,
            row_bytes,
        } = self.targets(size, pipeline.depth);
        self.check("setting up the frame", pollster::block_on(scope.pop()))?;
        Ok(Frame {
            pipeline: pipeline.pipeline.clone(),
            size,
            vertex_buffers,
            index_buffer,
            bind_groups,
            ranges: draws.iter().map(|d| d.range.clone()).collect(),
            texture,
            view,
            depth_view,
            readback,
            row_bytes,
        })
    }

    /// The uploaded textures, for a textured pipeline, after checking that
    /// the frame gives one surface per vertex (when the layout reads
    /// them) and the pipeline's bindings; `None` for an untextured one,
    /// which takes no textures.
    fn frame_textures(
        &self,
        pipeline: &Pipeline,
        vertices: usize,
        surfaces: &[Surface],
        textures: Option<&TextureSet>,
    ) -> Result<Option<Uploaded>, RuntimeError> {
        let reads_surfaces = pipeline.layout.buffers.iter().any(|b| b.reads_surfaces());
        if reads_surfaces && surfaces.len() != vertices {
            return Err(RuntimeError::Mismatch(format!(
                "{} surfaces for {} vertices",
                surfaces.len(),
                vertices
            )));
        }
        if !reads_surfaces && !surfaces.is_empty() {
            return Err(RuntimeError::Mismatch(
                "surfaces need a pipeline whose layout reads them".into(),
            ));
        }
        match (&pipeline.textures, textures) {
            (None, None) => Ok(None),
            (None, Some(set)) if set.is_empty() => Ok(None),
            (None, Some(_)) => Err(RuntimeError::Mismatch(
                "textures need a textured pipeline".into(),
            )),
            (Some(_), None) => Err(RuntimeError::Mismatch(
                "a textured pipeline needs its textures".into(),
            )),
            (Some(bindings), Some(set)) => {
                let mut given: Vec<u32> = set.textures.iter().map(|t| t.binding).collect();
                given.sort_unstable();
                if &given != bindings {
                    return Err(RuntimeError::Mismatch(format!(
                        "the pipeline binds textures at {bindings:?}, the frame gives {given:?}"
                    )));
                }
                Ok(Some(self.upload_textures(set)?))
            }
        }
    }

    /// One bind group per group of the pipeline: each uniform block's
    /// bytes for every draw in one buffer, each draw's at a multiple of the
    /// device's offset alignment (bound with a dynamic offset), and, in the
    /// textures' group, the sampler and the textures.
    fn bind_groups(
        &self,
        pipeline: &Pipeline,
        draws: &[Draw],
        uploaded: Option<&Uploaded>,
    ) -> Result<Vec<(u32, wgpu::BindGroup, Vec<usize>)>, RuntimeError> {
        let blocks = &pipeline.layout.blocks;
        let total = draws
            .first()
            .map_or(pipeline.layout.uniform_size(), |d| d.uniforms.len());
        if total < pipeline.layout.uniform_size() || draws.iter().any(|d| d.uniforms.len() != total)
        {
            return Err(RuntimeError::Mismatch(format!(
                "every draw needs uniform blocks of the same size, at least {} bytes",
                pipeline.layout.uniform_size()
            )));
        }
        // Each block's share of a draw's bytes: the last takes the rest.
        let mut sizes: Vec<usize> = blocks.iter().map(|b| b.size as usize).collect();
        if let Some(last) = sizes.last_mut() {
            *last += total - pipeline.layout.uniform_size();
        }
        let mut buffers = Vec::new();
        let mut start = 0;
        for &size in &sizes {
            let stride = wgpu::util::align_to(size.max(1), self.uniform_alignment as usize);
            let mut bytes = vec![0u8; draws.len().max(1) * stride];
            for (i, draw) in draws.iter().enumerate() {
                bytes[i * stride..i * stride + size]
                    .copy_from_slice(&draw.uniforms[start..start + size]);
            }
            start += size;
            buffers.push((
                self.buffer("uniforms", &bytes, wgpu::BufferUsages::UNIFORM),
                size,
                stride,
            ));
        }
        let mut groups = Vec::new();
        for (group, layout) in &pipeline.groups {
            let mut entries: Vec<(u32, wgpu::BindingResource<'_>)> = Vec::new();
            let mut strides = Vec::new();
            let mut in_group: Vec<(u32, usize)> = blocks
                .iter()
                .enumerate()
                .filter(|(_, b)| b.slot.group == *group)
                .map(|(i, b)| (b.slot.binding, i))
                .collect();
            in_group.sort_unstable();
            for (binding, i) in in_group {
                let (buffer, size, stride) = &buffers[i];
                entries.push((
                    binding,
                    wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer,
                        offset: 0,
                        size: wgpu::BufferSize::new(*size as u64),
                    }),
                ));
                strides.push(*stride);
            }
            if let (Some(slot), Some(uploaded)) = (pipeline.layout.textures, uploaded) {
                if slot.group == *group {
                    entries.extend(
                        uploaded
                            .samplers
                            .iter()
                            .map(|(b, sampler)| (*b, wgpu::BindingResource::Sampler(sampler))),
                    );
                    entries.extend(
                        uploaded
                            .views
                            .iter()
                            .map(|(b, view)| (*b, wgpu::BindingResource::TextureView(view))),
                    );
                }
            }
            entries.sort_by_key(|(b, _)| *b);
            let entries: Vec<wgpu::BindGroupEntry<'_>> = entries
                .into_iter()
                .map(|(binding, resource)| wgpu::BindGroupEntry { binding, resource })
                .collect();
            let bind_group = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("lightc"),
                layout,
                entries: &entries,
            });
            groups.push((*group, bind_group, strides));
        }
        Ok(groups)
    }

    /// The `size` `Rgba32Float` colour target, a depth buffer for
    /// [`Depth::Test`], and the readback buffer (rows padded to wgpu's copy
    /// alignment).
    fn targets(&self, size: Size, depth: Depth) -> Targets {
        let device = &self.device;
        let extent = wgpu::Extent3d {
            width: size.width,
            height: size.height,
            depth_or_array_layers: 1,
        };
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("target"),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba32Float,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let depth_view = (depth == Depth::Test).then(|| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some("depth"),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: DEPTH_FORMAT,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let row_bytes = wgpu::util::align_to(size.width * 16, wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(row_bytes) * u64::from(size.height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Targets {
            texture,
            view,
            depth_view,
            readback,
            row_bytes,
        }
    }

    /// Clears the frame's target to [`CLEAR`] (and its depth to 1), draws
    /// its draws `repeats` times over in one render pass and one submission,
    /// and waits until the queue has finished. Returns the wall time from
    /// encoding to completion: with a large target and many repeats, the
    /// fragment work dominates it (a benchmark's measure).
    pub fn draw(&self, frame: &Frame, repeats: u32) -> Result<std::time::Duration, RuntimeError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let start = std::time::Instant::now();
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("draw"),
            });
        {
            let [r, g, b, a] = CLEAR.map(f64::from);
            let depth_stencil_attachment =
                frame
                    .depth_view
                    .as_ref()
                    .map(|view| wgpu::RenderPassDepthStencilAttachment {
                        view,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            store: wgpu::StoreOp::Discard,
                        }),
                        stencil_ops: None,
                    });
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("lightc"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &frame.view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&frame.pipeline);
            for (slot, buffer) in frame.vertex_buffers.iter().enumerate() {
                pass.set_vertex_buffer(slot as u32, buffer.slice(..));
            }
            if let Some(index_buffer) = &frame.index_buffer {
                pass.set_index_buffer(index_buffer.slice(..), wgpu::IndexFormat::Uint32);
            }
            for _ in 0..repeats {
                for (i, range) in frame.ranges.iter().enumerate() {
                    if range.is_empty() {
                        continue;
                    }
                    for (group, bind_group, strides) in &frame.bind_groups {
                        let offsets: Vec<u32> = strides.iter().map(|s| (i * s) as u32).collect();
                        pass.set_bind_group(*group, bind_group, &offsets);
                    }
                    if frame.index_buffer.is_some() {
                        pass.draw_indexed(range.clone(), 0, 0..1);
                    } else {
                        pass.draw(range.clone(), 0..1);
                    }
                }
            }
        }
        self.queue.submit([encoder.finish()]);
        self.check("drawing", pollster::block_on(scope.pop()))?;
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RuntimeError::Wgpu {
                stage: "waiting for the draws",
                message: e.to_string(),
            })?;
        Ok(start.elapsed())
    }

    /// Reads the frame's target back, row by row from the top (pixel
    /// `(x, y)` is at `y * width + x`), as the last [`Gpu::draw`] left it.
    pub fn read(&self, frame: &Frame) -> Result<Vec<[f32; 4]>, RuntimeError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let (size, row_bytes) = (frame.size, frame.row_bytes);
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("readback"),
            });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &frame.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &frame.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row_bytes),
                    rows_per_image: Some(size.height),
                },
            },
            wgpu::Extent3d {
                width: size.width,
                height: size.height,
                depth_or_array_layers: 1,
            },
        );
        self.queue.submit([encoder.finish()]);
        self.check("reading back", pollster::block_on(scope.pop()))?;
        let slice = frame.readback.slice(..);
        let (sender, receiver) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            let _ = sender.send(result);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RuntimeError::Readback(e.to_string()))?;
        receiver
            .recv()
            .map_err(|e| RuntimeError::Readback(e.to_string()))?
            .map_err(|e| RuntimeError::Readback(e.to_string()))?;
        let mut pixels = Vec::with_capacity((size.width * size.height) as usize);
        {
            let data = slice
                .get_mapped_range()
                .map_err(|e| RuntimeError::Readback(format!("{e:?}")))?;
            for y in 0..size.height as usize {
                let row = &data[y * row_bytes as usize..];
                for x in 0..size.width as usize {
                    let texel = &row[16 * x..16 * x + 16];
                    let c = |i: usize| {
                        f32::from_le_bytes(texel[4 * i..4 * i + 4].try_into().expect("4 bytes"))
                    };
                    pixels.push([c(0), c(1), c(2), c(3)]);
                }
            }
        }
        frame.readback.unmap();
        Ok(pixels)
    }

    /// Builds a depth-tested pipeline and renders an indexed triangle mesh
    /// with one uniform block (e.g.
    /// [`Transforms::to_bytes`](super::Transforms::to_bytes), or lightc's
    /// `Compiled::uniform_bytes`): the call a previewer wants. Both faces
    /// are drawn; the nearest fragment wins ([`Depth::Test`]).
    pub fn render_triangles(
        &self,
        shaders: &Shaders,
        vertices: &[Vertex],
        indices: &[u32],
        uniforms: &[u8],
        size: Size,
    ) -> Result<Vec<[f32; 4]>, RuntimeError> {
        let pipeline = self.pipeline_with(shaders, Topology::Triangles, Depth::Test)?;
        let draw = Draw {
            uniforms: uniforms.to_vec(),
            range: 0..indices.len() as u32,
        };
        self.render(&pipeline, size, vertices, Some(indices), &[draw])
    }

    /// [`Gpu::render_triangles`] with textures: a depth-tested textured
    /// pipeline, one [`Surface`] per vertex.
    #[expect(
        clippy::too_many_arguments,
        reason = "render_triangles' input and the two texture inputs"
    )]
    pub fn render_textured_triangles(
        &self,
        shaders: &Shaders,
        vertices: &[Vertex],
        surfaces: &[Surface],
        indices: &[u32],
        uniforms: &[u8],
        textures: &TextureSet,
        size: Size,
    ) -> Result<Vec<[f32; 4]>, RuntimeError> {
        let pipeline =
            self.textured_pipeline_for(shaders, Topology::Triangles, Depth::Test, textures)?;
        let draw = Draw {
            uniforms: uniforms.to_vec(),
            range: 0..indices.len() as u32,
        };
        let frame = self.textured_frame(
            &pipeline,
            size,
            vertices,
            surfaces,
            Some(indices),
            &[draw],
            Some(textures),
        )?;
        self.draw(&frame, 1)?;
        self.read(&frame)
    }

    fn buffer(&self, label: &str, bytes: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
        use wgpu::util::DeviceExt;
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytes,
                usage,
            })
    }
}
