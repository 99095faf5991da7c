//! Texture upload: each [`Texture`] checked, uploaded as
//! [`TEXTURE_FORMAT`] with one level, and given a nearest, repeating
//! sampler, for the frame to bind in the textures' group.

use super::{Gpu, RuntimeError, TEXTURE_FORMAT, Texture};

/// The uploaded textures: the sampler, and each texture's binding and view.
pub(super) struct Uploaded {
    pub sampler: wgpu::Sampler,
    pub views: Vec<(u32, wgpu::TextureView)>,
}

impl Gpu {
    /// Uploads the textures and makes a nearest, repeating sampler.
    pub(super) fn upload_textures(&self, textures: &[Texture]) -> Result<Uploaded, RuntimeError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let sampler = self.device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("nearest, repeat"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            address_mode_w: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Nearest,
            min_filter: wgpu::FilterMode::Nearest,
            mipmap_filter: wgpu::MipmapFilterMode::Nearest,
            ..Default::default()
        });
        let mut views = Vec::with_capacity(textures.len());
        for t in textures {
            check_texture(t)?;
            views.push((t.binding, self.upload(t)));
        }
        self.check("uploading the textures", pollster::block_on(scope.pop()))?;
        Ok(Uploaded { sampler, views })
    }

    /// Uploads one checked texture and returns its view: 2D, or a cube
    /// for 6 layers.
    fn upload(&self, t: &Texture) -> wgpu::TextureView {
        use wgpu::util::DeviceExt;
        let bytes: Vec<u8> = t
            .texels
            .iter()
            .flatten()
            .flat_map(|x| x.to_le_bytes())
            .collect();
        let texture = self.device.create_texture_with_data(
            &self.queue,
            &wgpu::TextureDescriptor {
                label: Some("lightc texture"),
                size: wgpu::Extent3d {
                    width: t.width,
                    height: t.height,
                    depth_or_array_layers: t.layers,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: TEXTURE_FORMAT,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            &bytes,
        );
        let dimension = if t.layers == 6 {
            wgpu::TextureViewDimension::Cube
        } else {
            wgpu::TextureViewDimension::D2
        };
        texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(dimension),
            ..Default::default()
        })
    }
}

/// A texture must have texels, one layer or 6 square faces, and exactly
/// `width · height · layers` texels.
fn check_texture(t: &Texture) -> Result<(), RuntimeError> {
    let cube = t.layers == 6;
    if t.width == 0
        || t.height == 0
        || !(t.layers == 1 || (cube && t.width == t.height))
        || t.texels.len() != (t.width * t.height * t.layers) as usize
    {
        return Err(RuntimeError::Mismatch(format!(
            "texture at binding {} has {} texels for {} × {} × {} layers (1, or 6 square faces)",
            t.binding,
            t.texels.len(),
            t.width,
            t.height,
            t.layers
        )));
    }
    Ok(())
}
