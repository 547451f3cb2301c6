"""Energy of a sampled rotation curve that counts the jumps of ω at the keys.

:func:`quatsym.measures.curve_measures` gives the energy ∫|ω′|² *inside*
the segments, which a curve with velocity jumps at the keys (piecewise
slerp, the linear circular blend) can make small while its ω is not even
continuous: the derivative of a jump Δω is the impulse Δω·δ(t − tᵢ), whose
square has no finite integral.  So a jump is counted as what it costs when
it is spread over a short time ε (a ramp of ω over ε has ∫|ω′|² = |Δω|²/ε):

    E_ε = Σ_segments ∫|ω′|² ds + Σ_knots |Δωᵢ|² / ε.

ε is in the units of the segment parameter (segments of unit length); the
jump sizes |Δωᵢ| are reported beside E_ε, so no conclusion rests on the
choice of ε alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .measures import CurveMeasures

Floats = NDArray[np.float64]

__all__ = ["FairEnergy", "fair_energy", "DEFAULT_EPSILON"]

#: the default ramp time ε over which a jump of ω is spread (a twentieth of a segment).
DEFAULT_EPSILON = 0.05


@dataclass(frozen=True)
class FairEnergy:
    """Energies of sampled curves (from :func:`fair_energy`); ``...`` are the samples' leading axes.

    Attributes
    ----------
    smooth : (...,)
        Σ ∫|ω′|² inside the segments.
    jumps : (..., segments − 1)
        |Δω| at the interior keys.
    impulse : (...,)
        Σ |Δω|² / ε.
    total : (...,)
        smooth + impulse.
    epsilon : float
        The time a jump of ω is spread over (the ramp of :func:`fair_energy`).
    """

    smooth: Floats
    jumps: Floats
    impulse: Floats
    total: Floats
    epsilon: float


def fair_energy(measures: CurveMeasures, epsilon: float = DEFAULT_EPSILON) -> FairEnergy:
    """E_ε = Σ∫|ω′|² + Σ|Δω|²/ε from :func:`quatsym.measures.curve_measures`, with the jumps beside it.

    Examples
    --------
    A slerp chain has no energy inside its segments, but a jump of ω at the key:

    >>> from quatsym import numeric
    >>> from quatsym.interpolation import SlerpChain
    >>> from quatsym.measures import curve_measures, sample_segments
    >>> k1 = numeric.exp([0.3, 0, 0])
    >>> keys = [[1, 0, 0, 0], k1, numeric.multiply(k1, numeric.exp([0, 0.3, 0]))]
    >>> e = fair_energy(curve_measures(sample_segments(SlerpChain(keys), 3, 8)))
    >>> float(e.smooth.round(12)), e.jumps.round(6), float(e.total.round(6))
    (0.0, array([0.848528]), 14.4)
    >>> fair_energy(curve_measures(sample_segments(SlerpChain(keys), 3, 8)), epsilon=0.0)
    Traceback (most recent call last):
    ...
    ValueError: epsilon must be a positive time (the ramp a jump of omega is spread over), got 0.0
    """
    if not isinstance(measures, CurveMeasures):
        raise TypeError(
            f"measures must be a CurveMeasures (from quatsym.measures.curve_measures), got {type(measures).__name__}"
        )
    eps = float(epsilon)
    if not (np.isfinite(eps) and eps > 0):
        raise ValueError(f"epsilon must be a positive time (the ramp a jump of omega is spread over), got {epsilon!r}")
    smooth = measures.energy.sum(axis=-1)
    jumps = measures.velocity_jump
    impulse = (jumps**2).sum(axis=-1) / eps
    return FairEnergy(smooth=smooth, jumps=jumps, impulse=impulse, total=smooth + impulse, epsilon=eps)
