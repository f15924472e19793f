"""Check the internal links of the built site, and that it needs nothing from the network.

``python docs/_linkcheck.py docs/_build/html`` reads every HTML page of the build and
reports:

* a link (``href``) or resource (``src``, ``srcset``) to a file of the site that does not
  exist;
* a link to an anchor (``page.html#id``, ``#id``) that the target page does not have;
* a script, stylesheet or image loaded from another host (``https://…``): the site must
  open from disk, offline.

Links to other sites (``<a href="https://…">``) are not followed (there is no network).
Exit status 1 when anything is broken, with one line per problem. ``tests/test_docs.py``
runs the same check.
"""

from __future__ import annotations

import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

#: Schemes that are not files of the site.
EXTERNAL = ("http", "https", "mailto", "data", "javascript", "ftp", "tel")


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[tuple[str, str, str]] = []  # (tag, attribute, value)

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k: v for k, v in attrs if v is not None}
        for key in ("id", "name"):
            if key in a and (key == "id" or tag == "a"):
                self.ids.add(a[key])
        for key in ("href", "src"):
            if key in a:
                self.links.append((tag, key, a[key]))
        if "srcset" in a:
            for part in a["srcset"].split(","):
                if part.strip():
                    self.links.append((tag, "srcset", part.split()[0]))


def _parse(path: Path) -> _Page:
    page = _Page()
    page.feed(path.read_text(encoding="utf-8", errors="replace"))
    return page


def _pages(root: Path) -> list[Path]:
    """The site's pages: every .html file outside the folders of copied files (_static holds
    the theme's templates, which are not pages)."""
    skip = {"_static", "_sources", "_downloads", "_images"}
    return [p for p in sorted(root.rglob("*.html")) if not skip & set(p.relative_to(root).parts)]


def check(root: Path) -> list[str]:
    """Every problem found in the site built at ``root``, one line each (empty: all good)."""
    root = root.resolve()
    pages = {p.resolve(): _parse(p) for p in _pages(root)}
    if not pages:
        return [f"{root}: no HTML pages"]
    problems = []
    for path, page in pages.items():
        where = path.relative_to(root)
        for tag, key, value in page.links:
            url = urlsplit(value)
            if url.scheme in EXTERNAL or value.startswith("//"):
                loaded = key in ("src", "srcset") or (tag == "link" and key == "href")
                if loaded and url.scheme in ("http", "https", "ftp", "") and tag != "a":
                    problems.append(f"{where}: <{tag} {key}> loads {value} from the network")
                continue
            if url.scheme or url.netloc:
                problems.append(f"{where}: <{tag} {key}={value!r}>: not a link within the site")
                continue
            if url.path.startswith("/"):
                problems.append(f"{where}: {value!r} is absolute: it breaks when opened from disk")
                continue
            target = (path.parent / unquote(url.path)).resolve() if url.path else path
            if url.path and not target.exists():
                problems.append(f"{where}: {value!r}: no such file")
                continue
            if target.is_dir():
                target = target / "index.html"
                if not target.exists():
                    problems.append(f"{where}: {value!r}: a folder without index.html")
                    continue
            fragment = unquote(url.fragment)
            if fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else _parse(target).ids
                if fragment not in ids:
                    problems.append(f"{where}: {value!r}: no anchor #{fragment} there")
    return problems


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    root = Path(args[0] if args else "docs/_build/html")
    problems = check(root)
    for line in problems:
        print(line)
    pages = len(_pages(root))
    print(f"{pages} pages, {len(problems)} broken internal links or network resources")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
