"""The messages of the `quatsym` command (quatsym.tools.cli), on small generated notebooks."""

import io
import os
import subprocess
import sys

import nbformat
import pytest
from _notebooks import executed_demo, notebook, stored

import quatsym
from quatsym.tools import cli, runner

EXTRA = "pip install 'quatsym[notebooks]'"


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """One executed notebook, shared (starting a kernel costs about a second)."""
    return executed_demo(tmp_path_factory.mktemp("nb"))


def _one_line(err: str) -> str:
    assert err.endswith("\n") and err.count("\n") == 1 and "Traceback" not in err, err
    return err.strip()


def _python_m_quatsym(*args, block=()):
    """Run ``python -m quatsym ARGS`` with the modules in ``block`` made unimportable."""
    code = (
        "import sys, runpy\n"
        f"for name in {tuple(block)!r}: sys.modules[name] = None\n"
        f"sys.argv = ['quatsym', *{list(args)!r}]\n"
        "runpy.run_module('quatsym', run_name='__main__', alter_sys=True)\n"
    )
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)


def test_version(capsys):
    with pytest.raises(SystemExit) as exit_:
        cli.main(["--version"])
    assert exit_.value.code == 0
    assert capsys.readouterr().out == f"quatsym {quatsym.__version__}\n"


def test_python_dash_m_quatsym_is_the_command():
    done = subprocess.run([sys.executable, "-m", "quatsym", "--version"], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout == f"quatsym {quatsym.__version__}\n"
    done = subprocess.run([sys.executable, "-m", "quatsym", "verify", "missing.ipynb"], capture_output=True, text=True)
    assert done.returncode == 2
    assert _one_line(done.stderr) == "quatsym verify: no notebook at missing.ipynb"


@pytest.mark.parametrize("command", ["verify", "execute"])
def test_without_the_notebooks_extra_every_command_names_it(command, monkeypatch, capsys):
    for name in ("nbformat", "nbclient"):
        monkeypatch.setitem(sys.modules, name, None)
    assert cli.main([command, "any.ipynb"]) == 2  # checked before the file
    line = _one_line(capsys.readouterr().err)
    assert line == (
        f"quatsym {command}: executing notebooks needs the notebooks extra "
        f"(missing: nbformat, nbclient); install it with: {EXTRA}"
    )


def test_book_without_the_docs_extra_names_it(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "sphinx", None)
    assert cli.main(["verify", "--book", "book", "any.ipynb"]) == 2
    line = _one_line(capsys.readouterr().err)
    assert line.startswith("quatsym verify --book: building the book needs the docs extra (missing: sphinx")
    assert line.endswith("); install it with: pip install 'quatsym[docs]'")


def test_without_the_notebooks_extra_in_a_fresh_process():
    done = _python_m_quatsym("verify", block=("nbformat", "nbclient", "ipykernel"))
    assert done.returncode == 2 and done.stdout == ""
    assert _one_line(done.stderr).endswith(f"install it with: {EXTRA}")
    # --version needs nothing from the extra
    done = _python_m_quatsym("--version", block=("nbformat", "nbclient", "ipykernel"))
    assert done.returncode == 0 and done.stdout == f"quatsym {quatsym.__version__}\n"


@pytest.mark.parametrize("command", ["verify", "execute"])
def test_missing_file_is_one_line(command, capsys, tmp_path):
    assert cli.main([command, str(tmp_path / "nb.ipynb")]) == 2
    assert _one_line(capsys.readouterr().err) == f"quatsym {command}: no notebook at {tmp_path / 'nb.ipynb'}"
    (tmp_path / "notes.txt").write_text("")
    assert cli.main([command, str(tmp_path / "notes.txt")]) == 2
    assert _one_line(capsys.readouterr().err) == (
        f"quatsym {command}: {tmp_path / 'notes.txt'} is not a notebook (.ipynb) or a folder"
    )
    assert cli.main([command, str(tmp_path)]) == 2
    assert _one_line(capsys.readouterr().err) == f"quatsym {command}: no notebooks found in {tmp_path}"


def test_jobs_must_be_a_positive_number(capsys):
    with pytest.raises(SystemExit) as exit_:
        cli.main(["verify", "-j", "0"])
    assert exit_.value.code == 2
    assert "argument -j/--jobs: expected at least 1 notebook at a time, got 0" in capsys.readouterr().err


@pytest.mark.parametrize("value", ["0", "-5"])
def test_timeout_must_be_a_positive_number(value, capsys):
    for command in ("verify", "execute"):
        with pytest.raises(SystemExit) as exit_:
            cli.main([command, "--timeout", value, "x.ipynb"])
        assert exit_.value.code == 2
        assert f"argument --timeout: expected at least 1 second per cell, got {value}" in capsys.readouterr().err


def test_verify_without_arguments_outside_a_clone_says_what_to_pass(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert cli.main(["verify"]) == 2
    line = _one_line(capsys.readouterr().err)
    assert line == ("quatsym verify: no notebooks/ folder here (the default, in a clone of quatsym); "
                    "pass the notebooks or folders to check: quatsym verify PATH ...")


@pytest.mark.parametrize("args", [[], ["verify"], ["execute"]])
def test_help_is_plain_text_and_states_the_pass_rule(args, capsys):
    with pytest.raises(SystemExit):
        cli.main([*args, "--help"])
    text = capsys.readouterr().out
    assert "``" not in text and ":func:" not in text and ":class:" not in text and ":data:" not in text
    if args == ["verify"]:
        flat = " ".join(text.split())
        assert cli.PASS_RULE in flat
        assert "NOT PROVEN" in flat and "REFUTED" in flat and "TRIVIAL" in flat and "shows-failure" in flat


def test_a_failing_verdict_names_the_cell_that_printed_it(tmp_path, capsys):
    nb = notebook("import quatsym as qs, sympy as sp\nx = sp.Symbol('x')", "qs.prove_zero(x, claim='x = 0')")
    path = tmp_path / "false.ipynb"
    nbformat.write(runner.execute(nb, cwd=tmp_path), path)
    assert cli.main(["verify", str(path)]) == 1
    out = capsys.readouterr().out
    assert "    code cell 2 of 2 `qs.prove_zero(x, claim='x = 0')`: printed REFUTED\n" in out
    assert "claims 0 proven, 0 trivial (built as 0 = 0, not counted as proven), 0 not proven, 1 refuted" in out
    nb.cells[1].metadata["tags"] = [runner.SHOWS_FAILURE]
    nbformat.write(runner.execute(nb, cwd=tmp_path), path)
    assert cli.main(["verify", str(path)]) == 0
    assert "1 shown failing on purpose)" in capsys.readouterr().out


def test_a_notebook_in_another_language_is_refused_with_its_kernel(tmp_path, capsys):
    nb = stored(notebook("cat('hi')"), "hi\n")
    nb.metadata["kernelspec"] = {"name": "ir", "display_name": "R", "language": "R"}
    path = tmp_path / "r.ipynb"
    nbformat.write(nb, path)
    assert cli.main(["verify", str(path)]) == 1
    assert ("    error: not run: its kernel is 'ir' (R), not Python (quatsym runs Python notebooks only)\n"
            in capsys.readouterr().out)


def test_verify_passes_with_a_summary_and_no_status_line_off_a_terminal(executed, capsys):
    assert cli.main(["verify", str(executed.parent)]) == 0
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert lines[0] == "quatsym verify: 1 notebook, 1 at a time"
    assert lines[1].startswith("[1/1] 01_demo.ipynb ... ok (") and lines[1].endswith(
        "s; 4 of 4 code cells match; 1 proven, 0 witnessed)"
    )
    assert lines[-1].startswith("summary: 1 notebook run, 1 passed, 0 failed; code cells 4 matched, 0 differed; ")
    assert captured.err == ""  # capsys is not a terminal: no progress line


def test_never_executed_notebook_says_run_execute_first(tmp_path, capsys):
    path = tmp_path / "fresh.ipynb"
    nbformat.write(notebook("1 + 1", "x = 2"), path)
    assert cli.main(["verify", str(path)]) == 1
    out = capsys.readouterr().out
    assert f"    never executed: run `quatsym execute {path}` first\n" in out
    assert "output differs" not in out and "stored notebook" not in out


def test_partly_executed_notebook_names_the_cells(executed, tmp_path, capsys):
    nb = nbformat.read(executed, as_version=4)
    nb.cells.append(nbformat.v4.new_code_cell("y = 1"))
    path = tmp_path / "partly.ipynb"
    nbformat.write(nb, path)
    assert cli.main(["verify", "--sanitize", str(executed.parent / "sanitize.cfg"), str(path)]) == 1
    out = capsys.readouterr().out
    assert f"    code cell 5 of 5 never executed: run `quatsym execute {path}` first\n" in out


def test_failure_names_the_cell_and_shows_the_error_without_colours(tmp_path, capsys):
    path = tmp_path / "fails.ipynb"
    nbformat.write(notebook("x = 1", "# the check\nassert x == 2, 'x is not 2'"), path)
    assert cli.main(["verify", str(path)]) == 1
    out = capsys.readouterr().out
    assert "\x1b" not in out
    assert "1 of 1 code cell matches before the error" in out
    assert "    error in code cell 2 of 2 `# the check`: AssertionError: x is not 2\n" in out
    assert "      ----> 2 assert x == 2, 'x is not 2'\n" in out


def test_stale_output_is_shown_as_a_diff(executed, tmp_path, capsys):
    nb = nbformat.read(executed, as_version=4)
    nb.cells[2].outputs[0]["text"] = "stale text\n"
    path = tmp_path / "stale.ipynb"
    nbformat.write(nb, path)
    assert cli.main(["verify", "--sanitize", str(executed.parent / "sanitize.cfg"), str(path)]) == 1
    out = capsys.readouterr().out
    assert (
        "    code cell 3 of 4 `print(hex(id(x)))`: output differs from the stored output\n"
        "      --- stored\n      +++ this run\n      @@ -1 +1 @@\n      -stale text\n      +ADDR\n"
    ) in out


def test_many_differing_cells_are_cut_after_a_few_diffs(tmp_path):
    cells = list(range(10, 10 + cli.MAX_DIFFS + 3))
    report = runner.NotebookReport(
        tmp_path / "n.ipynb",
        cells=20,
        matched=20 - len(cells),
        mismatched=cells,
        diffs={i: "-a\n+b" for i in cells},
        first_lines={i: f"cell_{i}()" for i in cells},
        labels={i: f"code cell {i + 1} of 40" for i in range(40)},
        verdicts={},
    )
    lines = cli.report_lines(1, 1, report)
    assert sum("output differs" in line for line in lines) == cli.MAX_DIFFS
    assert lines[1] == "    code cell 11 of 40 `cell_10()`: output differs from the stored output"
    assert lines[-1] == "    … and 3 more cells differ: code cell 16 of 40, code cell 17 of 40, code cell 18 of 40"


def test_execute_stores_outputs_and_leaves_a_failing_notebook_alone(tmp_path, capsys):
    good, bad = tmp_path / "good.ipynb", tmp_path / "bad.ipynb"
    nbformat.write(notebook("6 * 7"), good)
    nbformat.write(notebook("x = 0", "1 / x"), bad)
    before = bad.read_text()
    assert cli.main(["execute", str(good), str(bad)]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(f"{good}: executed in ") and out[0].endswith(" s (1 code cell), outputs stored")
    assert out[1] == (f"{bad}: FAILED, file left unchanged; error in code cell 2 of 2 `1 / x`: "
                      "ZeroDivisionError: division by zero")
    assert "----> 1 1 / x" in "\n".join(out[2:])
    assert bad.read_text() == before
    assert nbformat.read(good, as_version=4).cells[0].outputs[0]["data"]["text/plain"] == "42"


def test_unreadable_notebook(tmp_path, capsys):
    path = tmp_path / "broken.ipynb"
    path.write_text("{not json")
    assert cli.main(["verify", str(path)]) == 1
    assert f"    error: cannot read {path}: " in capsys.readouterr().out


def test_parallel_lines_keep_notebook_order(tmp_path, capsys):
    slow = stored(notebook("import time\ntime.sleep(1.5)\nprint('slept')"), "slept\n")
    nbformat.write(slow, tmp_path / "00_slow.ipynb")
    nbformat.write(stored(notebook("print('fast')"), "fast\n"), tmp_path / "01_fast.ipynb")
    assert cli.main(["verify", "-j", "2", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "quatsym verify: 2 notebooks, 2 at a time" in out
    assert out.index("[1/2] 00_slow.ipynb ... ok") < out.index("[2/2] 01_fast.ipynb ... ok")


def test_progress_line_on_a_terminal():
    stream = io.StringIO()
    progress = cli.Progress(8, stream=stream, enabled=True, width=200)
    progress.cell(3, "05_circle_cases.ipynb", 12, 40)
    assert stream.getvalue() == "\r\x1b[K[3/8] 05_circle_cases.ipynb code cell 12 of 40"
    progress.cell(4, "06_circular_blending.ipynb", 3, 44)
    assert stream.getvalue().endswith(
        "\r\x1b[K[3/8] 05_circle_cases.ipynb code cell 12 of 40 · [4/8] 06_circular_blending.ipynb code cell 3 of 44"
    )
    progress.done(3)
    progress.clear()
    assert stream.getvalue().endswith("\r\x1b[K")
    progress.width = 20
    progress.cell(4, "06_circular_blending.ipynb", 4, 44)
    assert stream.getvalue().endswith("\r\x1b[K[4/8] 06_circular_b…")
    quiet = io.StringIO()
    off = cli.Progress(8, stream=quiet, enabled=False)
    off.cell(3, "05_circle_cases.ipynb", 12, 40)
    off.clear()
    assert quiet.getvalue() == ""


def test_progress_in_a_real_terminal(tmp_path):
    path = tmp_path / "slow.ipynb"
    nap = "time.sleep(0.5)\nprint('slept')"
    nbformat.write(stored(notebook("import time", nap, nap), "", "slept\n", "slept\n"), path)
    leader, follower = os.openpty()
    proc = subprocess.Popen(
        [sys.executable, "-m", "quatsym", "verify", str(path)],
        stdin=subprocess.DEVNULL,
        stdout=follower,
        stderr=follower,
    )
    os.close(follower)
    seen = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the terminal closed with the process
            break
        if not chunk:
            break
        seen += chunk
    os.close(leader)
    assert proc.wait(timeout=60) == 0
    text = seen.decode()
    assert "\r\x1b[K[1/1] slow.ipynb code cell 2 of 3" in text and "\r\x1b[K[1/1] slow.ipynb code cell 3 of 3" in text
    assert "[1/1] slow.ipynb ... ok" in text
