"""The documentation site: every public name in the API reference, pages that render.

The first tests need no build: every public module of the package has a page in the API
reference (``docs/_api.py``), and every example is a gallery script (a title, then its
text). The others check the site that ``bash scripts/docs`` built (it runs this file with
``ARMILLARY_DOCS_BUILT=1`` after the build; elsewhere they are skipped): every public name
of every module's ``__all__``, and every public member of the value types, is an entry of
the reference (``objects.inv``); every internal link and anchor resolves
(``docs/_linkcheck.py``); and the index, guide pages and a gallery page, opened from disk in
headless Chromium, show text, their figures and their formulas, and the search finds a
Unity name and a scipy name.
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import re
import sys
import zlib
from pathlib import Path

import pytest

import armillary

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
BUILD = DOCS / "_build" / "html"
CHROMIUM = "/usr/bin/chromium"
# Modules left out of the reference: the old names (deprecated aliases of documented
# modules) and private ones (a leading underscore in any part of the name).
DEPRECATED = {"armillary.rotations", "armillary.rotation", "armillary.scenes", "armillary.convert"}

if not (DOCS / "_api.py").is_file():
    pytest.skip("not a source checkout: no docs/", allow_module_level=True)
sys.path.insert(0, str(DOCS))
import _api  # noqa: E402

built = pytest.mark.skipif(
    os.environ.get("ARMILLARY_DOCS_BUILT") != "1" or not (BUILD / "objects.inv").is_file(),
    reason="the site is checked after `bash scripts/docs` builds it",
)


def public_modules() -> list[str]:
    """Every module of the package with an ``__all__``, less private and deprecated ones."""
    out = ["armillary"]
    for info in pkgutil.walk_packages(armillary.__path__, "armillary."):
        name = info.name
        if name in DEPRECATED or any(p.startswith("_") for p in name.split(".")):
            continue
        if "__all__" in importlib.import_module(name).__dict__:
            out.append(name)
    return out


def test_every_public_module_has_a_reference_page():
    documented = {m for m, _, _ in _api.MODULES}
    missing = [m for m in public_modules() if m not in documented]
    assert not missing, f"add these modules to docs/_api.py MODULES: {missing}"


def test_every_example_is_a_gallery_script():
    for path in sorted((ROOT / "examples").glob("*.py")):
        m = re.match(r'"""\n(.+)\n(=+)\n\n', path.read_text(encoding="utf-8"))
        assert m, f"{path.name}: starts with a docstring whose first lines are a title"
        assert len(m.group(2)) == len(m.group(1)), f"{path.name}: underline the whole title"


# The modules whose API entries all show an example (a numpydoc ``Examples`` section): every
# name of the module's ``__all__`` documented on its page and, for a compiled class, every
# public method and property (its members are listed on the class's page). Constants are
# left out: they have no docstring of their own. A module joins the list once it is done.
EXAMPLES_MODULES = [
    "armillary",
    "armillary.batch",
    "armillary.tour",
    "armillary.conversions",
    "armillary.interpolation",
    "armillary.scene",
    "armillary.behaviours",
    "armillary.primitives",
    "armillary.scipy_transform",
    "armillary.rigid_transform",
    "armillary.profiles",
    "armillary.plots",
    "armillary.viewer.frames",
    "armillary.interop",
    "armillary.interop.gltf",
    "armillary.interop.bvh",
    "armillary.interop.animation",
    "armillary.interop.bvh2gltf",
    "armillary.interop.skin",
    "armillary.interop.morph",
    "armillary.cli",
    "armillary.cli_convert",
    "armillary.cli_stream",
    "armillary.viewer",
    "armillary.viewer.app",
    "armillary.viewer.client_view",
    "armillary.viewer.file_view",
    "armillary.viewer.headless_tab",
    "armillary.viewer.framing",
    "armillary.viewer.scene_view",
    "armillary.viewer.transform_lab",
    "armillary.viewer.orientation_lab",
    "armillary.viewer.interpolation_lab",
    "armillary.viewer.path_lab",
    "armillary.viewer.screenshots",
]
_EXAMPLES = re.compile(r"^Examples\n-{8}", re.M)


def entries_without_examples(module: str) -> list[str]:
    """The API entries of ``module`` (as ``docs/_api.py`` places them) without Examples."""
    import inspect

    from armillary._snake_case import _SnakeCaseHint

    home = _api.homes()
    mod = importlib.import_module(module)
    missing = []
    for name in _api.public_names(module):
        obj = getattr(mod, name)
        if inspect.ismodule(obj) or _api._kind(obj) == "data" or home.get(id(obj)) != module:
            continue  # a submodule, a constant, or documented on another page
        if not _EXAMPLES.search(inspect.getdoc(obj) or ""):
            missing.append(f"{module}.{name}")
        if not (inspect.isclass(obj) and obj in vars(armillary._core).values()):
            continue
        for attr, value in vars(obj).items():
            if attr.startswith("_") or isinstance(value, (_SnakeCaseHint, obj, float)):
                continue  # Unity's spellings (not members), constants (Vector3.up)
            if isinstance(value, staticmethod):
                value = value.__func__  # (the staticmethod's own docstring is generic)
            if not _EXAMPLES.search(inspect.getdoc(value) or ""):
                missing.append(f"{module}.{name}.{attr}")
    return missing


@pytest.mark.parametrize("module", EXAMPLES_MODULES)
def test_every_entry_has_an_example(module):
    missing = entries_without_examples(module)
    assert not missing, f"API entries without an Examples section: {missing}"


def inventory() -> set[str]:
    """The names of every object of the built reference (Sphinx's ``objects.inv``)."""
    data = (BUILD / "objects.inv").read_bytes()
    head = b"".join(data.splitlines(keepends=True)[:4])
    lines = zlib.decompress(data[len(head) :]).decode("utf-8").splitlines()
    return {line.split(" ", 1)[0] for line in lines if line.split(" ")[1].startswith("py:")}


@built
def test_every_public_name_is_in_the_reference():
    names = inventory()
    aliases = _api.aliases()
    missing = []
    for module in public_modules():
        for name in importlib.import_module(module).__all__:
            full = f"{module}.{name}"
            if full not in names and aliases.get(full) not in names:
                missing.append(full)
    assert not missing, f"public names without an entry in the API reference: {missing}"
    assert len(names) > 500


@built
def test_every_member_of_the_value_types_is_in_the_reference():
    from armillary._snake_case import _SnakeCaseHint

    names = inventory()
    missing = []
    for cls in (armillary.Vector3, armillary.Vector4, armillary.Quaternion, armillary.Matrix4x4):
        for attr, value in vars(cls).items():
            if attr.startswith("_") or isinstance(value, _SnakeCaseHint):
                continue
            if f"armillary.{cls.__name__}.{attr}" not in names:
                missing.append(f"{cls.__name__}.{attr}")
    assert not missing, f"members without an entry: {missing}"


@built
def test_internal_links_resolve():
    import _linkcheck

    assert _linkcheck.check(BUILD) == []


@built
def test_pages_render_in_chromium():
    sync_api = pytest.importorskip("playwright.sync_api")
    if not Path(CHROMIUM).is_file():
        pytest.skip(f"{CHROMIUM} is not installed")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=CHROMIUM, args=["--no-sandbox", "--disable-gpu"]
        )
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            for name, figures, formulas in (
                ("index.html", 1, 0),
                ("guide/euler.html", 4, 0),
                ("guide/coordinate-systems.html", 1, 1),
                ("guide/interpolation.html", 3, 2),
                ("auto_examples/10_euler_orders.html", 1, 0),
            ):
                page.goto((BUILD / name).as_uri())
                page.wait_for_load_state("load")
                text = page.inner_text("article")
                assert len(text) > 300, f"{name}: the page is (nearly) blank"
                sizes = page.eval_on_selector_all(
                    "article img", "els => els.map(e => [e.src, e.naturalWidth])"
                )
                assert len(sizes) >= figures, f"{name}: {len(sizes)} figures, {figures} expected"
                broken = [src for src, width in sizes if width == 0]
                assert not broken, f"{name}: images that did not load: {broken}"
                maths = page.locator("article math").count()
                assert maths >= formulas, f"{name}: {maths} formulas, {formulas} expected"
                nav = page.locator("nav a.nav-link").count()
                assert nav >= 5, f"{name}: the navigation bar is missing"
            # the search, from disk: a Unity name and a scipy name find their pages
            for query, expected in (
                ("AngleAxis", "Unity names"),
                ("from_euler", "armillary.scipy_transform.Rotation.from_euler"),
            ):
                page.goto((BUILD / "search.html").as_uri() + f"?q={query}")
                page.wait_for_selector("#search-results li a", timeout=20_000)
                found = page.locator("#search-results li a").all_inner_texts()
                assert expected in found, f"searching {query!r} finds {found}"
            assert not errors, f"script errors: {errors}"
        finally:
            browser.close()
