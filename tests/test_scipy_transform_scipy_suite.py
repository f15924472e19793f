"""scipy's own test suites of ``scipy.spatial.transform``, run against armillary.

Each suite is copied from the installed scipy into a temporary directory with one change:
the names under test (``Rotation``, ``Slerp``, ``RotationSpline``, ``RigidTransform``) are
imported from armillary instead of scipy. scipy's array-API decorators
(``make_xp_test_case``, ``make_xp_pytest_marks``) keep scipy's functions, which they use as
keys of scipy's tables, and scipy's private functions (``_rotation_spline``'s,
``normalize_dual_quaternion``) stay scipy's. The suites run in a child pytest with scipy's
``conftest`` as a plugin and ``SCIPY_ARRAY_API=1``, so the ``xp`` fixture is every array
library installed (NumPy, and array_api_strict and JAX with the test extra; PyTorch and
CuPy where they are installed): arrays of each go in, and the same library's come out.

The tests armillary is known to fail are listed below with the reason, and marked
``xfail(strict=True)`` in the child run: a new failure fails the test, and so does a listed
test that passes (the list must then shrink). docs/scipy-compatibility.md explains each.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import armillary

scipy_tests = pytest.importorskip("scipy.spatial.transform.tests")

SUITE = Path(scipy_tests.__file__).parent
# the directory holding the armillary this process imported (site-packages after
# `pip install .`, python/ in a development build): the child imports the same one
PYTHON_DIR = Path(armillary.__file__).resolve().parent.parent

# test id (as pytest prints it, without the file) -> why armillary fails it
XFAIL: dict[str, dict[str, str]] = {
    "test_rotation.py": {
        "test_cython_backend_selection": (
            "asserts scipy's private backend modules (Rotation._backend is "
            "scipy.spatial.transform._rotation_cy); armillary has one backend, Rust"
        ),
    },
    "test_rotation_spline.py": {},
    "test_rotation_groups.py": {},
    "test_rigid_transform.py": {},
}

# With a lazy array library (JAX), scipy does not raise for bad values, because a JAX array
# may be traced (its values unknown): it returns NaN where it would raise for NumPy, and
# these tests check that. armillary reads JAX arrays' values (through DLPack, computing
# eagerly), so it raises as for NumPy.
LAZY = (
    "with JAX, scipy returns NaN for bad values instead of raising (a traced array's "
    "values are unknown); armillary computes eagerly and raises as for NumPy"
)
for _suite, _names in {
    "test_rotation.py": [
        "test_zero_norms_from_quat", "test_from_matrix_non_positive_determinant",
        "test_mean_input_validation", "test_align_vectors_invalid_input",
        "test_slerp_equal_times", "test_slerp_decreasing_times",
        "test_slerp_call_time_out_of_range", "test_from_davenport_invalid_input",
    ],
    "test_rigid_transform.py": [
        "test_from_matrix[jax.numpy-1]", "test_from_matrix[jax.numpy-2]",
        "test_from_matrix[jax.numpy-3]", "test_input_validation",
        "test_mean_invalid_weights",
    ],
}.items():  # fmt: skip
    for _name in _names:
        XFAIL[_suite][_name if "[" in _name else f"{_name}[jax.numpy]"] = LAZY

# The libraries whose parameterisations must run (they are in the test extra).
REQUIRED_LIBRARIES = ("numpy", "array_api_strict", "jax.numpy")

# The names each suite imports from scipy.spatial.transform, and which of them are
# armillary's under test.
ARMILLARY_NAMES = ("Rotation", "Slerp", "RotationSpline", "RigidTransform")


def _balanced_end(text: str, open_paren: int) -> int:
    """The index just after the parenthesis closing the one at ``open_paren``."""
    depth = 0
    for i in range(open_paren, len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return i + 1
    raise ValueError("unbalanced parentheses")


def rewrite(source: str) -> str:
    """scipy's test module ``source`` with armillary's classes under test.

    ``from scipy.spatial.transform import A, B`` imports scipy's classes as ``_scipy_A``
    and armillary's as ``A``; inside the array-API decorators and ``lazy_xp_modules`` the
    names are turned back to scipy's.
    """
    m = re.search(r"^from scipy\.spatial\.transform import ([\w, ]+)$", source, re.M)
    if m is None:
        raise ValueError("no `from scipy.spatial.transform import …` line")
    names = [n.strip() for n in m.group(1).split(",")]
    ours = [n for n in names if n in ARMILLARY_NAMES]
    imports = (
        "from scipy.spatial.transform import "
        + ", ".join(f"{n} as _scipy_{n}" for n in names)
        + "\nfrom armillary.scipy_transform import "
        + ", ".join(ours)
    )
    source = source[: m.start()] + imports + source[m.end() :]
    to_scipy = re.compile(r"\b(" + "|".join(ours) + r")\b")
    out, pos = [], 0
    for call in re.finditer(r"\b(make_xp_test_case|make_xp_pytest_marks)\(", source):
        if call.start() < pos:
            continue
        end = _balanced_end(source, call.end() - 1)
        out.append(source[pos : call.start()])
        out.append(to_scipy.sub(r"_scipy_\1", source[call.start() : end]))
        pos = end
    out.append(source[pos:])
    source = "".join(out)
    return re.sub(
        r"^lazy_xp_modules = \[.*\]$",
        lambda lm: to_scipy.sub(r"_scipy_\1", lm.group(0)),
        source,
        flags=re.M,
    )


CONFTEST = textwrap.dedent(
    """
    import json
    import pytest

    pytest_plugins = ["scipy.conftest"]
    XFAIL = json.loads({xfail!r})


    def pytest_collection_modifyitems(config, items):
        for item in items:
            reason = XFAIL.get(item.path.name, {{}}).get(item.name)
            if reason is not None:
                item.add_marker(pytest.mark.xfail(reason=reason, strict=True))
    """
)


def run_suite(tmp_path: Path, name: str) -> dict[str, int]:
    """Runs scipy's ``name`` against armillary in a child pytest; returns the outcome
    counts and fails with the child's report unless every test passed or failed as
    listed in ``XFAIL``."""
    src = SUITE / name
    if not src.is_file():
        pytest.skip(f"this scipy has no {name}")
    (tmp_path / name).write_text(rewrite(src.read_text()))
    (tmp_path / "conftest.py").write_text(CONFTEST.format(xfail=json.dumps(XFAIL)))
    report = tmp_path / "report.json"
    env = {k: v for k, v in os.environ.items() if not k.startswith("SCIPY_ARRAY_API")}
    env["SCIPY_ARRAY_API"] = "1"
    env["PYTHONPATH"] = os.pathsep.join([str(PYTHON_DIR), env.get("PYTHONPATH", "")])
    plugin = tmp_path / "outcomes.py"
    plugin.write_text(
        textwrap.dedent(
            f"""
            import json
            counts = {{}}
            ids = set()

            passed = {{}}

            def pytest_runtest_logreport(report):
                if report.when == "call" or report.outcome != "passed":
                    key = "xfailed" if hasattr(report, "wasxfail") else report.outcome
                    if report.when == "call" or report.outcome == "skipped":
                        counts[key] = counts.get(key, 0) + 1
                        ids.add(report.nodeid.split("::", 1)[1])
                    if report.when == "call" and key == "passed" and "[" in report.nodeid:
                        xp = report.nodeid.split("[", 1)[1].split("-", 1)[0].rstrip("]")
                        if xp in {{"numpy", "array_api_strict", "jax.numpy", "torch", "cupy",
                                  "dask.array"}}:
                            passed[xp] = passed.get(xp, 0) + 1

            def pytest_sessionfinish(session):
                with open({str(report)!r}, "w") as f:
                    json.dump({{"counts": counts, "ids": sorted(ids), "by_library": passed}}, f)
            """
        )
    )
    proc = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "outcomes",
         "-W", "ignore::DeprecationWarning", "--rootdir", str(tmp_path), name],
        cwd=tmp_path,
        env={**env, "PYTHONPATH": os.pathsep.join([str(tmp_path), env["PYTHONPATH"]])},
        capture_output=True,
        text=True,
        timeout=600,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout[-6000:] + proc.stderr[-3000:]
    result = json.loads(report.read_text())
    stale = set(XFAIL[name]) - set(result["ids"])
    assert not stale, f"listed in XFAIL but not collected: {sorted(stale)}"
    counts: dict[str, int] = result["counts"]
    counts.update({f"passed[{k}]": v for k, v in result["by_library"].items()})
    print(name, counts)
    return counts


def _each_library_ran(counts: dict[str, int], at_least: int) -> None:
    """Every required library's parameterisation passed at least ``at_least`` tests."""
    short = {k: v for k, v in counts.items() if k.startswith("passed[")}
    for lib in REQUIRED_LIBRARIES:
        assert counts.get(f"passed[{lib}]", 0) >= at_least, (lib, short)


def test_rewrite_keeps_the_decorators_on_scipys_functions() -> None:
    src = textwrap.dedent(
        """
        from scipy.spatial.transform import Rotation, Slerp
        lazy_xp_modules = [Rotation, Slerp]
        pytestmark = make_xp_pytest_marks(Rotation.as_quat, Rotation.from_quat)
        @make_xp_test_case(Rotation.inv,
                           Slerp.__call__)
        def test_x():
            Rotation.from_quat(q)
        """
    )
    out = rewrite(src)
    assert "from armillary.scipy_transform import Rotation, Slerp" in out
    assert "import Rotation as _scipy_Rotation, Slerp as _scipy_Slerp" in out
    assert "lazy_xp_modules = [_scipy_Rotation, _scipy_Slerp]" in out
    assert "make_xp_pytest_marks(_scipy_Rotation.as_quat, _scipy_Rotation.from_quat)" in out
    assert "@make_xp_test_case(_scipy_Rotation.inv,\n" in out
    assert "                   _scipy_Slerp.__call__)" in out
    assert "    Rotation.from_quat(q)" in out


def test_scipys_rotation_suite(tmp_path: Path) -> None:
    counts = run_suite(tmp_path, "test_rotation.py")
    assert counts.get("passed", 0) > 800
    _each_library_ran(counts, 250)


def test_scipys_rigid_transform_suite(tmp_path: Path) -> None:
    counts = run_suite(tmp_path, "test_rigid_transform.py")
    assert counts.get("passed", 0) > 250
    _each_library_ran(counts, 80)


def test_scipys_rotation_groups_suite(tmp_path: Path) -> None:
    counts = run_suite(tmp_path, "test_rotation_groups.py")
    assert counts.get("passed", 0) > 10


def test_scipys_rotation_spline_suite(tmp_path: Path) -> None:
    counts = run_suite(tmp_path, "test_rotation_spline.py")
    assert counts.get("passed", 0) > 5
