//! The reference's sampler, written from the Vulkan specification's
//! "Image Operations" chapter on its own (it shares no code with the
//! interpreter's `interp::texture`): the scale factors and the level of
//! detail, level selection, wrapping, nearest and bilinear filtering, the
//! linear blend between levels, sRGB decoding, and a cube map's face
//! selection, derivative transformation and seamless edges. All in f64,
//! from the stored texels of the bound image.

use crate::spec::{Address, Filter, Mipmaps, Sampling};
use crate::texture::Image;

/// The sRGB EOTF (IEC 61966-2-1), written out again.
fn srgb_to_linear(c: f64) -> f64 {
    if c > 0.04045 {
        ((c + 0.055) / 1.055).powf(2.4)
    } else {
        c / 12.92
    }
}

/// A texel as filtering sees it: its stored value, with RGB decoded
/// from sRGB for an sRGB format.
fn linear_texel(image: &Image, level: u32, layer: u32, i: u32, j: u32) -> [f64; 4] {
    let stored = image.stored(level, layer, i, j);
    if !image.format().is_srgb() {
        return stored;
    }
    [
        srgb_to_linear(stored[0]),
        srgb_to_linear(stored[1]),
        srgb_to_linear(stored[2]),
        stored[3],
    ]
}

/// "Wrapping Operation": an integer texel coordinate into `[0, size)`.
fn wrapped(i: i64, size: u32, mode: Address) -> u32 {
    let size = i64::from(size);
    match mode {
        Address::Repeat => (((i % size) + size) % size) as u32,
        Address::ClampToEdge => i.max(0).min(size - 1) as u32,
        Address::MirroredRepeat => {
            // Period 2·size, the second half reversed.
            let k = ((i % (2 * size)) + 2 * size) % (2 * size);
            (if k < size { k } else { 2 * size - 1 - k }) as u32
        }
    }
}

/// "Scale Factor Operation" and "LOD Operation": `λ = log₂ max(ρ_x, ρ_y)`
/// with the ideal `ρ = √(m_u² + m_v²)`, for derivatives already in texels.
fn level_of_detail(mx: [f64; 2], my: [f64; 2]) -> f64 {
    let rho_x = mx[0].hypot(mx[1]);
    let rho_y = my[0].hypot(my[1]);
    rho_x.max(rho_y).log2()
}

/// "Image Level(s) Selection" and "Texel Mipmap Filtering": the blend of
/// `value(level)` the sampler makes at level of detail `lambda`.
fn mip_filtered(
    image: &Image,
    sampling: &Sampling,
    lambda: f64,
    value: impl Fn(u32) -> [f64; 4],
) -> [f64; 4] {
    // Without mipmaps the sampler's maxLod is 0: level 0.
    if sampling.mipmaps == Mipmaps::None {
        return value(0);
    }
    let top = f64::from(image.level_count()) - 1.0;
    let mut d = if lambda > 0.0 { lambda } else { 0.0 };
    if d > top {
        d = top;
    }
    if sampling.mipmaps == Mipmaps::Nearest {
        // The preferred rounding, ⌈d′ + ½⌉ − 1.
        let level = (d + 0.5).ceil() - 1.0;
        return value(if level < 0.0 { 0 } else { level as u32 });
    }
    let lower = d.floor();
    let weight = d - lower;
    let a = value(lower as u32);
    if weight == 0.0 {
        return a;
    }
    let upper = if lower + 1.0 > top { top } else { lower + 1.0 };
    let b = value(upper as u32);
    [0, 1, 2, 3].map(|c| a[c] * (1.0 - weight) + b[c] * weight)
}

/// "Texel Linear Filtering" at texel-space `(u, v)` with `fetch` giving
/// any integer texel: the four texels around `(u − ½, v − ½)`.
fn linear_filtered(u: f64, v: f64, fetch: impl Fn(i64, i64) -> [f64; 4]) -> [f64; 4] {
    let (i, j) = ((u - 0.5).floor(), (v - 0.5).floor());
    let (a, b) = (u - 0.5 - i, v - 0.5 - j);
    let (i, j) = (i as i64, j as i64);
    let (t00, t10, t01, t11) = (
        fetch(i, j),
        fetch(i + 1, j),
        fetch(i, j + 1),
        fetch(i + 1, j + 1),
    );
    [0, 1, 2, 3].map(|c| {
        let top = t00[c] + a * (t10[c] - t00[c]);
        let bottom = t01[c] + a * (t11[c] - t01[c]);
        top + b * (bottom - top)
    })
}

/// A 2D map's sample at `uv`, with the coordinate's screen-space
/// derivatives `duv_dx`, `duv_dy`.
pub fn map(
    image: &Image,
    sampling: &Sampling,
    uv: [f64; 2],
    duv_dx: [f64; 2],
    duv_dy: [f64; 2],
) -> [f64; 4] {
    let [w, h] = image.size().map(f64::from);
    let lambda = level_of_detail(
        [duv_dx[0] * w, duv_dx[1] * h],
        [duv_dy[0] * w, duv_dy[1] * h],
    );
    mip_filtered(image, sampling, lambda, |level| {
        let [lw, lh] = image.level_size(level);
        let (u, v) = (uv[0] * f64::from(lw), uv[1] * f64::from(lh));
        let fetch = |i: i64, j: i64| {
            linear_texel(
                image,
                level,
                0,
                wrapped(i, lw, sampling.address[0]),
                wrapped(j, lh, sampling.address[1]),
            )
        };
        match sampling.filter {
            Filter::Nearest => fetch(u.floor() as i64, v.floor() as i64),
            Filter::Linear => linear_filtered(u, v, fetch),
        }
    })
}

/// The face, `(s_c, t_c, r_c)` and the derivative selection of direction
/// `r`: the spec's two tables for the major axis (ties to z, then y).
fn face_of(r: [f64; 3]) -> (u32, [usize; 3], [f64; 3]) {
    // (layer, the component each of s_c, t_c, r_c reads, and its sign).
    let [x, y, z] = r.map(f64::abs);
    if z >= x && z >= y {
        if r[2] >= 0.0 {
            (4, [0, 1, 2], [1.0, -1.0, 1.0])
        } else {
            (5, [0, 1, 2], [-1.0, -1.0, 1.0])
        }
    } else if y >= x {
        if r[1] >= 0.0 {
            (2, [0, 2, 1], [1.0, 1.0, 1.0])
        } else {
            (3, [0, 2, 1], [1.0, -1.0, 1.0])
        }
    } else if r[0] >= 0.0 {
        (0, [2, 1, 0], [-1.0, -1.0, 1.0])
    } else {
        (1, [2, 1, 0], [1.0, -1.0, 1.0])
    }
}

/// The cube's sample in direction `r` with derivatives `dr_dx`, `dr_dy`.
pub fn cube(
    image: &Image,
    sampling: &Sampling,
    r: [f64; 3],
    dr_dx: [f64; 3],
    dr_dy: [f64; 3],
) -> [f64; 4] {
    let (layer, pick, sign) = face_of(r);
    let sc = sign[0] * r[pick[0]];
    let tc = sign[1] * r[pick[1]];
    let rc = r[pick[2]];
    let m = rc.abs();
    let (s, t) = (0.5 * sc / m + 0.5, 0.5 * tc / m + 0.5);
    let n = f64::from(image.size()[0]);
    // "Cube Map Derivative Transformation": ∂(½ s_c / |r_c|).
    let face_derivative = |d: [f64; 3]| {
        let dsc = sign[0] * d[pick[0]];
        let dtc = sign[1] * d[pick[1]];
        let dm = rc.signum() * d[pick[2]];
        [
            n * 0.5 * (m * dsc - sc * dm) / (rc * rc),
            n * 0.5 * (m * dtc - tc * dm) / (rc * rc),
        ]
    };
    let lambda = level_of_detail(face_derivative(dr_dx), face_derivative(dr_dy));
    mip_filtered(image, sampling, lambda, |level| {
        let size = image.level_size(level)[0];
        let (u, v) = (s * f64::from(size), t * f64::from(size));
        match sampling.filter {
            Filter::Nearest => {
                let edge = |x: f64| wrapped(x.floor() as i64, size, Address::ClampToEdge);
                linear_texel(image, level, layer, edge(u), edge(v))
            }
            Filter::Linear => linear_filtered(u, v, |i, j| seamless(image, level, layer, i, j)),
        }
    })
}

/// "Cube Map Edge Handling": texel `(i, j)` of face `layer`, which may be
/// one texel off the face. Off one edge, the texel is the neighbouring
/// face's texel that the off-face texel's centre, as a direction, falls
/// in; off a corner, the mean of the corner texel and its two neighbours
/// across the edges (what the spec says implementations should do).
fn seamless(image: &Image, level: u32, layer: u32, i: i64, j: i64) -> [f64; 4] {
    let size = image.level_size(level)[0];
    let last = i64::from(size) - 1;
    let off_i = i < 0 || i > last;
    let off_j = j < 0 || j > last;
    if !off_i && !off_j {
        return linear_texel(image, level, layer, i as u32, j as u32);
    }
    if off_i && off_j {
        let (ci, cj) = (i.clamp(0, last), j.clamp(0, last));
        let corner = seamless(image, level, layer, ci, cj);
        let across_i = seamless(image, level, layer, i, cj);
        let across_j = seamless(image, level, layer, ci, j);
        return [0, 1, 2, 3].map(|c| (corner[c] + across_i[c] + across_j[c]) / 3.0);
    }
    // The off-face texel's centre in the face's (s_c, t_c), then as a
    // direction on the face's plane |r_c| = 1.
    let n = f64::from(size);
    let sc = (2.0 * i as f64 + 1.0) / n - 1.0;
    let tc = (2.0 * j as f64 + 1.0) / n - 1.0;
    let (_, pick, sign) = face_of(match layer {
        0 => [1.0, 0.0, 0.0],
        1 => [-1.0, 0.0, 0.0],
        2 => [0.0, 1.0, 0.0],
        3 => [0.0, -1.0, 0.0],
        4 => [0.0, 0.0, 1.0],
        _ => [0.0, 0.0, -1.0],
    });
    let mut r = [0.0; 3];
    r[pick[0]] = sign[0] * sc;
    r[pick[1]] = sign[1] * tc;
    r[pick[2]] = if layer % 2 == 0 { 1.0 } else { -1.0 };
    let (face, pick, sign) = face_of(r);
    let m = r[pick[2]].abs();
    let s = 0.5 * sign[0] * r[pick[0]] / m + 0.5;
    let t = 0.5 * sign[1] * r[pick[1]] / m + 0.5;
    let edge = |x: f64| wrapped((x * n).floor() as i64, size, Address::ClampToEdge);
    linear_texel(image, level, face, edge(s), edge(t))
}
