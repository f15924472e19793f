"""Shared test functions and hypothesis strategies.

Test names say their kind: ``test_golden_*`` follow from verified Unity code or docs
(grade G of docs/unity-semantics.md §0.1), ``test_model_*`` from that page's model of a
native function (grade M), ``test_*_property`` are hypothesis properties,
``test_*_vs_scipy`` differential tests.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings
from hypothesis import strategies as st

import armillary as am
from armillary.viewer.screenshots import CHROMIUM, CHROMIUM_FLAGS
from demo_pages import IN_CI, SHOTS, require

# Developers explore new random examples on every run; CI (CI=true) replays a fixed set so
# that a landing is never decided by the luck of the draw. Failures found while developing
# become explicit regression tests.
settings.register_profile("armillary", max_examples=150, deadline=None)
settings.register_profile("ci", max_examples=150, deadline=None, derandomize=True)
settings.load_profile("ci" if os.environ.get("CI") else "armillary")

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
angles_deg = st.floats(-720, 720, allow_nan=False, allow_infinity=False)
vec3s = st.tuples(finite, finite, finite)


@st.composite
def unit_quats(draw) -> am.Quaternion:
    """Uniform-ish unit quaternions (normalised Gaussian 4-vectors, away from zero)."""
    c = draw(st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 4))
    n = math.sqrt(sum(x * x for x in c))
    if n < 1e-3:
        c, n = (0.0, 0.0, 0.0, 1.0), 1.0
    return am.Quaternion(*(x / n for x in c))


def trs_np(p, q, s) -> np.ndarray:
    """T·R·S built by hand (an independent reference for the scene tests): the rotation
    matrix of the unit quaternion (x, y, z, w), its columns scaled, the translation added."""
    x, y, z, w = (float(c) for c in q)
    r = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    m = np.eye(4)
    m[:3, :3] = r * np.asarray(s, dtype=float)
    m[:3, 3] = np.asarray(p, dtype=float)
    return m


def close(a, b, atol: float = 1e-9) -> bool:
    """Component-wise closeness of anything array-like (Vector3, Quaternion, arrays)."""
    return bool(
        np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=atol, rtol=0)
    )


def same_rotation(p, q, atol: float = 1e-9) -> bool:
    """True when quaternions p and q are the same rotation (q or -q)."""
    a, b = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    return bool(np.allclose(a, b, atol=atol, rtol=0) or np.allclose(a, -b, atol=atol, rtol=0))


def check_unity_spellings(cls: type, sample: object) -> int:
    """Every Unity spelling installed on ``cls`` (``armillary._snake_case``) raises an
    AttributeError on the class and on ``sample``, naming an attribute that exists and that
    the spelling maps to; none is listed by ``dir(sample)``. Returns how many there are."""
    import re

    from armillary._snake_case import _SnakeCaseHint, snake_case

    spellings = [n for n, a in vars(cls).items() if isinstance(a, _SnakeCaseHint)]
    for spelling in spellings:
        for owner, what in ((cls, f"'{cls.__name__}'"), (sample, f"'{cls.__name__}' object")):
            try:
                getattr(owner, spelling)
            except AttributeError as e:
                m = re.fullmatch(
                    re.escape(f"{what} has no attribute '{spelling}'; armillary uses snake_case: ")
                    + re.escape(cls.__name__)
                    + r"\.(\w+)",
                    str(e),
                )
                assert m, str(e)
                name = m.group(1)
                assert snake_case(spelling) == name.lower()
                getattr(owner, name)  # exists
            else:
                raise AssertionError(f"{cls.__name__}.{spelling} did not raise")
        assert not hasattr(sample, spelling)
    assert not set(spellings) & set(dir(sample))
    return len(spellings)


# ---------------------------------------------------------------- the demo in a browser
# (module-scoped: each browser-test module gets its own demo server and browser; the
# helpers that drive the pages are in demo_pages.py)


@pytest.fixture(scope="module")
def demo():
    pytest.importorskip("viser") if not IN_CI else None
    from armillary.viewer.app import DemoApp

    app = DemoApp(port=0)
    yield app
    app.stop()


@pytest.fixture(scope="module")
def browser():
    require(Path(CHROMIUM).exists(), f"{CHROMIUM} is not installed (apt-get install chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        require(False, "the playwright client is not installed (pip install playwright)")
    SHOTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS, headless=True)
        yield b
        b.close()
