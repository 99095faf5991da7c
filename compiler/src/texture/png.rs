//! A small PNG decoder: the chunks and their CRCs, `IHDR`, `PLTE`,
//! `tRNS`, `IDAT` (zlib, inflated by `miniz_oxide`), the five row
//! filters, and every colour type and bit depth of the PNG
//! specification (ISO/IEC 15948, W3C "Portable Network Graphics (PNG)
//! Specification", third edition). Interlaced (Adam7) images are refused.
//!
//! lightc reads PNG files for the texels of texture maps (previews,
//! validation, the bindings' defaults), and the library must not depend
//! on an image crate, so it decodes them itself. What a map means (its
//! colour space, its filtering) is the spec's declaration, not the file's:
//! the ancillary chunks (`gAMA`, `sRGB`, `iCCP`, `pHYs`, text, …) are
//! read past and ignored.

use std::fmt;

/// The largest width or height lightc reads, in pixels.
pub const MAX_SIZE: u32 = 4096;

/// A decoded image: straight (not premultiplied) RGBA, row 0 first.
#[derive(Clone, PartialEq, Eq)]
pub struct Decoded {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// 8 or 16: the precision of `texels`. Images of 1, 2 or 4 bits per
    /// sample (and palette images) decode to 8 bits, exactly: a `b`-bit
    /// sample `s` becomes `s · 255 / (2ᵇ − 1)`.
    pub bits: u8,
    /// The colour type the file declared.
    pub color_type: ColorType,
    /// RGBA per pixel, each channel in `0..2^bits`, row-major from row 0
    /// (the first row in the file). Greyscale fills r, g and b; an image
    /// without alpha has alpha `2^bits − 1`, except where `tRNS` makes a
    /// colour transparent.
    pub texels: Vec<[u16; 4]>,
}

impl fmt::Debug for Decoded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Decoded({}×{}, {}-bit {:?})",
            self.width, self.height, self.bits, self.color_type
        )
    }
}

/// A PNG colour type (the `IHDR` field).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorType {
    /// 0: greyscale.
    Grey,
    /// 2: RGB.
    Rgb,
    /// 3: palette indices.
    Palette,
    /// 4: greyscale and alpha.
    GreyAlpha,
    /// 6: RGBA.
    Rgba,
}

impl ColorType {
    fn of(code: u8) -> Option<ColorType> {
        Some(match code {
            0 => ColorType::Grey,
            2 => ColorType::Rgb,
            3 => ColorType::Palette,
            4 => ColorType::GreyAlpha,
            6 => ColorType::Rgba,
            _ => return None,
        })
    }

    /// Samples per pixel.
    fn channels(self) -> usize {
        match self {
            ColorType::Grey | ColorType::Palette => 1,
            ColorType::GreyAlpha => 2,
            ColorType::Rgb => 3,
            ColorType::Rgba => 4,
        }
    }

    /// The bit depths the specification allows for this colour type.
    fn depths(self) -> &'static [u8] {
        match self {
            ColorType::Grey => &[1, 2, 4, 8, 16],
            ColorType::Palette => &[1, 2, 4, 8],
            ColorType::Rgb | ColorType::GreyAlpha | ColorType::Rgba => &[8, 16],
        }
    }
}

/// Why a file is not a PNG lightc can read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PngError {
    /// What is wrong, as a sentence fragment ("the IHDR chunk's CRC is …").
    pub message: String,
}

impl fmt::Display for PngError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for PngError {}

fn fail<T>(message: impl Into<String>) -> Result<T, PngError> {
    Err(PngError {
        message: message.into(),
    })
}

/// The 8-byte PNG signature.
pub const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];

/// The CRC-32 of the PNG specification (ISO 3309, polynomial
/// `0xedb88320` reflected), over `bytes`.
pub fn crc32(bytes: &[u8]) -> u32 {
    const TABLE: [u32; 256] = {
        let mut table = [0u32; 256];
        let mut n = 0;
        while n < 256 {
            let mut c = n as u32;
            let mut k = 0;
            while k < 8 {
                c = if c & 1 != 0 {
                    0xedb8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
                k += 1;
            }
            table[n] = c;
            n += 1;
        }
        table
    };
    let mut c = 0xffff_ffffu32;
    for &b in bytes {
        c = TABLE[((c ^ u32::from(b)) & 0xff) as usize] ^ (c >> 8);
    }
    c ^ 0xffff_ffff
}

/// The image header.
#[derive(Clone, Copy, Debug)]
struct Header {
    width: u32,
    height: u32,
    depth: u8,
    color_type: ColorType,
}

impl Header {
    /// Bytes in one unfiltered row, without its filter byte.
    fn row_bytes(&self) -> usize {
        let bits = self.width as usize * self.color_type.channels() * usize::from(self.depth);
        bits.div_ceil(8)
    }

    /// The filters' byte distance to "the pixel to the left": whole
    /// pixels, and 1 for pixels smaller than a byte.
    fn filter_stride(&self) -> usize {
        (self.color_type.channels() * usize::from(self.depth)).div_ceil(8)
    }
}

/// Decodes a PNG file's bytes.
pub fn decode(bytes: &[u8]) -> Result<Decoded, PngError> {
    let Some(rest) = bytes.strip_prefix(&SIGNATURE) else {
        return fail("it does not start with the PNG signature (89 50 4E 47 0D 0A 1A 0A)");
    };
    let mut header: Option<Header> = None;
    let mut palette: Option<Vec<[u8; 3]>> = None;
    let mut transparency: Option<Vec<u8>> = None;
    let mut data: Vec<u8> = Vec::new();
    let mut seen_idat = false;
    let mut idat_ended = false;
    let mut rest = rest;
    loop {
        if rest.len() < 12 {
            return fail("it ends before its IEND chunk (the file is truncated)");
        }
        let length = u32::from_be_bytes([rest[0], rest[1], rest[2], rest[3]]) as usize;
        if length > 0x7fff_ffff {
            return fail(format!(
                "a chunk declares {length} bytes, more than PNG allows"
            ));
        }
        let kind = [rest[4], rest[5], rest[6], rest[7]];
        let name = String::from_utf8_lossy(&kind).into_owned();
        if !kind.iter().all(u8::is_ascii_alphabetic) {
            return fail(format!(
                "a chunk's type {kind:02X?} is not four ASCII letters"
            ));
        }
        if rest.len() < 12 + length {
            return fail(format!(
                "its {name} chunk declares {length} bytes but the file ends first (truncated)"
            ));
        }
        let body = &rest[8..8 + length];
        let stored = u32::from_be_bytes([
            rest[8 + length],
            rest[9 + length],
            rest[10 + length],
            rest[11 + length],
        ]);
        let computed = crc32(&rest[4..8 + length]);
        if stored != computed {
            return fail(format!(
                "its {name} chunk's CRC is {stored:08x}, but the chunk's bytes give {computed:08x} (the file is corrupt)"
            ));
        }
        rest = &rest[12 + length..];
        if header.is_none() && &kind != b"IHDR" {
            return fail(format!("its first chunk is {name}, not IHDR"));
        }
        if seen_idat && &kind != b"IDAT" {
            idat_ended = true;
        }
        match &kind {
            b"IHDR" => {
                if header.is_some() {
                    return fail("it has two IHDR chunks");
                }
                header = Some(parse_header(body)?);
            }
            b"PLTE" => palette = Some(parse_palette(body, header)?),
            b"tRNS" => transparency = Some(body.to_vec()),
            b"IDAT" => {
                if idat_ended {
                    return fail("its IDAT chunks are not consecutive");
                }
                seen_idat = true;
                data.extend_from_slice(body);
            }
            b"IEND" => break,
            _ if kind[0].is_ascii_uppercase() => {
                return fail(format!(
                    "it has a critical chunk {name} that this decoder does not know"
                ));
            }
            // Ancillary chunks (lower-case first letter) may be ignored.
            _ => {}
        }
    }
    let header = header.expect("the loop only ends after IHDR");
    if !seen_idat {
        return fail("it has no IDAT chunk (no image data)");
    }
    if header.color_type == ColorType::Palette && palette.is_none() {
        return fail("it is a palette image without a PLTE chunk");
    }
    let expected = (header.row_bytes() + 1) * header.height as usize;
    let mut raw = inflate(&data, expected)?;
    unfilter(&header, &mut raw)?;
    Ok(expand(
        &header,
        &raw,
        palette.as_deref(),
        transparency.as_deref(),
    ))
}

fn parse_header(body: &[u8]) -> Result<Header, PngError> {
    if body.len() != 13 {
        return fail(format!("its IHDR chunk has {} bytes, not 13", body.len()));
    }
    let width = u32::from_be_bytes([body[0], body[1], body[2], body[3]]);
    let height = u32::from_be_bytes([body[4], body[5], body[6], body[7]]);
    let (depth, code, compression, filter, interlace) =
        (body[8], body[9], body[10], body[11], body[12]);
    if width == 0 || height == 0 {
        return fail(format!(
            "it is {width} × {height} pixels: an image has at least one"
        ));
    }
    if width > MAX_SIZE || height > MAX_SIZE {
        return fail(format!(
            "it is {width} × {height} pixels; lightc reads images up to {MAX_SIZE} × {MAX_SIZE}"
        ));
    }
    let Some(color_type) = ColorType::of(code) else {
        return fail(format!(
            "its colour type is {code}; PNG's are 0 (grey), 2 (RGB), 3 (palette), 4 (grey and alpha) and 6 (RGBA)"
        ));
    };
    if !color_type.depths().contains(&depth) {
        return fail(format!(
            "its bit depth {depth} is not allowed for colour type {code} ({:?}), which takes {:?}",
            color_type,
            color_type.depths()
        ));
    }
    if compression != 0 || filter != 0 {
        return fail(format!(
            "its compression method {compression} or filter method {filter} is not 0, the only one PNG defines"
        ));
    }
    match interlace {
        0 => {}
        1 => {
            return fail(
                "it is interlaced (Adam7), which lightc does not read: save it without interlacing",
            );
        }
        other => return fail(format!("its interlace method is {other}, not 0 or 1")),
    }
    Ok(Header {
        width,
        height,
        depth,
        color_type,
    })
}

fn parse_palette(body: &[u8], header: Option<Header>) -> Result<Vec<[u8; 3]>, PngError> {
    if body.is_empty() || body.len() % 3 != 0 || body.len() > 256 * 3 {
        return fail(format!(
            "its PLTE chunk has {} bytes, not 3 per entry for 1 to 256 entries",
            body.len()
        ));
    }
    let entries = body.len() / 3;
    if let Some(h) = header.filter(|h| h.color_type == ColorType::Palette && entries > 1 << h.depth)
    {
        return fail(format!(
            "its PLTE chunk has {entries} entries, more than {}-bit indices reach",
            h.depth
        ));
    }
    Ok(body.chunks(3).map(|c| [c[0], c[1], c[2]]).collect())
}

/// Inflates the zlib stream (checking its Adler-32), expecting exactly
/// `expected` bytes: no more are inflated, so a hostile file cannot make
/// lightc allocate more than its header promises.
fn inflate(data: &[u8], expected: usize) -> Result<Vec<u8>, PngError> {
    use miniz_oxide::inflate::{TINFLStatus, decompress_to_vec_zlib_with_limit};
    let out = match decompress_to_vec_zlib_with_limit(data, expected) {
        Ok(out) => out,
        Err(err) if err.status == TINFLStatus::HasMoreOutput => {
            return fail(format!(
                "its image data inflates to more than the {expected} bytes its header implies"
            ));
        }
        Err(err) => {
            return fail(format!(
                "its image data is not a valid zlib stream ({:?})",
                err.status
            ));
        }
    };
    if out.len() != expected {
        return fail(format!(
            "its image data inflates to {} bytes, but {expected} are needed for its size",
            out.len()
        ));
    }
    Ok(out)
}

/// Undoes the row filters in place: each row is a filter type byte and
/// the filtered bytes; the result leaves the type bytes where they were.
fn unfilter(header: &Header, raw: &mut [u8]) -> Result<(), PngError> {
    let row = header.row_bytes();
    let stride = header.filter_stride();
    let mut previous: Option<usize> = None;
    for y in 0..header.height as usize {
        let start = y * (row + 1);
        let kind = raw[start];
        let (done, current) = raw.split_at_mut(start + 1);
        let current = &mut current[..row];
        let above = previous.map(|p| &done[p..p + row]);
        let up = |x: usize| above.map_or(0, |a| a[x]);
        match kind {
            0 => {}
            1 => {
                for x in stride..row {
                    current[x] = current[x].wrapping_add(current[x - stride]);
                }
            }
            2 => {
                for (x, byte) in current.iter_mut().enumerate() {
                    *byte = byte.wrapping_add(up(x));
                }
            }
            3 => {
                for x in 0..row {
                    let left = if x >= stride { current[x - stride] } else { 0 };
                    let mean = ((u16::from(left) + u16::from(up(x))) / 2) as u8;
                    current[x] = current[x].wrapping_add(mean);
                }
            }
            4 => {
                for x in 0..row {
                    let left = if x >= stride { current[x - stride] } else { 0 };
                    let corner = if x >= stride { up(x - stride) } else { 0 };
                    current[x] = current[x].wrapping_add(paeth(left, up(x), corner));
                }
            }
            other => {
                return fail(format!("row {y} has filter type {other}; PNG's are 0 to 4"));
            }
        }
        previous = Some(start + 1);
    }
    Ok(())
}

/// The Paeth predictor: whichever of `a` (left), `b` (up), `c` (upper
/// left) is closest to `a + b − c`, ties in that order.
fn paeth(a: u8, b: u8, c: u8) -> u8 {
    let (ia, ib, ic) = (i16::from(a), i16::from(b), i16::from(c));
    let p = ia + ib - ic;
    let (pa, pb, pc) = ((p - ia).abs(), (p - ib).abs(), (p - ic).abs());
    if pa <= pb && pa <= pc {
        a
    } else if pb <= pc {
        b
    } else {
        c
    }
}

/// The unfiltered rows as RGBA.
fn expand(
    header: &Header,
    raw: &[u8],
    palette: Option<&[[u8; 3]]>,
    transparency: Option<&[u8]>,
) -> Decoded {
    let row = header.row_bytes();
    let (width, height) = (header.width as usize, header.height as usize);
    let channels = header.color_type.channels();
    let depth = header.depth;
    let bits: u8 = if depth == 16 { 16 } else { 8 };
    let opaque: u16 = if bits == 16 { 0xffff } else { 0xff };
    // A sample `k` of the row (counting channels), at the file's depth.
    let sample = |line: &[u8], k: usize| -> u16 {
        match depth {
            16 => u16::from_be_bytes([line[2 * k], line[2 * k + 1]]),
            8 => u16::from(line[k]),
            d => {
                let per_byte = 8 / usize::from(d);
                let byte = line[k / per_byte];
                let shift = 8 - usize::from(d) * (k % per_byte + 1);
                (u16::from(byte) >> shift) & ((1 << d) - 1)
            }
        }
    };
    // Sub-byte greyscale scales exactly to 8 bits (255 is a multiple of 1, 3 and 15).
    let scale = |s: u16| -> u16 {
        match depth {
            1 => s * 255,
            2 => s * 85,
            4 => s * 17,
            _ => s,
        }
    };
    let key = |n: usize| -> Option<Vec<u16>> {
        transparency.filter(|t| t.len() == 2 * n).map(|t| {
            t.chunks(2)
                .map(|c| u16::from_be_bytes([c[0], c[1]]))
                .collect()
        })
    };
    let grey_key = key(1);
    let rgb_key = key(3);
    let mut texels = Vec::with_capacity(width * height);
    for y in 0..height {
        let line = &raw[y * (row + 1) + 1..(y + 1) * (row + 1)];
        for x in 0..width {
            let s = |c: usize| sample(line, x * channels + c);
            let texel = match header.color_type {
                ColorType::Grey => {
                    let raw_grey = s(0);
                    let g = scale(raw_grey);
                    let transparent = grey_key.as_ref().is_some_and(|k| k[0] == raw_grey);
                    [g, g, g, if transparent { 0 } else { opaque }]
                }
                ColorType::GreyAlpha => {
                    let g = s(0);
                    [g, g, g, s(1)]
                }
                ColorType::Rgb => {
                    let (r, g, b) = (s(0), s(1), s(2));
                    let transparent = rgb_key.as_ref().is_some_and(|k| k[..] == [r, g, b]);
                    [r, g, b, if transparent { 0 } else { opaque }]
                }
                ColorType::Rgba => [s(0), s(1), s(2), s(3)],
                ColorType::Palette => {
                    let index = usize::from(s(0));
                    let palette = palette.unwrap_or(&[]);
                    // An index past the palette is an error the spec leaves
                    // to decoders; it reads as opaque black here.
                    let [r, g, b] = palette.get(index).copied().unwrap_or([0, 0, 0]);
                    let a = transparency
                        .and_then(|t| t.get(index).copied())
                        .unwrap_or(0xff);
                    [r, g, b, a].map(u16::from)
                }
            };
            texels.push(texel);
        }
    }
    Decoded {
        width: header.width,
        height: header.height,
        bits,
        color_type: header.color_type,
        texels,
    }
}

/// Encodes RGBA as a PNG (colour type 6, no interlacing), for lightc's
/// own tools and tests: `bits` 8 or 16, each row with filter `filter`
/// (0 to 4), the image data stored in one zlib stream of stored
/// (uncompressed) deflate blocks, so no compressor is needed.
pub fn encode_rgba(width: u32, height: u32, bits: u8, texels: &[[u16; 4]], filter: u8) -> Vec<u8> {
    assert!(bits == 8 || bits == 16, "8- or 16-bit RGBA");
    assert_eq!(
        texels.len(),
        (width * height) as usize,
        "one texel per pixel"
    );
    let bpp = 4 * usize::from(bits / 8);
    let row = width as usize * bpp;
    let mut raw = Vec::with_capacity((row + 1) * height as usize);
    let mut previous = vec![0u8; row];
    for y in 0..height as usize {
        let mut line = Vec::with_capacity(row);
        for texel in &texels[y * width as usize..(y + 1) * width as usize] {
            for &c in texel {
                if bits == 16 {
                    line.extend_from_slice(&c.to_be_bytes());
                } else {
                    line.push(c as u8);
                }
            }
        }
        raw.push(filter);
        for x in 0..row {
            let left = if x >= bpp { line[x - bpp] } else { 0 };
            let up = previous[x];
            let corner = if x >= bpp { previous[x - bpp] } else { 0 };
            let predicted = match filter {
                0 => 0,
                1 => left,
                2 => up,
                3 => ((u16::from(left) + u16::from(up)) / 2) as u8,
                _ => paeth(left, up, corner),
            };
            raw.push(line[x].wrapping_sub(predicted));
        }
        previous = line;
    }
    let mut out = SIGNATURE.to_vec();
    let mut chunk = |kind: &[u8; 4], body: &[u8]| {
        out.extend_from_slice(&(body.len() as u32).to_be_bytes());
        let mut typed = kind.to_vec();
        typed.extend_from_slice(body);
        out.extend_from_slice(&typed);
        out.extend_from_slice(&crc32(&typed).to_be_bytes());
    };
    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend_from_slice(&width.to_be_bytes());
    ihdr.extend_from_slice(&height.to_be_bytes());
    ihdr.extend_from_slice(&[bits, 6, 0, 0, 0]);
    chunk(b"IHDR", &ihdr);
    chunk(b"IDAT", &zlib_stored(&raw));
    chunk(b"IEND", &[]);
    out
}

/// A zlib stream of stored deflate blocks (RFC 1950 and 1951, `BTYPE = 00`).
fn zlib_stored(data: &[u8]) -> Vec<u8> {
    let mut out = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = if data.is_empty() {
        vec![&[]]
    } else {
        data.chunks(0xffff).collect()
    };
    for (k, block) in blocks.iter().enumerate() {
        out.push(u8::from(k + 1 == blocks.len()));
        let len = block.len() as u16;
        out.extend_from_slice(&len.to_le_bytes());
        out.extend_from_slice(&(!len).to_le_bytes());
        out.extend_from_slice(block);
    }
    let (mut a, mut b) = (1u32, 0u32);
    for &byte in data {
        a = (a + u32::from(byte)) % 65521;
        b = (b + a) % 65521;
    }
    out.extend_from_slice(&((b << 16) | a).to_be_bytes());
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc_of_iend_is_the_known_one() {
        // Every PNG ends with IEND's CRC, AE 42 60 82.
        assert_eq!(crc32(b"IEND"), 0xae42_6082);
    }

    #[test]
    fn paeth_follows_the_specification() {
        assert_eq!(paeth(10, 20, 10), 20);
        assert_eq!(paeth(20, 10, 10), 20);
        assert_eq!(paeth(5, 5, 5), 5);
        assert_eq!(paeth(0, 255, 255), 0);
    }

    #[test]
    fn own_encoding_round_trips_every_filter() {
        for bits in [8u8, 16] {
            for filter in 0..5 {
                let max = if bits == 8 { 255u32 } else { 65535 };
                let texels: Vec<[u16; 4]> = (0..35u32)
                    .map(|k| {
                        [k * 37, k * 91 + 3, 7 * k * k, k * 13].map(|c| (c % (max + 1)) as u16)
                    })
                    .collect();
                let png = encode_rgba(7, 5, bits, &texels, filter);
                let decoded = decode(&png).expect("decodes");
                assert_eq!((decoded.width, decoded.height, decoded.bits), (7, 5, bits));
                assert_eq!(decoded.texels, texels, "{bits}-bit, filter {filter}");
            }
        }
    }

    #[test]
    fn corruption_is_refused_with_a_reason() {
        let png = encode_rgba(2, 2, 8, &[[1, 2, 3, 4]; 4], 0);
        let mut bad = png.clone();
        bad[20] ^= 1;
        assert!(decode(&bad).unwrap_err().message.contains("CRC"));
        assert!(
            decode(&png[..png.len() - 5])
                .unwrap_err()
                .message
                .contains("truncated")
        );
        assert!(decode(b"GIF89a").unwrap_err().message.contains("signature"));
    }
}
