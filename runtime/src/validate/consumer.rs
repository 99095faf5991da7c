//! A [`Plan`] as the consumers with no wgpu in front of them draw it: a GL
//! or GLES context over EGL (`crate::gl`) and WebGL2 in headless Chromium
//! (`crate::webgl`). Both run the GLSL a user gets and draw the same
//! [`Job`]; this file says what a job is and holds its pixels to the plan.
//!
//! ```text
//!  Plan ─Plan::job(target)─▶ Job: Programs (the user's GLSL) + textures + Passes ─gl / webgl─▶ pixels ─Plan::check_job─▶ Report
//! ```
//!
//! Each render of the plan is drawn once as the wgpu targets draw it,
//! culling off, and each triangle render once more with back-face culling
//! on (counter-clockwise front faces, GL's default): its front triangles
//! must be drawn and held to their bounds again, its back ones not drawn
//! at all. A y-mirrored picture, or one whose winding is reversed, cannot
//! pass: the triangles land on other pixels (their shapes are not
//! symmetric in y), two-sided scenes light back faces with the front
//! material, and culling removes the wrong triangles.
//!
//! Every pass also tests depth, to pin GL's clip-space depth (−w to w):
//! the plan puts every vertex at `z/w = ½` in WebGPU's clip space, which
//! lightc's GL-convention GLSL writes as `2z − w = 0`, window depth ½ in
//! GL's default depth range. The first pass clears depth to
//! `½ + DEPTH_MARGIN` with a `LESS` test, the culling pass to
//! `½ − DEPTH_MARGIN` with `GREATER`: a shader that left WebGPU's depth
//! (window depth ¾) or remapped it twice (¼) draws nothing.

use super::plan::{Probe, Render};
use super::report::Report;
use super::run::describe;
use super::{Plan, Target, ValidateError};
use crate::{GlSampling, Topology};
use lightc::texture::{Format, Image};
use lightc::{Compiled, EmitError, GlslOptions, Stage};

/// The sampler precision a consumer's bounds assume: GL's rules (an sRGB
/// texel may be decoded after filtering, GL 4.6 §8.24) with Vulkan's least
/// precision, since GL states no sub-texel or mipmap precision to query.
pub const CONSUMER_LIMITS: lightc::interp::bounds::Limits = lightc::interp::bounds::Limits {
    srgb_after_filter: true,
    ..lightc::interp::bounds::Limits::VULKAN_MINIMUM
};

/// How far from window depth ½ each pass's depth test lets a fragment be.
pub const DEPTH_MARGIN: f32 = 1.0 / 16.0;

/// A pass's depth test: the depth buffer's clear value and the comparison.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DepthTest {
    /// `LESS` against a buffer cleared to this value.
    Less(f32),
    /// `GREATER` against a buffer cleared to this value.
    Greater(f32),
}

/// Which of a job's two programs a pass draws with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProgramKind {
    /// The program for point lists.
    Points,
    /// The program for triangles.
    Triangles,
}

/// One vertex and one fragment stage, as GLSL text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GlslPair {
    /// The vertex stage.
    pub vertex: String,
    /// The fragment stage.
    pub fragment: String,
}

/// The programs a job draws with. Triangles use the GLSL a user gets,
/// byte for byte. Points use it too on desktop GL, whose point size is
/// `glPointSize`'s 1 unless `GL_PROGRAM_POINT_SIZE` is on; GLES and
/// WebGL2 leave a point's size undefined unless the shader writes it, so
/// there the points' program is the same GLSL with `gl_PointSize = 1`
/// ([`GlslOptions::point_size`]), one line more.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Programs {
    /// The GLSL version both programs are written in.
    pub version: lightc::GlslVersion,
    /// For point lists.
    pub points: GlslPair,
    /// For triangles.
    pub triangles: GlslPair,
}

impl Programs {
    /// A consumer target's programs from the compiled scene's GLSL (its
    /// compile options' [`GlslOptions`]).
    pub fn new(compiled: &Compiled, target: Target) -> Result<Programs, ValidateError> {
        let version = match target {
            Target::Gl330 | Target::Gles300 | Target::WebGl2 => {
                target.glsl_version().expect("a GLSL target")
            }
            Target::Wgsl | Target::SpirV | Target::Glsl => {
                return Err(ValidateError::Setup(format!(
                    "{} runs in the wgpu harness, not as a GL-family consumer",
                    target.name()
                )));
            }
        };
        let pair = |options: GlslOptions| -> Result<GlslPair, EmitError> {
            Ok(GlslPair {
                vertex: compiled.glsl_with(version, Stage::Vertex, options)?,
                fragment: compiled.glsl_with(version, Stage::Fragment, options)?,
            })
        };
        let user = compiled.options().glsl;
        let triangles = pair(user)?;
        let points = match target {
            Target::Gl330 => triangles.clone(),
            _ => pair(GlslOptions {
                point_size: true,
                ..user
            })?,
        };
        Ok(Programs {
            version,
            points,
            triangles,
        })
    }

    /// The program a kind of pass draws with.
    pub fn get(&self, kind: ProgramKind) -> &GlslPair {
        match kind {
            ProgramKind::Points => &self.points,
            ProgramKind::Triangles => &self.triangles,
        }
    }
}

/// One pass: a render of the plan, with back-face culling or not, and its
/// depth test.
#[derive(Clone, Copy, Debug)]
pub struct Pass<'a> {
    /// The render's index in [`Plan::renders`].
    pub index: usize,
    /// The render: topology, size, vertices and draws.
    pub render: &'a Render,
    /// Cull back faces (counter-clockwise front faces).
    pub cull_back: bool,
    /// The depth test.
    pub depth: DepthTest,
}

impl Pass<'_> {
    /// The program the pass draws with.
    pub fn program(&self) -> ProgramKind {
        match self.render.topology() {
            Topology::Points => ProgramKind::Points,
            Topology::Triangles => ProgramKind::Triangles,
        }
    }
}

/// Everything a consumer draws for one plan: the programs, the textures
/// (bound to texture units in binding order, `docs/abi.md`) and the passes.
/// Its pixels come back one `Vec` per pass, row by row from the top, as
/// the wgpu harness returns them (a GL runner reverses `glReadPixels`'
/// bottom-up rows).
#[derive(Clone, Debug)]
pub struct Job<'a> {
    /// The consumer.
    pub target: Target,
    /// The programs.
    pub programs: Programs,
    /// The textures, in binding order.
    pub textures: Vec<Texture>,
    /// The vertex attributes' locations, under the scene's ABI.
    pub locations: Locations,
    /// The passes, in drawing order.
    pub passes: Vec<Pass<'a>>,
}

/// The vertex attributes' locations a consumer binds its buffers at (the
/// scene's ABI; the GLSL carries them as `layout(location = N)`). The
/// buffers hold `f32`s whatever the ABI's formats: a value of an `f16`
/// format was rounded to `f16` when planned, so it reaches the shader the
/// same, and a wider format's extra components (GL fills them from
/// `(0, 0, 0, 1)`) are not read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Locations {
    /// The position's.
    pub position: u32,
    /// The normal's.
    pub normal: u32,
    /// The texture coordinate's.
    pub texcoord: u32,
    /// The tangent's.
    pub tangent: u32,
}

impl Locations {
    /// The ABI's locations.
    pub fn of(abi: &lightc::abi::Abi) -> Locations {
        let a = &abi.attributes;
        Locations {
            position: a.position.location,
            normal: a.normal.location,
            texcoord: a.texcoord.location,
            tangent: a.tangent.location,
        }
    }
}

/// A texture as a GL consumer uploads it (`docs/abi.md`): the
/// `glTexImage2D` arguments of every level of every layer, and the
/// sampling parameters of its map's declaration.
#[derive(Clone, Debug)]
pub struct Texture {
    /// Its bind group, the ABI's textures group (the GLSL sampler's name,
    /// `lightc::abi::glsl_texture_names`).
    pub group: u32,
    /// Its binding (the GLSL sampler's name, `lightc::abi::glsl_texture_names`).
    pub binding: u32,
    /// A cube map (6 layers, `GL_TEXTURE_CUBE_MAP_POSITIVE_X` + layer).
    pub cube: bool,
    /// The sized internal format (`GL_SRGB8_ALPHA8`, `GL_RGBA8`, …).
    pub internal_format: u32,
    /// The texels' component type (`GL_UNSIGNED_BYTE`, …); always `GL_RGBA`.
    pub component: u32,
    /// The levels from level 0.
    pub levels: Vec<TextureLevel>,
    /// The sampler state.
    pub sampling: GlSampling,
}

/// One mip level of a [`Texture`].
#[derive(Clone, Debug)]
pub struct TextureLevel {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Each layer's texels, row 0 first, tightly packed, little-endian.
    pub layers: Vec<Vec<u8>>,
}

impl Texture {
    /// A texture set in texture-unit order (binding order), for `target`.
    fn all(
        set: &crate::TextureSet,
        group: u32,
        target: Target,
    ) -> Result<Vec<Texture>, ValidateError> {
        set.textures
            .iter()
            .map(|t| {
                let sampler = set.sampler_of(t).ok_or_else(|| {
                    ValidateError::Setup(format!(
                        "texture {} names sampler {}, which is not in the set",
                        t.binding, t.sampler_binding
                    ))
                })?;
                Texture::new(
                    group,
                    t.binding,
                    &set.images[t.image],
                    t.cube,
                    sampler,
                    target,
                )
            })
            .collect()
    }

    fn new(
        group: u32,
        binding: u32,
        image: &Image,
        cube: bool,
        sampler: &lightc::ir::Sampler,
        target: Target,
    ) -> Result<Texture, ValidateError> {
        let (internal_format, component) = match image.format() {
            Format::Rgba8Unorm => (glow::RGBA8, glow::UNSIGNED_BYTE),
            Format::Rgba8UnormSrgb => (glow::SRGB8_ALPHA8, glow::UNSIGNED_BYTE),
            Format::Rgba16Unorm if target == Target::Gl330 => (glow::RGBA16, glow::UNSIGNED_SHORT),
            Format::Rgba16Unorm => {
                return Err(ValidateError::Consumer {
                    target: target.name(),
                    message: "a 16-bit linear map (`Rgba16Unorm`) needs `GL_RGBA16`, which \
                              GLES 3.0 and WebGL2 have only with `EXT_texture_norm16`"
                        .into(),
                });
            }
            Format::Rgba16Float => (glow::RGBA16F, glow::HALF_FLOAT),
            Format::Rgba32Float => (glow::RGBA32F, glow::FLOAT),
        };
        // `Image::bytes` is layer-major, each layer's levels from level 0.
        let bytes = image.bytes();
        let texel = image.format().texel_bytes() as usize;
        let mut levels: Vec<TextureLevel> = (0..image.level_count())
            .map(|level| {
                let [width, height] = image.level_size(level);
                TextureLevel {
                    width,
                    height,
                    layers: Vec::with_capacity(image.layers() as usize),
                }
            })
            .collect();
        let mut at = 0;
        for _ in 0..image.layers() {
            for level in &mut levels {
                let len = (level.width * level.height) as usize * texel;
                level.layers.push(bytes[at..at + len].to_vec());
                at += len;
            }
        }
        Ok(Texture {
            group,
            binding,
            cube,
            internal_format,
            component,
            levels,
            sampling: GlSampling::of(sampler, cube),
        })
    }
}

impl Plan {
    /// The job a consumer target draws for this plan.
    ///
    /// The consumers honour the scene's ABI (attribute locations, the
    /// textures' group and bindings, the names) except transforms from a
    /// struct of the application's: they bind one uniform buffer to every
    /// block, which only lightc's one block can take.
    pub fn job(&self, compiled: &Compiled, target: Target) -> Result<Job<'_>, ValidateError> {
        if compiled.abi().user_transforms().is_some() {
            return Err(ValidateError::Setup(format!(
                "{}: the consumers bind one uniform buffer to every block, so they cannot \
                 draw a scene whose ABI takes the transforms from a struct of the \
                 application's (`abi.transforms: User(...)`); validate it on the wgpu \
                 targets (wgsl, spirv, glsl), which bind each block at its slot",
                target.name()
            )));
        }
        let mut passes = Vec::new();
        for (index, render) in self.renders.iter().enumerate() {
            passes.push(Pass {
                index,
                render,
                cull_back: false,
                depth: DepthTest::Less(0.5 + DEPTH_MARGIN),
            });
            if render.topology == Topology::Triangles {
                passes.push(Pass {
                    index,
                    render,
                    cull_back: true,
                    depth: DepthTest::Greater(0.5 - DEPTH_MARGIN),
                });
            }
        }
        Ok(Job {
            target,
            programs: Programs::new(compiled, target)?,
            textures: Texture::all(
                &crate::TextureSet::of_program(compiled.program(), self.textures.clone()),
                compiled.abi().textures.group,
                target,
            )?,
            locations: Locations::of(compiled.abi()),
            passes,
        })
    }

    /// Holds a job's pixels (one `Vec` per pass) to the plan.
    pub fn check_job(&self, compiled: &Compiled, job: &Job, pixels: &[Vec<[f32; 4]>]) -> Report {
        let mut report = Report::new(job.target, compiled.scene().shading);
        for (pass, pixels) in job.passes.iter().zip(pixels) {
            if pixels.len() != (pass.render.size.width * pass.render.size.height) as usize {
                report.missing(format!(
                    "render {}: {} pixels read back for a {}×{} target",
                    pass.index,
                    pixels.len(),
                    pass.render.size.width,
                    pass.render.size.height
                ));
                continue;
            }
            if pass.cull_back {
                self.check_culled(pass.render, pixels, &mut report);
            } else {
                self.check(pass.render, pixels, &mut report);
            }
        }
        if pixels.len() != job.passes.len() {
            report.missing(format!(
                "{} passes read back for {} drawn",
                pixels.len(),
                job.passes.len()
            ));
        }
        report
    }

    /// Holds a culling pass's pixels to the plan: front faces as
    /// [`Plan::check`] does, and no pixel of a back face drawn.
    fn check_culled(&self, render: &Render, pixels: &[[f32; 4]], report: &mut Report) {
        let front = Render {
            expected: render
                .expected
                .iter()
                .filter(|e| matches!(e.probe, Probe::Fragment { front: true, .. }))
                .cloned()
                .collect(),
            ..render.clone()
        };
        for e in &render.expected {
            if let Probe::Fragment { front: false, .. } = e.probe {
                if pixels[e.pixel] == crate::CLEAR {
                    report.culled += 1;
                } else {
                    report
                        .not_culled
                        .push(describe(&e.probe, &self.samples, e.uniforms));
                }
            }
        }
        // Back faces' pixels are not expected in `front`, so `check` would
        // count them again as drawn off their pixel; they are reported above.
        let mut masked = pixels.to_vec();
        for e in &render.expected {
            if let Probe::Fragment { front: false, .. } = e.probe {
                masked[e.pixel] = crate::CLEAR;
            }
        }
        self.check(&front, &masked, report);
    }
}

/// `glReadPixels`' RGBA f32 rows (little-endian bytes), bottom row first
/// (GL's window origin is its lower left), as pixels from the top row
/// down: the plan's order, and the wgpu harness's.
pub fn from_gl_rows(bytes: &[u8], size: crate::Size) -> Vec<[f32; 4]> {
    let (width, height) = (size.width as usize, size.height as usize);
    let mut pixels = Vec::with_capacity(width * height);
    for y in (0..height).rev() {
        for x in 0..width {
            let at = 16 * (y * width + x);
            let c = |i: usize| match bytes.get(at + 4 * i..at + 4 * i + 4) {
                Some(b) => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
                None => f32::NAN,
            };
            pixels.push([c(0), c(1), c(2), c(3)]);
        }
    }
    pixels
}
