"""phongdiff from Python: render scenes, compare images, diagnose mistakes.

Images are numpy arrays, HxWx4 float32 RGBA with row 0 at the top (alpha is coverage).
Inputs may also be uint8 (v / 255), uint16 (v / 65535), float32 or float64; HxW (grey),
HxWx3 (alpha 1) or HxWx4; any strides; or paths of PNG / EXR files. Every figure comes
from the same C++ libraries as the phongdiff command line, so the numbers are its numbers.

Errors: phongdiff.InputError (a ValueError) for bad input, with the command line's
one-line message; phongdiff.RendererUnavailable (a RuntimeError) when a renderer cannot
run here (no OSMesa). render, compare and diagnose release the GIL.
"""

import os as _os

from . import _phongdiff
from ._phongdiff import Comparison, InputError, RendererUnavailable, Scene

__version__ = _phongdiff.__version__
__all__ = [
    "Comparison", "Diagnosis", "InputError", "RendererUnavailable", "Scene", "compare",
    "default_scene", "diagnose", "explain", "load_scene", "read_image", "render",
    "write_image",
]


def load_scene(scene):
    """Load a scene: a scene file path (.json, or what the scene loader accepts), a dict
    in the scene format (mesh files relative to the current directory), a Scene (returned
    as is) or None (the built-in default scene). Raises InputError naming the place."""
    if scene is None:
        return _phongdiff.default_scene()
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return _phongdiff.load_scene_dict(scene, _os.getcwd(), "scene dict")
    if isinstance(scene, (str, _os.PathLike)):
        return _phongdiff.load_scene_file(_os.fspath(scene))
    raise InputError("scene: expected a path, a dict in the scene format or a Scene, got "
                     + type(scene).__name__)


def _sized(scene, size):
    scene = load_scene(scene)
    if size is None:
        return scene
    try:
        width, height = (int(v) for v in size)
    except (TypeError, ValueError):
        raise InputError("size: expected (width, height), got %r" % (size,)) from None
    return scene.with_size(width, height)


def render(scene, renderer="software", shader="phong", size=None, threads=None,
           return_ids=False, **options):
    """Render `scene` (see load_scene) and return an HxWx4 float32 RGBA array, row 0 at
    the top: the pixels `phongdiff render -o X.exr` writes for the same arguments.

    renderer: "software", "gl" or "oracle". shader: "phong", "gouraud" or "flat".
    size: (width, height) overriding the scene's. threads: software threads (0/None: all).
    return_ids: also return the HxW int32 visible-triangle ids (-1 background).
    options: terms ("ambient,diffuse" or a list), interp, visibility, planes,
    coordinates, glsl_pow, backend ("llvmpipe" | "softpipe"), as the CLI's flags.
    """
    opts = dict(options, shader=shader, threads=threads)
    return _phongdiff.render(_sized(scene, size), renderer, opts, bool(return_ids))


def _image_arg(image, what):
    if isinstance(image, (str, _os.PathLike)):
        return _phongdiff.read_image(_os.fspath(image))
    return image


def compare(a, b, tolerance=None, *, over_threshold=None, ignore_aa=False, mask=None,
            **limits):
    """Compare images a and b (arrays or PNG/EXR paths) as `phongdiff compare A B` does.

    tolerance: None (figures only, always passes), a preset name ("exact", "piglit",
    "blender", "deqp") or a dict of limits as in a regress suite file. limits: further
    tolerance fields by their JSON names (fail=0.01, min_psnr_db=40, ...), over the preset.
    over_threshold: count pixels whose error is above it (default half an 8-bit step).
    Returns a Comparison: .metrics (the CLI JSON's figures), .verdict, .passed, .classes,
    .heatmap(), .signed_map(), .report_html(directory), .worst_pixel, .json.
    """
    tol = tolerance
    if limits:
        tol = dict(tolerance) if isinstance(tolerance, dict) else (
            {"preset": tolerance} if tolerance is not None else {})
        tol.update(limits)
    threshold = _phongdiff.half_step() if over_threshold is None else over_threshold
    try:
        threshold = float(threshold)
    except (TypeError, ValueError):
        raise InputError("over_threshold: expected a number >= 0, got %r" % (threshold,)) from None
    if not (threshold >= 0.0 and threshold <= 1e6):
        raise InputError("over_threshold: expected a finite number >= 0, got %r" % (threshold,))
    return _phongdiff.compare(a, b, tol, threshold, bool(ignore_aa), mask)


class Diagnosis:
    """Which common mistake explains an image: .best (the variant's name), .finding
    ("correct", "mistake", "unexplained"), .headline, .ranking (a list of dicts, best
    first) and .json (diagnose --json's object)."""

    def __init__(self, json):
        self.json = json
        self.best = json["best"]
        self.finding = json["finding"]
        self.headline = json["headline"]
        self.ranking = json["ranking"]

    def __repr__(self):
        return "<phongdiff.Diagnosis %s: %s>" % (self.best, self.headline)


def diagnose(scene, image, shader="phong", **options):
    """Which common mistake (mirrored image, flipped normals, missing terms, ...) explains
    `image` (array or path), a render of `scene` at the image's size, as
    `phongdiff diagnose`. Options are render's (terms, interp, ...): what correct is."""
    opts = dict(options, shader=shader)
    return Diagnosis(_phongdiff.diagnose(load_scene(scene), _image_arg(image, "image"), opts))


def explain(scene, x, y, image=None, shader="phong", size=None, **options):
    """What software, GL and the oracle made of pixel (x, y), row 0 at the top, term by
    term: the same dict as `phongdiff explain --json`. With `image` (array or path), which
    renderer or term its pixel matches; the scene is then rendered at the image's size."""
    opts = dict(options, shader=shader)
    eight_bit, name = True, "image"
    if isinstance(image, (str, _os.PathLike)):
        name = _os.fspath(image)
        with open(name, "rb") as f:
            eight_bit = f.read(4) != b"\x76\x2f\x31\x01"  # not an OpenEXR file
        image = _phongdiff.read_image(name)
    elif image is not None:
        eight_bit = getattr(getattr(image, "dtype", None), "kind", "f") == "u" and \
            image.dtype.itemsize == 1
    return _phongdiff.explain(_sized(scene, size), int(x), int(y), image, eight_bit, name, opts)


def read_image(path):
    """The PNG or EXR file at `path` as an HxWx4 float32 array (as compare reads it)."""
    return _phongdiff.read_image(_os.fspath(path))


def write_image(path, image):
    """Write `image` (any accepted array) to a .png (8-bit) or .exr (float) file."""
    _phongdiff.write_image(_os.fspath(path), image)


def default_scene():
    """The built-in default scene (what `phongdiff render` renders without a scene)."""
    return _phongdiff.default_scene()
