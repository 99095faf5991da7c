#!/usr/bin/env python3
"""Writes the texture maps of specs/tiles.ron: a tiled floor's colour map
(sRGB) and its tangent-space normal map (linear), both 8-bit RGB PNGs,
128 x 128, from one height field. Python's standard library only.

The height field is 4 x 4 tiles with bevelled edges and a faint grain;
the colour map shades each tile its own terracotta or sand tone with the
same grain, darker in the joints; the normal map is the height field's
gradient in lightc's tangent frame (red along +u, green along B, which
points up the image, towards row 0).

Run from anywhere: python3 specs/maps/make.py
"""

import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 128
TILES = 4


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def write_rgb(name, rows):
    raw = b"".join(b"\x00" + bytes(row) for row in rows)
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(png)


def grain(x, y):
    """A smooth deterministic noise in [0, 1]."""
    v = math.sin(0.37 * x + 1.7 * math.sin(0.11 * y)) * math.cos(0.29 * y - 1.3 * math.sin(0.13 * x))
    return 0.5 + 0.5 * v


def height(x, y):
    """Tile height in [0, 1]: 1 on a tile's face, falling to 0 in the joints."""
    cell = SIZE / TILES
    fx = (x % cell) / cell
    fy = (y % cell) / cell
    edge = min(fx, 1.0 - fx, fy, 1.0 - fy)
    bevel = min(1.0, edge / 0.08)
    return bevel * (0.92 + 0.08 * grain(x, y))


def main():
    colour_rows = []
    normal_rows = []
    strength = 6.0
    for y in range(SIZE):
        colour = []
        normal = []
        for x in range(SIZE):
            tile = (x * TILES // SIZE) + (y * TILES // SIZE)
            base = (0.72, 0.36, 0.22) if tile % 2 == 0 else (0.78, 0.68, 0.48)
            h = height(x + 0.5, y + 0.5)
            shade = (0.35 + 0.65 * h) * (0.85 + 0.15 * grain(2 * x, 3 * y))
            colour += [round(255 * min(1.0, c * shade)) for c in base]
            # Central differences; +u is +x (columns), B is towards row 0.
            du = (height(x + 1.5, y + 0.5) - height(x - 0.5, y + 0.5)) / 2.0
            drow = (height(x + 0.5, y + 1.5) - height(x + 0.5, y - 0.5)) / 2.0
            n = (-strength * du, strength * drow, 1.0)
            length = math.sqrt(sum(c * c for c in n))
            normal += [round(255 * (0.5 + 0.5 * c / length)) for c in n]
        colour_rows.append(colour)
        normal_rows.append(normal)
    write_rgb("tiles_diffuse.png", colour_rows)
    write_rgb("tiles_normal.png", normal_rows)


if __name__ == "__main__":
    main()
