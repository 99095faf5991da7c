#!/usr/bin/env python3
"""Writes the PNG decoder's fixtures: PNG files and, beside each, the RGBA
it must decode to (NAME.rgba: width and height as two big-endian u32,
the bit depth as one byte, then 4 big-endian u16 per pixel, row 0 first).

Python's standard library only (zlib, struct): an encoder independent of
lightc's decoder and of the `png` crate. Every colour type and bit depth,
every row filter (chosen per row), several IDAT chunks, ancillary chunks
to skip, a palette with transparency, and three files that must be
refused (interlaced, a bad CRC, truncated).

Run from anywhere: python3 tests/in/png/make.py
"""

import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    if pb <= pc:
        return b
    return c


def filter_rows(rows, stride, filters):
    """Filters each row (bytes) with its filter type; returns the stream."""
    out = bytearray()
    previous = bytes(len(rows[0]))
    for y, row in enumerate(rows):
        kind = filters[y % len(filters)]
        out.append(kind)
        for x, value in enumerate(row):
            left = row[x - stride] if x >= stride else 0
            up = previous[x]
            corner = previous[x - stride] if x >= stride else 0
            predicted = [0, left, up, (left + up) // 2, paeth(left, up, corner)][kind]
            out.append((value - predicted) & 0xFF)
        previous = row
    return bytes(out)


def pack_samples(samples, depth):
    """Packs one row's samples at `depth` bits, MSB first."""
    if depth == 16:
        return b"".join(struct.pack(">H", s) for s in samples)
    if depth == 8:
        return bytes(samples)
    out = bytearray()
    per_byte = 8 // depth
    for k in range(0, len(samples), per_byte):
        byte = 0
        for n, s in enumerate(samples[k:k + per_byte]):
            byte |= s << (8 - depth * (n + 1))
        out.append(byte)
    return bytes(out)


def write(name, width, height, depth, colour, samples, expected, filters=(0, 1, 2, 3, 4),
          extra=(), idat_pieces=1, level=6, interlace=0):
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    rows = [pack_samples(samples[y * width * channels:(y + 1) * width * channels], depth)
            for y in range(height)]
    stride = max(1, channels * depth // 8)
    data = zlib.compress(filter_rows(rows, stride, filters), level)
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace))
    png += chunk(b"gAMA", struct.pack(">I", 45455))
    for kind, body in extra:
        png += chunk(kind, body)
    piece = max(1, len(data) // idat_pieces + 1)
    for k in range(0, len(data), piece):
        png += chunk(b"IDAT", data[k:k + piece])
    png += chunk(b"tEXt", b"Comment\x00lightc fixture")
    png += chunk(b"IEND", b"")
    with open(os.path.join(HERE, name + ".png"), "wb") as f:
        f.write(png)
    if expected is not None:
        bits = 16 if depth == 16 else 8
        with open(os.path.join(HERE, name + ".rgba"), "wb") as f:
            f.write(struct.pack(">IIB", width, height, bits))
            for texel in expected:
                f.write(struct.pack(">HHHH", *texel))
    return png


def pattern(width, height, channels, maximum, seed):
    """Deterministic samples, varied enough to exercise every filter."""
    out = []
    state = seed
    for k in range(width * height * channels):
        state = (state * 1103515245 + 12345) & 0x7FFFFFFF
        smooth = (k * 7 + (k // (width * channels)) * 13) % (maximum + 1)
        out.append(smooth if k % 3 else state % (maximum + 1))
    return out


def main():
    w, h = 13, 7
    # Greyscale at every depth; sub-byte depths scale exactly to 8 bits.
    for depth in (1, 2, 4, 8, 16):
        maximum = (1 << depth) - 1
        s = pattern(w, h, 1, maximum, depth)
        scale = {1: 255, 2: 85, 4: 17}.get(depth, 1)
        opaque = 65535 if depth == 16 else 255
        expected = [(v * scale, v * scale, v * scale, opaque) for v in s]
        write("grey%d" % depth, w, h, depth, 0, s, expected)
    # Grey with a tRNS key: the key value becomes transparent.
    s = pattern(w, h, 1, 255, 5)
    key = s[4]
    expected = [(v, v, v, 0 if v == key else 255) for v in s]
    write("grey8_trns", w, h, 8, 0, s, expected, extra=[(b"tRNS", struct.pack(">H", key))])
    # RGB, grey+alpha and RGBA at 8 and 16 bits.
    for depth in (8, 16):
        maximum = (1 << depth) - 1
        s = pattern(w, h, 3, maximum, 11)
        expected = [(s[3 * k], s[3 * k + 1], s[3 * k + 2], maximum) for k in range(w * h)]
        write("rgb%d" % depth, w, h, depth, 2, s, expected, idat_pieces=3)
        s = pattern(w, h, 2, maximum, 17)
        expected = [(s[2 * k], s[2 * k], s[2 * k], s[2 * k + 1]) for k in range(w * h)]
        write("grey_alpha%d" % depth, w, h, depth, 4, s, expected, filters=(4, 3, 2, 1, 0))
        s = pattern(w, h, 4, maximum, 23)
        expected = [tuple(s[4 * k:4 * k + 4]) for k in range(w * h)]
        write("rgba%d" % depth, w, h, depth, 6, s, expected, level=9)
    # Palettes at 2, 4 and 8 bits, with per-entry alpha for the first entries.
    for depth in (2, 4, 8):
        entries = min(1 << depth, 40)
        palette = [((37 * n) % 256, (91 * n + 7) % 256, (13 * n * n) % 256) for n in range(entries)]
        alpha = [(255 - 31 * n) % 256 for n in range(min(entries, 5))]
        s = [v % entries for v in pattern(w, h, 1, (1 << depth) - 1, 29)]
        expected = [palette[i] + (alpha[i] if i < len(alpha) else 255,) for i in s]
        expected = [tuple(c for c in t) for t in expected]
        write("palette%d" % depth, w, h, depth, 3, s, expected,
              extra=[(b"PLTE", bytes(c for rgb in palette for c in rgb)), (b"tRNS", bytes(alpha))])
    # Files that must be refused.
    s = pattern(4, 4, 4, 255, 3)
    write("interlaced", 4, 4, 8, 6, s, None, interlace=1)
    good = write("bad_crc", 4, 4, 8, 6, s, None)
    bad = bytearray(good)
    bad[30] ^= 0x40  # inside IHDR's body... or the next chunk; either CRC breaks
    with open(os.path.join(HERE, "bad_crc.png"), "wb") as f:
        f.write(bytes(bad))
    with open(os.path.join(HERE, "truncated.png"), "wb") as f:
        f.write(good[:len(good) - 30])


if __name__ == "__main__":
    main()
