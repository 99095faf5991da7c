//! The GL calls: a job's programs and textures, then each pass drawn into
//! an `RGBA32F` framebuffer object and read back with `glReadPixels`.

#![expect(
    unsafe_code,
    reason = "every glow call is an unsafe GL FFI call on the current context"
)]

use glow::HasContext;

use super::{Api, Context, GlError};
use crate::validate::consumer::{DepthTest, GlslPair, Job, Pass, ProgramKind, from_gl_rows};
use crate::validate::consumer::{Locations, Texture};
use crate::{CLEAR, Size, TRANSFORMS_BINDING, Topology};

/// One vertex buffer's bytes and its two attributes: location, component
/// count and byte offset.
type AttributeBuffer<'a> = (&'a [u8], [(u32, i32, i32); 2]);

/// The GL objects one job owns, deleted when it is done.
#[derive(Default)]
struct Objects {
    programs: Vec<glow::Program>,
    shaders: Vec<glow::Shader>,
    buffers: Vec<glow::Buffer>,
    textures: Vec<glow::Texture>,
    arrays: Vec<glow::VertexArray>,
    framebuffers: Vec<glow::Framebuffer>,
    renderbuffers: Vec<glow::Renderbuffer>,
}

impl Context {
    /// The version, renderer and extensions of the current context.
    pub(super) fn describe(&self) -> (String, Vec<String>) {
        let gl = &self.gl;
        // SAFETY: the context is current (`Context::new` made it so).
        unsafe {
            let version = gl.get_parameter_string(glow::VERSION);
            let renderer = gl.get_parameter_string(glow::RENDERER);
            let mut extensions: Vec<String> = gl.supported_extensions().iter().cloned().collect();
            extensions.sort();
            (format!("{version} on {renderer}"), extensions)
        }
    }

    /// Draws a job, then deletes every object it made, whatever happened.
    pub(super) fn draw_job(&self, job: &Job) -> Result<Vec<Vec<[f32; 4]>>, GlError> {
        let mut objects = Objects::default();
        let result = self.draw_with(job, &mut objects);
        self.delete(objects);
        result
    }

    fn draw_with(&self, job: &Job, objects: &mut Objects) -> Result<Vec<Vec<[f32; 4]>>, GlError> {
        let points = self.program(&job.programs.points, &job.textures, objects)?;
        let triangles = if job.programs.points == job.programs.triangles {
            points
        } else {
            self.program(&job.programs.triangles, &job.textures, objects)?
        };
        self.textures(&job.textures, objects)?;
        let mut out = Vec::with_capacity(job.passes.len());
        for pass in &job.passes {
            let program = match pass.program() {
                ProgramKind::Points => points,
                ProgramKind::Triangles => triangles,
            };
            out.push(self.pass(
                program,
                pass,
                !job.textures.is_empty(),
                job.locations,
                objects,
            )?);
        }
        Ok(out)
    }

    fn check(&self, doing: &'static str) -> Result<(), GlError> {
        // SAFETY: the context is current.
        let code = unsafe { self.gl.get_error() };
        if code == glow::NO_ERROR {
            Ok(())
        } else {
            Err(GlError::Call {
                api: self.api.name(),
                doing,
                code,
            })
        }
    }

    /// Compiles and links one program, binds every uniform block to the
    /// ABI's binding and each texture's sampler to its unit.
    fn program(
        &self,
        pair: &GlslPair,
        textures: &[Texture],
        objects: &mut Objects,
    ) -> Result<glow::Program, GlError> {
        let gl = &self.gl;
        let api = self.api.name();
        // SAFETY: the context is current; every object is created here and
        // recorded in `objects` for deletion.
        unsafe {
            let program = gl.create_program().map_err(GlError::Mismatch)?;
            objects.programs.push(program);
            for (kind, stage, source) in [
                (glow::VERTEX_SHADER, "vertex stage", &pair.vertex),
                (glow::FRAGMENT_SHADER, "fragment stage", &pair.fragment),
            ] {
                let shader = gl.create_shader(kind).map_err(GlError::Mismatch)?;
                objects.shaders.push(shader);
                gl.shader_source(shader, source);
                gl.compile_shader(shader);
                if !gl.get_shader_compile_status(shader) {
                    return Err(GlError::Compile {
                        api,
                        stage,
                        what: "does not compile",
                        log: gl.get_shader_info_log(shader),
                    });
                }
                gl.attach_shader(program, shader);
            }
            gl.link_program(program);
            if !gl.get_program_link_status(program) {
                return Err(GlError::Compile {
                    api,
                    stage: "program",
                    what: "does not link",
                    log: gl.get_program_info_log(program),
                });
            }
            let blocks = gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORM_BLOCKS);
            for block in 0..blocks.max(0) as u32 {
                gl.uniform_block_binding(program, block, TRANSFORMS_BINDING);
            }
            gl.use_program(Some(program));
            for (unit, texture) in textures.iter().enumerate() {
                for name in lightc::abi::glsl_texture_names(texture.group, texture.binding) {
                    if let Some(location) = gl.get_uniform_location(program, &name) {
                        gl.uniform_1_i32(Some(&location), unit as i32);
                    }
                }
            }
            self.check("linking the program and binding its uniforms")?;
            Ok(program)
        }
    }

    /// Uploads the textures, every level in its sized internal format, with
    /// their maps' sampling parameters; texture unit `k` holds the `k`th
    /// in binding order.
    fn textures(&self, textures: &[Texture], objects: &mut Objects) -> Result<(), GlError> {
        let gl = &self.gl;
        // SAFETY: the context is current; each upload's slice holds one
        // layer of one level, `width × height` texels of the internal
        // format's size, tightly packed (`UNPACK_ALIGNMENT` 1).
        unsafe {
            gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
            for (unit, texture) in textures.iter().enumerate() {
                let name = gl.create_texture().map_err(GlError::Mismatch)?;
                objects.textures.push(name);
                gl.active_texture(glow::TEXTURE0 + unit as u32);
                let target = if texture.cube {
                    glow::TEXTURE_CUBE_MAP
                } else {
                    glow::TEXTURE_2D
                };
                gl.bind_texture(target, Some(name));
                for (level, data) in texture.levels.iter().enumerate() {
                    for (layer, bytes) in data.layers.iter().enumerate() {
                        let at = if texture.cube {
                            glow::TEXTURE_CUBE_MAP_POSITIVE_X + layer as u32
                        } else {
                            glow::TEXTURE_2D
                        };
                        gl.tex_image_2d(
                            at,
                            level as i32,
                            texture.internal_format as i32,
                            data.width as i32,
                            data.height as i32,
                            0,
                            glow::RGBA,
                            texture.component,
                            glow::PixelUnpackData::Slice(Some(bytes)),
                        );
                    }
                }
                for (parameter, value) in texture.sampling.parameters() {
                    gl.tex_parameter_i32(target, parameter, value);
                }
                let last = texture.levels.len().saturating_sub(1) as i32;
                gl.tex_parameter_i32(target, glow::TEXTURE_BASE_LEVEL, 0);
                gl.tex_parameter_i32(target, glow::TEXTURE_MAX_LEVEL, last);
                gl.tex_parameter_f32(target, glow::TEXTURE_MIN_LOD, 0.0);
                gl.tex_parameter_f32(target, glow::TEXTURE_MAX_LOD, texture.sampling.max_lod);
            }
            if self.api == Api::Gl33 {
                // GLES 3.0 always samples cube maps seamlessly, as Vulkan does.
                gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
            }
            self.check("uploading the textures")
        }
    }

    /// Draws one pass into a fresh `RGBA32F` target with a depth buffer and
    /// reads it back, top row first.
    fn pass(
        &self,
        program: glow::Program,
        pass: &Pass,
        textured: bool,
        locations: Locations,
        objects: &mut Objects,
    ) -> Result<Vec<[f32; 4]>, GlError> {
        let render = pass.render;
        let size = render.size();
        if textured == render.surfaces().is_empty() {
            return Err(GlError::Mismatch(
                "a textured job needs one surface per vertex, an untextured one none".into(),
            ));
        }
        self.target(size, objects)?;
        self.vertex_arrays(render.vertices(), render.surfaces(), locations, objects)?;
        let gl = &self.gl;
        // SAFETY: the context is current, its framebuffer, vertex array and
        // program are bound above; every range names uploaded bytes.
        unsafe {
            gl.use_program(Some(program));
            gl.viewport(0, 0, size.width as i32, size.height as i32);
            gl.disable(glow::BLEND);
            gl.disable(glow::SCISSOR_TEST);
            if self.api == Api::Gl33 {
                // The point size is `glPointSize`'s, not the shader's: 1,
                // a fresh context's, which nothing here changes.
                gl.disable(glow::PROGRAM_POINT_SIZE);
            }
            if pass.cull_back {
                gl.enable(glow::CULL_FACE);
                gl.cull_face(glow::BACK);
                gl.front_face(glow::CCW);
            } else {
                gl.disable(glow::CULL_FACE);
            }
            let (function, clear) = match pass.depth {
                DepthTest::Less(d) => (glow::LESS, d),
                DepthTest::Greater(d) => (glow::GREATER, d),
            };
            gl.enable(glow::DEPTH_TEST);
            gl.depth_mask(true);
            gl.depth_func(function);
            gl.clear_buffer_f32_slice(glow::COLOR, 0, &CLEAR);
            gl.clear_buffer_f32_slice(glow::DEPTH, 0, &[clear]);
            self.check("clearing the target")?;
            self.uniform_draws(pass, objects)?;
            let mut bytes = vec![0u8; (size.width * size.height * 16) as usize];
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 4);
            gl.read_pixels(
                0,
                0,
                size.width as i32,
                size.height as i32,
                glow::RGBA,
                glow::FLOAT,
                glow::PixelPackData::Slice(Some(&mut bytes)),
            );
            self.check("reading the target back")?;
            Ok(from_gl_rows(&bytes, size))
        }
    }

    /// Uploads every draw's uniform block into one buffer, each at a
    /// multiple of the offset alignment, and draws each with its range.
    fn uniform_draws(&self, pass: &Pass, objects: &mut Objects) -> Result<(), GlError> {
        let gl = &self.gl;
        let draws = pass.render.draws();
        let block = draws.first().map_or(0, |d| d.uniforms.len());
        if draws.iter().any(|d| d.uniforms.len() != block) {
            return Err(GlError::Mismatch(
                "every draw of a pass needs a uniform block of the same size".into(),
            ));
        }
        let mode = match pass.render.topology() {
            Topology::Points => glow::POINTS,
            Topology::Triangles => glow::TRIANGLES,
        };
        // SAFETY: the context is current; each bound range lies inside the
        // buffer just uploaded.
        unsafe {
            let alignment = gl
                .get_parameter_i32(glow::UNIFORM_BUFFER_OFFSET_ALIGNMENT)
                .max(1) as usize;
            let stride = block.div_ceil(alignment) * alignment;
            let mut bytes = vec![0u8; stride * draws.len().max(1)];
            for (i, draw) in draws.iter().enumerate() {
                bytes[i * stride..i * stride + block].copy_from_slice(&draw.uniforms);
            }
            let buffer = gl.create_buffer().map_err(GlError::Mismatch)?;
            objects.buffers.push(buffer);
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(buffer));
            gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, &bytes, glow::STATIC_DRAW);
            for (i, draw) in draws.iter().enumerate() {
                if draw.range.is_empty() {
                    continue;
                }
                gl.bind_buffer_range(
                    glow::UNIFORM_BUFFER,
                    TRANSFORMS_BINDING,
                    Some(buffer),
                    (i * stride) as i32,
                    block as i32,
                );
                gl.draw_arrays(
                    mode,
                    draw.range.start as i32,
                    (draw.range.end - draw.range.start) as i32,
                );
            }
            self.check("drawing")
        }
    }

    /// A framebuffer object of `size` with an `RGBA32F` colour and a
    /// 24-bit depth renderbuffer, bound for drawing and reading.
    fn target(&self, size: Size, objects: &mut Objects) -> Result<(), GlError> {
        let gl = &self.gl;
        // SAFETY: the context is current; the objects are recorded for deletion.
        unsafe {
            let framebuffer = gl.create_framebuffer().map_err(GlError::Mismatch)?;
            objects.framebuffers.push(framebuffer);
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(framebuffer));
            for (format, attachment) in [
                (glow::RGBA32F, glow::COLOR_ATTACHMENT0),
                (glow::DEPTH_COMPONENT24, glow::DEPTH_ATTACHMENT),
            ] {
                let renderbuffer = gl.create_renderbuffer().map_err(GlError::Mismatch)?;
                objects.renderbuffers.push(renderbuffer);
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(renderbuffer));
                gl.renderbuffer_storage(
                    glow::RENDERBUFFER,
                    format,
                    size.width as i32,
                    size.height as i32,
                );
                gl.framebuffer_renderbuffer(
                    glow::FRAMEBUFFER,
                    attachment,
                    glow::RENDERBUFFER,
                    Some(renderbuffer),
                );
            }
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            if status != glow::FRAMEBUFFER_COMPLETE {
                return Err(self.unsupported(&format!(
                    "a complete RGBA32F + DEPTH_COMPONENT24 framebuffer (status 0x{status:04x})"
                )));
            }
            gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            gl.read_buffer(glow::COLOR_ATTACHMENT0);
            self.check("creating the framebuffer")
        }
    }

    /// A vertex array with the vertices (position and normal) and, for
    /// textured programs, the surfaces (texture coordinate and tangent),
    /// each with a 24-byte stride, at the ABI's `locations` (0 to 3 by
    /// default).
    fn vertex_arrays(
        &self,
        vertices: &[crate::Vertex],
        surfaces: &[crate::Surface],
        locations: Locations,
        objects: &mut Objects,
    ) -> Result<(), GlError> {
        let gl = &self.gl;
        let vertex_bytes: Vec<u8> = vertices
            .iter()
            .flat_map(|v| v.position.iter().chain(&v.normal))
            .flat_map(|x| x.to_le_bytes())
            .collect();
        let surface_bytes: Vec<u8> = surfaces
            .iter()
            .flat_map(|s| s.texcoord.iter().chain(&s.tangent))
            .flat_map(|x| x.to_le_bytes())
            .collect();
        // SAFETY: the context is current; the attribute pointers address the
        // buffers bound just before each.
        unsafe {
            let array = gl.create_vertex_array().map_err(GlError::Mismatch)?;
            objects.arrays.push(array);
            gl.bind_vertex_array(Some(array));
            let mut buffers: Vec<AttributeBuffer> = vec![(
                &vertex_bytes,
                [(locations.position, 3, 0), (locations.normal, 3, 12)],
            )];
            if !surfaces.is_empty() {
                buffers.push((
                    &surface_bytes,
                    [(locations.texcoord, 2, 0), (locations.tangent, 4, 8)],
                ));
            }
            for (bytes, attributes) in buffers {
                let buffer = gl.create_buffer().map_err(GlError::Mismatch)?;
                objects.buffers.push(buffer);
                gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
                gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, bytes, glow::STATIC_DRAW);
                for (location, components, offset) in attributes {
                    gl.enable_vertex_attrib_array(location);
                    gl.vertex_attrib_pointer_f32(
                        location,
                        components,
                        glow::FLOAT,
                        false,
                        24,
                        offset,
                    );
                }
            }
            self.check("uploading the vertices")
        }
    }

    fn delete(&self, objects: Objects) {
        let gl = &self.gl;
        // SAFETY: the context is current; each name was created by it and
        // is deleted once.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            gl.bind_vertex_array(None);
            gl.use_program(None);
            for p in objects.programs {
                gl.delete_program(p);
            }
            for s in objects.shaders {
                gl.delete_shader(s);
            }
            for b in objects.buffers {
                gl.delete_buffer(b);
            }
            for t in objects.textures {
                gl.delete_texture(t);
            }
            for a in objects.arrays {
                gl.delete_vertex_array(a);
            }
            for f in objects.framebuffers {
                gl.delete_framebuffer(f);
            }
            for r in objects.renderbuffers {
                gl.delete_renderbuffer(r);
            }
        }
    }
}
