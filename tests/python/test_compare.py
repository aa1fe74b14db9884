"""phongdiff.compare: the figures and the verdict of `phongdiff compare --json`."""
import threading

import numpy as np
import pytest

import phongdiff
from conftest import SCENES, load_json


@pytest.fixture(scope="module")
def pair(tmp_path_factory, cli):
    """A Phong and a Gouraud render of the sphere, as PNG and as EXR files."""
    d = tmp_path_factory.mktemp("pair")
    files = {}
    for shader in ("phong", "gouraud"):
        for ext in ("png", "exr"):
            out = d / ("%s.%s" % (shader, ext))
            cli("render", SCENES / "sphere.json", "--shader", shader, "--size", "96x80",
                "-o", out, check_codes=(0,))
            files[shader, ext] = out
    return files


def cli_json(cli, tmp_path, a, b, *flags):
    out = tmp_path / "cli.json"
    p = cli("compare", a, b, "--json", out, *flags)
    j = load_json(out)
    assert (p.returncode == 0) == j["pass"]
    return j


@pytest.mark.parametrize("ext", ["png", "exr"])
@pytest.mark.parametrize("tolerance,flags", [
    (None, []), ("piglit", ["--tolerance", "piglit"]), ("exact", ["--tolerance", "exact"]),
])
def test_figures_and_verdict_are_the_cli_json(cli, tmp_path, pair, ext, tolerance, flags):
    a, b = pair["phong", ext], pair["gouraud", ext]
    theirs = cli_json(cli, tmp_path, a, b, *flags)
    c = phongdiff.compare(a, b, tolerance)
    assert c.json == theirs
    metrics = {k: v for k, v in theirs.items() if k not in ("tolerance", "verdict", "pass")}
    assert c.metrics == metrics
    assert c.verdict == theirs["verdict"]
    assert c.passed == theirs["pass"]
    assert c.classes == theirs["classes"]
    assert metrics["max_abs_error"] > 0  # the renders differ: the figures are not all zero


def test_arrays_give_the_figures_of_their_files(pair):
    a_file, b_file = pair["phong", "png"], pair["gouraud", "png"]
    from_files = phongdiff.compare(a_file, b_file, "piglit")
    # The PNG's bytes as uint8 arrays: the same floats as reading the files.
    a8 = np.round(phongdiff.read_image(a_file) * 255).astype(np.uint8)
    b8 = np.round(phongdiff.read_image(b_file) * 255).astype(np.uint8)
    assert phongdiff.compare(a8, b8, "piglit").json == from_files.json
    # Non-contiguous views and float64 give the same figures as contiguous float32.
    a32, b32 = phongdiff.read_image(a_file), phongdiff.read_image(b_file)
    wide = np.zeros((a32.shape[0], a32.shape[1] * 2, 4), np.float64)
    wide[:, ::2] = a32
    assert phongdiff.compare(wide[:, ::2], b32.astype(np.float64), "piglit").json == \
        from_files.json


def test_limits_join_the_preset_as_the_cli_flags(cli, tmp_path, pair):
    a, b = pair["phong", "exr"], pair["gouraud", "exr"]
    theirs = cli_json(cli, tmp_path, a, b, "--tolerance", "piglit", "--min-psnr", "60",
                      "--max-error", "0.5")
    c = phongdiff.compare(a, b, "piglit", min_psnr_db=60, max_error=0.5)
    assert c.json == theirs
    assert not c.passed and c.verdict["outcome"] == "FAIL"


def test_over_threshold_and_ignore_aa_are_the_cli_flags(cli, tmp_path, pair):
    a, b = pair["phong", "png"], pair["gouraud", "png"]
    theirs = cli_json(cli, tmp_path, a, b, "--over-threshold", "0.02", "--ignore-aa")
    assert phongdiff.compare(a, b, over_threshold=0.02, ignore_aa=True).json == theirs


def as_bytes(picture):
    return np.round(np.clip(picture, 0, 1) * 255).astype(np.uint8)


def test_heatmap_and_signed_map_are_the_cli_pictures(cli, tmp_path, pair):
    a, b = pair["phong", "exr"], pair["gouraud", "exr"]
    cli("compare", a, b, "--out", tmp_path / "out")
    c = phongdiff.compare(a, b)
    for picture, name in ((c.heatmap(), "heatmap.png"), (c.signed_map(), "signed.png")):
        theirs = phongdiff.read_image(tmp_path / "out" / name)
        assert picture.dtype == np.float32 and picture.shape == theirs.shape, name
        assert np.array_equal(as_bytes(picture), as_bytes(theirs)), name
    assert not np.array_equal(c.heatmap(), c.signed_map())


def test_report_html_writes_the_compare_out_set(tmp_path, pair):
    c = phongdiff.compare(pair["phong", "exr"], pair["gouraud", "exr"], "exact")
    path = c.report_html(str(tmp_path / "report"))
    assert path.endswith("report.html")
    html = open(path).read()
    assert "FAIL" in html and "heatmap.png" in html
    for name in ("a.png", "b.png", "heatmap.png", "signed.png", "comparison.json"):
        assert (tmp_path / "report" / name).exists(), name
    assert load_json(tmp_path / "report" / "comparison.json") == c.json


def test_equal_images_pass_exact():
    image = phongdiff.render(SCENES / "sphere.json", size=(32, 32))
    c = phongdiff.compare(image, image.copy(), "exact")
    assert c.passed and c.metrics["identical"] and c.worst_pixel is None


def test_compares_from_threads_agree(pair):
    a = phongdiff.read_image(pair["phong", "exr"])
    b = phongdiff.read_image(pair["gouraud", "exr"])
    expected = phongdiff.compare(a, b, "piglit").json
    results = [None] * 4

    def work(i):
        results[i] = phongdiff.compare(a, b, "piglit").json

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [expected] * 4
