"""The ``>>>`` examples in the package's docstrings run and print what they show.

Every module of :mod:`armillary` (and the compiled module's docstrings) is searched with
:class:`doctest.DocTestFinder`; examples that need a browser or a server are marked
``# doctest: +SKIP`` where they stand. The finder does not look at the properties and
static methods of compiled classes (``Vector3.magnitude``, ``Vector3.ortho_normalize``):
their examples are collected separately.
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil

import pytest

import armillary

MODULES = sorted(
    {"armillary", "armillary._core"}
    | {m.name for m in pkgutil.walk_packages(armillary.__path__, "armillary.")}
)
# deprecated modules re-export the new ones (importing them warns); their examples are
# the new modules'
DEPRECATED = {"armillary.rotations", "armillary.rotation", "armillary.scenes", "armillary.convert"}
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


@pytest.mark.parametrize("name", [m for m in MODULES if m not in DEPRECATED])
def test_docstring_examples(name):
    if name.startswith("armillary.viewer"):
        pytest.importorskip("viser")
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    report: list[str] = []
    for test in finder.find(module, name, globs={"np": __import__("numpy"), **vars(module)}):
        runner.run(test, out=report.append)
    assert runner.failures == 0, "".join(report)


def test_the_package_has_docstring_examples():
    finder = doctest.DocTestFinder(exclude_empty=True)
    count = 0
    for name in MODULES:
        if name in DEPRECATED or name.startswith("armillary.viewer"):
            continue
        module = importlib.import_module(name)
        count += sum(len(t.examples) for t in finder.find(module, name))
    assert count > 20


def _compiled_member_tests() -> list[doctest.DocTest]:
    """The examples of the compiled classes' members that DocTestFinder leaves out."""
    finder = doctest.DocTestFinder(exclude_empty=True)
    seen = {t.name for t in finder.find(armillary, "armillary")}
    parser = doctest.DocTestParser()
    globs = {"np": __import__("numpy"), **vars(armillary)}
    tests = []
    classes = [c for c in vars(armillary._core).values() if inspect.isclass(c)]
    for cls in classes:
        for attr, value in vars(cls).items():
            name = f"armillary.{cls.__name__}.{attr}"
            if isinstance(value, staticmethod):
                value = value.__func__
            if name in seen or isinstance(value, cls) or attr.startswith("_"):
                continue  # found already; a constant (Vector3.up) has the class's docstring
            doc = getattr(value, "__doc__", None)
            if isinstance(doc, str) and ">>>" in doc:
                tests.append(parser.get_doctest(doc, dict(globs), name, None, 0))
    return tests


def test_compiled_member_examples():
    tests = _compiled_member_tests()
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    report: list[str] = []
    for test in tests:
        runner.run(test, out=report.append)
    assert runner.failures == 0, "".join(report)
    names = {t.name for t in tests}
    assert {"armillary.Vector3.magnitude", "armillary.Vector3.ortho_normalize"} <= names
