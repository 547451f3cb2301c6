"""scripts/test_pythons.py (make test-pythons): finding the other Pythons, and saying so when one is missing."""

import importlib.util
import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parent.parent / "scripts" / "test_pythons.py"
spec = importlib.util.spec_from_file_location("test_pythons", SCRIPT)
test_pythons = importlib.util.module_from_spec(spec)
spec.loader.exec_module(test_pythons)


def _fake_python(folder: Path, name: str, prints: str) -> Path:
    path = folder / name
    path.write_text(f"#!/bin/sh\necho {prints}\n")
    path.chmod(0o755)
    return path


def test_a_candidate_counts_only_if_it_runs_the_version(tmp_path, monkeypatch):
    monkeypatch.delenv("PYENV_ROOT", raising=False)
    monkeypatch.setattr(test_pythons, "pyenv_root", lambda: None)
    monkeypatch.setenv("PATH", str(tmp_path))
    assert test_pythons.interpreter("9.9") is None  # nothing on PATH
    _fake_python(tmp_path, "python9.9", "9.8.0")  # e.g. pyenv's shim for another version
    assert test_pythons.interpreter("9.9") is None
    fake = _fake_python(tmp_path, "python9.9", "9.9.1")
    assert test_pythons.interpreter("9.9") == (fake, "9.9.1")


def test_pyenv_versions_come_first_newest_patch_release_first(tmp_path, monkeypatch):
    for name in ("9.9.2", "9.9.10", "9.9.10t", "9.10.0"):
        (tmp_path / "versions" / name / "bin").mkdir(parents=True)
    monkeypatch.setattr(test_pythons, "pyenv_root", lambda: tmp_path)
    monkeypatch.setenv("PATH", str(tmp_path / "nothing"))
    found = test_pythons.candidates("9.9")
    assert found == [tmp_path / "versions" / v / "bin" / "python9.9" for v in ("9.9.10", "9.9.2")]


def test_a_missing_version_is_said_plainly_and_does_not_fail_alone():
    done = subprocess.run([sys.executable, str(SCRIPT), "2.1"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "test-pythons: Python 2.1: NOT FOUND (looked in " in done.stdout
    assert "its unit tests and doctests: NOT run" in done.stdout
    assert done.stdout.rstrip().endswith("Python 2.1 NOT FOUND, not tested")


def test_verify_mode_runs_quatsym_verify_and_says_so_when_a_version_is_missing(tmp_path):
    cmd = test_pythons.command(tmp_path / ".venv-py9.9", "2", verify=True)
    assert cmd == [str(tmp_path / ".venv-py9.9" / "bin" / "quatsym"), "verify", "notebooks", "--jobs", "2"]
    assert "pytest" in test_pythons.command(tmp_path, "2")
    done = subprocess.run([sys.executable, str(SCRIPT), "--verify", "2.1"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "test-pythons: Python 2.1: NOT FOUND (looked in " in done.stdout
    assert "quatsym verify notebooks: NOT run" in done.stdout
    assert done.stdout.rstrip().endswith("quatsym verify notebooks — Python 2.1 NOT FOUND, not tested")
