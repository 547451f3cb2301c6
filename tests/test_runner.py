"""Tests for quatsym.tools.runner, on small generated notebooks (the command's messages: test_cli.py)."""

from pathlib import Path

import nbformat
import pytest
from _notebooks import executed_demo, stored
from _notebooks import notebook as _notebook

from quatsym.tools import runner


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """One executed notebook, shared (starting a kernel costs about a second)."""
    return executed_demo(tmp_path_factory.mktemp("nb"))


def test_stored_problems_flags_unexecuted_missing_and_errors():
    nb = _notebook("1 + 1", "x = 1", "")
    nb.cells[1].execution_count = 1
    problems = runner.stored_problems(nb)
    assert problems == ["code cell 1 of 2 `1 + 1` was never executed", "code cell 1 of 2 `1 + 1` has no stored output"]
    nb.cells[1].outputs = [nbformat.v4.new_output("error", ename="ZeroDivisionError", evalue="", traceback=[])]
    assert "code cell 2 of 2 `x = 1` stores an error (ZeroDivisionError)" in runner.stored_problems(nb)
    nb.cells[1].metadata["tags"] = ["raises-exception"]
    assert not any("stores an error" in p for p in runner.stored_problems(nb))


def test_executed_notebook_passes_its_own_check(executed):
    sanitizers = runner.load_sanitizers(executed.parent / "sanitize.cfg")
    report = runner.check_notebook(executed, sanitizers=sanitizers)
    assert report.ok, report
    assert report.cells == 4 and report.matched == 4
    assert report.verdicts["proven"] == 1 and report.verdicts["not_proven"] == 0


def test_changed_output_is_a_mismatch(executed, tmp_path):
    nb = nbformat.read(executed, as_version=4)
    nb.cells[1].outputs[0]["data"]["text/plain"] = "PROVEN: something else"
    path = tmp_path / "changed.ipynb"
    nbformat.write(nb, path)
    sanitizers = runner.load_sanitizers(executed.parent / "sanitize.cfg")
    report = runner.check_notebook(path, sanitizers=sanitizers)
    assert not report.ok and report.mismatched == [1]


def test_refuted_verdict_fails_the_notebook(tmp_path):
    nb = _notebook("import quatsym as qs, sympy as sp\nx = sp.Symbol('x')\nqs.prove_zero(x)")
    path = tmp_path / "false_claim.ipynb"
    nbformat.write(runner.execute(nb, cwd=tmp_path), path)
    report = runner.check_notebook(path)
    assert report.verdicts["refuted"] == 1 and report.verdicts["proven"] == 0 and not report.ok


def test_not_proven_verdict_fails_the_notebook(tmp_path):
    # Γ(x + 1) = xΓ(x) is true, but beyond the engine: undecided, and that fails a notebook too
    nb = _notebook("import quatsym as qs, sympy as sp\nx = sp.Symbol('x')\n"
                   "qs.prove_zero(sp.gamma(x + 1) - x * sp.gamma(x))")
    path = tmp_path / "undecided.ipynb"
    nbformat.write(runner.execute(nb, cwd=tmp_path), path)
    report = runner.check_notebook(path)
    assert report.verdicts["not_proven"] == 1 and not report.ok


def test_a_trivial_verdict_is_counted_apart_and_does_not_fail(tmp_path):
    nb = _notebook("import quatsym as qs, sympy as sp\nx = sp.Symbol('x')\nqs.prove_zero(x / x - 1)")
    path = tmp_path / "trivial.ipynb"
    nbformat.write(runner.execute(nb, cwd=tmp_path), path)
    report = runner.check_notebook(path)
    assert report.verdicts["trivial"] == 1 and report.verdicts["proven"] == 0 and report.ok, report


def test_find_notebooks_sorted(tmp_path):
    for name in ["02_b.ipynb", "00_a.ipynb", "10_c.ipynb"]:
        (tmp_path / name).write_text("{}")
    assert [p.name for p in runner.find_notebooks([tmp_path])] == ["00_a.ipynb", "02_b.ipynb", "10_c.ipynb"]
    again = runner.find_notebooks([tmp_path / "10_c.ipynb", tmp_path, tmp_path / "00_a.ipynb"])
    assert [p.name for p in again] == ["10_c.ipynb", "00_a.ipynb", "02_b.ipynb"]  # each once, first mention


def test_split_stream_chunks_compare_equal():
    one = {"outputs": [{"output_type": "stream", "name": "stdout", "text": "a\nb\n"}]}
    two = {"outputs": [{"output_type": "stream", "name": "stdout", "text": "a\n"},
                       {"output_type": "stream", "name": "stdout", "text": "b\n"}]}
    assert runner.cell_texts(one) == runner.cell_texts(two) == ["a\nb\n"]
    err = {"outputs": [{"output_type": "stream", "name": "stdout", "text": "a\n"},
                       {"output_type": "stream", "name": "stderr", "text": "b\n"}]}
    assert runner.cell_texts(err) == ["a\n", "b\n"]


def test_error_names_the_cell_and_keeps_the_cells_before_it(tmp_path):
    nb = stored(_notebook("x = 1\nprint(x)"), "1\n")
    nb.cells += _notebook("import math\n\nassert x == 2, 'x is not 2'", "print('never reached')").cells
    path = tmp_path / "fails.ipynb"
    nbformat.write(nb, path)
    report = runner.check_notebook(path)
    assert report.error == "code cell 2 of 3 `import math`: AssertionError: x is not 2"
    assert report.error_cell == 1 and report.executed is None
    assert "----> 3 assert x == 2, 'x is not 2'" in report.traceback
    assert "\x1b" not in report.traceback + report.error
    # the cell before the error ran and matched; the one after it never ran
    assert (report.cells, report.matched) == (1, 1)


def test_never_executed_cells_are_listed_not_diffed(tmp_path):
    path = tmp_path / "fresh.ipynb"
    nbformat.write(_notebook("1 + 1", "x = 2"), path)
    report = runner.check_notebook(path)
    assert report.never_executed == [0, 1] and report.code_cells == 2
    assert report.stored == [] and report.diffs == {} and not report.ok


def test_stale_output_gets_a_diff_and_the_first_source_line(executed, tmp_path):
    nb = nbformat.read(executed, as_version=4)
    nb.cells[2].outputs[0]["text"] = "stale text\n"
    path = tmp_path / "stale.ipynb"
    nbformat.write(nb, path)
    sanitizers = runner.load_sanitizers(executed.parent / "sanitize.cfg")
    report = runner.check_notebook(path, sanitizers=sanitizers)
    assert report.mismatched == [2] and report.first_lines[2] == "print(hex(id(x)))"
    assert report.where(2) == "code cell 3 of 4 `print(hex(id(x)))`"
    assert report.diffs[2].splitlines()[-2:] == ["-stale text", "+ADDR"]


def test_unreadable_notebook_is_an_error_not_an_exception(tmp_path):
    path = tmp_path / "broken.ipynb"
    path.write_text("{not json")
    report = runner.check_notebook(path)
    assert report.error.startswith(f"cannot read {path}: ") and not report.ok


def test_parallel_reports_come_in_notebook_order(tmp_path):
    slow, fast, flag = tmp_path / "00_slow.ipynb", tmp_path / "01_fast.ipynb", tmp_path / "fast-ran"
    # The slow notebook waits until the fast one has run (up to 60 s: if the two did not run at
    # once it fails), then 2 s more for the fast kernel's shutdown: an order that does not
    # depend on how quickly kernels start on a loaded machine.
    wait = (f"import pathlib, time\nflag = pathlib.Path({str(flag)!r})\nfor _ in range(1200):\n"
            "    if flag.exists():\n        break\n    time.sleep(0.05)\nassert flag.exists()\n"
            "time.sleep(2)\nprint('slept')")
    nbformat.write(stored(_notebook(wait), "slept\n"), slow)
    touch = f"import pathlib\npathlib.Path({str(flag)!r}).touch()\nprint('fast')"
    nbformat.write(stored(_notebook(touch), "fast\n"), fast)
    finished, cells = [], []
    reports = runner.check_notebooks(
        [slow, fast],
        jobs=2,
        on_done=lambda i, rep: finished.append(i),
        on_cell=lambda path, k, n: cells.append((path.name, k, n)),
    )
    assert [r.path for r in reports] == [slow, fast] and all(r.ok for r in reports)
    assert finished == [1, 0]  # the fast one ended first: both ran at once
    assert sorted(cells) == [("00_slow.ipynb", 1, 1), ("01_fast.ipynb", 1, 1)]


def test_kernels_use_unix_sockets_in_a_directory_removed_afterwards(tmp_path):
    """No TCP ports to collide on when kernels start at once; nothing left behind in the temp folder."""
    nb = _notebook(
        "import json, ipykernel.connect\n"
        "info = json.load(open(ipykernel.connect.get_connection_file()))\n"
        "print(info['transport'], info['ip'])"
    )
    transport, ip = runner.execute(nb, cwd=tmp_path).cells[0].outputs[0]["text"].split()
    sockets = Path(ip).parent
    assert transport == "ipc" and sockets.name.startswith("quatsym-kernel-")
    assert not sockets.exists()


def test_stream_chunks_are_stored_as_one_output(tmp_path):
    """However the kernel chunks a cell's printing, the stored cell has one stdout output (stable diffs)."""
    nb = _notebook("import sys, time\nprint('a', flush=True)\ntime.sleep(0.2)\nprint('b')\nsys.stdout.flush()")
    outputs = runner.execute(nb, cwd=tmp_path).cells[0].outputs
    assert [(o["output_type"], o["name"], o["text"]) for o in outputs] == [("stream", "stdout", "a\nb\n")]


def test_cells_are_numbered_among_the_code_cells_as_a_reader_counts_them(tmp_path):
    nb = _notebook("x = 1", "", "assert x == 2")
    nb.cells.insert(0, nbformat.v4.new_markdown_cell("# Title"))
    path = tmp_path / "numbered.ipynb"
    nbformat.write(stored(nb, "", "", "", ""), path)
    report = runner.check_notebook(path)
    # cell 3 of nb.cells is empty (not executed, not counted): the assert is code cell 2 of 2
    assert report.labels == {1: "code cell 1 of 2", 3: "code cell 2 of 2"}
    assert report.error == "code cell 2 of 2 `assert x == 2`: AssertionError"
    seen = []
    runner.check_notebook(path, on_cell=lambda p, k, n: seen.append((k, n)))
    assert seen == [(1, 2), (2, 2)]  # the progress counts the same way


def _run_cell(tmp_path, source, tags=()):
    nb = _notebook(source)
    nb.cells[0].metadata["tags"] = list(tags)
    path = tmp_path / "verdict.ipynb"
    nbformat.write(runner.execute(nb, cwd=tmp_path), path)
    return runner.check_notebook(path)


def test_a_bound_that_does_not_hold_fails_the_notebook_naming_the_cell(tmp_path):
    report = _run_cell(tmp_path, "import quatsym as qs\nprint('spread', qs.bound(3e-11, 1e-13))")
    assert report.verdicts["bound_exceeded"] == 1 and not report.ok
    assert report.failing == {0: ["NOT below"]}
    assert report.where(0) == "code cell 1 of 1 `import quatsym as qs`"
    held = _run_cell(tmp_path, "import quatsym as qs\nprint('spread', qs.bound(3e-16, 1e-13))")
    assert held.ok and held.verdicts["bound_exceeded"] == 0


def test_a_failing_witness_names_its_cell(tmp_path):
    source = ("import quatsym as qs, sympy as sp\nt = sp.Symbol('t', real=True)\n"
              "qs.witness(sp.sin(t) - t, {t: qs.Uniform(-1, 1)})")
    report = _run_cell(tmp_path, source)
    assert report.failing == {0: ["FAILED", "NOT below"]} and not report.ok


def test_a_cell_tagged_shows_failure_may_print_a_false_claim(tmp_path):
    source = "import quatsym as qs, sympy as sp\nx = sp.Symbol('x')\nqs.prove_zero(x, claim='x = 0')"
    report = _run_cell(tmp_path, source, tags=[runner.SHOWS_FAILURE])
    assert report.ok, report
    assert report.shown_failures == 1 and report.verdicts["refuted"] == 0 and report.failing == {}
    assert not _run_cell(tmp_path, source).ok  # the same cell untagged fails


def test_the_shows_failure_tag_must_be_earned(tmp_path):
    report = _run_cell(tmp_path, "print('all is well')", tags=[runner.SHOWS_FAILURE])
    assert report.unearned_tags == [0] and not report.ok


def test_a_notebook_in_another_language_is_refused_not_run(tmp_path):
    nb = stored(_notebook("cat('hello')"), "hello\n")
    nb.metadata["kernelspec"] = {"name": "ir", "display_name": "R", "language": "R"}
    path = tmp_path / "r.ipynb"
    nbformat.write(nb, path)
    report = runner.check_notebook(path)
    assert report.error == "not run: its kernel is 'ir' (R), not Python (quatsym runs Python notebooks only)"
    assert report.cells == 0 and not report.ok


def test_a_cell_timeout_names_the_cell_and_the_limit(tmp_path):
    nb = stored(_notebook("x = 1", "import time\ntime.sleep(30)"), "", "")
    path = tmp_path / "slow.ipynb"
    nbformat.write(nb, path)
    report = runner.check_notebook(path, timeout=2)
    assert report.error == ("code cell 2 of 2 `import time`: timed out: the cell ran longer than the "
                            "limit of 2 s per cell (--timeout)")
    assert report.error_cell == 1 and not report.ok


def test_sanitize_cfg_masks_only_addresses_and_timings():
    """Roundoff is printed as bounds (quatsym.bound), not masked: the one sanitize file stays small."""
    cfg = Path(__file__).resolve().parents[1] / "notebooks" / "sanitize.cfg"
    rules = runner.load_sanitizers(cfg)
    text = "at 0x7f3a, 0.25 s elapsed"
    for rx, rep in rules:
        text = rx.sub(rep, text)
    assert text == "at 0xADDRESS, TIME elapsed" and len(rules) == 2
    assert all(rx.sub(rep, "max error 8.1e-16") == "max error 8.1e-16" for rx, rep in rules)


def test_nbval_verify_and_the_book_share_one_normalization():
    """make test's nbval reads the file verify uses by default, and parses it to the same rules."""
    from nbval.plugin import get_sanitize_patterns

    root = Path(__file__).resolve().parents[1]
    cfg = root / "notebooks" / "sanitize.cfg"
    assert "--nbval-sanitize-with notebooks/sanitize.cfg" in (root / "Makefile").read_text()
    ours = [(rx.pattern, rep) for rx, rep in runner.load_sanitizers(cfg)]
    assert ours == get_sanitize_patterns(cfg.read_text(encoding="utf-8"))
    # the book shows the runner's verdict: it has no comparison of its own
    assert "cell_texts" not in (root / "quatsym" / "tools" / "book.py").read_text()
