"""A reduced run of scripts/accuracy.py: armillary is no worse than scipy on any conversion."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

pytest.importorskip("mpmath")
pytest.importorskip("scipy")

_SCRIPT = Path(__file__).resolve().parent.parent / "scripts" / "accuracy.py"


def _load():
    spec = importlib.util.spec_from_file_location("armillary_accuracy", _SCRIPT)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_no_worse_than_scipy():
    rows = _load().run(n=40, seed=7)
    convs = {r[0] for r in rows}
    assert len(convs) >= 10  # every conversion was measured
    bad = [r for r in rows if r[3] > r[4] * 1.5 + 4.0]
    assert not bad, bad
    # and within a few ulps everywhere (errors are in units of eps)
    assert max(r[3] for r in rows) < 8.0, max(rows, key=lambda r: r[3])


def test_same_seed_same_report_and_hand_written_sections_are_kept():
    mod = _load()
    assert mod.run(n=3, seed=11) == mod.run(n=3, seed=11)
    assert mod.run(n=3, seed=11) != mod.run(n=3, seed=12)
    assert "seeded with 11" in mod.markdown(mod.run(n=3, seed=11), 3, 1.0, 11)
    text = "# Accuracy\n\n| a | b |\n\n## Angular velocity\n\nkept.\n\n## More\n"
    assert mod.hand_written(text) == "## Angular velocity\n\nkept.\n\n## More\n"
    assert mod.hand_written("# Accuracy\n\nno sections\n") == ""
