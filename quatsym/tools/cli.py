"""The ``quatsym`` command line.

``quatsym verify [PATH ...]`` executes every notebook (default: ``notebooks/``)
with nbclient, one kernel per notebook and ``--jobs`` notebooks at a time (one
per core by default), prints one line per notebook in notebook order and a
summary, and exits 1 if any notebook fails (:data:`PASS_RULE`: a cell error,
an output that differs from the stored one, a stored problem, a notebook never
executed, or a printed ``NOT PROVEN`` / ``REFUTED`` / ``FAILED`` / ``NOT below`` verdict
outside a cell tagged ``shows-failure``).  A failure names the cell as a
reader finds it (``code cell 25 of 40`` and its first source line) and shows
the error without terminal colours; a stale output is shown as a short unified
diff.

``--book DIR`` also builds the book of the run (the ``docs`` extra).

``quatsym execute NOTEBOOK ...`` is the authors' restart-and-run-all: it runs
each notebook in a fresh kernel and writes the new outputs into the file
(review the diff before committing); a notebook in which a cell raises is left
as it was.

On a terminal, a status line shows the cell each running notebook is at; in a
log (not a terminal) only the finished lines are printed.  Usage errors, a
missing file and a missing extra (``notebooks``; ``docs`` for ``--book``) exit 2
with one line on stderr naming the extra to install.
"""

from __future__ import annotations

import argparse
import importlib.util
import shlex
import shutil
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TextIO

from .. import __version__
from . import runner

__all__ = ["main", "Progress", "NOTEBOOKS_EXTRA", "PASS_RULE", "plural"]

#: How to install what executing notebooks needs.
NOTEBOOKS_EXTRA = "pip install 'quatsym[notebooks]'"
#: The modules of each extra that the commands import: executing notebooks, building the book.
_EXTRA_MODULES = {
    "notebooks": ("nbformat", "nbclient", "ipykernel"),
    # the importable names of the docs extra's packages (django-static-mathjax installs the package ``mathjax``)
    "docs": ("sphinx", "myst_nb", "sphinx_book_theme", "numpydoc", "sphinx_copybutton", "sphinxcontrib.bibtex",
             "mathjax"),
}
#: Output diffs shown per notebook; the other differing cells are only listed.
MAX_DIFFS = 5
#: When a notebook passes, as ``quatsym verify --help`` and the README state it.
PASS_RULE = (
    "A notebook passes when every code cell runs without error, every cell's text output equals "
    "the stored one (after notebooks/sanitize.cfg masks addresses and timings), the stored notebook "
    "was fully executed and stores no error, and no cell prints a failing verdict: NOT PROVEN or "
    "REFUTED (a proof; TRIVIAL is reported, not failed, and not counted as proven), FAILED "
    "(a witness) or NOT below (a bound, quatsym.bound). A cell that shows a "
    "false claim on purpose carries the cell tag 'shows-failure': its failing verdicts are counted "
    "apart and do not fail the notebook, but a tagged cell that prints none fails it. "
    "Exit status: 0 when every notebook passes, 1 otherwise, 2 for a usage error."
)


def plural(n: int, word: str, words: str | None = None) -> str:
    """``n`` and ``word``, in the plural unless ``n`` is 1.

    >>> plural(1, 'notebook'), plural(9, 'notebook'), plural(2, 'witness', 'witnesses')
    ('1 notebook', '9 notebooks', '2 witnesses')
    """
    return f"{n} {word if n == 1 else (words or word + 's')}"


class _Usage(Exception):
    """A one-line error for stderr; the command exits 2."""


class Progress:
    """Where the running notebooks are: one updating status line on a terminal, nothing otherwise.

    ``cell(k, name, c, m)`` records that notebook ``k`` started code cell ``c``
    of ``m``; ``done(k)`` removes it; ``print(text)`` writes a finished line to
    stdout above the status line.  The status line goes to ``stream``
    (stderr) only if that is a terminal, cut to ``width`` (the terminal's), e.g.
    ``[3/8] 05_circle_cases.ipynb code cell 12 of 40 · [4/8] 06_circular_blending.ipynb code cell 3 of 44``.
    """

    def __init__(self, total: int, stream: TextIO | None = None, enabled: bool | None = None,
                 width: int | None = None) -> None:
        self.total = total
        self.stream = sys.stderr if stream is None else stream
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.width = width
        self.running: dict[int, str] = {}
        self._shown = False

    def _draw(self) -> None:
        if not self.enabled:
            return
        width = self.width or shutil.get_terminal_size((100, 24)).columns - 1
        text = " · ".join(self.running[k] for k in sorted(self.running))
        if len(text) > width:
            text = text[: width - 1] + "…"
        self.stream.write("\r\x1b[K" + text)
        self.stream.flush()
        self._shown = bool(text)

    def clear(self) -> None:
        if self.enabled and self._shown:
            self.stream.write("\r\x1b[K")
            self.stream.flush()
            self._shown = False

    def cell(self, k: int, name: str, c: int, m: int) -> None:
        self.running[k] = f"[{k}/{self.total}] {name} code cell {c} of {m}"
        self._draw()

    def done(self, k: int) -> None:
        self.running.pop(k, None)

    def print(self, text: str) -> None:
        self.clear()
        print(text, flush=True)
        self._draw()


def _jobs(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of notebooks at a time, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected at least 1 notebook at a time, got {n}")
    return n


def _timeout(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of seconds per cell, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected at least 1 second per cell, got {n}")
    return n


def _require_extra(command: str, extra: str = "notebooks") -> None:
    missing = [name for name in _EXTRA_MODULES[extra] if importlib.util.find_spec(name) is None]
    if missing:
        what = "executing notebooks" if extra == "notebooks" else "building the book"
        raise _Usage(
            f"quatsym {command}: {what} needs the {extra} extra "
            f"(missing: {', '.join(missing)}); install it with: pip install 'quatsym[{extra}]'"
        )


def _notebooks(command: str, paths: Sequence[str]) -> list[Path]:
    try:
        notebooks = runner.find_notebooks(paths)
    except FileNotFoundError as exc:
        raise _Usage(f"quatsym {command}: {exc}") from None
    if not notebooks:
        raise _Usage(f"quatsym {command}: no notebooks found in " + ", ".join(map(str, paths)))
    return notebooks


def _indent(text: str, prefix: str = "      ") -> list[str]:
    return [prefix + line for line in text.splitlines()]


def report_lines(k: int, total: int, rep: runner.NotebookReport) -> list[str]:
    """The lines ``quatsym verify`` prints for notebook ``k`` of ``total``."""
    v = rep.verdicts
    status = "ok" if rep.ok else "FAILED"
    shown_failures = f"; {rep.shown_failures} shown failing on purpose" if rep.shown_failures else ""
    lines = [
        f"[{k}/{total}] {rep.path.name} ... {status} ({rep.seconds:.1f} s; "
        f"{rep.matched} of {plural(rep.cells, 'code cell')} match" + ("es" if rep.cells == 1 else "")
        + (" before the error" if rep.error_cell is not None else "")
        + f"; {v.get('proven', 0)} proven"
        + (f", {v['trivial']} trivial" if v.get("trivial") else "")
        + f", {v.get('witnessed', 0)} witnessed{shown_failures})"
    ]
    again = f"run `quatsym execute {shlex.quote(str(rep.path))}` first"
    if rep.never_executed and len(rep.never_executed) == rep.code_cells:
        lines.append(f"    never executed: {again}")
    elif rep.never_executed:
        cells = runner.few(rep.labels.get(i, f"cell {i}") for i in rep.never_executed)
        lines.append(f"    {cells} never executed: {again}")
    if rep.error:
        lines.append(f"    error in {rep.error}" if rep.error_cell is not None else f"    error: {rep.error}")
        lines.extend(_indent(rep.traceback))
    shown = [i for i in rep.mismatched if i in rep.diffs]
    for i in shown[:MAX_DIFFS]:
        lines.append(f"    {rep.where(i)}: output differs from the stored output")
        lines.extend(_indent(rep.diffs[i]))
    if len(shown) > MAX_DIFFS:
        rest = runner.few(rep.labels.get(i, f"cell {i}") for i in shown[MAX_DIFFS:])
        lines.append(f"    … and {len(shown) - MAX_DIFFS} more cells differ: {rest}")
    for s in rep.stored:
        lines.append(f"    stored notebook: {s}")
    for i, names in rep.failing.items():
        lines.append(f"    {rep.where(i)}: printed {' and '.join(names)}")
    for i in rep.unearned_tags:
        lines.append(f"    {rep.where(i)}: tagged {runner.SHOWS_FAILURE} but printed no failing verdict")
    return lines


def _in_order(progress: Progress, lines_of: Callable[[int, Any], list[str]]) -> Callable[[int, Any], None]:
    """An ``on_done(i, report)`` that prints each notebook's lines in notebook order."""
    finished: dict[int, object] = {}
    state = {"next": 0}

    def on_done(i: int, rep: Any) -> None:
        progress.done(i + 1)
        finished[i] = rep
        while state["next"] in finished:
            n = state["next"]
            for line in lines_of(n + 1, finished.pop(n)):
                progress.print(line)
            state["next"] += 1

    return on_done


def _on_cell(progress: Progress, notebooks: Sequence[Path]) -> Callable[[Path | None, int, int], None]:
    number = {p: k for k, p in enumerate(notebooks, 1)}

    def on_cell(path: Path | None, c: int, m: int) -> None:
        if path is not None:  # the runner always names the file here
            progress.cell(number[path], path.name, c, m)

    return on_cell


def _verify(args: argparse.Namespace) -> int:
    _require_extra("verify")
    if args.book:
        _require_extra("verify --book", "docs")
    if not args.paths and not Path("notebooks").is_dir():
        raise _Usage(
            "quatsym verify: no notebooks/ folder here (the default, in a clone of quatsym); "
            "pass the notebooks or folders to check: quatsym verify PATH ..."
        )
    paths = args.paths or ["notebooks"]
    notebooks = _notebooks("verify", paths)
    cfg = Path(args.sanitize) if args.sanitize else notebooks[0].parent / "sanitize.cfg"
    sanitizers = runner.load_sanitizers(cfg)
    jobs = min(args.jobs or runner.default_jobs(), len(notebooks))
    start = time.perf_counter()
    print(f"quatsym verify: {plural(len(notebooks), 'notebook')}, {jobs} at a time", flush=True)
    progress = Progress(len(notebooks))
    reports = runner.check_notebooks(
        notebooks,
        jobs=jobs,
        timeout=args.timeout,
        sanitizers=sanitizers,
        on_cell=_on_cell(progress, notebooks),
        on_done=_in_order(progress, lambda k, rep: report_lines(k, len(notebooks), rep)),
    )
    progress.clear()
    kinds = ("proven", "trivial", "not_proven", "refuted", "witnessed", "witness_failed", "bound_exceeded")
    totals = {key: sum(r.verdicts.get(key, 0) for r in reports) for key in kinds}
    book_error = None
    if args.book:
        from .book import BookBuildError, build_book

        try:
            index = build_book(reports, Path(args.book))
            print(f"book: {index}")
        except (BookBuildError, ValueError, FileNotFoundError) as exc:
            book_error = exc
    elapsed = time.perf_counter() - start
    passed = sum(r.ok for r in reports)
    failed = len(reports) - passed
    checks_ok = sum(r.matched for r in reports)
    checks_bad = sum(r.cells - r.matched for r in reports)
    print("-" * 72)
    print(
        f"summary: {plural(len(reports), 'notebook')} run, {passed} passed, {failed} failed; "
        f"code cells {checks_ok} matched, {checks_bad} differed; "
        f"claims {totals['proven']} proven, {totals['trivial']} trivial (built as 0 = 0, not counted as proven), "
        f"{totals['not_proven']} not proven, {totals['refuted']} refuted; "
        f"witnesses {totals['witnessed']} passed, {totals['witness_failed']} failed; "
        + (f"bounds {totals['bound_exceeded']} NOT below their limit; " if totals["bound_exceeded"] else "")
        + f"{elapsed:.1f} s"
    )
    if book_error is not None:
        print(f"quatsym verify: the book was not built: {book_error}", file=sys.stderr)
        return 1
    return 0 if failed == 0 else 1


def _execute_lines(k: int, rep: runner.NotebookReport) -> list[str]:
    if rep.error is None:
        return [f"{rep.path}: executed in {rep.seconds:.1f} s ({plural(rep.code_cells, 'code cell')}), outputs stored"]
    where = "error in " if rep.error_cell is not None else "error: "
    return [f"{rep.path}: FAILED, file left unchanged; {where}{rep.error}", *_indent(rep.traceback)]


def _execute(args: argparse.Namespace) -> int:
    _require_extra("execute")
    notebooks = _notebooks("execute", args.paths)
    jobs = min(args.jobs or runner.default_jobs(), len(notebooks))
    progress = Progress(len(notebooks))
    reports = runner.execute_notebooks(
        notebooks,
        jobs=jobs,
        timeout=args.timeout,
        on_cell=_on_cell(progress, notebooks),
        on_done=_in_order(progress, _execute_lines),
    )
    progress.clear()
    return 0 if all(r.error is None for r in reports) else 1


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="quatsym", description="The quatsym command line: verify and execute the worked-solution notebooks."
    )
    parser.add_argument("--version", action="version", version=f"quatsym {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    jobs_help = "notebooks run at a time, one kernel each (default: one per core)"
    timeout_help = "seconds a cell may run, at least 1 (default 300)"
    v = sub.add_parser(
        "verify",
        help="execute and check the worked-solution notebooks",
        description="Execute every notebook in a fresh Python kernel and compare each code cell's "
        "output with the stored one; print one line per notebook and a summary.",
        epilog=PASS_RULE,
    )
    v.add_argument("paths", nargs="*", help="notebooks or folders (default: notebooks/, in a clone of quatsym)")
    v.add_argument("-j", "--jobs", type=_jobs, help=jobs_help)
    v.add_argument("--timeout", type=_timeout, default=300, help=timeout_help)
    v.add_argument("--sanitize", help="nbval sanitize file (default: <folder>/sanitize.cfg)")
    v.add_argument("--book", help="also build the book of the executed notebooks (Sphinx) in this folder")
    e = sub.add_parser(
        "execute",
        help="run notebooks in a fresh kernel and store the outputs",
        description="Restart and run all: run each notebook in a fresh Python kernel and write its new "
        "outputs into the file (review the diff before committing). A notebook in which a cell raises "
        "is left as it was.",
    )
    e.add_argument("paths", nargs="+", help="notebooks or folders")
    e.add_argument("-j", "--jobs", type=_jobs, help=jobs_help)
    e.add_argument("--timeout", type=_timeout, default=300, help=timeout_help)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``quatsym`` command; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "verify":
            return _verify(args)
        return _execute(args)
    except _Usage as exc:
        print(exc, file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"quatsym {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
