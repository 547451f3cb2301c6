"""Ground-truth smooth motions with analytic q(t), ω(t), ω′(t), and keys sampled from them.

A :class:`RotationProduct` is the motion

    q(t) = q₀ · Πₖ exp(½ φₖ(t) aₖ),   φₖ(t) = cₖ t + Aₖ sin(νₖ t + ψₖ),

a product of K rotations about fixed unit axes aₖ (in the body frame of the
factors before it) by smooth angles φₖ(t): a steady spin (K = 1, A = 0) is a
great circle of S³; more factors give a generic smooth motion.  Its body
angular velocity ω = 2q⁻¹q′ and ω′ are exact (:func:`quatsym.products.exp_product`).
The class is *batched*: every parameter may carry leading axes (many motions),
and ``motion(t)`` for t of shape (N,) returns (..., N, 4), scalar first —
for a single motion the calling convention of the curves, (N, 4).

:func:`random_motions` draws a seeded batch; :func:`key_ladder` samples keys
at spacings h, h/2, h/4, … over one span (so the same motion is keyed ever
more densely), as a convergence study needs; :meth:`RotationProduct.closest_time`
finds, for given orientations, the time of the nearest point of the motion
(Newton's method on ⟨p, q(t)⟩², sign-invariant) — the "shape" error with
timing factored out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric
from .measures import rotation_angle
from .products import ExpProduct, exp_product

Floats = NDArray[np.float64]

__all__ = ["RotationProduct", "random_motions", "KeyLadder", "key_ladder"]


def _time_array(t: ArrayLike) -> tuple[Floats, bool]:
    a = np.asarray(t, dtype=float)
    if a.ndim > 1:
        raise ValueError(f"t must be a number or a 1-d array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("t contains NaN or infinite values")
    return np.atleast_1d(a), a.ndim == 0


@dataclass(frozen=True)
class RotationProduct:
    """q(t) = q₀ Πₖ exp(½ φₖ(t) aₖ), φₖ(t) = cₖ t + Aₖ sin(νₖ t + ψₖ): a smooth motion, batched.

    Parameters
    ----------
    q0 : array (..., 4)
        Unit quaternion at the start (the left factor).
    axes : array (..., K, 3)
        Unit rotation axes aₖ.
    rate, amplitude, frequency, phase : arrays (..., K)
        cₖ (rad per unit t), Aₖ (rad), νₖ (rad per unit t), ψₖ (rad).

    Raises
    ------
    ValueError
        for non-unit q0 or axes, mismatched shapes, non-finite values.

    Examples
    --------
    A steady spin at 1 rad per unit t about z: q(t) = exp(t/2 · z), ω = z.

    >>> spin = RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 1.0], 1.0)
    >>> spin(np.pi).round(12) + 0.0
    array([0., 0., 0., 1.])
    >>> spin.angular_velocity([0.0, 2.0])
    array([[0., 0., 1.],
           [0., 0., 1.]])
    """

    q0: Floats
    axes: Floats
    rate: Floats
    amplitude: Floats
    frequency: Floats
    phase: Floats

    def __post_init__(self) -> None:
        q0 = numeric.require_unit(self.q0, "q0")
        axes = np.asarray(self.axes, dtype=float)
        if axes.ndim < 2 or axes.shape[-1] != 3:
            raise ValueError(f"axes must have shape (..., K, 3), got {axes.shape}")
        if not np.all(np.isfinite(axes)) or np.any(np.abs(np.linalg.norm(axes, axis=-1) - 1) > 1e-9):
            raise ValueError("axes must be finite unit 3-vectors")
        arrays = [np.asarray(getattr(self, n), dtype=float) for n in ("rate", "amplitude", "frequency", "phase")]
        for name, a in zip(("rate", "amplitude", "frequency", "phase"), arrays, strict=True):
            if not np.all(np.isfinite(a)):
                raise ValueError(f"{name} contains NaN or infinite values")
        try:
            shape = np.broadcast_shapes(q0.shape[:-1] + (axes.shape[-2],), axes.shape[:-1], *(a.shape for a in arrays))
        except ValueError:
            raise ValueError(
                "q0 (..., 4), axes (..., K, 3) and rate, amplitude, frequency, phase (..., K) do not broadcast: "
                f"{q0.shape}, {axes.shape}, {[a.shape for a in arrays]}"
            ) from None
        object.__setattr__(self, "q0", np.broadcast_to(q0, shape[:-1] + (4,)))
        object.__setattr__(self, "axes", np.broadcast_to(axes, shape + (3,)))
        for name, a in zip(("rate", "amplitude", "frequency", "phase"), arrays, strict=True):
            object.__setattr__(self, name, np.broadcast_to(a, shape))

    @classmethod
    def steady(cls, q0: ArrayLike, axis: ArrayLike, speed: float) -> RotationProduct:
        """q(t) = q₀ exp(½ speed · t · axis): constant ω = speed · axis (a great circle of S³).

        >>> RotationProduct.steady([1.0, 0, 0, 0], [1.0, 0, 0], 2.0).shape
        ()
        """
        a = np.asarray(axis, dtype=float)
        return cls(
            np.asarray(q0, dtype=float), a[None, :], np.array([float(speed)]), np.zeros(1), np.zeros(1), np.zeros(1)
        )

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape (leading axes of the parameters); () for one motion."""
        return tuple(self.q0.shape[:-1])

    def __len__(self) -> int:
        if not self.shape:
            raise TypeError("a single RotationProduct has no len()")
        return self.shape[0]

    def __getitem__(self, index: int | slice) -> RotationProduct:
        """The motion(s) at ``index`` of the first batch axis.

        >>> random_motions(5, seed=0)[2].shape
        ()
        """
        if not self.shape:
            raise TypeError("a single RotationProduct cannot be indexed")
        return RotationProduct(
            self.q0[index],
            self.axes[index],
            self.rate[index],
            self.amplitude[index],
            self.frequency[index],
            self.phase[index],
        )

    def _angles(self, t: Floats) -> tuple[Floats, Floats, Floats]:
        """½φₖ and its derivatives at t (N,): shapes (..., N, K)."""
        tt = t[:, None]
        c, a, nu, psi = (x[..., None, :] for x in (self.rate, self.amplitude, self.frequency, self.phase))
        arg = nu * tt + psi
        phi = c * tt + a * np.sin(arg)
        phi1 = c + a * nu * np.cos(arg)
        phi2 = -a * nu**2 * np.sin(arg)
        return phi / 2, phi1 / 2, phi2 / 2

    def evaluate(self, t: ArrayLike) -> ExpProduct:
        """q, body ω and body ω′ at t (N,): arrays (..., N, 4), (..., N, 3), (..., N, 3).

        >>> spin = RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 1.0], 1.0)
        >>> spin.evaluate([0.0]).omega_dot
        array([[0., 0., 0.]])
        """
        ta, _ = _time_array(t)
        th, th1, th2 = self._angles(ta)
        return exp_product(self.q0[..., None, :], self.axes[..., None, :, :], th, th1, th2)

    def __call__(self, t: ArrayLike) -> Floats:
        """q(t): shape (..., 4) for a number t, (..., N, 4) for an array (N,)."""
        ta, scalar = _time_array(t)
        q = self.evaluate(ta).q
        return q[..., 0, :] if scalar else q

    def angular_velocity(self, t: ArrayLike, frame: str = "body") -> Floats:
        """ω(t): body frame 2q⁻¹q′ (default) or space frame 2q′q⁻¹; shape (..., N, 3) or (..., 3).

        >>> m = RotationProduct.steady(numeric.exp([0.3, 0, 0]), [0, 0, 1.0], 1.0)
        >>> m.angular_velocity(0.0, "space").round(12) + 0.0
        array([ 0.      , -0.564642,  0.825336])
        """
        return self._frame(t, frame, acceleration=False)

    def angular_acceleration(self, t: ArrayLike, frame: str = "body") -> Floats:
        """ω′(t) in the body or space frame; shape as :meth:`angular_velocity`.

        >>> RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 1.0], 1.0).angular_acceleration(1.0)
        array([0., 0., 0.])
        """
        return self._frame(t, frame, acceleration=True)

    def _frame(self, t: ArrayLike, frame: str, acceleration: bool) -> Floats:
        if frame not in ("body", "space"):
            raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
        ta, scalar = _time_array(t)
        e = self.evaluate(ta)
        out = (e.omega_dot if acceleration else e.omega) if frame == "body" else e.space()[int(acceleration)]
        return out[..., 0, :] if scalar else out

    def closest_time(
        self, points: ArrayLike, start: ArrayLike, span: tuple[float, float], iterations: int = 8
    ) -> Floats:
        """t* in ``span`` maximizing ⟨p, q(t)⟩² for each point p (Newton's method from ``start``).

        With g(t) = ⟨p, q⟩⟨p, q′⟩ (½ the derivative of ⟨p, q⟩²),
        g′ = ⟨p, q′⟩² + ⟨p, q⟩⟨p, q″⟩, q′ = ½qω, q″ = ¼qω² + ½qω′; the step
        −g/g′ is taken only where g′ < 0 (near a maximum), then t is clamped
        to ``span``; the better of ``start`` and the last iterate is kept.

        Parameters
        ----------
        points : array (..., N, 4)
            Unit quaternions (batch axes as the motion's).
        start : array (..., N) or (N,)
            First guesses (e.g. the times at which the points were drawn).
        span : (lo, hi)
            The time interval searched.
        iterations : int
            Newton steps taken (default 8).

        Returns
        -------
        numpy.ndarray (..., N)
            The times t*.

        Examples
        --------
        >>> spin = RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 1.0], 1.0)
        >>> p = spin(np.array([0.7]))
        >>> spin.closest_time(p, np.array([0.5]), (0.0, 2.0)).round(12)
        array([0.7])
        """
        p = np.asarray(points, dtype=float)
        lo, hi = float(span[0]), float(span[1])
        t = np.clip(np.broadcast_to(np.asarray(start, dtype=float), p.shape[:-1]).copy(), lo, hi)
        first = t.copy()
        first_angle: Floats | None = None
        for _ in range(iterations):
            e = self._pointwise(t)
            q, w, wd = e.q, e.omega, e.omega_dot
            if first_angle is None:
                first_angle = rotation_angle(p, q)
            wq = np.concatenate([np.zeros(w.shape[:-1] + (1,)), w], axis=-1)
            wdq = np.concatenate([np.zeros(wd.shape[:-1] + (1,)), wd], axis=-1)
            q1 = numeric.multiply(q, wq) / 2
            q2 = numeric.multiply(q1, wq) / 2 + numeric.multiply(q, wdq) / 2
            a, b, c = (np.sum(p * x, axis=-1) for x in (q, q1, q2))
            g = a * b
            g1 = b**2 + a * c
            step = np.where(g1 < 0, -g / np.where(g1 < 0, g1, -1.0), 0.0)
            t = np.clip(t + step, lo, hi)
            if np.all(np.abs(step) <= 1e-13 * max(1.0, abs(lo), abs(hi))):
                break
        if first_angle is None:
            return t
        better = rotation_angle(p, self._pointwise(t).q) <= first_angle
        return np.where(better, t, first)

    def _pointwise(self, t: Floats) -> ExpProduct:
        """q, ω, ω′ at times t of shape (..., N) (one time array per motion)."""
        tt = t[..., None]
        c, a, nu, psi = (x[..., None, :] for x in (self.rate, self.amplitude, self.frequency, self.phase))
        arg = nu * tt + psi
        th = (c * tt + a * np.sin(arg)) / 2
        th1 = (c + a * nu * np.cos(arg)) / 2
        th2 = -a * nu**2 * np.sin(arg) / 2
        return exp_product(self.q0[..., None, :], self.axes[..., None, :, :], th, th1, th2)


def random_motions(
    count: int,
    seed: int = 0,
    *,
    factors: int = 3,
    speed: float = 1.0,
    wobble: float = 0.6,
    frequency: tuple[float, float] = (0.5, 2.0),
) -> RotationProduct:
    """A seeded batch of ``count`` random smooth motions (:class:`RotationProduct` with K = ``factors``).

    q₀ and the axes are uniform (on S³ and S²); the rates cₖ are uniform in
    [−speed, speed], the amplitudes Aₖ in [0, wobble], the frequencies νₖ in
    ``frequency`` and the phases ψₖ in [0, 2π).  So |ω| is of order
    ``speed + wobble·max(frequency)`` rad per unit t.

    Examples
    --------
    >>> m = random_motions(200, seed=1)
    >>> m.shape, m(np.linspace(0, 4, 9)).shape
    ((200,), (200, 9, 4))
    >>> bool(np.array_equal(random_motions(200, seed=1)(0.5), m(0.5)))   # seeded
    True
    """
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 1:
        raise ValueError(f"count must be a positive integer, got {count!r}")
    if isinstance(factors, bool) or not isinstance(factors, (int, np.integer)) or factors < 1:
        raise ValueError(f"factors must be a positive integer, got {factors!r}")
    rng = np.random.default_rng(seed)
    q0 = rng.standard_normal((count, 4))
    q0 /= np.linalg.norm(q0, axis=-1, keepdims=True)
    axes = rng.standard_normal((count, factors, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    rate = rng.uniform(-speed, speed, (count, factors))
    amplitude = rng.uniform(0, wobble, (count, factors))
    nu = rng.uniform(frequency[0], frequency[1], (count, factors))
    psi = rng.uniform(0, 2 * np.pi, (count, factors))
    return RotationProduct(q0, axes, rate, amplitude, nu, psi)


@dataclass(frozen=True)
class KeyLadder:
    """Keys of a motion at spacings h₀, h₀/2, h₀/4, … over one span (from :func:`key_ladder`).

    Attributes
    ----------
    spacings : (levels,)
        h at each level, coarsest first.
    times : tuple of (nₗ,) arrays
        Key times t₀ + j·h at each level.
    keys : tuple of (..., nₗ, 4) arrays
        q(times) at each level (batch axes of the motion first).
    span : tuple of float
        ``(t₀, t₁)``, the span the keys cover.
    """

    spacings: Floats
    times: tuple[Floats, ...]
    keys: tuple[Floats, ...]
    span: tuple[float, float]


def key_ladder(
    motion: RotationProduct, span: tuple[float, float] = (0.0, 4.0), segments: int = 8, levels: int = 4
) -> KeyLadder:
    """Keys q(t₀ + j h) at h = (t₁ − t₀)/(segments · 2ˡ), l = 0 … levels − 1.

    Every level keys the whole span (its last key at t₁), so the errors at
    the levels are comparable and the coarse keys are a subset of the fine ones.

    Examples
    --------
    >>> lad = key_ladder(RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 1.0], 1.0), (0.0, 2.0), 4, 3)
    >>> lad.spacings, [k.shape for k in lad.keys]
    (array([0.5  , 0.25 , 0.125]), [(5, 4), (9, 4), (17, 4)])
    """
    lo, hi = float(span[0]), float(span[1])
    if not (np.isfinite(lo) and np.isfinite(hi) and hi > lo):
        raise ValueError(f"span must be a finite interval (lo, hi) with hi > lo, got {span!r}")
    if segments < 1 or levels < 1:
        raise ValueError(f"segments and levels must be positive, got {segments} and {levels}")
    counts = [segments * 2**level for level in range(levels)]
    times = tuple(np.linspace(lo, hi, n + 1) for n in counts)
    keys = tuple(motion(t) for t in times)
    return KeyLadder(np.array([(hi - lo) / n for n in counts]), times, keys, (lo, hi))
