#!/usr/bin/env python3
"""Mean and largest absolute difference of two 8-bit PNG images (RGB channels, in [0, 1]).

    python3 tools/image_difference.py a.png b.png

Only the standard library: reads the non-interlaced 8-bit RGB/RGBA PNGs facetray writes."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG file")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        sys.exit(f"{path}: only 8-bit RGB or RGBA PNGs without interlacing are read")
    channels = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up, corner = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(line)
        previous = line
    return width, height, channels, rows


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: image_difference.py A.png B.png")
    (wa, ha, ca, a), (wb, hb, cb, b) = read_png(sys.argv[1]), read_png(sys.argv[2])
    if (wa, ha) != (wb, hb):
        sys.exit(f"the images differ in size: {wa}x{ha} and {wb}x{hb}")
    total, largest = 0, 0
    for ra, rb in zip(a, b):
        for x in range(wa):
            for c in range(3):
                d = abs(ra[x * ca + c] - rb[x * cb + c])
                total += d
                largest = max(largest, d)
    print(f"mean {total / (wa * ha * 3 * 255):.5f} max {largest / 255:.4f}")


if __name__ == "__main__":
    main()
