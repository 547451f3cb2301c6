"""Key sets for a fair comparison: turn angle and step size varied independently, and a gallery of hard keys.

For keys kᵢ the **step** at segment i is the rotation kᵢ⁻¹kᵢ₊₁ = exp(½ φᵢ aᵢ)
(angle φᵢ about the body axis aᵢ), and the **turn** at an interior key i is
the angle ψᵢ = ∠(aᵢ₋₁, aᵢ) between consecutive step axes: ψ = 0 for keys
on one steady spin (a great circle of S³), ψ = 180° for a reversal (a nod).
:func:`step_and_turn` measures both for any keys.

* :func:`stratified_keys` — a seeded grid of strata: for each turn range and
  each step range, ``count`` walks with φᵢ and ψᵢ drawn uniformly from them
  (the axis turns by ψᵢ about a uniformly random perpendicular), so step size
  and turn angle vary independently; the first turn range is a gently
  turning stratum (0–10°).
* :func:`hard_keys` — the gallery: nod, hold (exact and float32-noisy),
  near-repeat, A–B–A, slow dense keys, far-apart keys, keys on one circle of
  S³ (the circular blend's best case) and antipodal-arc keys.

All keys are scalar first and sign-consistent (⟨kᵢ, kᵢ₊₁⟩ > 0) unless a
case says otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric

Floats = NDArray[np.float64]

__all__ = [
    "step_and_turn",
    "StratifiedKeys",
    "stratified_keys",
    "TURN_STRATA",
    "STEP_STRATA",
    "HardKeys",
    "hard_keys",
    "small_circle",
    "gentle_walks",
]

#: turn-angle ranges (degrees) of :func:`stratified_keys`: gentle, moderate, sharp, reversing.
TURN_STRATA: tuple[tuple[float, float], ...] = ((0.0, 10.0), (20.0, 45.0), (60.0, 100.0), (120.0, 170.0))
#: step-angle ranges (degrees) of :func:`stratified_keys`: small, medium, large.
STEP_STRATA: tuple[tuple[float, float], ...] = ((5.0, 15.0), (25.0, 45.0), (60.0, 90.0))


def _relative_log(p: Floats, q: Floats) -> Floats:
    r = numeric.multiply(numeric.conjugate(p), q)
    r = np.where(r[..., :1] < 0, -r, r)
    return numeric.log(r)


def gentle_walks(k0: ArrayLike, e: ArrayLike, r: ArrayLike, step: float = 0.3) -> Floats:
    """Walks k_{j+1} = k_j exp(step·(e + r_j/2)) from draws of a witness's samplers: keys (N, len(r) + 1, 4).

    ``k0`` (N, 4) unit quaternions, ``e`` (N, 3) and each ``r[j]`` (N, 3) unit
    vectors (``r`` of shape (m, N, 3)).  The step axes e + r_j/2 differ from
    e by at most 30°, so consecutive axes turn by at most 60° and every step
    is a rotation by 2·step·|e + r_j/2| ∈ [step, 3·step] — keys that never
    turn back, on which :class:`quatsym.CircularBlend` takes no fallback for
    moderate steps (notebooks 06 and 07 witness the method's continuity on them).

    >>> rng = np.random.default_rng(0)
    >>> unit = lambda a: a / np.linalg.norm(a, axis=-1, keepdims=True)
    >>> k = gentle_walks(unit(rng.normal(size=(3, 4))), unit(rng.normal(size=(3, 3))), unit(rng.normal(size=(4, 3, 3))))
    >>> k.shape, bool(np.allclose(np.linalg.norm(k, axis=-1), 1))
    ((3, 5, 4), True)
    >>> bool(np.degrees(step_and_turn(k)[1]).max() <= 60)
    True
    """
    keys = [numeric.as_quaternions(k0)]
    e_ = np.asarray(e, dtype=float)
    for rj in np.asarray(r, dtype=float):
        keys.append(numeric.multiply(keys[-1], numeric.exp(step * (e_ + rj / 2))))
    return np.stack(keys, axis=-2)


def step_and_turn(keys: ArrayLike) -> tuple[Floats, Floats]:
    """(φ, ψ): step angles (..., n − 1) and turn angles at the interior keys (..., n − 2), radians.

    φᵢ = ∠(kᵢ, kᵢ₊₁) (rotation angle, sign-invariant); ψᵢ = ∠(log(kᵢ₋₁⁻¹kᵢ), log(kᵢ⁻¹kᵢ₊₁)).

    Examples
    --------
    >>> x, y = numeric.exp(np.radians([[10, 0, 0], [0, 10, 0]]) / 2)   # steps of 10 degrees about x, then y
    >>> keys = np.stack([[1.0, 0, 0, 0], x, numeric.multiply(x, y)])
    >>> [np.degrees(a).round(6) for a in step_and_turn(keys)]
    [array([10., 10.]), array([90.])]
    """
    k = numeric.as_quaternions(keys, "keys")
    w = 2 * _relative_log(k[..., :-1, :], k[..., 1:, :])
    phi = np.linalg.norm(w, axis=-1)
    a, b = w[..., :-1, :], w[..., 1:, :]
    psi = np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1))
    return phi, psi


def _unit_rows(rng: np.random.Generator, shape: tuple[int, ...], dim: int) -> Floats:
    x = rng.standard_normal(shape + (dim,))
    return np.asarray(x / np.linalg.norm(x, axis=-1, keepdims=True), dtype=float)


def _walks(first: Floats, axis0: Floats, phi: Floats, psi: Floats, rng: np.random.Generator) -> Floats:
    """Keys from q₀, the first axis, steps φ (..., n − 1) and turns ψ (..., n − 2): vectorized over walks."""
    count = phi.shape[:-1]
    n_steps = phi.shape[-1]
    axes = np.empty(count + (n_steps, 3))
    axes[..., 0, :] = axis0
    for i in range(1, n_steps):  # a loop over the keys of a walk, vectorized over walks
        a = axes[..., i - 1, :]
        r = rng.standard_normal(count + (3,))
        perp = r - np.sum(r * a, axis=-1, keepdims=True) * a
        perp /= np.linalg.norm(perp, axis=-1, keepdims=True)
        ang = psi[..., i - 1, None]
        axes[..., i, :] = np.cos(ang) * a + np.sin(ang) * perp
    steps = numeric.exp(axes * (phi / 2)[..., None])
    keys = np.empty(count + (n_steps + 1, 4))
    keys[..., 0, :] = first
    for i in range(n_steps):
        keys[..., i + 1, :] = numeric.multiply(keys[..., i, :], steps[..., i, :])
    return keys


@dataclass(frozen=True)
class StratifiedKeys:
    """Walks on a grid of (turn, step) strata, from :func:`stratified_keys`.

    Attributes
    ----------
    keys : numpy.ndarray, shape (turns, steps, count, n, 4)
        The walks, ``count`` per (turn, step) cell.
    turn_strata, step_strata : tuple of (float, float)
        The ranges of each stratum, in degrees.
    seed : int
        The seed the walks were drawn with.
    """

    keys: Floats
    turn_strata: tuple[tuple[float, float], ...]
    step_strata: tuple[tuple[float, float], ...]
    seed: int

    def labels(self) -> list[list[str]]:
        """'turn a–b°, step c–d°' for every cell, [turn][step]."""
        return [
            [f"turn {t[0]:g}-{t[1]:g} deg, step {s[0]:g}-{s[1]:g} deg" for s in self.step_strata]
            for t in self.turn_strata
        ]


def _strata(value: object, name: str) -> tuple[tuple[float, float], ...]:
    try:
        out = tuple((float(lo), float(hi)) for lo, hi in value)  # type: ignore[attr-defined]
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a sequence of (lo, hi) ranges in degrees, got {value!r}") from None
    if not out or any(not (0 <= lo <= hi <= 180) for lo, hi in out):
        raise ValueError(f"{name} must be non-empty ranges with 0 <= lo <= hi <= 180 degrees, got {out!r}")
    return out


def stratified_keys(
    count: int = 100,
    n_keys: int = 8,
    seed: int = 0,
    *,
    turns: tuple[tuple[float, float], ...] = TURN_STRATA,
    steps: tuple[tuple[float, float], ...] = STEP_STRATA,
) -> StratifiedKeys:
    """``count`` seeded walks of ``n_keys`` keys in every (turn, step) cell: φ ~ U(step), ψ ~ U(turn).

    q₀ and the first axis are uniform; each later axis is the previous one
    turned by ψ about a uniform perpendicular.  Turn and step are drawn
    independently, so the grid separates their effects.

    Examples
    --------
    >>> s = stratified_keys(count=5, n_keys=6, seed=1)
    >>> s.keys.shape
    (4, 3, 5, 6, 4)
    >>> phi, psi = step_and_turn(s.keys)
    >>> bool(np.all((np.degrees(psi[0]) >= 0) & (np.degrees(psi[0]) <= 10 + 1e-9)))
    True
    >>> bool(np.all((np.degrees(phi[:, 2]) >= 60 - 1e-9) & (np.degrees(phi[:, 2]) <= 90 + 1e-9)))
    True
    """
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 1:
        raise ValueError(f"count must be a positive integer, got {count!r}")
    if isinstance(n_keys, bool) or not isinstance(n_keys, (int, np.integer)) or n_keys < 3:
        raise ValueError(f"n_keys must be an integer >= 3 (a turn needs three keys), got {n_keys!r}")
    tr, st = _strata(turns, "turns"), _strata(steps, "steps")
    rng = np.random.default_rng(seed)
    shape = (len(tr), len(st), count)
    lo_t = np.radians([t[0] for t in tr])[:, None, None, None]
    hi_t = np.radians([t[1] for t in tr])[:, None, None, None]
    lo_s = np.radians([s[0] for s in st])[None, :, None, None]
    hi_s = np.radians([s[1] for s in st])[None, :, None, None]
    psi = lo_t + (hi_t - lo_t) * rng.uniform(size=shape + (n_keys - 2,))
    phi = lo_s + (hi_s - lo_s) * rng.uniform(size=shape + (n_keys - 1,))
    keys = _walks(_unit_rows(rng, shape, 4), _unit_rows(rng, shape, 3), phi, psi, rng)
    return StratifiedKeys(keys, tr, st, int(seed))


def small_circle(center: ArrayLike, u: ArrayLike, v: ArrayLike, rho: float, s: ArrayLike) -> Floats:
    """c(s) = cos ρ · center + sin ρ (cos s · u + sin s · v) for orthonormal center, u, v ∈ R⁴: a circle of S³.

    ρ = π/2 is a great circle; smaller ρ a small circle of radius sin ρ.

    >>> e = np.eye(4)
    >>> c = small_circle(e[0], e[1], e[2], np.pi / 3, [0.0, np.pi / 2])
    >>> np.linalg.norm(c, axis=-1).round(12)
    array([1., 1.])
    """
    sa = np.asarray(s, dtype=float)[..., None]
    c, uu, vv = (np.asarray(x, dtype=float) for x in (center, u, v))
    g = np.stack([c, uu, vv])
    if np.max(np.abs(g @ g.T - np.eye(3))) > 1e-9:
        raise ValueError("center, u and v must be orthonormal vectors of R^4")
    return np.asarray(np.cos(rho) * c + np.sin(rho) * (np.cos(sa) * uu + np.sin(sa) * vv), dtype=float)


@dataclass(frozen=True)
class HardKeys:
    """One case of the gallery: keys, their times, what is hard about them, and the true curve if known.

    Attributes
    ----------
    name : str
        The case's name in the gallery.
    keys : numpy.ndarray, shape (n, 4)
        The keys, unit quaternions, scalar first.
    times : numpy.ndarray, shape (n,)
        Their times.
    note : str
        What is hard about them.
    truth : numpy.ndarray, shape (M, 4), or None
        Dense samples of the curve the keys were taken from (for the circle case).
    """

    name: str
    keys: Floats
    times: Floats
    note: str
    truth: Floats | None = field(default=None)


def _about(axis: ArrayLike, degrees: ArrayLike, base: ArrayLike | None = None) -> Floats:
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    q = numeric.exp(np.radians(np.asarray(degrees, dtype=float))[:, None] / 2 * a)
    return q if base is None else numeric.multiply(base, q)


def hard_keys(seed: int = 0) -> dict[str, HardKeys]:
    """The hard-key gallery, by name (seeded; see the module docstring and each case's ``note``).

    Examples
    --------
    >>> g = hard_keys()
    >>> sorted(g)[:4]
    ['aba', 'antipodal_arcs', 'far_apart', 'hold_exact']
    >>> np.degrees(step_and_turn(g["nod"].keys)[0]).round(6)
    array([23., 17., 23., 18.])
    >>> float(np.abs(g["hold_float32"].keys[3] - g["hold_float32"].keys[2]).max()) < 1e-7
    True
    """
    rng = np.random.default_rng(seed)
    base = _unit_rows(rng, (), 4)
    walk_axes = _unit_rows(rng, (5,), 3)
    walk = np.empty((6, 4))
    walk[0] = base
    for i in range(5):
        walk[i + 1] = numeric.multiply(walk[i], numeric.exp(np.radians(30.0) / 2 * walk_axes[i]))
    out: dict[str, HardKeys] = {}

    def add(name: str, keys: Floats, note: str, times: Floats | None = None, truth: Floats | None = None) -> None:
        k = np.asarray(keys, dtype=float)
        t = np.arange(k.shape[0], dtype=float) if times is None else times
        out[name] = HardKeys(name, k, t, note, truth)

    add("nod", _about([1, 0, 0], [0, 23, 6, 29, 11], base), "a nod: 0, 23, 6, 29, 11 degrees about one axis")
    hold = np.concatenate([walk[:3], walk[2:3], walk[3:5]])
    add("hold_exact", hold, "a hold: key 2 repeated exactly (keys 2 and 3 equal), 30-degree steps around it")
    noisy = hold.astype(np.float32).astype(float)
    noisy /= np.linalg.norm(noisy, axis=-1, keepdims=True)
    noisy[3] = (hold[3] + rng.standard_normal(4) * 3e-8).astype(np.float32).astype(float)
    noisy[3] /= np.linalg.norm(noisy[3])
    add(
        "hold_float32",
        noisy,
        "the hold as exported through float32, with float32 noise on the repeat (|k3 - k2| about 1e-8); "
        "renormalized in float64",
    )
    near = hold.copy()
    near[3] = numeric.multiply(hold[2], numeric.exp(np.radians(0.01) / 2 * walk_axes[4]))
    add("near_repeat", near, "a near-repeat: key 3 is 0.01 degrees from key 2")
    a_key, b_key = walk[0], walk[1]
    add(
        "aba", np.stack([a_key, b_key, a_key, b_key, a_key]), "A-B-A-B-A: a swing between two orientations 30 deg apart"
    )
    drift = np.radians(1.0)
    phi = np.full(20, np.radians(0.05))
    psi = np.full(19, drift)
    slow = _walks(base[None], walk_axes[:1], phi[None], psi[None], rng)[0]
    add("slow_dense", slow, "slow dense keys: 21 keys, 0.05 degrees per key, the axis turning 1 degree per key")
    far = np.empty((5, 4))
    far[0] = base
    for i in range(4):
        far[i + 1] = numeric.multiply(far[i], numeric.exp(np.radians(150.0) / 2 * walk_axes[i]))
    add("far_apart", far, "far-apart keys: 150-degree steps about random axes")
    e = np.linalg.qr(rng.standard_normal((4, 4)))[0]
    s_keys = np.array([0.0, 0.45, 0.9, 1.5, 1.9, 2.4])
    rho = np.radians(60.0)
    circle_keys = small_circle(e[:, 0], e[:, 1], e[:, 2], rho, s_keys)
    truth = small_circle(e[:, 0], e[:, 1], e[:, 2], rho, np.linspace(0, 2.4, 2401))
    add(
        "one_circle",
        circle_keys,
        "keys on one small circle of S3 (radius sin 60 deg), unevenly spaced along it: the circular blend's best case",
        truth=truth,
    )
    # keys 1e-3 off one great circle, key 0 between keys 1 and 2: the circle through keys 0, 1, 2 reaches key 2
    # the long way round (through about -m), the circle through 1, 2, 3 the short way (through about m), so at
    # s = 1/2 of segment 1 the two arcs are nearly antipodal (exactly so in the limit of keys on the great circle).
    ang = np.array([0.3, 0.0, 1.0, 1.5])
    off = np.array([1e-3, 0.0, 0.0, -1e-3])
    arcs = np.stack([np.cos(ang) * np.cos(off), np.sin(ang) * np.cos(off), np.sin(off), 0 * ang], axis=-1)
    add(
        "antipodal_arcs",
        numeric.multiply(base, arcs),
        "keys 0.001 rad off one great circle, key 0 between keys 1 and 2: at segment 1 the two circles' arcs run "
        "in opposite directions round S3 (one short, one long) and are nearly antipodal at its middle",
    )
    return dict(sorted(out.items()))
