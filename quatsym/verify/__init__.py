"""The proof engine: symbolic proofs checked by a small kernel, numeric witnesses, refusals.

This package only re-exports; see :mod:`.proof` (proofs: :mod:`.search` finds
certificates with the sympy view of :mod:`.polyview`, :mod:`.kernel` checks them
on its own exact terms, :mod:`.coq` exports them to Coq), :mod:`.witness`
(numeric corroboration) and :mod:`.refusal` (expected errors).
"""

from .assumptions import AngleRange, Constraint, unit, unit_vector_constraint
from .kernel import Certificate, CertificateError
from .proof import Proof, prove_equal, prove_zero
from .refusal import Refusal, expect_error
from .witness import (
    WITNESS_ATOL,
    WITNESS_RTOL,
    WITNESS_TOLERANCE,
    Sampler,
    Uniform,
    UniformPoints,
    UnitQuaternions,
    UnitVectors,
    Witness,
    witness,
)

__all__ = [
    "AngleRange",
    "Certificate",
    "CertificateError",
    "Constraint",
    "Proof",
    "prove_equal",
    "prove_zero",
    "unit",
    "unit_vector_constraint",
    "Refusal",
    "expect_error",
    "WITNESS_RTOL",
    "WITNESS_ATOL",
    "WITNESS_TOLERANCE",
    "Sampler",
    "Uniform",
    "UniformPoints",
    "UnitQuaternions",
    "UnitVectors",
    "Witness",
    "witness",
]
