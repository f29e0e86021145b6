#!/usr/bin/env python3
"""Writes a Sponza-sized glTF scene for load benchmarks: about 263k triangles in 96 meshes,
24 materials and 70 PNG textures of 1, 2 and 4 megapixels (base colour, normal and
metallic-roughness maps).

The scene is generated, not downloaded, so the numbers in docs/PERFORMANCE.md can be
reproduced anywhere. The textures are smooth gradients with fine noise, so that they compress
(and decode) like photographs rather than like flat colours or white noise.

    scripts/bench/make_large_gltf.py OUT_DIR    # writes OUT_DIR/large.gltf, .bin and PNGs
"""
import array
import json
import math
import os
import random
import struct
import sys
import zlib

GRID_QUADS = 37  # per side: 37 x 37 quads = 2738 triangles per mesh
MESH_COUNT = 96
MATERIAL_COUNT = 24
TEXTURE_COUNT = 70
# Width x height, cycled: 1, 2 and 4 megapixels.
TEXTURE_SIZES = [(1024, 1024), (2048, 1024), (2048, 2048)]


def png_chunk(kind, data):
    return (struct.pack(">I", len(data)) + kind + data +
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def write_png(path, width, height, row_for):
    raw = bytearray()
    for y in range(height):
        raw += b"\x00"  # filter: none (the encoder's choice, not the decoder's cost, varies)
        raw += row_for(y)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(png_chunk(b"IHDR", header))
        f.write(png_chunk(b"IDAT", zlib.compress(bytes(raw), 6)))
        f.write(png_chunk(b"IEND", b""))


def noise_tables(low, span):
    """256-entry byte maps from a random byte to low + (byte % span), one per base level."""
    return [bytes((min(255, base + low + b % span)) for b in range(256)) for base in range(0, 160, 5)]


def texture_writer(kind, width, height, rng):
    tables = noise_tables(0, 24)
    flat = noise_tables(120, 16)[0]
    full = b"\xff" * width

    def colour_row(y):
        noise = os.urandom(width * 3)
        return noise.translate(tables[(y * len(tables)) // height])

    def normal_row(y):
        row = bytearray(width * 3)
        row[0::3] = os.urandom(width).translate(flat)
        row[1::3] = os.urandom(width).translate(flat)
        row[2::3] = full
        return bytes(row)

    def metal_rough_row(y):
        row = bytearray(width * 3)
        row[1::3] = os.urandom(width).translate(tables[(y * len(tables)) // height])
        row[2::3] = os.urandom(width).translate(tables[-1 - (y * len(tables)) // height])
        return bytes(row)

    return {"base": colour_row, "normal": normal_row, "mr": metal_rough_row}[kind]


def grid_mesh(index):
    """A wavy grid patch placed on the walls and floor of a hall, in metres."""
    n = GRID_QUADS
    side = 4.0
    wall = index % 4
    row, column = divmod(index // 4, 6)
    positions, normals, uvs = array.array("f"), array.array("f"), array.array("f")
    for j in range(n + 1):
        for i in range(n + 1):
            u, v = i / n, j / n
            bump = 0.05 * math.sin(9.0 * u + index) * math.cos(7.0 * v)
            a, b = (column + u) * side - 12.0, (row + v) * side
            if wall == 0:
                p, nrm = (a, bump, b - 8.0), (0.0, 1.0, 0.0)
            elif wall == 1:
                p, nrm = (a, b, -8.0 + bump), (0.0, 0.0, 1.0)
            elif wall == 2:
                p, nrm = (-12.0 + bump, b, a), (1.0, 0.0, 0.0)
            else:
                p, nrm = (12.0 - bump, b, a), (-1.0, 0.0, 0.0)
            positions.extend(p)
            normals.extend(nrm)
            uvs.extend((u * 2.0, v * 2.0))
    indices = array.array("I")
    for j in range(n):
        for i in range(n):
            k = j * (n + 1) + i
            indices.extend((k, k + 1, k + n + 2, k, k + n + 2, k + n + 1))
    return positions, normals, uvs, indices


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_large_gltf.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    rng = random.Random(1)

    kinds = ["base", "normal", "mr"]
    images = []
    for t in range(TEXTURE_COUNT):
        width, height = TEXTURE_SIZES[t % len(TEXTURE_SIZES)]
        name = f"texture{t:02d}.png"
        write_png(os.path.join(out, name), width, height,
                  texture_writer(kinds[t % 3], width, height, rng))
        images.append({"uri": name})

    materials = []
    for m in range(MATERIAL_COUNT):
        base, normal, mr = 3 * m, 3 * m + 1, 3 * m + 2
        pbr = {"baseColorTexture": {"index": base}, "metallicFactor": 1.0, "roughnessFactor": 1.0}
        material = {"name": f"material{m}", "pbrMetallicRoughness": pbr}
        if mr < TEXTURE_COUNT:
            pbr["metallicRoughnessTexture"] = {"index": mr}
        else:
            pbr["metallicFactor"] = 0.0
            pbr["roughnessFactor"] = 0.6
        if normal < TEXTURE_COUNT:
            material["normalTexture"] = {"index": normal}
        materials.append(material)

    blob = bytearray()
    views, accessors, meshes, nodes = [], [], [], []

    def add(data, target, component, kind, count, bounds=None):
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data) * 4,
                      "target": target})
        blob.extend(data.tobytes())
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count,
                    "type": kind}
        if bounds:
            accessor["min"], accessor["max"] = bounds
        accessors.append(accessor)
        return len(accessors) - 1

    for index in range(MESH_COUNT):
        positions, normals, uvs, indices = grid_mesh(index)
        count = len(positions) // 3
        lo = [min(positions[c::3]) for c in range(3)]
        hi = [max(positions[c::3]) for c in range(3)]
        attributes = {
            "POSITION": add(positions, 34962, 5126, "VEC3", count, (lo, hi)),
            "NORMAL": add(normals, 34962, 5126, "VEC3", count),
            "TEXCOORD_0": add(uvs, 34962, 5126, "VEC2", count),
        }
        primitive = {"attributes": attributes, "indices": add(indices, 34963, 5125, "SCALAR",
                                                              len(indices)),
                     "material": index % MATERIAL_COUNT}
        meshes.append({"primitives": [primitive]})
        nodes.append({"mesh": index})

    with open(os.path.join(out, "large.bin"), "wb") as f:
        f.write(blob)
    document = {
        "asset": {"version": "2.0", "generator": "shadelab make_large_gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": list(range(MESH_COUNT))}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials,
        "textures": [{"source": i, "sampler": 0} for i in range(TEXTURE_COUNT)],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
        "images": images,
        "buffers": [{"uri": "large.bin", "byteLength": len(blob)}],
        "bufferViews": views,
        "accessors": accessors,
    }
    with open(os.path.join(out, "large.gltf"), "w") as f:
        json.dump(document, f)
    triangles = MESH_COUNT * GRID_QUADS * GRID_QUADS * 2
    print(f"wrote {out}/large.gltf: {triangles} triangles, {MESH_COUNT} meshes, "
          f"{MATERIAL_COUNT} materials, {TEXTURE_COUNT} textures")


if __name__ == "__main__":
    main()
