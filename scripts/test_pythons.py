"""The unit tests and doctests on the other supported Pythons: ``make test-pythons`` (CI runs it after ``make test``).

Usage: ``python scripts/test_pythons.py --uv .venv/bin/uv --jobs 2 3.12 3.13``;
with ``--verify`` (``make verify-pythons``) it runs ``quatsym verify notebooks``
there instead (the same environments, which have the notebooks extra), so a
user on a newer Python gets "verified" too.

For each version X.Y this finds an interpreter without hard-coded paths —
pyenv's installs first (``$(pyenv root)/versions/X.Y.*``, newest patch
release first; pyenv need not be on PATH), then ``pythonX.Y`` on PATH; a candidate counts only if it runs
and reports version X.Y (pyenv's shim for a version that is not selected does
not) — and says plainly which one it uses or that none was found.  Each
version gets its own venv ``.venv-pyX.Y`` with the exact pins of
``constraints.txt`` (the same sympy as the stored outputs: the doctests compare
printed output), installed by uv and rebuilt when ``pyproject.toml``,
``constraints.txt`` or the interpreter change.  Then ``pytest quatsym tests``
runs there with pytest-xdist, except :data:`ONLY_ON_MAIN_PYTHON`: the book's
Sphinx build and the browser checks of its pages, which render the notebooks
and take half of the unit-test time, and the Coq check of the notebooks'
certificates (it re-executes every notebook; Coq's verdict does not depend on
the Python, and ``--verify`` executes the notebooks on each version anyway);
they stay, with nbval's comparison of the notebooks, on the pinned 3.11
environment of ``make test``.

Exit status: 1 if a found version's set-up, tests or verification fail.  A version that is
not found on this machine is reported as NOT TESTED at the end but does not
fail the run by itself (nothing can be tested there; the summary says so).
"""

from __future__ import annotations

import argparse
import glob
import hashlib
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXTRAS = ".[notebooks,test,reference,docs]"
#: Test files run only by the main (3.11) suite: the book, its pages in headless Chromium, the animation, the Coq check.
ONLY_ON_MAIN_PYTHON = ("tests/test_book.py", "tests/test_book_pages.py", "tests/test_animation.py", "tests/test_coq.py")


def _say(text: str) -> None:
    print(f"test-pythons: {text}", flush=True)


def pyenv_root() -> Path | None:
    """pyenv's root folder: ``pyenv root``, else ``$PYENV_ROOT``, else pyenv's default ``~/.pyenv`` if it exists."""
    if shutil.which("pyenv"):
        done = subprocess.run(["pyenv", "root"], capture_output=True, text=True)
        if done.returncode == 0 and done.stdout.strip():
            return Path(done.stdout.strip())
    if os.environ.get("PYENV_ROOT"):
        return Path(os.environ["PYENV_ROOT"])
    default = Path.home() / ".pyenv"
    return default if default.is_dir() else None


def _patch(path: Path) -> tuple[int, ...]:
    return tuple(int(x) for x in path.name.split("."))


def candidates(version: str) -> list[Path]:
    """Interpreters that may be Python ``version`` (X.Y): pyenv's, newest first, then PATH's."""
    found = []
    root = pyenv_root()
    if root is not None:
        dirs = [Path(d) for d in glob.glob(str(root / "versions" / f"{version}.*"))]
        dirs = [d for d in dirs if re.fullmatch(rf"{re.escape(version)}\.\d+", d.name)]
        found += [d / "bin" / f"python{version}" for d in sorted(dirs, key=_patch, reverse=True)]
    on_path = shutil.which(f"python{version}")
    if on_path:
        found.append(Path(on_path))
    return found


def interpreter(version: str) -> tuple[Path, str] | None:
    """The first candidate that runs and is Python ``version``: (path, full version), or None."""
    for python in candidates(version):
        try:
            done = subprocess.run(
                [str(python), "-c", "import platform; print(platform.python_version())"],
                capture_output=True,
                text=True,
                timeout=30,
            )
        except OSError:
            continue
        full = done.stdout.strip()
        if done.returncode == 0 and (full == version or full.startswith(version + ".")):
            return python, full
    return None


def _fingerprint(python: Path, full: str) -> str:
    digest = hashlib.sha256(f"{python}\n{full}\n{EXTRAS}\n".encode())
    for name in ("pyproject.toml", "constraints.txt"):
        digest.update((ROOT / name).read_bytes())
    return digest.hexdigest()


def venv_for(version: str, python: Path, full: str, uv: str) -> Path:
    """``.venv-pyX.Y`` with the pinned test environment, (re)built by uv when out of date."""
    venv = ROOT / f".venv-py{version}"
    stamp = venv / ".installed"
    fingerprint = _fingerprint(python, full)
    if stamp.exists() and stamp.read_text() == fingerprint:
        return venv
    _say(f"Python {version}: installing the pinned test environment into {venv.name} (uv)")
    start = time.perf_counter()
    shutil.rmtree(venv, ignore_errors=True)
    env = {**os.environ, "UV_PYTHON_DOWNLOADS": "never"}  # use the interpreter found, fetch none
    subprocess.run([uv, "venv", "--quiet", "--python", str(python), str(venv)], check=True, env=env)
    subprocess.run(
        [uv, "pip", "install", "--quiet", "--python", str(venv / "bin" / "python"),
         "-c", str(ROOT / "constraints.txt"), "-e", EXTRAS],
        check=True,
        cwd=ROOT,
        env=env,
    )
    stamp.write_text(fingerprint)
    _say(f"Python {version}: installed in {time.perf_counter() - start:.0f} s")
    return venv


def command(venv: Path, jobs: str, *, verify: bool = False) -> list[str]:
    """What runs in ``venv``: the unit tests and doctests, or (``verify``) ``quatsym verify notebooks``."""
    if verify:
        jobs_args = [] if jobs == "auto" else ["--jobs", str(jobs)]
        return [str(venv / "bin" / "quatsym"), "verify", "notebooks", *jobs_args]
    return [str(venv / "bin" / "python"), "-m", "pytest", "-q", "-p", "no:cacheprovider",
            "-n", str(jobs), "--dist", "loadfile", "quatsym", "tests",
            *(f"--ignore={path}" for path in ONLY_ON_MAIN_PYTHON)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("versions", nargs="*", help="Python versions X.Y (none: nothing to do)")
    parser.add_argument("--uv", default=shutil.which("uv") or "uv", help="the uv executable")
    parser.add_argument("--jobs", default="auto", help="pytest-xdist workers / notebooks at a time (default: auto)")
    parser.add_argument("--verify", action="store_true",
                        help="run `quatsym verify notebooks` instead of the unit tests and doctests")
    args = parser.parse_args(argv)
    what = "quatsym verify notebooks" if args.verify else "its unit tests and doctests"
    if not args.versions:
        _say("no Python versions asked for (PYTHONS is empty): nothing run")
        return 0
    results = {}
    for version in args.versions:
        found = interpreter(version)
        if found is None:
            where = f"pyenv's versions under {pyenv_root()}" if pyenv_root() else "pyenv (not installed)"
            _say(f"Python {version}: NOT FOUND (looked in {where} and for python{version} on PATH); "
                 f"{what}: NOT run")
            results[version] = "NOT FOUND, not tested"
            continue
        python, full = found
        _say(f"Python {version}: using {python} (Python {full})")
        try:
            venv = venv_for(version, python, full, args.uv)
        except subprocess.CalledProcessError as exc:
            _say(f"Python {version}: setting up {ROOT / f'.venv-py{version}'} FAILED ({exc})")
            results[version] = f"{full}: set-up FAILED"
            continue
        start = time.perf_counter()
        done = subprocess.run(command(venv, args.jobs, verify=args.verify), cwd=ROOT)
        tool = "quatsym verify" if args.verify else "pytest"
        outcome = "passed" if done.returncode == 0 else f"FAILED ({tool} exit {done.returncode})"
        results[version] = f"{full}: {outcome} ({time.perf_counter() - start:.0f} s)"
    heading = ("quatsym verify notebooks" if args.verify
               else f"unit tests and doctests (without {', '.join(ONLY_ON_MAIN_PYTHON)})")
    _say(f"{heading} — " + "; ".join(f"Python {v} {r}" for v, r in results.items()))
    return 1 if any("FAILED" in r for r in results.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
