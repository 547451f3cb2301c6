"""Benchmark: circular blending against scipy's Slerp and RotationSpline, and the notebook suite.

Run as ``.venv/bin/python scripts/benchmark.py`` (``--quick`` skips the 10⁶-sample
evaluation and the notebook suite; ``--profile`` adds a cProfile of
``CircularBlend`` evaluation).  This is a script, not a test: it prints
measured times and ratios with the date and the machine size, and checks them
against the targets

* evaluation (100 keys; 10⁴, 10⁵, 10⁶ samples): ``CircularBlend`` at least 5×
  faster than scipy ``Slerp`` (and than ``RotationSpline``) at 10⁶ samples;
* construction plus one sample per segment (10⁵ keys): ``CircularBlend`` at
  most 2× scipy ``Slerp``;
* angular velocity on 10⁵ sorted samples (100 keys, key times non-uniform):
  ``CircularBlend.angular_velocity`` at most 1.0× the time of scipy's
  ``RotationSpline(times, rotations)(t, 1)``;
* ``import quatsym`` (a fresh interpreter, ``python -X importtime``-free wall
  time of ``python -c "import quatsym"`` minus ``python -c "pass"``) at most
  0.4 s, and whether sympy was imported by numeric use;
* the whole notebook suite (``notebooks/*.ipynb`` executed and checked by
  ``quatsym.tools.runner.check_notebooks``, ``--jobs`` at a time, exactly as
  ``quatsym verify`` runs it) at most 2.0× a floor: the same number of trivial
  notebooks that only import quatsym, sympy, matplotlib and matplotlib.pyplot,
  through the same runner with the same number at a time.

Every contestant gets the same keys and the same sample times, both as a sorted
``linspace`` and shuffled (``CircularBlend`` has a fast path for sorted runs of
t, so sorted input alone would flatter it).  Within each of ``REPEATS`` rounds
every contestant runs once, in a rotating order (interleaved, so that a change
of machine load hits all of them alike); the tables give the minimum and the
median over the rounds (``time.perf_counter``), the targets use the minimum.
The notebook suite is timed after one untimed warm-up notebook, alternating
floor and suite ``SUITE_ROUNDS`` times.  scipy's evaluation is timed
as the bare call ``interp(t)`` (returning a ``Rotation``, no conversion to an
array — the cheapest reading of scipy); its construction includes
``Rotation.from_quat`` on keys already in its scalar-last order.  quatsym's
``SlerpChain``, ``Squad`` and ``BezierS3`` are timed alongside for reference.
The exit status is 0 even if a target is missed (the numbers are the product).
"""

from __future__ import annotations

import argparse
import cProfile
import datetime
import io
import os
import platform
import pstats
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import quatsym as qs  # noqa: E402
from quatsym import numeric  # noqa: E402

EVAL_KEYS = 100
CONSTRUCT_KEYS = 100_000
EVAL_SAMPLES = (10_000, 100_000, 1_000_000)
TARGET_EVAL_SPEEDUP = 5.0
TARGET_CONSTRUCTION_RATIO = 2.0
TARGET_SUITE_RATIO = 2.0
TARGET_OMEGA_RATIO = 1.0
OMEGA_SAMPLES = 100_000
TARGET_IMPORT_SECONDS = 0.4
REPEATS = 5
SUITE_ROUNDS = 2


def machine() -> str:
    """Date, CPU count and memory of this machine, one line."""
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        usable = os.cpu_count()
    mem = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    now = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
    import scipy

    return (
        f"{now}; {platform.machine()}, nproc {usable} (cpu_count {os.cpu_count()}), "
        f"memory {mem:.1f} GiB, load average {load:.2f}; Python {platform.python_version()}, "
        f"numpy {np.__version__}, scipy {scipy.__version__}, quatsym {qs.__version__}"
    )


def random_walk_keys(n: int, step: float = 0.4, seed: int = 0) -> np.ndarray:
    """n keys q_{i+1} = q_i exp(v_i), |v_i| ≤ step: a seeded, sign-consistent random walk on S³."""
    rng = np.random.default_rng(seed)
    v = rng.uniform(-1, 1, (n - 1, 3))
    v *= (step * rng.uniform(0.3, 1.0, (n - 1, 1))) / np.linalg.norm(v, axis=1, keepdims=True)
    steps = numeric.exp(v)
    keys = np.empty((n, 4))
    keys[0] = numeric.random_unit_quaternions(1, seed=seed)[0]
    for i in range(n - 1):
        keys[i + 1] = numeric.multiply(keys[i], steps[i])
    return keys / np.linalg.norm(keys, axis=1, keepdims=True)


def interleaved_times(fns: dict, repeat: int = REPEATS) -> dict:
    """Wall times (s) of ``repeat`` rounds; each round calls every ``fns[name]()`` once.

    The order rotates from round to round, so no contestant always runs first
    (cold caches) or right after the same neighbour.  Returns name → {"min", "median"}.
    """
    names = list(fns)
    samples = {name: [] for name in names}
    for r in range(repeat):
        k = r % len(names)
        for name in names[k:] + names[:k]:
            start = time.perf_counter()
            fns[name]()
            samples[name].append(time.perf_counter() - start)
    return {
        name: {"min": min(v), "median": float(np.median(v))} for name, v in samples.items()
    }


def fmt(stat: dict) -> str:
    """'min / median' in seconds."""
    return f"{stat['min']:.4f} / {stat['median']:.4f}"


def verdict(ok: bool) -> str:
    return "meets target" if ok else "MISSES target"


def bench_evaluation(sizes, extra: bool) -> dict:
    from scipy.spatial.transform import Rotation, RotationSpline, Slerp

    keys = random_walk_keys(EVAL_KEYS)
    times = np.arange(EVAL_KEYS, dtype=float)
    rot = Rotation.from_quat(qs.to_scalar_last(keys))
    blend = qs.CircularBlend(keys)
    contestants = {
        "CircularBlend": blend,
        "scipy Slerp": Slerp(times, rot),
        "scipy RotationSpline": RotationSpline(times, rot),
    }
    if extra:
        contestants |= {
            "quatsym SlerpChain": qs.SlerpChain(keys),
            "quatsym Squad": qs.Squad(keys),
            "quatsym BezierS3": qs.BezierS3(keys),
        }
    print(f"\n== evaluation on {EVAL_KEYS} keys (random walk, steps <= 0.4 rad on S3) ==")
    print(f"(seconds, min / median of {REPEATS} interleaved rounds)")
    header = f"{'samples':>9} {'order':>8}  " + "  ".join(f"{name:>22}" for name in contestants)
    print(header)
    rng = np.random.default_rng(2)
    results = {}
    for m in sizes:
        sorted_t = np.linspace(0.0, EVAL_KEYS - 1.0, m)
        for order, t in (("sorted", sorted_t), ("shuffled", rng.permutation(sorted_t))):
            row = interleaved_times({name: (lambda f=f, t=t: f(t)) for name, f in contestants.items()})
            results[m, order] = row
            print(
                f"{m:>9} {order:>8}  " + "  ".join(f"{fmt(row[name]):>22}" for name in contestants)
            )
    print("ratios of minima (scipy time / CircularBlend time; > 1 means CircularBlend is faster):")
    for (m, order), row in results.items():
        cb = row["CircularBlend"]["min"]
        print(
            f"{m:>9} {order:>8}  vs Slerp {row['scipy Slerp']['min'] / cb:6.2f}x   "
            f"vs RotationSpline {row['scipy RotationSpline']['min'] / cb:6.2f}x"
        )
    # shuffling the samples shuffles the values, nothing else
    t = np.linspace(0.0, EVAL_KEYS - 1.0, 1000)
    perm = rng.permutation(t.size)
    assert np.array_equal(blend(t)[perm], blend(t[perm]))
    # the curves agree where they must: all pass through the keys
    at_keys = blend(times)
    assert qs.distance_up_to_sign(at_keys, keys).max() < 1e-9
    return results


def bench_construction(extra: bool) -> dict:
    from scipy.spatial.transform import Rotation, RotationSpline, Slerp

    n = CONSTRUCT_KEYS
    keys = random_walk_keys(n, seed=1)
    keys_last = qs.to_scalar_last(keys)
    times = np.arange(n, dtype=float)
    t = np.arange(n - 1) + 0.5  # one sample per segment

    contestants = {
        "CircularBlend": lambda: qs.CircularBlend(keys)(t),
        "scipy Slerp": lambda: Slerp(times, Rotation.from_quat(keys_last))(t),
        "scipy RotationSpline": lambda: RotationSpline(times, Rotation.from_quat(keys_last))(t),
    }
    if extra:
        contestants |= {
            "quatsym SlerpChain": lambda: qs.SlerpChain(keys)(t),
            "quatsym Squad": lambda: qs.Squad(keys)(t),
            "quatsym BezierS3": lambda: qs.BezierS3(keys)(t),
        }
    print(f"\n== construction + one sample per segment, {n} keys ==")
    print(f"(seconds, min / median of {REPEATS} interleaved rounds)")
    row = interleaved_times(contestants)
    for name, stat in row.items():
        print(f"{name:>22}: {fmt(stat)} s")
    cb = row["CircularBlend"]["min"]
    print(
        f"ratio of minima CircularBlend / scipy Slerp: {cb / row['scipy Slerp']['min']:.2f}x"
        f"   (/ RotationSpline: {cb / row['scipy RotationSpline']['min']:.2f}x)"
    )
    return row


def bench_angular_velocity() -> dict:
    """ω on 10⁵ sorted samples: CircularBlend (both frames) against RotationSpline(t, 1), same run."""
    from scipy.spatial.transform import Rotation, RotationSpline

    keys = qs.sign_consistent(random_walk_keys(EVAL_KEYS, seed=3))
    rng = np.random.default_rng(4)
    times = np.cumsum(rng.uniform(0.5, 1.5, EVAL_KEYS))
    times -= times[0]
    rot = Rotation.from_quat(qs.to_scalar_last(keys))
    spline = RotationSpline(times, rot)
    blend = qs.CircularBlend(keys, times=times, parametrization="c1")
    t = np.linspace(times[0], times[-1], OMEGA_SAMPLES)
    contestants = {
        "CircularBlend body": lambda: blend.angular_velocity(t),
        "CircularBlend space": lambda: blend.angular_velocity(t, frame="space"),
        "RotationSpline(t, 1)": lambda: spline(t, 1),
    }
    print(f"\n== angular velocity, {OMEGA_SAMPLES} sorted samples, {EVAL_KEYS} keys, non-uniform times ==")
    print(f"(seconds, min / median of {REPEATS} interleaved rounds)")
    row = interleaved_times(contestants)
    for name, stat in row.items():
        print(f"{name:>22}: {fmt(stat)} s")
    ratio = row["CircularBlend body"]["min"] / row["RotationSpline(t, 1)"]["min"]
    print(f"ratio of minima CircularBlend body / RotationSpline(t, 1): {ratio:.2f}x")
    return row


def bench_import() -> tuple[float, bool]:
    """Wall time of a fresh ``import quatsym`` (minus an empty interpreter), and whether numeric use loads sympy."""
    import subprocess

    def wall(code: str) -> float:
        best = float("inf")
        for _ in range(5):
            start = time.perf_counter()
            subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)
            best = min(best, time.perf_counter() - start)
        return best

    base = wall("pass")
    imp = wall("import quatsym") - base
    numeric_use = (
        "import sys, numpy as np, quatsym as qs; "
        "B = qs.CircularBlend(qs.numeric.random_unit_quaternions(6, seed=1)); "
        "B(np.linspace(0, 5, 11)); B.angular_velocity(0.5); "
        "print('sympy' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", numeric_use], check=True, cwd=ROOT, capture_output=True, text=True)
    loads_sympy = out.stdout.strip() == "True"
    print("\n== import ==")
    print(f"import quatsym: {imp:.3f} s (min of 5, minus an empty interpreter {base:.3f} s)")
    print(f"numeric use (CircularBlend from float keys, evaluate, ω) imports sympy: {loads_sympy}")
    return imp, loads_sympy


def _run_suite(paths, jobs: int) -> tuple[float, dict]:
    """Execute and check the notebooks as ``quatsym verify -j jobs`` does; total and per-notebook seconds."""
    from quatsym.tools import runner

    sanitizers = runner.load_sanitizers(ROOT / "notebooks" / "sanitize.cfg")
    start = time.perf_counter()
    reports = runner.check_notebooks(paths, jobs=jobs, timeout=600, sanitizers=sanitizers)
    return time.perf_counter() - start, {Path(r.path).name: r.seconds for r in reports}


def bench_notebooks(jobs: int) -> tuple[float, float, int]:
    import nbformat

    from quatsym.tools import runner

    paths = runner.find_notebooks([ROOT / "notebooks"])
    print(f"\n== notebook suite: {len(paths)} notebooks, {jobs} at a time (as quatsym verify -j {jobs}) ==")
    print(f"(after one untimed warm-up notebook; floor and suite alternate, {SUITE_ROUNDS} rounds)")
    os.environ.setdefault("PYTHONHASHSEED", "0")
    with tempfile.TemporaryDirectory() as tmp:
        floor_paths = []
        for i in range(len(paths)):
            nb = nbformat.v4.new_notebook()
            nb.metadata["kernelspec"] = {
                "name": "python3",
                "display_name": "Python 3",
                "language": "python",
            }
            source = "import quatsym\nimport sympy\nimport matplotlib\nimport matplotlib.pyplot"
            nb.cells = [nbformat.v4.new_code_cell(source)]
            path = Path(tmp) / f"{i:02d}_floor.ipynb"
            nbformat.write(nb, path)
            floor_paths.append(path)
        _run_suite(floor_paths[:1], jobs)  # warm-up: kernel start-up, imports into the page cache
        floors, suites, each_runs = [], [], []
        for _ in range(SUITE_ROUNDS):
            floors.append(_run_suite(floor_paths, jobs)[0])
            total, each = _run_suite(paths, jobs)
            suites.append(total)
            each_runs.append(each)
    floor, suite = min(floors), min(suites)
    per_floor = floor * jobs / len(paths)
    print(f"  per notebook, its own wall time while {jobs} run at a time:")
    for name in each_runs[0]:
        sec = min(run[name] for run in each_runs)
        print(f"  {name:<32} {sec:6.1f} s  ({sec - per_floor:+5.1f} s over a trivial notebook)")
    print(
        f"floor ({len(paths)} trivial notebooks): min {floor:7.1f} s, "
        f"median {np.median(floors):7.1f} s  ({per_floor:.1f} s each, {jobs} at a time)"
    )
    print(
        f"suite ({len(paths)} notebooks):         min {suite:7.1f} s, "
        f"median {np.median(suites):7.1f} s"
    )
    print(f"ratio of minima suite / floor: {suite / floor:.2f}x")
    return suite, floor, len(paths)


def profile_blend() -> None:
    keys = random_walk_keys(EVAL_KEYS)
    blend = qs.CircularBlend(keys)
    t = np.linspace(0.0, EVAL_KEYS - 1.0, 100_000)
    prof = cProfile.Profile()
    prof.enable()
    blend(t)
    prof.disable()
    out = io.StringIO()
    pstats.Stats(prof, stream=out).sort_stats("tottime").print_stats(15)
    print("\n== cProfile of CircularBlend evaluation, 10^5 samples (by own time) ==")
    print(out.getvalue())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="skip 10^6 samples and notebooks")
    parser.add_argument("--profile", action="store_true", help="cProfile CircularBlend evaluation")
    parser.add_argument(
        "--no-extra", action="store_true", help="do not time SlerpChain / Squad / BezierS3"
    )
    parser.add_argument(
        "--jobs", type=int, default=None, help="notebooks at a time (default: as quatsym verify, one per core)"
    )
    args = parser.parse_args(argv)
    print("quatsym benchmark")
    print(machine())
    sizes = EVAL_SAMPLES[:2] if args.quick else EVAL_SAMPLES
    ev = bench_evaluation(sizes, extra=not args.no_extra)
    co = bench_construction(extra=not args.no_extra)
    om = bench_angular_velocity()
    imp, loads_sympy = bench_import()
    from quatsym.tools import runner

    suite = None if args.quick else bench_notebooks(args.jobs or runner.default_jobs())
    if args.profile:
        profile_blend()

    print("\n== targets ==")
    m = max(sizes)
    for order in ("sorted", "shuffled"):
        row = ev[m, order]
        for ref in ("scipy Slerp", "scipy RotationSpline"):
            speedup = row[ref]["min"] / row["CircularBlend"]["min"]
            print(
                f"evaluation at {m} {order} samples, {ref} / CircularBlend = {speedup:.2f}x "
                f"(target >= {TARGET_EVAL_SPEEDUP:g}x): {verdict(speedup >= TARGET_EVAL_SPEEDUP)}"
            )
    ratio = co["CircularBlend"]["min"] / co["scipy Slerp"]["min"]
    print(
        f"construction + 1 sample/segment, CircularBlend / scipy Slerp = {ratio:.2f}x "
        f"(target <= {TARGET_CONSTRUCTION_RATIO:g}x): "
        f"{verdict(ratio <= TARGET_CONSTRUCTION_RATIO)}"
    )
    r = om["CircularBlend body"]["min"] / om["RotationSpline(t, 1)"]["min"]
    print(
        f"angular velocity at {OMEGA_SAMPLES} samples, CircularBlend / RotationSpline(t, 1) = {r:.2f}x "
        f"(target <= {TARGET_OMEGA_RATIO:g}x): {verdict(r <= TARGET_OMEGA_RATIO)}"
    )
    print(
        f"import quatsym {imp:.3f} s (target <= {TARGET_IMPORT_SECONDS:g} s): "
        f"{verdict(imp <= TARGET_IMPORT_SECONDS)}; numeric use without sympy: "
        f"{verdict(not loads_sympy)}"
    )
    if suite is not None:
        s, f, k = suite
        r = s / f
        print(
            f"notebook suite / floor ({k} notebooks) = {r:.2f}x "
            f"(target <= {TARGET_SUITE_RATIO:g}x): {verdict(r <= TARGET_SUITE_RATIO)}"
        )
    if args.quick:
        print("(--quick: 10^6 samples and the notebook suite were skipped)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
