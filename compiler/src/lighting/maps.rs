//! The texture maps: their declaration, the diffuse and specular maps'
//! modulation of the material, normal and bump mapping in the tangent
//! frame, and the texel-centre sampling they share.

use super::guarded::{cross, normalize};
use super::{Lighting, MaterialTerms, Term};
use crate::ir::{Const, Expr, Handle, Input, Unary};
use crate::opt::Builder;
use crate::spec::Scene;

/// The texture maps a scene declares, in binding order, with the IR's
/// view of their texels.
pub(super) fn declare_textures(b: &mut Builder, scene: &Scene) -> Maps {
    use crate::abi;
    // The maps the scene has take dense bindings from the ABI's first, in
    // this order (`abi`).
    let mut binding = scene.abi.textures.first;
    let mut declare = |texture: Option<&crate::spec::Texture>, name: &str| {
        texture.map(|t| {
            binding += 1;
            let binding = binding - 1;
            let [width, height] = t.size();
            let index = b.texture(crate::ir::Texture {
                name: name.into(),
                binding,
                width,
                height,
                layers: 1,
                texels: t.texels(),
            });
            (index, [width, height])
        })
    };
    let textures = &scene.textures;
    Maps {
        diffuse: declare(textures.diffuse.as_ref(), abi::DIFFUSE_MAP),
        specular: declare(textures.specular.as_ref(), abi::SPECULAR_MAP),
        normal: declare(textures.normal.as_ref(), abi::NORMAL_MAP),
        bump: declare(textures.bump.as_ref(), abi::BUMP_MAP),
        environment: textures.environment.as_ref().map(|e| {
            let faces = e.faces();
            let [size, _] = faces[0].size();
            let index = b.texture(crate::ir::Texture {
                name: abi::ENVIRONMENT_MAP.into(),
                binding,
                width: size,
                height: size,
                layers: 6,
                texels: faces.iter().flat_map(|f| f.texels()).collect(),
            });
            (index, size)
        }),
    }
}

/// The declared texture maps: each one's index in `Program::textures`, and
/// its size.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Maps {
    pub(super) diffuse: Option<(u16, [u32; 2])>,
    pub(super) specular: Option<(u16, [u32; 2])>,
    pub(super) normal: Option<(u16, [u32; 2])>,
    pub(super) bump: Option<(u16, [u32; 2])>,
    /// The environment cube map and its face size.
    pub(super) environment: Option<(u16, u32)>,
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
    pub(super) fn normal_mapped(
        &mut self,
        n: Handle,
        model_view: Handle,
        map: (u16, [u32; 2]),
    ) -> Handle {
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
    /// `h_u` is the height's slope along `+u`, `k (h[i+1, j] − h[i−1, j]) / 2`,
    /// and `h_v` its slope along `N̂ × T̂`, which points towards `−v` when
    /// `w = 1` and `+v` when `w = −1`: `−w k (h[i, j+1] − h[i, j−1]) / 2`,
    /// with `h` the red channel and `k` the bump scale. Then normalised.
    pub(super) fn bumped(&mut self, n: Handle, model_view: Handle, map: (u16, [u32; 2])) -> Handle {
        let fast = self.fast;
        let (n, t, sign) = self.tangent_frame(n, model_view);
        let texcoord = self.b.push(Expr::Input(Input::TexCoord));
        let uv = self.b.push(Expr::Varying(texcoord));
        let height = |l: &mut Self, offset: [f64; 2]| {
            let texel = l.sample_at(map, uv, offset);
            l.b.swizzle(texel, &[0])
        };
        let east = height(self, [1.0, 0.0]);
        let west = height(self, [-1.0, 0.0]);
        let south = height(self, [0.0, 1.0]);
        let north = height(self, [0.0, -1.0]);
        let b = &mut self.b;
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

    /// The texel of `texture` nearest `uv`, sampled at its centre:
    /// `(⌊uv · size⌋ + ½) · (1 / size)`. The sizes are powers of two, so
    /// both products are exact and the centre lies half a texel from every
    /// edge: the texel is the nearest one under any filter and any
    /// sub-texel precision (`docs/tolerances.md`, "Textures").
    fn sample(&mut self, map: (u16, [u32; 2]), uv: Handle) -> Handle {
        self.sample_at(map, uv, [0.0, 0.0])
    }

    /// [`Lighting::sample`] of the texel `offset` texels from the nearest
    /// one (repeating), at its centre: `(⌊uv · size⌋ + offset + ½) / size`.
    fn sample_at(
        &mut self,
        (texture, size): (u16, [u32; 2]),
        uv: Handle,
        offset: [f64; 2],
    ) -> Handle {
        let [width, height] = size.map(f64::from);
        let b = &mut self.b;
        let size = b.push(Expr::Const(Const::vector([width, height, 0.0, 0.0], 2)));
        let scaled = b.mul(uv, size);
        let texel = b.unary(Unary::Floor, scaled);
        let half = b.push(Expr::Const(Const::vector(
            [0.5 + offset[0], 0.5 + offset[1], 0.0, 0.0],
            2,
        )));
        let centre = b.add(texel, half);
        let inverse = b.push(Expr::Const(Const::vector(
            [1.0 / width, 1.0 / height, 0.0, 0.0],
            2,
        )));
        let coord = b.mul(centre, inverse);
        b.push(Expr::Sample { texture, coord })
    }
}
