"""The phongdiff_image fixture, run through pytest's pytester as a user's suite runs it."""
import pytest

import phongdiff
from conftest import SCENES

pytest_plugins = ["pytester"]

TEST_FILE = '''
import numpy as np
import phongdiff

SHADER = "{shader}"

def test_sphere(phongdiff_image):
    image = phongdiff.render(r"{scene}", shader=SHADER, size=(64, 48))
    phongdiff_image.check(image, "sphere", tolerance="piglit")
'''


def write_test(pytester, shader):
    return pytester.makepyfile(test_render=TEST_FILE.format(shader=shader,
                                                            scene=SCENES / "sphere.json"))


def plugin_installed():
    """Whether an installed phongdiff registers the plugin already (install-python.sh)."""
    from importlib.metadata import entry_points
    return any(e.name == "phongdiff" for e in entry_points(group="pytest11"))


def run(pytester, *args):
    load = [] if plugin_installed() else ["-p", "phongdiff.pytest_phongdiff"]
    return pytester.runpytest_subprocess(*load, *args)


def golden(pytester):
    return pytester.path / "goldens" / "test_render" / "test_sphere" / "sphere.exr"


def test_missing_golden_fails_and_says_how_to_create_it(pytester):
    write_test(pytester, "phong")
    r = run(pytester)
    r.assert_outcomes(failed=1)
    r.stdout.fnmatch_lines(["*no golden*sphere.exr*--phongdiff-update-missing*"])
    assert not golden(pytester).exists()


def test_update_missing_writes_the_golden_then_the_test_passes(pytester):
    write_test(pytester, "phong")
    run(pytester, "--phongdiff-update-missing").assert_outcomes(passed=1)
    g = golden(pytester)
    assert g.exists()
    expected = phongdiff.render(SCENES / "sphere.json", size=(64, 48))
    assert (phongdiff.read_image(g) == expected).all()
    run(pytester).assert_outcomes(passed=1)


def test_changed_image_fails_with_the_checks_worst_pixel_and_report(pytester):
    write_test(pytester, "phong")
    run(pytester, "--phongdiff-update-missing").assert_outcomes(passed=1)
    write_test(pytester, "gouraud")
    r = run(pytester)
    r.assert_outcomes(failed=1)
    out = r.stdout.str()
    assert "FAIL (piglit)" in out
    assert "(value " in out and ", limit " in out
    assert "worst pixel (" in out
    report = [line.split("report: ", 1)[1].strip() for line in out.splitlines()
              if "report: " in line]
    assert report and report[0].endswith("report.html")
    from pathlib import Path
    assert Path(report[0]).exists() and "FAIL" in Path(report[0]).read_text()
    assert "golden: " + str(golden(pytester)) in out
    # --phongdiff-update-missing leaves an existing golden alone: still failing.
    run(pytester, "--phongdiff-update-missing").assert_outcomes(failed=1)


def test_update_rewrites_the_failing_golden_then_the_test_passes(pytester):
    write_test(pytester, "phong")
    run(pytester, "--phongdiff-update-missing").assert_outcomes(passed=1)
    write_test(pytester, "gouraud")
    run(pytester).assert_outcomes(failed=1)
    run(pytester, "--phongdiff-update").assert_outcomes(passed=1)
    run(pytester).assert_outcomes(passed=1)
    expected = phongdiff.render(SCENES / "sphere.json", shader="gouraud", size=(64, 48))
    assert (phongdiff.read_image(golden(pytester)) == expected).all()


def test_goldens_ini_option_moves_the_goldens(pytester):
    pytester.makeini("[pytest]\nphongdiff_goldens = shared/golden_images\n")
    write_test(pytester, "phong")
    run(pytester, "--phongdiff-update-missing").assert_outcomes(passed=1)
    assert (pytester.path / "shared" / "golden_images" / "test_render" / "test_sphere" /
            "sphere.exr").exists()
    assert not golden(pytester).exists()


def test_limits_tighten_the_preset(pytester):
    pytester.makepyfile(test_limits='''
import phongdiff

def test_tight(phongdiff_image):
    image = phongdiff.render(r"%s", size=(32, 32))
    phongdiff_image.check(image, "a")
    noisy = image.copy()
    noisy[16, 16, 0] += 0.002
    phongdiff_image.check(noisy, "a")  # within piglit
    phongdiff_image.check(noisy, "a", max_error=0.001)
''' % (SCENES / "sphere.json"))
    run(pytester, "--phongdiff-update-missing").assert_outcomes(failed=1)
    r = run(pytester)
    r.assert_outcomes(failed=1)
    r.stdout.fnmatch_lines(["*max_error*limit 0.001*", "*worst pixel (16, 16)*"])
