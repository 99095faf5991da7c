//! Texture sampling as Vulkan defines it ("Image Operations"), in f64:
//! the level of detail from the coordinate's derivatives, the level(s) it
//! selects, the address modes, nearest and bilinear filtering within a
//! level, the blend between levels, and a cube map's face selection and
//! seamless edges.
//!
//! The interpreter samples with the exact rules (the scale factors
//! `ρ = √(m_u² + m_v²)`, no approximation; the "preferred" rounding of a
//! nearest level; texels decoded exactly from sRGB); `bounds::texture`
//! holds the GPU to the approximations the specification allows around
//! them.

use crate::ir::{Address, Filter, Sampler, cube_face};
use crate::texture::Image;

/// A sample's screen-space derivatives: `∂c/∂x` and `∂c/∂y` of its
/// coordinate (2 components for a 2D texture, 3 for a cube's direction).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Derivatives {
    /// `∂c/∂x`.
    pub dx: [f64; 3],
    /// `∂c/∂y`.
    pub dy: [f64; 3],
}

/// The sample of 2D `image` at `coord` with derivatives `d`, under `sampler`.
pub fn sample_2d(image: &Image, sampler: &Sampler, coord: [f64; 2], d: &Derivatives) -> [f64; 4] {
    let [w, h] = image.size().map(f64::from);
    let scales = [[d.dx[0] * w, d.dx[1] * h], [d.dy[0] * w, d.dy[1] * h]];
    blend_levels(image, sampler, lod(scales), |level| {
        filter_2d(image, sampler, level, coord)
    })
}

/// The sample of cube map `image` in direction `r` with derivatives `d`,
/// under `sampler`: the face Vulkan's selection picks, the derivatives
/// carried to that face ("Cube Map Derivative Transformation"), and the
/// filter with seamless edges.
pub fn sample_cube(image: &Image, sampler: &Sampler, r: [f64; 3], d: &Derivatives) -> [f64; 4] {
    let (layer, s, t) = cube_face(r);
    let n = f64::from(image.size()[0]);
    let face_scales = |dr: [f64; 3]| {
        let (ds, dt) = face_derivatives(r, dr);
        [ds * n, dt * n]
    };
    let scales = [face_scales(d.dx), face_scales(d.dy)];
    blend_levels(image, sampler, lod(scales), |level| {
        filter_cube(image, sampler, level, layer, [s, t])
    })
}

/// `(∂s_face, ∂t_face)` for a change `dr` of direction `r`:
/// `½ (|r_c| ∂s_c − s_c ∂|r_c|) / r_c²` and likewise for `t`, with
/// `s_c`, `t_c`, `r_c` chosen by `r`'s major axis.
pub fn face_derivatives(r: [f64; 3], dr: [f64; 3]) -> (f64, f64) {
    let (layer, _, _) = cube_face(r);
    let pick = |v: [f64; 3]| -> (f64, f64, f64) {
        let [x, y, z] = v;
        match layer {
            0 => (-z, -y, x),
            1 => (z, -y, x),
            2 => (x, z, y),
            3 => (x, -z, y),
            4 => (x, -y, z),
            _ => (-x, -y, z),
        }
    };
    let (sc, tc, rc) = pick(r);
    let (dsc, dtc, drc) = pick(dr);
    let m = rc.abs();
    let dm = if rc >= 0.0 { drc } else { -drc };
    if m == 0.0 {
        return (0.0, 0.0);
    }
    (
        0.5 * (m * dsc - sc * dm) / (m * m),
        0.5 * (m * dtc - tc * dm) / (m * m),
    )
}

/// The level of detail `λ = log₂ ρ_max` from the derivatives scaled to
/// texels, `[[m_ux, m_vx], [m_uy, m_vy]]`, with `ρ = √(m_u² + m_v²)`;
/// `−∞` when they are all zero (a point: magnified, level 0).
pub fn lod(scales: [[f64; 2]; 2]) -> f64 {
    let rho = |[u, v]: [f64; 2]| (u * u + v * v).sqrt();
    rho(scales[0]).max(rho(scales[1])).log2()
}

/// The levels a sample at `lambda` reads and their weights (Vulkan's
/// "Image Level(s) Selection"): `λ` clamped to the sampler's
/// `[0, lod_max]` (`lod_max` 0 without mipmaps) and then to the image's
/// levels; the nearest level (rounding a half down, the "preferred"
/// rule), or the two around it with `δ = d′ − ⌊d′⌋`.
pub fn levels(image: &Image, sampler: &Sampler, lambda: f64) -> Vec<(u32, f64)> {
    let q = f64::from(image.level_count() - 1);
    let Some(mipmaps) = sampler.mipmaps else {
        return vec![(0, 1.0)];
    };
    let d = if lambda.is_nan() {
        0.0
    } else {
        lambda.clamp(0.0, q)
    };
    match mipmaps {
        Filter::Nearest => vec![(((d + 0.5).ceil() - 1.0).max(0.0) as u32, 1.0)],
        Filter::Linear => {
            let hi = d.floor();
            let delta = d - hi;
            let lo = (hi + 1.0).min(q);
            if delta == 0.0 {
                vec![(hi as u32, 1.0)]
            } else {
                vec![(hi as u32, 1.0 - delta), (lo as u32, delta)]
            }
        }
    }
}

fn blend_levels(
    image: &Image,
    sampler: &Sampler,
    lambda: f64,
    mut at_level: impl FnMut(u32) -> [f64; 4],
) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (level, weight) in levels(image, sampler, lambda) {
        let value = at_level(level);
        for c in 0..4 {
            out[c] += weight * value[c];
        }
    }
    out
}

/// Vulkan's wrapping of integer coordinate `i` into `0..size`.
pub fn wrap(i: i64, size: u32, address: Address) -> u32 {
    let n = i64::from(size);
    let mirror = |k: i64| if k >= 0 { k } else { -(1 + k) };
    let k = match address {
        Address::Repeat => i.rem_euclid(n),
        Address::ClampToEdge => i.clamp(0, n - 1),
        Address::MirroredRepeat => (n - 1) - mirror(i.rem_euclid(2 * n) - n),
    };
    k as u32
}

/// One level of a 2D image, filtered at normalised coordinate `(s, t)`.
pub fn filter_2d(image: &Image, sampler: &Sampler, level: u32, [s, t]: [f64; 2]) -> [f64; 4] {
    let [w, h] = image.level_size(level);
    let (u, v) = (s * f64::from(w), t * f64::from(h));
    let fetch = |i: i64, j: i64| {
        image.texel(
            level,
            0,
            wrap(i, w, sampler.address[0]),
            wrap(j, h, sampler.address[1]),
        )
    };
    match sampler.filter {
        Filter::Nearest => fetch(u.floor() as i64, v.floor() as i64),
        Filter::Linear => bilinear(u, v, fetch),
    }
}

/// The bilinear blend around `(u, v)` in texel space: texels
/// `i₀ = ⌊u − ½⌋`, `i₀ + 1` (and `j` alike), weights from
/// `α = frac(u − ½)` and `β = frac(v − ½)`.
pub fn bilinear(u: f64, v: f64, fetch: impl Fn(i64, i64) -> [f64; 4]) -> [f64; 4] {
    let (x, y) = (u - 0.5, v - 0.5);
    let (i0, j0) = (x.floor(), y.floor());
    let (alpha, beta) = (x - i0, y - j0);
    let (i0, j0) = (i0 as i64, j0 as i64);
    let t = [
        fetch(i0, j0),
        fetch(i0 + 1, j0),
        fetch(i0, j0 + 1),
        fetch(i0 + 1, j0 + 1),
    ];
    std::array::from_fn(|c| {
        (1.0 - alpha) * (1.0 - beta) * t[0][c]
            + alpha * (1.0 - beta) * t[1][c]
            + (1.0 - alpha) * beta * t[2][c]
            + alpha * beta * t[3][c]
    })
}

/// One level of a cube map's face `layer`, filtered at face coordinate
/// `(s, t)`: nearest clamps to the face; linear reads texels past an
/// edge from the neighbouring face, and a corner texel as the mean of the
/// three texels that meet there (Vulkan's "Cube Map Edge Handling").
pub fn filter_cube(
    image: &Image,
    sampler: &Sampler,
    level: u32,
    layer: u32,
    [s, t]: [f64; 2],
) -> [f64; 4] {
    let [n, _] = image.level_size(level);
    let (u, v) = (s * f64::from(n), t * f64::from(n));
    match sampler.filter {
        Filter::Nearest => {
            let clamp = |x: f64| wrap(x.floor() as i64, n, Address::ClampToEdge);
            image.texel(level, layer, clamp(u), clamp(v))
        }
        Filter::Linear => bilinear(u, v, |i, j| cube_texel(image, level, layer, i, j)),
    }
}

/// The texel at `(i, j)` of `layer`, which may lie one texel beyond the
/// face: an edge texel comes from the neighbouring face, a corner is the
/// mean of its three neighbours.
pub fn cube_texel(image: &Image, level: u32, layer: u32, i: i64, j: i64) -> [f64; 4] {
    let [n, _] = image.level_size(level);
    let size = i64::from(n);
    let inside = |k: i64| (0..size).contains(&k);
    match (inside(i), inside(j)) {
        (true, true) => image.texel(level, layer, i as u32, j as u32),
        (false, false) => {
            let (ci, cj) = (i.clamp(0, size - 1), j.clamp(0, size - 1));
            let a = image.texel(level, layer, ci as u32, cj as u32);
            let (l1, i1, j1) = across_edge(n, layer, i, cj);
            let b = image.texel(level, l1, i1, j1);
            let (l2, i2, j2) = across_edge(n, layer, ci, j);
            let c = image.texel(level, l2, i2, j2);
            std::array::from_fn(|k| (a[k] + b[k] + c[k]) / 3.0)
        }
        _ => {
            let (l, i, j) = across_edge(n, layer, i, j);
            image.texel(level, l, i, j)
        }
    }
}

/// The face and texel that texel `(i, j)` of face `layer` is, when it
/// lies one texel beyond exactly one edge: the centre's direction, pulled
/// back onto the cube, selects the neighbour.
pub fn across_edge(n: u32, layer: u32, i: i64, j: i64) -> (u32, u32, u32) {
    let size = f64::from(n);
    let sc = 2.0 * (i as f64 + 0.5) / size - 1.0;
    let tc = 2.0 * (j as f64 + 0.5) / size - 1.0;
    // The face's basis: the direction whose face coordinates are (sc, tc).
    let r = match layer {
        0 => [1.0, -tc, -sc],
        1 => [-1.0, -tc, sc],
        2 => [sc, 1.0, tc],
        3 => [sc, -1.0, -tc],
        4 => [sc, -tc, 1.0],
        _ => [-sc, -tc, -1.0],
    };
    let (face, s, t) = cube_face(r);
    let clamp = |x: f64| ((x * size).floor() as i64).clamp(0, i64::from(n) - 1) as u32;
    (face, clamp(s), clamp(t))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::Format;

    fn ramp(width: u32, height: u32) -> Image {
        let texels = (0..width * height)
            .map(|k| {
                [
                    f64::from(k % width) / 8.0,
                    f64::from(k / width) / 8.0,
                    0.5,
                    1.0,
                ]
            })
            .collect();
        Image::from_levels(Format::Rgba32Float, 1, vec![(width, height, texels)])
    }

    #[test]
    fn wrapping_follows_vulkan() {
        assert_eq!(
            [-1, 0, 3, 4, 9].map(|i| wrap(i, 4, Address::Repeat)),
            [3, 0, 3, 0, 1]
        );
        assert_eq!(
            [-1, 0, 3, 4, 9].map(|i| wrap(i, 4, Address::ClampToEdge)),
            [0, 0, 3, 3, 3]
        );
        // Mirrored: 0 1 2 3 | 3 2 1 0 | 0 1 …, and −1 reads 0.
        assert_eq!(
            [-2, -1, 0, 3, 4, 5, 7, 8].map(|i| wrap(i, 4, Address::MirroredRepeat)),
            [1, 0, 0, 3, 3, 2, 0, 0]
        );
    }

    #[test]
    fn bilinear_at_centres_is_the_texel_and_between_is_the_mean() {
        let image = ramp(4, 2);
        let sampler = Sampler {
            filter: Filter::Linear,
            mipmaps: None,
            address: [Address::ClampToEdge; 2],
        };
        // Texel (1, 0)'s centre is (1.5 / 4, 0.5 / 2).
        assert_eq!(
            filter_2d(&image, &sampler, 0, [1.5 / 4.0, 0.25]),
            image.texel(0, 0, 1, 0)
        );
        // Half-way between texels 1 and 2 of row 0.
        let mid = filter_2d(&image, &sampler, 0, [2.0 / 4.0, 0.25]);
        assert_eq!(mid[0], (1.0 + 2.0) / 2.0 / 8.0);
    }

    #[test]
    fn levels_follow_the_lod() {
        let image = Image::new(
            8,
            8,
            1,
            crate::texture::Texture::Float((0..64).map(|_| [0.5; 4]).collect()),
            crate::texture::Storage {
                srgb: false,
                filtered: true,
                mipmapped: true,
            },
        );
        assert_eq!(image.level_count(), 4);
        let trilinear = Sampler {
            filter: Filter::Linear,
            mipmaps: Some(Filter::Linear),
            address: [Address::Repeat; 2],
        };
        assert_eq!(
            levels(&image, &trilinear, f64::NEG_INFINITY),
            vec![(0, 1.0)]
        );
        assert_eq!(levels(&image, &trilinear, 1.25), vec![(1, 0.75), (2, 0.25)]);
        assert_eq!(levels(&image, &trilinear, 7.0), vec![(3, 1.0)]);
        let nearest = Sampler {
            mipmaps: Some(Filter::Nearest),
            ..trilinear
        };
        assert_eq!(levels(&image, &nearest, 1.5), vec![(1, 1.0)]);
        assert_eq!(levels(&image, &nearest, 1.6), vec![(2, 1.0)]);
        let none = Sampler {
            mipmaps: None,
            ..trilinear
        };
        assert_eq!(levels(&image, &none, 2.5), vec![(0, 1.0)]);
        // A texel-per-pixel footprint is λ = 0.
        assert_eq!(lod([[1.0, 0.0], [0.0, 1.0]]), 0.0);
        assert_eq!(lod([[0.0, 4.0], [0.0, 0.0]]), 2.0);
    }

    #[test]
    fn cube_edges_read_the_neighbouring_face() {
        // Across +x's left edge (s < 0: sc = −1, towards +z) lies +z's
        // right edge; across +x's top (t < 0: tc = −1, towards +y) lies
        // +y's right column.
        assert_eq!(across_edge(4, 0, -1, 2), (4, 3, 2));
        assert_eq!(across_edge(4, 0, 1, -1), (2, 3, 2));
        // And back: +z's right neighbour is +x's left column.
        assert_eq!(across_edge(4, 4, 4, 1), (0, 0, 1));
    }
}
