"""Shared helpers for shadelab's end-to-end tests: running the binary, reading its images."""
import os
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

BINARY = None  # set by main() from argv[1]
SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


# The tests' mesh cache lives in a folder of their own, never in the user's ~/.cache.
CACHE_HOME = tempfile.mkdtemp(prefix="shadelab-test-cache-")


def test_environment(extra=None):
    env = dict(os.environ, XDG_CACHE_HOME=CACHE_HOME)
    env.update(extra or {})
    return env


def run(*args, timeout=300, env=None, cwd=None):
    """Runs shadelab with `args`; returns the CompletedProcess (text output)."""
    return subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=timeout,
                          env=env or test_environment(), cwd=cwd)


def read_pfm(path):
    """Returns (width, height, rows) with rows[y][x] = (r, g, b), top row first."""
    with open(path, "rb") as f:
        data = f.read()
    header = []
    offset = 0
    while len(header) < 4:  # "PF", width, height, scale: whitespace separated
        while data[offset:offset + 1].isspace():
            offset += 1
        start = offset
        while not data[offset:offset + 1].isspace():
            offset += 1
        header.append(data[start:offset].decode())
    offset += 1
    assert header[0] == "PF", header
    width, height, scale = int(header[1]), int(header[2]), float(header[3])
    fmt = "<" if scale < 0 else ">"
    floats = struct.unpack(fmt + "f" * (width * height * 3), data[offset:offset + width * height * 12])
    rows = []
    for y in range(height):
        row = floats[y * width * 3:(y + 1) * width * 3]
        rows.append([row[x * 3:x * 3 + 3] for x in range(width)])
    rows.reverse()  # PFM stores the bottom row first
    return width, height, rows


def read_png(path):
    """Decodes an 8-bit RGB/RGBA non-interlaced PNG: returns (width, height, rows of tuples)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG file"
    offset = 8
    idat = b""
    while offset < len(data):
        length, kind = struct.unpack(">I4s", data[offset:offset + 8])
        body = data[offset + 8:offset + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and color in (2, 6) and interlace == 0, (depth, color, interlace)
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        offset += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows = []
    previous = bytearray(stride)
    position = 0
    for _ in range(height):
        filter_type = raw[position]
        line = bytearray(raw[position + 1:position + 1 + stride])
        position += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            up_left = previous[i - channels] if i >= channels else 0
            if filter_type == 1:
                line[i] = (line[i] + left) & 255
            elif filter_type == 2:
                line[i] = (line[i] + up) & 255
            elif filter_type == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif filter_type == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                predictor = left if pa <= pb and pa <= pc else (up if pb <= pc else up_left)
                line[i] = (line[i] + predictor) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def srgb_encode(linear):
    linear = min(max(linear, 0.0), 1.0)
    return 12.92 * linear if linear <= 0.0031308 else 1.055 * linear ** (1 / 2.4) - 0.055


class TempDirTestCase(unittest.TestCase):
    def setUp(self):
        self._temp = tempfile.TemporaryDirectory(prefix="shadelab-test-")
        self.temp = self._temp.name

    def tearDown(self):
        self._temp.cleanup()

    def path(self, name):
        return os.path.join(self.temp, name)


def main():
    global BINARY
    BINARY = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
