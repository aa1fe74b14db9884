"""scripts/install-python.sh installs an importable package whose pytest plugin pytest
finds through the pytest11 entry point, with nothing but the target folder on the path."""
import os
import subprocess
import sys

import pytest

from conftest import SCENES, SOURCE_DIR


def test_installed_package_imports_and_registers_the_plugin(tmp_path):
    build = os.environ.get("PHONGDIFF_PYTHON_BUILD")
    if not build:
        pytest.skip("PHONGDIFF_PYTHON_BUILD (the build's python folder) is not set")
    target = tmp_path / "site"
    env = dict(os.environ, BUILD_DIR=os.path.dirname(build), PYTHON=sys.executable)
    subprocess.run([str(SOURCE_DIR / "scripts" / "install-python.sh"), str(target)], env=env,
                   check=True)
    assert (target / "phongdiff" / "__init__.pyi").exists()
    suite = tmp_path / "suite"
    suite.mkdir()
    (suite / "test_it.py").write_text(
        "import phongdiff\n"
        "def test_it(phongdiff_image):\n"
        "    assert phongdiff.__file__.startswith(%r)\n"
        "    phongdiff_image.check(phongdiff.render(%r, size=(16, 16)), 'x')\n"
        % (str(target), str(SCENES / "sphere.json")))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(target)  # the build's folder is not on the path
    p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        "--phongdiff-update-missing", "test_it.py"], cwd=suite, env=env,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr
    assert (suite / "goldens" / "test_it" / "test_it" / "x.exr").exists()
