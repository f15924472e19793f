"""The API reference's pages, written from the package's ``__all__`` lists.

Every public module (``MODULES``) gets a page ``api/<module>.rst``: its docstring, then an
autosummary table of every name of its ``__all__``, each with a page of its own. A name that
a module re-exports from another documented module (``armillary.slerp`` is
``armillary.interpolation.slerp``) is documented once, where it comes from, and listed on
the re-exporting page with a link to it. ``tests/test_docs.py`` checks that every public
name has its entry.
"""

from __future__ import annotations

import importlib
import inspect
from pathlib import Path
from typing import Any

#: (module, title, section) in the order of the reference's table of contents.
MODULES: list[tuple[str, str, str]] = [
    ("armillary", "The value types and the top-level names", "core"),
    ("armillary.conversions", "Conversions between representations", "core"),
    ("armillary.interpolation", "Interpolation, splines, tracks and paths", "core"),
    ("armillary.scene", "The scene graph", "core"),
    ("armillary.behaviours", "Behaviours of the scene graph", "core"),
    ("armillary.primitives", "Unity's primitive meshes", "core"),
    ("armillary.batch", "NumPy batch functions", "arrays"),
    ("armillary.scipy_transform", "scipy.spatial.transform drop-ins", "arrays"),
    ("armillary.rigid_transform", "RigidTransform, scipy's rigid motions", "arrays"),
    ("armillary.profiles", "Engine convention profiles", "arrays"),
    ("armillary.interop", "File formats", "files"),
    ("armillary.interop.gltf", "glTF 2.0", "files"),
    ("armillary.interop.bvh", "BVH motion capture", "files"),
    ("armillary.interop.animation", "Animation clips", "files"),
    ("armillary.interop.bvh2gltf", "BVH to glTF", "files"),
    ("armillary.interop.skin", "Skinning: joint matrices and linear blend skinning", "files"),
    ("armillary.interop.morph", "Morph targets (blend shapes)", "files"),
    ("armillary.plots", "Static figures (matplotlib)", "tools"),
    ("armillary.tour", "The text tour", "tools"),
    ("armillary.cli", "The armillary command", "tools"),
    ("armillary.cli_convert", "armillary convert", "tools"),
    ("armillary.cli_stream", "armillary convert --file, streamed", "tools"),
    ("armillary.viewer", "The browser demo", "viewer"),
    ("armillary.viewer.app", "The demo server", "viewer"),
    ("armillary.viewer.client_view", "One browser tab's demo", "viewer"),
    ("armillary.viewer.frames", "Unity's frame in the viewer", "viewer"),
    ("armillary.viewer.file_view", "armillary view: a file in the browser", "viewer"),
    ("armillary.viewer.headless_tab", "A tab without a browser", "viewer"),
    ("armillary.viewer.framing", "Default cameras", "viewer"),
    ("armillary.viewer.scene_view", "Lab: the scene", "viewer"),
    ("armillary.viewer.transform_lab", "Lab: transformations", "viewer"),
    ("armillary.viewer.orientation_lab", "Lab: orientation", "viewer"),
    ("armillary.viewer.interpolation_lab", "Lab: interpolation", "viewer"),
    ("armillary.viewer.path_lab", "Lab: paths", "viewer"),
    ("armillary.viewer.screenshots", "Screenshots of the demo", "viewer"),
]

SECTIONS = {
    "core": "Values, conversions, interpolation, the scene",
    "arrays": "Arrays: batch functions, scipy drop-ins, engine profiles",
    "files": "File formats",
    "tools": "Figures and the command line",
    "viewer": "The browser demo",
}


def public_names(module: str) -> list[str]:
    """The names of a module's ``__all__`` (the module's own public names)."""
    mod = importlib.import_module(module)
    return list(getattr(mod, "__all__", []))


def _kind(obj: Any) -> str:
    if inspect.ismodule(obj):
        return "module"
    if inspect.isclass(obj):
        return "class"
    if callable(obj):
        return "function"
    return "data"


def homes() -> dict[int, str]:
    """``id(object) -> module`` of the page that documents it.

    An object is documented by a submodule that exports it, the one it says it comes from
    (``__module__``) if that is one, else the first in :data:`MODULES`
    (``armillary.slerp`` lives in interpolation, ``armillary.GimbalLock`` in conversions);
    only what no submodule exports (the value types) is documented at the top level.
    """
    documented = [m for m, _, _ in MODULES]
    exporters: dict[int, list[str]] = {}
    for module in documented:
        mod = importlib.import_module(module)
        for name in public_names(module):
            obj = getattr(mod, name)
            if inspect.ismodule(obj) or _kind(obj) == "data":
                continue  # submodules have their own pages; constants are per module
            exporters.setdefault(id(obj), []).append(module)
    out = {}
    for module in documented:
        mod = importlib.import_module(module)
        for name in public_names(module):
            obj = getattr(mod, name)
            if id(obj) not in exporters or id(obj) in out:
                continue
            found = exporters[id(obj)]
            subs = [m for m in found if m != "armillary"]
            own = getattr(obj, "__module__", None)
            out[id(obj)] = own if own in subs else (subs or found)[0]
    return out


def _slug(module: str) -> str:
    return module


def aliases() -> dict[str, str]:
    """``exported name -> documented name`` of every re-export (``armillary.Scene`` ->
    ``armillary.scene.Scene``), so that a reference to either resolves (conf.py)."""
    home = homes()
    out = {}
    for module, _, _ in MODULES:
        mod = importlib.import_module(module)
        for name in public_names(module):
            obj = getattr(mod, name)
            where = home.get(id(obj))
            if where is not None and where != module:
                out[f"{module}.{name}"] = f"{where}.{getattr(obj, '__name__', name)}"
    return out


def write_pages(out: Path) -> int:
    """Write ``out/index.rst`` and one page per module; return the number of entries."""
    out.mkdir(parents=True, exist_ok=True)
    home = homes()
    entries = 0
    toc: dict[str, list[str]] = {}
    for module, title, section in MODULES:
        mod = importlib.import_module(module)
        own, elsewhere, submodules = [], [], []
        for name in public_names(module):
            obj = getattr(mod, name)
            if inspect.ismodule(obj):
                submodules.append(obj.__name__)
            elif _kind(obj) == "data" or home.get(id(obj)) == module:
                own.append(name)
            else:
                elsewhere.append((name, f"{home[id(obj)]}.{getattr(obj, '__name__', name)}"))
        entries += len(own)
        head = f"``{module}``: {title}"
        lines = [head, "=" * len(head), "", f".. automodule:: {module}", "   :no-members:", ""]
        lines += [f".. currentmodule:: {module}", ""]
        if own:
            lines += [".. autosummary::", "   :toctree: generated", "   :nosignatures:", ""]
            lines += [f"   {n}" for n in own]
            lines.append("")
        if elsewhere:
            lines += [
                "Also exported here",
                "------------------",
                "",
                "These names are the same objects as those of the modules they come from, "
                "and are documented there.",
                "",
                ".. list-table::",
                "   :header-rows: 1",
                "",
                f"   * - ``{module}.``",
                "     - documented as",
            ]
            for name, target in elsewhere:
                lines += [f"   * - ``{name}``", f"     - :py:obj:`{target}`"]
            lines.append("")
        if submodules:
            lines += ["Submodules", "----------", ""]
            lines += [f"* :doc:`{s}` (``{s}``)" for s in submodules if s in dict(_mods())]
            lines.append("")
        _write(out / f"{_slug(module)}.rst", "\n".join(lines))
        toc.setdefault(section, []).append(module)
    index = [
        "API reference",
        "=============",
        "",
        "Every public name of armillary, module by module: each module's ``__all__``. "
        "Conventions (frame, component order, matrix layout, Euler strings, units) are "
        "stated once in :doc:`../conventions`; the docstrings say when a function deviates.",
        "",
    ]
    for section, modules in toc.items():
        index += [SECTIONS[section], "-" * len(SECTIONS[section]), ""]
        index += [".. toctree::", "   :maxdepth: 1", ""]
        index += [f"   {_slug(m)}" for m in modules]
        index.append("")
    _write(out / "index.rst", "\n".join(index))
    return entries


def _mods() -> list[tuple[str, str]]:
    return [(m, t) for m, t, _ in MODULES]


def _write(path: Path, text: str) -> None:
    """Write only when changed, so that Sphinx does not re-read an unchanged page."""
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def unity_spellings_table(out: Path) -> int:
    """Write ``out`` (Markdown): every Unity spelling of the value types and armillary's name.

    The spellings are those :mod:`armillary._snake_case` installs (``Quaternion.AngleAxis``
    raises an ``AttributeError`` naming ``Quaternion.angle_axis``); each row links to the
    API entry. Returns the number of rows.
    """
    import armillary
    from armillary._snake_case import _SnakeCaseHint

    rows = []
    for cls in (armillary.Vector3, armillary.Vector4, armillary.Quaternion, armillary.Matrix4x4):
        for spelling, hint in sorted(vars(cls).items()):
            if isinstance(hint, _SnakeCaseHint):
                target = f"armillary.{cls.__name__}.{hint.name}"
                rows.append(
                    f"| `{cls.__name__}.{spelling}` | "
                    f"{{py:obj}}`{cls.__name__}.{hint.name} <{target}>` |"
                )
    text = "| Unity | armillary |\n| --- | --- |\n" + "\n".join(rows) + "\n"
    _write(out, text)
    return len(rows)
