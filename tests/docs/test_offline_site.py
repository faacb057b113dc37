"""The docs read offline: formulas typeset by MathJax from the site itself, no request to
another host (issue 33).

A headless Chromium (the system package, driven by Playwright as in
``tests/explorer/test_browser.py``) opens the pages from disk with every request that is
not a local file refused and counted. Two sites:

- a tiny page set built here with the site's own math extension (``docs/_ext/offline_math``),
  so the suite checks the mechanism on every run;
- the real site, ``docs/_build/html``, when it has been built (``.ci/run`` runs this file
  again after its docs build; skipped, saying so, when there is no built site): every page
  with a formula.

The oracles: the number of requests to other hosts (0), and MathJax's own output, one
``mjx-container`` per formula of the page with no raw TeX left in it; a page whose MathJax
did not load has none.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

sync_api = pytest.importorskip("playwright.sync_api",
                               reason="playwright is not installed (the test extra has it)")
pytest.importorskip("sphinx", reason="sphinx is not installed (the docs extra has it)")

ROOT = Path(__file__).resolve().parents[2]
EXT = ROOT / "docs" / "_ext"
SITE = ROOT / "docs" / "_build" / "html"
CHROMIUM = next((p for p in ("/usr/bin/chromium", shutil.which("chromium") or "",
                             shutil.which("chromium-browser") or "") if p and Path(p).exists()),
                None)
if CHROMIUM is None:
    pytest.skip("no browser executable: install the system package chromium "
                "(apt-get install chromium)", allow_module_level=True)

ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]
TIMEOUT_MS = 60_000
FORMULAS = 3  # in the tiny page set below

TINY_CONF = f"""
import sys
sys.path.insert(0, {str(EXT)!r})
extensions = ["myst_parser", "offline_math"]
myst_enable_extensions = ["dollarmath", "amsmath"]
html_theme = "furo"
"""
TINY_PAGE = r"""
# Formulas

Inline $r_D^* = \min\{r : \mathcal{C}(r) \cap \mathbf{R}_T = \emptyset\}$, and
$\theta_G \subset [-\pi, \pi)$. Displayed:

$$
\mathrm{percentage}(n) = \frac{100}{n} \sum_{i=1}^{n} p^\top \eta_i
$$
"""

# In the page: wait for MathJax's first typeset, then count the formulas Sphinx marked
# (class "math") and those MathJax replaced by its output, and any raw TeX left.
TYPESET = """async () => {
    if (!window.MathJax || !window.MathJax.startup) { return null; }
    await window.MathJax.startup.promise;
    const math = Array.from(document.querySelectorAll('.math'));
    const done = math.filter(el => el.querySelector('mjx-container'));
    const raw = math.filter(el => /\\\\\\(|\\\\\\[/.test(el.textContent));
    return {formulas: math.length, typeset: done.length, raw: raw.length};
}"""


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


def open_offline(browser, page_file: Path) -> tuple[dict | None, list[str]]:
    """Open ``page_file`` with every non-local request refused; returns MathJax's counts
    (:data:`TYPESET`, None when MathJax did not load) and the refused addresses."""
    refused: list[str] = []
    context = browser.new_context()

    def route(r):
        url = r.request.url
        if url.startswith(("file:", "data:", "blob:")):
            r.continue_()
        else:
            refused.append(url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("request", lambda req: None if req.url.startswith(("file:", "data:", "blob:"))
            else refused.append(req.url))
    page.goto(page_file.as_uri(), wait_until="load", timeout=TIMEOUT_MS)
    counts = page.evaluate(TYPESET)
    context.close()
    return counts, sorted(set(refused))


@pytest.fixture(scope="module")
def tiny_site(tmp_path_factory):
    src = tmp_path_factory.mktemp("tiny_docs")
    (src / "conf.py").write_text(textwrap.dedent(TINY_CONF))
    (src / "index.md").write_text(TINY_PAGE)
    out = src / "_build"
    run = subprocess.run([sys.executable, "-m", "sphinx", "-W", "-q", "-b", "html", str(src),
                          str(out)], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    return out


def test_tiny_site_typesets_its_formulas_offline(browser, tiny_site):
    counts, refused = open_offline(browser, tiny_site / "index.html")
    assert refused == []
    assert counts is not None, "MathJax did not load from the site"
    assert counts == {"formulas": FORMULAS, "typeset": FORMULAS, "raw": 0}
    assert (tiny_site / "_static" / "mathjax" / "tex-chtml.js").is_file()


def test_a_page_loading_mathjax_from_a_cdn_is_refused(tmp_path):
    # the build's own check: a page that loads a script from another host fails the build
    sys.path.insert(0, str(EXT))
    try:
        from offline_math import external_assets
    finally:
        sys.path.remove(str(EXT))
    page = ('<script defer src="https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-chtml.js">'
            '</script><link rel="stylesheet" href="_static/furo.css">')
    assert external_assets(page) == ["https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-chtml.js"]


def math_pages(site: Path) -> list[Path]:
    return sorted(p for p in site.rglob("*.html")
                  if 'class="math' in p.read_text(encoding="utf-8", errors="replace"))


@pytest.mark.skipif(not (SITE / "index.html").is_file(),
                    reason="no built site at docs/_build/html (.ci/run builds it, then runs "
                           "this file again)")
def test_built_site_reads_offline(browser):
    pages = math_pages(SITE)
    assert len(pages) >= 5, [p.name for p in pages]  # the guide, tutorial and API pages
    total = 0
    for page_file in pages:
        counts, refused = open_offline(browser, page_file)
        name = page_file.relative_to(SITE)
        assert refused == [], f"{name}: requests to other hosts {refused}"
        assert counts is not None, f"{name}: MathJax did not load from the site"
        assert counts["typeset"] == counts["formulas"] > 0 and counts["raw"] == 0, \
            f"{name}: {counts}"
        total += counts["formulas"]
    print(f"{len(pages)} pages, {total} formulas typeset offline")
