"""Math as MathML, written into the HTML when the site is built (no JavaScript, no network).

Sphinx's default renderer, MathJax, is a script loaded from a CDN: a site opened from disk
without a network would show raw LaTeX. This renderer converts each formula with
latex2mathml (pure Python) and browsers draw the MathML themselves.
"""

from __future__ import annotations

from docutils import nodes
from latex2mathml.converter import convert

# latex2mathml writes a pmatrix's parentheses as plain operators, which browsers do not
# stretch; \left( ... \right) it writes as stretchy fences.
_FENCED = {
    r"\begin{pmatrix}": r"\left(\begin{matrix}",
    r"\end{pmatrix}": r"\end{matrix}\right)",
    r"\begin{bmatrix}": r"\left[\begin{matrix}",
    r"\end{bmatrix}": r"\end{matrix}\right]",
}


def mathml(latex: str, display: str = "inline") -> str:
    """The MathML of one LaTeX formula."""
    for old, new in _FENCED.items():
        latex = latex.replace(old, new)
    return convert(latex, display=display)


def _inline(self, node):
    self.body.append(f'<span class="math">{mathml(node.astext())}</span>')
    raise nodes.SkipNode


def _block(self, node):
    latex = node.get("latex") or node.astext()
    parts = [p for p in latex.split("\n\n") if p.strip()]
    self.body.append(self.starttag(node, "div", CLASS="math-display"))
    for part in parts:
        self.body.append(mathml(part, display="block"))
    self.body.append("</div>\n")
    raise nodes.SkipNode


def setup(app):
    app.add_html_math_renderer("mathml", (_inline, None), (_block, None))
    return {"parallel_read_safe": True, "parallel_write_safe": True}
