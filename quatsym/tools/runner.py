"""Executing the worked-solution notebooks and checking them against their stored outputs.

The main job (``quatsym verify``) uses this module; the unit tests use
:func:`stored_problems`.  Execution is through ``nbclient`` (no ``jupyter``
command), one kernel per notebook; :func:`check_notebooks` runs ``jobs`` of
them at a time (default: one per usable core) and returns the reports in the
order of the notebooks.  A notebook *passes* (:attr:`NotebookReport.ok`) when
every code cell runs without error, every cell's text output, after the same
sanitizing as nbval's (``notebooks/sanitize.cfg``), equals the stored one, the
stored notebook has no problems (:func:`stored_problems`) and no never-executed
cells, and no cell printed a failing verdict: ``NOT PROVEN`` or ``REFUTED`` (a
:class:`quatsym.verify.Proof`), ``FAILED`` (a :class:`quatsym.verify.Witness`)
or a bound that does not hold (``NOT below``, :func:`quatsym.bound`).  A cell
that shows a false claim on purpose is tagged ``shows-failure``
(:data:`SHOWS_FAILURE`): its failing verdicts are counted apart and do not
fail the notebook, but the tag must be earned - a tagged cell that prints no
failing verdict is a problem.  The kernel must be Python (a notebook whose
kernelspec names another language is refused, not run in a Python kernel).

**One normalization.**  ``quatsym verify``, nbval (``make test``) and the book
compare a cell's outputs in one way: the text outputs (:data:`COMPARED`; not
images), consecutive stream outputs of one name coalesced, then the
(regex, replacement) pairs of ``notebooks/sanitize.cfg``
(:func:`load_sanitizers`), which mask only memory addresses and timings.
:func:`cell_texts` is that normalization; nbval reads the same file
(``--nbval-sanitize-with``) and the book shows the runner's verdict.

**One numbering.**  A cell is named as a reader finds it: ``code cell 25 of
40`` (code cells with source counted from 1, as the progress line counts them)
and its first source line (:func:`cell_label`).  The report keeps the
indices into ``nb.cells`` and a label for each (:meth:`NotebookReport.where`).
The report also counts the verdict lines, names the cell that raised
(traceback without terminal colours) and keeps a short unified diff of every
output that differs.
"""

from __future__ import annotations

import ast
import asyncio
import configparser
import copy
import difflib
import os
import re
import shutil
import subprocess
import tempfile
import time
from collections.abc import Awaitable, Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..bounds import EXCEEDED

__all__ = [
    "NotebookReport",
    "COMPARED",
    "SHOWS_FAILURE",
    "FAILING_VERDICTS",
    "cell_label",
    "code_cells",
    "not_python",
    "find_notebooks",
    "load_sanitizers",
    "stored_problems",
    "cell_texts",
    "strip_ansi",
    "first_line",
    "few",
    "output_diff",
    "default_jobs",
    "execute",
    "execute_notebooks",
    "check_notebook",
    "check_notebooks",
]

#: The output kinds compared, as nbval compares them (images are not).
COMPARED = ("text/plain", "text/latex", "text/markdown", "text/html")

_VERDICTS = {
    "proven": re.compile(r"^PROVEN: ", re.M),
    "not_proven": re.compile(r"^NOT PROVEN: ", re.M),
    "refuted": re.compile(r"^REFUTED: ", re.M),
    "trivial": re.compile(r"^TRIVIAL: ", re.M),
    "witnessed": re.compile(r"^WITNESSED: ", re.M),
    "witness_failed": re.compile(r"^FAILED: ", re.M),
    "bound_exceeded": re.compile(re.escape(EXCEEDED)),
}

#: The verdicts that fail a notebook, with how a report names them.
FAILING_VERDICTS = {
    "not_proven": "NOT PROVEN",
    "refuted": "REFUTED",
    "witness_failed": "FAILED",
    "bound_exceeded": EXCEEDED,
}

#: The cell tag of a cell that shows a failing verdict on purpose (a false claim refuted).
SHOWS_FAILURE = "shows-failure"

#: ECMA-48 control sequences (IPython colours its tracebacks with them).
_ANSI = re.compile(r"\x1b\[[0-9;?]*[ -/]*[@-~]|\x1b[@-Z\\-_]")

#: How much of a traceback and of an output diff a report keeps.
TRACEBACK_LINES = 16
DIFF_LINES = 12
LINE_WIDTH = 160

#: Called as ``on_cell(path, k, n)`` when code cell ``k`` of ``n`` (1-based) starts.
CellHook = Callable[[Path | None, int, int], None]


def find_notebooks(paths: Iterable[str | Path]) -> list[Path]:
    """The ``.ipynb`` files named by ``paths`` (files or folders; a folder's sorted by name), each once."""
    found: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found.extend(sorted(x for x in p.glob("*.ipynb") if not x.name.startswith(".")))
        elif p.suffix == ".ipynb" and p.is_file():
            found.append(p)
        elif p.exists():
            raise FileNotFoundError(f"{p} is not a notebook (.ipynb) or a folder")
        else:
            raise FileNotFoundError(f"no notebook at {p}")
    first: dict[Path, Path] = {}
    for p in found:
        first.setdefault(p.resolve(), p)
    return list(first.values())


def load_sanitizers(cfg: Path | None) -> list[tuple[re.Pattern, str]]:
    """The (regex, replacement) pairs of an nbval sanitize file.

    >>> import tempfile, os
    >>> f = tempfile.NamedTemporaryFile('w', suffix='.cfg', delete=False)
    >>> _ = f.write('[addr]\\nregex: 0x[0-9a-f]+\\nreplace: ADDR\\n'); f.close()
    >>> [(r.pattern, s) for r, s in load_sanitizers(Path(f.name))]
    [('0x[0-9a-f]+', 'ADDR')]
    >>> os.unlink(f.name)
    """
    if cfg is None or not Path(cfg).exists():
        return []
    parser = configparser.ConfigParser()
    parser.read(cfg, encoding="utf-8")
    return [(re.compile(parser[s]["regex"]), parser[s]["replace"]) for s in parser.sections()]


def strip_ansi(text: str) -> str:
    """``text`` without terminal colour and cursor codes.

    >>> strip_ansi('\\x1b[31mAssertionError\\x1b[39m: x is not y')
    'AssertionError: x is not y'
    """
    return _ANSI.sub("", text)


def first_line(source: str, width: int = 60) -> str:
    """The first non-blank line of a cell's source, shortened to ``width`` characters.

    >>> first_line('\\n  assert x == 1  # the end\\nmore')
    'assert x == 1  # the end'
    >>> first_line('x = ' + 'y' * 80, width=12)
    'x = yyyyyyy…'
    """
    for line in source.splitlines():
        if line.strip():
            line = line.strip()
            return line if len(line) <= width else line[: width - 1] + "…"
    return ""


def cell_label(number: int, total: int, source: str | None = None) -> str:
    """How a report names a code cell: its number among the code cells, and its first source line.

    >>> cell_label(25, 40, 'assert x == 1\\nmore'), cell_label(3, 40)
    ('code cell 25 of 40 `assert x == 1`', 'code cell 3 of 40')
    """
    text = f"code cell {number} of {total}"
    line = first_line(source or "")
    return f"{text} `{line}`" if line else text


def not_python(nb: Any) -> str | None:
    """Why a notebook is not run in a Python kernel (its kernelspec names another one), or None.

    >>> not_python({'metadata': {'kernelspec': {'name': 'ir', 'language': 'R', 'display_name': 'R'}}})
    "its kernel is 'ir' (R), not Python"
    >>> not_python({'metadata': {'kernelspec': {'name': 'python3'}}}) is None
    True
    """
    meta = nb.get("metadata", {}) or {}
    spec = meta.get("kernelspec") or {}
    language = spec.get("language") or (meta.get("language_info") or {}).get("name")
    name = spec.get("name")
    if language is not None and str(language).lower() != "python":
        return f"its kernel is {name!r} ({language}), not Python"
    if language is None and name is not None and not str(name).lower().startswith("python"):
        return f"its kernel is {name!r}, not Python"
    return None


def few(items: Iterable[Any], shown: int = 5) -> str:
    """The first few of a list, and how many there are (for messages and the book's index).

    >>> few([3, 7]), few(range(9))
    ('3, 7', '0, 1, 2, 3, 4, … (9 in all)')
    """
    items = list(items)
    text = ", ".join(map(str, items[:shown]))
    return text if len(items) <= shown else f"{text}, … ({len(items)} in all)"


def _number_cells(nb: Any) -> dict[int, str]:
    """The label (:func:`cell_label`, without source) of each executed code cell, by index in ``nb.cells``."""
    code = code_cells(nb)
    return {i: cell_label(k, len(code)) for k, i in enumerate(code, 1)}


def _output_text(output: dict) -> str:
    kind = output.get("output_type")
    if kind == "stream":
        return "".join(output.get("text", ""))
    if kind in ("execute_result", "display_data"):
        data = output.get("data", {})
        return "\n".join("".join(data[k]) for k in COMPARED if k in data)
    if kind == "error":
        return f"{output.get('ename')}: {output.get('evalue')}"
    return ""


def cell_texts(cell: dict, sanitizers: Sequence[tuple[re.Pattern, str]] = ()) -> list[str]:
    """The normalized text outputs of one code cell, as every comparison uses them (images are not compared).

    Consecutive stream outputs of one name are coalesced, then each text goes
    through the ``sanitizers`` (:func:`load_sanitizers`) in order.

    >>> cell = {'outputs': [{'output_type': 'stream', 'name': 'stdout', 'text': 'at 0x7f'},
    ...                     {'output_type': 'stream', 'name': 'stdout', 'text': '3a\\n'}]}
    >>> cell_texts(cell, [(re.compile('0x[0-9a-f]+'), 'ADDR')])
    ['at ADDR\\n']
    """
    texts: list[str] = []
    outputs: list[dict] = []
    # Consecutive stream outputs of one name are one text: the kernel may split
    # a print into chunks at random (nbval coalesces them the same way).
    for out in cell.get("outputs", []):
        prev = outputs[-1] if outputs else None
        if (
            prev is not None
            and out.get("output_type") == "stream" == prev.get("output_type")
            and out.get("name") == prev.get("name")
        ):
            outputs[-1] = {**prev, "text": "".join(prev["text"]) + "".join(out.get("text", ""))}
        else:
            outputs.append(out)
    for out in outputs:
        t = _output_text(out)
        for rx, rep in sanitizers:
            t = rx.sub(rep, t)
        texts.append(t)
    return texts


def _shorten(line: str, width: int = LINE_WIDTH) -> str:
    return line if len(line) <= width else line[: width - 1] + "…"


def output_diff(stored: Sequence[str], new: Sequence[str], max_lines: int = DIFF_LINES) -> str:
    """A unified diff of a cell's stored text outputs against this run's, cut after ``max_lines`` lines.

    Outputs are joined one after another; long lines are cut at
    ``LINE_WIDTH`` (160) characters, and a cut diff ends with a line saying how
    many lines were left out.

    >>> print(output_diff(['a\\nb\\n'], ['a\\nc\\n']))
    --- stored
    +++ this run
    @@ -1,2 +1,2 @@
     a
    -b
    +c
    >>> print(output_diff([], ['x\\n' * 30], max_lines=4))
    --- stored
    +++ this run
    @@ -0,0 +1,30 @@
    +x
    … (29 more diff lines)
    """
    old_lines = "".join(t if t.endswith("\n") else t + "\n" for t in stored).splitlines()
    new_lines = "".join(t if t.endswith("\n") else t + "\n" for t in new).splitlines()
    lines = list(difflib.unified_diff(old_lines, new_lines, "stored", "this run", n=1, lineterm=""))
    if len(lines) > max_lines:
        lines = lines[:max_lines] + [f"… ({len(lines) - max_lines} more diff lines)"]
    return "\n".join(_shorten(line) for line in lines)


def _expects_output(src: str) -> bool:
    """A cell whose last statement is an expression (not ending in ``;``) shows something."""
    # IPython magics and shell escapes are not Python; they display nothing themselves.
    lines = [ln for ln in src.splitlines() if not ln.lstrip().startswith(("%", "!"))]
    src = "\n".join(lines)
    try:
        body = ast.parse(src).body
    except SyntaxError:
        return True
    return bool(body) and isinstance(body[-1], ast.Expr) and not src.rstrip().endswith(";")


def code_cells(nb: Any) -> list[int]:
    """Indices in ``nb.cells`` of the code cells that have source: the ones executed, numbered from 1.

    >>> code_cells({'cells': [{'cell_type': 'markdown', 'source': '# T'}, {'cell_type': 'code', 'source': ''},
    ...                       {'cell_type': 'code', 'source': 'x = 1'}]})
    [2]
    """
    return [
        i
        for i, cell in enumerate(nb.get("cells", []))
        if cell.get("cell_type") == "code" and "".join(cell.get("source", "")).strip()
    ]


def _never_executed(nb: Any) -> list[int]:
    return [i for i in code_cells(nb) if nb["cells"][i].get("execution_count") is None]


def stored_problems(nb: dict, *, unexecuted: bool = True) -> list[str]:
    """What is wrong with a notebook's *stored* state, as readers and nbval see it.

    Flags a code cell that was never executed, a cell whose last statement is
    an expression (so it displays something) but which has no stored output
    (outputs stripped), and a stored error not tagged ``raises-exception``.
    With ``unexecuted=False`` never-executed cells are passed over (the
    caller reports them itself).

    >>> stored_problems({'cells': [{'cell_type': 'code', 'source': 'x = 1',
    ...                             'execution_count': None, 'outputs': []}]})
    ['code cell 1 of 1 `x = 1` was never executed']
    >>> stored_problems({'cells': [{'cell_type': 'code', 'source': 'x = 1; x',
    ...                             'execution_count': 1, 'outputs': []}]})
    ['code cell 1 of 1 `x = 1; x` has no stored output']
    """
    problems = []
    code = code_cells(nb)
    for k, i in enumerate(code, 1):
        cell = nb["cells"][i]
        src = "".join(cell.get("source", ""))
        where = cell_label(k, len(code), src)
        if cell.get("execution_count") is None:
            if not unexecuted:
                continue
            problems.append(f"{where} was never executed")
        if not cell.get("outputs") and _expects_output(src):
            problems.append(f"{where} has no stored output")
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error" and "raises-exception" not in cell.get(
                "metadata", {}
            ).get("tags", []):
                problems.append(f"{where} stores an error ({out.get('ename')})")
    return problems


def default_jobs() -> int:
    """Notebooks run at a time by default: one per core this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _client(run: Any, *, timeout: int, cwd: Path | None, on_cell: CellHook | None, path: Path | None) -> Any:
    """An nbclient client for ``run`` (executed in place), reporting code cells to ``on_cell``."""
    from nbclient import NotebookClient

    ipc = Path(tempfile.mkdtemp(prefix="quatsym-kernel-"))
    code = code_cells(run)
    number = {i: k for k, i in enumerate(code, 1)}
    client = NotebookClient(
        run,
        timeout=timeout,
        kernel_name="python3",
        allow_errors=False,
        record_timing=False,  # no wall-clock timestamps in the stored cells
        coalesce_streams=True,  # one stream output per name, however the kernel chunked the text
        resources={"metadata": {"path": str(cwd) if cwd else "."}},
        config=_kernel_config(ipc),
    )
    client.quatsym_ipc = ipc  # type: ignore[attr-defined]  # removed by _cleanup
    client.quatsym_cell = None  # type: ignore[attr-defined]  # index of the cell being executed

    def started(cell: Any, cell_index: int, **_: Any) -> None:
        if cell_index in number:
            client.quatsym_cell = cell_index  # type: ignore[attr-defined]
            if on_cell is not None:
                on_cell(path, number[cell_index], len(code))

    client.on_cell_start = started
    return client


def _kernel_config(ipc: Path) -> Any:
    """The kernel talks to this process over Unix sockets in the private directory ``ipc``.

    With TCP (jupyter_client's default) each new kernel is given five ports
    that were free a moment earlier; another process - another kernel, or an
    outgoing connection given an ephemeral port - can take one first, and the
    kernel then dies before it replies ("Kernel died before replying to
    kernel_info").  Kernels started at the same time by parallel test workers
    or ``--jobs`` made that happen now and then; socket files in a directory
    of this kernel's own cannot collide.  (ZeroMQ has no Unix sockets on
    Windows: there the kernel keeps TCP.)
    """
    from traitlets.config import Config

    if os.name == "nt":  # pragma: no cover - not tested on Windows
        return Config()
    return Config({"KernelManager": {"transport": "ipc", "ip": str(ipc / "kernel")}})


def _cleanup(client: Any) -> None:
    """Remove the kernel's socket directory (its sockets are gone once it has shut down)."""
    shutil.rmtree(client.quatsym_ipc, ignore_errors=True)


def _kernel_options() -> dict:
    """Options for starting the kernel process.

    A non-interactive MPLBACKEND (e.g. Agg, set for headless test runs) would
    reach the kernel and stop figures from being displayed inline, so the
    kernel gets the environment without it (this process's is not changed:
    several kernels may start at once).  The kernel process's own log (e.g. its
    start-up warnings) is not the notebook's output: cell
    output and errors arrive through the kernel's messages, not its stderr.
    """
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    return {"env": env, "stderr": subprocess.DEVNULL}


def execute(nb: Any, *, timeout: int = 300, cwd: Path | None = None, on_cell: CellHook | None = None) -> Any:
    """Execute a copy of ``nb`` (an ``nbformat`` notebook) with nbclient; return it.

    Raises nbclient's error if a cell raises (unless tagged ``raises-exception``).
    """
    run = copy.deepcopy(nb)
    client = _client(run, timeout=timeout, cwd=cwd, on_cell=on_cell, path=None)
    try:
        client.execute(**_kernel_options())
    finally:
        _cleanup(client)
    return run


@dataclass
class NotebookReport:
    """What running one notebook found.

    ``cells`` counts the code cells compared (after an error: those before
    it), ``code_cells`` all code cells.  ``error`` is one line (the cell as
    :meth:`where` names it, the exception); ``error_cell`` is its index in
    ``nb.cells`` and ``traceback`` the kernel's traceback without colour
    codes, shortened.  ``diffs`` maps the index of each cell whose output
    differs to a short unified diff; ``labels`` maps the index of every code
    cell to ``code cell k of n`` and ``first_lines`` to its first source
    line; ``never_executed`` lists the code cells stored without ever having
    been run.  ``failing`` maps the index of each cell that printed a failing
    verdict to their names (``NOT PROVEN``, ``REFUTED``, ``FAILED``, ``NOT below``);
    ``shown_failures`` counts those printed on purpose by cells tagged
    :data:`SHOWS_FAILURE`, and ``unearned_tags`` lists the tagged cells that
    printed none.

    >>> r = NotebookReport(Path('x.ipynb'), labels={4: 'code cell 2 of 3'}, first_lines={4: 'y = 2'})
    >>> r.where(4), r.where(7)
    ('code cell 2 of 3 `y = 2`', 'cell 7')
    """

    path: Path
    seconds: float = 0.0
    cells: int = 0
    matched: int = 0
    mismatched: list = field(default_factory=list)
    error: str | None = None
    error_cell: int | None = None
    traceback: str = ""
    stored: list = field(default_factory=list)
    code_cells: int = 0
    never_executed: list = field(default_factory=list)
    diffs: dict = field(default_factory=dict)
    first_lines: dict = field(default_factory=dict)
    verdicts: dict = field(default_factory=dict)
    executed: object = None
    labels: dict = field(default_factory=dict)
    failing: dict = field(default_factory=dict)
    shown_failures: int = 0
    unearned_tags: list = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """The notebook passed: executed, every output as stored, no failing verdict outside ``shows-failure`` cells."""
        return (
            self.error is None
            and not self.mismatched
            and not self.stored
            and not self.never_executed
            and not self.unearned_tags
            and all(self.verdicts.get(kind, 0) == 0 for kind in FAILING_VERDICTS)
        )

    def where(self, i: int) -> str:
        """Cell ``i`` of ``nb.cells`` as a reader finds it: ``code cell k of n `first line```."""
        label = self.labels.get(i)
        if label is None:
            return f"cell {i}"
        line = self.first_lines.get(i, "")
        return f"{label} `{line}`" if line else label


def _traceback_excerpt(lines: Sequence[str], limit: int = TRACEBACK_LINES) -> str:
    """The kernel's traceback without colours, rules and blank lines; its middle cut if long."""
    text = strip_ansi("\n".join(lines))
    kept = [ln.rstrip() for ln in text.splitlines() if ln.strip() and set(ln.strip()) != {"-"}]
    if len(kept) > limit:
        head, tail = limit // 2, limit - limit // 2 - 1
        kept = kept[:head] + [f"… ({len(kept) - head - tail} lines)"] + kept[-tail:]
    return "\n".join(_shorten(ln) for ln in kept)


def _record_error(report: NotebookReport, exc: Exception, run: Any, cell_index: int | None,
                  timeout: int) -> None:
    """Fill ``report.error`` (one line), ``error_cell`` and ``traceback`` from an execution error."""
    from nbclient.exceptions import CellExecutionError, CellTimeoutError

    where = ""
    if cell_index is not None:
        report.error_cell = cell_index
        where = f"{report.where(cell_index)}: "
    if isinstance(exc, CellTimeoutError):
        what = f"timed out: the cell ran longer than the limit of {timeout} s per cell (--timeout)"
    elif isinstance(exc, CellExecutionError):
        what = exc.ename + (f": {exc.evalue}" if exc.evalue else "")
        outputs = run.cells[cell_index].outputs if cell_index is not None else []
        tb = [ln for out in outputs if out.get("output_type") == "error" for ln in out.get("traceback", [])]
        report.traceback = _traceback_excerpt(tb)
    else:  # a timeout, a dead kernel, a kernel that did not start
        lines = strip_ansi(str(exc)).strip().splitlines()
        what = f"{type(exc).__name__}: {lines[-1] if lines else ''}".rstrip(": ")
    what = " ".join(strip_ansi(what).split())
    report.error = _shorten(where + what, 300)


async def _run(path: Path, *, timeout: int, on_cell: CellHook | None) -> tuple[Any, Any, NotebookReport]:
    """Read ``path`` and execute a copy: ``(stored, run, report)``; errors go into the report."""
    import nbformat

    report = NotebookReport(Path(path))
    try:
        nb = nbformat.read(path, as_version=4)
    except Exception as exc:  # not JSON, not a notebook
        report.error = _shorten(f"cannot read {path}: {type(exc).__name__}: {' '.join(str(exc).split())}", 300)
        return None, None, report
    report.code_cells = len(code_cells(nb))
    report.labels = _number_cells(nb)
    report.first_lines = {i: first_line("".join(nb.cells[i].source)) for i in report.labels}
    refused = not_python(nb)
    if refused is not None:
        report.error = f"not run: {refused} (quatsym runs Python notebooks only)"
        return nb, None, report
    run = copy.deepcopy(nb)
    client = _client(run, timeout=timeout, cwd=Path(path).parent, on_cell=on_cell, path=Path(path))
    start = time.perf_counter()
    try:
        await client.async_execute(**_kernel_options())
    except Exception as exc:  # the kernel's error, reported, not raised
        _record_error(report, exc, run, client.quatsym_cell, timeout)
    else:
        report.executed = run
    finally:
        _cleanup(client)
    report.seconds = time.perf_counter() - start
    return nb, run, report


async def _check(path: Path, *, timeout: int, sanitizers: Sequence[tuple[re.Pattern, str]],
                 on_cell: CellHook | None) -> NotebookReport:
    nb, run, report = await _run(path, timeout=timeout, on_cell=on_cell)
    if nb is None or run is None:
        return report
    report.stored = stored_problems(nb, unexecuted=False)
    report.never_executed = _never_executed(nb)
    verdicts = dict.fromkeys(_VERDICTS, 0)
    # After an error, the cells before the one that raised are still compared.
    compared = [i for i in code_cells(nb) if report.error is None or (report.error_cell or 0) > i]
    for i in compared:
        report.cells += 1
        ignore = "NBVAL_IGNORE_OUTPUT" in "".join(nb.cells[i].source)
        old_texts, new_texts = cell_texts(nb.cells[i], sanitizers), cell_texts(run.cells[i], sanitizers)
        shows_failure = SHOWS_FAILURE in nb.cells[i].get("metadata", {}).get("tags", [])
        failed_here = []
        for k, rx in _VERDICTS.items():
            found = sum(len(rx.findall(t)) for t in new_texts)
            if k in FAILING_VERDICTS and found:
                failed_here.append(FAILING_VERDICTS[k])
                if shows_failure:
                    report.shown_failures += found
                    continue
            verdicts[k] += found
        if failed_here and not shows_failure:
            report.failing[i] = failed_here
        if shows_failure and not failed_here:
            report.unearned_tags.append(i)
        if ignore or old_texts == new_texts:
            report.matched += 1
        else:
            report.mismatched.append(i)
            if i not in report.never_executed:
                report.diffs[i] = output_diff(old_texts, new_texts)
    report.verdicts = verdicts
    return report


async def _gather(jobs: int, factories: Sequence[Callable[[], Awaitable[Any]]],
                  on_done: Callable[[int, Any], None] | None) -> list:
    """Run the coroutine factories ``jobs`` at a time; results in order, ``on_done(i, r)`` as each ends."""
    semaphore = asyncio.Semaphore(max(1, jobs))

    async def one(i: int, factory: Callable[[], Awaitable[Any]]) -> Any:
        async with semaphore:
            result = await factory()
        if on_done is not None:
            on_done(i, result)
        return result

    return await asyncio.gather(*(one(i, f) for i, f in enumerate(factories)))


def check_notebooks(
    paths: Sequence[Path],
    *,
    jobs: int | None = None,
    timeout: int = 300,
    sanitizers: Sequence[tuple[re.Pattern, str]] = (),
    on_cell: CellHook | None = None,
    on_done: Callable[[int, NotebookReport], None] | None = None,
) -> list[NotebookReport]:
    """Execute and check ``paths``, ``jobs`` at a time (default :func:`default_jobs`), one kernel each.

    Returns the reports in the order of ``paths``; ``on_done(i, report)`` is
    called as each notebook finishes (in any order), ``on_cell(path, k, n)``
    as code cell ``k`` of ``n`` starts.
    """
    factories = [
        lambda p=p: _check(Path(p), timeout=timeout, sanitizers=sanitizers, on_cell=on_cell) for p in paths
    ]
    return asyncio.run(_gather(jobs or default_jobs(), factories, on_done))


def check_notebook(path: Path, *, timeout: int = 300, sanitizers: Sequence[tuple[re.Pattern, str]] = (),
                   on_cell: CellHook | None = None) -> NotebookReport:
    """Execute ``path`` and compare each code cell's text output with the stored one."""
    return check_notebooks([path], jobs=1, timeout=timeout, sanitizers=sanitizers, on_cell=on_cell)[0]


async def _execute_file(path: Path, *, timeout: int, on_cell: CellHook | None) -> NotebookReport:
    """Restart-and-run-all of one file: the new outputs are written only if every cell ran."""
    import nbformat

    _, run, report = await _run(path, timeout=timeout, on_cell=on_cell)
    if report.error is None:
        nbformat.write(run, path)
    return report


def execute_notebooks(
    paths: Sequence[Path],
    *,
    jobs: int | None = None,
    timeout: int = 300,
    on_cell: CellHook | None = None,
    on_done: Callable[[int, NotebookReport], None] | None = None,
) -> list[NotebookReport]:
    """Run each notebook in a fresh kernel and store its new outputs in the file (``quatsym execute``).

    A notebook with a cell that raises is left unchanged on disk; its report
    has the error.  Runs ``jobs`` at a time; reports in the order of ``paths``.
    """
    factories = [lambda p=p: _execute_file(Path(p), timeout=timeout, on_cell=on_cell) for p in paths]
    return asyncio.run(_gather(jobs or default_jobs(), factories, on_done))
