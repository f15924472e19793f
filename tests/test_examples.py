"""Every examples/*.py runs in a subprocess, exits 0 and prints something."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import armillary

EXAMPLES = sorted((Path(__file__).resolve().parent.parent / "examples").glob("*.py"))


def _missing(path: Path) -> list[str]:
    """Names listed on an example's ``# needs:`` line that armillary does not export yet."""
    m = re.search(r"^# needs: (.+)$", path.read_text(), re.MULTILINE)
    names = m.group(1).replace(",", " ").split() if m else []
    return [n for n in names if not hasattr(armillary, n)]


def test_there_are_examples():
    assert len(EXAMPLES) >= 17


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_example_runs(path: Path):
    missing = _missing(path)
    assert not missing, f"armillary does not export {', '.join(missing)}"
    env = dict(os.environ)
    # Import the same armillary this test process uses (installed, or the source tree).
    env["PYTHONPATH"] = os.pathsep.join(
        [str(Path(armillary.__file__).resolve().parent.parent), env.get("PYTHONPATH", "")]
    )
    proc = subprocess.run(
        # -W: an example that uses a deprecated name fails (docs/conventions.md, "Names")
        [sys.executable, "-W", "error::DeprecationWarning", str(path)],
        capture_output=True,
        text=True,
        timeout=60,
        env=env,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip(), f"{path.name} printed nothing"
    assert path.read_text().lstrip().startswith('"""'), "examples begin with a docstring"
