#!/usr/bin/env python3
"""A course-style Phong renderer, written apart from phongdiff to test `phongdiff diagnose`.

It shares no code with phongdiff: it reads the same scene JSON (inline meshes and OBJ
files, objects, transforms, both camera forms, lights with attenuation), projects with
its own pinhole camera, rasterizes with bounding-box barycentrics at pixel centres (edges
inclusive, so coverage differs from phongdiff's fill rule on edges), interpolates in
double, shades with its own Phong and writes an 8-bit RGB PNG. Each --mistake switches on
one common implementation mistake (the names of docs/diagnose.md).

    course_renderer.py SCENE.json OUT.png [--size WxH] [--shader phong|gouraud|flat]
                       [--mistake NAME]...
"""
import argparse
import json
import math
import os
import struct
import sys
import zlib

import numpy as np

MISTAKES = {
    "mirror_x", "flip_y", "painter", "affine", "unclamped", "wrap", "per_face_lighting",
    "other_shading", "no_ambient", "no_diffuse", "no_specular", "specular_no_gate", "blinn",
    "normals_flipped", "swap_rb", "gamma",
}


def rgb(value, default):
    if value is None:
        return np.array(default, dtype=float)
    if isinstance(value, (int, float)):
        return np.array([value] * 3, dtype=float)
    return np.array(value, dtype=float)


def read_obj(path):
    positions, colours, triangles = [], [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                positions.append([float(x) for x in parts[1:4]])
                if len(parts) >= 7:
                    colours.append([float(x) for x in parts[4:7]])
            elif parts[0] == "f":
                idx = []
                for p in parts[1:]:
                    i = int(p.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(positions) + i)
                for k in range(1, len(idx) - 1):
                    triangles.append([idx[0], idx[k], idx[k + 1]])
    cols = np.array(colours) if len(colours) == len(positions) else None
    return np.array(positions, dtype=float), cols, np.array(triangles, dtype=np.int64)


def rotation(deg):
    rx, ry, rz = (math.radians(a) for a in deg)
    cx, sx, cy, sy, cz, sz = (math.cos(rx), math.sin(rx), math.cos(ry), math.sin(ry),
                              math.cos(rz), math.sin(rz))
    mx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    my = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    mz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return mz @ my @ mx


def load_object(spec, default_material, base_dir):
    mesh = spec["mesh"]
    if "file" in mesh:
        positions, colours, triangles = read_obj(os.path.join(base_dir, mesh["file"]))
    elif "vertices" in mesh:
        positions = np.array(mesh["vertices"], dtype=float)
        triangles = np.array(mesh["triangles"], dtype=np.int64)
        colours = np.array(mesh["colors"], dtype=float) if "colors" in mesh else None
    else:
        sys.exit("course_renderer: only inline and OBJ meshes (no primitives)")
    if "color" in mesh:
        colours = np.tile(np.array(mesh["color"], dtype=float), (len(positions), 1))
    if colours is None:
        colours = np.ones_like(positions)
    t = spec.get("transform", {})
    scale = rgb(t.get("scale"), [1, 1, 1])
    positions = (rotation(t.get("rotate_deg", [0, 0, 0])) @ (positions * scale).T).T
    positions = positions + np.array(t.get("translate", [0, 0, 0]), dtype=float)
    m = spec.get("material", default_material)
    material = {k: rgb(m[k], None) for k in ("ka", "kd", "ks")}
    material["n"] = float(m["n"])
    return {"p": positions, "c": colours, "t": triangles, "m": material}


def vertex_normals(p, t):
    face = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    n = np.zeros_like(p)
    for k in range(3):
        np.add.at(n, t[:, k], face)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.where(length > 0, n / np.maximum(length, 1e-300), 0.0)


def normalize(v):
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(length > 0, v / np.maximum(length, 1e-300), 0.0)


def phong(p, n, c, mat, scene, eye, mistakes):
    """I at points p (k x 3) with unit normals n and colours c."""
    ia = np.array(scene["ambient"], dtype=float)
    out = np.zeros_like(p)
    if "no_ambient" not in mistakes:
        out += mat["ka"] * ia * c
    v = normalize(eye - p)
    for light in scene["lights"]:
        to_light = np.array(light["position"], dtype=float) - p
        d = np.linalg.norm(to_light, axis=1, keepdims=True)
        l = to_light / np.maximum(d, 1e-300)
        kc, kl, kq = light.get("attenuation", [1, 0, 0])
        att = 1.0 / np.maximum(kc + kl * d + kq * d * d, 1e-20)
        ndotl = np.sum(n * l, axis=1, keepdims=True)
        term = np.zeros_like(p)
        if "no_diffuse" not in mistakes:
            term += mat["kd"] * c * np.maximum(ndotl, 0)
        if "no_specular" not in mistakes:
            if "blinn" in mistakes:
                cos = np.sum(n * normalize(l + v), axis=1, keepdims=True)
            else:
                r = 2 * ndotl * n - l
                cos = np.sum(r * v, axis=1, keepdims=True)
            spec = np.maximum(cos, 0) ** mat["n"] if mat["n"] != 0 else np.ones_like(cos)
            gate = np.ones_like(ndotl) if "specular_no_gate" in mistakes else (ndotl > 0)
            term += mat["ks"] * spec * gate
        out += att * np.array(light["intensity"], dtype=float) * term
    return out if ("unclamped" in mistakes or "wrap" in mistakes) else np.clip(out, 0, 1)


def camera(scene, width, height):
    cam = scene["camera"]
    eye, lookat, up = (np.array(cam[k], dtype=float) for k in ("eye", "lookat", "up"))
    f = normalize(lookat - eye)
    s = normalize(np.cross(f, up))
    u = np.cross(s, f)
    if "fovy_deg" in cam:
        ty = math.tan(math.radians(cam["fovy_deg"]) / 2)
        tx = ty * width / height
    else:
        tx = cam["sensor"][0] / (2 * cam["focal"])
        ty = cam["sensor"][1] / (2 * cam["focal"])
    return eye, f, s, u, tx, ty


def render(scene, base_dir, width, height, shader, mistakes):
    if "other_shading" in mistakes:
        shader = "phong" if shader == "gouraud" else "gouraud"
    if "per_face_lighting" in mistakes:
        shader = "flat"
    specs = scene["objects"] if "objects" in scene else [
        {"mesh": scene["mesh"], "material": scene["material"],
         "transform": scene.get("transform", {})}]
    objects = [load_object(o, scene.get("material"), base_dir) for o in specs]
    eye, fwd, side, up, tx, ty = camera(scene, width, height)

    # All triangles of all objects in one list, with per-corner attributes.
    corners_p, corners_n, corners_c, corners_lit, face_lit = [], [], [], [], []
    materials, material_of = [], []
    for o in objects:
        p, t = o["p"], o["t"]
        n = vertex_normals(p, t)
        face_n = normalize(np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]))
        if "normals_flipped" in mistakes:
            n, face_n = -n, -face_n
        lit = phong(p, n, o["c"], o["m"], scene, eye, mistakes)
        centroid = p[t].mean(axis=1)
        face_lit.append(phong(centroid, face_n, o["c"][t].mean(axis=1), o["m"], scene, eye,
                              mistakes))
        corners_p.append(p[t])
        corners_n.append(n[t])
        corners_c.append(o["c"][t])
        corners_lit.append(lit[t])
        material_of += [len(materials)] * len(t)
        materials.append(o["m"])
    cp, cn, cc, clit = (np.concatenate(a) for a in (corners_p, corners_n, corners_c, corners_lit))
    flit = np.concatenate(face_lit)
    material_of = np.array(material_of)

    rel = cp - eye
    depth = np.einsum("tki,i->tk", rel, fwd)  # distance along the view direction (> 0)
    if np.any(depth <= 0):
        sys.exit("course_renderer: a vertex behind the eye (no clipping here)")
    sx = np.einsum("tki,i->tk", rel, side) / (depth * tx)
    sy = np.einsum("tki,i->tk", rel, up) / (depth * ty)
    px = (sx + 1) * 0.5 * width
    py = (1 - sy) * 0.5 * height  # y down, row 0 at the top

    tri_at = np.full((height, width), -1, dtype=np.int64)
    bary = np.zeros((height, width, 3))
    zbuf = np.full((height, width), np.inf)
    # The pixel centres (i + 0.5) inside each triangle's bounding box; none: skipped.
    bx0 = np.maximum(np.ceil(px.min(axis=1) - 0.5), 0).astype(np.int64)
    bx1 = np.minimum(np.floor(px.max(axis=1) - 0.5), width - 1).astype(np.int64)
    by0 = np.maximum(np.ceil(py.min(axis=1) - 0.5), 0).astype(np.int64)
    by1 = np.minimum(np.floor(py.max(axis=1) - 0.5), height - 1).astype(np.int64)
    order = np.arange(len(cp))
    if "painter" in mistakes:  # far to near by the mean view depth, stable
        order = np.argsort(-depth.mean(axis=1), kind="stable")
    order = [i for i in order if bx0[i] <= bx1[i] and by0[i] <= by1[i]]
    for i in order:
        x, y = px[i], py[i]
        x0, x1, y0, y1 = bx0[i], bx1[i], by0[i], by1[i]
        area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0])
        if area == 0:
            continue
        gx, gy = np.meshgrid(np.arange(x0, x1 + 1) + 0.5, np.arange(y0, y1 + 1) + 0.5)
        w0 = ((x[1] - gx) * (y[2] - gy) - (x[2] - gx) * (y[1] - gy)) / area
        w1 = ((x[2] - gx) * (y[0] - gy) - (x[0] - gx) * (y[2] - gy)) / area
        w2 = 1 - w0 - w1
        inside = (w0 >= 0) & (w1 >= 0) & (w2 >= 0)
        if not inside.any():
            continue
        b = np.stack([w0, w1, w2], axis=-1)
        # Perspective-correct weights: screen weights over depth, renormalised.
        persp = b / depth[i]
        persp = persp / persp.sum(axis=-1, keepdims=True)
        z = 1.0 / (b / depth[i]).sum(axis=-1)
        region = (slice(y0, y1 + 1), slice(x0, x1 + 1))
        if "painter" not in mistakes:
            inside &= z < zbuf[region]
        zbuf[region] = np.where(inside, z, zbuf[region])
        tri_at[region] = np.where(inside, i, tri_at[region])
        weights = b if "affine" in mistakes else persp
        bary[region] = np.where(inside[..., None], weights, bary[region])

    image = np.tile(np.array(scene["image"].get("background", [1, 1, 1]), dtype=float),
                    (height, width, 1))
    mask = tri_at >= 0
    tri = tri_at[mask]
    w = bary[mask][..., None]
    if shader == "flat":
        colour = flit[tri]
    elif shader == "gouraud":
        colour = np.sum(w * clit[tri], axis=1)
    else:
        p = np.sum(w * cp[tri], axis=1)
        n = normalize(np.sum(w * cn[tri], axis=1))
        c = np.sum(w * cc[tri], axis=1)
        colour = np.zeros_like(p)
        for mi, m in enumerate(materials):
            sel = material_of[tri] == mi
            if sel.any():
                colour[sel] = phong(p[sel], n[sel], c[sel], m, scene, eye, mistakes)
    image[mask] = colour
    return image


def encode(image, mistakes):
    if "wrap" in mistakes:
        q = np.floor(np.maximum(image, 0) * 255 + 0.5).astype(np.int64) % 256
        image = q / 255.0
    image = np.clip(image, 0, 1)
    if "gamma" in mistakes:
        image = np.where(image <= 0.0031308, 12.92 * image, 1.055 * image ** (1 / 2.4) - 0.055)
    if "swap_rb" in mistakes:
        image = image[..., ::-1]
    if "mirror_x" in mistakes:
        image = image[:, ::-1]
    if "flip_y" in mistakes:
        image = image[::-1]
    return np.floor(image * 255 + 0.5).astype(np.uint8)


def write_png(path, pixels):
    height, width, _ = pixels.shape
    raw = b"".join(b"\x00" + pixels[y].tobytes() for y in range(height))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(
            ">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 6)))
        f.write(chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene")
    parser.add_argument("output")
    parser.add_argument("--size")
    parser.add_argument("--shader", default="phong", choices=["phong", "gouraud", "flat"])
    parser.add_argument("--mistake", action="append", default=[], choices=sorted(MISTAKES))
    args = parser.parse_args()
    with open(args.scene) as f:
        scene = json.load(f)
    width, height = scene["image"]["width"], scene["image"]["height"]
    if args.size:
        width, height = (int(v) for v in args.size.split("x"))
    mistakes = set(args.mistake)
    image = render(scene, os.path.dirname(os.path.abspath(args.scene)), width, height,
                   args.shader, mistakes)
    write_png(args.output, encode(image, mistakes))


if __name__ == "__main__":
    main()
