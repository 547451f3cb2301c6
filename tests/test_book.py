"""The book (quatsym.tools.book): Sphinx + MyST-NB over the notebooks of a verify run.

Pure parts first (reading order, README lines, status lines, folding the
Solution and Checks parts, the banner, the index and API pages), then a
Sphinx build of a small book, its pages in headless Chromium with the network
cut off (tests/browser.py), and ``quatsym verify --book``.  Controls show that
the checks can fail.  The real book, built from the stored notebooks, is
tested in tests/test_book_pages.py.
"""

import functools
import re
import shutil
from pathlib import Path

import nbformat
import pytest
from browser import figure_problems, open_page, page_math, tex_in_string, text_of, typesetting_problems
from bs4 import BeautifulSoup
from markdown_it import MarkdownIt

import quatsym
from quatsym.tools import book
from quatsym.tools.book import (
    API_GROUPS,
    FOLD_LABELS,
    FOLDED_PARTS,
    MATHJAX_PATH,
    TEXT_TABLE_TAG,
    BookBuildError,
    BookEntry,
    api_page,
    api_pages,
    book_order,
    build_book,
    canonical_name,
    cell_anchor,
    fold_parts,
    index_entries,
    index_page,
    is_text_table,
    literal_bars,
    mark_text_tables,
    markdown_escape,
    mathjax_source,
    notebook_title,
    plain_title,
    polish_folds,
    prepare_notebook,
    readme_descriptions,
    run_info,
)
from quatsym.tools.runner import NotebookReport, execute, find_notebooks

REPO = Path(__file__).resolve().parent.parent
v4 = nbformat.v4

# ---------------------------------------------------------------- pure parts


def test_book_order_is_numeric_then_textual():
    names = ["10_b.ipynb", "9_a.ipynb", "02_c.ipynb", "02_B.ipynb", "00_conventions.ipynb"]
    assert sorted(names, key=book_order) == [
        "00_conventions.ipynb",
        "02_B.ipynb",
        "02_c.ipynb",
        "9_a.ipynb",
        "10_b.ipynb",
    ]


def test_readme_descriptions_of_list_table_and_link_lines():
    text = "\n".join(
        [
            "# Notebooks",
            "| notebook | what it proves |",
            "| --- | --- |",
            "| [`00_conventions.ipynb`](00_conventions.ipynb) | order $(w, x, y, z)$ |",
            "- notebooks/01_derivative.ipynb - the derivative, see also 02_slerp.ipynb",
            "- `02_slerp.ipynb` — slerp is a geodesic",
            "- `02_slerp.ipynb` — a second mention is ignored",
            "Nothing here names a notebook.",
        ]
    )
    assert readme_descriptions(text) == {
        "00_conventions.ipynb": "order $(w, x, y, z)$",
        "01_derivative.ipynb": "the derivative, see also 02_slerp.ipynb",
        "02_slerp.ipynb": "slerp is a geodesic",
    }


def test_readme_describes_every_notebook_of_the_repository():
    described = readme_descriptions((REPO / "notebooks" / "README.md").read_text(encoding="utf-8"))
    names = [p.name for p in find_notebooks([REPO / "notebooks"])]
    assert names and [n for n in names if not described.get(n)] == []


def test_notebook_title_skips_code_cells_fences_and_text_before_the_heading():
    nb = v4.new_notebook(
        cells=[
            v4.new_code_cell("# a comment, not a heading"),
            v4.new_markdown_cell("Some text\n```\n# in a fence\n```\n### Squad, continuity ###"),
            v4.new_markdown_cell("# Later heading"),
        ]
    )
    assert notebook_title(nb) == "Squad, continuity"
    assert notebook_title(v4.new_notebook(cells=[v4.new_markdown_cell("no heading")])) is None


def test_index_entries_order_titles_and_status(tmp_path):
    stored = tmp_path / "03_stored.ipynb"
    nbformat.write(v4.new_notebook(cells=[v4.new_markdown_cell("# Stored title")]), stored)
    untitled = v4.new_notebook(cells=[v4.new_markdown_cell("no heading")])
    reports = [
        NotebookReport(tmp_path / "10_last.ipynb", executed=untitled),
        NotebookReport(stored, error="DeadKernelError: kernel died"),
        NotebookReport(tmp_path / "01_first.ipynb", executed=untitled, verdicts={"not_proven": 2}),
        NotebookReport(tmp_path / "02_second.ipynb", executed=untitled),
    ]
    readme = "- `02_second.ipynb` — from the README"
    entries = index_entries(reports, readme)
    assert [e.page for e in entries] == ["01_first.html", "02_second.html", "03_stored.html", "10_last.html"]
    assert [e.title for e in entries] == ["01_first", "from the README", "Stored title", "10_last"]
    assert [e.ok for e in entries] == [False, True, False, True]
    assert "2 claim(s) NOT PROVEN" in entries[0].status
    assert entries[2].status.startswith("FAILED (error: DeadKernelError: kernel died")
    assert "stored outputs shown" in entries[2].status


def test_status_of_many_problems_stays_one_line(tmp_path):
    report = NotebookReport(
        tmp_path / "00_a.ipynb",
        executed=v4.new_notebook(),
        mismatched=list(range(9)),
        stored=["code cell 4 of 9 was never executed", "code cell 4 of 9 has no stored output"],
        labels={i: f"code cell {i + 1} of 9" for i in range(9)},
    )
    (entry,) = index_entries([report])
    assert entry.status == (
        "FAILED (output differs from the stored output in code cell 1 of 9, code cell 2 of 9, code cell 3 of 9, "
        "code cell 4 of 9, code cell 5 of 9, … (9 in all); "
        "stored notebook: code cell 4 of 9 was never executed (and 1 more); outputs of this run)"
    )


def test_status_agrees_with_the_reports_pass_rule(tmp_path):
    """A page is "verified" exactly when verify passed the notebook (NotebookReport.ok)."""
    nb = v4.new_notebook()
    reports = [
        NotebookReport(tmp_path / "00_a.ipynb", executed=nb, never_executed=[0, 2],
                       labels={0: "code cell 1 of 3", 2: "code cell 3 of 3"}),
        NotebookReport(tmp_path / "01_b.ipynb", executed=nb, verdicts={"witness_failed": 1}),
        NotebookReport(tmp_path / "02_c.ipynb", executed=nb),
    ]
    entries = index_entries(reports)
    assert [e.ok for e in entries] == [r.ok for r in reports] == [False, False, True]
    assert "code cell 1 of 3, code cell 3 of 3 never executed" in entries[0].status


def test_index_entries_rejects_bad_reports(tmp_path):
    nb = v4.new_notebook()
    with pytest.raises(ValueError, match="no notebooks to put in the book"):
        index_entries([])
    with pytest.raises(TypeError, match="expected quatsym.tools.runner.NotebookReport objects, got str"):
        index_entries(["00_a.ipynb"])
    with pytest.raises(ValueError, match="two notebooks would both be 00_a.html"):
        index_entries(
            [
                NotebookReport(tmp_path / "a" / "00_a.ipynb", executed=nb),
                NotebookReport(tmp_path / "b" / "00_a.ipynb", executed=nb),
            ]
        )
    with pytest.raises(ValueError, match="the book has a page of its own called api.html"):
        index_entries([NotebookReport(tmp_path / "api.ipynb", executed=nb)])
    with pytest.raises(ValueError, match="not executed in this run and no stored notebook"):
        index_entries([NotebookReport(tmp_path / "missing.ipynb", error="boom")])


@pytest.mark.parametrize(
    "text",
    [
        "FAILED (error: CellExecutionError: `x` * _y_ $z$ <b>html</b> [link](http://x) {role}`r`)",
        "a\nnew line, a # hash, a | bar, a \\ backslash & an ampersand ~~struck~~",
    ],
)
def test_markdown_escape_renders_literally(text):
    html = MarkdownIt("commonmark").renderInline(markdown_escape(text))
    expected = re.sub(r"\s+", " ", text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    assert html == expected.replace('"', "&quot;")


def worked_solution():
    """A notebook in the Answer / Solution / Checks shape (not executed)."""
    return v4.new_notebook(
        cells=[
            v4.new_markdown_cell("# Problem 9\nQuoted problem."),
            v4.new_code_cell("import sympy as sp"),  # 1: before any part
            v4.new_markdown_cell("## Answer\n$q' = q\\,\\omega/2$"),
            v4.new_code_cell("answer = 1"),  # 3: Answer, shown
            v4.new_markdown_cell("## Solution"),
            v4.new_code_cell("step = 1"),  # 5: folded
            v4.new_markdown_cell("### Step 2\nNested heading: still the Solution."),
            v4.new_code_cell("step = 2"),  # 7: folded
            v4.new_code_cell("shown = 1", metadata={"tags": ["remove-input"]}),  # 8: its own choice
            v4.new_markdown_cell("## Checks\n```\n## Summary (in a fence, not a heading)\n```"),
            v4.new_code_cell("check = 1"),  # 10: folded
            v4.new_markdown_cell("## Summary"),
            v4.new_code_cell("assert True"),  # 12: after the parts, shown
        ]
    )


def test_fold_parts_folds_solution_and_checks_code_only():
    nb = worked_solution()
    assert fold_parts(nb) == [5, 7, 10]
    tags = {i: c.metadata.get("tags") for i, c in enumerate(nb.cells) if c.cell_type == "code"}
    assert tags == {1: None, 3: None, 5: ["hide-input"], 7: ["hide-input"], 8: ["remove-input"],
                    10: ["hide-input"], 12: None}  # fmt: skip
    assert nb.cells[5].metadata["mystnb"]["code_prompt_show"] == FOLDED_PARTS["solution"][0]
    assert nb.cells[10].metadata["mystnb"]["code_prompt_show"] == FOLDED_PARTS["checks"][0]


def test_fold_parts_headings_of_any_level_and_case():
    nb = v4.new_notebook(
        cells=[
            v4.new_markdown_cell("# Top\n### solution (by hand)"),
            v4.new_code_cell("a"),
            v4.new_markdown_cell("### Check"),
            v4.new_code_cell("b"),
            v4.new_markdown_cell("## Next problem"),  # a higher level ends the part
            v4.new_code_cell("c"),
            v4.new_markdown_cell("## Solutions are discussed here"),  # not the word "Solution"
            v4.new_code_cell("d"),
        ]
    )
    assert fold_parts(nb) == [1, 3]


def test_fold_parts_leaves_a_notebook_without_parts_alone():
    nb = v4.new_notebook(cells=[v4.new_markdown_cell("# Old shape\n## 1. Setup"), v4.new_code_cell("x = 1")])
    before = nbformat.writes(nb)
    assert fold_parts(nb) == []
    assert nbformat.writes(nb) == before


def test_prepare_notebook_banner_only_when_not_verified(tmp_path):
    nb = worked_solution()
    good = NotebookReport(tmp_path / "01_a.ipynb", executed=nb)
    bad = NotebookReport(tmp_path / "02_b.ipynb", executed=nb, verdicts={"witness_failed": 1})
    good_entry, bad_entry = index_entries([good, bad])
    shown = prepare_notebook(good, good_entry)
    assert len(shown.cells) == len(nb.cells) and "hide-input" in shown.cells[5].metadata["tags"]
    flagged = prepare_notebook(bad, bad_entry)
    assert len(flagged.cells) == len(nb.cells) + 1
    assert flagged.cells[0].source.startswith("```{admonition} Not verified in this run\n")
    assert "1 witness\\(es\\) FAILED" in flagged.cells[0].source
    assert "tags" not in nb.cells[5].metadata  # the report's notebook is not changed


def test_banner_links_to_the_cells_it_names_which_get_anchors(tmp_path):
    nb = worked_solution()
    code = [i for i, c in enumerate(nb.cells) if c.cell_type == "code"]
    labels = {i: f"code cell {k} of {len(code)}" for k, i in enumerate(code, 1)}
    bad = NotebookReport(tmp_path / "02_b.ipynb", executed=nb, mismatched=[code[1]], labels=labels,
                         failing={code[-1]: ["NOT PROVEN"]}, verdicts={"not_proven": 1},
                         first_lines={code[1]: "x_1 = [1]"})
    (entry,) = index_entries([bad])
    assert f"in code cell 2 of {len(code)}" in entry.status
    assert f"code cell {len(code)} of {len(code)} printed NOT PROVEN" in entry.status
    page = prepare_notebook(bad, entry)
    assert len(page.cells) == len(nb.cells) + 3  # the banner and two anchors
    first, last = cell_anchor("02_b.ipynb", labels[code[1]]), cell_anchor("02_b.ipynb", labels[code[-1]])
    assert f"{{ref}}`code cell 2 of {len(code)} <{first}>` (x\\_1 \\= \\[1\\])" in page.cells[0].source
    for anchor, cell in ((first, nb.cells[code[1]]), (last, nb.cells[code[-1]])):
        k = next(j for j, c in enumerate(page.cells) if c.source == f"({anchor})=")
        assert page.cells[k + 1].source == cell.source  # the anchor stands right before its cell


def test_index_page_lines_count_and_toctree():
    entries = [
        BookEntry("00_a.ipynb", "00_a.html", "the $a$ case", "verified in this run", True),
        BookEntry("01_b.ipynb", "01_b.html", "the b case", "FAILED (error: *x*)", False),
    ]
    run = {"date": "2026-12-19 00:00 UTC", "commit": "0123abc", "python": "CPython 3.11.2", "platform": "Linux-6"}
    page = index_page(entries, run=run)
    assert "2 notebooks, **1 verified in this run** by `quatsym verify`, 1 not." in page
    assert "The run: 2026\\-12\\-19 00\\:00 UTC, commit `0123abc`, CPython 3\\.11\\.2 on Linux\\-6." in page
    assert "- [01_b](01_b.ipynb) — the b case — **FAILED \\(error\\: \\*x\\*\\)**" in page
    for part in ("**Answer**", "**Solution**", "**Checks**", "{term}`PROVEN`", "{term}`WITNESSED`"):
        assert part in page
    notebooks, reference = page.split("```{toctree}")[1:]
    assert notebooks.split("\n\n", 1)[1].split("```")[0].split() == ["00_a", "01_b"]
    assert reference.split("\n\n", 1)[1].split("```")[0].split() == ["api/index", "glossary", "references"]
    assert "api/index" not in index_page(entries, api=False) and "The run:" not in index_page(entries, api=False)


def test_run_info_names_the_commit_of_a_checkout_and_says_when_there_is_none(tmp_path):
    info = run_info()
    assert re.fullmatch(r"[0-9a-f]{12}( \+ local changes)?", info["commit"]), info
    assert run_info(tmp_path)["commit"] == "unknown (not a git checkout)"


#: (docstring line, the line escaped) in order; None: left as it is.
DOCSTRING_BARS = [
    ("``|q|² = 1`` and |q|² = q q̄, |u₁ + u| ≤ ε|u|", r"``|q|² = 1`` and \|q\|² = q q̄, \|u₁ + u\| ≤ ε\|u\|"),
    ("", None),
    (">>> abs(-2) | 1", None),  # a doctest, to the next blank line
    ("3", None),
    ("", None),
    ("A literal block::", None),
    ("", None),
    ("    |x| stays", None),
    ("back to |prose|", r"back to \|prose\|"),
    ("| a line block", None),
]


def test_literal_bars_escapes_prose_only():
    lines = [line for line, _ in DOCSTRING_BARS]
    assert literal_bars(lines) == [line if escaped is None else escaped for line, escaped in DOCSTRING_BARS]


def test_api_pages_document_every_public_name_once_under_its_module():
    pages = api_pages()
    documented = [
        name
        for text in pages.values()
        for name in re.findall(r"^\.\. (?:autoclass|autofunction|autodata|py:class):: (\S+)$", text, re.M)
    ]
    assert len(documented) == len(set(documented))  # each object has one entry
    modules = [m for ms in API_GROUPS.values() for m in ms]
    assert sorted(pages) == sorted(["api/index.md", *(f"api/{m}.md" for m in modules)])
    for modname in modules:
        text = pages[f"api/{modname}.md"]
        assert text.startswith(f"# {modname}\n") and f".. automodule:: {modname}\n   :no-members:" in text
        assert f"{{mod}}`{modname}`" in pages["api/index.md"]
    # every name of quatsym.__all__ is documented on the page of the module that defines it
    resolved = {canonical_name(f"quatsym.{n}") for n in quatsym.__all__}
    in_pages = {f"quatsym.algebra.{n}" if n == "Quaternion" else n for n in documented}
    assert resolved - in_pages == set()
    assert ".. autoclass:: quatsym.blend.CircularBlend" in pages["api/quatsym.blend.md"]
    assert ".. autodata:: quatsym.circle.CIRCLE_TOLERANCE" in pages["api/quatsym.circle.md"]
    assert ".. py:class:: Quaternion" in pages["api/quatsym.algebra.md"]  # sympy's, not documented again
    assert ".. autofunction:: quatsym.numeric.slerp" in pages["api/quatsym.numeric.md"]
    assert "### From {mod}`quatsym.verify.proof`" in pages["api/quatsym.verify.md"]  # re-exports, by origin
    assert api_page() == pages["api/index.md"]


@pytest.mark.parametrize(
    "target,module,expected",
    [
        ("qs.slerp", None, "quatsym.interpolation.slerp"),
        ("qn.slerp", None, "quatsym.numeric.slerp"),
        ("qm.rotation_angle", None, "quatsym.measures.rotation_angle"),
        ("quatsym.witness", None, "quatsym.verify.witness.witness"),
        ("~quatsym.CircularBlend.segment_expr", None, "quatsym.blend.CircularBlend.segment_expr"),
        ("slerp", "quatsym.numeric", "quatsym.numeric.slerp"),
        ("slerp", "quatsym.algebra", "quatsym.interpolation.slerp"),
        ("quatsym.bezier", None, "quatsym.bezier.bezier"),  # the function quatsym re-exports, not the module
        ("quatsym.verify.search", None, "quatsym.verify.search"),
        ("quatsym.CIRCLE_TOLERANCE", None, "quatsym.circle.CIRCLE_TOLERANCE"),
        ("numpy.ndarray", None, None),
        ("quatsym.no_such_name", None, None),
        ("qs.CircularBlend.no_such_method", None, None),
    ],
)
def test_canonical_name_of_aliases_and_re_exports(target, module, expected):
    assert canonical_name(target, module) == expected


def test_mathjax_source_missing_package_says_how_to_install(monkeypatch):
    monkeypatch.setattr(book, "MATHJAX_DISTRIBUTION", "no-such-mathjax-package")
    with pytest.raises(FileNotFoundError, match="pip install -c constraints.txt"):
        mathjax_source()


def test_build_book_rejects_a_file_or_a_foreign_folder(tmp_path):
    report = NotebookReport(tmp_path / "00_a.ipynb", executed=v4.new_notebook())
    target = tmp_path / "book"
    target.write_text("not a folder")
    with pytest.raises(ValueError, match="is an existing file"):
        build_book([report], target)
    for folder in (tmp_path / "mine", tmp_path / "yours-src"):  # a book folder, a staging folder
        folder.mkdir()
        (folder / "notes.txt").write_text("keep me")
    for target in (tmp_path / "mine", tmp_path / "yours"):
        with pytest.raises(ValueError, match="exists and is not one this command wrote"):
            build_book([report], target)
    assert [(f / "notes.txt").read_text() for f in (tmp_path / "mine", tmp_path / "yours-src")] == ["keep me"] * 2
    assert not (tmp_path / "mine-src").exists()  # refused before anything was written


# ---------------------------------------------------------------- Sphinx builds

#: Formulas of the small notebook: two inline and one displayed in markdown, one sympy output.
SMALL_MATH_ITEMS = 4
SMALL_FIGURES = 1


def small_notebook():
    """Answer / Solution / Checks parts, markdown math, a sympy output and a figure."""
    return v4.new_notebook(
        metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
        cells=[
            v4.new_markdown_cell("# A small page\nQuoted: show $|q| = 1$ for $q = \\cos\\theta + \\sin\\theta\\, v$."),
            v4.new_markdown_cell("## Answer\n$$\\operatorname{slerp}(p, q; t) = p\\,(p^{-1} q)^t .$$"),
            v4.new_markdown_cell("## Solution"),
            v4.new_code_cell(
                "import sympy as sp\n"
                "theta = sp.Symbol('theta', real=True)\n"
                "sp.Matrix([sp.cos(theta), sp.sin(theta)])"
            ),
            v4.new_markdown_cell("## Checks"),
            # %matplotlib inline: the Makefile exports MPLBACKEND=Agg, under which
            # plt.show() in a kernel shows nothing at all.
            v4.new_code_cell(
                "%matplotlib inline\nimport matplotlib.pyplot as plt\nplt.plot([0, 1, 2], [0, 1, 4])\nplt.show()"
            ),
        ],
    )


@pytest.fixture(scope="module")
def small_book(tmp_path_factory):
    """A book of one notebook executed now and one shown from stored outputs (it failed)."""
    root = tmp_path_factory.mktemp("small")
    nbs = root / "notebooks"
    nbs.mkdir()
    (nbs / "README.md").write_text("- `01_small.ipynb` — proves $|q|^2 = q \\bar q$\n")
    run = execute(small_notebook(), timeout=60, cwd=nbs)
    nbformat.write(run, nbs / "01_small.ipynb")
    nbformat.write(run, nbs / "02_stored.ipynb")
    reports = [
        NotebookReport(nbs / "01_small.ipynb", cells=2, matched=2, executed=run),
        NotebookReport(nbs / "02_stored.ipynb", error="DeadKernelError: kernel died", error_cell=5,
                       labels={3: "code cell 1 of 2", 5: "code cell 2 of 2"}),
    ]
    return build_book(reports, root / "book", api=False)  # the API page is tested on the real book


def test_small_book_files_and_local_mathjax(small_book):
    out = small_book.parent
    for name in ("index.html", "01_small.html", "02_stored.html", "search.html", "searchindex.js"):
        assert (out / name).is_file(), name
    assert not (out / "api.html").exists()  # built with api=False; the real book's API page is tested below
    assert (out / MATHJAX_PATH).read_bytes() == mathjax_source()[MATHJAX_PATH].read_bytes()
    assert (out / "_static" / "mathjax" / "LICENSE").is_file()
    for page in ("index.html", "01_small.html"):
        soup = BeautifulSoup((out / page).read_text(encoding="utf-8"), "html.parser")
        srcs = [s["src"].split("?")[0] for s in soup.find_all("script", src=True)]
        assert MATHJAX_PATH in srcs, page
        assert [s for s in srcs if "://" in s or s.startswith("//")] == [], page



def test_small_book_index_lines_and_counts(small_book):
    soup = BeautifulSoup(small_book.read_text(encoding="utf-8"), "html.parser")
    article = soup.select_one("article")
    assert "2 notebooks, 1 verified in this run by quatsym verify, 1 not." in text_of(article)
    lines = [text_of(li) for li in article.select("li")]
    assert lines[0].startswith("A small page — proves") and lines[0].endswith("— verified in this run")
    assert lines[1].startswith("A small page — FAILED (error: DeadKernelError: kernel died")
    hrefs = [a["href"] for a in article.select("li a")]
    assert hrefs[:2] == ["01_small.html", "02_stored.html"]


def test_small_book_banner_on_the_failed_page_only(small_book):
    out = small_book.parent
    failed = BeautifulSoup((out / "02_stored.html").read_text(encoding="utf-8"), "html.parser")
    banner = failed.select_one(".admonition.warning.quatsym-not-verified")
    assert banner is not None and "Not verified in this run" in banner.get_text()
    assert "DeadKernelError: kernel died" in banner.get_text() and "stored outputs shown" in banner.get_text()
    verified = (out / "01_small.html").read_text(encoding="utf-8")
    assert "quatsym-not-verified" not in verified


def test_small_book_banner_links_to_the_cell_it_names(small_book):
    """The banner's "code cell 2 of 2" is a link to an anchor right before that cell (the figure cell)."""
    page = BeautifulSoup((small_book.parent / "02_stored.html").read_text(encoding="utf-8"), "html.parser")
    link = page.select_one(".quatsym-not-verified a.reference")
    assert link is not None and link.get_text() == "code cell 2 of 2", page.select_one(".quatsym-not-verified")
    target = page.find(id=link["href"].lstrip("#"))
    assert target is not None and link["href"].startswith("#")
    cell = target if "cell" in (target.get("class") or []) else target.find_next("div", class_="cell")
    assert "%matplotlib inline" in cell.get_text()


def test_small_book_folds_solution_and_checks_code(small_book):
    soup = BeautifulSoup((small_book.parent / "01_small.html").read_text(encoding="utf-8"), "html.parser")
    cells = soup.select("div.cell")
    assert len(cells) == 2
    # the Checks cell draws a figure: its fold says so (polish_folds)
    for cell, prompt in zip(cells, (FOLDED_PARTS["solution"][0], FOLD_LABELS["figure"][0]), strict=True):
        fold = cell.select_one("details.hide.above-input")
        assert fold is not None and not fold.has_attr("open")
        assert fold.select_one("summary").get_text(" ", strip=True).startswith(prompt)
        assert fold.select_one("div.cell_input") is not None  # the code is inside the fold
        assert cell.select_one("div.cell_output") is not None  # the output is not
        assert cell.select_one("div.cell_output").find_parent("details") is None


def test_small_book_prev_next_links(small_book):
    soup = BeautifulSoup((small_book.parent / "01_small.html").read_text(encoding="utf-8"), "html.parser")
    assert soup.select_one("a.left-prev")["href"] == "index.html"
    assert soup.select_one("a.right-next")["href"] == "02_stored.html"


def test_sphinx_warnings_fail_the_build_and_keep_the_old_book(small_book, tmp_path):
    out = tmp_path / "book"
    shutil.copytree(small_book.parent, out)
    broken = v4.new_notebook(cells=[v4.new_markdown_cell("# Broken\n```{no-such-directive}\n```")])
    with pytest.raises(BookBuildError, match="no-such-directive"):
        build_book([NotebookReport(tmp_path / "01_broken.ipynb", executed=broken)], out, api=False)
    assert (out / "01_small.html").is_file()



def test_tex_in_string_counts_like_mathjax():
    assert tex_in_string(r"a $x$ b \$5 $$y^2$$ \(z\) \[w\] \begin{align}u\end{align} ${a$b}$ $unclosed") == 6
    assert tex_in_string(r"costs \$3 and \$4") == 0


def test_the_checks_themselves_catch_raw_tex_and_missing_figures(tmp_path):
    dom = (
        '<article><div class="cell_output"><img src="_images/gone.png"></div></article>'
        "<p>$q^2 = -1$ and <mjx-container>ok</mjx-container></p><pre>$ in code is fine</pre>"
    )
    assert typesetting_problems(dom, 1) == ["raw TeX '$' left in the text: '$q^2 = -1$ and '"]
    assert typesetting_problems(dom, 2)[0] == "1 typeset formula(s), expected 2"
    assert figure_problems(dom, tmp_path, 1) == ["figure missing from the book: '_images/gone.png'"]
    assert page_math('<span class="math">\\(a\\)</span><div class="math">\\[b\\]</div><p>\\(c\\)</p>') == 2


@pytest.mark.parametrize("page", ["01_small.html", "02_stored.html"])
def test_small_pages_typeset_math_and_show_figures_offline(chromium, small_book, page, tmp_path):
    path = small_book.parent / page
    html = path.read_text(encoding="utf-8")
    assert page_math(html, "article") == SMALL_MATH_ITEMS
    dom, remote = open_page(chromium, path.as_uri(), tmp_path)
    assert remote == []
    assert typesetting_problems(dom, page_math(html)) == []
    assert figure_problems(html, path.parent, SMALL_FIGURES) == []


def test_control_a_cdn_mathjax_fails_the_checks_offline(chromium, small_book, tmp_path):
    """The checks can fail: the same page with MathJax from a CDN typesets nothing offline,
    and its request off the machine is seen."""
    path = small_book.parent / "01_small.html"
    html = path.read_text(encoding="utf-8")
    cdn = "https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-svg-full.js"
    control = path.with_name("control.html")
    control.write_text(re.sub(r'src="_static/mathjax/tex-svg-full\.js[^"]*"', f'src="{cdn}"', html), encoding="utf-8")
    try:
        dom, remote = open_page(chromium, control.as_uri(), tmp_path)
    finally:
        control.unlink()
    assert remote == [cdn]
    problems = typesetting_problems(dom, page_math(html))
    assert problems[0] == f"0 typeset formula(s), expected {page_math(html)}"
    assert any("raw TeX" in p for p in problems)


# ---------------------------------------------------------------- quatsym verify --book


def test_verify_writes_the_book_in_place_of_the_last_one(small_book, tmp_path, capsys, monkeypatch):
    from quatsym.tools import book, cli

    # verify's own book, without the API page (autodoc of the package, ~5 s): that page is tested on the real book.
    monkeypatch.setattr(book, "build_book", functools.partial(book.build_book, api=False))

    out = tmp_path / "book"
    shutil.copytree(small_book.parent, out)
    nbs = tmp_path / "notebooks"
    nbs.mkdir()
    nbformat.write(execute(v4.new_notebook(cells=[v4.new_markdown_cell("# One\n$x$"), v4.new_code_cell("1 + 1")]),
                           cwd=nbs), nbs / "05_one.ipynb")  # fmt: skip
    assert cli.main(["verify", str(nbs), "--book", str(out)]) == 0
    assert f"book: {out / 'index.html'}" in capsys.readouterr().out
    index = BeautifulSoup((out / "index.html").read_text(encoding="utf-8"), "html.parser")
    assert "1 notebooks, 1 verified in this run" in text_of(index)
    assert (out / "05_one.html").is_file() and not (out / "01_small.html").exists()


def test_verify_fails_with_a_message_when_the_book_cannot_be_built(tmp_path, capsys):
    from quatsym.tools import cli

    nbs = tmp_path / "notebooks"
    nbs.mkdir()
    nbformat.write(execute(v4.new_notebook(cells=[v4.new_code_cell("1 + 1")]), cwd=nbs), nbs / "01_one.ipynb")
    (tmp_path / "book-src").mkdir()
    (tmp_path / "book-src" / "mine.txt").write_text("not the staging folder")
    assert cli.main(["verify", str(nbs), "--book", str(tmp_path / "book")]) == 1
    err = capsys.readouterr().err
    assert "quatsym verify: the book was not built: the staging folder" in err
    assert "is not one this command wrote" in err


def test_polish_folds_sets_up_figures_long_cells_and_removes_nbval_markers():
    figure_out = [v4.new_output("display_data", data={"image/png": "iVBOR"})]
    nb = v4.new_notebook(cells=[
        v4.new_code_cell("import numpy as np"),
        v4.new_markdown_cell("## Answer"),
        v4.new_code_cell("from quatsym import numeric as qn"),  # imports only, in the Answer part
        v4.new_code_cell("answer = 1"),  # an Answer's code stays shown
        v4.new_markdown_cell("## Checks"),
        v4.new_code_cell("plot()", outputs=figure_out),
        v4.new_markdown_cell("## Summary"),
        v4.new_code_cell("# NBVAL_IGNORE_OUTPUT\n" + "x = 1\n" * 20, outputs=figure_out),
        v4.new_code_cell("y = 2\n" * 20),
        v4.new_code_cell("own()", metadata={"tags": ["remove-input"]}),
    ])
    fold_parts(nb)
    assert polish_folds(nb) == [0, 2, 5, 7, 8]
    prompts = {i: nb.cells[i].metadata.get("mystnb", {}).get("code_prompt_show") for i in (0, 2, 3, 5, 7, 8, 9)}
    assert prompts == {0: FOLD_LABELS["setup"][0], 2: FOLD_LABELS["setup"][0], 3: None, 5: FOLD_LABELS["figure"][0],
                       7: FOLD_LABELS["figure"][0], 8: FOLD_LABELS["long"][0], 9: None}
    assert "NBVAL" not in nb.cells[7].source and nb.cells[7].source.startswith("x = 1")
    assert nb.cells[9].metadata["tags"] == ["remove-input"]


@pytest.mark.parametrize(
    "text,table",
    [
        ("PROVEN: p p̄ = 1\nWITNESSED: |q| = 1 at 200 points, max error 1e-15", False),
        ("smooth      circular blend: max 1\nsmooth         slerp chain: 2\nsmooth               SQUAD: 3", True),
        ("a\n" + "-" * 30 + "\nb", True),
        ("one  two\nthree  four", False),  # two aligned lines are not a table yet
    ],
)
def test_is_text_table(text, table):
    assert is_text_table(text) is table


def test_mark_text_tables_tags_only_cells_that_print_a_table():
    nb = v4.new_notebook(cells=[
        v4.new_code_cell("t", outputs=[v4.new_output("stream", name="stdout", text="a   1\nb   2\nc   3\n")]),
        v4.new_code_cell("v", outputs=[v4.new_output("stream", name="stdout", text="PROVEN: x = x\n")]),
        v4.new_code_cell("r", outputs=[v4.new_output("execute_result", data={"text/plain": "k  1\nl  2\nm  3"})]),
    ])
    assert mark_text_tables(nb) == [0, 2]
    assert mark_text_tables(nb) == [0, 2] and nb.cells[0].metadata["tags"] == [TEXT_TABLE_TAG]  # once


@pytest.mark.parametrize(
    "title,plain",
    [
        (r"02 — Problem 2: $-\log(pq^{-1}) = \log(qp^{-1})$", "02 — Problem 2: −log(pq⁻¹) = log(qp⁻¹)"),
        (r"03 — Problem 3: logarithms of \(pq\) and \(qp\)", "03 — Problem 3: logarithms of pq and qp"),
        (r"$\theta_{1} \ne \pi$", "θ₁ ≠ π"),
        ("plain", "plain"),
    ],
)
def test_plain_title(title, plain):
    assert plain_title(title) == plain
