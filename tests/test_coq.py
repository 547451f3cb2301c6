"""The second, independent checker: certificates exported by Proof.to_coq() are checked by coqc.

Every PROVEN claim of the notebooks is collected by executing the notebooks
through quatsym's runner with QUATSYM_COQ_DIR set (each PROVEN verdict then
writes its .v file there; the notebooks' stored outputs are not used), and
compiled with ``coqc``.  Without ``coqc`` on the PATH these tests are skipped
with a line that says so (CI installs Debian's ``coq``: .ci/run).
"""

import re
import shutil
import subprocess
import warnings
from pathlib import Path

import nbformat
import pytest
import sympy as sp

import quatsym as qs
from quatsym.tools.runner import _cleanup, _client, _kernel_options
from quatsym.verify.proof import COQ_DIR_VARIABLE

COQC = shutil.which("coqc")
if COQC is None:  # a line in pytest's summary, not only an "s"
    warnings.warn("coqc not found: the Coq check of the proof certificates (tests/test_coq.py) is skipped; "
                  "install Debian's coq (apt-get install coq), as .ci/run does", stacklevel=1)
pytestmark = pytest.mark.skipif(COQC is None, reason="coqc not found: the Coq check of the certificates is skipped "
                                                     "(install Debian's coq, as .ci/run does)")
NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))
x, y, t = sp.symbols("x y t", real=True)


def coq_compiles(text: str, where: Path, name: str = "check") -> tuple[bool, str]:
    path = where / f"{name}.v"
    path.write_text(text, encoding="utf-8")
    out = subprocess.run([COQC, "-q", path.name], cwd=where, capture_output=True, text=True, timeout=900)
    return out.returncode == 0, out.stdout + out.stderr


def bundle(texts: list[str]) -> str:
    """Several exported files as one: each file's lemmas in a module of their own."""
    body = ["Require Import ZArith."]
    for i, text in enumerate(texts):
        lemmas = "\n".join(line for line in text.splitlines() if not line.startswith(("Require", "Open Scope")))
        body += [f"Module Claim{i}.", "Open Scope Z_scope.", lemmas, f"End Claim{i}."]
    return "\n".join(body) + "\n"


def test_a_proof_compiles_and_a_tampered_one_does_not(tmp_path):
    p = qs.symbolic_quaternion("p")
    proofs = [qs.prove_equal(p * qs.conjugate(p), qs.algebra.Quaternion(1, 0, 0, 0), [qs.unit(p, "p")]),
              qs.prove_equal(sp.sin(2 * t), 2 * sp.sin(t) * sp.cos(t)),
              qs.prove_equal((x**2 - y**2) / (x - y), x + y)]
    assert all(proofs)
    ok, log = coq_compiles(bundle([pr.to_coq() for pr in proofs]), tmp_path)
    assert ok, log
    text = proofs[0].to_coq()
    tampered = re.sub(r"= \(", "= (2*", text, count=1)  # double the first cofactor
    assert tampered != text
    ok, log = coq_compiles(tampered, tmp_path, "tampered")
    assert not ok and "ring" in log


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_every_proven_claim_of_the_notebook_checks_in_coq(path, tmp_path, monkeypatch):
    out = tmp_path / "v"
    monkeypatch.setenv(COQ_DIR_VARIABLE, str(out))
    run = nbformat.read(path, as_version=4)
    client = _client(run, timeout=900, cwd=path.parent, on_cell=None, path=path)
    client.allow_errors = True  # a cell that fails later (its own check) does not hide the proofs before it
    try:
        client.execute(**_kernel_options())
    finally:
        _cleanup(client)
    files = sorted(out.glob("*.v")) if out.exists() else []
    texts = [o.get("text", "") + "".join(o.get("data", {}).get("text/plain", ""))
             for c in run.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    # each distinct printed PROVEN verdict (its label and claim) exported a file of its own (a file names its claim)
    proven = {m.group(0) for text in texts for m in re.finditer(r"^PROVEN: .*\n  claim: .*$", text, re.M)}
    assert len(files) >= len(proven), f"{path.name} printed {len(proven)} PROVEN verdicts but wrote {len(files)} files"
    if not files:
        pytest.skip(f"{path.name} proves nothing")
    ok, log = coq_compiles(bundle([f.read_text(encoding="utf-8") for f in files]), tmp_path, "notebook")
    assert ok, log[-3000:]
