"""phongdiff.render: the pixels of `phongdiff render -o X.exr`, bit for bit."""
import threading

import numpy as np
import pytest

import phongdiff
from conftest import SCENES


def cli_render(cli, tmp_path, scene, *flags):
    out = tmp_path / "cli.exr"
    args = ["render"] + ([str(scene)] if scene is not None else []) + list(flags) + ["-o", out]
    cli(*args, check_codes=(0,))
    return phongdiff.read_image(out)


@pytest.mark.parametrize("scene,shader", [
    (None, "phong"), (SCENES / "sphere.json", "gouraud"), (SCENES / "sphere.json", "flat"),
    (SCENES / "single_triangle.json", "phong"),
])
def test_software_render_is_bit_equal_to_the_cli_exr(cli, tmp_path, scene, shader):
    ours = phongdiff.render(scene, shader=shader)
    theirs = cli_render(cli, tmp_path, scene, "--shader", shader)
    assert ours.dtype == np.float32 and ours.shape == theirs.shape
    assert ours.shape[2] == 4
    assert np.array_equal(ours.view(np.uint32), theirs.view(np.uint32))
    assert ours[..., 3].max() == 1.0  # something is covered: the comparison is not vacuous


def test_size_and_options_are_the_cli_flags(cli, tmp_path):
    ours = phongdiff.render(SCENES / "sphere.json", size=(64, 48), terms="diffuse,specular",
                            interp="affine", threads=1)
    theirs = cli_render(cli, tmp_path, SCENES / "sphere.json", "--size", "64x48", "--terms",
                        "diffuse,specular", "--interp", "affine", "--threads", "1")
    assert ours.shape == (48, 64, 4)
    assert np.array_equal(ours.view(np.uint32), theirs.view(np.uint32))
    full = phongdiff.render(SCENES / "sphere.json", size=(64, 48))
    assert not np.array_equal(ours, full)  # the terms did change the picture


@pytest.mark.parametrize("renderer", ["gl", "oracle"])
def test_other_renderers_are_bit_equal_to_the_cli_exr(cli, tmp_path, renderer):
    try:
        ours = phongdiff.render(SCENES / "sphere.json", renderer=renderer, size=(64, 64))
    except phongdiff.RendererUnavailable as e:
        pytest.skip(str(e))
    theirs = cli_render(cli, tmp_path, SCENES / "sphere.json", "--renderer", renderer,
                        "--size", "64x64")
    assert np.array_equal(ours.view(np.uint32), theirs.view(np.uint32))


def test_ids_mark_the_covered_pixels():
    image, ids = phongdiff.render(SCENES / "sphere.json", size=(40, 30), return_ids=True)
    assert ids.shape == (30, 40) and ids.dtype == np.int32
    covered = image[..., 3] > 0
    assert covered.any() and (~covered).any()
    assert (ids[covered] >= 0).all() and (ids[~covered] == -1).all()
    assert ids.max() < phongdiff.load_scene(SCENES / "sphere.json").triangle_count


def test_load_scene_takes_a_dict_in_the_scene_format():
    import json
    with open(SCENES / "sphere.json") as f:
        doc = json.load(f)
    from_dict = phongdiff.render(phongdiff.load_scene(doc), size=(32, 32))
    from_file = phongdiff.render(SCENES / "sphere.json", size=(32, 32))
    assert np.array_equal(from_dict, from_file)
    doc["image"]["width"] = 20
    assert phongdiff.load_scene(doc).width == 20


def test_renders_from_threads_agree_with_one_render():
    expected = phongdiff.render(SCENES / "sphere.json", size=(96, 96))
    scene = phongdiff.load_scene(SCENES / "sphere.json")
    results, errors = [None] * 4, []

    def work(i):
        try:
            results[i] = phongdiff.render(scene, size=(96, 96), threads=1)
        except Exception as e:  # reported below, not lost in the thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for r in results:
        assert np.array_equal(r, expected)
