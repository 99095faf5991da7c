//! The PNG decoder against two independent encoders: the `png` crate
//! (every colour type and bit depth, every filter and its adaptive
//! choice, random sizes and contents), and the Python fixtures in
//! `tests/in/png/` (`make.py`: the standard library's zlib, filters
//! chosen per row, several IDAT chunks, palettes with transparency),
//! whose expected RGBA the script computes itself.

use super::png::{self, ColorType};

/// A SplitMix64 stream, for contents and sizes.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// What the `png` crate decodes `bytes` to, as RGBA of 8 or 16 bits.
fn png_crate_rgba(bytes: &[u8]) -> (u32, u32, Vec<[u16; 4]>) {
    let mut decoder = ::png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(::png::Transformations::EXPAND);
    let mut reader = decoder.read_info().expect("png reads the header");
    let mut buffer = vec![0; reader.output_buffer_size().expect("fits")];
    let info = reader.next_frame(&mut buffer).expect("png decodes");
    let sixteen = info.bit_depth == ::png::BitDepth::Sixteen;
    let samples: Vec<u16> = if sixteen {
        buffer[..info.buffer_size()]
            .chunks(2)
            .map(|c| u16::from_be_bytes([c[0], c[1]]))
            .collect()
    } else {
        buffer[..info.buffer_size()]
            .iter()
            .map(|&b| u16::from(b))
            .collect()
    };
    let opaque = if sixteen { 0xffff } else { 0xff };
    let texels = match info.color_type {
        ::png::ColorType::Grayscale => samples.iter().map(|&g| [g, g, g, opaque]).collect(),
        ::png::ColorType::GrayscaleAlpha => samples
            .chunks(2)
            .map(|c| [c[0], c[0], c[0], c[1]])
            .collect(),
        ::png::ColorType::Rgb => samples
            .chunks(3)
            .map(|c| [c[0], c[1], c[2], opaque])
            .collect(),
        ::png::ColorType::Rgba => samples
            .chunks(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
            .collect(),
        other => panic!("EXPAND leaves no {other:?}"),
    };
    (info.width, info.height, texels)
}

fn encode_with_png_crate(
    width: u32,
    height: u32,
    color: ::png::ColorType,
    depth: ::png::BitDepth,
    filter: ::png::Filter,
    samples: &[u8],
    palette: Option<(&[u8], &[u8])>,
) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut encoder = ::png::Encoder::new(&mut out, width, height);
        encoder.set_color(color);
        encoder.set_depth(depth);
        encoder.set_filter(filter);
        if let Some((plte, trns)) = palette {
            encoder.set_palette(plte.to_vec());
            encoder.set_trns(trns.to_vec());
        }
        let mut writer = encoder.write_header().expect("header");
        writer.write_image_data(samples).expect("data");
    }
    out
}

#[test]
fn decodes_what_the_png_crate_encodes() {
    use ::png::{BitDepth, ColorType as C, Filter};
    let mut rng = Rng(0x0b5e_55ed);
    let kinds: [(C, &[BitDepth], usize); 5] = [
        (
            C::Grayscale,
            &[
                BitDepth::One,
                BitDepth::Two,
                BitDepth::Four,
                BitDepth::Eight,
                BitDepth::Sixteen,
            ],
            1,
        ),
        (C::Rgb, &[BitDepth::Eight, BitDepth::Sixteen], 3),
        (C::GrayscaleAlpha, &[BitDepth::Eight, BitDepth::Sixteen], 2),
        (C::Rgba, &[BitDepth::Eight, BitDepth::Sixteen], 4),
        (
            C::Indexed,
            &[
                BitDepth::One,
                BitDepth::Two,
                BitDepth::Four,
                BitDepth::Eight,
            ],
            1,
        ),
    ];
    let filters = [
        Filter::NoFilter,
        Filter::Sub,
        Filter::Up,
        Filter::Avg,
        Filter::Paeth,
        Filter::Adaptive,
    ];
    let mut cases = 0;
    for (color, depths, channels) in kinds {
        for &depth in depths {
            for &filter in &filters {
                let (width, height) = (1 + (rng.next() % 37) as u32, 1 + (rng.next() % 23) as u32);
                let bits = depth as usize;
                let row = (width as usize * channels * bits).div_ceil(8);
                // Smooth rows with noise, so that every filter has work.
                let samples: Vec<u8> = (0..row * height as usize)
                    .map(|k| {
                        if rng.next() % 4 == 0 {
                            rng.next() as u8
                        } else {
                            (k * 3 + k / row * 5) as u8
                        }
                    })
                    .collect();
                let entries = 1usize << bits.min(8);
                let plte: Vec<u8> = (0..entries * 3).map(|_| rng.next() as u8).collect();
                let trns: Vec<u8> = (0..entries.min(7)).map(|_| rng.next() as u8).collect();
                let palette = (color == C::Indexed).then_some((&plte[..], &trns[..]));
                let bytes =
                    encode_with_png_crate(width, height, color, depth, filter, &samples, palette);
                let ours =
                    png::decode(&bytes).unwrap_or_else(|e| panic!("{color:?} {depth:?}: {e}"));
                let (w, h, theirs) = png_crate_rgba(&bytes);
                assert_eq!((ours.width, ours.height), (w, h));
                assert!(
                    ours.texels == theirs,
                    "{color:?} {depth:?} {filter:?} {width}×{height}"
                );
                let expect_bits = if bits == 16 { 16 } else { 8 };
                assert_eq!(ours.bits, expect_bits);
                cases += 1;
            }
        }
    }
    assert_eq!(cases, 15 * 6);
}

fn fixture(name: &str) -> Vec<u8> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/in/png")
        .join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn decodes_the_python_fixtures_to_their_expected_texels() {
    let names = [
        "grey1",
        "grey2",
        "grey4",
        "grey8",
        "grey16",
        "grey8_trns",
        "rgb8",
        "rgb16",
        "grey_alpha8",
        "grey_alpha16",
        "rgba8",
        "rgba16",
        "palette2",
        "palette4",
        "palette8",
    ];
    for name in names {
        let png =
            png::decode(&fixture(&format!("{name}.png"))).unwrap_or_else(|e| panic!("{name}: {e}"));
        let raw = fixture(&format!("{name}.rgba"));
        let width = u32::from_be_bytes([raw[0], raw[1], raw[2], raw[3]]);
        let height = u32::from_be_bytes([raw[4], raw[5], raw[6], raw[7]]);
        let expected: Vec<[u16; 4]> = raw[9..]
            .chunks(8)
            .map(|c| [0, 1, 2, 3].map(|k| u16::from_be_bytes([c[2 * k], c[2 * k + 1]])))
            .collect();
        assert_eq!(
            (png.width, png.height, png.bits),
            (width, height, raw[8]),
            "{name}"
        );
        assert!(png.texels == expected, "{name}");
        // And the png crate agrees.
        let (_, _, theirs) = png_crate_rgba(&fixture(&format!("{name}.png")));
        assert!(png.texels == theirs, "{name} against the png crate");
    }
    assert_eq!(
        png::decode(&fixture("palette4.png"))
            .expect("decodes")
            .color_type,
        ColorType::Palette
    );
}

#[test]
fn refuses_interlaced_corrupt_and_truncated_files() {
    let message = |name: &str| png::decode(&fixture(name)).expect_err(name).message;
    assert!(message("interlaced.png").contains("interlaced (Adam7)"));
    assert!(message("bad_crc.png").contains("CRC"));
    assert!(message("truncated.png").contains("truncated"));
}
