"""Print the numbers of the comparison (issue 18) from the library's sweeps, full size, with their wall times.

    .venv/bin/python scripts/comparison_numbers.py [--small] [--json out.json]

Seeded: every figure except the timings is the same on every run.  ``--small``
runs each sweep at a test size (seconds) instead of the full size (minutes).
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from quatsym.convergence import convergence_study
from quatsym.keysets import hard_keys, stratified_keys
from quatsym.locality import key_locality
from quatsym.methods import METHODS
from quatsym.motions import RotationProduct, random_motions
from quatsym.sweeps import evaluation_cost, gallery_table, stratified_sweep


def single_motions() -> RotationProduct:
    """Three fixed motions: a wobbling spin, a two-axis product, a three-factor product."""
    q0 = np.array([[1.0, 0, 0, 0], [np.cos(0.4), np.sin(0.4), 0, 0], [0.5, 0.5, 0.5, 0.5]])
    axes = np.array(
        [
            [[0, 0, 1.0], [1.0, 0, 0], [0, 1.0, 0]],
            [[0, 0, 1.0], [0, 1.0, 0], [1.0, 0, 0]],
            [[0.6, 0.8, 0], [0, 0.6, 0.8], [0.8, 0, 0.6]],
        ]
    )
    rate = np.array([[1.0, 0.0, 0.0], [0.7, 0.5, 0.0], [0.6, -0.4, 0.3]])
    amplitude = np.array([[0.3, 0.0, 0.0], [0.2, 0.3, 0.0], [0.4, 0.3, 0.5]])
    frequency = np.array([[1.0, 1.0, 1.0], [1.3, 0.8, 1.0], [0.9, 1.7, 1.2]])
    phase = np.array([[0.0, 0, 0], [0.5, 1.0, 0], [0.3, 2.0, 4.0]])
    return RotationProduct(q0, axes, rate, amplitude, frequency, phase)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--small", action="store_true")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    n_motions, per_cell = (8, 5) if args.small else (200, 100)
    out: dict[str, object] = {}

    start = time.perf_counter()
    single = convergence_study(single_motions())
    out["single"] = {
        which: dict(zip(single.methods, single.orders(which).round(2).tolist(), strict=True))
        for which in ("time", "shape", "time_interior", "shape_interior")
    }
    out["single_errors_deg"] = {
        name: np.degrees(single.time[m]).round(5).tolist() for m, name in enumerate(single.methods)
    }
    out["single_seconds"] = time.perf_counter() - start

    start = time.perf_counter()
    study = convergence_study(random_motions(n_motions, seed=18))
    out["ensemble"] = study.summary()
    out["ensemble_refused"] = {k: len(v) for k, v in study.refused.items()}
    out["ensemble_spacings"] = study.spacings.tolist()
    for which in ("time_interior", "shape_interior"):
        e = np.degrees(getattr(study, which)[:, :, 0])
        out[f"ensemble_{which}_coarse_deg"] = {
            name: [float(np.nanmedian(e[m])), float(np.nanpercentile(e[m], 95)), float(np.nanmax(e[m]))]
            for m, name in enumerate(study.methods)
        }
    out["ensemble_seconds"] = time.perf_counter() - start
    out["ensemble_motions"] = n_motions

    start = time.perf_counter()
    keys = stratified_keys(count=per_cell, n_keys=8, seed=18)
    sweep = stratified_sweep(keys)
    out["strata"] = {"turns": keys.turn_strata, "steps": keys.step_strata, "per_cell": per_cell}
    cells: dict[str, object] = {}
    for measure, rel in (
        ("energy", "squad"),
        ("fair_energy", "squad"),
        ("max_jump", None),
        ("excursion", None),
        ("path_ratio", None),
    ):
        st = sweep.statistics(measure, relative_to=rel)
        scale = np.degrees(1.0) if measure == "excursion" else 1.0
        cells[measure + ("_vs_" + rel if rel else "")] = {
            name: {
                stat: (np.asarray(st[stat][m]) * (1 if stat == "worst_index" else scale)).round(4).tolist()
                for stat in ("median", "p95", "worst", "worst_index")
            }
            for m, name in enumerate(sweep.methods)
        }
    out["stratified"] = cells
    out["stratified_refused"] = dict(zip(sweep.methods, sweep.refused.tolist(), strict=True))
    out["stratified_seconds"] = sweep.seconds

    start = time.perf_counter()
    rows = gallery_table(hard_keys())
    out["gallery"] = [{k: (round(v, 6) if isinstance(v, float) else v) for k, v in row.items()} for row in rows]
    out["gallery_seconds"] = time.perf_counter() - start

    start = time.perf_counter()
    loc_keys = stratified_keys(count=20 if not args.small else 2, n_keys=13, seed=7).keys[1, 1]
    reach: dict[str, list[int]] = {}
    decay: dict[str, list[float]] = {}
    for name, method in METHODS.items():
        results = [key_locality(method, k, np.arange(13.0), 6) for k in loc_keys]
        reach[name] = [r.reach for r in results]
        prof = np.array([[r.profile[r.distance == d].max() for d in range(5)] for r in results])
        decay[name] = np.median(prof, axis=0).round(4).tolist()
    out["locality_reach"] = {k: [int(np.min(v)), int(np.median(v)), int(np.max(v))] for k, v in reach.items()}
    out["locality_profile_by_distance"] = decay
    out["locality_seconds"] = time.perf_counter() - start

    out["cost_seconds_per_million"] = evaluation_cost()
    text = json.dumps(out, indent=1, default=float)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text)
    print(text)


if __name__ == "__main__":
    main()
