#!/usr/bin/env python3
"""Draws the Motion Explorer icon: two disks on crossing paths, one path
taken as a ribbon. Writes icons/motion-explorer.svg and PNGs at 48, 128 and
256 pixels, rasterised here (standard library only) so the build needs no
SVG converter. Run it again after changing the drawing; the outputs are
committed."""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "icons")

BG = (0x1f, 0x2a, 0x38)
GRID = (0x33, 0x44, 0x58)
ORANGE = (0xf2, 0x8c, 0x1a)
BLUE = (0x33, 0x80, 0xf2)
RIBBON = (0xe0, 0x3c, 0xc8)
GREEN = (0x4c, 0xd0, 0x6a)
RED = (0xe8, 0x45, 0x45)


def svg():
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="256" height="256" viewBox="0 0 256 256">
  <rect x="8" y="8" width="240" height="240" rx="40" fill="#1f2a38"/>
  <path d="M40 128 H216 M128 40 V216" stroke="#334458" stroke-width="6"/>
  <path d="M40 128 C100 128 110 170 150 190 S200 210 216 216" fill="none" stroke="#e03cc8" stroke-width="12" stroke-linecap="round"/>
  <circle cx="40" cy="128" r="14" fill="#4cd06a"/>
  <circle cx="216" cy="128" r="14" fill="#e84545"/>
  <circle cx="96" cy="128" r="26" fill="#f28c1a"/>
  <circle cx="128" cy="84" r="26" fill="#3380f2"/>
</svg>
"""


def bezier(p0, p1, p2, p3, n=64):
    pts = []
    for i in range(n + 1):
        t = i / n
        a = (1 - t) ** 3
        b = 3 * (1 - t) ** 2 * t
        c = 3 * (1 - t) * t * t
        d = t ** 3
        pts.append((a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0], a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1]))
    return pts


RIBBON_PTS = bezier((40, 128), (100, 128), (110, 170), (150, 190)) + bezier((150, 190), (190, 210), (200, 210), (216, 216))


def seg_dist(p, a, b):
    ax, ay = a
    bx, by = b
    px, py = p
    dx, dy = bx - ax, by - ay
    l2 = dx * dx + dy * dy
    t = 0 if l2 == 0 else max(0, min(1, ((px - ax) * dx + (py - ay) * dy) / l2))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def colour_at(x, y):
    """Colour of the 256-unit drawing at (x, y), or None outside the tile."""
    # rounded rectangle
    r = 40
    cx = min(max(x, 8 + r), 248 - r)
    cy = min(max(y, 8 + r), 248 - r)
    if math.hypot(x - cx, y - cy) > r or not (8 <= x <= 248 and 8 <= y <= 248):
        return None
    c = BG
    if (40 <= x <= 216 and abs(y - 128) <= 3) or (40 <= y <= 216 and abs(x - 128) <= 3):
        c = GRID
    if min(seg_dist((x, y), RIBBON_PTS[i], RIBBON_PTS[i + 1]) for i in range(len(RIBBON_PTS) - 1)) <= 6:
        c = RIBBON
    for (px, py, rad, col) in ((40, 128, 14, GREEN), (216, 128, 14, RED), (96, 128, 26, ORANGE), (128, 84, 26, BLUE)):
        if math.hypot(x - px, y - py) <= rad:
            c = col
    return c


def png(size):
    ss = 3  # supersampling per axis
    rows = []
    for j in range(size):
        row = bytearray([0])
        for i in range(size):
            acc = [0, 0, 0, 0]
            for sj in range(ss):
                for si in range(ss):
                    x = (i + (si + 0.5) / ss) * 256 / size
                    y = (j + (sj + 0.5) / ss) * 256 / size
                    c = colour_at(x, y)
                    if c:
                        acc[0] += c[0]
                        acc[1] += c[1]
                        acc[2] += c[2]
                        acc[3] += 255
            n = ss * ss
            a = acc[3] // n
            if a:
                row += bytes([acc[0] * 255 // acc[3], acc[1] * 255 // acc[3], acc[2] * 255 // acc[3], a])
            else:
                row += bytes([0, 0, 0, 0])
        rows.append(bytes(row))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    raw = b"".join(rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "motion-explorer.svg"), "w") as f:
        f.write(svg())
    for size in (48, 128, 256):
        with open(os.path.join(OUT, f"motion-explorer-{size}.png"), "wb") as f:
            f.write(png(size))


if __name__ == "__main__":
    main()
