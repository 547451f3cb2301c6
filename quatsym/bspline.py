"""The cumulative cubic B-spline on S³ (Kim, Kim & Shin 1995), made to interpolate the keys: a C² peer.

M.-J. Kim, M.-S. Kim and S. Y. Shin, "A general construction scheme for unit
quaternion curves with simple high order derivatives", SIGGRAPH 1995
(Computer Graphics Proceedings, 369–376), build a unit-quaternion curve from
any spline basis Bⱼ by writing the R⁴ spline Σ pⱼBⱼ in cumulative form and
replacing each difference by a quaternion "difference" raised to a power:

    q(t) = p₋₁ · Πⱼ₌₀ⁿ exp(ωⱼ B̃ⱼ(t)),   ωⱼ = log(pⱼ₋₁⁻¹ pⱼ),   B̃ⱼ(t) = Σ_{l ≥ j} B_l(t),

(the paper's form q₀^{B̃₀} Π (qᵢ₋₁⁻¹qᵢ)^{B̃ᵢ} with B̃₋₁ ≡ 1).  The variant
implemented here:

* **basis**: the cubic B-spline basis on the knots tᵢ = the key times
  (non-uniform allowed), with three extra knots at each end placed by
  reflecting the first / last spacings (t₋ₖ = t₀ − (tₖ − t₀), tₙ₋₁₊ₖ =
  tₙ₋₁ + (tₙ₋₁ − tₙ₋₁₋ₖ)); B_j (j = −1 … n) is centred on t_j, so on
  [tᵢ, tᵢ₊₁] only B_{i−1} … B_{i+2} are non-zero and
  ``q(t) = p_{i−1} exp(ωᵢ B̃ᵢ) exp(ωᵢ₊₁ B̃ᵢ₊₁) exp(ωᵢ₊₂ B̃ᵢ₊₂)``.  The basis
  polynomials are computed per segment (Cox–de Boor) at construction.
  Since every B̃ⱼ is C² (for simple knots), so is q(t) — KKS's theorem.
* **end condition**: "natural" type: the phantom control points are
  p₋₁ = p₀ exp(−λ₀ log(p₀⁻¹p₁)) and pₙ = pₙ₋₁ exp(λ₁ log(pₙ₋₂⁻¹pₙ₋₁)), with
  λ chosen so that the R⁴ spline with the same control points has zero second
  derivative at the end (λ = B₁″(t₀)/B₋₁″(t₀); λ = 1 for uniform knots, i.e.
  ω₀ = ω₁).
* **interpolation** (not in the paper, whose curve approximates its control
  points): the control points p₀ … pₙ₋₁ are solved so that q(tₖ) = kₖ for
  every key.  Start from pₖ = kₖ; Newton's method on the residuals
  rₖ = log(kₖ q(tₖ)⁻¹) (space frame, 3-vectors) with corrections
  pₖ ← exp(δₖ) pₖ, the Jacobian ∂r/∂δ (block-tridiagonal: rₖ depends on
  pₖ₋₁, pₖ, pₖ₊₁) by forward differences, a step halved until max|r|
  decreases.
  Stop when max|rₖ| ≤ ``tol`` (default 1e-13, i.e. a rotation error of at
  most 2·tol rad); :data:`MAX_ITERATIONS` without convergence raise
  ``ValueError`` (far-apart keys, see there).
* **derivatives**: analytic — q is a product of exponentials with scalar
  exponents B̃ⱼ(t), so ω = 2q⁻¹q′ and ω′ follow from
  :func:`quatsym.products.exp_product` with θ = B̃ⱼ, θ′ = B̃ⱼ′, θ″ = B̃ⱼ″.

Keys are taken as given on S³ (no sign flips, ``shortest_path=True`` flips
them first, as for the other curves); ωⱼ uses the principal log, so
consecutive control points must not be antipodal.  Support: each B_j spans
four segments, but the interpolation solve is global — moving one key moves
the whole curve, decaying by about 2 − √3 ≈ 0.27 per segment (as for every
interpolating C² cubic spline).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric
from .products import ExpProduct, exp_product

Floats = NDArray[np.float64]

__all__ = ["CumulativeBSpline", "cubic_basis", "MAX_ITERATIONS"]

#: iterations of the interpolation solve before it gives up.
MAX_ITERATIONS = 60


def _cox_de_boor(knots: Floats, t: Floats) -> Floats:
    """Cubic B-splines with knots ``knots`` (..., 5) at t (..., P): right-continuous, shape (..., P)."""
    kn = knots[..., None, :]  # (..., 1, 5) against t (..., P, 1)
    tt = t[..., None]
    b = ((kn[..., :-1] <= tt) & (tt < kn[..., 1:])).astype(float)  # degree 0: (..., P, 4)
    for d in range(1, 4):
        left = (tt - kn[..., : 4 - d]) / (kn[..., d:4] - kn[..., : 4 - d]) * b[..., :-1]
        right = (kn[..., d + 1 : 5] - tt) / (kn[..., d + 1 : 5] - kn[..., 1 : 5 - d]) * b[..., 1:]
        b = left + right
    return np.asarray(b[..., 0], dtype=float)


def cubic_basis(times: ArrayLike) -> tuple[Floats, Floats]:
    """Per-segment cubic B-spline basis through knots at ``times``: coefficients (n − 1, 4, 4) and knots.

    ``C[i, r, c]`` is the coefficient of sᶜ (s = (t − tᵢ)/(tᵢ₊₁ − tᵢ) ∈ [0, 1])
    in B_{i−1+r} on segment i; the four rows sum to 1 (partition of unity).
    The returned knots are the times with three reflected extra knots at each end.

    Examples
    --------
    Uniform knots give the uniform cubic B-spline, ((1−s)³, 3s³ − 6s² + 4, …)/6:

    >>> C, _ = cubic_basis([0.0, 1.0, 2.0])
    >>> (6 * C[0]).round(12) + 0.0
    array([[ 1., -3.,  3., -1.],
           [ 4.,  0., -6.,  3.],
           [ 1.,  3.,  3., -3.],
           [ 0.,  0.,  0.,  1.]])
    """
    t = np.asarray(times, dtype=float)
    n = t.size
    lo = t[0] - (t[1:4] - t[0])[::-1] if n >= 4 else t[0] - (t[1] - t[0]) * np.arange(3, 0, -1)
    hi = t[-1] + (t[-1] - t[-4:-1])[::-1] if n >= 4 else t[-1] + (t[-1] - t[-2]) * np.arange(1, 4)
    knots = np.concatenate([lo, t, hi])  # knot tⱼ at index j + 3
    s = np.array([0.0, 1 / 3, 2 / 3, 1.0])
    vander = np.vander(s, 4, increasing=True)
    x = t[:-1, None] + s[None, :] * np.diff(t)[:, None]  # (n − 1, 4) sample points per segment
    x[:, -1] = np.nextafter(t[1:], t[:-1])  # stay inside the half-open segment
    i = np.arange(n - 1)
    # B_j (j = i − 1 + r) has the knots t_{j−2} … t_{j+2}, i.e. knots[j + 1 : j + 6]
    index = (i[:, None, None] + np.arange(4)[None, :, None]) + np.arange(5)[None, None, :]
    values = _cox_de_boor(knots[index], np.broadcast_to(x[:, None, :], (n - 1, 4, 4)))
    coef = np.einsum("cp,irp->irc", np.linalg.inv(vander), values)
    return coef, knots


def _solve_block_tridiagonal(jac: Floats, rhs: Floats) -> Floats:
    """x (n, 3) with J x = rhs for a block-tridiagonal J (3n × 3n, 3 × 3 blocks): block Thomas elimination.

    Falls back to a dense least-squares solve if the elimination meets a
    singular block or leaves a residual above 1e-10·|rhs| (no pivoting across blocks).
    """
    n = rhs.shape[0]
    blocks = jac.reshape(n, 3, n, 3)
    try:
        c_prime = np.empty((n, 3, 3))
        d_prime = np.empty((n, 3))
        for k in range(n):  # construction time: a loop over the keys
            diag = blocks[k, :, k, :]
            d = rhs[k].copy()
            if k > 0:
                lower = blocks[k, :, k - 1, :]
                diag = diag - lower @ c_prime[k - 1]
                d = d - lower @ d_prime[k - 1]
            upper = blocks[k, :, k + 1, :] if k < n - 1 else np.zeros((3, 3))
            sol = np.linalg.solve(diag, np.column_stack([upper, d]))
            c_prime[k], d_prime[k] = sol[:, :3], sol[:, 3]
        x = np.empty((n, 3))
        x[-1] = d_prime[-1]
        for k in range(n - 2, -1, -1):
            x[k] = d_prime[k] - c_prime[k] @ x[k + 1]
        if np.linalg.norm(jac @ x.ravel() - rhs.ravel()) <= 1e-10 * max(float(np.linalg.norm(rhs)), 1e-300):
            return x
    except np.linalg.LinAlgError:
        pass
    return np.asarray(np.linalg.lstsq(jac, rhs.ravel(), rcond=None)[0].reshape(n, 3), dtype=float)


def _polyval(coef: Floats, s: Floats, order: int) -> Floats:
    """Σ_c coef[..., c] · d^order/ds^order sᶜ, for coef (..., 4) and s broadcasting against (...)."""
    c = coef
    for _ in range(order):
        c = c[..., 1:] * np.arange(1, c.shape[-1])
    out = np.zeros(np.broadcast_shapes(c.shape[:-1], s.shape))
    for k in range(c.shape[-1] - 1, -1, -1):
        out = out * s + c[..., k]
    return out


class CumulativeBSpline:
    r"""q(t) = p_{i−1} exp(ωᵢ B̃ᵢ) exp(ωᵢ₊₁ B̃ᵢ₊₁) exp(ωᵢ₊₂ B̃ᵢ₊₂) on [tᵢ, tᵢ₊₁]: Kim–Kim–Shin, interpolating.

    .. math::

        q(t) = p_{i-1} \exp\bigl(\omega_i \tilde B_i(t)\bigr)
        \exp\bigl(\omega_{i+1} \tilde B_{i+1}(t)\bigr) \exp\bigl(\omega_{i+2} \tilde B_{i+2}(t)\bigr),
        \qquad t \in [t_i, t_{i+1}],

    with :math:`\omega_j = \log(p_{j-1}^{-1} p_j)` and the cumulative basis
    :math:`\tilde B_j = \sum_{l \ge j} B_l`.
    The module docstring states the variant: cubic B-spline basis on the key
    times, natural-type ends, control points solved so that q(tₖ) = kₖ.
    The curve is C² (angular velocity and acceleration continuous).

    Parameters
    ----------
    keys : array_like (n, 4)
        Unit quaternions, scalar first, n ≥ 2.
    times : array_like (n,), optional
        Strictly increasing key times (default 0, 1, …, n − 1).
    shortest_path : bool
        Flip key signs first so that ⟨kᵢ, kᵢ₊₁⟩ ≥ 0.
    tol : float
        Convergence criterion of the interpolation solve: max |log(kₖ q(tₖ)⁻¹)| ≤ tol.

    Attributes
    ----------
    keys, times : numpy.ndarray
        The (possibly flipped) keys (n, 4) and their times (n,).
    control_points : (n + 2, 4)
        p₋₁ … pₙ (the phantom ends included).
    iterations : int
        Iterations the interpolation solve took.
    residual : float
        max |log(kₖ q(tₖ)⁻¹)| at the end of the solve.

    Raises
    ------
    ValueError
        for fewer than two keys, non-unit or non-finite keys, times that are
        not strictly increasing or of the wrong length, consecutive antipodal
        control points, no convergence; on a call, t outside the domain.

    Examples
    --------
    >>> keys = numeric.exp([[0, 0, 0], [0.3, 0, 0], [0.3, 0.4, 0], [0.1, 0.5, 0.2]])
    >>> curve = CumulativeBSpline(keys, times=[0.0, 1.0, 1.5, 3.0])
    >>> curve.domain
    (0.0, 3.0)
    >>> bool(np.allclose(curve([0.0, 1.0, 1.5, 3.0]), keys, atol=1e-12))
    True
    >>> curve(0.7).shape, curve.angular_velocity([0.2, 2.5]).shape
    ((4,), (2, 3))
    >>> curve(3.5)
    Traceback (most recent call last):
    ...
    ValueError: t must lie in [0, 3]; got values from 3.5 to 3.5
    """

    def __init__(
        self,
        keys: ArrayLike | Sequence[Sequence[float]],
        times: ArrayLike | None = None,
        *,
        shortest_path: bool = False,
        tol: float = 1e-13,
    ) -> None:
        k = numeric.require_unit(numeric.as_quaternions(keys, "keys"), "keys")
        if k.ndim != 2 or k.shape[0] < 2:
            raise ValueError(f"keys must have shape (n, 4) with n >= 2, got {k.shape}")
        k = k / np.linalg.norm(k, axis=-1, keepdims=True)
        if shortest_path:
            signs = np.cumprod(np.where(np.sum(k[1:] * k[:-1], axis=-1) < 0, -1.0, 1.0))
            k = k * np.concatenate([[1.0], signs])[:, None]
        n = k.shape[0]
        if times is None:
            t = np.arange(n, dtype=float)
        else:
            t = np.asarray(times, dtype=float)
            if t.shape != (n,):
                raise ValueError(f"times must have shape ({n},) for {n} keys, got {t.shape}")
            if not np.all(np.isfinite(t)):
                raise ValueError("times contains NaN or infinite values")
            if np.any(np.diff(t) <= 0):
                i = int(np.flatnonzero(np.diff(t) <= 0)[0])
                raise ValueError(
                    f"times must be strictly increasing: times[{i}] = {t[i]} >= times[{i + 1}] = {t[i + 1]}"
                )
        if not (isinstance(tol, float) and tol > 0):
            raise ValueError(f"tol must be a positive float, got {tol!r}")
        self.keys, self.times, self.n = k, t, n
        self._coef, knots = cubic_basis(t)
        # cumulative basis per segment: rows B̃_{i}, B̃_{i+1}, B̃_{i+2} = suffix sums of B_{i-1+r}, r = 1, 2, 3
        self._cum = np.cumsum(self._coef[:, ::-1], axis=1)[:, ::-1][:, 1:]
        self._lambda = self._end_factors(knots)
        self._solve(tol)

    @property
    def domain(self) -> tuple[float, float]:
        """The parameter interval (t₀, tₙ₋₁)."""
        return (float(self.times[0]), float(self.times[-1]))

    def _end_factors(self, knots: Floats) -> tuple[float, float]:
        """λ at each end: B₁″(t₀)/B₋₁″(t₀) and B_{n−2}″(tₙ₋₁)/B_n″(tₙ₋₁) (zero second derivative of the R⁴ spline)."""
        c0, c1 = self._coef[0], self._coef[-1]
        d2_start = _polyval(c0, np.zeros(()), 2)  # B_{-1}, B_0, B_1, B_2 at s = 0
        d2_end = _polyval(c1, np.ones(()), 2)  # B_{n-3} … B_n at s = 1
        return float(d2_start[2] / d2_start[0]), float(d2_end[1] / d2_end[3])

    def _controls(self, p: Floats) -> tuple[Floats, Floats]:
        """Control points p₋₁ … pₙ (phantoms from the end condition) and ωⱼ = log(pⱼ₋₁⁻¹pⱼ), j = 0 … n.

        ``p`` is (..., n, 4); the results are (..., n + 2, 4) and (..., n + 1, 3).
        """
        la, lb = self._lambda
        w_first = numeric.log(numeric.multiply(numeric.conjugate(p[..., 0, :]), p[..., 1, :]))
        w_last = numeric.log(numeric.multiply(numeric.conjugate(p[..., -2, :]), p[..., -1, :]))
        first = numeric.multiply(p[..., 0, :], numeric.exp(-la * w_first))
        last = numeric.multiply(p[..., -1, :], numeric.exp(lb * w_last))
        ctrl = np.concatenate([first[..., None, :], p, last[..., None, :]], axis=-2)
        rel = numeric.multiply(numeric.conjugate(ctrl[..., :-1, :]), ctrl[..., 1:, :])
        bad = np.flatnonzero(
            np.any(np.linalg.norm(rel + np.array([1.0, 0, 0, 0]), axis=-1) <= 1e-9, axis=tuple(range(rel.ndim - 2)))
        )
        if bad.size:
            j = int(bad[0])
            raise ValueError(
                f"control points {j - 1} and {j} are antipodal: the cumulative B-spline needs "
                f"log(p_{j - 1}^-1 p_{j}); put keys closer together"
            )
        return ctrl, numeric.log(rel)

    def _at_knots(self, ctrl: Floats, omega: Floats) -> Floats:
        """q(tₖ) for every key time, for control points (..., n + 2, 4) and ωⱼ (..., n + 1, 3)."""
        i = np.minimum(np.arange(self.n), self.n - 2)
        s = np.where(np.arange(self.n) < self.n - 1, 0.0, 1.0)
        th = _polyval(self._cum[i], s[:, None], 0)  # (n, 3)
        v = np.stack([omega[..., i, :], omega[..., i + 1, :], omega[..., i + 2, :]], axis=-2)
        zero = np.zeros_like(th)
        return exp_product(ctrl[..., i, :], v, th, zero, zero).q

    def _residual(self, p: Floats) -> Floats:
        """rₖ = log(kₖ q(tₖ)⁻¹) for control points p (..., n, 4): (..., n, 3), space frame."""
        q = self._at_knots(*self._controls(p))
        return numeric.log(numeric.multiply(self.keys, numeric.conjugate(q)))

    def _jacobian(self, p: Floats, r: Floats, eps: float = 1e-7) -> Floats:
        """∂r/∂δ (3n × 3n) for pⱼ ← exp(δⱼ) pⱼ, by forward differences.

        rₖ depends on pₖ₋₁, pₖ, pₖ₊₁ only (the phantoms on p₀, p₁ and pₙ₋₂,
        pₙ₋₁), so the points j ≡ c (mod 3) are perturbed together: 9 batched
        evaluations whatever n.
        """
        n = self.n
        j_mat = np.zeros((n, 3, n, 3))
        rows = np.arange(n)
        moved = numeric.multiply(numeric.exp(eps * np.eye(3))[:, None, :], p[None])  # (3 directions, n, 4)
        colour = (rows[None, :] % 3 == np.arange(3)[:, None])[:, None, :, None]  # (3 colours, 1, n, 1)
        batch = np.where(colour, moved[None], p[None, None]).reshape(9, n, 4)
        diff = (self._residual(batch) - r) / eps  # (9, n, 3)
        for c in range(3):
            for d in range(3):
                for offset in (-1, 0, 1):  # column j = k + offset, if j ≡ c (mod 3)
                    k = rows[((rows + offset) % 3 == c) & (rows + offset >= 0) & (rows + offset < n)]
                    j_mat[k, :, k + offset, d] = diff[3 * c + d, k]
        return j_mat.reshape(3 * n, 3 * n)

    def _solve(self, tol: float) -> None:
        """Newton's method on r(p) = 0 with corrections pⱼ ← exp(δⱼ) pⱼ, halving steps that do not reduce |r|."""
        p = self.keys.copy()
        r = self._residual(p)
        residual = float(np.max(np.linalg.norm(r, axis=-1)))
        it = 0
        while residual > tol:
            it += 1
            if it > MAX_ITERATIONS:
                raise ValueError(
                    f"the interpolation solve did not converge in {MAX_ITERATIONS} iterations "
                    f"(residual {residual:.3g} rad > tol {tol:g}); keys too far apart for the cumulative "
                    "B-spline (steps near 180 degrees): put keys closer together"
                )
            delta = _solve_block_tridiagonal(self._jacobian(p, r), -r)
            for _ in range(8):
                trial = numeric.multiply(numeric.exp(delta), p)
                trial /= np.linalg.norm(trial, axis=-1, keepdims=True)
                r_trial = self._residual(trial)
                new = float(np.max(np.linalg.norm(r_trial, axis=-1)))
                if new < residual:
                    break
                delta = delta / 2
            else:
                continue
            p, r, residual = trial, r_trial, new
        self.iterations, self.residual = it, residual
        self.control_points, self._omega = self._controls(p)

    def _locate(self, t: ArrayLike) -> tuple[NDArray[np.intp], Floats, Floats, bool]:
        a = np.asarray(t, dtype=float)
        scalar = a.ndim == 0
        a = np.atleast_1d(a)
        if a.ndim != 1:
            raise ValueError(f"t must be a number or a 1-d array, got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("t contains NaN or infinite values")
        lo, hi = self.domain
        if a.size and (a.min() < lo or a.max() > hi):
            raise ValueError(f"t must lie in [{lo:g}, {hi:g}]; got values from {a.min()} to {a.max()}")
        i = np.clip(np.searchsorted(self.times, a, side="right") - 1, 0, self.n - 2)
        dt = self.times[i + 1] - self.times[i]
        return i, (a - self.times[i]) / dt, dt, scalar

    def evaluate(self, t: ArrayLike) -> ExpProduct:
        """q, body ω and body ω′ at t (N,), analytic (module docstring): (N, 4), (N, 3), (N, 3).

        >>> curve = CumulativeBSpline(numeric.exp([[0, 0, 0], [0, 0, 0.2], [0, 0, 0.4]]))
        >>> curve.evaluate([0.5]).omega.round(12) + 0.0     # a steady spin: ω = 0.4 z
        array([[0. , 0. , 0.4]])
        """
        i, s, dt, _ = self._locate(t)
        c = self._cum[i]  # (N, 3, 4)
        th = _polyval(c, s[:, None], 0)
        th1 = _polyval(c, s[:, None], 1) / dt[:, None]
        th2 = _polyval(c, s[:, None], 2) / dt[:, None] ** 2
        v = np.stack([self._omega[i], self._omega[i + 1], self._omega[i + 2]], axis=1)
        return exp_product(self.control_points[i], v, th, th1, th2)

    def __call__(self, t: ArrayLike) -> Floats:
        """q(t): shape (4,) for a number, (N, 4) for an array (N,)."""
        scalar = np.ndim(t) == 0
        q = self.evaluate(np.atleast_1d(np.asarray(t, dtype=float))).q
        q = q / np.linalg.norm(q, axis=-1, keepdims=True)
        return q[0] if scalar else q

    def angular_velocity(self, t: ArrayLike, frame: str = "body") -> Floats:
        """ω(t), body (2q⁻¹q′) or space (2q′q⁻¹) frame, analytic."""
        return self._frame(t, frame, 0)

    def angular_acceleration(self, t: ArrayLike, frame: str = "body") -> Floats:
        """ω′(t), body or space frame, analytic (continuous: the curve is C²)."""
        return self._frame(t, frame, 1)

    def derivative(self, t: ArrayLike) -> Floats:
        """dq/dt = ½ q ω (ω in the body frame).

        >>> curve = CumulativeBSpline(numeric.exp([[0, 0, 0], [0, 0, 0.2], [0, 0, 0.4]]))
        >>> curve.derivative(0.0).round(12) + 0.0
        array([0. , 0. , 0. , 0.2])
        """
        scalar = np.ndim(t) == 0
        e = self.evaluate(np.atleast_1d(np.asarray(t, dtype=float)))
        w = np.concatenate([np.zeros(e.omega.shape[:-1] + (1,)), e.omega], axis=-1)
        d = numeric.multiply(e.q, w) / 2
        return d[0] if scalar else d

    def _frame(self, t: ArrayLike, frame: str, which: int) -> Floats:
        if frame not in ("body", "space"):
            raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
        scalar = np.ndim(t) == 0
        e = self.evaluate(np.atleast_1d(np.asarray(t, dtype=float)))
        out = (e.omega, e.omega_dot)[which] if frame == "body" else e.space()[which]
        return out[0] if scalar else out

    def __repr__(self) -> str:
        return f"CumulativeBSpline({self.n} keys, domain {self.domain})"
