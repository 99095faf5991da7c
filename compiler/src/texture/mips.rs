//! Mip chains, generated on the CPU.
//!
//! Level `l + 1` is `max(1, ⌊w / 2⌋) × max(1, ⌊h / 2⌋)` (Vulkan's "Image
//! Mip Level Sizing"), down to 1 × 1. Each of its texels is the box
//! filter of the part of level `l` it covers: texel `i` of a row covers
//! `[i · W/w, (i + 1) · W/w)` of the `W` texels above, and each of those
//! weighs by its overlap. For even sizes that is the 2 × 2 mean; odd
//! sizes weigh the shared texel by its share. The filter is separable,
//! runs in f64 on linear values (an sRGB texel's RGB is decoded first and
//! the mean encoded again; alpha is linear and is not premultiplied), and
//! each result is rounded to nearest in the image's format.

use super::{Format, Image, Level, Texels, round_float, srgb};

/// Every level of `image`, from its level 0 down to 1 × 1.
pub(super) fn chain(image: &Image) -> Vec<Level> {
    let mut levels = vec![image.levels[0].clone()];
    loop {
        let last = levels.last().expect("level 0 is there");
        if last.width == 1 && last.height == 1 {
            return levels;
        }
        let next = reduce(image.format, image.layers, last);
        levels.push(next);
    }
}

/// The level below `level`.
fn reduce(format: Format, layers: u32, level: &Level) -> Level {
    let (width, height) = (level.width, level.height);
    let (w, h) = ((width / 2).max(1), (height / 2).max(1));
    let columns = weights(width, w);
    let rows = weights(height, h);
    let linear = decode(format, &level.texels);
    let mut out = Vec::with_capacity((w * h * layers) as usize);
    for layer in 0..layers {
        let base = (layer * width * height) as usize;
        for row in &rows {
            for column in &columns {
                let mut sum = [0.0f64; 4];
                for &(j, wj) in row {
                    for &(i, wi) in column {
                        let t = linear[base + (j * width + i) as usize];
                        for c in 0..4 {
                            sum[c] += wi * wj * t[c];
                        }
                    }
                }
                out.push(sum);
            }
        }
    }
    Level {
        width: w,
        height: h,
        texels: encode(format, out),
    }
}

/// For each of the `to` texels along an axis of `from` texels, the
/// source texels it covers and their weights (summing to 1).
pub fn weights(from: u32, to: u32) -> Vec<Vec<(u32, f64)>> {
    let ratio = f64::from(from) / f64::from(to);
    (0..to)
        .map(|i| {
            let (start, end) = (f64::from(i) * ratio, f64::from(i + 1) * ratio);
            let first = start.floor() as u32;
            let last = (end.ceil() as u32).min(from);
            (first..last)
                .filter_map(|k| {
                    let overlap = end.min(f64::from(k + 1)) - start.max(f64::from(k));
                    (overlap > 0.0).then_some((k, overlap / ratio))
                })
                .collect()
        })
        .collect()
}

/// The stored texels as linear f64 values.
fn decode(format: Format, texels: &Texels) -> Vec<[f64; 4]> {
    match texels {
        Texels::U8(t) if format.is_srgb() => t
            .iter()
            .map(|c| {
                [
                    srgb::decode8(c[0]),
                    srgb::decode8(c[1]),
                    srgb::decode8(c[2]),
                    f64::from(c[3]) / 255.0,
                ]
            })
            .collect(),
        Texels::U8(t) => t.iter().map(|c| c.map(|x| f64::from(x) / 255.0)).collect(),
        Texels::U16(t) => t
            .iter()
            .map(|c| c.map(|x| f64::from(x) / 65535.0))
            .collect(),
        Texels::Float(t) => t.clone(),
    }
}

/// Linear f64 values stored in `format`, rounded to nearest.
fn encode(format: Format, values: Vec<[f64; 4]>) -> Texels {
    let unorm = |x: f64, max: f64| (x * max).round().clamp(0.0, max);
    match format {
        Format::Rgba8UnormSrgb => Texels::U8(
            values
                .iter()
                .map(|c| {
                    [
                        unorm(srgb::encode(c[0]), 255.0) as u8,
                        unorm(srgb::encode(c[1]), 255.0) as u8,
                        unorm(srgb::encode(c[2]), 255.0) as u8,
                        unorm(c[3], 255.0) as u8,
                    ]
                })
                .collect(),
        ),
        Format::Rgba8Unorm => Texels::U8(
            values
                .iter()
                .map(|c| c.map(|x| unorm(x, 255.0) as u8))
                .collect(),
        ),
        Format::Rgba16Unorm => Texels::U16(
            values
                .iter()
                .map(|c| c.map(|x| unorm(x, 65535.0) as u16))
                .collect(),
        ),
        Format::Rgba16Float | Format::Rgba32Float => {
            Texels::Float(values.into_iter().map(|c| round_float(format, c)).collect())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Storage, Texture};
    use super::*;

    #[test]
    fn weights_are_boxes_that_sum_to_one() {
        assert_eq!(
            weights(4, 2),
            vec![vec![(0, 0.5), (1, 0.5)], vec![(2, 0.5), (3, 0.5)]]
        );
        let odd = weights(5, 2);
        assert_eq!(odd[0], vec![(0, 0.4), (1, 0.4), (2, 0.2)]);
        assert_eq!(odd[1], vec![(2, 0.2), (3, 0.4), (4, 0.4)]);
        assert_eq!(weights(1, 1), vec![vec![(0, 1.0)]]);
        for (from, to) in [(7, 3), (9, 4), (256, 128), (3, 1)] {
            for w in weights(from, to) {
                assert!((w.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn a_chain_reaches_one_texel_and_averages() {
        // 4 × 2, linear 8-bit: level 1 is 2 × 1 of 2 × 2 means, level 2 one texel.
        let texels: Vec<[u16; 4]> = [0u16, 10, 20, 30, 40, 50, 60, 70]
            .iter()
            .map(|&k| [k, 255 - k, k / 2, 255])
            .collect();
        let image = Image::new(
            4,
            2,
            1,
            Texture::Unorm { bits: 8, texels },
            Storage {
                srgb: false,
                filtered: true,
                mipmapped: true,
            },
        );
        assert_eq!(image.format(), Format::Rgba8Unorm);
        assert_eq!(image.level_count(), 3);
        assert_eq!(image.level_size(1), [2, 1]);
        assert_eq!(image.level_size(2), [1, 1]);
        // (0 + 10 + 40 + 50) / 4 = 25.
        assert_eq!(image.stored(1, 0, 0, 0)[0], 25.0 / 255.0);
        // Level 2 averages level 1's (rounded) texels: (25 + 45) / 2 = 35.
        assert_eq!(image.stored(2, 0, 0, 0)[0], 35.0 / 255.0);
    }

    #[test]
    fn srgb_levels_average_light_not_code_values() {
        // Black and white sRGB texels average to 50 % linear light, which
        // encodes to sRGB 188 (0.7354), not the code value mean 128.
        let texels = vec![[0, 0, 0, 255], [255, 255, 255, 255]];
        let image = Image::new(
            2,
            1,
            1,
            Texture::Unorm { bits: 8, texels },
            Storage {
                srgb: true,
                filtered: true,
                mipmapped: true,
            },
        );
        assert_eq!(image.format(), Format::Rgba8UnormSrgb);
        assert_eq!(image.stored(1, 0, 0, 0)[0], 188.0 / 255.0);
        assert!((image.texel(1, 0, 0, 0)[0] - 0.5).abs() < 3e-3);
    }
}
