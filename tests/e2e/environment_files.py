"""Writers of small environment maps for the tests: Radiance RGBE (.hdr) and uncompressed
scanline OpenEXR (.exr), each written from first principles so the tests depend on neither
decoder they check."""
import math
import struct


def rgbe(r, g, b):
    """One RGBE texel (Ward's shared-exponent encoding)."""
    largest = max(r, g, b)
    if largest < 1e-32:
        return bytes((0, 0, 0, 0))
    mantissa, exponent = math.frexp(largest)
    scale = mantissa * 256.0 / largest
    return bytes((int(r * scale), int(g * scale), int(b * scale), exponent + 128))


def hdr_bytes(width, height, texel=lambda x, y: (1.0, 1.0, 1.0), declared=None):
    """A flat (not run-length encoded) .hdr; `declared` overrides the size in the header."""
    declared_width, declared_height = declared or (width, height)
    header = (f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {declared_height} +X {declared_width}\n")
    pixels = b"".join(rgbe(*texel(x, y)) for y in range(height) for x in range(width))
    return header.encode() + pixels


def _attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr_header(width, height, pixel_type, compression, window=None):
    """The attributes of a scanline .exr with B, G, R channels of `pixel_type` (1: half,
    2: float) and `compression` (0: none, 2: ZIPS), ended by the empty attribute."""
    channels = b"".join(name + b"\0" + struct.pack("<iB3xii", pixel_type, 0, 1, 1)
                        for name in (b"B", b"G", b"R"))
    box = struct.pack("<iiii", *(window or (0, 0, width - 1, height - 1)))
    return b"".join([
        _attribute("channels", "chlist", channels + b"\0"),
        _attribute("compression", "compression", bytes((compression,))),
        _attribute("dataWindow", "box2i", box),
        _attribute("displayWindow", "box2i", box),
        _attribute("lineOrder", "lineOrder", b"\0"),
        _attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0)),
        _attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)),
        _attribute("screenWindowWidth", "float", struct.pack("<f", 1.0)),
    ]) + b"\0"


def exr_file(header, chunks):
    """Magic, version, `header`, the offset table and the scanline `chunks` (one per line)."""
    position = 8 + len(header) + 8 * len(chunks)
    offsets = []
    for chunk in chunks:
        offsets.append(position)
        position += len(chunk)
    return (b"\x76\x2f\x31\x01" + struct.pack("<i", 2) + header +
            struct.pack(f"<{len(chunks)}Q", *offsets) + b"".join(chunks))


def exr_bytes(width, height, texel=lambda x, y: (1.0, 1.0, 1.0), window=None):
    """An uncompressed 32-bit float RGB .exr; `window` overrides the data window's corners."""
    header = exr_header(width, height, 2, 0, window)
    chunks = []
    for y in range(height):
        row = [texel(x, y) for x in range(width)]
        data = b"".join(struct.pack(f"<{width}f", *(t[c] for t in row)) for c in (2, 1, 0))
        chunks.append(struct.pack("<ii", y, len(data)) + data)
    return exr_file(header, chunks)
