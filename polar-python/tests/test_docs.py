"""docs/python.md runs: its Python blocks, in order, as one script (all but those marked
as needing a cluster)."""

import re
import subprocess
import sys

from conftest import WORKSPACE

DOC = WORKSPACE / "docs" / "python.md"


def runnable_blocks(text):
    blocks = []
    for match in re.finditer(r"(?:(<!--[^\n]*-->)\n)?```python\n(.*?)```", text, re.S):
        marker, code = match.groups()
        if marker is None or "not run" not in marker:
            blocks.append(code)
    return blocks


def test_the_python_guide_runs_as_written(tmp_path):
    blocks = runnable_blocks(DOC.read_text())
    assert len(blocks) >= 5
    script = tmp_path / "guide.py"
    script.write_text("\n".join(blocks))
    run = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "scaled.png").stat().st_size > 10_000
    assert re.search(r"\d+ of 81 starts settle", run.stdout), run.stdout


def test_the_packages_docstrings_run_as_written():
    import doctest

    import polar_controller
    from polar_controller import park

    for module in (polar_controller, park):
        result = doctest.testmod(module)
        assert result.attempted > 0 and result.failed == 0, module.__name__
