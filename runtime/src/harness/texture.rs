//! Texture upload: each texture of a [`TextureSet`] checked and uploaded
//! in its image's format with all its mip levels, and each sampler
//! created from its declaration, for the frame to bind in the layout's
//! textures' group.
//!
//! On the GL backend, passthrough GLSL gets no sampler objects: wgpu binds
//! GL sampler objects to texture units by reflecting its own translation
//! of WGSL, which passthrough skips, so a unit samples with its texture's
//! own parameters. The harness sets those to the sampler's state through
//! the raw GL context (the same values a GL application sets with
//! `glTexParameteri` or a sampler object), and enables
//! `GL_TEXTURE_CUBE_MAP_SEAMLESS` (core since GL 3.2), since a cube map's
//! edges are seamless in Vulkan and WebGPU.

use lightc::ir::{Address, Filter, Sampler};
use lightc::texture::{Format, Image};

use super::{Backend, Gpu, RuntimeError, TextureSet};

/// The uploaded textures: each sampler's and each texture's binding, with
/// the sampler and the view.
pub(super) struct Uploaded {
    pub samplers: Vec<(u32, wgpu::Sampler)>,
    pub views: Vec<(u32, wgpu::TextureView)>,
}

impl Gpu {
    /// Uploads the textures and creates the samplers.
    pub(super) fn upload_textures(&self, set: &TextureSet) -> Result<Uploaded, RuntimeError> {
        check_set(set)?;
        for t in &set.textures {
            self.require_format(set.images[t.image].format())?;
        }
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let samplers: Vec<(u32, wgpu::Sampler)> = set
            .samplers
            .iter()
            .map(|s| {
                (
                    s.binding,
                    self.device.create_sampler(&descriptor(&s.sampler)),
                )
            })
            .collect();
        let mut views = Vec::with_capacity(set.textures.len());
        for t in &set.textures {
            let image = &set.images[t.image];
            let (texture, view) = self.upload(image, t.cube);
            if self.backend == Backend::Gl {
                let sampler = set
                    .sampler_of(t)
                    .expect("checked: every texture's sampler is in the set");
                self.set_gl_sampling(&texture, sampler);
            }
            views.push((t.binding, view));
        }
        self.check("uploading the textures", pollster::block_on(scope.pop()))?;
        Ok(Uploaded { samplers, views })
    }

    /// The device must have the features `format` needs.
    fn require_format(&self, format: Format) -> Result<(), RuntimeError> {
        if format == Format::Rgba16Unorm
            && !self
                .device
                .features()
                .contains(wgpu::Features::TEXTURE_FORMAT_16BIT_NORM)
        {
            return Err(RuntimeError::Unsupported {
                backend: self.backend,
                adapter: self.adapter_name(),
                what: "`Features::TEXTURE_FORMAT_16BIT_NORM`, which a 16-bit linear map (`Rgba16Unorm`) needs".into(),
            });
        }
        Ok(())
    }

    /// Uploads one image, every level, and returns it and its view: 2D,
    /// or a cube for 6 layers.
    fn upload(&self, image: &Image, cube: bool) -> (wgpu::Texture, wgpu::TextureView) {
        use wgpu::util::DeviceExt;
        let [width, height] = image.size();
        let texture = self.device.create_texture_with_data(
            &self.queue,
            &wgpu::TextureDescriptor {
                label: Some("lightc texture"),
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: image.layers(),
                },
                mip_level_count: image.level_count(),
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: texture_format(image.format()),
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            &image.bytes(),
        );
        let dimension = if cube {
            wgpu::TextureViewDimension::Cube
        } else {
            wgpu::TextureViewDimension::D2
        };
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(dimension),
            ..Default::default()
        });
        (texture, view)
    }

    /// Sets a GL texture's own sampling parameters to `sampler`'s state,
    /// which is what passthrough GLSL samples it with (module docs).
    #[expect(
        unsafe_code,
        reason = "wgpu exposes the GL texture and context only through `as_hal`; the \
                  calls set texture parameters on a texture this device created, with \
                  the context made current by `lock`"
    )]
    fn set_gl_sampling(&self, texture: &wgpu::Texture, sampler: &Sampler) {
        use glow::HasContext;
        // SAFETY: the texture and device are alive for the whole call, the
        // context lock makes the context current on this thread, and the
        // parameters set are plain GL state wgpu does not track for
        // textures it samples without sampler objects.
        unsafe {
            let Some(device) = self.device.as_hal::<wgpu::hal::api::Gles>() else {
                return;
            };
            let Some(hal) = texture.as_hal::<wgpu::hal::api::Gles>() else {
                return;
            };
            let wgpu::hal::gles::TextureInner::Texture { raw, target } = hal.inner else {
                return;
            };
            let gl = device.context().lock();
            let sampling = GlSampling::of(sampler, target == glow::TEXTURE_CUBE_MAP);
            gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
            gl.bind_texture(target, Some(raw));
            for (parameter, value) in sampling.parameters() {
                gl.tex_parameter_i32(target, parameter, value);
            }
            gl.tex_parameter_f32(target, glow::TEXTURE_MIN_LOD, 0.0);
            gl.tex_parameter_f32(target, glow::TEXTURE_MAX_LOD, sampling.max_lod);
            gl.bind_texture(target, None);
        }
    }
}

/// A declaration's sampler as GL texture parameters (`docs/abi.md`, the
/// sampler table): what a GL application sets with `glTexParameteri` or
/// on a sampler object, and what lightc's own GL and WebGL2 runners set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlSampling {
    /// `GL_TEXTURE_MIN_FILTER`.
    pub min: u32,
    /// `GL_TEXTURE_MAG_FILTER`.
    pub mag: u32,
    /// `GL_TEXTURE_WRAP_S`, `_T` and `_R`.
    pub wrap: [u32; 3],
    /// `GL_TEXTURE_MAX_LOD`: 0 without mipmaps (the base level only, as
    /// wgpu's `lod_max_clamp: 0`), else past any level.
    pub max_lod: f32,
}

impl GlSampling {
    /// The parameters of `sampler`; a cube map clamps to each face's edge
    /// (its sampling is seamless, so no address mode is ever applied).
    pub fn of(sampler: &Sampler, cube: bool) -> GlSampling {
        let wrap = |a: Address| match a {
            Address::Repeat => glow::REPEAT,
            Address::ClampToEdge => glow::CLAMP_TO_EDGE,
            Address::MirroredRepeat => glow::MIRRORED_REPEAT,
        };
        let min = match (sampler.filter, sampler.mipmaps) {
            (Filter::Nearest, None) => glow::NEAREST,
            (Filter::Linear, None) => glow::LINEAR,
            (Filter::Nearest, Some(Filter::Nearest)) => glow::NEAREST_MIPMAP_NEAREST,
            (Filter::Linear, Some(Filter::Nearest)) => glow::LINEAR_MIPMAP_NEAREST,
            (Filter::Nearest, Some(Filter::Linear)) => glow::NEAREST_MIPMAP_LINEAR,
            (Filter::Linear, Some(Filter::Linear)) => glow::LINEAR_MIPMAP_LINEAR,
        };
        let mag = match sampler.filter {
            Filter::Nearest => glow::NEAREST,
            Filter::Linear => glow::LINEAR,
        };
        let wrap = if cube {
            [glow::CLAMP_TO_EDGE; 3]
        } else {
            [
                wrap(sampler.address[0]),
                wrap(sampler.address[1]),
                glow::CLAMP_TO_EDGE,
            ]
        };
        GlSampling {
            min,
            mag,
            wrap,
            max_lod: if sampler.mipmaps.is_some() {
                1000.0
            } else {
                0.0
            },
        }
    }

    /// The integer parameters, as `(pname, value)` for `glTexParameteri`.
    pub fn parameters(&self) -> [(u32, i32); 5] {
        [
            (glow::TEXTURE_MIN_FILTER, self.min as i32),
            (glow::TEXTURE_MAG_FILTER, self.mag as i32),
            (glow::TEXTURE_WRAP_S, self.wrap[0] as i32),
            (glow::TEXTURE_WRAP_T, self.wrap[1] as i32),
            (glow::TEXTURE_WRAP_R, self.wrap[2] as i32),
        ]
    }
}

/// A declaration's sampler as wgpu's descriptor: one filter for
/// magnification and minification, the mip filter, the level of detail
/// clamped to `[0, 0]` without mipmaps.
pub fn descriptor(sampler: &Sampler) -> wgpu::SamplerDescriptor<'static> {
    let filter = |f: Filter| match f {
        Filter::Nearest => wgpu::FilterMode::Nearest,
        Filter::Linear => wgpu::FilterMode::Linear,
    };
    let address = |a: Address| match a {
        Address::Repeat => wgpu::AddressMode::Repeat,
        Address::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        Address::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    };
    wgpu::SamplerDescriptor {
        label: Some("lightc sampler"),
        address_mode_u: address(sampler.address[0]),
        address_mode_v: address(sampler.address[1]),
        address_mode_w: wgpu::AddressMode::ClampToEdge,
        mag_filter: filter(sampler.filter),
        min_filter: filter(sampler.filter),
        mipmap_filter: match sampler.mipmaps.unwrap_or(Filter::Nearest) {
            Filter::Nearest => wgpu::MipmapFilterMode::Nearest,
            Filter::Linear => wgpu::MipmapFilterMode::Linear,
        },
        lod_min_clamp: 0.0,
        lod_max_clamp: if sampler.mipmaps.is_some() { 32.0 } else { 0.0 },
        ..Default::default()
    }
}

/// The wgpu format of an image's texels.
pub fn texture_format(format: Format) -> wgpu::TextureFormat {
    match format {
        Format::Rgba8Unorm => wgpu::TextureFormat::Rgba8Unorm,
        Format::Rgba8UnormSrgb => wgpu::TextureFormat::Rgba8UnormSrgb,
        Format::Rgba16Unorm => wgpu::TextureFormat::Rgba16Unorm,
        Format::Rgba16Float => wgpu::TextureFormat::Rgba16Float,
        Format::Rgba32Float => wgpu::TextureFormat::Rgba32Float,
    }
}

/// Every texture names an image of the set and a sampler of it; a cube
/// has 6 square layers, a 2D texture one; a filtering sampler reads a
/// filterable format.
fn check_set(set: &TextureSet) -> Result<(), RuntimeError> {
    for t in &set.textures {
        let Some(image) = set.images.get(t.image) else {
            return Err(RuntimeError::Mismatch(format!(
                "texture at binding {} names image {} of {}",
                t.binding,
                t.image,
                set.images.len()
            )));
        };
        let Some(sampler) = set.sampler_of(t) else {
            return Err(RuntimeError::Mismatch(format!(
                "texture at binding {} names no sampler of the set (binding {})",
                t.binding, t.sampler_binding
            )));
        };
        let [w, h] = image.size();
        let layers_ok = if t.cube {
            image.layers() == 6 && w == h
        } else {
            image.layers() == 1
        };
        if !layers_ok {
            return Err(RuntimeError::Mismatch(format!(
                "texture at binding {} is {w} × {h} × {} layers; a {} needs {}",
                t.binding,
                image.layers(),
                if t.cube { "cube" } else { "2D texture" },
                if t.cube { "6 square layers" } else { "1 layer" }
            )));
        }
        if sampler.filters() && !image.format().filterable() {
            return Err(RuntimeError::Mismatch(format!(
                "texture at binding {} is {}, which its filtering sampler cannot read",
                t.binding,
                image.format().name()
            )));
        }
    }
    Ok(())
}
