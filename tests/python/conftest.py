"""Shared fixtures: the phongdiff executable of the build and the repository's files."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("PHONGDIFF_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SCENES = SOURCE_DIR / "data" / "scenes"


@pytest.fixture(scope="session")
def exe():
    path = os.environ.get("PHONGDIFF_EXE")
    if not path or not os.path.exists(path):
        pytest.skip("PHONGDIFF_EXE (the phongdiff executable of the build) is not set")
    return path


@pytest.fixture(scope="session")
def cli(exe):
    """Runs phongdiff with `args`; returns the CompletedProcess (text)."""
    def run(*args, check_codes=(0, 1)):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        assert p.returncode in check_codes, (args, p.returncode, p.stderr)
        return p
    return run


def load_json(path):
    with open(path) as f:
        return json.load(f)
