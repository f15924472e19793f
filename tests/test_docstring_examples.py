"""The ``>>>`` examples in the package's docstrings run and print what they show.

Every module of :mod:`armillary` (and the compiled module's docstrings) is searched with
:class:`doctest.DocTestFinder`; examples that need a browser or a server are marked
``# doctest: +SKIP`` where they stand.
"""

from __future__ import annotations

import doctest
import importlib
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
