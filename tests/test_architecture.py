"""ARCHITECTURE.md matches the tree: every path it names exists, every module is named.

The page is the map a new engineer reads first; a map that names a file that is gone, or
leaves a module out, sends them to the wrong place. The rules checked here:

* every file or folder name in the page's tree block (``name.py``, ``name.rs``, ``dir/``,
  ``dir/name.rs``) exists in the repository (below the top-level folder it is listed
  under);
* every Python module of the package and every Rust source file of the two crates is
  named in the page (by its file name, or as ``dir/`` for a ``__init__.py`` / ``mod.rs``).
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "ARCHITECTURE.md"
SOURCE_SUFFIXES = (".py", ".rs", ".pyi")
# a file name (with a known ending) or a folder name with its slash, possibly with a
# folder prefix such as rotation/frames.rs
TOKEN = re.compile(r"(?<![\w./-])((?:[\w-]+/)*[\w-]+(?:\.(?:py|pyi|rs|md|toml|typed)|/))(?![\w])")


def _tracked() -> list[str]:
    try:
        out = subprocess.run(
            ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: the tracked files are unknown")
    return [f for f in out.splitlines() if (ROOT / f).exists()]


def _tree_block() -> list[str]:
    text = PAGE.read_text(encoding="utf-8")
    m = re.search(r"```\n(.*?)```", text, re.S)
    assert m, "ARCHITECTURE.md has no tree block"
    return m.group(1).splitlines()


def _names_in_tree() -> list[tuple[str, str]]:
    """``(top-level folder, token)`` for every path-like token of the tree block."""
    out = []
    top = ""
    for line in _tree_block():
        if not line.strip():
            continue
        if not line.startswith(" "):
            top = line.split()[0]
            if not top.endswith("/"):
                top = ""
        for tok in TOKEN.findall(line):
            if tok != top:
                out.append((top, tok))
    return out


def test_every_path_the_map_names_exists():
    tracked = _tracked()
    files = set(tracked)
    dirs = {str(Path(f).parent) + "/" for f in tracked}
    for f in tracked:  # every ancestor folder, too
        parts = Path(f).parts[:-1]
        for i in range(1, len(parts)):
            dirs.add("/".join(parts[: i + 1]) + "/")
    missing = []
    for top, tok in _names_in_tree():
        candidates = dirs if tok.endswith("/") else files
        if tok in candidates:  # a path from the repository's root (docs/..., tests/...)
            continue
        if not any(
            c.startswith(top) and (c == top + tok or c.endswith("/" + tok)) for c in candidates
        ):
            missing.append(f"{top}{tok}")
    assert not missing, f"ARCHITECTURE.md names paths that do not exist: {missing}"


def test_every_module_is_named_in_the_map():
    text = PAGE.read_text(encoding="utf-8")
    missing = []
    for f in _tracked():
        p = Path(f)
        if p.suffix not in SOURCE_SUFFIXES:
            continue
        if not (f.startswith("python/armillary/") or re.match(r"crates/[\w-]+/src/", f)):
            continue
        if p.name in ("mod.rs", "__init__.py", "lib.rs"):
            if p.name != "lib.rs" and p.parent.name + "/" not in text:
                missing.append(str(p.parent) + "/")
            continue
        if not re.search(rf"(?<![\w-]){re.escape(p.name)}(?![\w])", text):
            missing.append(f)
    assert not missing, f"modules ARCHITECTURE.md does not name: {sorted(set(missing))}"


def test_the_token_pattern_finds_files_folders_and_prefixed_files():
    line = "   rotation/frames.rs     engine frames; viewer/ and app.py, _core.pyi, v1.2"
    assert TOKEN.findall(line) == ["rotation/frames.rs", "viewer/", "app.py", "_core.pyi"]
