"""The repository's book in headless Chromium (quatsym.tools.book, tests/browser.py).

The book built from the stored notebooks, as verify writes it after a clean
run, opened offline from ``file://`` and from a local web server: every
formula of every page typeset, every figure shown, nothing fetched from off
the machine, the index's status lines, the API page's entries, the search,
and notebook 08's animation playing.
A control shows that a served page loading from the network is caught.
(Kept apart from tests/test_book.py so that the two run on different workers.)
"""

import functools
import http.server
import importlib
import re
import threading
from pathlib import Path

import nbformat
import pytest
from browser import figure_problems, open_page, page_math, tex_in_string, text_of, typesetting_problems, width_problems
from bs4 import BeautifulSoup

import quatsym
from quatsym.tools.animation import remote_urls
from quatsym.tools.book import API_GROUPS, MATHJAX_PATH, build_book, canonical_name
from quatsym.tools.runner import NotebookReport, find_notebooks

REPO = Path(__file__).resolve().parent.parent
v4 = nbformat.v4


@pytest.fixture(scope="module")
def real_book(tmp_path_factory):
    """The repository's book, built from the stored notebooks (as verify would after a clean run)."""
    reports = [NotebookReport(p, executed=nbformat.read(p, as_version=4)) for p in find_notebooks([REPO / "notebooks"])]
    return build_book(reports, tmp_path_factory.mktemp("real") / "book"), reports


# ---------------------------------------------------------------- the browser test

def notebook_counts(nb) -> tuple[int, int]:
    """``(formulas, figures)`` a notebook's page must show: the TeX of its markdown cells and
    its ``text/latex`` outputs, and its ``image/png`` outputs."""
    outputs = [o.get("data", {}) for c in nb.cells for o in c.get("outputs", [])]
    markdown = sum(tex_in_string("".join(c.source)) for c in nb.cells if c.cell_type == "markdown")
    return markdown + sum("text/latex" in d for d in outputs), sum("image/png" in d for d in outputs)


@functools.cache
def _real_dom(chromium, page: Path, scratch: Path):
    return open_page(chromium, page.as_uri(), scratch)


@pytest.fixture(scope="module")
def real_dom(chromium, real_book, tmp_path_factory):
    """Each real page opened once from disk, offline: ``(DOM, remote URLs)``."""
    scratch = tmp_path_factory.mktemp("chromium")
    return lambda name: _real_dom(chromium, real_book[0].parent / name, scratch / name)


REAL_PAGES = [p.stem for p in find_notebooks([REPO / "notebooks"])]


@pytest.mark.parametrize("stem", REAL_PAGES)
def test_every_notebook_page_typesets_its_math_and_shows_its_figures_offline(real_book, real_dom, stem):
    index, reports = real_book
    (report,) = [r for r in reports if r.path.stem == stem]
    formulas, figures = notebook_counts(report.executed)
    html = (index.parent / f"{stem}.html").read_text(encoding="utf-8")
    # Every formula of the notebook reaches the page's article as math, and every figure.
    assert page_math(html, "article") == formulas
    assert figure_problems(html, index.parent, figures) == []
    dom, remote = real_dom(f"{stem}.html")
    assert remote == []
    assert typesetting_problems(dom, page_math(html)) == []  # sidebars' titles included


# API pages: quatsym.algebra (no docstring formulas: only the sidebar's) and every page whose
# docstrings typeset formulas (``.. math::``, ``:math:``): MathJax must render each, no error.
TYPESET_API_PAGES = [
    f"api/quatsym.{m}.html"
    for m in ("algebra", "interpolation", "exponential", "circle", "blend", "bspline", "numeric", "verify.proof",
              "verify.witness")
]


@pytest.mark.parametrize("name", ["index.html", "api/index.html", *TYPESET_API_PAGES, "glossary.html"])
def test_index_and_api_pages_typeset_and_load_nothing_remote(real_book, real_dom, name):
    html = (real_book[0].parent / name).read_text(encoding="utf-8")
    dom, remote = real_dom(name)
    assert remote == []
    assert page_math(html) > 0  # the sidebar's notebook titles have formulas
    assert typesetting_problems(dom, page_math(html)) == []


def test_index_lists_every_notebook_as_verified(real_book, real_dom):
    dom, _ = real_dom("index.html")
    soup = BeautifulSoup(dom, "html.parser")
    lines = soup.select("article li")
    assert [li.select_one("a")["href"] for li in lines[: len(REAL_PAGES)]] == [f"{s}.html" for s in REAL_PAGES]
    assert all(text_of(li).endswith("verified in this run") for li in lines[: len(REAL_PAGES)])
    assert f"{len(REAL_PAGES)} notebooks, {len(REAL_PAGES)} verified in this run" in text_of(soup)


def api_soup(real_book, module: str):
    return BeautifulSoup((real_book[0].parent / "api" / f"{module}.html").read_text(encoding="utf-8"), "html.parser")


@pytest.mark.parametrize(
    "name", ["quatsym.blend.CircularBlend", "quatsym.circle.circle_through", "quatsym.verify.proof.prove_zero",
             "quatsym.verify.witness.witness", "quatsym.measures.segment_grid", "quatsym.calculus.derivative"])
def test_api_page_lists_the_name_with_parameters_and_examples(real_book, name):
    soup = api_soup(real_book, name.rsplit(".", 1)[0])
    entry = soup.find("dt", id=name)
    assert entry is not None, f"{name} is not on its module's page"
    body = entry.find_next_sibling("dd")
    fields = [dt.get_text(strip=True).rstrip(":") for dt in body.select("dl.field-list > dt")]
    assert "Parameters" in fields
    assert body.select_one("div.doctest") is not None and ">>>" in body.select_one("div.doctest").get_text()


def test_api_pages_have_every_public_name_of_every_module(real_book):
    folder = real_book[0].parent / "api"
    ids = {dt.get("id") for page in folder.glob("*.html")
           for dt in BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser").select("dt[id]")}
    missing = []
    for modname in (m for ms in API_GROUPS.values() for m in ms):
        module = importlib.import_module(modname)
        assert (folder / f"{modname}.html").is_file(), modname
        missing += [f"{modname}.{n}" for n in module.__all__ if canonical_name(f"{modname}.{n}") not in ids]
    assert missing == []


def test_api_overview_tables_link_every_module_and_name(real_book):
    soup = BeautifulSoup((real_book[0].parent / "api" / "index.html").read_text(encoding="utf-8"), "html.parser")
    tables = soup.select("article table.autosummary")
    assert len(tables) >= 15
    links = [a["href"] for t in tables for a in t.select("a.reference.internal[href]")]
    assert len(links) > len(quatsym.__all__)
    assert any(h.startswith("quatsym.numeric.html#quatsym.numeric.") for h in links)
    assert any(h.startswith("quatsym.verify.search.html#") for h in links)


def test_module_index_lists_every_public_module(real_book):
    soup = BeautifulSoup((real_book[0].parent / "py-modindex.html").read_text(encoding="utf-8"), "html.parser")
    listed = {code.get_text() for code in soup.select("table.modindextable code")}
    assert {m for ms in API_GROUPS.values() for m in ms} <= listed
    assert "quatsym.bezier" in listed


def _internal_links(folder: Path):
    for page in sorted(folder.rglob("*.html")):
        soup = BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser")
        for a in soup.select("article a[href]"):
            href = a["href"]
            if "://" in href or href.startswith(("mailto:", "javascript:")):
                continue
            yield page, href


def test_every_internal_link_of_the_articles_resolves(real_book):
    folder = real_book[0].parent
    ids: dict[Path, set] = {}
    broken = []
    count = 0
    for page, href in _internal_links(folder):
        count += 1
        path, _, anchor = href.partition("#")
        target = (page.parent / path).resolve() if path else page
        if not target.is_file():
            broken.append(f"{page.name}: {href}")
            continue
        if anchor and target.suffix == ".html":
            if target not in ids:
                soup = BeautifulSoup(target.read_text(encoding="utf-8"), "html.parser")
                ids[target] = {el.get("id") for el in soup.select("[id]")}
            if anchor not in ids[target]:
                broken.append(f"{page.name}: {href}")
    assert count > 1000 and broken == []



def book_pages(folder: Path) -> list[str]:
    """Every page a reader reaches: the notebooks, the index, glossary, references, the API pages."""
    skip = {"genindex.html", "search.html", "py-modindex.html"}
    pages = [*folder.glob("*.html"), *folder.glob("api/*.html")]
    return sorted(p.relative_to(folder).as_posix() for p in pages if p.name not in skip)


@pytest.mark.parametrize("width", [1280, 390])
def test_nothing_sticks_out_is_clipped_or_scrolls_the_page_sideways(chromium, real_book, tmp_path, width):
    """At a desktop's and a phone's width, on every page: nothing in the article is wider than it
    unless it scrolls with a visible bar, no content is cut off, text outputs wrap (printed tables
    scroll), and the page does not scroll sideways (tests/browser.py's WIDTH_PROBE)."""
    folder = real_book[0].parent
    pages = book_pages(folder)
    assert len(pages) > len(REAL_PAGES) + 20  # the notebooks, index, glossary, references, API pages
    found = width_problems(chromium, folder, pages, tmp_path, width)
    assert sorted(found) == pages
    assert {page: problems for page, problems in found.items() if problems} == {}


def test_control_the_width_probe_catches_what_sticks_out_is_cut_or_does_not_wrap(chromium, real_book, tmp_path):
    folder = real_book[0].parent
    control = folder / "width_control.html"
    html = (folder / "glossary.html").read_text(encoding="utf-8")
    bad = ('<div style="width:2000px">too wide</div>'
           '<div style="overflow:hidden;width:100px"><span style="display:inline-block;width:300px">cut</span></div>'
           '<div class="cell_output"><pre style="white-space:pre;overflow-x:auto">' + "x" * 400 + "</pre></div>"
           '<p style="overflow-wrap:normal">' + "y" * 400 + "</p>")  # the book's CSS breaks long words
    assert 'id="glossary">' in html
    control.write_text(html.replace('id="glossary">', 'id="glossary">' + bad, 1), encoding="utf-8")
    try:
        (problems,) = width_problems(chromium, folder, [control.name], tmp_path, 390).values()
    finally:
        control.unlink()
    text = "\n".join(problems)
    assert "the page scrolls sideways" in text
    assert "div sticks out of the article" in text
    assert "clips its content" in text
    assert "an output's text does not wrap" in text
    assert "p overflows" in text


def test_pages_have_one_search_field_a_favicon_copy_buttons_and_no_template_leftovers(real_book, real_dom):
    folder = real_book[0].parent
    assert list((folder / "_static").glob("*.html")) == []
    dom, _ = real_dom("06_circular_blending.html")
    soup = BeautifulSoup(dom, "html.parser")
    assert soup.select("header.bd-header") and "display: none" in (folder / "_static" / "quatsym.css").read_text()
    assert len(soup.select(".bd-sidebar-primary .search-button-field")) == 1
    icon = soup.select_one("link[rel=icon]")
    assert icon is not None and (folder / icon["href"]).is_file()
    assert soup.select("div.cell_input button.copybtn")  # sphinx-copybutton's, added by its script
    assert soup.html.get("data-mathjax-accessibility-menu") == "disabled"


def test_index_explains_the_project_the_parts_the_verdicts_and_names_the_run(real_book, real_dom):
    soup = BeautifulSoup(real_dom("index.html")[0], "html.parser")
    text = text_of(soup.select_one("article"))
    assert "quatsym is a set of worked solutions to MAT 351 Homework 6" in text
    for words in ("Answer —", "Solution —", "Checks —", "PROVEN", "NOT PROVEN", "WITNESSED", "REFUSED", "make verify"):
        assert words in text, words
    assert re.search(r"The run: \d{4}-\d\d-\d\d \d\d:\d\d UTC, commit [0-9a-f]{12}", text), text
    terms = {a["href"] for a in soup.select("article a[href^='glossary.html#term-']")}
    assert {"glossary.html#term-PROVEN", "glossary.html#term-WITNESSED"} <= terms
    titles = [text_of(a) for a in soup.select("article li > p > a.reference.internal:first-child")]
    assert titles[0].startswith("00 — Conventions") and not any(t.endswith(".ipynb") for t in titles)


def test_glossary_and_references_pages(real_book):
    folder = real_book[0].parent
    glossary = BeautifulSoup((folder / "glossary.html").read_text(encoding="utf-8"), "html.parser")
    terms = {dt.get_text(" ", strip=True).rstrip("¶# ").strip() for dt in glossary.select("dl.glossary dt")}
    assert {"PROVEN", "WITNESSED", "side condition", "certificate", "float twin", "G¹", "C¹"} <= terms
    refs = text_of(BeautifulSoup((folder / "references.html").read_text(encoding="utf-8"), "html.parser"))
    assert "Animating rotation with quaternion curves" in refs and "Piecewise rational quadratic" in refs


def search_results(dom: str) -> list[str]:
    soup = BeautifulSoup(dom, "html.parser")
    return [a["href"].split("?")[0].split("#")[0] for a in soup.select("#search-results li a[href]")]


def test_search_for_circular_blending_finds_the_method_offline(chromium, real_book, tmp_path):
    url = (real_book[0].parent / "search.html").as_uri() + "?q=circular+blending"
    dom, remote = open_page(chromium, url, tmp_path)
    assert remote == []
    results = search_results(dom)
    assert "06_circular_blending.html" in results, results


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    log: list

    def log_request(self, code="-", size="-"):
        self.log.append((self.path, int(code)))

    def log_message(self, format, *args):  # errors are in the log above; keep stderr quiet
        pass


@pytest.fixture
def local_server(real_book):
    """The real book served on 127.0.0.1 (an ephemeral port): ``(base URL, request log)``."""
    log: list = []
    handler = functools.partial(type("H", (_QuietHandler,), {"log": log}), directory=str(real_book[0].parent))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}", log
    finally:
        server.shutdown()
        server.server_close()


def test_pages_work_from_a_local_server(chromium, real_book, local_server, tmp_path):
    base, log = local_server
    folder = real_book[0].parent
    page = "06_circular_blending.html"
    html = (folder / page).read_text(encoding="utf-8")
    dom, remote = open_page(chromium, f"{base}/{page}", tmp_path / "page", loopback=True)
    assert remote == []
    assert typesetting_problems(dom, page_math(html)) == []
    # Every file the page asked for was there (the browser's own favicon.ico probe aside).
    fetched = {path.split("?")[0]: code for path, code in log if path != "/favicon.ico"}
    assert [p for p, code in fetched.items() if code != 200] == []
    figures = [img["src"] for img in BeautifulSoup(html, "html.parser").select("article .cell_output img")]
    assert figures and all(f"/{src}" in fetched for src in figures)
    assert f"/{MATHJAX_PATH}" in fetched
    dom, remote = open_page(chromium, f"{base}/search.html?q=circular+blending", tmp_path / "search", loopback=True)
    assert remote == [] and "06_circular_blending.html" in search_results(dom)


def test_control_a_served_page_that_loads_from_the_network_is_caught(chromium, real_book, local_server, tmp_path):
    base, _ = local_server
    control = real_book[0].parent / "control.html"
    control.write_text('<html><body><img src="https://x.example/p.png"><script src="local.js"></script></body></html>')
    try:
        _, remote = open_page(chromium, f"{base}/control.html", tmp_path, loopback=True)
    finally:
        control.unlink()
    assert remote == ["https://x.example/p.png"]


def test_the_ensemble_notebooks_animation_plays_in_its_page_offline(chromium, real_book, tmp_path):
    """notebooks/08's rotating body on its page (a copy with a script that presses Play): the
    page fetches nothing remote, and in Chromium with no network the frames advance."""
    page = real_book[0].parent / "08_ensemble.html"
    html = page.read_text(encoding="utf-8")
    assert remote_urls(html) == [] and html.count('class="animation"') == 1
    press_play = r"""<script>
setTimeout(function () {
  document.querySelector('button[title="Play"]').click();
  setTimeout(function () {
    document.body.setAttribute('data-frame', document.querySelector('.anim-slider').value);
  }, 1100);
}, 300);
</script></body>"""
    control = page.with_name("08_ensemble_play.html")  # beside the page: the same relative paths
    control.write_text(html.replace("</body>", press_play), encoding="utf-8")
    try:
        dom, remote = open_page(chromium, control.as_uri(), tmp_path)
    finally:
        control.unlink()
    assert remote == []
    body = BeautifulSoup(dom, "html.parser").body
    assert int(body.get("data-frame", "0")) >= 3  # 200 ms per frame: about 5 frames in 1.1 s


def test_titles_are_plain_text_nbval_markers_hidden_and_folds_say_what_the_code_is(real_book):
    folder = real_book[0].parent
    for stem in REAL_PAGES:
        soup = BeautifulSoup((folder / f"{stem}.html").read_text(encoding="utf-8"), "html.parser")
        title = soup.title.get_text()
        assert not re.search(r"[$\\]", title), title  # no TeX in the tab or the print header
        code = " ".join(pre.get_text() for pre in soup.select("div.cell_input pre"))
        assert "NBVAL_" not in code, stem
        # a fold's summary holds its "Show …" and "Hide …" prompts
        folds = soup.select("details.hide.above-input > summary")
        labels = {s.get_text(" ", strip=True).split(" Hide ")[0] for s in folds}
        assert labels <= {"Show the computation", "Show the code of the check", "Show the imports and set-up",
                          "Show the code of the figure", "Show the code"} and labels, (stem, labels)
    soup = BeautifulSoup((folder / "02_log_inverse.html").read_text(encoding="utf-8"), "html.parser")
    assert soup.title.get_text().startswith("02 — Problem 2: −log(pq⁻¹) = log(qp⁻¹)")
