"""The README's Python example runs as written, from the repository's root."""
import os
import re

from conftest import SOURCE_DIR


def readme_example():
    text = (SOURCE_DIR / "README.md").read_text()
    section = text[text.index("\n## Python\n"):]
    section = section[:section.index("\n## ", 1)]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 1, "the Python section has one example"
    return blocks[0]


def test_readme_example_runs(capsys):
    code = readme_example()
    assert len(code.strip().splitlines()) <= 5  # the "five lines"
    cwd = os.getcwd()
    os.chdir(SOURCE_DIR)
    try:
        exec(compile(code, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    passed, psnr, best = capsys.readouterr().out.split()
    assert passed == "False"  # Gouraud against Phong is outside piglit's limits
    assert 20 < float(psnr) < 60
    assert best == "other_shading"  # the mistake diagnose names for the wrong shader
