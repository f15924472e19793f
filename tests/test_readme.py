"""The README's examples run and print what the README shows.

The README's Python blocks are written as doctests (``>>>`` lines and their output); this
runs them all in one namespace, in order, as a reader pasting them into Python would.
"""

from __future__ import annotations

import doctest
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"


def test_readme_examples_print_what_the_readme_shows():
    text = README.read_text(encoding="utf-8")
    assert text.count(">>> ") > 20, "the README's examples are no longer doctests"
    parser = doctest.DocTestParser()
    test = parser.get_doctest(text, {}, "README.md", str(README), 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    report: list[str] = []
    runner.run(test, out=report.append)
    assert runner.failures == 0, "".join(report)
    assert runner.tries == len(test.examples) > 20
