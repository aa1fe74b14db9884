"""pytest plugin: image regression tests against phongdiff goldens.

    def test_teapot(phongdiff_image):
        phongdiff_image.check(my_render(), "teapot", tolerance="piglit")

The golden is <goldens>/<test module>/<test name>/<name>.exr; <goldens> is goldens/
beside the test file, or the phongdiff_goldens ini option (relative to the ini file).
--phongdiff-update rewrites the goldens of failing and new checks, as `regress --update`;
--phongdiff-update-missing writes only the absent ones, as `regress --update-missing`.
A failing check writes report.html (the pictures, the figures, the verdict) under the
test's tmp dir and names it, with the golden, in the failure message.
"""

import os
import re
from pathlib import Path

import pytest

import phongdiff

_UPDATE = "--phongdiff-update"
_UPDATE_MISSING = "--phongdiff-update-missing"


def pytest_addoption(parser):
    group = parser.getgroup("phongdiff", "phongdiff image regression")
    group.addoption(_UPDATE, action="store_true", default=False,
                    help="rewrite the goldens of failing and new phongdiff_image checks")
    group.addoption(_UPDATE_MISSING, action="store_true", default=False,
                    help="write the phongdiff_image goldens that are absent, touch no other")
    parser.addini("phongdiff_goldens",
                  "folder of the phongdiff_image goldens (default: goldens/ beside each "
                  "test file), relative to the ini file", default=None)


def _safe(name):
    """A test or check name as one path component."""
    return re.sub(r"[^A-Za-z0-9_.\-\[\]=,+]", "_", name) or "_"


class ImageChecker:
    """The phongdiff_image fixture: check(image_or_path, name, tolerance, **limits)."""

    def __init__(self, request, tmp_path):
        self._request = request
        self._tmp_path = tmp_path
        config = request.config
        self._update = config.getoption(_UPDATE)
        self._update_missing = config.getoption(_UPDATE_MISSING)
        test_file = Path(str(request.node.fspath))
        ini = config.getini("phongdiff_goldens")
        if ini:
            base = Path(config.inipath).parent if config.inipath else Path(config.rootpath)
            self.goldens = (base / ini).resolve()
        else:
            self.goldens = test_file.parent / "goldens"
        self._folder = self.goldens / _safe(test_file.stem) / _safe(request.node.name)
        self.updated = []

    def golden_path(self, name):
        """Where the golden of check `name` is."""
        return self._folder / (_safe(name) + ".exr")

    def _write(self, image, golden):
        golden.parent.mkdir(parents=True, exist_ok=True)
        phongdiff.write_image(golden, image)
        self.updated.append(golden)

    def check(self, image_or_path, name, tolerance="piglit", **limits):
        """Compare an image (array or PNG/EXR path) with its golden under `tolerance`
        (a preset name or dict, with limits such as min_psnr_db=40 over it); fail the
        test with the verdict's failing checks, the worst pixel and report.html's path.
        Returns the Comparison, or None when the golden was written."""
        image = image_or_path
        if isinstance(image, (str, os.PathLike)):
            image = phongdiff.read_image(image)
        golden = self.golden_path(name)
        if not golden.exists():
            if self._update or self._update_missing:
                self._write(image, golden)
                return None
            pytest.fail("phongdiff_image.check(%r): no golden %s; run pytest with %s to "
                        "create it (or %s)" % (name, golden, _UPDATE_MISSING, _UPDATE),
                        pytrace=False)
        try:
            c = phongdiff.compare(image, golden, tolerance, **limits)
        except phongdiff.InputError as e:
            if self._update:
                self._write(image, golden)
                return None
            pytest.fail("phongdiff_image.check(%r) against golden %s: %s; run pytest with %s "
                        "to rewrite it" % (name, golden, e, _UPDATE), pytrace=False)
        if c.passed:
            return c
        if self._update:
            self._write(image, golden)
            return None
        report = c.report_html(str(self._tmp_path / ("phongdiff-" + _safe(name))))
        pytest.fail(self._message(name, golden, c, report), pytrace=False)

    @staticmethod
    def _message(name, golden, c, report):
        v = c.verdict
        lines = ["phongdiff_image.check(%r): %s%s against golden %s" % (
            name, v["outcome"], " (%s)" % v["preset"] if v.get("preset") else "", golden)]
        for check in v["checks"]:
            if not check["pass"] and not check["warn_only"]:
                lines.append("  %s: %s (value %s, limit %s)" % (
                    check["name"], check["text"], _num(check["value"]), _num(check["limit"])))
        w = c.worst_pixel
        if w is not None:
            lines.append("  worst pixel (%d, %d), row 0 at the top: error %.6g" % (
                w["x"], w["y"], w["error"]))
        lines.append("  report: %s" % report)
        lines.append("  golden: %s" % golden)
        lines.append("  to accept the new image: pytest %s" % _UPDATE)
        return "\n".join(lines)


def _num(v):
    return "n/a" if v is None else "%.6g" % v


@pytest.fixture
def phongdiff_image(request, tmp_path):
    """Image regression against goldens: phongdiff_image.check(image_or_path, name,
    tolerance="piglit", **limits) (see the pytest_phongdiff module)."""
    return ImageChecker(request, tmp_path)
