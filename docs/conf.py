"""Sphinx configuration of armillary's documentation site.

Build it with ``bash scripts/docs`` (warnings are errors, internal links are checked; the
result, ``docs/_build/html/index.html``, opens from disk). The pages are the Markdown files
of ``docs/`` (MyST), the API reference is generated here from every public module's
``__all__`` (``docs/api/``, git-ignored), and the gallery is built by sphinx-gallery from
``examples/`` (``docs/auto_examples/``, git-ignored), running every example.

Intersphinx (links to the NumPy, SciPy and Python docs) needs their inventories, which
are downloaded: it is on only when ``ARMILLARY_DOCS_INTERSPHINX=1`` is set, so that the
default build needs no network (CI has none). Without it those names render as plain text.
"""

from __future__ import annotations

import os
import re
import sys
import warnings
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(DOCS))  # _api.py, the generator of the API pages

import _api  # noqa: E402

import armillary  # noqa: E402

project = "armillary"
copyright = "the armillary authors"
author = "the armillary authors"
version = release = armillary.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "_mathml",  # formulas as MathML at build time: no MathJax from a CDN
    "sphinx.ext.intersphinx",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = [
    "_build",
    "Thumbs.db",
    ".DS_Store",
    "auto_examples/*.ipynb",
    "auto_examples/*.py",
    "auto_examples/*.zip",
    "auto_examples/*.json",
    "auto_examples/*.md5",
]
templates_path = ["_templates"]
# `x` in the extension's docstrings (written for Python's help()) means code, as in Markdown.
default_role = "code"

# -- MyST (the Markdown pages) -----------------------------------------------------------
myst_enable_extensions = ["dollarmath", "colon_fence", "deflist"]
# GitHub-style anchors for the headings, so that links such as conventions.md#names and
# unity-semantics.md#23-rotating-a-vector-q--v work in the site as on GitHub.
myst_heading_anchors = 4

# -- API reference -----------------------------------------------------------------------
# docs/api/*.rst is written now, before Sphinx reads the sources: one page per public
# module, an autosummary entry (and page) for every name of its __all__.
API_ENTRIES = _api.write_pages(DOCS / "api")
# every Unity spelling of the value types, with armillary's name (unity-names.md)
UNITY_SPELLINGS = _api.unity_spellings_table(DOCS / "api" / "unity_spellings.md.inc")
ALIASES = _api.aliases()
autosummary_generate = True
# Each entry's page lists the gallery examples that use it (sphinx-gallery's
# backreferences), by its documented name and by the names it is re-exported under.
_ALIASES_OF: dict[str, list[str]] = {}
for _alias, _target in ALIASES.items():
    _ALIASES_OF.setdefault(_target, []).append(_alias)
autosummary_context = {"aliases_of": {k: " ".join(v) for k, v in _ALIASES_OF.items()}}
autosummary_imported_members = True
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"  # numpydoc's "Parameters" sections say the types
autodoc_inherit_docstrings = False
numpydoc_show_class_members = False  # the class template lists members itself
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()

# Every cross-reference must resolve (-n in scripts/docs): a re-exported name resolves to
# where it is documented (_resolve_alias below); these two cannot, and are left as text.
nitpicky = True
nitpick_ignore = [
    ("py:data", "armillary._deprecated.DEGREES_DEFAULT"),  # private: the deprecation table
    ("py:class", "viser.ClientHandle"),  # viser's, not documented here
]

# -- Intersphinx: only on request (it downloads the inventories) ----------------------------
if os.environ.get("ARMILLARY_DOCS_INTERSPHINX") == "1":
    intersphinx_mapping = {
        "python": ("https://docs.python.org/3", None),
        "numpy": ("https://numpy.org/doc/stable", None),
        "scipy": ("https://docs.scipy.org/doc/scipy", None),
        "matplotlib": ("https://matplotlib.org/stable", None),
    }
else:
    intersphinx_mapping = {}

# -- The gallery -------------------------------------------------------------------------
warnings.filterwarnings(
    "ignore", message="FigureCanvasAgg is non-interactive", category=UserWarning
)
sphinx_gallery_conf = {
    "examples_dirs": str(ROOT / "examples"),
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/\d\d_",  # run every example
    "ignore_pattern": r"__init__\.py",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "show_memory": False,
    "show_signature": False,
    "image_scrapers": ("matplotlib",),
    "matplotlib_animations": False,
    "min_reported_time": 10,
    "line_numbers": False,
    "abort_on_example_error": False,
    "only_warn_on_example_error": False,
    "capture_repr": (),
    "image_srcset": ["2x"],
    "reference_url": {"armillary": None},
    "doc_module": ("armillary",),
    "backreferences_dir": "_backrefs",
    "write_computation_times": False,
}

# -- HTML --------------------------------------------------------------------------------
html_math_renderer = "mathml"
html_theme = "pydata_sphinx_theme"
html_title = "armillary"
html_static_path = ["_static"]
html_css_files = ["armillary.css"]
html_show_sourcelink = False
html_copy_source = False
# The search page would fetch each result's page for a summary, which a browser refuses
# for file:// pages: results are listed without summaries, and the site works from disk.
html_show_search_summary = False
# light by default: the figures are drawn on white
html_context = {"default_mode": "light"}
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "navbar_align": "left",
    "header_links_before_dropdown": 7,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
    # no version switcher, no external icons: the site works from disk, offline
    "icon_links": [],
}
# the pages without sections of their own get the whole width
html_sidebars = {page: [] for page in ("index", "install", "demo", "tour", "unity-names", "scipy")}


# Docstrings name the reference pages by their paths in the repository
# ("docs/conventions.md", as help() shows them); in the site each becomes a link to the page.
_PAGE_PATH = re.compile(r"(`{0,2})docs/([a-z-]+)\.md\1")


def _link_pages(app, what, name, obj, options, lines):
    in_literal = False
    for i, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith(">>>") or stripped.startswith("..."):
            continue
        if in_literal and stripped and not line.startswith((" ", "\t")):
            in_literal = False
        if stripped.endswith("::"):
            in_literal = True
            continue
        if in_literal:
            continue
        lines[i] = _PAGE_PATH.sub(
            lambda m: (
                f":doc:`docs/{m.group(2)}.md </{m.group(2)}>`"
                if (DOCS / f"{m.group(2)}.md").is_file()
                else m.group(0)
            ),
            line,
        )


def _skip_unity_spellings(app, what, name, obj, skip, options):
    """Unity's spellings on the value types (``Quaternion.AngleAxis``) are not members: they
    raise an AttributeError naming armillary's. unity-names.md lists them all instead."""
    from armillary._snake_case import _SnakeCaseHint

    if isinstance(obj, _SnakeCaseHint):
        return True
    return None


# -- The README and ARCHITECTURE.md in the site -------------------------------------------
# Pages include sections of ../README.md and ../ARCHITECTURE.md. Their links are relative
# to the repository's root (docs/conventions.md, docs/images/...); in the site the pages
# are in docs/, so the links are rewritten as the text is included.
_ROOT_LINKS = [
    ("](docs/", "]("),
    ("](ARCHITECTURE.md)", "](architecture.md)"),
    ("](README.md)", "](index.md)"),
]


def _root_links(app, relative_path, parent_docname, content):
    if Path(relative_path).name in {"README.md", "ARCHITECTURE.md"}:
        text = content[0]
        for old, new in _ROOT_LINKS:
            text = text.replace(old, new)
        content[0] = text


# -- Diagrams in the Markdown pages ---------------------------------------------------------
# The pages stay plain Markdown (readable on a forge); in the site, a figure drawn by an
# example of the gallery is placed after a heading: (page, heading line, example, figure
# number, caption). The figures are the gallery's, made by running the examples.
PAGE_FIGURES = [
    (
        "conventions",
        "## Frame and handedness",
        "00_coordinate_systems",
        1,
        "Unity's left-handed frame and a right-handed one: the same numbers, mirrored "
        "pictures ({doc}`auto_examples/00_coordinate_systems`).",
    ),
    (
        "conventions",
        "## Matrices",
        "07_composition_order",
        1,
        "`A * B` applies B first: R·T vs T·R and T·R·S vs S·R·T "
        "({doc}`auto_examples/07_composition_order`).",
    ),
    (
        "conventions",
        "## Euler angles",
        "10_euler_orders",
        1,
        "The twelve intrinsic sequences as gimbals ({doc}`auto_examples/10_euler_orders`).",
    ),
    (
        "lecture",
        "## Slide topics",
        "06_rotation_axes",
        1,
        "Slides 9-10: the rotations about x, y and z with their matrices "
        "({doc}`auto_examples/06_rotation_axes`); every topic's figure is in the "
        "{doc}`gallery <auto_examples/index>`.",
    ),
    (
        "lecture",
        "## Errata",
        "04_reflection",
        1,
        "Erratum E3: the slide's Scale(-1, 0, 0) flattens; Scale(-1, 1, 1) reflects "
        "({doc}`auto_examples/04_reflection`).",
    ),
]


def _page_figures(app, docname, source):
    text = source[0]
    for page, heading, example, number, caption in PAGE_FIGURES:
        if page != docname:
            continue
        image = f"/auto_examples/images/sphx_glr_{example}_{number:03d}.png"
        figure = f"\n\n```{{figure}} {image}\n:width: 100%\n\n{caption}\n```\n"
        head = text.find("\n" + heading + "\n")
        if head < 0:
            raise ValueError(f"{docname}.md has no heading {heading!r} (conf.PAGE_FIGURES)")
        end = head + len(heading) + 1
        text = text[:end] + figure + text[end:]
    source[0] = text


def _resolve_alias(app, env, node, contnode):
    """Resolve a Python reference to a re-exported name (``armillary.Scene.run``) or a
    name relative to a documented module (``FormatError`` in armillary.interop) at the
    entry that documents it."""
    if node.get("refdomain") != "py":
        return None
    py = env.get_domain("py")
    target = node["reftarget"].lstrip("~.")
    candidates = [target]
    candidates += [f"{m}.{target}" for m, _, _ in _api.MODULES]
    for cand in candidates:
        parts = cand.split(".")
        for i in range(len(parts), 0, -1):
            head = ".".join(parts[:i])
            if head in ALIASES:
                cand = ".".join([ALIASES[head], *parts[i:]])
                break
        if cand in py.objects:
            return (
                py.resolve_xref(
                    env, node["refdoc"], app.builder, node["reftype"], cand, node, contnode
                )
                or py.resolve_any_xref(env, node["refdoc"], app.builder, cand, node, contnode)[0][1]
            )
    return None


def setup(app):
    app.connect("missing-reference", _resolve_alias)
    app.connect("autodoc-process-docstring", _link_pages, priority=450)
    app.connect("autodoc-skip-member", _skip_unity_spellings)
    app.connect("include-read", _root_links)
    app.connect("source-read", _page_figures)
