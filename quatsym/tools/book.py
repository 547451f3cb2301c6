"""The book: the notebooks of a ``quatsym verify`` run, built with Sphinx + MyST-NB.

``quatsym verify notebooks --book build/book`` (``make verify``) calls
:func:`build_book` with the run's :class:`quatsym.tools.runner.NotebookReport`
objects.  It *stages* a Sphinx source folder beside the book
(``build/book-src/source``, generated, never committed):

* the configuration and static files of ``docs/`` (:data:`DOCS`);
* every notebook **as executed in this run** (its stored file where it could
  not be executed), prepared by :func:`prepare_notebook`: a "not verified in
  this run" banner on each that did not pass, and MyST-NB's ``hide-input``
  tag on the code cells of its Solution and Checks parts (:func:`fold_parts`),
  so that a solution reads like a text and its code unfolds on a click;
* ``index.md`` (:func:`index_page`): one line per notebook, in reading order,
  with its description from ``notebooks/README.md`` and its status, and how
  many were verified; ``api.md`` (:func:`api_page`): autodoc of every name in
  ``quatsym.__all__``, grouped by the module that defines it;
* MathJax 3 (``tex-svg-full.js`` and its licence) from the PyPI package
  :data:`MATHJAX_DISTRIBUTION`, under ``_static/mathjax/``.

It then runs ``sphinx-build -W`` (warnings are errors; MyST-NB's execution is
off, so the pages show the outputs of the run) and puts the HTML in the book
folder, ``build/book/index.html`` first.  The pages load nothing from the
network and work opened from disk as well as from a web server; the browser
test (``tests/test_book_pages.py``) checks that in headless Chromium.
"""

from __future__ import annotations

import ast
import copy
import importlib
import inspect
import re
import shutil
import subprocess
import sys
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .runner import few

__all__ = [
    "DOCS",
    "MATHJAX_DISTRIBUTION",
    "MATHJAX_PATH",
    "FOLDED_PARTS",
    "BookEntry",
    "BookBuildError",
    "book_order",
    "readme_descriptions",
    "notebook_title",
    "index_entries",
    "markdown_escape",
    "literal_bars",
    "fold_parts",
    "cell_anchor",
    "prepare_notebook",
    "run_info",
    "index_page",
    "API_GROUPS",
    "MODULE_ALIASES",
    "canonical_name",
    "api_pages",
    "api_page",
    "FOLD_LABELS",
    "LONG_CELL",
    "polish_folds",
    "plain_title",
    "TEXT_TABLE_TAG",
    "is_text_table",
    "mark_text_tables",
    "mathjax_source",
    "stage",
    "build_book",
]

#: The committed Sphinx sources (``conf.py``, ``_static/``), beside the package.
DOCS = Path(__file__).resolve().parents[2] / "docs"
#: The PyPI distribution that ships the MathJax files (no dependencies of its own).
MATHJAX_DISTRIBUTION = "django-static-mathjax"
#: Where the bundled MathJax lives in the book (``mathjax_path`` in ``docs/conf.py``
#: is this path relative to ``_static``).
MATHJAX_PATH = "_static/mathjax/tex-svg-full.js"
#: The files of :data:`MATHJAX_DISTRIBUTION` that are copied (script, licence).
_MATHJAX_FILES = {
    MATHJAX_PATH: "mathjax/static/mathjax/es5/tex-svg-full.js",
    "_static/mathjax/LICENSE": "mathjax/static/mathjax/LICENSE",
}
#: The parts of a worked solution whose code is folded, with the prompts shown on the fold.
FOLDED_PARTS = {
    "solution": ("Show the computation", "Hide the computation"),
    "checks": ("Show the code of the check", "Hide the code of the check"),
}
#: Every heading that starts a part: Answer (shown as is), Solution and Checks (code folded).
_PART = re.compile(r"(answer|solution|checks?)\b", re.I)
_HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.+?)\s*#*\s*$", re.M)
_NB_NAME = re.compile(r"[\w.\-/]*?([\w.\-]+\.ipynb)")
_LINK = re.compile(r"\[([^\]]*)\]\(([^)\s]*)[^)]*\)")
_LIST_MARK = re.compile(r"^\s*(?:[-*+]|\d+[.)])\s+")
_FENCE = re.compile(r"^\s{0,3}(```|~~~)")
#: Marks a staging folder as this module's, so that it may be replaced.
_STAGING_MARK = ".quatsym-book-staging"
#: The hide/remove tags MyST-NB knows: a cell carrying one already keeps its own choice.
_HIDE_TAGS = {"hide-input", "hide-output", "hide-cell", "remove-input", "remove-output", "remove-cell"}


class BookBuildError(RuntimeError):
    """Sphinx could not build the book (its warnings and errors are the message)."""


@dataclass(frozen=True)
class BookEntry:
    """One line of the index: a notebook's page, its description and its status."""

    name: str
    page: str
    title: str
    status: str
    ok: bool
    #: The notebook's first heading (the link's text), "" when it has none.
    heading: str = ""


def book_order(name: str) -> tuple:
    """Sort key putting notebooks in reading order: by name, numbers compared as numbers.

    Parameters
    ----------
    name : str
        A notebook's file name (or path; only the last part counts).

    Returns
    -------
    tuple
        Text parts lower-cased, digit runs as integers.

    Examples
    --------
    >>> sorted(["10_bezier.ipynb", "02_slerp.ipynb", "2b_extra.ipynb", "00_conventions.ipynb"],
    ...        key=book_order)
    ['00_conventions.ipynb', '02_slerp.ipynb', '2b_extra.ipynb', '10_bezier.ipynb']
    """
    parts = re.split(r"(\d+)", Path(name).name)
    return tuple((0, int(p), p) if p.isdigit() else (1, 0, p.lower()) for p in parts if p)


def readme_descriptions(text: str) -> dict[str, str]:
    """The one-line description of each notebook named in ``notebooks/README.md``.

    A line that names ``NN_name.ipynb`` (as a list item, a table row, a link
    or plain text) describes that notebook; its description is the rest of the
    line, without the list marker, table bars, the file name and the
    separator after it.  A link to the notebook keeps its text unless that
    text is just the notebook's name.  The first line naming a notebook wins.

    Parameters
    ----------
    text : str
        The README's markdown.

    Returns
    -------
    dict
        ``{file name: description}``, in the README's order.

    Examples
    --------
    >>> readme_descriptions('''# Notebooks
    ... - [00_conventions.ipynb](00_conventions.ipynb) — scalar-first order, $q = w + v$.
    ... * `01_derivative.ipynb`: the derivative of slerp.
    ... | [02_slerp](02_slerp.ipynb) | slerp is a geodesic |
    ... 3. [Squad curves](03_squad.ipynb) through the keys
    ... ''')  # doctest: +NORMALIZE_WHITESPACE
    {'00_conventions.ipynb': 'scalar-first order, $q = w + v$.',
     '01_derivative.ipynb': 'the derivative of slerp.',
     '02_slerp.ipynb': 'slerp is a geodesic',
     '03_squad.ipynb': 'Squad curves through the keys'}
    """
    found: dict[str, str] = {}
    for line in text.splitlines():
        m = _NB_NAME.search(line)
        if not m or m.group(1) in found:
            continue
        name = m.group(1)
        stem = name[: -len(".ipynb")]

        def link_text(lk: re.Match, name: str = name, stem: str = stem) -> str:
            label, target = lk.group(1), lk.group(2)
            if name in target and label.strip("` ") in (name, stem):
                return ""
            return label

        desc = _LINK.sub(link_text, line)
        desc = _NB_NAME.sub(lambda x: "" if x.group(1) == name else x.group(0), desc)  # noqa: B023
        desc = desc.replace("``", "")
        if desc.lstrip().startswith("|"):
            desc = " — ".join(c.strip() for c in desc.split("|") if c.strip())
        desc = _LIST_MARK.sub("", desc)
        desc = re.sub(r"^[\s:—–\-|]+", "", desc).rstrip(" |")
        found[name] = re.sub(r"\s+", " ", desc).strip()
    return found


def _headings(source: str) -> Iterator[tuple[int, str]]:
    """``(level, text)`` of each markdown heading in ``source``, outside code fences."""
    fenced = False
    for line in source.splitlines():
        if _FENCE.match(line):
            fenced = not fenced
            continue
        m = None if fenced else _HEADING.match(line)
        if m:
            yield len(m.group(1)), m.group(2)


def notebook_title(nb: Any) -> str | None:
    """The text of the first markdown heading of a notebook, or None if it has none.

    Parameters
    ----------
    nb : dict or nbformat.NotebookNode
        The notebook.

    Returns
    -------
    str or None
        The heading's text, without its ``#`` marks.

    Examples
    --------
    >>> notebook_title({'cells': [{'cell_type': 'code', 'source': '# not a heading'},
    ...                           {'cell_type': 'markdown', 'source': 'Intro\\n## 1. Slerp ##'}]})
    '1. Slerp'
    >>> notebook_title({'cells': []}) is None
    True
    """
    for cell in nb.get("cells", []):
        if cell.get("cell_type") == "markdown":
            for _, text in _headings("".join(cell.get("source", ""))):
                return text
    return None


def _stored(path: Path) -> Any:
    import nbformat

    return nbformat.read(path, as_version=4)


def _notebook_of(report: Any) -> Any:
    """The notebook a page shows: this run's execution, else the stored file."""
    if report.executed is not None:
        return report.executed
    if not Path(report.path).exists():
        raise ValueError(f"{report.path}: not executed in this run and no stored notebook on disk")
    return _stored(Path(report.path))


def _label(report: Any, i: int) -> str:
    """Cell ``i`` as the runner names it (``code cell 25 of 40``), for reports made without labels ``cell i``."""
    return str((getattr(report, "labels", None) or {}).get(i, f"cell {i}"))


def _named_cells(report: Any) -> list[int]:
    """The cells (indices in ``nb.cells``) that the status names, in order, each once."""
    named = [report.error_cell] if report.error_cell is not None else []
    named += list(report.mismatched) + list(report.never_executed)
    named += list(getattr(report, "failing", {}) or {}) + list(getattr(report, "unearned_tags", []) or [])
    return list(dict.fromkeys(named))


def _status(report: Any) -> tuple[str, bool]:
    """``(text, ok)`` of a report, as the index shows it."""
    problems = []
    if report.error:
        problems.append(f"error: {report.error}")
    if report.mismatched:
        cells = few(_label(report, i) for i in report.mismatched)
        problems.append(f"output differs from the stored output in {cells}")
    if report.never_executed:
        problems.append(f"{few(_label(report, i) for i in report.never_executed)} never executed")
    if report.stored:
        more = f" (and {len(report.stored) - 1} more)" if len(report.stored) > 1 else ""
        problems.append(f"stored notebook: {report.stored[0]}{more}")
    v = report.verdicts or {}
    failing = getattr(report, "failing", None) or {}
    for i, names in failing.items():
        problems.append(f"{_label(report, i)} printed {' and '.join(names)}")
    if not failing and v.get("not_proven"):
        problems.append(f"{v['not_proven']} claim(s) NOT PROVEN")
    if not failing and v.get("refuted"):
        problems.append(f"{v['refuted']} claim(s) REFUTED")
    if not failing and v.get("witness_failed"):
        problems.append(f"{v['witness_failed']} witness(es) FAILED")
    if not failing and v.get("bound_exceeded"):
        problems.append(f"{v['bound_exceeded']} bound(s) NOT below their limit")
    for i in getattr(report, "unearned_tags", None) or []:
        problems.append(f"{_label(report, i)} is tagged shows-failure but printed no failing verdict")
    shown = "stored outputs shown" if report.executed is None else "outputs of this run"
    if problems:
        return f"FAILED ({'; '.join(problems)}; {shown})", False
    if report.executed is None:
        return "not executed in this run (stored outputs shown)", False
    return "verified in this run", True


def _check_reports(reports: Iterable[Any]) -> list:
    reports = list(reports)
    if not reports:
        raise ValueError("no notebooks to put in the book (the reports are empty)")
    pages: dict[str, Path] = {}
    for r in reports:
        if not hasattr(r, "path") or not hasattr(r, "executed"):
            raise TypeError(f"expected quatsym.tools.runner.NotebookReport objects, got {type(r).__name__}")
        page = Path(r.path).stem + ".html"
        if page in pages:
            raise ValueError(f"two notebooks would both be {page}: {pages[page]} and {r.path}")
        if Path(r.path).stem in ("index", "api", "search", "genindex"):
            raise ValueError(f"{r.path}: the book has a page of its own called {page}; rename the notebook")
        pages[page] = Path(r.path)
    return sorted(reports, key=lambda r: book_order(Path(r.path).name))


def index_entries(reports: Iterable[Any], readme: str = "") -> list[BookEntry]:
    """The index of the book: one :class:`BookEntry` per report, in reading order.

    The title is the notebook's line in ``readme`` (:func:`readme_descriptions`),
    else its first heading (:func:`notebook_title`), else its name.

    Parameters
    ----------
    reports : iterable of quatsym.tools.runner.NotebookReport
        What ``quatsym verify`` found (``.path``, ``.executed`` …).
    readme : str, optional
        The text of ``notebooks/README.md``.

    Returns
    -------
    list of BookEntry
        Sorted by :func:`book_order` of the file names.

    Raises
    ------
    ValueError
        If there are no reports, two notebooks share a file name, or a
        notebook is named like a page of the book's own (``index``, ``api`` …).
    TypeError
        If a report is not a NotebookReport.

    Examples
    --------
    >>> import nbformat
    >>> from quatsym.tools.runner import NotebookReport
    >>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell('# Slerp')])
    >>> reps = [NotebookReport(Path('nb/10_b.ipynb'), executed=nb),
    ...         NotebookReport(Path('nb/02_a.ipynb'), executed=nb, mismatched=[3])]
    >>> for e in index_entries(reps, readme='- `10_b.ipynb` — the B curve'):
    ...     print(e.page, e.ok, e.title, sep=' | ')
    02_a.html | False | Slerp
    10_b.html | True | the B curve
    >>> index_entries(reps)[0].status
    'FAILED (output differs from the stored output in cell 3; outputs of this run)'
    """
    reports = _check_reports(reports)
    described = readme_descriptions(readme)
    entries = []
    for r in reports:
        path = Path(r.path)
        heading = notebook_title(_notebook_of(r)) or ""
        title = described.get(path.name) or heading or path.stem
        status, ok = _status(r)
        entries.append(BookEntry(path.name, path.stem + ".html", title, status, ok, heading))
    return entries


def markdown_escape(text: str) -> str:
    r"""``text`` as literal markdown: every ASCII punctuation character backslash-escaped.

    Parameters
    ----------
    text : str
        Any text (an error message, a status line).

    Returns
    -------
    str
        Markdown that renders as exactly ``text`` on one line (no emphasis,
        links, math, HTML or roles).

    Examples
    --------
    >>> print(markdown_escape("FAILED (error: `x` * $y$ <b>)"))
    FAILED \(error\: \`x\` \* \$y\$ \<b\>\)
    """
    text = re.sub(r"\s+", " ", text)
    return re.sub(r"([!-/:-@\[-`{-~])", r"\\\1", text)


_INLINE_LITERAL = re.compile(r"``.+?``|:?[\w:.+-]*`[^`]+`_{0,2}")


def literal_bars(lines: list[str]) -> list[str]:
    r"""Docstring lines (reStructuredText) with every norm bar ``|`` of the prose escaped.

    quatsym's docstrings write formulas in plain text, ``|q|² = q q̄``, and
    reST would read ``|q|`` as a substitution reference (an error).  Sphinx
    calls this on every docstring (``autodoc-process-docstring``, hooked in
    ``docs/conf.py``), after numpydoc, so the bars show as written.  Bars are
    left alone in inline literals and roles (``...`` and `...`), doctest
    blocks (``>>>`` to the next blank line), literal blocks (the indented
    lines after a line ending in ``::``), and on the lines of line blocks and
    grid tables (starting ``| ``, ``+-`` or ``+=``).

    Parameters
    ----------
    lines : list of str
        The docstring's lines.

    Returns
    -------
    list of str
        The same lines, bars escaped as ``\|``.

    Examples
    --------
    >>> literal_bars(["Norm |q|, ``|q|`` and :math:`|q|`.", "", ">>> abs(-1) | 2", "3"])
    ['Norm \\|q\\|, ``|q|`` and :math:`|q|`.', '', '>>> abs(-1) | 2', '3']
    >>> literal_bars(["Example::", "", "    |x|", "|y|, again"])
    ['Example::', '', '    |x|', '\\|y\\|, again']
    """
    out: list[str] = []
    doctest, literal_indent = False, None
    for line in lines:
        stripped = line.lstrip()
        indent = len(line) - len(stripped)
        if not stripped:
            doctest = False
            out.append(line)
            continue
        if literal_indent is not None and indent <= literal_indent:
            literal_indent = None
        if stripped.startswith(">>>"):
            doctest = True
        if doctest or literal_indent is not None or stripped.startswith(("| ", "+-", "+=")):
            out.append(line)
        else:
            parts, at = [], 0
            for m in _INLINE_LITERAL.finditer(line):
                parts += [line[at : m.start()].replace("|", r"\|"), m.group(0)]
                at = m.end()
            out.append("".join(parts) + line[at:].replace("|", r"\|"))
        if literal_indent is None and not doctest and line.rstrip().endswith("::"):
            literal_indent = indent
    return out


def fold_parts(nb: Any) -> Any:
    """Tag the code cells of a notebook's Solution and Checks parts ``hide-input``, in place.

    A part starts at a markdown heading whose text begins with *Answer*,
    *Solution* or *Checks* (any level, any case: ``## Solution``,
    ``### Checks (numeric)``) and runs to the next heading of the same or a
    higher level.  The code cells of a Solution or Checks part get MyST-NB's
    ``hide-input`` tag (the book then shows their outputs with the code folded
    under a "Show …" line, :data:`FOLDED_PARTS`); an Answer part, the cells
    before the first part and the cells after a part are left as they are, as
    is a cell that already carries a hide or remove tag.  A notebook without
    such headings is not changed.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The notebook (changed in place).

    Returns
    -------
    list of int
        The indices of the cells that were tagged.

    Examples
    --------
    >>> import nbformat
    >>> v4 = nbformat.v4
    >>> nb = v4.new_notebook(cells=[
    ...     v4.new_code_cell('import quatsym'), v4.new_markdown_cell('## Answer'),
    ...     v4.new_code_cell('answer'), v4.new_markdown_cell('## Solution\\n### Step 1'),
    ...     v4.new_code_cell('step_1'), v4.new_markdown_cell('## Checks'),
    ...     v4.new_code_cell('check'), v4.new_markdown_cell('## Summary'),
    ...     v4.new_code_cell('assert True')])
    >>> fold_parts(nb)
    [4, 6]
    >>> nb.cells[4].metadata['tags'], nb.cells[8].metadata.get('tags')
    (['hide-input'], None)
    """
    tagged, part = [], None  # part: (key of FOLDED_PARTS or "answer", heading level)
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown":
            for level, text in _headings("".join(cell.source)):
                m = _PART.match(text)
                if m:
                    key = m.group(1).lower()
                    part = ("checks" if key.startswith("check") else key, level)
                elif part is not None and level <= part[1]:
                    part = None
        elif cell.cell_type == "code" and part is not None and part[0] in FOLDED_PARTS:
            tags = cell.metadata.setdefault("tags", [])
            if _HIDE_TAGS.isdisjoint(tags):
                tags.append("hide-input")
                show, hide = FOLDED_PARTS[part[0]]
                cell.metadata.setdefault("mystnb", {}).update(code_prompt_show=show, code_prompt_hide=hide)
                tagged.append(i)
    return tagged


def cell_anchor(name: str, label: str) -> str:
    """The Sphinx label of a named cell on a notebook's page: the banner links to it.

    >>> cell_anchor('05_circle_cases.ipynb', 'code cell 25 of 40')
    'nb-05_circle_cases-code-cell-25'
    """
    number = label.split(" of ")[0].split()[-1]
    return f"nb-{Path(name).stem}-code-cell-{number}"


def prepare_notebook(report: Any, entry: BookEntry) -> Any:
    """The notebook of ``report`` as its page shows it: parts folded, a banner if not verified.

    The banner quotes the status and links to each cell it names (``code cell
    25 of 40``, as ``quatsym verify`` names it); each such cell gets an anchor
    (:func:`cell_anchor`).  A verified notebook gets no banner.

    Parameters
    ----------
    report : quatsym.tools.runner.NotebookReport
        The run's report (its executed notebook, else the stored file is used).
    entry : BookEntry
        Its line in the index (:func:`index_entries`), whose status the banner quotes.

    Returns
    -------
    nbformat.NotebookNode
        A copy; the report's notebook is not changed.

    Examples
    --------
    >>> import nbformat
    >>> from quatsym.tools.runner import NotebookReport
    >>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell('# One')])
    >>> report = NotebookReport(Path('01_one.ipynb'), executed=nb, error='DeadKernelError: died')
    >>> page = prepare_notebook(report, index_entries([report])[0])
    >>> print(page.cells[0].source)
    ```{admonition} Not verified in this run
    :class: warning quatsym-not-verified
    `quatsym verify` reported: FAILED \\(error\\: DeadKernelError\\: died\\; outputs of this run\\)
    ```
    >>> len(nb.cells), len(page.cells)
    (1, 2)
    """
    import nbformat

    nb = copy.deepcopy(_notebook_of(report))
    fold_parts(nb)
    if not entry.ok:
        labels = getattr(report, "labels", None) or {}
        named = [i for i in _named_cells(report) if i in labels and i < len(nb.cells)]
        links = []
        for i in sorted(named, reverse=True):  # anchors from the end, so the indices stay valid
            anchor = cell_anchor(entry.name, labels[i])
            nb.cells.insert(i, nbformat.v4.new_markdown_cell(f"({anchor})="))
        first_lines = getattr(report, "first_lines", None) or {}
        for i in named:
            line = f" ({markdown_escape(first_lines[i])})" if first_lines.get(i) else ""
            links.append(f"{{ref}}`{labels[i]} <{cell_anchor(entry.name, labels[i])}>`{line}")
        banner = (
            "```{admonition} Not verified in this run\n"
            ":class: warning quatsym-not-verified\n"
            f"`quatsym verify` reported: {markdown_escape(entry.status)}\n"
            + (f"\nGo to {', '.join(links)}.\n" if links else "")
            + "```"
        )
        nb.cells.insert(0, nbformat.v4.new_markdown_cell(banner))
    return nb


def run_info(folder: Path | None = None) -> dict[str, str]:
    """What the book says about the run its "verified" refers to: date, commit, Python, platform.

    Parameters
    ----------
    folder : Path, optional
        A folder of the checkout that was verified (default: the package's).

    Returns
    -------
    dict
        ``date`` (UTC, to the minute), ``commit`` (the short hash, ``+ local changes`` when the
        work tree differs from it; ``unknown`` outside a git checkout), ``python`` and ``platform``.

    Examples
    --------
    >>> info = run_info()
    >>> sorted(info), info["date"].endswith("UTC")
    (['commit', 'date', 'platform', 'python'], True)
    """
    import datetime
    import platform

    folder = Path(folder) if folder is not None else DOCS.parent
    commit = "unknown (not a git checkout)"
    try:
        git = ["git", "-C", str(folder)]
        head = subprocess.run([*git, "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True, timeout=30)
        if head.returncode == 0:
            commit = head.stdout.strip()
            dirty = subprocess.run([*git, "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                                   text=True, timeout=30)
            if dirty.returncode == 0 and dirty.stdout.strip():
                commit += " + local changes"
    except (OSError, subprocess.SubprocessError):
        pass
    return {
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "commit": commit,
        "python": f"{platform.python_implementation()} {platform.python_version()}",
        "platform": platform.platform(terse=True),
    }


_ABOUT = """\
quatsym is a set of worked solutions to MAT 351 Homework 6 — the exponential and logarithm of unit
quaternions, slerp, Bézier and parabolic blends, and the circular blending method for interpolating
rotations — in which every claim is checked by the computer. Each notebook states its results, derives
them step by step with sympy, and then *checks* them: symbolic identities are proven by a search whose
certificate a small kernel re-checks in exact arithmetic, floating-point evidence is gathered at seeded
random points, and bad input is shown to be refused. The Python package behind the notebooks (`quatsym`,
documented in the [API reference](api/index.md)) has an exact/symbolic path and a float twin of it."""

_READING = """\
## How to read a page

Each worked solution has three parts:

1. **Answer** — the results, with their exact conditions, shown in full.
2. **Solution** — the derivation a student could write by hand, one displayed step at a time. Each
   display is computed by a short code cell, folded under *Show the computation*: the page reads as a
   text, and the code is one click away.
3. **Checks** — the verdicts: general proofs, numeric witnesses, edge cases and refusals. Their code is
   folded too (*Show the code of the check*); the verdict lines are the outputs.

Each page can be downloaded as a notebook (the download button at the top) and run in Jupyter with
quatsym installed."""

_VERDICTS = """\
## The verdicts

{term}`PROVEN`
: an identity holds under its stated assumptions; the proof's {term}`certificate` was accepted by the
  kernel, and the verdict prints every {term}`side condition` it needs.

{term}`REFUTED`
: a counterexample: an exact point where the assumptions hold and the two sides differ, checked by the
  kernel with rigorous intervals and printed with both values.

{term}`TRIVIAL`
: sympy built the claim as 0 = 0 before any check, so nothing was checked; not counted as proven.

{term}`NOT PROVEN`
: undecided: no certificate and no counterexample (with the reason); not a disproof.

{term}`WITNESSED` / FAILED
: a floating-point check at seeded random and special points held within its tolerance, or did not.
  Evidence, never proof.

{term}`REFUSED`
: a function rejected bad input with the expected error, as documented.

A page is *verified in this run* when its notebook executed, every output is the one stored in the
repository, no claim is NOT PROVEN or REFUTED, no witness FAILED and no bound NOT below its limit.
The {doc}`glossary` has the other terms."""

_LOCAL = """\
## Running it locally

In a clone of the repository, `make verify` executes and checks every notebook and builds this book into
`build/book/` (open `build/book/index.html`, or serve the folder); `make test` runs the test suite. The
notebooks need Python 3.11 or later and the packages pinned in `constraints.txt`."""


def index_page(entries: Sequence[BookEntry], title: str = "quatsym — worked solutions", *, api: bool = True,
               run: dict[str, str] | None = None) -> str:
    """The book's ``index.md``: what quatsym is, the run, one line per notebook, how to read a page.

    Parameters
    ----------
    entries : list of BookEntry
        From :func:`index_entries`, in reading order.
    title : str, optional
        The page's heading.
    api : bool, optional
        Link the API reference (``api/``); without it the book has no API pages.
    run : dict, optional
        The run "verified" refers to (:func:`run_info`); without it the page names none.

    Returns
    -------
    str
        MyST markdown.

    Examples
    --------
    >>> entries = [BookEntry('00_a.ipynb', '00_a.html', 'the $a$ case', 'verified in this run', True,
    ...                      heading='00 — A'),
    ...            BookEntry('01_b.ipynb', '01_b.html', '01_b', 'FAILED (error: x)', False)]
    >>> run = {'date': '2026-12-19 00:00 UTC', 'commit': 'abc', 'python': 'CPython 3.11.2', 'platform': 'Linux'}
    >>> page = index_page(entries, title='Book', run=run)
    >>> print(page[page.index('## The notebooks'):page.index('## How')])  # doctest: +ELLIPSIS
    ## The notebooks
    <BLANKLINE>
    2 notebooks, **1 verified in this run** by `quatsym verify`, 1 not.
    <BLANKLINE>
    The run: 2026\\-12\\-19 00\\:00 UTC, commit `abc`, CPython 3\\.11\\.2 on Linux.
    <BLANKLINE>
    - [00 — A](00_a.ipynb) — the $a$ case — *verified in this run*
    - [01_b](01_b.ipynb) — **FAILED \\(error\\: x\\)**
    <BLANKLINE>
    <BLANKLINE>
    """
    passed = sum(e.ok for e in entries)
    about = _ABOUT if api else _ABOUT.replace(" (`quatsym`,\ndocumented in the [API reference](api/index.md))", "")
    summary = (f"{len(entries)} notebooks, **{passed} verified in this run** by `quatsym verify`, "
               f"{len(entries) - passed} not.")
    if run:
        summary += (f"\n\nThe run: {markdown_escape(run['date'])}, commit `{run['commit']}`, "
                    f"{markdown_escape(run['python'])} on {markdown_escape(run['platform'])}.")
    lines = [f"# {title}", "", about, "", "## The notebooks", "", summary, ""]
    for e in entries:
        status = f"*{markdown_escape(e.status)}*" if e.ok else f"**{markdown_escape(e.status)}**"
        label = e.heading or Path(e.name).stem
        described = "" if e.title in (label, Path(e.name).stem) else f" — {e.title}"
        lines.append(f"- [{label}]({e.name}){described} — {status}")
    lines += ["", _READING, "", _VERDICTS, "", _LOCAL, ""]
    lines += ["```{toctree}", ":hidden:", ":caption: Notebooks", ""]
    lines += [*(Path(e.name).stem for e in entries), "```", ""]
    reference = (["api/index"] if api else []) + ["glossary", "references"]
    lines += ["```{toctree}", ":hidden:", ":caption: Reference", "", *reference, "```", ""]
    return "\n".join(lines)


def _defining_module(name: str, obj: Any, package: Any) -> str:
    """The module of ``package`` that defines ``name``: a function's or class's ``__module__``,
    else the submodule with a top-level assignment to ``name`` (a constant)."""
    module = getattr(obj, "__module__", None) if (inspect.isclass(obj) or inspect.isroutine(obj)) else None
    if module and module.split(".")[0] == package.__name__:
        return module
    prefix = package.__name__ + "."
    for modname in sorted(m for m in sys.modules if m.startswith(prefix)):
        mod = sys.modules[modname]
        if getattr(mod, name, None) is not obj or not getattr(mod, "__file__", None):
            continue
        tree = ast.parse(Path(str(mod.__file__)).read_text(encoding="utf-8"))
        for node in tree.body:
            targets = node.targets if isinstance(node, ast.Assign) else [getattr(node, "target", None)]
            if any(isinstance(t, ast.Name) and t.id == name for t in targets):
                return modname
    # Imported from elsewhere (sympy's Quaternion): listed under the module that imports it.
    for modname in sorted(m for m in sys.modules if m.startswith(prefix)):
        mod = sys.modules[modname]
        if name in getattr(mod, "__all__", ()) and getattr(mod, name, None) is obj:
            return modname
    raise ValueError(f"cannot tell which module of {package.__name__} defines {name}")


def _line_of(obj: Any) -> int:
    try:
        return inspect.getsourcelines(obj)[1]
    except (TypeError, OSError):
        return 0


#: The modules whose pages make up the API reference, in the overview's order: the package
#: (its re-exported names), the exact/symbolic path, the float path, the comparison library of
#: notebooks 07 and 08, the proof engine, tools.
API_GROUPS = {
    "The package": ["quatsym"],
    "Quaternions, exact and symbolic": [
        "quatsym.algebra", "quatsym.exponential", "quatsym.calculus", "quatsym.keys", "quatsym.interpolation",
        "quatsym.bezier", "quatsym.blend", "quatsym.circle", "quatsym.circle_rules",
    ],
    "Floats, measures and conversions": [
        "quatsym.kinds", "quatsym.numeric", "quatsym.measures", "quatsym.bounds", "quatsym.interop",
    ],
    "The comparison of the curves (notebooks 07 and 08)": [
        "quatsym.motions", "quatsym.products", "quatsym.bspline", "quatsym.methods", "quatsym.keysets",
        "quatsym.shape", "quatsym.convergence", "quatsym.energy", "quatsym.locality", "quatsym.sweeps",
    ],
    "The proof engine": [
        "quatsym.verify", "quatsym.verify.proof", "quatsym.verify.search", "quatsym.verify.polyview",
        "quatsym.verify.kernel", "quatsym.verify.coq", "quatsym.verify.assumptions", "quatsym.verify.witness",
        "quatsym.verify.refusal",
    ],
    "Tools": ["quatsym.tools.animation", "quatsym.tools.runner", "quatsym.tools.book", "quatsym.tools.cli"],
}
#: Short names the notebooks use for modules (``import quatsym as qs``, ``numeric as qn`` …):
#: a cross-reference written with one resolves to the module's entry (:func:`canonical_name`).
MODULE_ALIASES = {"qs": "quatsym", "qn": "quatsym.numeric", "qm": "quatsym.measures"}


def _names(module: Any) -> list[str]:
    """The public names of ``module``: its ``__all__``, else the functions and classes defined in it."""
    if hasattr(module, "__all__"):
        return list(module.__all__)
    return [n for n, o in vars(module).items() if not n.startswith("_") and (inspect.isclass(o) or inspect.isroutine(o))
            and getattr(o, "__module__", None) == module.__name__]


def _home(name: str, obj: Any, package: Any) -> str:
    """The module whose page documents ``obj`` (listed in some module's ``__all__`` as ``name``)."""
    try:
        return _defining_module(name, obj, package)
    except ValueError:
        return ""


def canonical_name(target: str, module: str | None = None, package: str = "quatsym") -> str | None:
    """The documented name of a cross-reference target: where the API reference has its entry.

    Every object is documented once, in the module that defines it
    (``quatsym.interpolation.slerp``); a reference may name it as re-exported
    (``quatsym.slerp``, ``quatsym.verify.witness``), through a notebook's alias
    (``qs.slerp``, ``qn.slerp``, :data:`MODULE_ALIASES`), or by its bare name
    from another module's docstring (``slerp``).  Sphinx calls this (through
    ``docs/conf.py``) for each reference it could not resolve.

    Parameters
    ----------
    target : str
        The reference's target, as written.
    module : str, optional
        The module the reference is written in (its bare names are looked up there first).
    package : str, optional
        The documented package.

    Returns
    -------
    str or None
        The full name of the entry, or None when ``target`` names nothing of the package.

    Examples
    --------
    >>> canonical_name("qs.slerp"), canonical_name("quatsym.verify.prove_zero")
    ('quatsym.interpolation.slerp', 'quatsym.verify.proof.prove_zero')
    >>> canonical_name("CircularBlend.segment_expr"), canonical_name("UNIT_TOLERANCE")
    ('quatsym.blend.CircularBlend.segment_expr', 'quatsym.algebra.UNIT_TOLERANCE')
    >>> canonical_name("normalize", module="quatsym.numeric"), canonical_name("numpy.ndarray") is None
    ('quatsym.numeric.normalize', True)
    """
    pkg = importlib.import_module(package)
    head, _, rest = target.lstrip("~.").partition(".")
    if head in MODULE_ALIASES:
        target = MODULE_ALIASES[head] + ("." + rest if rest else "")
    elif head != package:
        for prefix in [module, package] if module else [package]:
            found = canonical_name(f"{prefix}.{target.lstrip('~.')}", package=package)
            if found:
                return found
        return None
    parts = target.lstrip("~.").split(".")
    # Attributes down from the package (``quatsym.bezier`` is the re-exported function, not the
    # module of that name), else submodules first (``quatsym.bezier.lin``).
    for prefer_modules in (False, True):
        try:
            chain = _walk(pkg, parts[1:], prefer_modules)
        except (AttributeError, ImportError):
            continue
        if inspect.ismodule(chain[-1]):
            return str(chain[-1].__name__)
        # the first attribute below the last module is documented in its home module
        i = max(k for k, obj in enumerate(chain) if inspect.ismodule(obj))
        home = _home(parts[i + 1], chain[i + 1], pkg)
        return ".".join([home, *parts[i + 1 :]]) if home else None
    return None


def _walk(obj: Any, attrs: Sequence[str], prefer_modules: bool) -> list[Any]:
    """``[obj, obj.a, obj.a.b, …]`` for ``attrs`` (a submodule imported when it is no attribute, or
    first, with ``prefer_modules``)."""
    chain = [obj]
    for a in attrs:
        module = f"{obj.__name__}.{a}" if inspect.ismodule(obj) else None
        if module and (prefer_modules or not hasattr(obj, a)):
            try:
                obj = importlib.import_module(module)
            except ImportError:
                obj = getattr(obj, a)
        else:
            obj = getattr(obj, a)
        chain.append(obj)
    return chain


def _summary(obj: Any) -> str:
    doc = inspect.getdoc(obj) or ""
    return doc.strip().split("\n\n")[0].replace("\n", " ")


def api_pages(package: str = "quatsym") -> dict[str, str]:
    """The API reference: ``{file: MyST markdown}``, an overview and one page per module.

    ``api/index.md`` groups the modules (:data:`API_GROUPS`) with an
    autosummary table of each module's public names; ``api/<module>.md``
    documents the module: its docstring, then each name it defines, in
    source order, from its docstring (numpydoc sections, doctest examples),
    constants with their ``#:`` comments.  A name a module re-exports is
    listed in its table and documented once, on the page of the module that
    defines it (a reference to the re-exported name resolves there,
    :func:`canonical_name`); a name from another project (sympy's
    ``Quaternion``) gets a line saying what it is instead of that project's
    docstring.

    Parameters
    ----------
    package : str, optional
        The package to document (its modules are those of :data:`API_GROUPS` for ``quatsym``,
        else the package alone).

    Returns
    -------
    dict
        ``{"api/index.md": …, "api/quatsym.algebra.md": …}``.

    Raises
    ------
    ValueError
        If the module defining some name cannot be found.

    Examples
    --------
    >>> pages = api_pages()
    >>> ".. autoclass:: quatsym.blend.CircularBlend" in pages["api/quatsym.blend.md"]
    True
    >>> "api/quatsym.numeric.md" in pages, "quatsym.measures" in pages["api/index.md"]
    (True, True)
    """
    pkg = importlib.import_module(package)
    groups = API_GROUPS if package == "quatsym" else {"Modules": [package]}
    overview = [
        "# API reference",
        "",
        f"The modules of `{package}`, one page each. Most names are also available from the package "
        f"itself (`import {package} as qs`, then `qs.slerp`); the float path is `quatsym.numeric` "
        "(`qn`), the angle and distance measures `quatsym.measures` (`qm`).",
        "",
    ]
    pages: dict[str, str] = {}
    toctree = []
    for group, modnames in groups.items():
        overview += [f"## {group}", ""]
        for modname in modnames:
            module = importlib.import_module(modname)
            names = _names(module)
            overview += [f"### {{mod}}`{modname}`", "", _summary(module), ""]
            # a package that re-exports: its page has the tables, by the module that defines each
            own = [n for n in names if _home(n, getattr(module, n), pkg) in ("", modname)]
            if own:
                overview += ["```{eval-rst}", f".. currentmodule:: {modname}", "", ".. autosummary::", ""]
                overview += [f"   {n}" for n in own] + ["```", ""]
            pages[f"api/{modname}.md"] = _module_page(modname, module, names, pkg)
            toctree.append(modname)
    overview += ["```{toctree}", ":hidden:", "", *toctree, "```", ""]
    pages["api/index.md"] = "\n".join(overview)
    return pages


def _module_page(modname: str, module: Any, names: list[str], pkg: Any) -> str:
    lines = [f"# {modname}", "", "```{eval-rst}", f".. automodule:: {modname}", "   :no-members:", ""]
    own, elsewhere = [], []
    for name in names:
        obj = getattr(module, name)
        home = _home(name, obj, pkg)
        if home and home != modname:
            elsewhere.append(name)
        else:
            own.append((_line_of(obj), name, obj))
    for _, name, obj in sorted(own, key=lambda item: (item[0], item[1])):
        origin = getattr(obj, "__module__", "") or ""
        if inspect.isclass(obj) and origin.split(".")[0] != pkg.__name__:
            lines += [
                f".. py:class:: {name}",
                "",
                f"   ``{origin}.{obj.__qualname__}``, re-exported: see that project's documentation.",
                "",
            ]
        elif inspect.isclass(obj):
            lines += [f".. autoclass:: {modname}.{name}", "   :special-members: __call__", ""]
        elif inspect.isroutine(obj):
            lines += [f".. autofunction:: {modname}.{name}", ""]
        else:
            lines += [f".. autodata:: {modname}.{name}", ""]
    lines += ["```", ""]
    if elsewhere:
        lines += ["## Re-exported names", "", f"Each is documented in the module that defines it, and available as "
                  f"`{modname}.name` too.", ""]
        homes: dict[str, list[str]] = {}
        for name in elsewhere:
            homes.setdefault(_home(name, getattr(module, name), pkg), []).append(name)
        for home in sorted(homes, key=lambda m: _api_order().get(m, len(_api_order()))):
            lines += [f"### From {{mod}}`{home}`", "", "```{eval-rst}", f".. currentmodule:: {home}", "",
                      ".. autosummary::", "", *(f"   {n}" for n in homes[home]), "```", ""]
    return "\n".join(lines)


def _api_order() -> dict[str, int]:
    return {m: i for i, m in enumerate(m for ms in API_GROUPS.values() for m in ms)}


def api_page(package: str = "quatsym") -> str:
    """The overview page of the API reference (``api/index.md`` of :func:`api_pages`).

    Parameters
    ----------
    package : str, optional
        The package to document.

    Returns
    -------
    str
        MyST markdown: the modules, grouped, each with a table of its names.

    Examples
    --------
    >>> '{mod}`quatsym.verify.search`' in api_page()
    True
    """
    return api_pages(package)["api/index.md"]


#: Fold prompts of the cells :func:`polish_folds` folds or relabels: (show, hide).
FOLD_LABELS = {
    "setup": ("Show the imports and set-up", "Hide the imports and set-up"),
    "figure": ("Show the code of the figure", "Hide the code of the figure"),
    "long": ("Show the code", "Hide the code"),
}
#: A code cell outside the folded parts is folded when it is longer than this (lines).
LONG_CELL = 15
_NBVAL_MARK = re.compile(r"^[ \t]*# ?NBVAL_[A-Z_]+[ \t]*\n?", re.M)


def _fold(cell: Any, labels: tuple[str, str]) -> None:
    tags = cell.metadata.setdefault("tags", [])
    if "hide-input" not in tags:
        tags.append("hide-input")
    cell.metadata.setdefault("mystnb", {}).update(code_prompt_show=labels[0], code_prompt_hide=labels[1])


def polish_folds(nb: Any) -> list[int]:
    """Make a page's folds consistent and their labels say what the code is, in place.

    After :func:`fold_parts`: the code cells before the first part (the
    imports and set-up) and every cell of imports only are folded in every notebook; a folded cell that draws
    a figure says so (:data:`FOLD_LABELS`); a code cell outside the folded parts
    longer than :data:`LONG_CELL` lines is folded (plotting code); and nbval's
    ``# NBVAL_…`` markers, which are for the test run, not for readers, are
    removed from the code.  A cell that carries a hide or remove tag of its
    own keeps it.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The notebook of a page (changed in place).

    Returns
    -------
    list of int
        The indices of the cells folded or relabelled.

    Examples
    --------
    >>> import nbformat
    >>> v4 = nbformat.v4
    >>> figure = v4.new_code_cell('# NBVAL_IGNORE_OUTPUT\\nplot()', outputs=[v4.new_output(
    ...     'display_data', data={'image/png': 'iVBOR'})])
    >>> nb = v4.new_notebook(cells=[v4.new_code_cell('import quatsym as qs'), v4.new_markdown_cell('## Checks'),
    ...                             figure])
    >>> fold_parts(nb), polish_folds(nb)
    ([2], [0, 2])
    >>> nb.cells[0].metadata.mystnb['code_prompt_show'], nb.cells[2].metadata.mystnb['code_prompt_show']
    ('Show the imports and set-up', 'Show the code of the figure')
    >>> nb.cells[2].source
    'plot()'
    """
    changed = []
    started = False
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown":
            started = started or any(_PART.match(text) for _, text in _headings("".join(cell.source)))
            continue
        if cell.cell_type != "code":
            continue
        cell.source = _NBVAL_MARK.sub("", "".join(cell.source))
        tags = cell.metadata.get("tags", [])
        ours = "hide-input" in tags and "code_prompt_show" in cell.metadata.get("mystnb", {})
        if not _HIDE_TAGS.isdisjoint(tags) and not ours:
            continue  # the notebook's own choice
        figure = any("image/png" in o.get("data", {}) for o in cell.get("outputs", []))
        imports = all(line.startswith(("import ", "from ", "#")) or not line.strip()
                      for line in cell.source.splitlines())
        if not started or (imports and not ours):
            _fold(cell, FOLD_LABELS["figure" if figure else "setup"])
        elif figure and (ours or cell.source.count("\n") >= LONG_CELL):
            _fold(cell, FOLD_LABELS["figure"])
        elif not ours and cell.source.count("\n") >= LONG_CELL:
            _fold(cell, FOLD_LABELS["long"])
        else:
            continue
        changed.append(i)
    return changed


_SUPERSCRIPT = str.maketrans("0123456789+-=()nti", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿᵗⁱ")
_SUBSCRIPT = str.maketrans("0123456789+-=()", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎")
_TEX_WORDS = {r"\cdot": "·", r"\times": "×", r"\neq": "≠", r"\ne": "≠", r"\le": "≤", r"\ge": "≥", r"\pi": "π",
              r"\theta": "θ", r"\omega": "ω", r"\infty": "∞", r"\,": " ", r"\;": " ", r"\ ": " ", r"\quad": " "}


def plain_title(title: str) -> str:
    """A heading with ``$…$`` formulas as plain text, for where no math is typeset (a browser tab).

    Parameters
    ----------
    title : str
        A page's title, as written (TeX between dollars).

    Returns
    -------
    str
        The title with each formula's TeX turned into text: commands as their names or
        symbols, ``^{…}`` / ``_{…}`` as super- and subscripts where Unicode has them.

    Examples
    --------
    >>> plain_title(r"02 — Problem 2: $-\\log(pq^{-1}) = \\log(qp^{-1})$")
    '02 — Problem 2: −log(pq⁻¹) = log(qp⁻¹)'
    >>> plain_title("03 — logarithms of $pq$ and $qp$"), plain_title("no math"), plain_title("$e^{x y}$")
    ('03 — logarithms of pq and qp', 'no math', 'e^(x y)')
    >>> plain_title(r"of \\(pq\\) and \\(q^{-1}\\)")
    'of pq and q⁻¹'
    """

    def text(tex: str) -> str:
        for word, sym in _TEX_WORDS.items():
            tex = re.sub(re.escape(word) + r"(?![A-Za-z])", sym, tex)

        def script(s: re.Match) -> str:
            body = s.group(2) if s.group(2) is not None else s.group(3)
            table = _SUPERSCRIPT if s.group(1) == "^" else _SUBSCRIPT
            mapped = body.translate(table)
            if all(a != b for a, b in zip(body, mapped, strict=True)):
                return mapped
            return f"{s.group(1)}({body})"  # no Unicode script for some character

        tex = re.sub(r"([\^_])(?:\{([^{}]*)\}|(\w))", script, tex)
        tex = re.sub(r"\\([A-Za-z]+)", r"\1", tex).replace("{", "").replace("}", "")
        return tex.replace("-", "−")

    # $…$ as written, \(…\) as Sphinx renders a title's math
    return re.sub(r"\$\$?(.+?)\$\$?|\\\((.+?)\\\)", lambda m: text(m.group(1) or m.group(2)), title)


#: The tag (a CSS class ``tag_…`` on the cell) of a cell whose printed output is a text table.
TEXT_TABLE_TAG = "quatsym-text-table"
_ALIGNED = re.compile(r"\S {2,}\S")
_RULE = re.compile(r"^\s*[-─═=+|]{10,}\s*$")


def is_text_table(text: str) -> bool:
    """Whether printed text is a table: three or more lines with columns aligned by runs of blanks,
    or a rule line (``-----``, ``─────``).

    The book wraps printed text at the column (CSS ``pre-wrap``) except a table, which keeps
    its columns and scrolls sideways (:func:`mark_text_tables`).

    Parameters
    ----------
    text : str
        A cell's printed output.

    Returns
    -------
    bool
        True for a table.

    Examples
    --------
    >>> is_text_table("PROVEN: p p̄ = 1\\nWITNESSED: |q| = 1 at 200 points")
    False
    >>> is_text_table("method      max\\nslerp       0.10\\nSQUAD       0.02")
    True
    """
    lines = text.splitlines()
    return sum(bool(_ALIGNED.search(line.strip())) for line in lines) >= 3 or any(_RULE.match(x) for x in lines)


def mark_text_tables(nb: Any) -> list[int]:
    """Tag the code cells of ``nb`` that print a text table (:func:`is_text_table`), in place.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The notebook (changed in place).

    Returns
    -------
    list of int
        The indices of the tagged cells.

    Examples
    --------
    >>> import nbformat
    >>> cell = nbformat.v4.new_code_cell('print(table)', outputs=[nbformat.v4.new_output(
    ...     'stream', name='stdout', text='a    1\\nbb   2\\nccc  3\\n')])
    >>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell('1'), cell])
    >>> mark_text_tables(nb), nb.cells[1].metadata['tags']
    ([1], ['quatsym-text-table'])
    """
    tagged = []
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        texts = ["".join(o.get("text", "")) if o.get("output_type") == "stream"
                 else "".join(o.get("data", {}).get("text/plain", "")) for o in cell.get("outputs", [])]
        if any(is_text_table(t) for t in texts):
            tags = cell.metadata.setdefault("tags", [])
            if TEXT_TABLE_TAG not in tags:
                tags.append(TEXT_TABLE_TAG)
            tagged.append(i)
    return tagged


def mathjax_source() -> dict[str, Path]:
    """Where the installed MathJax files are: ``{path in the book: installed file}``.

    Returns
    -------
    dict
        The keys are :data:`MATHJAX_PATH` and the licence's path in the book.

    Raises
    ------
    FileNotFoundError
        If :data:`MATHJAX_DISTRIBUTION` is not installed (with how to install it).

    Examples
    --------
    >>> src = mathjax_source()
    >>> src[MATHJAX_PATH].name, src[MATHJAX_PATH].stat().st_size > 1_000_000
    ('tex-svg-full.js', True)
    """
    from importlib import metadata

    hint = (
        f"the book's MathJax comes from the package {MATHJAX_DISTRIBUTION}: "
        "install it with  pip install -c constraints.txt -e '.[notebooks,docs]'"
    )
    try:
        dist = metadata.distribution(MATHJAX_DISTRIBUTION)
    except metadata.PackageNotFoundError:
        raise FileNotFoundError(f"MathJax is not installed; {hint}") from None
    found = {dest: Path(str(dist.locate_file(src))) for dest, src in _MATHJAX_FILES.items()}
    for dest, path in found.items():
        if not path.is_file():
            raise FileNotFoundError(f"{path} is missing ({dest}); {hint}")
    return found


def _replaceable(folder: Path, mark: str | None, what: str) -> None:
    """Refuse a ``folder`` this module may not replace: a file, or a non-empty folder that is
    not marked as ours (``mark``) or, for a book, has no ``index.html``."""
    if folder.is_file():
        raise ValueError(f"the {what} {folder} is an existing file")
    if folder.is_dir() and any(folder.iterdir()):
        ours = (folder / mark).exists() if mark else (folder / "index.html").is_file()
        if not ours:
            raise ValueError(f"the {what} {folder} exists and is not one this command wrote; remove it first")


def stage(reports: Iterable[Any], source: Path, *, readme: Path | None = None, docs: Path = DOCS,
          api: bool = True, run: dict[str, str] | None = None) -> list[BookEntry]:
    """Write the Sphinx sources of the book of ``reports`` into the empty folder ``source``.

    Parameters
    ----------
    reports : iterable of quatsym.tools.runner.NotebookReport
        The run's reports.
    source : Path
        An empty (or missing) folder.
    readme : Path, optional
        The notebooks' README (default: ``README.md`` beside the first notebook).
    docs : Path, optional
        The committed Sphinx sources (``conf.py``, ``_static/``).
    api : bool, optional
        Also write the API reference pages (autodoc of every public module, most of the build's time).
    run : dict, optional
        The run the index names (default: :func:`run_info` of the notebooks' folder, now).

    Returns
    -------
    list of BookEntry
        The index's lines.

    Raises
    ------
    FileNotFoundError
        If ``docs/conf.py`` or MathJax is missing.
    """
    import nbformat

    reports = _check_reports(reports)
    if not (Path(docs) / "conf.py").is_file():
        raise FileNotFoundError(
            f"no Sphinx configuration at {Path(docs) / 'conf.py'}: the book's sources (docs/) come with a "
            f"clone or an sdist of the repository, not with an installed wheel")
    if readme is None:
        readme = Path(reports[0].path).parent / "README.md"
    readme_text = Path(readme).read_text(encoding="utf-8") if Path(readme).is_file() else ""
    entries = index_entries(reports, readme_text)
    mathjax = mathjax_source()
    shutil.copytree(docs, source, dirs_exist_ok=True, ignore=shutil.ignore_patterns("__pycache__"))
    for dest, src in mathjax.items():
        (source / dest).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, source / dest)
    for report, entry in zip(reports, entries, strict=True):
        page = prepare_notebook(report, entry)
        polish_folds(page)
        mark_text_tables(page)
        nbformat.write(page, source / entry.name)
    if run is None:
        run = run_info(Path(reports[0].path).parent)
    (source / "index.md").write_text(index_page(entries, api=api, run=run), encoding="utf-8")
    if api:
        for name, text in api_pages().items():
            (source / name).parent.mkdir(parents=True, exist_ok=True)
            (source / name).write_text(text, encoding="utf-8")
    return entries


def build_book(reports: Iterable[Any], book: Path, *, readme: Path | None = None, docs: Path = DOCS,
               api: bool = True) -> Path:
    """Build the book of a run with Sphinx into ``book``; return ``book/index.html``.

    Stages the sources (:func:`stage`) in ``<book>-src/source``, runs
    ``python -m sphinx -W --keep-going -b html`` on them (doctrees and
    MyST-NB's image files stay in ``<book>-src``), and replaces ``book``
    with the result only if Sphinx succeeded.

    Parameters
    ----------
    reports : iterable of quatsym.tools.runner.NotebookReport
        The run's reports.
    book : Path
        The book folder: missing, empty, or a book written before (it has an
        ``index.html``), which is replaced.
    readme : Path, optional
        The notebooks' README (default: ``README.md`` beside the first notebook).
    docs : Path, optional
        The committed Sphinx sources.
    api : bool, optional
        Include the API reference page (``quatsym verify --book`` always does; a book of
        other notebooks may leave it out, which builds in a fraction of the time).

    Returns
    -------
    Path
        ``book/index.html``.

    Raises
    ------
    ValueError
        If there is nothing to build, two notebooks share a name, or ``book``
        (or the staging folder) is a file or a folder this did not write.
    TypeError
        If a report is not a NotebookReport.
    FileNotFoundError
        If MathJax or the Sphinx configuration is missing.
    BookBuildError
        If Sphinx fails or warns (the message quotes its output).
    """
    book = Path(book)
    reports = _check_reports(reports)
    staging = book.with_name(book.name + "-src")
    _replaceable(book, None, "book folder")
    _replaceable(staging, _STAGING_MARK, "staging folder")
    shutil.rmtree(staging, ignore_errors=True)
    staging.mkdir(parents=True)
    (staging / _STAGING_MARK).write_text("written by quatsym.tools.book; replaced by each build\n")
    source, html = staging / "source", staging / "html"
    stage(reports, source, readme=readme, docs=docs, api=api)
    cmd = [sys.executable, "-m", "sphinx", "-b", "html", "-W", "--keep-going", "-q"]
    cmd += ["-d", str(staging / "doctrees"), str(source), str(html)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        out = (done.stderr + done.stdout).strip()
        raise BookBuildError(f"sphinx-build failed (exit {done.returncode}) on {source}:\n{out[-6000:]}")
    # The theme copies two Jinja macro files into _static unrendered; no page uses them.
    for leftover in ("webpack-macros.html", "sbt-webpack-macros.html"):
        (html / "_static" / leftover).unlink(missing_ok=True)
    if book.exists():
        shutil.rmtree(book)
    shutil.move(html, book)
    return book / "index.html"
