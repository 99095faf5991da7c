//! The texture maps: their declaration (each map's texture and sampler
//! bindings), the diffuse and specular maps' modulation of the material,
//! and normal and bump mapping in the tangent frame.
//!
//! Every map is sampled with `textureSample` at its coordinate, under its
//! declaration's sampler: nothing here depends on a texture's size, so the
//! shaders sample whatever texture the application binds. The bump map's
//! neighbours are one level-0 texel away, and the texel size comes from the
//! bound texture itself (`textureDimensions`, [`Expr::TextureSize`]).

use super::guarded::{cross, normalize};
use super::{Lighting, MaterialTerms, Term};
use crate::ir::{self, Binary, Expr, Handle, Input, Unary};
use crate::opt::Builder;
use crate::spec::{self, Scene, Slot};

/// A declaration's sampler in the IR's terms.
pub(super) fn ir_sampler(sampling: &spec::Sampling) -> ir::Sampler {
    let filter = |f: spec::Filter| match f {
        spec::Filter::Nearest => ir::Filter::Nearest,
        spec::Filter::Linear => ir::Filter::Linear,
    };
    let address = |a: spec::Address| match a {
        spec::Address::Repeat => ir::Address::Repeat,
        spec::Address::ClampToEdge => ir::Address::ClampToEdge,
        spec::Address::MirroredRepeat => ir::Address::MirroredRepeat,
    };
    ir::Sampler {
        filter: filter(sampling.filter),
        mipmaps: match sampling.mipmaps {
            spec::Mipmaps::None => None,
            spec::Mipmaps::Nearest => Some(ir::Filter::Nearest),
            spec::Mipmaps::Linear => Some(ir::Filter::Linear),
        },
        address: sampling.address.map(address),
    }
}

/// The bindings of the maps `scene` declares under its ABI
/// (`abi::texture_layout`): what the lowering declares and what the ABI
/// checks hold against the other resources.
pub(crate) fn scene_texture_layout(scene: &Scene) -> crate::abi::TextureLayout {
    use crate::abi;
    let name = |slot: Slot| match slot {
        Slot::Diffuse => abi::DIFFUSE_MAP,
        Slot::Specular => abi::SPECULAR_MAP,
        Slot::Normal => abi::NORMAL_MAP,
        Slot::Bump => abi::BUMP_MAP,
        Slot::Environment => abi::ENVIRONMENT_MAP,
    };
    let interfaces: Vec<abi::MapInterface> = scene
        .textures
        .samplings()
        .iter()
        .map(|(slot, sampling)| abi::MapInterface {
            name: name(*slot).to_owned(),
            sampler: ir_sampler(sampling),
            cube: *slot == Slot::Environment,
        })
        .collect();
    abi::texture_layout(&interfaces, &scene.abi.textures)
}

/// The texture maps a scene declares, with the bindings `abi` gives them
/// under the scene's ABI.
pub(super) fn declare_textures(b: &mut Builder, scene: &Scene) -> Maps {
    let declared = scene.textures.samplings();
    let layout = scene_texture_layout(scene);
    for sampler in layout.samplers {
        b.sampler(sampler);
    }
    let mut maps = Maps::default();
    for ((slot, _), texture) in declared.iter().zip(layout.textures) {
        let index = b.texture(texture);
        match slot {
            Slot::Diffuse => maps.diffuse = Some(index),
            Slot::Specular => maps.specular = Some(index),
            Slot::Normal => maps.normal = Some(index),
            Slot::Bump => maps.bump = Some(index),
            Slot::Environment => maps.environment = Some(index),
        }
    }
    maps
}

/// The declared texture maps: each one's index in `Program::textures`.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Maps {
    pub(super) diffuse: Option<u16>,
    pub(super) specular: Option<u16>,
    pub(super) normal: Option<u16>,
    pub(super) bump: Option<u16>,
    /// The environment cube map.
    pub(super) environment: Option<u16>,
}

impl Lighting<'_> {
    /// The material modulated by the texture maps at the fragment's
    /// texture coordinate: the diffuse map's RGB multiplies `a_cm` and
    /// `d_cm`, its alpha the material's alpha, and the specular map's RGB
    /// multiplies `s_cm`. Unchanged without maps.
    pub(super) fn textured(&mut self, m: MaterialTerms) -> MaterialTerms {
        if self.maps.diffuse.is_none() && self.maps.specular.is_none() {
            return m;
        }
        let texcoord = self.b.push(Expr::Input(Input::TexCoord));
        let coord = self.b.push(Expr::Varying(texcoord));
        // A known zero colour stays a known zero (its term is dropped).
        let modulate = |b: &mut Builder, term: Term, rgb: Handle| Term {
            h: b.mul(term.h, rgb),
            known: term.is_known_zero(3).then_some([0.0; 4]),
        };
        let mut m = m;
        if let Some(texture) = self.maps.diffuse {
            let texel = self.sample(texture, coord);
            let rgb = self.b.swizzle(texel, &[0, 1, 2]);
            let alpha = self.b.swizzle(texel, &[3]);
            m.ambient = modulate(&mut self.b, m.ambient, rgb);
            m.diffuse = modulate(&mut self.b, m.diffuse, rgb);
            m.alpha = self.b.mul(m.alpha, alpha);
        }
        if let Some(texture) = self.maps.specular {
            let texel = self.sample(texture, coord);
            let rgb = self.b.swizzle(texel, &[0, 1, 2]);
            m.specular = modulate(&mut self.b, m.specular, rgb);
        }
        m
    }

    /// The normal-mapped normal: the map's texel `c` encodes the
    /// tangent-space normal `t = 2 c.rgb − 1`, and
    /// `n′ = normalize(t.x T̂ + t.y B + t.z N̂)` with `N̂` the interpolated
    /// normal and `T̂` the interpolated eye-space tangent, each normalised,
    /// and `B = w (N̂ × T̂)` (MikkTSpace's and glTF's bitangent, `w` the
    /// tangent's sign). The tangent reaches eye space through the
    /// model-view (it lies in the surface, as positions do), so it stays
    /// perpendicular to the normal, which the normal matrix carries.
    pub(super) fn normal_mapped(&mut self, n: Handle, model_view: Handle, map: u16) -> Handle {
        let fast = self.fast;
        let (n, t, sign) = self.tangent_frame(n, model_view);
        let b = &mut self.b;
        let across = cross(b, n, t);
        let bitangent = b.mul(across, sign);
        let texcoord = self.b.push(Expr::Input(Input::TexCoord));
        let uv = self.b.push(Expr::Varying(texcoord));
        let texel = self.sample(map, uv);
        let b = &mut self.b;
        let rgb = b.swizzle(texel, &[0, 1, 2]);
        let two = b.scalar(2.0);
        let one = b.vec3([1.0; 3]);
        let scaled = b.mul(rgb, two);
        let encoded = b.sub(scaled, one);
        let (x, y, z) = (
            b.swizzle(encoded, &[0]),
            b.swizzle(encoded, &[1]),
            b.swizzle(encoded, &[2]),
        );
        let along_t = b.mul(t, x);
        let along_b = b.mul(bitangent, y);
        let along_n = b.mul(n, z);
        let sum = b.add(along_t, along_b);
        let sum = b.add(sum, along_n);
        normalize(b, sum, fast)
    }

    /// The fragment's tangent frame: `N̂`, `T̂` (the tangent carried to eye
    /// space by the model-view, interpolated with its sign, normalised) and
    /// the sign `w`.
    fn tangent_frame(&mut self, n: Handle, model_view: Handle) -> (Handle, Handle, Handle) {
        let fast = self.fast;
        let b = &mut self.b;
        let tangent = b.push(Expr::Input(Input::Tangent));
        let direction = b.swizzle(tangent, &[0, 1, 2]);
        let zero = b.scalar(0.0);
        let direction = b.compose(&[direction, zero]);
        let eye_tangent = b.mul(model_view, direction);
        let eye_tangent = b.swizzle(eye_tangent, &[0, 1, 2]);
        let sign = b.swizzle(tangent, &[3]);
        let frame = b.compose(&[eye_tangent, sign]);
        let frame = b.push(Expr::Varying(frame));
        let t = b.swizzle(frame, &[0, 1, 2]);
        let t = normalize(b, t, fast);
        let sign = b.swizzle(frame, &[3]);
        // Exact and Fast have renormalised n already; Approximate has not.
        let n = if self.approximate {
            normalize(b, n, true)
        } else {
            n
        };
        (n, t, sign)
    }

    /// The bump-mapped normal, Blinn's `N′ = N + h_u (N × T) + h_v (S × N)`
    /// (`N′ = P′_u × P′_v` for `P′ = P + h N`; see `docs/spec-format.md`)
    /// in the right-handed frame `S = T̂`, `T = N̂ × T̂`, `N = N̂`:
    /// `h_u` is the height's slope along `+u`,
    /// `k (h(u + 1/w, v) − h(u − 1/w, v)) / 2`, and `h_v` its slope along
    /// `N̂ × T̂`, which points towards `−v` when `w = 1` and `+v` when
    /// `w = −1`: `−w k (h(u, v + 1/h) − h(u, v − 1/h)) / 2`, with `h` the
    /// map's red channel sampled under its sampler, `(w, h)` the bound
    /// texture's level-0 size and `k` the bump scale. Then normalised.
    pub(super) fn bumped(&mut self, n: Handle, model_view: Handle, map: u16) -> Handle {
        let fast = self.fast;
        let (n, t, sign) = self.tangent_frame(n, model_view);
        let texcoord = self.b.push(Expr::Input(Input::TexCoord));
        let uv = self.b.push(Expr::Varying(texcoord));
        let b = &mut self.b;
        let size = b.push(Expr::TextureSize(map));
        let one = b.push(Expr::Const(ir::Const::vector([1.0, 1.0, 0.0, 0.0], 2)));
        let texel = b.binary(Binary::Div, one, size);
        let zero = b.scalar(0.0);
        let step_u = b.swizzle(texel, &[0]);
        let step_u = b.compose(&[step_u, zero]);
        let step_v = b.swizzle(texel, &[1]);
        let step_v = b.compose(&[zero, step_v]);
        let height = |b: &mut Builder, coord: Handle| {
            let texel = b.push(Expr::Sample {
                texture: map,
                coord,
            });
            b.swizzle(texel, &[0])
        };
        let at = b.add(uv, step_u);
        let east = height(b, at);
        let at = b.sub(uv, step_u);
        let west = height(b, at);
        let at = b.add(uv, step_v);
        let south = height(b, at);
        let at = b.sub(uv, step_v);
        let north = height(b, at);
        let half_scale = b.scalar(0.5 * self.scene.textures.bump_scale);
        let du = b.sub(east, west);
        let h_u = b.mul(du, half_scale);
        let dv = b.sub(south, north);
        let dv = b.mul(dv, half_scale);
        let minus_sign = b.unary(Unary::Neg, sign);
        let h_v = b.mul(dv, minus_sign);
        let tl = cross(b, n, t);
        let n_cross_t = cross(b, n, tl);
        let s_cross_n = cross(b, t, n);
        let along_u = b.mul(n_cross_t, h_u);
        let along_v = b.mul(s_cross_n, h_v);
        let sum = b.add(n, along_u);
        let sum = b.add(sum, along_v);
        normalize(b, sum, fast)
    }

    /// The sample of 2D map `texture` at `uv`, under its sampler.
    fn sample(&mut self, texture: u16, uv: Handle) -> Handle {
        self.b.push(Expr::Sample { texture, coord: uv })
    }
}
