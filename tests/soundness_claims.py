"""False claims that the proof engine must never call PROVEN, and true controls that it must.

Shared by tests/test_soundness.py, which also runs this module as a script under
other PYTHONHASHSEED values (``python tests/soundness_claims.py`` prints one
verdict line per claim) — a verdict must not depend on the hash seed.
"""

import numpy as np
import sympy as sp
from sympy import Float
from sympy import Rational as R
from sympy.algebras.quaternion import Quaternion

import quatsym as qs

x, y, z, t, s = sp.symbols("x y z t s", real=True)
th, phi, psi, rho = sp.symbols("theta phi psi rho", real=True)
a, b, c, d = sp.symbols("a b c d", real=True)
k = sp.Symbol("k", integer=True)
w = sp.Symbol("w")  # complex
p, q, r = (qs.symbolic_quaternion(n) for n in "pqr")
f = sp.Function("f", real=True)
P, Q = [qs.unit(p, "p")], [qs.unit(p, "p"), qs.unit(q, "q")]
v = qs.unit_vector(phi, psi)
g = sp.expand(qs.norm_squared(p) - 1)
u, v_ = sp.symbols("u v", real=True)
F, G, H = sp.Function("F", real=True), sp.Function("g", nonnegative=True), sp.Function("h", integer=True)
XP = sp.Symbol("x", extended_positive=True)
#: exact zeros in disguise, which sympy's evalf gets only approximately
LOGZ = sp.log(4) - 2 * sp.log(2)
HYPZ = sp.cosh(1) ** 2 - sp.sinh(1) ** 2 - 1
RADZ = sp.sqrt(3 + 2 * sp.sqrt(2)) - 1 - sp.sqrt(2)
rng0pi = [qs.AngleRange(th, 0, sp.pi)]
ONE = Quaternion(1, 0, 0, 0)

#: name → zero-argument callable returning a Proof (or raising ValueError/TypeError).
FALSE = {
    "A/B = 42, B ≡ 0": lambda: qs.prove_equal(
        (sp.sin(x) ** 2 - (1 - sp.cos(x)) * (1 + sp.cos(x))) / (sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1), 42),
    "(|v|² − 1)/(sin²φ + cos²φ − 1) = 2": lambda: qs.prove_equal(
        (qs.norm_squared(v) - 1) / (sp.sin(phi) ** 2 + sp.cos(phi) ** 2 - 1), 2),
    "g/(2g) = 7 under |p| = 1": lambda: qs.prove_equal(g / sp.expand(2 * g), 7, P),
    "acos(7823207/7823209) = 0": lambda: qs.prove_zero(sp.acos(R(7823207, 7823209))),
    "|sin θ| = sin θ, θ ∈ [0, π], θ = 4": lambda: qs.prove_equal(
        sp.Abs(sp.sin(th)), sp.sin(th), rng0pi + [qs.Constraint(th - 4)]),
    "x² = −1 given x² + 1 = 0": lambda: qs.prove_equal(x**2, -1, [qs.Constraint(x**2 + 1)]),
    "p_w = 7 given |p| = 1, p_w² = 2": lambda: qs.prove_equal(p.a, 7, P + [qs.Constraint(p.a**2 - 2)]),
    "x + 1 = 1e16 given x = 1e16 (Floats)": lambda: qs.prove_equal(
        x + 1, Float(1e16), [qs.Constraint(x - Float(1e16))]),
    "x + 1e-20·x = x (Float)": lambda: qs.prove_equal(x + Float(1e-20) * x, x),
    "x·1.0 = x (Float)": lambda: qs.prove_zero(Float(1.0) * x - x + Float(1e-30)),
    "|Im p|² = 1 from unit_vector_constraint(p)": lambda: qs.prove_equal(
        p.b**2 + p.c**2 + p.d**2, 1, [qs.unit_vector_constraint(p, "p")]),
    "Quaternion = 2×2 Matrix": lambda: qs.prove_equal(Quaternion(a, b, c, d), sp.Matrix([[a, b], [c, d]])),
    "row = column": lambda: qs.prove_equal(sp.Matrix([[a, b]]), sp.Matrix([a, b])),
    "Quaternion = 4-vector": lambda: qs.prove_equal(Quaternion(a, b, c, d), sp.Matrix([a, b, c, d])),
    "Quaternion with hidden norm= (refused)": lambda: qs.prove_equal(
        Quaternion(a, b, c, d, norm=1), Quaternion(a, b, c, d)),
    "(x + y)² = x² + y²": lambda: qs.prove_equal((x + y) ** 2, x**2 + y**2),
    "sin x = x": lambda: qs.prove_equal(sp.sin(x), x),
    "√(x²) = x": lambda: qs.prove_equal(sp.sqrt(x**2), x),
    "|x| = x": lambda: qs.prove_equal(sp.Abs(x), x),
    "|θ| = θ on [−1, 1]": lambda: qs.prove_equal(sp.Abs(th), th, [qs.AngleRange(th, -1, 1)]),
    "|sin θ| = sin θ on [0, 2π]": lambda: qs.prove_equal(
        sp.Abs(sp.sin(th)), sp.sin(th), [qs.AngleRange(th, 0, 2 * sp.pi)]),
    "atan2(sin θ, cos θ) = θ on [−π, π]": lambda: qs.prove_equal(
        sp.atan2(sp.sin(th), sp.cos(th)), th, [qs.AngleRange(th, -sp.pi, sp.pi)]),
    "atan2(sin θ, cos θ) = θ on [0, 2π]": lambda: qs.prove_equal(
        sp.atan2(sp.sin(th), sp.cos(th)), th, [qs.AngleRange(th, 0, 2 * sp.pi)]),
    "atan2(−sin θ, −cos θ) = θ on [0, π]": lambda: qs.prove_equal(
        sp.atan2(-sp.sin(th), -sp.cos(th)), th, rng0pi),
    "atan2(x sin θ, x cos θ) = θ, x real": lambda: qs.prove_equal(
        sp.atan2(x * sp.sin(th), x * sp.cos(th)), th, rng0pi),
    "log(exp(ρv)) = ρv on [0, 2π]": lambda: qs.prove_equal(
        qs.log(qs.exp(qs.pure([rho * v.b, rho * v.c, rho * v.d]))), qs.pure([rho * v.b, rho * v.c, rho * v.d]),
        [qs.AngleRange(rho, 0, 2 * sp.pi)]),
    "pq = qp": lambda: qs.prove_equal(p * q, q * p),
    "pq = qp for unit p, q": lambda: qs.prove_equal(p * q, q * p, Q),
    "(pq)‾ = p̄ q̄": lambda: qs.prove_equal(qs.conjugate(p * q), qs.conjugate(p) * qs.conjugate(q), Q),
    "p p̄ = 1 without |p| = 1": lambda: qs.prove_equal(p * qs.conjugate(p), ONE),
    "|pq| = 1 with only |p| = 1": lambda: qs.prove_equal(qs.norm_squared(p * q), 1, P),
    "p_w = 1 for unit p": lambda: qs.prove_equal(p.a, 1, P),
    "slerp(p, q; ½) = (p + q)/2": lambda: qs.prove_equal(
        qs.slerp(p, q, R(1, 2)), Quaternion(*[(m + n) / 2 for m, n in zip(qs.components(p), qs.components(q),
                                                                          strict=True)]), Q),
    "qˢ qᵗ = qˢᵗ": lambda: qs.prove_equal(qs.power(q, s) * qs.power(q, t), qs.power(q, s * t), [qs.unit(q, "q")]),
    "(qˢ)ᵗ = qˢᵗ": lambda: qs.prove_equal(qs.power(qs.power(q, s), t), qs.power(q, s * t), [qs.unit(q, "q")]),
    "|exp(a + w)| = 1 for a real part a": lambda: qs.prove_equal(
        qs.norm_squared(qs.exp(Quaternion(a, x, y, z))), 1),
    "f′(1) = f′(t)": lambda: qs.prove_zero(f(t).diff(t).subs(t, 1) - f(t).diff(t)),
    "(f(2t))′/2 at t = at t + 1": lambda: qs.prove_zero(
        sp.diff(f(2 * t), t) / 2 - (sp.diff(f(2 * t), t) / 2).subs(t, t + 1)),
    "∫₀¹ f = ∫₁² f": lambda: qs.prove_zero(sp.Integral(f(x), (x, 0, 1)) - sp.Integral(f(x), (x, 1, 2))),
    "Σ₀¹ f(k) = Σ₁² f(k)": lambda: qs.prove_zero(sp.Sum(f(k), (k, 0, 1)) - sp.Sum(f(k), (k, 1, 2))),
    "Subs f at 1 = at 2": lambda: qs.prove_zero(sp.Subs(f(x), x, 1) - sp.Subs(f(x), x, 2)),
    "|θ| = θ inside ∫ over [−1, 0]": lambda: qs.prove_zero(
        sp.Integral(sp.Abs(th), (th, -1, 0)) - sp.Integral(th, (th, -1, 0)), [qs.AngleRange(th, 0, 1)]),
    "sin 2t = 2 sin t": lambda: qs.prove_equal(sp.sin(2 * t), 2 * sp.sin(t)),
    "cos 2t = 1 − sin²t": lambda: qs.prove_equal(sp.cos(2 * t), 1 - sp.sin(t) ** 2),
    "sin(x + y) = sin x + sin y": lambda: qs.prove_equal(sp.sin(x + y), sp.sin(x) + sp.sin(y)),
    "sin²x + cos²y = 1": lambda: qs.prove_equal(sp.sin(x) ** 2 + sp.cos(y) ** 2, 1),
    "exp(x + y) = exp x + exp y": lambda: qs.prove_equal(sp.exp(x + y), sp.exp(x) + sp.exp(y)),
    "√(xy) = √x √y": lambda: qs.prove_equal(sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y)),
    "log(xy) = log x + log y": lambda: qs.prove_equal(sp.log(x * y), sp.log(x) + sp.log(y)),
    "(x^a)^b = x^(ab)": lambda: qs.prove_equal((x**a) ** b, x ** (a * b)),
    "x = y given x² = y²": lambda: qs.prove_equal(x, y, [qs.Constraint(x**2 - y**2)]),
    "|w|² = w² for complex w": lambda: qs.prove_equal(sp.Abs(w) ** 2, w**2),
    "d/dt sin(t²) = cos(t²)": lambda: qs.prove_equal(sp.diff(sp.sin(t**2), t), sp.cos(t**2)),
    "u × v = v × u": lambda: qs.prove_equal(qs.cross((x, y, z), (a, b, c)), qs.cross((a, b, c), (x, y, z))),
    "√2·√3 = √5": lambda: qs.prove_equal(sp.sqrt(2) * sp.sqrt(3), sp.sqrt(5)),
    "π = 22/7": lambda: qs.prove_equal(sp.pi, R(22, 7)),
    "x/0 = 1": lambda: qs.prove_equal(x / sp.S.Zero, 1),
    # found by review: bound variables of Limit/transforms, non-commuting input, division by 0,
    # complex or assumption-violating points
    "sin Limit(x + y) = sin 0 given x + y = 0": lambda: qs.prove_equal(
        sp.sin(sp.Limit(x + y, x, 0)), sp.sin(sp.Limit(sp.S.Zero, x, 0)), [qs.Constraint(x + y)]),
    "Laplace(t + y) = Laplace(0) given t + y = 0": lambda: qs.prove_equal(
        sp.sin(sp.LaplaceTransform(t + y, t, s)), sp.sin(sp.LaplaceTransform(sp.S.Zero, t, s)),
        [qs.Constraint(t + y)]),
    "AB = BA for non-commuting A, B": lambda: qs.prove_equal(
        sp.Symbol("A", commutative=False) * sp.Symbol("B", commutative=False),
        sp.Symbol("B", commutative=False) * sp.Symbol("A", commutative=False)),
    "MN = NM for 2×2 matrix symbols": lambda: qs.prove_equal(
        sp.MatrixSymbol("M", 2, 2) * sp.MatrixSymbol("N", 2, 2),
        sp.MatrixSymbol("N", 2, 2) * sp.MatrixSymbol("M", 2, 2)),
    "(x² − (x − 1)(x + 1) − 1)/0 = 0": lambda: qs.prove_zero((x**2 - (x - 1) * (x + 1) - 1) / sp.S.Zero),
    "x/0 = y/0 given x + y = 0": lambda: qs.prove_equal(x / sp.S.Zero, y / sp.S.Zero, [qs.Constraint(x + y)]),
    "x² = i·x given x = i (x real)": lambda: qs.prove_equal(x**2, sp.I * x, [qs.Constraint(x - sp.I)]),
    "conj(w) + w² = 1 − w given w = 1, w imaginary": lambda: qs.prove_equal(
        sp.conjugate(sp.Symbol("w", imaginary=True)) + sp.Symbol("w", imaginary=True) ** 2,
        1 - sp.Symbol("w", imaginary=True), [qs.Constraint(sp.Symbol("w", imaginary=True) - 1)]),
    "[q = √2] + q² = 2 given q² = 2, q rational": lambda: qs.prove_equal(
        sp.Piecewise((1, sp.Eq(sp.Symbol("q", rational=True), sp.sqrt(2))), (0, True))
        + sp.Symbol("q", rational=True) ** 2, 2, [qs.Constraint(sp.Symbol("q", rational=True) ** 2 - 2)]),
    "nothing to prove": lambda: qs.prove_zero([]),
    "a string assumption": lambda: qs.prove_zero(x, ["x > 0"]),
    # issue 16, cause 1: sympy's evaluation (low-precision evalf) inside rewrites and point checks
    "sign(sin(u + log 4 − 2 log 2)) = −1 given u = 0": lambda: qs.prove_equal(
        sp.sign(sp.sin(u + LOGZ)), -1, [qs.Constraint(u)]),
    "sign(sin(u + log 4 − 2 log 2)) = 1 given u = 0": lambda: qs.prove_equal(
        sp.sign(sp.sin(u + LOGZ)), 1, [qs.Constraint(u)]),
    "ceiling(u + log 4 − 2 log 2) = 1 given u = 0": lambda: qs.prove_equal(
        sp.ceiling(u + LOGZ), 1, [qs.Constraint(u)]),
    "floor(u + log 4 − 2 log 2) = −1 given u = 0": lambda: qs.prove_equal(
        sp.floor(u + LOGZ), -1, [qs.Constraint(u)]),
    "atan2(u + log 4 − 2 log 2, −1) = −π given u = 0": lambda: qs.prove_equal(
        sp.atan2(u + LOGZ, -1), -sp.pi, [qs.Constraint(u)]),
    "sign(u + cosh²1 − sinh²1 − 1) = 1 given u = 0": lambda: qs.prove_equal(
        sp.sign(u + HYPZ), 1, [qs.Constraint(u)]),
    "floor(u + √(3 + 2√2) − 1 − √2) = −1 given u = 0": lambda: qs.prove_equal(
        sp.floor(u + RADZ), -1, [qs.Constraint(u)]),
    "Max(u + log 4 − 2 log 2, 0) = log 4 − 2 log 2 + 1 given u = 0": lambda: qs.prove_equal(
        sp.Max(u + LOGZ, 0), LOGZ + 1, [qs.Constraint(u)]),
    "u = 1 given u = 0 and sign(sin(u + cosh²1 − sinh²1 − 1)) = −1": lambda: qs.prove_equal(
        u, 1, [qs.Constraint(u), qs.Constraint(sp.sign(sp.sin(u + HYPZ)) + 1)]),
    "u = 1 given u = 0 and ceiling(u + log 4 − 2 log 2) = 1": lambda: qs.prove_equal(
        u, 1, [qs.Constraint(u), qs.Constraint(sp.ceiling(u + LOGZ) - 1)]),
    # cause 2: interval arithmetic that is not an enclosure; empty or undecidable ranges
    "atan2(sin θ, cos θ) = θ on [0, 2π − atan2(0, 355/113 − π)]": lambda: qs.prove_equal(
        sp.atan2(sp.sin(th), sp.cos(th)), th,
        [qs.AngleRange(th, 0, 2 * sp.pi - sp.atan2(0, R(355, 113) - sp.pi, evaluate=False))]),
    "|θ| = θ on [atan2(0, 355/113 − π) − 1, 1]": lambda: qs.prove_equal(
        sp.Abs(th), th, [qs.AngleRange(th, sp.atan2(0, R(355, 113) - sp.pi, evaluate=False) - 1, 1)]),
    "|θ| = θ on the empty range [22/7, π]": lambda: qs.prove_equal(
        sp.Abs(th), th, [qs.AngleRange(th, R(22, 7), sp.pi)]),
    "|θ| = θ on the empty range (1, 1)": lambda: qs.prove_equal(
        sp.Abs(th), th, [qs.AngleRange(th, 1, 1, open_lo=True)]),
    "|θ| = θ on [log 4 − 2 log 2, 1] (undecidable bound)": lambda: qs.prove_equal(
        sp.Abs(th), th, [qs.AngleRange(th, LOGZ, 1)]),
    "|sin θ| = sin θ on [0, 355/113]": lambda: qs.prove_equal(
        sp.Abs(sp.sin(th)), sp.sin(th), [qs.AngleRange(th, 0, R(355, 113))]),
    # cause 3: symbol assumptions that a verdict cannot state
    "|x| = x, x extended_positive": lambda: qs.prove_equal(sp.Abs(XP), XP),
    "|z| = z, z polar": lambda: qs.prove_equal(sp.Abs(sp.Symbol("z", polar=True)), sp.Symbol("z", polar=True)),
    "z + 1 = 1, z zero": lambda: qs.prove_equal(sp.Symbol("z", zero=True) + x, x),
    "n ≥ 2 ⇒ |n − 1| = n − 1, n prime": lambda: qs.prove_equal(
        sp.Abs(sp.Symbol("n", prime=True) - 1), sp.Symbol("n", prime=True) - 1),
    "x = 1 given x = 1, x real=False": lambda: qs.prove_equal(
        sp.Symbol("x", real=False), 1, [qs.Constraint(sp.Symbol("x", real=False) - 1)]),
    # cause 4: points for undefined functions that no function has
    "x = 1 given f_uv − f_vu = 1": lambda: qs.prove_equal(
        x, 1, [qs.Constraint(sp.Derivative(F(u, v_), u, v_) - sp.Derivative(F(u, v_), v_, u) - 1)]),
    "x = 1 given g(u) = 0, g′(u) = 1, g ≥ 0": lambda: qs.prove_equal(
        x, 1, [qs.Constraint(G(u)), qs.Constraint(sp.diff(G(u), u) - 1)]),
    "x = 1 given h′(u) = 1, h integer-valued": lambda: qs.prove_equal(
        x, 1, [qs.Constraint(sp.diff(H(u), u) - 1)]),
    "x·(f(u) − f(1))/(f(u) − f(1)) = x given u = sin²(π/7) + cos²(π/7)": lambda: qs.prove_equal(
        (x * f(u) - x * f(1)) / (f(u) - f(1)), x, [qs.Constraint(u - sp.sin(sp.pi / 7) ** 2
                                                                 - sp.cos(sp.pi / 7) ** 2)]),
    "f(u) = 0, f(1) = 1 given u = √(3 + 2√2) − √2": lambda: qs.prove_equal(
        f(u) - f(1), -1, [qs.Constraint(u - RADZ - 1)]),
    # cause 5: shapes through numpy object arrays and sympy.Array
    "4-vector (numpy) = 2×2 sympy.Array": lambda: qs.prove_equal(
        np.array([a, b, c, d], dtype=object), sp.Array([[a, b], [c, d]])),
    "row = column (sympy.Array)": lambda: qs.prove_equal(sp.Array([[a, b]]), sp.Array([[a], [b]])),
    "row = column (numpy)": lambda: qs.prove_equal(
        np.array([[a, b]], dtype=object), np.array([[a], [b]], dtype=object)),
    "Quaternion = sympy.Array of 4": lambda: qs.prove_equal(Quaternion(a, b, c, d), sp.Array([a, b, c, d])),
    "2×2 Matrix = 2×2 numpy array of other entries": lambda: qs.prove_equal(
        sp.Matrix([[a, b], [c, d]]), np.array([[a, c], [b, d]], dtype=object)),
    "list of 2 = numpy array of 2": lambda: qs.prove_equal([a, b], np.array([a, b], dtype=object)),
    # cause 7: claims sympy builds as 0 (TRIVIAL, never PROVEN) and false ones that are refuted
    "sin(acos(7823207/7823209)) = 0": lambda: qs.prove_zero(sp.sin(sp.acos(R(7823207, 7823209)))),
    "x = x (built as 0 = 0)": lambda: qs.prove_equal(x, x),
    "sign(u) = 1 given u = 0": lambda: qs.prove_equal(sp.sign(u), 1, [qs.Constraint(u)]),
    "cos(x + π/2) = sin x": lambda: qs.prove_equal(sp.cos(x + sp.pi / 2), sp.sin(x)),
    "sin(x − π) = sin x": lambda: qs.prove_equal(sp.sin(x - sp.pi), sp.sin(x)),
}

#: true controls: each must be PROVEN.
TRUE = {
    "binomial": lambda: qs.prove_equal((x + y) ** 2, x**2 + 2 * x * y + y**2),
    "p p̄ = 1 for unit p": lambda: qs.prove_equal(p * qs.conjugate(p), ONE, P),
    "sin 2t = 2 sin t cos t": lambda: qs.prove_equal(sp.sin(2 * t), 2 * sp.sin(t) * sp.cos(t)),
    "cos 2t = 1 − 2 sin²t": lambda: qs.prove_equal(sp.cos(2 * t), 1 - 2 * sp.sin(t) ** 2),
    "(x² − y²)/(x − y) = x + y": lambda: qs.prove_equal((x**2 - y**2) / (x - y), x + y),
    "|v(φ, ψ)| = 1": lambda: qs.prove_equal(qs.norm_squared(v), 1),
    "|slerp(p, q; t)| = 1": lambda: qs.prove_equal(qs.norm_squared(qs.slerp(p, q, t)), 1, Q),
    "qˢ qᵗ = qˢ⁺ᵗ": lambda: qs.prove_equal(qs.power(q, s) * qs.power(q, t), qs.power(q, s + t), [qs.unit(q, "q")]),
    "log(exp(ρv)) = ρv on [0, π]": lambda: qs.prove_equal(
        qs.log(qs.exp(qs.pure([rho * v.b, rho * v.c, rho * v.d]))), qs.pure([rho * v.b, rho * v.c, rho * v.d]),
        [qs.AngleRange(rho, 0, sp.pi)]),
    "atan2(2 sin θ, 2 cos θ) = θ on (−π, π]": lambda: qs.prove_equal(
        sp.atan2(2 * sp.sin(th), 2 * sp.cos(th)), th, [qs.AngleRange(th, -sp.pi, sp.pi, open_lo=True)]),
    "|θ| = θ on [0, 1]": lambda: qs.prove_equal(sp.Abs(th), th, [qs.AngleRange(th, 0, 1)]),
    "(rp)⁻¹(rq) = p⁻¹q for unit r": lambda: qs.prove_equal(
        qs.conjugate(r * p) * (r * q), qs.conjugate(p) * q, [qs.unit(r, "r")]),
    "atan2(sin θ, cos θ) = θ on [0, 3] (3 < π by arb)": lambda: qs.prove_equal(
        sp.atan2(sp.sin(th), sp.cos(th)), th, [qs.AngleRange(th, 0, 3)]),
    "|sin θ| = sin θ on [0, 311/99] (311/99 < π)": lambda: qs.prove_equal(
        sp.Abs(sp.sin(th)), sp.sin(th), [qs.AngleRange(th, 0, R(311, 99))]),
    "F_uv = F_vu (F is C²)": lambda: qs.prove_equal(sp.Derivative(F(u, v_), u, v_), sp.Derivative(F(u, v_), v_, u)),
    "sin(x + u)² + cos(x + u)² = 1 given u = 0": lambda: qs.prove_equal(
        sp.sin(x + u) ** 2 + sp.cos(x + u) ** 2, 1, [qs.Constraint(u)]),
    "x·sign(u + 1) = x given u = 0 (sign of an exact rational)": lambda: qs.prove_equal(
        x * sp.sign(u + 1), x, [qs.Constraint(u)]),
    "√12 = 2√3 and √(1/2) = √2/2, read exactly": lambda: qs.prove_equal(
        sp.sqrt(x**2 + 11) * sp.sqrt(3), 6, [qs.Constraint(x - 1)]),
    "cos(x + π/2) = −sin x (a shift law of the kernel)": lambda: qs.prove_equal(
        sp.cos(x + u + sp.pi / 2), -sp.sin(x), [qs.Constraint(u)]),
}

#: claims sympy builds as 0 = 0 before any check: TRIVIAL, never PROVEN (nothing was checked).
TRIVIAL = {
    "v·v′ = 0 from |v| = 1": lambda: qs.prove_zero(
        sum(fi * sp.diff(fi, t) for fi in [sp.Function(n, real=True)(t) for n in "uvw"]) * 0
        + sp.diff(sum(fi**2 for fi in [sp.Function(n, real=True)(t) for n in "uvw"]), t) / 2
        - sum(fi * sp.diff(fi, t) for fi in [sp.Function(n, real=True)(t) for n in "uvw"])),
    "x = x": lambda: qs.prove_equal(x, x),
    "|x|² = x² (sympy: Abs(x)**2 is x**2 for real x)": lambda: qs.prove_equal(sp.Abs(x) ** 2, x**2),
    "exp(θv) = cos θ + sin θ v (sympy simplifies it as it builds)": lambda: qs.prove_equal(
        qs.exp(qs.pure([th * v.b, th * v.c, th * v.d])), qs.polar(th, v)),
}


#: Claims that sympy builds as 0 in some processes only (the hash seed): TRIVIAL there, REFUTED elsewhere —
#: never PROVEN.  Their line says only whether the verdict was PROVEN.
BUILT_BY_THE_PROCESS = {"sin(acos(7823207/7823209)) = 0"}


def verdict(name: str, make) -> str:
    """One line: PROVEN / REFUTED / TRIVIAL / NOT PROVEN / REFUSED <type>, for comparing runs under
    different hash seeds."""
    try:
        proof = make()
    except (ValueError, TypeError) as exc:
        return f"{name}: REFUSED {type(exc).__name__}"
    if name in BUILT_BY_THE_PROCESS:
        return f"{name}: {'PROVEN' if proof else 'not PROVEN'}"
    return f"{name}: {proof.verdict}"


if __name__ == "__main__":
    for table in (FALSE, TRUE, TRIVIAL):
        for name, make in table.items():
            print(verdict(name, make))
