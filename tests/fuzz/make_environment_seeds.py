#!/usr/bin/env python3
"""Writes the seeds of fuzz_environment into corpus/environment/: small valid Radiance .hdr
files (flat and run-length encoded) and OpenEXR files (float and half channels, uncompressed
and ZIP), plus a few broken ones. Built on the test writers in tests/e2e/environment_files.py,
which depend on neither decoder."""
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "e2e"))
import environment_files  # noqa: E402


def texel(x, y):
    return (0.25 + x, 0.5 + y, 2.0)


def rle_hdr_bytes(width, height):
    """A run-length encoded .hdr (new-style RLE: each scanline is 2, 2, width, then the four
    components one after another, as runs and literal spans)."""
    header = f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {height} +X {width}\n".encode()
    out = bytearray(header)
    for y in range(height):
        out += bytes((2, 2, width >> 8, width & 255))
        row = [environment_files.rgbe(*texel(x, y)) for x in range(width)]
        for c in range(4):
            values = [t[c] for t in row]
            half = width // 2
            out += bytes((128 + half, values[0]))  # a run
            out += bytes((width - half,)) + bytes(values[half:])  # a literal span
    return bytes(out)


def exr_zip_bytes(width, height):
    """A ZIPS (one scanline per block) .exr with three half channels."""
    def half(v):
        return struct.pack("<e", v)

    header = environment_files.exr_header(width, height, 1, 2)
    chunks = []
    for y in range(height):
        raw = b"".join(half(texel(x, y)[c]) for c in (2, 1, 0) for x in range(width))
        # OpenEXR's ZIP: bytes split into even and odd halves, then delta-predicted.
        split = raw[0::2] + raw[1::2]
        predicted = bytearray(split[:1])
        for i in range(1, len(split)):
            predicted.append((split[i] - split[i - 1] + 128 + 256) & 255)
        data = zlib.compress(bytes(predicted))
        chunks.append(struct.pack("<ii", y, len(data)) + data)
    return environment_files.exr_file(header, chunks)


def main():
    folder = os.path.join(HERE, "corpus", "environment")
    os.makedirs(folder, exist_ok=True)
    hdr = environment_files.hdr_bytes(4, 2, texel)
    exr = environment_files.exr_bytes(4, 2, texel)
    seeds = {
        "flat_4x2.hdr": hdr,
        "rle_16x2.hdr": rle_hdr_bytes(16, 2),
        "float_4x2.exr": exr,
        "zip_half_8x2.exr": exr_zip_bytes(8, 2),
        "truncated.hdr": hdr[:-5],
        "declares_20000x20000.hdr": environment_files.hdr_bytes(1, 1, declared=(20000, 20000)),
        "truncated.exr": exr[:-7],
        "negative_texel.exr": environment_files.exr_bytes(2, 1, lambda x, y: (-1.0, 0.0, 0.0)),
    }
    for name, data in seeds.items():
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
