#!/usr/bin/env python3
"""Writes the PNG fuzzer's seed corpus (tests/fuzz/corpus/png/): tiny files, one per kind of
path through the reader (8- and 16-bit, grey, grey+alpha, RGB, RGBA, palette with tRNS, Adam7
interlacing, an ancillary text chunk). Made here from zlib and struct, so no data is copied."""

import os
import struct
import zlib


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width, height, depth, colour, raw_rows, extra=b"", interlace=0):
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace)
    data = b"".join(b"\x00" + row for row in raw_rows)  # filter type 0 on every row
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra +
            chunk(b"IDAT", zlib.compress(data, 9)) + chunk(b"IEND", b""))


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "png")
    os.makedirs(out, exist_ok=True)
    seeds = {
        "rgb8.png": png(4, 3, 8, 2, [bytes(range(y * 12, y * 12 + 12)) for y in range(3)]),
        "grey16.png": png(3, 2, 16, 0, [b"\x00\x01\x80\x00\xff\xff", b"\x12\x34\x56\x78\x9a\xbc"]),
        "greyalpha8-text.png": png(2, 2, 8, 4, [b"\x10\xff\x20\x80", b"\x30\x00\x40\x7f"],
                                   extra=chunk(b"tEXt", b"Comment\x00seed")),
        "rgba16.png": png(2, 1, 16, 6, [bytes(range(16))]),
        # 2-bit palette, four entries, the first two partly transparent; 5 x 4 interlaced: the
        # Adam7 passes reorder the rows, so the raw data is written pass by pass below.
        "palette2-trns-adam7.png": None,
    }
    palette = chunk(b"PLTE", bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255]))
    trns = chunk(b"tRNS", bytes([0, 128]))
    # Adam7: seven passes over (x0, y0, dx, dy) lattices, each a small image of its own whose
    # rows of packed 2-bit indices carry their filter byte; empty passes have no rows.
    raw = b""
    for x0, y0, dx, dy in [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4),
                           (1, 0, 2, 2), (0, 1, 1, 2)]:
        w = len(range(x0, 5, dx))
        h = len(range(y0, 4, dy))
        if w and h:
            raw += (b"\x00" + bytes([0b00011011]) * ((w * 2 + 7) // 8)) * h
    ihdr = struct.pack(">IIBBBBB", 5, 4, 2, 3, 0, 0, 1)
    seeds["palette2-trns-adam7.png"] = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + palette +
                                        trns + chunk(b"IDAT", zlib.compress(raw, 9)) +
                                        chunk(b"IEND", b""))
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
