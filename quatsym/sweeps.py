"""The heavy comparisons as library functions: the stratified ensemble, the hard-key gallery, evaluation cost.

Every method of :data:`quatsym.methods.METHODS` (or any name ↦ method
mapping) is built on each key sequence and sampled at ``m + 1`` points per
segment between consecutive key times (:func:`segment_samples`); the samples
are renormalized (a few methods are off unit by ~1e-8 on hard keys) and
measured, vectorized over the sequences of a cell:

* ``path_length`` ∫|ω| dt (rad) and ``path_ratio``, its ratio to the path of
  piecewise slerp (the sum of the key-to-key angles) — 1 is the shortest;
* ``excursion`` — the largest distance of the curve from the key-to-key
  great-circle arcs (:func:`quatsym.shape.directed_distances` with the keys as
  the samples), timing factored out, rad; beside it ``slerp_distance``, the
  largest distance from piecewise slerp at *equal t* (timing included), rad;
* ``energy`` ∫|ω′|² inside the segments, ``max_jump`` the largest |Δω| at a
  key, ``fair_energy`` E_ε with the jumps counted (:mod:`quatsym.energy`);
* ``peak_speed`` max |ω|.

A method that refuses a key sequence (``ValueError``) gets NaN and the
refusal is counted (and its message kept for the gallery).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .energy import DEFAULT_EPSILON, fair_energy
from .keysets import HardKeys, StratifiedKeys, step_and_turn
from .measures import curve_measures, rotation_angle
from .methods import METHODS, Curve, Method
from .numeric import slerp
from .shape import directed_distances

Floats = NDArray[np.float64]

__all__ = [
    "MEASURES",
    "segment_samples",
    "measure_samples",
    "StratifiedSweep",
    "stratified_sweep",
    "gallery_table",
    "evaluation_cost",
]

#: the measures of :func:`measure_samples`, in table order.
MEASURES = (
    "path_length",
    "path_ratio",
    "excursion",
    "slerp_distance",
    "energy",
    "max_jump",
    "fair_energy",
    "peak_speed",
)


def segment_samples(curve: Curve, times: ArrayLike, m: int = 16) -> Floats:
    """curve at tᵢ + (k/m)(tᵢ₊₁ − tᵢ), k = 0 … m, per segment: (n − 1, m + 1, 4), renormalized.

    >>> from quatsym.methods import METHODS
    >>> keys = np.array([[1.0, 0, 0, 0], [0.0, 1, 0, 0], [0.0, 0, 1, 0]])
    >>> segment_samples(METHODS["slerp"](keys, np.arange(3.0)), np.arange(3.0), 4).shape
    (2, 5, 4)
    """
    t = np.asarray(times, dtype=float)
    s = np.arange(m + 1) / m
    grid = t[:-1, None] + s[None, :] * np.diff(t)[:, None]
    grid[:, -1] = t[1:]
    q = np.asarray(curve(grid.ravel()), dtype=float)
    if q.shape != (grid.size, 4) or not np.all(np.isfinite(q)):
        raise ValueError(f"curve(t) must return finite values of shape ({grid.size}, 4), got {q.shape}")
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return q.reshape(*grid.shape, 4)


def measure_samples(samples: ArrayLike, keys: ArrayLike, epsilon: float = DEFAULT_EPSILON) -> dict[str, Floats]:
    """The :data:`MEASURES` of sampled curves (..., n − 1, m + 1, 4) through keys (..., n, 4).

    Segments are taken as unit time (the measures of :mod:`quatsym.measures`).

    Examples
    --------
    >>> from quatsym.methods import METHODS
    >>> keys = np.array([[1.0, 0, 0, 0], [np.cos(0.3), np.sin(0.3), 0, 0], [np.cos(0.3), 0, np.sin(0.3), 0]])
    >>> q = segment_samples(METHODS["slerp"](keys, np.arange(3.0)), np.arange(3.0), 8)
    >>> r = measure_samples(q, keys)
    >>> float(r["path_ratio"].round(12)), float(r["excursion"]) < 1e-7, float(r["slerp_distance"]) < 1e-12
    (1.0, True, True)
    """
    q = np.asarray(samples, dtype=float)
    k = np.asarray(keys, dtype=float)
    c = curve_measures(q)
    e = fair_energy(c, epsilon)
    lead = q.shape[:-3]
    flat_q = q.reshape((-1,) + q.shape[-3:])
    flat_k = k.reshape((-1,) + k.shape[-2:])
    excursion = np.array([directed_distances(a.reshape(-1, 4), b).max() for a, b in zip(flat_q, flat_k, strict=True)])
    s = np.arange(q.shape[-2]) / (q.shape[-2] - 1)
    chain = slerp(k[..., :-1, None, :], k[..., 1:, None, :], s)  # piecewise slerp at the same t
    steps = step_and_turn(k)[0].sum(axis=-1)
    path = c.path_length.sum(axis=-1)
    jumps = c.velocity_jump
    return {
        "path_length": path,
        "path_ratio": path / steps,
        "excursion": excursion.reshape(lead),
        "slerp_distance": rotation_angle(q, chain).max(axis=(-2, -1)),
        "energy": e.smooth,
        "max_jump": jumps.max(axis=-1) if jumps.shape[-1] else np.zeros(lead),
        "fair_energy": e.total,
        "peak_speed": c.peak_speed.max(axis=-1),
    }


@dataclass(frozen=True)
class StratifiedSweep:
    """Measures of every method on every sequence of a :class:`~quatsym.keysets.StratifiedKeys` grid.

    Attributes
    ----------
    methods : tuple of str
        The methods' names, in the order of the arrays' first axis.
    values : dict
        measure ↦ array (methods, turns, steps, count), NaN where refused.
    refused : numpy.ndarray of int, shape (methods, turns, steps)
        Sequences each method refused.
    keys : StratifiedKeys
        The key grid measured.
    seconds : float
        Wall time of the sweep.
    """

    methods: tuple[str, ...]
    values: dict[str, Floats]
    refused: NDArray[np.int_]
    keys: StratifiedKeys
    seconds: float

    def statistics(self, measure: str, relative_to: str | None = None) -> dict[str, Floats]:
        """Median, 95th percentile, worst (max) and the worst sequence's index per (method, turn, step).

        ``relative_to`` a method name divides by that method's value on the same sequence first.

        >>> from quatsym.keysets import stratified_keys
        >>> from quatsym.methods import METHODS
        >>> sw = stratified_sweep(stratified_keys(count=3, n_keys=5), {k: METHODS[k] for k in ("slerp", "squad")})
        >>> st = sw.statistics("fair_energy", relative_to="slerp")
        >>> st["median"].shape, bool(np.all(st["median"][0] == 1))
        ((2, 4, 3), True)
        """
        v = self.values[measure]
        if relative_to is not None:
            v = v / v[self.methods.index(relative_to)][None]
        filled = np.where(np.isnan(v), -np.inf, v)
        return {
            "median": np.nanmedian(v, axis=-1),
            "p95": np.nanpercentile(v, 95, axis=-1),
            "worst": np.nanmax(v, axis=-1),
            "worst_index": filled.argmax(axis=-1),
        }


def stratified_sweep(
    keys: StratifiedKeys, methods: Mapping[str, Method] | None = None, *, m: int = 16, epsilon: float = DEFAULT_EPSILON
) -> StratifiedSweep:
    """Build every method on every sequence of the grid and measure it (:data:`MEASURES`).

    Keys at times 0, 1, …, n − 1.  The loops run over methods and sequences
    (one curve construction each); sampling and measuring are vectorized.

    Examples
    --------
    >>> from quatsym.keysets import stratified_keys
    >>> from quatsym.methods import METHODS
    >>> sw = stratified_sweep(stratified_keys(count=2, n_keys=5), {"slerp": METHODS["slerp"]})
    >>> sw.values["path_ratio"].shape, bool(np.allclose(sw.values["path_ratio"], 1))
    ((1, 4, 3, 2), True)
    """
    start = time.perf_counter()
    chosen = dict(METHODS if methods is None else methods)
    k = keys.keys
    n_t, n_s, count, n = k.shape[:4]
    times = np.arange(n, dtype=float)
    values = {name: np.full((len(chosen), n_t, n_s, count), np.nan) for name in MEASURES}
    refused = np.zeros((len(chosen), n_t, n_s), dtype=int)
    for mi, method in enumerate(chosen.values()):
        for ti in range(n_t):
            for si in range(n_s):
                samples = np.full((count, n - 1, m + 1, 4), np.nan)
                for c in range(count):
                    try:
                        samples[c] = segment_samples(method(k[ti, si, c], times), times, m)
                    except ValueError:
                        refused[mi, ti, si] += 1
                ok = np.all(np.isfinite(samples), axis=(1, 2, 3))
                if np.any(ok):
                    r = measure_samples(samples[ok], k[ti, si][ok], epsilon)
                    for name in MEASURES:
                        values[name][mi, ti, si, ok] = r[name]
    return StratifiedSweep(tuple(chosen), values, refused, keys, time.perf_counter() - start)


def gallery_table(
    gallery: Mapping[str, HardKeys],
    methods: Mapping[str, Method] | None = None,
    *,
    m: int = 32,
    epsilon: float = DEFAULT_EPSILON,
) -> list[dict[str, object]]:
    """One row per (case, method): the :data:`MEASURES`, the unit error, the shape error against the
    true curve where the case has one, or the refusal message.

    Examples
    --------
    >>> from quatsym.keysets import hard_keys
    >>> from quatsym.methods import METHODS
    >>> rows = gallery_table({"nod": hard_keys()["nod"]}, {"slerp": METHODS["slerp"]})
    >>> rows[0]["case"], rows[0]["method"], round(float(np.degrees(rows[0]["path_length"])), 6)
    ('nod', 'slerp', 81.0)
    """
    chosen = dict(METHODS if methods is None else methods)
    rows: list[dict[str, object]] = []
    for case in gallery.values():
        for name, method in chosen.items():
            row: dict[str, object] = {"case": case.name, "method": name}
            try:
                curve = method(case.keys, case.times)
                s = case.times[:-1, None] + np.arange(m + 1)[None, :] / m * np.diff(case.times)[:, None]
                raw = np.asarray(curve(np.minimum(s.ravel(), case.times[-1])), dtype=float)
            except ValueError as err:
                row["refused"] = str(err).split("\n")[0][:240]
                rows.append(row)
                continue
            row["refused"] = ""
            row["unit_error"] = float(np.max(np.abs(np.linalg.norm(raw, axis=-1) - 1)))
            q = (raw / np.linalg.norm(raw, axis=-1, keepdims=True)).reshape(s.shape + (4,))
            row.update({key: float(v) for key, v in measure_samples(q, case.keys, epsilon).items()})
            if case.truth is not None:
                row["truth_distance"] = float(directed_distances(q.reshape(-1, 4), case.truth).max())
            rows.append(row)
    return rows


def evaluation_cost(
    methods: Mapping[str, Method] | None = None, keys: ArrayLike | None = None, *, samples: int = 100_000
) -> dict[str, float]:
    """Measured seconds per 10⁶ samples of each method (``samples`` evaluated once, scaled), construction excluded.

    Timings vary with the machine and its load: compare the methods within one call.
    The default keys are 10 keys of a seeded stratified walk.

    >>> from quatsym.methods import METHODS
    >>> sorted(evaluation_cost({"slerp": METHODS["slerp"]}, samples=1000))
    ['slerp']
    """
    from .keysets import stratified_keys

    chosen = dict(METHODS if methods is None else methods)
    k = stratified_keys(count=1, n_keys=10, seed=0).keys[1, 1, 0] if keys is None else np.asarray(keys, dtype=float)
    times = np.arange(k.shape[0], dtype=float)
    t = np.linspace(0, times[-1], samples)
    out: dict[str, float] = {}
    for name, method in chosen.items():
        curve = method(k, times)
        curve(t[:100])  # warm-up
        start = time.perf_counter()
        curve(t)
        out[name] = (time.perf_counter() - start) * 1e6 / samples
    return out
