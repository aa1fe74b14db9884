#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (fuzz/corpus/<target>/) and the mesh files the
scene target's scenes name (fuzz/scene_meshes/). Run from anywhere; the results are
committed, so this only needs to run again when a seed is added."""
import json
import os
import shutil
import struct
import zlib

FUZZ = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(FUZZ)
CORPUS = os.path.join(FUZZ, "corpus")


def put(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


# --- meshes ------------------------------------------------------------------------

OBJ_TRI = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n"
OBJ_SEEDS = {
    "triangle.obj": OBJ_TRI,
    "quad_colours.obj": "# a coloured quad\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\n"
                        "v 0 1 0 1 1 1\nf 1 2 3 4\n",
    "negative_indices.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -4 -3 -1\n",
    "corner_forms.obj": "o thing\ng part\ns 1\nmtllib a.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\n"
                        "v 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
                        "f 1/1 2/2 3/3\nf 1/1/1 3/3/1 4/2/1\nf 1//1 2//1 4//1\nl 1 2\n",
    "some_coloured.obj": "v 0 0 0 0.5 0.5 0.5\nv 1 0 0\nv 0 1 0\nv 1 1 1 1 0 0\n"
                         "f 1 2 3\nf 2 4 3\n",
    "pentagon.obj": "v 1 0 0\nv 0.309 0.951 0\nv -0.809 0.588 0\nv -0.809 -0.588 0\n"
                    "v 0.309 -0.951 0\nf 1 2 3 4 5\n",
    "exponents.obj": "v 1e-300 -2.5E+3 .5\nv 1.0e2 +3 -0\nv 4 5 6 # comment\nf 1 2 3\r\n",
    "weights_empty_parts.obj": "v 0 0 0 1\nv 1 0 0 0.5\nv 1 1 0\nv 0 1 0\nvt 0 0\n"
                               "f 1// 2// 3//\nf 1/1/ 3/1/ 4/\nf 1// 2//\n",
    "continued_lines.obj": "v 0 0 \\\r\n0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                           "f 1 2 \\\n3 \\\n\n4 # end\n",
}
OFF_TRI = "OFF\n3 1 0\n-1 -1 0\n1 -1 0\n0 1 0\n3 0 1 2\n"
OFF_SEEDS = {
    "triangle.off": OFF_TRI,
    "counts_next_line.off": "OFF\n# comment\n\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
    "counts_same_line.off": "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    "coff_bytes.off": "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                      "0 1 0 0 0 255 255\n3 0 1 2\n",
    "coff_floats.off": "COFF\n3 1 0\n0 0 0 1.0 0.0 0.0\n1 0 0 0.0 1.0 0.0\n"
                       "0 1 0 0.0 0.0 1.0 0.5\n3 0 1 2 0.2 0.3 0.4\n",
    "off_vertex_colours.off": "OFF\n4 2 5\n0 0 0 1 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                              "3 0 1 2\n3 0 2 3 255 0 0\n",
    "tetrahedron.off": "OFF\n4 4 6\n1 1 1\n-1 -1 1\n-1 1 -1\n1 -1 -1\n"
                       "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n",
    "counts_glued.off": "\t OFF4 1 4 # counts glued on\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                        "4 0 1 2 3 1.000 0.000 0.000 0.75\n",
}

PLY_ASCII = ("ply\nformat ascii 1.0\ncomment a triangle\nelement vertex 3\n"
             "property float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
             "-1 -1 0\n1 -1 0\n0 1 0\n3 0 1 2\n")
PLY_COLOURS = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
               "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
               "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 255 255 255\n4 0 1 2 3\n")


PLY_STRIPS = ("ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
              "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
              "end_header\n0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n2 1 0\n9 0 1 2 3 -1 2 3 4 5\n")


def ply_binary_strips():
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
            "property float y\nproperty float z\nelement tristrips 1\n"
            "property list int int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3f", *v) for v in [(0, 0, 0), (0, 1, 0), (1, 0, 0), (1, 1, 0)])
    return head + body + struct.pack("<6i", 5, 0, 1, 2, -1, 3)


def gltf_seeds():
    """One triangle with COLOR_0, a material and two nodes: as .gltf with a data URI,
    and as .glb with its binary chunk."""
    import base64
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    col = struct.pack("<12f", 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1)
    buf = pos + col + struct.pack("<3H", 0, 1, 2) + b"\0\0"

    def doc(buffer):
        return {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                "nodes": [{"name": "parent", "translation": [1, 0, 0], "children": [1]},
                          {"name": "leaf", "mesh": 0, "scale": [2, 2, 2]}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1},
                                            "indices": 2, "material": 0}]}],
                "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1]}}],
                "buffers": [buffer],
                "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                                {"buffer": 0, "byteOffset": 36, "byteLength": 48},
                                {"buffer": 0, "byteOffset": 84, "byteLength": 6}],
                "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3,
                               "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                              {"bufferView": 1, "componentType": 5126, "count": 3,
                               "type": "VEC4"},
                              {"bufferView": 2, "componentType": 5123, "count": 3,
                               "type": "SCALAR"}]}
    uri = "data:application/octet-stream;base64," + base64.b64encode(buf).decode()
    gltf = json.dumps(doc({"byteLength": len(buf), "uri": uri})).encode()
    text = json.dumps(doc({"byteLength": len(buf)})).encode()
    text += b" " * (-len(text) % 4)
    body = (struct.pack("<I4s", len(text), b"JSON") + text +
            struct.pack("<I4s", len(buf), b"BIN\0") + buf)
    glb = struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body
    return [("triangle.gltf", b"G" + gltf), ("triangle.glb", b"B" + glb)]


def ply_binary(endian):
    fmt = "<" if endian == "little" else ">"
    head = ("ply\nformat binary_%s_endian 1.0\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nelement face 1\n"
            "property list uchar int vertex_indices\nend_header\n" % endian).encode()
    body = b"".join(struct.pack(fmt + "3f", *v) for v in [(-1, -1, 0), (1, -1, 0), (0, 1, 0)])
    return head + body + struct.pack(fmt + "B3i", 3, 0, 1, 2)


def ply_binary_double_colours():
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
            "property double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
            "property uchar blue\nproperty uchar alpha\nelement face 1\n"
            "property list uchar uint vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3d4B", *v, 200, 100, 50, 255)
                    for v in [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    return head + body + struct.pack("<B3I", 3, 0, 1, 2)


STL_ASCII = ("solid tri\n facet normal 0 0 1\n  outer loop\n   vertex -1 -1 0\n   vertex 1 -1 0\n"
             "   vertex 0 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n"
             "   vertex 1 -1 0\n   vertex 1 1 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid tri\n")


def stl_binary(coloured=False):
    header = (b"COLOR=\x80\x80\x80\xff" if coloured else b"binary stl").ljust(80, b" ")
    facets = [((0, 0, 1), (-1, -1, 0), (1, -1, 0), (0, 1, 0)),
              ((0, 0, 1), (1, -1, 0), (1, 1, 0), (0, 1, 0))]
    out = header + struct.pack("<I", len(facets))
    for i, f in enumerate(facets):
        out += b"".join(struct.pack("<3f", *v) for v in f)
        out += struct.pack("<H", (0x8000 | (31 << (5 * i))) if coloured else 0)
    return out


# --- PNG ---------------------------------------------------------------------------

def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(
        ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


def png(width, height, depth, colour, pixel, extra=b"", interlace=0):
    """pixel(x, y) -> tuple of samples. Rows use each of the five filters in turn."""
    n = CHANNELS[colour]
    bpp = max(1, n * depth // 8)

    def scanlines(xs, ys):
        raw = b""
        for row_i, y in enumerate(ys):
            bits = []
            for x in xs:
                bits += list(pixel(x, y))
            if depth < 8:
                row, acc, filled = bytearray(), 0, 0
                for v in bits:
                    acc = (acc << depth) | v
                    filled += depth
                    if filled == 8:
                        row.append(acc)
                        acc, filled = 0, 0
                if filled:
                    row.append(acc << (8 - filled))
            elif depth == 8:
                row = bytearray(bits)
            else:
                row = bytearray(b"".join(struct.pack(">H", v) for v in bits))
            ftype = row_i % 5 if depth >= 8 else 0
            prev = raw_rows[-1] if raw_rows else bytearray(len(row))
            out = bytearray()
            for i, b in enumerate(row):
                a = row[i - bpp] if i >= bpp else 0
                up = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                if ftype == 0:
                    p = 0
                elif ftype == 1:
                    p = a
                elif ftype == 2:
                    p = up
                elif ftype == 3:
                    p = (a + up) // 2
                else:
                    pa, pb, pc = abs(up - c), abs(a - c), abs(a + up - 2 * c)
                    p = a if pa <= pb and pa <= pc else (up if pb <= pc else c)
                out.append((b - p) & 0xFF)
            raw_rows.append(row)
            raw += bytes([ftype]) + bytes(out)
        return raw

    raw = b""
    if interlace:
        passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4),
                  (1, 0, 2, 2), (0, 1, 1, 2)]
        for x0, y0, dx, dy in passes:
            xs, ys = list(range(x0, width, dx)), list(range(y0, height, dy))
            if xs and ys:
                raw_rows = []
                raw += scanlines(xs, ys)
    else:
        raw_rows = []
        raw = scanlines(list(range(width)), list(range(height)))
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + extra +
            png_chunk(b"IDAT", zlib.compress(raw, 9)) + png_chunk(b"IEND", b""))


def png_seeds():
    w, h = 5, 4
    m8, m16 = 255, 65535
    g = lambda x, y, m: (x * 53 + y * 31) * m // 400
    yield "grey8.png", png(w, h, 8, 0, lambda x, y: (g(x, y, m8),))
    yield "grey16.png", png(w, h, 16, 0, lambda x, y: (g(x, y, m16),))
    yield "grey1.png", png(9, 3, 1, 0, lambda x, y: ((x + y) % 2,))
    yield "grey4.png", png(w, h, 4, 0, lambda x, y: ((x + y * w) % 16,))
    yield "grey_alpha8.png", png(w, h, 8, 4, lambda x, y: (g(x, y, m8), 255 - x * 40))
    yield "rgb8.png", png(w, h, 8, 2, lambda x, y: (x * 60, y * 80, 128))
    yield "rgb16.png", png(w, h, 16, 2, lambda x, y: (x * 16000, y * 20000, 40000))
    yield "rgba8.png", png(w, h, 8, 6, lambda x, y: (x * 60, y * 80, 128, 255 - x * y * 10))
    yield "rgba16.png", png(w, h, 16, 6, lambda x, y: (x * 16000, y * 20000, 1, 65535 - x))
    palette = png_chunk(b"PLTE", bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 9, 9]))
    yield "palette8.png", png(w, h, 8, 3, lambda x, y: ((x + y) % 4,), extra=palette)
    trns = png_chunk(b"tRNS", bytes([255, 128, 0]))
    yield "palette2_trns.png", png(w, h, 2, 3, lambda x, y: ((x * y) % 4,),
                                   extra=palette + trns)
    yield "rgb8_interlaced.png", png(9, 9, 8, 2, lambda x, y: (x * 28, y * 28, 7), interlace=1)
    gama = png_chunk(b"gAMA", struct.pack(">I", 45455)) + png_chunk(b"tEXt", b"k\0v")
    yield "rgb8_ancillary.png", png(2, 2, 8, 2, lambda x, y: (x * 255, y * 255, 0), extra=gama)
    # Rows longer than the fast path's 16-byte steps (PngFastDecoder.hpp), runs and ramps.
    yield "rgb8_wide.png", png(37, 10, 8, 2, lambda x, y: ((x // 4) * 25, x * y % 256, 200))
    yield "rgba8_wide.png", png(23, 10, 8, 6, lambda x, y: (x * 11, (x // 3) * 30, y, 255 - x))
    # The same stream cut into IDAT chunks of 7 bytes.
    one = png(19, 6, 8, 2, lambda x, y: (x * 13, y * 40, (x * y) % 256))
    at = one.index(b"IDAT") - 4
    length = struct.unpack(">I", one[at:at + 4])[0]
    stream = one[at + 8:at + 8 + length]
    split = b"".join(png_chunk(b"IDAT", stream[i:i + 7]) for i in range(0, len(stream), 7))
    yield "rgb8_split_idat.png", one[:at] + split + one[at + 12 + length:]


# --- EXR (uncompressed scanlines; the attribute set every reader requires) ----------

def exr_attr(name, kind, data):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(data)) + data


def exr(width, height, channels, pixel, compression=0):
    """channels: [(name, type)] with type 1 half, 2 float, 0 uint. pixel(c, x, y) -> value."""
    channels = sorted(channels)
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", t, 0, 1, 1)
                      for n, t in channels) + b"\0"
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = (exr_attr("channels", "chlist", chlist) +
              exr_attr("compression", "compression", bytes([compression])) +
              exr_attr("dataWindow", "box2i", box) + exr_attr("displayWindow", "box2i", box) +
              exr_attr("lineOrder", "lineOrder", b"\0") +
              exr_attr("pixelAspectRatio", "float", struct.pack("<f", 1.0)) +
              exr_attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0)) +
              exr_attr("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0")
    start = 8 + len(header) + 8 * height
    chunks, offsets = b"", b""
    for y in range(height):
        line = b""
        for name, t in channels:
            fmt = {0: "<I", 1: "<e", 2: "<f"}[t]
            for x in range(width):
                v = pixel(name, x, y)
                line += struct.pack(fmt, int(v) if t == 0 else v)
        offsets += struct.pack("<Q", start + len(chunks))
        chunks += struct.pack("<ii", y, len(line)) + line
    return b"\x76\x2f\x31\x01" + struct.pack("<I", 2) + header + offsets + chunks


def exr_seeds():
    value = lambda c, x, y: {"R": x / 4, "G": y / 3, "B": 0.5, "A": 1 - x / 8, "Y": (x + y) / 8}[c]
    for t, tn in [(1, "half"), (2, "float")]:
        yield "rgb_%s.exr" % tn, exr(4, 3, [("R", t), ("G", t), ("B", t)], value)
        yield "rgba_%s.exr" % tn, exr(4, 3, [("R", t), ("G", t), ("B", t), ("A", t)], value)
        yield "y_%s.exr" % tn, exr(4, 3, [("Y", t)], value)
        yield "ya_%s.exr" % tn, exr(4, 3, [("Y", t), ("A", t)], value)
    yield "rgba_mixed.exr", exr(3, 2, [("R", 1), ("G", 2), ("B", 1), ("A", 2)], value)
    # With the triangle-id channel (docs/metrics.md, "Input"): UINT, id + 1, 0 for none.
    ids = lambda c, x, y: ((0 if x == 0 else x * 3 + y) if c == "phongdiff.triangle"
                           else value(c, x, y))
    yield "rgba_ids.exr", exr(4, 3, [("R", 2), ("G", 2), ("B", 2), ("A", 2),
                                     ("phongdiff.triangle", 0)], ids)
    yield "ya_ids.exr", exr(4, 3, [("Y", 1), ("A", 1), ("phongdiff.triangle", 0)], ids)


# --- scenes --------------------------------------------------------------------------

def scene(mesh, **extra):
    s = {"mesh": mesh, "material": {"ka": 0.1, "kd": 0.7, "ks": 0.5, "n": 20},
         "camera": {"eye": [0.3, 0.4, 4], "lookat": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 40},
         "image": {"width": 32, "height": 24, "background": [0.1, 0.1, 0.2]},
         "ambient": [0.2, 0.2, 0.2],
         "lights": [{"position": [3, 4, 5], "intensity": [1, 1, 1]}]}
    s.update(extra)
    return json.dumps(s, indent=1)


def scene_seeds():
    for name in ["mesh.obj", "mesh.off", "mesh.ply", "mesh_binary.ply", "mesh.stl",
                 "mesh_binary.stl"]:
        yield "file_" + name.replace(".", "_") + ".json", scene({"file": name})
    yield "file_coloured.json", scene({"file": "mesh.obj", "color": [0.9, 0.2, 0.1]})
    prims = [{"primitive": "uv_sphere", "rings": 6, "segments": 8, "radius": 1.5},
             {"primitive": "icosphere", "subdivisions": 1, "radius": 1},
             {"primitive": "torus", "major_radius": 1, "minor_radius": 0.3, "rings": 8,
              "segments": 6},
             {"primitive": "plane", "size": 3, "subdivisions": 2},
             {"primitive": "cube", "size": 1, "color": [0.5, 0.5, 1]}]
    for p in prims:
        yield "primitive_%s.json" % p["primitive"], scene(p)
    yield "seed_camera.json", scene(
        {"primitive": "cube"}, camera={"eye": [1, 2, 6], "lookat": [0, 0, 0], "up": [0, 1, 0],
                                       "focal": 35, "sensor": [36, 24], "near": 0.5, "far": 20})
    yield "objects_transforms.json", json.dumps({
        "name": "objects", "description": "two objects, one with the default material",
        "material": {"ka": [0.1, 0.2, 0.3], "kd": 0.6, "ks": [1, 1, 0.5], "n": 0},
        "objects": [
            {"name": "floor", "mesh": {"primitive": "plane", "size": 4},
             "transform": {"translate": [0, -1, 0]}},
            {"mesh": {"file": "mesh.off"},
             "material": {"ka": 0, "kd": 1, "ks": 2, "n": 1000},
             "transform": {"scale": [1, 2, 0.5], "rotate_deg": [30, 45, 60],
                           "translate": [0.1, 0, 0]}}],
        "camera": {"eye": [0, 1, 5], "lookat": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 50},
        "image": {"width": 16, "height": 16},
        "ambient": [0, 0, 0],
        "lights": [{"position": [0, 5, 0], "intensity": [1, 0.5, 0.2],
                    "attenuation": [1, 0.1, 0.01]},
                   {"position": [-3, 1, 2], "intensity": [0.2, 0.2, 0.2]}]}, indent=1)
    yield "no_lights.json", scene({"primitive": "icosphere", "subdivisions": 0}, lights=[])


def main():
    shutil.rmtree(CORPUS, ignore_errors=True)
    meshes = os.path.join(FUZZ, "scene_meshes")
    shutil.rmtree(meshes, ignore_errors=True)
    os.makedirs(meshes)
    scene_meshes = {"mesh.obj": OBJ_SEEDS["quad_colours.obj"], "mesh.off": OFF_SEEDS["tetrahedron.off"],
                    "mesh.ply": PLY_COLOURS, "mesh_binary.ply": ply_binary("little"),
                    "mesh.stl": STL_ASCII, "mesh_binary.stl": stl_binary()}
    for name, data in scene_meshes.items():
        with open(os.path.join(meshes, name), "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
    hard = os.path.join(ROOT, "data", "hard")
    for name in sorted(os.listdir(hard)):
        if name.endswith(".obj"):
            shutil.copy(os.path.join(hard, name), meshes)

    for name, text in OBJ_SEEDS.items():
        put("obj_reader", name, text)
    for name, text in OFF_SEEDS.items():
        put("off_reader", name, text)
    # mesh_import: the first byte picks the extension: 'G' .gltf, 'B' .glb, else even
    # .ply, odd .stl ('P', 'S').
    for name, data in gltf_seeds():
        put("mesh_import", name, data)
    plys = {"ascii.ply": PLY_ASCII, "ascii_colours.ply": PLY_COLOURS,
            "binary_le.ply": ply_binary("little"), "binary_be.ply": ply_binary("big"),
            "binary_double_rgba.ply": ply_binary_double_colours(), "ascii_strips.ply": PLY_STRIPS,
            "binary_strips.ply": ply_binary_strips()}
    stls = {"ascii.stl": STL_ASCII, "binary.stl": stl_binary(),
            "binary_colour.stl": stl_binary(True)}
    for name, data in plys.items():
        put("mesh_import", name, b"P" + (data.encode() if isinstance(data, str) else data))
    for name, data in stls.items():
        put("mesh_import", name, b"S" + (data.encode() if isinstance(data, str) else data))
    for name, data in png_seeds():
        put("png_reader", name, data)
    for name, data in exr_seeds():
        put("exr_reader", name, data)
    # The repository's scenes as they are (data/hard's name the .obj files copied above).
    for d in [os.path.join(ROOT, "data", "scenes"), hard]:
        for name in sorted(os.listdir(d)):
            if name.endswith(".json"):
                with open(os.path.join(d, name), "rb") as f:
                    put("scene_loader", name, f.read())
    for name, text in scene_seeds():
        put("scene_loader", name, text)


if __name__ == "__main__":
    main()
