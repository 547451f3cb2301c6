"""Products of exponentials q = p · Πₖ exp(θₖ vₖ): value, body angular velocity ω and ω′ in closed form.

Both the ground-truth motions (:mod:`quatsym.motions`) and the cumulative
B-spline (:mod:`quatsym.bspline`) are such products, with fixed pure
quaternions ``vₖ`` (3-vectors, any length) and scalar functions ``θₖ(t)``.
Conventions of :mod:`quatsym.numeric`: scalar first, Hamilton product,
``exp(θv) = cos(θ|v|) + sin(θ|v|) v/|v|`` (so ``exp(θv)`` rotates by the
angle ``2θ|v|`` about ``v``).  With ``Rₖ = Π_{j>k} exp(θⱼ vⱼ)`` (``R_K = 1``)
and the body-frame vectors ``wₖ = R̄ₖ vₖ Rₖ`` (``vₖ`` rotated by ``Rₖ⁻¹``):

* body angular velocity ``ω = 2 q⁻¹ q′ = Σₖ 2θₖ′ wₖ``;
* since ``wₖ′ = wₖ × Ωₖ`` with ``Ωₖ = Σ_{j>k} 2θⱼ′ wⱼ`` (the body angular
  velocity of ``Rₖ``; from ``Rₖ′ = Rₖ Ωₖ/2`` and ``ab − ba = 2 a × b`` for
  pure a, b): ``ω′ = Σₖ (2θₖ″ wₖ + 2θₖ′ wₖ × Ωₖ)``;
* the space frame: ``ω_s = q ω q̄`` and ``ω_s′ = q ω′ q̄`` (|ω′| is the same
  in both frames).

Everything broadcasts over leading axes; the only Python loop is over the
K factors, never over samples.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric

Floats = NDArray[np.float64]

__all__ = ["ExpProduct", "exp_product", "rotate"]


def _cross(a: Floats, b: Floats) -> Floats:
    """a × b over the last axis (numpy.cross without its axis bookkeeping, which dominates for small arrays)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def rotate(q: ArrayLike, v: ArrayLike) -> Floats:
    """q v q̄ for unit q (..., 4) and vectors v (..., 3): v rotated by q, broadcasting.

    Examples
    --------
    >>> q = numeric.exp([0, 0, np.pi / 4])          # a quarter turn about z
    >>> rotate(q, [1.0, 0, 0]).round(12) + 0.0
    array([0., 1., 0.])
    """
    qa = np.asarray(q, dtype=float)
    va = np.asarray(v, dtype=float)
    if qa.shape[-1:] != (4,) or va.shape[-1:] != (3,):
        raise ValueError(f"rotate needs q of shape (..., 4) and v of shape (..., 3), got {qa.shape} and {va.shape}")
    w, r = qa[..., :1], qa[..., 1:]
    t = 2 * _cross(r, va)
    return np.asarray(va + w * t + _cross(r, t), dtype=float)


@dataclass(frozen=True)
class ExpProduct:
    """q, body ω and body ω′ of a product of exponentials (from :func:`exp_product`).

    Attributes
    ----------
    q : (..., 4)
        The product p Πₖ exp(θₖ vₖ).
    omega : (..., 3)
        Body angular velocity 2 q⁻¹ q′.
    omega_dot : (..., 3)
        Its derivative ω′ (body frame).
    """

    q: Floats
    omega: Floats
    omega_dot: Floats

    def space(self) -> tuple[Floats, Floats]:
        """(ω_s, ω_s′) = (q ω q̄, q ω′ q̄): the space-frame angular velocity and acceleration.

        >>> e = exp_product([1.0, 0, 0, 0], [[0, 0, 0.5]], [2.0], [1.0], [0.0])
        >>> [x.round(12) + 0.0 for x in e.space()]
        [array([0., 0., 1.]), array([0., 0., 0.])]
        """
        return rotate(self.q, self.omega), rotate(self.q, self.omega_dot)


def exp_product(
    p: ArrayLike, v: ArrayLike, theta: ArrayLike, theta_dot: ArrayLike, theta_ddot: ArrayLike
) -> ExpProduct:
    """q = p Πₖ exp(θₖ vₖ) with ω = Σ 2θₖ′wₖ and ω′ = Σ (2θₖ″wₖ + 2θₖ′ wₖ × Ωₖ) (module docstring).

    Parameters
    ----------
    p : array (..., 4)
        Unit quaternions (the left factor).
    v : array (..., K, 3)
        The pure quaternions vₖ, as vectors.
    theta, theta_dot, theta_ddot : arrays (..., K)
        θₖ and its first two derivatives; all arguments broadcast against each other.

    Returns
    -------
    ExpProduct
        q, ω and ω′ at each sample.

    Examples
    --------
    A steady spin exp(t·v) about z with |v| = 0.5: ω = 2v, ω′ = 0.

    >>> e = exp_product([1.0, 0, 0, 0], [[0, 0, 0.5]], [2.0], [1.0], [0.0])
    >>> e.q.round(6), e.omega, e.omega_dot
    (array([0.540302, 0.      , 0.      , 0.841471]), array([0., 0., 1.]), array([0., 0., 0.]))

    Two factors about different axes: ω′ has the term 2θ₁′ w₁ × Ω₁.

    >>> e = exp_product([1.0, 0, 0, 0], [[1.0, 0, 0], [0, 0, 1.0]], [0.0, 0.0], [1.0, 1.0], [0.0, 0.0])
    >>> e.omega, e.omega_dot
    (array([2., 0., 2.]), array([ 0., -4.,  0.]))
    """
    pa = numeric.as_quaternions(p, "p")
    va = np.asarray(v, dtype=float)
    if va.ndim < 2 or va.shape[-1] != 3:
        raise ValueError(f"v must have shape (..., K, 3), got {va.shape}")
    th, th1, th2 = (np.asarray(x, dtype=float) for x in (theta, theta_dot, theta_ddot))
    shape = np.broadcast_shapes(pa.shape[:-1] + (va.shape[-2],), va.shape[:-1], th.shape, th1.shape, th2.shape)
    k_count = shape[-1]
    va = np.broadcast_to(va, shape + (3,))
    th, th1, th2 = (np.broadcast_to(x, shape) for x in (th, th1, th2))
    lead = shape[:-1]
    r = np.zeros(lead + (4,))
    r[..., 0] = 1.0
    omega = np.zeros(lead + (3,))
    omega_dot = np.zeros(lead + (3,))
    for k in range(k_count - 1, -1, -1):  # from the right: R_k, then R_{k-1} = exp(θ_k v_k) R_k
        w = rotate(numeric.conjugate(r), va[..., k, :])
        omega_dot += 2 * th2[..., k, None] * w + 2 * th1[..., k, None] * _cross(w, omega)
        omega += 2 * th1[..., k, None] * w
        r = numeric.multiply(numeric.exp(th[..., k, None] * va[..., k, :]), r)
    q = numeric.multiply(np.broadcast_to(pa, lead + (4,)), r)
    return ExpProduct(q=q, omega=omega, omega_dot=omega_dot)
