"""No stored notebook output prints a roundoff-level figure raw: they print as bounds (quatsym.bound).

A raw residual such as ``8.1e-16`` differs in its last digits between CPUs,
math libraries and numpy's SIMD kernels, so a stored output holding one passes
``quatsym verify`` only on the machine that made it.  The rule
(:data:`RAW_ROUNDOFF`): a mantissa with decimals and an exponent ≤ −8 that is
not written as a bound (right after ``<``, ``≤``, ``~`` or ``≈``).  It is the
rule of the project's before-stop hook, applied to every text output: streams,
every ``text/*`` representation of a result or display, and error messages.
"""

import json
import re
from pathlib import Path

import pytest

from quatsym.tools.runner import COMPARED, cell_label, code_cells, find_notebooks

NOTEBOOKS = find_notebooks([Path(__file__).resolve().parent.parent / "notebooks"])

#: A raw roundoff-level figure: d.ddde-NN with NN ≥ 8, not right after a bound sign.
RAW_ROUNDOFF = re.compile(r"(?<![<≤~≈])\b\d\.\d+e-(0[89]|[1-9]\d)\b")


def _texts(cell: dict) -> list[str]:
    """Every text a code cell's outputs show (all text/* kinds, not only the compared ones)."""
    texts = []
    for out in cell.get("outputs", []):
        kind = out.get("output_type")
        if kind == "stream":
            texts.append("".join(out.get("text", "")))
        elif kind in ("execute_result", "display_data"):
            texts += ["".join(v) for k, v in out.get("data", {}).items() if k.startswith("text/")]
        elif kind == "error":
            texts.append(f"{out.get('ename')}: {out.get('evalue')}")
    return texts


def raw_roundoff(nb: dict, name: str) -> list[str]:
    """One message per output line with a raw roundoff figure, naming the notebook and the cell."""
    found = []
    code = code_cells(nb)
    for k, i in enumerate(code, 1):
        cell = nb["cells"][i]
        where = cell_label(k, len(code), "".join(cell.get("source", "")))
        for text in _texts(cell):
            for line in text.splitlines():
                figures = [m.group(0) for m in RAW_ROUNDOFF.finditer(line)]
                if figures:
                    found.append(f"{name} {where}: raw {', '.join(figures)} in {line.strip()[:120]!r}")
    return found


def test_the_rule_finds_raw_figures_and_passes_bounds():
    nb = {"cells": [
        {"cell_type": "code", "source": "w", "outputs": [
            {"output_type": "stream", "name": "stdout", "text": "  max error 8.1e-16; tolerance 1e-13\n"}]},
        {"cell_type": "markdown", "source": "8.1e-16 in prose is not an output"},
        {"cell_type": "code", "source": "a\nb", "outputs": [
            {"output_type": "execute_result", "execution_count": 2, "metadata": {},
             "data": {"text/plain": "array([2.9e-10, 7.8e-11])", "text/html": "<td>0.5</td>"}}]},
        {"cell_type": "code", "source": "ok", "outputs": [
            {"output_type": "stream", "name": "stdout",
             "text": "spread < 1e-13, < 5e-09, ≈2.5e-09, ~1.5e-12, step 1e-06, 3.2e-05, 1.0e+00\n"}]},
        {"cell_type": "code", "source": "bad", "outputs": [
            {"output_type": "stream", "name": "stdout", "text": "spread = 3.2e-11, NOT below 1e-13\n"}]},
    ]}
    assert raw_roundoff(nb, "x.ipynb") == [
        "x.ipynb code cell 1 of 4 `w`: raw 8.1e-16 in 'max error 8.1e-16; tolerance 1e-13'",
        "x.ipynb code cell 2 of 4 `a`: raw 2.9e-10, 7.8e-11 in 'array([2.9e-10, 7.8e-11])'",
        "x.ipynb code cell 4 of 4 `bad`: raw 3.2e-11 in 'spread = 3.2e-11, NOT below 1e-13'",
    ]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_stored_output_prints_a_raw_roundoff_figure(path):
    found = raw_roundoff(json.loads(path.read_text(encoding="utf-8")), path.name)
    assert found == [], "print these as bounds (quatsym.bound):\n" + "\n".join(found)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_every_stored_output_kind_is_one_verify_and_nbval_both_compare(path):
    """nbval compares every kind but images, verify the text kinds (COMPARED): on these notebooks, the same."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    kinds = {k for c in nb["cells"] for out in c.get("outputs", []) for k in out.get("data", {})}
    assert kinds - set(COMPARED) - {"image/png", "image/jpeg"} == set()
