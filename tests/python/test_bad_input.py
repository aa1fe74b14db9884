"""Bad arrays, scenes and options raise phongdiff.InputError with the CLI's messages;
nothing crashes the interpreter."""
import numpy as np
import pytest

import phongdiff
from conftest import SCENES

GOOD = np.zeros((8, 8, 4), np.float32)


def test_exception_kinds_are_the_issue_s():
    assert issubclass(phongdiff.InputError, ValueError)
    assert issubclass(phongdiff.RendererUnavailable, RuntimeError)


@pytest.mark.parametrize("dtype", [np.int32, np.int64, np.int8, np.bool_, np.float16,
                                   np.complex64, object, np.dtype(">f4"), np.dtype(">u2")])
def test_other_dtypes_raise(dtype):
    bad = np.zeros((8, 8, 4), dtype)
    with pytest.raises(phongdiff.InputError, match="expected dtype uint8, uint16, float32"):
        phongdiff.compare(bad, GOOD)


@pytest.mark.parametrize("shape,message", [
    ((8,), "dimensions"), ((2, 8, 8, 4), "dimensions"), ((), "dimensions"),
    ((8, 8, 2), "channels"), ((8, 8, 5), "channels"), ((0, 8, 4), "non-empty"),
    ((8, 0), "non-empty"), ((0, 0, 4), "non-empty"),
])
def test_bad_shapes_raise(shape, message):
    with pytest.raises(phongdiff.InputError, match=message):
        phongdiff.compare(np.zeros(shape, np.float32), GOOD)
    with pytest.raises(phongdiff.InputError, match=message):
        phongdiff.diagnose(SCENES / "sphere.json", np.zeros(shape, np.float32))


def test_huge_sizes_raise_without_allocating():
    # 100000 x 100000 RGBA floats would be 160 GB: a broadcast view holds one pixel.
    huge = np.broadcast_to(np.zeros(4, np.float32), (100000, 100000, 4))
    with pytest.raises(phongdiff.InputError, match="larger than"):
        phongdiff.compare(huge, huge)
    # Within the side limit but beyond the memory budget: refused by the budget.
    big = np.broadcast_to(np.zeros(4, np.float32), (60000, 60000, 4))
    with pytest.raises(phongdiff.InputError):
        phongdiff.compare(big, big)


def test_not_an_array_raises():
    with pytest.raises(phongdiff.InputError, match="expected a numpy array"):
        phongdiff.compare([[0.0]], GOOD)
    with pytest.raises(phongdiff.InputError):
        phongdiff.compare(None, GOOD)


def test_sizes_that_differ_raise_the_cli_message():
    with pytest.raises(phongdiff.InputError, match="image sizes differ: 8x8 vs 4x6"):
        phongdiff.compare(GOOD, np.zeros((6, 4, 4), np.float32))


def test_nan_pixels_are_counted_as_the_cli_counts_them(tmp_path):
    a = np.full((8, 8, 4), 0.5, np.float32)
    a[..., 3] = 1
    b = a.copy()
    b[2, 3, 0] = np.nan
    b[4, 4, 1] = np.inf
    c = phongdiff.compare(a, b)
    exr = tmp_path / "b.exr"
    phongdiff.write_image(exr, b)
    assert c.json == phongdiff.compare(a, exr).json
    import json
    assert '"non_finite": 2' in json.dumps(c.metrics)  # both bad pixels are counted


def test_missing_file_raises_the_cli_message(cli, tmp_path):
    missing = tmp_path / "nothing.png"
    p = cli("compare", missing, missing, check_codes=(2,))
    with pytest.raises(phongdiff.InputError) as e:
        phongdiff.compare(missing, missing)
    assert "phongdiff: " + str(e.value) == p.stderr.strip()


def test_bad_scene_dict_names_the_place(cli, tmp_path):
    with pytest.raises(phongdiff.InputError, match="scene dict: .*missing key"):
        phongdiff.load_scene({"objects": "nope"})
    with pytest.raises(phongdiff.InputError, match="JSON"):
        phongdiff.load_scene({"objects": [], "x": float("nan")})
    bad = tmp_path / "bad.json"
    bad.write_text('{"objects": [')
    p = cli("render", bad, "-o", tmp_path / "x.png", check_codes=(2,))
    with pytest.raises(phongdiff.InputError) as e:
        phongdiff.load_scene(bad)
    assert "phongdiff: " + str(e.value) == p.stderr.strip()
    with pytest.raises(phongdiff.InputError, match="expected a path"):
        phongdiff.load_scene(42)


@pytest.mark.parametrize("kwargs,message", [
    ({"renderer": "vulkan"}, "renderer: expected software"),
    ({"shader": "toon"}, "shader: expected gouraud, phong or flat"),
    ({"terms": "shiny"}, "terms: expected"),
    ({"interp": 3}, "interp: expected"),
    ({"threads": -1}, "threads: expected"),
    ({"backend": "d3d"}, "backend: expected llvmpipe or softpipe"),
    ({"colour": "red"}, "unknown render option 'colour'"),
    ({"size": (0, 10)}, ""), ({"size": "big"}, "size: expected"),
])
def test_bad_render_options_raise(kwargs, message):
    with pytest.raises(phongdiff.InputError, match=message):
        phongdiff.render(SCENES / "sphere.json", **kwargs)


@pytest.mark.parametrize("tolerance,limits,message", [
    ("lenient", {}, "lenient"), ({"fail": -1}, {}, "fail"), ("piglit", {"nonsense": 1}, "nonsense"),
    (None, {"min_psnr_db": float("nan")}, "JSON"),
])
def test_bad_tolerances_raise(tolerance, limits, message):
    with pytest.raises(phongdiff.InputError, match=message):
        phongdiff.compare(GOOD, GOOD, tolerance, **limits)


def test_bad_over_threshold_raises():
    with pytest.raises(phongdiff.InputError, match="over_threshold"):
        phongdiff.compare(GOOD, GOOD, over_threshold=float("nan"))


def test_explain_outside_the_image_raises():
    with pytest.raises(phongdiff.InputError, match="outside the 80x60 image"):
        phongdiff.explain(SCENES / "sphere.json", 80, 10, size=(80, 60))


def test_grey_and_rgb_arrays_are_opaque_images():
    grey = np.linspace(0, 1, 64, dtype=np.float64).reshape(8, 8)
    rgba = np.stack([grey, grey, grey, np.ones_like(grey)], axis=-1)
    assert phongdiff.compare(grey, rgba, "exact").passed
    assert phongdiff.compare(rgba[..., :3], rgba, "exact").passed
    u16 = np.full((4, 4, 3), 65535, np.uint16)
    assert phongdiff.compare(u16, np.ones((4, 4, 4), np.float32), "exact").passed
