"""Formulas that typeset without a network: MathJax served from the built site.

Sphinx's ``sphinx.ext.mathjax`` loads MathJax from a CDN by default, so a reader offline sees
raw LaTeX. This extension adds ``sphinx-mathjax-offline`` (a package that bundles MathJax 3
with its fonts, copies it into ``_static/mathjax`` of every HTML build and points
``mathjax_path`` there) and checks, when the build ends, that no page of the site loads a
script or a style sheet from another host; such a page fails the build. The docs site
(``docs/conf.py``) and the test that builds a tiny page set
(``tests/docs/test_offline_site.py``) both use it, so the test checks what the site does.
"""

from __future__ import annotations

import re
from pathlib import Path

from sphinx.errors import ExtensionError

__all__ = ["external_assets", "setup"]

# a script's src, a style sheet's or a font's href, in a page's head or body
_ASSET = re.compile(r"<(?:script|link)\b[^>]*?\b(?:src|href)=[\"']((?:https?:)?//[^\"']+)",
                    re.IGNORECASE)


def external_assets(html: str) -> list[str]:
    """The addresses on other hosts that ``html`` loads as a script or a ``<link>``.

    Parameters
    ----------
    html : str
        A page.

    Returns
    -------
    list of str
        The addresses, in page order (empty for a page that reads offline).
    """
    return _ASSET.findall(html)


def _check_pages(app, exc) -> None:
    if exc is not None or app.builder.format != "html":
        return
    bad = {}
    for page in Path(app.outdir).rglob("*.html"):
        found = external_assets(page.read_text(encoding="utf-8", errors="replace"))
        if found:
            bad[str(page.relative_to(app.outdir))] = found
    if bad:
        first = ", ".join(f"{k}: {v[0]}" for k, v in list(bad.items())[:3])
        raise ExtensionError(f"{len(bad)} page(s) load assets from another host ({first}); "
                             "the site must read offline")


def setup(app):
    """Register MathJax from the site and the check of the built pages."""
    app.setup_extension("sphinx.ext.mathjax")
    app.setup_extension("sphinx-mathjax-offline")  # runs its copy at build-finished first
    app.connect("build-finished", _check_pages, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
