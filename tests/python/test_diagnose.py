"""phongdiff.diagnose and explain: the command's findings, on renders made in Python."""
import importlib.util
import json

import numpy as np
import pytest

import phongdiff
from conftest import SCENES, SOURCE_DIR, load_json

COURSE_SCENE = SOURCE_DIR / "tests" / "diagnose" / "scenes" / "course.json"


@pytest.fixture(scope="module")
def course():
    """The independent course-style renderer of tests/diagnose, as a module."""
    spec = importlib.util.spec_from_file_location(
        "course_renderer", SOURCE_DIR / "tests" / "diagnose" / "course_renderer.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def course_render(course, mistakes, size=(96, 72)):
    with open(COURSE_SCENE) as f:
        doc = json.load(f)
    image = course.render(doc, str(COURSE_SCENE.parent), size[0], size[1], "phong", set(mistakes))
    return course.encode(image, set(mistakes))  # 8-bit RGB, as the course renderer writes


@pytest.mark.parametrize("mistake", ["mirror_x", "no_specular", "normals_flipped"])
def test_diagnose_names_the_mistake_of_a_course_render(course, mistake):
    pixels = course_render(course, [mistake])
    assert pixels.dtype == np.uint8 and pixels.shape == (72, 96, 3)
    d = phongdiff.diagnose(COURSE_SCENE, pixels)
    assert d.best == mistake, d.headline
    assert d.finding == "mistake"
    assert d.ranking[0]["name"] == mistake


def test_diagnose_finds_a_correct_course_render_correct(course):
    d = phongdiff.diagnose(COURSE_SCENE, course_render(course, []))
    assert d.best == "correct" and d.finding == "correct"


def test_diagnose_agrees_with_the_cli(cli, course, tmp_path):
    pixels = course_render(course, ["mirror_x"])
    png = tmp_path / "user.png"
    phongdiff.write_image(png, pixels)
    out = tmp_path / "d.json"
    cli("diagnose", COURSE_SCENE, png, "--json", out)
    theirs = load_json(out)
    ours = phongdiff.diagnose(COURSE_SCENE, png).json
    for key in ("best", "finding", "headline", "ranking", "renders"):
        assert ours[key] == theirs[key], key
    assert phongdiff.diagnose(COURSE_SCENE, pixels).json["ranking"] == theirs["ranking"]


def test_explain_is_explain_json(cli, tmp_path):
    out = tmp_path / "e.json"
    cli("explain", SCENES / "sphere.json", "--pixel", "40,30", "--size", "80x60",
        "--json", out, check_codes=(0,))
    theirs = load_json(out)
    ours = phongdiff.explain(SCENES / "sphere.json", 40, 30, size=(80, 60))
    assert set(ours) == set(theirs)
    for key in theirs:
        if key != "scene":  # the CLI names the file it was given
            assert ours[key] == theirs[key], key


def test_explain_with_an_image_says_what_it_matches(cli, tmp_path):
    image = phongdiff.render(SCENES / "sphere.json", size=(80, 60))
    exr = tmp_path / "mine.exr"
    phongdiff.write_image(exr, image)
    out = tmp_path / "e.json"
    cli("explain", SCENES / "sphere.json", "--pixel", "40,30", "--image", exr, "--json", out,
        check_codes=(0,))
    theirs = load_json(out)
    ours = phongdiff.explain(SCENES / "sphere.json", 40, 30, image=exr)
    assert theirs["image"]["equal_to"] and ours["image"] == theirs["image"]
