"""quatsym — machine-checked unit-quaternion interpolation on sympy and numpy.

Conventions (scalar-first components, Hamilton product, principal log branch
θ ∈ [0, π], symbolic input taken to be unit) are stated in
:mod:`quatsym.algebra`.  This module only re-exports the public names.

Numeric use (``import quatsym``, the curves on float keys, their evaluation,
derivatives and ω) does not import sympy: the names of the exact and
symbolic modules (algebra, exponential, calculus, circle_rules,
verify) are loaded on first use (PEP 562 module ``__getattr__``), and with
them sympy.
"""

from typing import TYPE_CHECKING, Any

from .bezier import (
    bezier,
    cubic_bezier,
    lin,
    parabolic_blend,
    parabolic_blend_controls,
    parabolic_blend_corners,
)
from .blend import (
    CircularBlend,
)
from .bounds import bound
from .circle import (
    CIRCLE_TOLERANCE,
    CONDITION_LIMIT,
    Circle,
    CircleCase,
    CircleWorking,
    bisector_center,
    circle_through,
    circle_working,
    circumcenter,
    stereographic,
)
from .interop import (
    ScipyCurve,
    distance_up_to_sign,
    from_scipy,
    sign_consistent,
    to_scalar_first,
    to_scalar_last,
    to_scipy,
)
from .interpolation import (
    BezierS3,
    KnotContinuity,
    SlerpChain,
    Squad,
    body_angular_velocity,
    knot_continuity,
    slerp,
    slerp_shortest,
)

if TYPE_CHECKING:
    from .algebra import (
        UNIT_TOLERANCE,
        Quaternion,
        angle,
        as_quaternion,
        as_vector,
        commutator,
        components,
        conjugate,
        cross,
        dot,
        from_array,
        inverse,
        is_numeric,
        norm,
        norm_squared,
        pure,
        require_unit,
        scalar_part,
        symbolic_quaternion,
        to_array,
        to_matrix,
        to_tuple,
        unit_vector,
        vdot,
        vector_part,
    )
    from .calculus import (
        angular_velocity,
        at_instant,
        central_difference,
        derivative,
        lambdify_quaternion,
        naive_chain_rule,
    )
    from .circle_rules import (
        RandomCircleTriples,
        case_rule,
        circle_rule_errors,
        homework_rule,
        homework_rule_errors,
    )
    from .exponential import (
        exp,
        log,
        polar,
        power,
    )
    from .verify import (
        WITNESS_ATOL,
        WITNESS_RTOL,
        AngleRange,
        Certificate,
        CertificateError,
        Constraint,
        Proof,
        Refusal,
        Uniform,
        UniformPoints,
        UnitQuaternions,
        UnitVectors,
        Witness,
        expect_error,
        prove_equal,
        prove_zero,
        unit,
        unit_vector_constraint,
        witness,
    )

#: public name → the module that defines it, imported on first access (it imports sympy).
_LAZY = {
    "UNIT_TOLERANCE": "algebra",
    "Quaternion": "algebra",
    "angle": "algebra",
    "as_quaternion": "algebra",
    "as_vector": "algebra",
    "commutator": "algebra",
    "components": "algebra",
    "conjugate": "algebra",
    "cross": "algebra",
    "dot": "algebra",
    "from_array": "algebra",
    "inverse": "algebra",
    "is_numeric": "algebra",
    "norm": "algebra",
    "norm_squared": "algebra",
    "pure": "algebra",
    "require_unit": "algebra",
    "scalar_part": "algebra",
    "symbolic_quaternion": "algebra",
    "to_array": "algebra",
    "to_matrix": "algebra",
    "to_tuple": "algebra",
    "unit_vector": "algebra",
    "vdot": "algebra",
    "vector_part": "algebra",
    "angular_velocity": "calculus",
    "at_instant": "calculus",
    "central_difference": "calculus",
    "derivative": "calculus",
    "lambdify_quaternion": "calculus",
    "naive_chain_rule": "calculus",
    "RandomCircleTriples": "circle_rules",
    "case_rule": "circle_rules",
    "circle_rule_errors": "circle_rules",
    "homework_rule": "circle_rules",
    "homework_rule_errors": "circle_rules",
    "exp": "exponential",
    "log": "exponential",
    "polar": "exponential",
    "power": "exponential",
    "WITNESS_ATOL": "verify",
    "WITNESS_RTOL": "verify",
    "AngleRange": "verify",
    "Certificate": "verify",
    "CertificateError": "verify",
    "Constraint": "verify",
    "Proof": "verify",
    "Refusal": "verify",
    "Uniform": "verify",
    "UniformPoints": "verify",
    "UnitQuaternions": "verify",
    "UnitVectors": "verify",
    "Witness": "verify",
    "expect_error": "verify",
    "prove_equal": "verify",
    "prove_zero": "verify",
    "unit": "verify",
    "unit_vector_constraint": "verify",
    "witness": "verify",
}


def __getattr__(name: str) -> Any:
    """The lazily imported public names (PEP 562): ``qs.prove_equal`` imports quatsym.verify (and sympy)."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'quatsym' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


__version__ = "0.1.0"

__all__ = [
    "angular_velocity",
    "at_instant",
    "central_difference",
    "derivative",
    "lambdify_quaternion",
    "naive_chain_rule",
    "UniformPoints",
    "bound",
    "bezier",
    "cubic_bezier",
    "lin",
    "parabolic_blend",
    "parabolic_blend_controls",
    "parabolic_blend_corners",
    "UNIT_TOLERANCE",
    "Quaternion",
    "angle",
    "as_quaternion",
    "as_vector",
    "commutator",
    "components",
    "conjugate",
    "cross",
    "dot",
    "from_array",
    "inverse",
    "is_numeric",
    "norm",
    "norm_squared",
    "pure",
    "require_unit",
    "scalar_part",
    "symbolic_quaternion",
    "to_array",
    "to_matrix",
    "to_tuple",
    "unit_vector",
    "vdot",
    "vector_part",
    "exp",
    "log",
    "polar",
    "power",
    "slerp",
    "slerp_shortest",
    "SlerpChain",
    "Squad",
    "BezierS3",
    "body_angular_velocity",
    "KnotContinuity",
    "knot_continuity",
    "ScipyCurve",
    "distance_up_to_sign",
    "from_scipy",
    "sign_consistent",
    "to_scalar_first",
    "to_scalar_last",
    "to_scipy",
    "AngleRange",
    "Certificate",
    "CertificateError",
    "Constraint",
    "Proof",
    "UnitQuaternions",
    "UnitVectors",
    "Uniform",
    "Witness",
    "prove_equal",
    "expect_error",
    "Refusal",
    "prove_zero",
    "unit",
    "unit_vector_constraint",
    "witness",
    "WITNESS_RTOL",
    "WITNESS_ATOL",
    "CIRCLE_TOLERANCE",
    "CONDITION_LIMIT",
    "Circle",
    "CircleCase",
    "bisector_center",
    "circle_through",
    "circle_working",
    "CircleWorking",
    "circumcenter",
    "case_rule",
    "homework_rule",
    "RandomCircleTriples",
    "circle_rule_errors",
    "homework_rule_errors",
    "stereographic",
    "CircularBlend",
]
