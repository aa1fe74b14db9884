#!/usr/bin/env python3
"""One pixel of a scene, worked through docs/model.md by hand: the worked example there.

Usage: scripts/model-example.py SCENE.json [--pixel X Y] [--exr IMAGE.exr ...] [--random N]

The example of docs/model.md, section 7, is the default pixel (138, 298) of the course
scene h3 (H3 is its folder, outside the repository):

    build/app/phongdiff render H3/scene.json --shader phong --renderer oracle -o oracle.exr
    scripts/model-example.py H3/scene.json --exr oracle.exr

Independent of phongdiff's code: plain Python 3 floats (double precision), no packages.
It reads the scene and its OBJ mesh, computes the vertex normals, the camera, near/far,
finds the triangle visible at pixel (X, Y) (row 0 at the top) by testing every triangle
at the pixel's sample, and shades it with Phong shading (perspective-correct
interpolation of position, normal and colour), printing every intermediate value.
With --exr it reads the same pixel from EXR files written by `phongdiff render` (RGBA
and the phongdiff.triangle channel) and prints their difference from this result; with
--random N also over N random covered pixels (seeded, so always the same ones).

Only what the example needs is supported: one `mesh` with an OBJ `file`, no transform,
no `objects`, a triangle that the frustum does not clip, and a sample inside it (not on
an edge). Anything else is refused with a message.
"""
import argparse
import json
import math
import os
import random
import struct
import sys
import zlib

DBL_MIN, DBL_MAX = sys.float_info.min, sys.float_info.max


def fail(message):
    sys.exit("model-example.py: " + message)


class OnEdge(Exception):
    """The sample lies exactly on a triangle's edge, where the fill rule would decide."""


# --- vectors -------------------------------------------------------------------------
def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def mul(a, b):
    return [a[i] * b[i] for i in range(3)]


def scale(a, s):
    return [x * s for x in a]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def length(a):
    return math.sqrt(dot(a, a))


def safe_normalize(v):
    """docs/model.md, "Normalising": zero (and NaN) stays zero; huge or tiny is rescaled."""
    len2 = dot(v, v)
    if DBL_MIN <= len2 <= DBL_MAX:
        return scale(v, 1.0 / math.sqrt(len2))
    if not len2 >= 0.0:
        return [0.0, 0.0, 0.0]
    m = max(abs(x) for x in v)
    if not DBL_MIN <= m <= DBL_MAX:
        return [0.0, 0.0, 0.0]
    u = scale(v, 1.0 / m)
    return scale(u, 1.0 / math.sqrt(dot(u, u)))


def rgb(value, name):
    """A material coefficient: a number or an RGB triple."""
    if isinstance(value, (int, float)):
        return [float(value)] * 3
    if isinstance(value, list) and len(value) == 3:
        return [float(x) for x in value]
    fail(f"{name}: expected a number or [r, g, b]")


# --- scene ---------------------------------------------------------------------------
def read_obj(path):
    positions, colours, triangles = [], [], []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            if words[0] == "v":
                values = [float(x) for x in words[1:]]
                if len(values) not in (3, 6):
                    fail(f"{path}: line {number}: expected 3 or 6 numbers after 'v'")
                positions.append(values[:3])
                colours.append(values[3:] if len(values) == 6 else None)
            elif words[0] == "f":
                corners = []
                for word in words[1:]:
                    i = int(word.split("/")[0])
                    corners.append(i - 1 if i > 0 else len(positions) + i)
                for k in range(1, len(corners) - 1):  # fan around the first corner
                    triangles.append((corners[0], corners[k], corners[k + 1]))
    # Some vertices with colours: the others are white; none: every vertex is white.
    colours = [c if c is not None else [1.0, 1.0, 1.0] for c in colours]
    return positions, colours, triangles


def vertex_normals(positions, triangles):
    """docs/model.md, "Vertex normals": area-weighted sum of face normals."""
    n = len(positions)
    total = [[0.0, 0.0, 0.0] for _ in range(n)]
    magnitude = [0.0] * n
    largest = [[0.0, 0.0, 0.0] for _ in range(n)]
    for a, b, c in triangles:
        face = cross(sub(positions[b], positions[a]), sub(positions[c], positions[a]))
        size = length(face)
        for v in (a, b, c):
            total[v] = add(total[v], face)
            magnitude[v] += size
            if size > length(largest[v]):
                largest[v] = face
    normals = []
    for v in range(n):
        size = length(total[v])
        if size > 1e-12 * magnitude[v] and size > 0.0:
            normals.append(scale(total[v], 1.0 / size))
        elif length(largest[v]) > 0.0:
            normals.append(scale(largest[v], 1.0 / length(largest[v])))
        else:
            normals.append([0.0, 0.0, 0.0])
    return normals


def fit_near_far(eye, lookat, positions):
    """docs/scene.md, "The near/far fit"."""
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    centre = [(lo[i] + hi[i]) / 2 for i in range(3)]
    radius = max(length(sub(p, centre)) for p in positions)
    direction = scale(sub(lookat, eye), 1.0 / length(sub(lookat, eye)))
    d = dot(sub(centre, eye), direction)
    r = max(radius, 1e-300) * 1.01
    far = max(d + r, r)
    return max(d - r, far * 1e-4), far


def camera_matrix(cam, width, height, positions):
    """projection * view as a 4x4 list of rows (docs/model.md, "Camera")."""
    eye, lookat, up = cam["eye"], cam["lookat"], cam["up"]
    near, far = fit_near_far(eye, lookat, positions)
    near, far = cam.get("near", near), cam.get("far", far)
    if "fovy_deg" in cam:
        top = near * math.tan(math.radians(cam["fovy_deg"]) / 2)
        right = top * width / height
    else:
        right = 0.5 * cam["sensor"][0] * near / cam["focal"]
        top = 0.5 * cam["sensor"][1] * near / cam["focal"]
    f = safe_normalize(sub(lookat, eye))
    s = safe_normalize(cross(f, up))
    u = cross(s, f)
    view = [s + [-dot(s, eye)], u + [-dot(u, eye)], scale(f, -1.0) + [dot(f, eye)], [0, 0, 0, 1]]
    proj = [[near / right, 0, 0, 0], [0, near / top, 0, 0],
            [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)], [0, 0, -1, 0]]
    mvp = [[sum(proj[i][k] * view[k][j] for k in range(4)) for j in range(4)] for i in range(4)]
    return mvp, near, far


# --- one pixel -----------------------------------------------------------------------
def window(mvp, p, width, height):
    """Clip position, then window (x, y up, depth in [0, 1]); None outside the frustum."""
    clip = [dot(mvp[i][:3], p) + mvp[i][3] for i in range(4)]
    w = clip[3]
    if not all(-w <= clip[i] <= w for i in range(3)):
        return None
    return (clip[0] / w * width / 2 + width / 2, clip[1] / w * height / 2 + height / 2,
            clip[2] / w * 0.5 + 0.5, w)


def visible_triangle(win, triangles, sx, sy):
    """The triangle with the least depth at sample (sx, sy); ties keep the first drawn.
    win: the window position of every vertex."""
    best = None
    for t, corners in enumerate(triangles):
        (x0, y0, z0, _), (x1, y1, z1, _), (x2, y2, z2, _) = (win[v] for v in corners)
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if area == 0.0:
            continue
        # Screen-space barycentrics: the edge function opposite each vertex over the area
        # (either winding: both are drawn).
        l0 = ((x1 - sx) * (y2 - sy) - (x2 - sx) * (y1 - sy)) / area
        l1 = ((x2 - sx) * (y0 - sy) - (x0 - sx) * (y2 - sy)) / area
        l2 = 1.0 - l0 - l1
        if min(l0, l1, l2) < 0.0:
            continue
        if min(l0, l1, l2) == 0.0:
            raise OnEdge(f"the sample lies on an edge of triangle {t}; pick another pixel")
        z = min(max(l0 * z0 + l1 * z1 + l2 * z2, 0.0), 1.0)
        if z < 1.0 and (best is None or z < best[1]):
            best = (t, z, (l0, l1, l2), [win[v] for v in corners])
    return best


def shade(p, n_interp, c, eye, scene, log):
    """docs/model.md, "Illumination", logging each term. Returns the clamped colour."""
    mat = scene["material"]
    ka, kd, ks = (rgb(mat[k], "/material/" + k) for k in ("ka", "kd", "ks"))
    n = float(mat["n"])
    ambient_light = rgb(scene["ambient"], "/ambient")
    N = safe_normalize(n_interp)
    log(f"N = normalize(n)             = {fmt(N)}")
    ambient = mul(mul(ka, ambient_light), c)
    log(f"ambient  ka Ia c             = {fmt(ambient)}")
    I = list(ambient)
    V = safe_normalize(sub(eye, p))
    log(f"V = normalize(eye - p)       = {fmt(V)}")
    for i, light in enumerate(scene["lights"]):
        intensity = rgb(light["intensity"], "intensity")
        log(f"light {i}: position {fmt(light['position'])}, intensity {fmt(intensity)}")
        if intensity == [0.0, 0.0, 0.0]:
            log("  intensity 0: left out")
            continue
        to_light = sub(light["position"], p)
        d = length(to_light)
        if d == 0.0:
            log("  d = 0: the light is on the surface, no contribution")
            continue
        L = scale(to_light, 1.0 / d)
        kc, kl, kq = light.get("attenuation", [1.0, 0.0, 0.0])
        att = 1.0 / max(kc + kl * d + kq * d * d, 1e-20)
        NdotL = dot(N, L)
        diffuse = scale(mul(kd, c), max(NdotL, 0.0))
        specular, RdotV, R, power = [0.0] * 3, None, None, None
        if NdotL > 0.0:
            R = sub(scale(N, 2.0 * NdotL), L)
            RdotV = dot(R, V)
            x = max(RdotV, 0.0)
            power = 1.0 if n == 0.0 else x**n
            specular = scale(ks, power)
        contribution = mul(scale(intensity, att), add(diffuse, specular))
        I = add(I, contribution)
        log(f"  d                          = {d:.17g}")
        log(f"  L = (light - p) / d        = {fmt(L)}")
        log(f"  attenuation                = {att:.17g}")
        log(f"  N.L                        = {NdotL:.17g}")
        if R is None:
            log("  N.L <= 0: no specular")
        else:
            log(f"  R = 2 (N.L) N - L          = {fmt(R)}")
            log(f"  R.V                        = {RdotV:.17g}")
            log(f"  max(R.V, 0)^n              = {power:.17g}")
        log(f"  diffuse  kd c max(N.L, 0)  = {fmt(diffuse)}")
        log(f"  specular ks max(R.V, 0)^n  = {fmt(specular)}")
        log(f"  att Il (diffuse+specular)  = {fmt(contribution)}")
    log(f"sum I                        = {fmt(I)}")
    clamped = [min(max(x, 0.0), 1.0) for x in I]
    log(f"clamp(I, 0, 1)               = {fmt(clamped)}")
    return clamped


def fmt(v):
    return "(" + ", ".join(f"{x:.12g}" for x in v) + ")"


def to_float32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def to_byte(v):
    """The PNG's 8 bits: round(v * 255) in float, halves away from zero."""
    c = to_float32(min(max(to_float32(v), 0.0), 1.0))
    return int(math.floor(to_float32(c * 255.0) + 0.5))


# --- EXR (the files phongdiff writes: scanline, NONE/ZIPS/ZIP) ------------------------
def read_exr_pixel(path, x, y):
    """{channel: value} at pixel (x, y) of a scanline EXR, row 0 at the top."""
    data = open(path, "rb").read()
    if data[:4] != b"\x76\x2f\x31\x01":
        fail(f"{path}: not an EXR file")
    pos, attributes = 8, {}
    while data[pos] != 0:
        name_end = data.index(b"\0", pos)
        type_end = data.index(b"\0", name_end + 1)
        (size,) = struct.unpack_from("<i", data, type_end + 1)
        attributes[data[pos:name_end].decode()] = data[type_end + 5:type_end + 5 + size]
        pos = type_end + 5 + size
    pos += 1
    channels, c = [], 0
    raw = attributes["channels"]
    while raw[c] != 0:
        end = raw.index(b"\0", c)
        (kind,) = struct.unpack_from("<i", raw, end + 1)
        channels.append((raw[c:end].decode(), kind))
        c = end + 17
    compression = attributes["compression"][0]
    xmin, ymin, xmax, ymax = struct.unpack("<4i", attributes["dataWindow"])
    width, height = xmax - xmin + 1, ymax - ymin + 1
    lines = {0: 1, 2: 1, 3: 16}.get(compression)
    if lines is None:
        fail(f"{path}: compression {compression} is not supported here")
    chunks = (height + lines - 1) // lines
    offsets = struct.unpack_from(f"<{chunks}Q", data, pos)
    chunk = y // lines
    first_line, size = struct.unpack_from("<ii", data, offsets[chunk])
    block = data[offsets[chunk] + 8:offsets[chunk] + 8 + size]
    bytes_per = {0: 4, 1: 2, 2: 4}
    line_bytes = width * sum(bytes_per[k] for _, k in channels)
    expected = line_bytes * min(lines, height - first_line + ymin)
    if compression != 0 and size < expected:
        t = bytearray(zlib.decompress(block))
        for i in range(1, len(t)):
            t[i] = (t[i - 1] + t[i] - 128) & 0xFF
        half = (len(t) + 1) // 2
        block = bytearray(len(t))
        block[0::2], block[1::2] = t[:half], t[half:]
    at = (y + ymin - first_line) * line_bytes
    values = {}
    for name, kind in channels:  # stored in name order, one run of `width` values each
        form = {0: "<I", 1: "<e", 2: "<f"}[kind]
        (values[name],) = struct.unpack_from(form, block, at + x * bytes_per[kind])
        at += width * bytes_per[kind]
    return values


def load(path):
    """Everything that does not depend on the pixel."""
    scene = json.load(open(path))
    if "objects" in scene or "transform" in scene or "file" not in scene.get("mesh", {}):
        fail("only a scene with one OBJ `mesh` file and no transform is supported")
    positions, colours, triangles = read_obj(os.path.join(os.path.dirname(path),
                                                          scene["mesh"]["file"]))
    if "color" in scene["mesh"]:
        colours = [list(scene["mesh"]["color"])] * len(positions)
    width, height = scene["image"]["width"], scene["image"]["height"]
    mvp, near, far = camera_matrix(scene["camera"], width, height, positions)
    win = [window(mvp, p, width, height) for p in positions]
    clipped = sum(1 for corners in triangles if not all(win[v] for v in corners))
    if clipped:
        fail(f"{clipped} triangles reach outside the frustum; this script does not clip")
    return dict(scene=scene, positions=positions, colours=colours, triangles=triangles,
                normals=vertex_normals(positions, triangles), width=width, height=height,
                near=near, far=far, win=win)


def trace(m, x, y, log):
    """(triangle, clamped colour) at pixel (x, y), or None for the background."""
    positions, normals, colours, triangles = (m[k] for k in
                                              ("positions", "normals", "colours", "triangles"))
    sx, sy = x + 0.5, (m["height"] - 1 - y) + 0.5  # the sample: pixel centre, window y up
    log(f"pixel ({x}, {y}), row 0 at the top: window sample ({sx}, {sy})")
    found = visible_triangle(m["win"], triangles, sx, sy)
    if found is None:
        log("background: no triangle covers the sample")
        return None
    t, z, lam, win = found
    log(f"visible triangle {t} (depth {z:.17g})")
    for k, v in enumerate(triangles[t]):
        log(f"  vertex {v}: position {fmt(positions[v])}, normal {fmt(normals[v])}, "
            f"colour {fmt(colours[v])}")
        log(f"            window ({win[k][0]:.12g}, {win[k][1]:.12g}, {win[k][2]:.12g}), "
            f"w {win[k][3]:.12g}")
    log(f"screen barycentrics l        = {fmt(lam)}")
    q = [lam[k] / win[k][3] for k in range(3)]
    b = [qk / sum(q) for qk in q]
    log(f"perspective-correct b        = {fmt(b)}")

    def interpolate(values):
        return [sum(b[k] * values[v][i] for k, v in enumerate(triangles[t])) for i in range(3)]

    p, n, c = interpolate(positions), interpolate(normals), interpolate(colours)
    log(f"p (interpolated position)    = {fmt(p)}")
    log(f"n (interpolated normal)      = {fmt(n)}")
    log(f"c (interpolated colour)      = {fmt(c)}")
    colour = shade(p, n, c, m["scene"]["camera"]["eye"], m["scene"], log)
    log(f"8-bit (PNG)                  = {tuple(to_byte(v) for v in colour)}")
    return t, colour


def compare(m, path, x, y, colour):
    """The pixel of a phongdiff EXR: (max |difference| over R, G, B, its triangle id)."""
    v = read_exr_pixel(path, x, y)
    got = [v["R"], v["G"], v["B"]]
    ids = v.get("phongdiff.triangle")
    return max(abs(got[i] - colour[i]) for i in range(3)), (ids - 1 if ids else None), got


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene")
    parser.add_argument("--pixel", nargs=2, type=int, metavar=("X", "Y"), default=[138, 298])
    parser.add_argument("--exr", nargs="*", default=[], help="phongdiff render outputs to check")
    parser.add_argument("--random", type=int, default=0, metavar="N",
                        help="also check N random covered pixels against each --exr")
    args = parser.parse_args()
    m = load(args.scene)
    print(f"scene {os.path.basename(args.scene)}: {len(m['positions'])} vertices, "
          f"{len(m['triangles'])} triangles, {m['width']}x{m['height']}, "
          f"near {m['near']:.17g}, far {m['far']:.17g}")
    x, y = args.pixel
    try:
        result = trace(m, x, y, print)
    except OnEdge as e:
        fail(str(e))
    for path in args.exr:
        if result is not None:
            difference, t, got = compare(m, path, x, y, result[1])
            print(f"{path}: RGB {fmt(got)}, triangle {t}, max |difference| {difference:.3g}")
    rng = random.Random(1)
    for path in args.exr if args.random else []:
        worst, other, checked = 0.0, 0, 0
        while checked < args.random:
            x, y = rng.randrange(m["width"]), rng.randrange(m["height"])
            try:
                result = trace(m, x, y, lambda *_: None)
            except OnEdge:
                continue  # the fill rule's case, which this script does not implement
            if result is None:
                continue
            difference, t, _ = compare(m, path, x, y, result[1])
            checked += 1
            if t is not None and t != result[0]:
                other += 1
            else:
                worst = max(worst, difference)
        print(f"{path}: {checked} random covered pixels, {other} with another triangle, "
              f"max |difference| {worst:.3g} on the others")


if __name__ == "__main__":
    main()
