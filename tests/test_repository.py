"""The repository stands alone: no tracked file points outside it or to how it was developed.

Every file ``git ls-files`` lists (text files only) is searched for references a reader of the
published repository cannot follow: paths into a sibling directory, absolute paths of a
development machine, and notes about development work periods. Every citation of
``docs/unity-semantics.md §N`` must name a section heading of that page. Outside a git
checkout (an sdist, an installed package) the tests are skipped.

The patterns are assembled from pieces, so that this file does not match itself.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SEMANTICS = "docs/unity-semantics.md"

_SIB = "sha" + "red"
_SESS = "sess" + "ion"
FORBIDDEN: list[tuple[str, re.Pattern[str]]] = [
    ("a path into a sibling directory", re.compile(re.escape("../" + _SIB))),
    ("a path outside the repository", re.compile(re.escape(_SIB + "/spec"))),
    ("a path outside the repository", re.compile(re.escape(_SIB + "/lecture"))),
    *(
        ("an absolute machine path", re.compile(re.escape("/" + d + "/")))
        for d in ("work", "root", "home")
    ),
    ("a development note", re.compile(r"\b" + _SESS + r"s?[ \t]*[-–]?[ \t]*\d", re.I)),
    ("a development note", re.compile(r"\bthis " + _SESS + r"\b", re.I)),
    ("a development note", re.compile(r"\bhel" + r"per " + _SESS + r"\b", re.I)),
]

_SECTION = r"\d+(?:\.\d+)*(?!\w)"  # not the "1" of "1e-5"
# `docs/unity-semantics.md §2.3`, ``docs/unity-semantics.md`` §5, and the Markdown link
# [unity-semantics.md](unity-semantics.md) §0.3; then a list or range: §5.1, §5.10 / §3.7-3.11
CITATION = re.compile(
    r"(?:docs/unity-semantics\.md`{0,2}|\[unity-semantics\.md\]\(unity-semantics\.md\))"
    r"[ \t]*(§" + _SECTION + r"(?:[ \t]*(?:,|/|-|–|and)[ \t]*§?" + _SECTION + r")*)"
)
HEADING = re.compile(r"^#{1,6}[ \t]+(" + _SECTION + r")\.?[ \t]", re.M)


def _tracked_files() -> list[str]:
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    try:
        out = subprocess.run(
            ["git", "-C", str(ROOT), "ls-files", "-z"],
            capture_output=True,
            check=True,
        ).stdout
    except subprocess.CalledProcessError:
        pytest.skip("not a git checkout: nothing lists the tracked files")
    names = [n for n in out.decode("utf-8", "surrogateescape").split("\0") if n]
    if not names:
        pytest.skip("not a git checkout: no tracked files")
    return names


def _texts() -> dict[str, str]:
    """Tracked text files (present in the working tree) by their repository path."""
    texts = {}
    for name in _tracked_files():
        path = ROOT / name
        if not path.is_file():
            continue  # deleted in the working tree
        data = path.read_bytes()
        if b"\0" in data:
            continue  # binary
        try:
            texts[name] = data.decode("utf-8")
        except UnicodeDecodeError:
            continue  # binary
    return texts


def _line(text: str, pos: int) -> tuple[int, str]:
    start = text.rfind("\n", 0, pos) + 1
    end = text.find("\n", pos)
    return text.count("\n", 0, pos) + 1, text[start : end if end >= 0 else len(text)].strip()


def test_no_references_outside_the_repository_or_to_its_development() -> None:
    hits = []
    for name, text in sorted(_texts().items()):
        for what, pattern in FORBIDDEN:
            for m in pattern.finditer(text):
                n, line = _line(text, m.start())
                hits.append(f"{name}:{n}: {what} ({m.group(0)!r}): {line[:120]}")
    assert not hits, "tracked files refer outside the repository:\n" + "\n".join(hits)


def sections(text: str) -> set[str]:
    """The section numbers of the headings of a Markdown page (``### 2.3 Title`` → "2.3")."""
    return set(HEADING.findall(text))


def cited(text: str) -> list[tuple[int, str]]:
    """(line, section) of every section cited as ``docs/unity-semantics.md §N`` in text."""
    out = []
    for m in CITATION.finditer(text):
        n, _ = _line(text, m.start())
        out += [(n, s) for s in re.findall(_SECTION, m.group(1))]
    return out


def test_citation_parser() -> None:
    text = (
        "(docs/unity-semantics.md §5.1, §5.10) and ``docs/unity-semantics.md`` §5;\n"
        "// docs/unity-semantics.md §3.7-3.11 and §4.2; see §9 (not part of the citation), "
        "[unity-semantics.md](unity-semantics.md) §0.3. "
        "docs/unity-semantics.md §5.3/§5.4 model."
    )
    assert [s for _, s in cited(text)] == [
        "5.1",
        "5.10",
        "5",
        "3.7",
        "3.11",
        "4.2",
        "0.3",
        "5.3",
        "5.4",
    ]
    assert [s for _, s in cited("docs/unity-semantics.md §0.3, 1e-5 or 1e-6")] == ["0.3"]
    page = "# Title\n## 0. Sources\n### 0.1 Grades\n### 2.10 `Quaternion.eulerAngles`\n#x 3\n"
    assert sections(page) == {"0", "0.1", "2.10"}


def test_unity_semantics_citations_name_sections_of_the_page() -> None:
    texts = _texts()
    page_path = ROOT / SEMANTICS
    assert page_path.is_file(), f"{SEMANTICS} is missing"
    page = page_path.read_text(encoding="utf-8")
    known = sections(page)
    assert {"0.3", "2.10", "3.12", "5.3"} <= known
    missing = []
    count = 0
    for name, text in sorted(texts.items()):
        for n, s in cited(text):
            count += 1
            if s not in known:
                missing.append(f"{name}:{n}: §{s}")
    # the page's own cross-references (a bare §N there is one of its sections)
    for m in re.finditer(r"§(" + _SECTION + ")", page):
        if m.group(1) not in known:
            missing.append(f"{SEMANTICS}:{_line(page, m.start())[0]}: §{m.group(1)}")
    assert count > 100, f"only {count} citations found: is the pattern still right?"
    assert not missing, f"sections cited but not in {SEMANTICS}:\n" + "\n".join(missing)


# Modules whose tests live under another module's name: the old names (deprecated aliases,
# tested with the table they come from) and the package itself.
_TESTED_AS = {
    "__init__": "init",
    "_deprecated": "deprecated",
    "_snake_case": "snake_case",
    "_batch_dask": "batch_dask",
    "_batch_array_api": "batch_array_api",
    "_array_api_boundary": "scipy_transform_array_api",
    "rotations": "deprecated",
    "rotation": "deprecated",
    "scenes": "deprecated",
    "convert": "deprecated",
}


def test_test_files_mirror_the_modules() -> None:
    """Each module of the package has its test file: ``tests/test_<module>.py``, or
    ``tests/test_<module>_<aspect>.py`` when one file would be too long; a subpackage's
    modules are ``test_<package>_<module>*`` (``test_interop_gltf.py``)."""
    package = ROOT / "python" / "armillary"
    if not package.is_dir():
        pytest.skip("not a source checkout")
    tests = {p.stem for p in (ROOT / "tests").glob("test_*.py")}
    missing = []
    for path in sorted(package.glob("*.py")):
        name = _TESTED_AS.get(path.stem, path.stem)
        if not any(t == f"test_{name}" or t.startswith(f"test_{name}_") for t in tests):
            missing.append(f"python/armillary/{path.name}: no tests/test_{name}*.py")
    for sub in ("interop", "viewer"):
        if not any(t.startswith(f"test_{sub}_") for t in tests):
            missing.append(f"python/armillary/{sub}/: no tests/test_{sub}_*.py")
    assert not missing, "\n".join(missing)
