"""Tests of quatsym.verify.search: cofactors that combine, exact points that satisfy, normal forms."""

import sympy as sp

import quatsym as qs
from quatsym.verify import search
from quatsym.verify.kernel import Relation
from quatsym.verify.polyview import Algebra, sign_of_number

x, y, z = sp.symbols("x y z", real=True)
p = qs.symbolic_quaternion("p")


def test_extended_groebner_records_how_each_basis_element_combines_the_inputs():
    A = Algebra([x**2 + y**2 - 1, x * y - 1])
    F = [A.polynomial(x**2 + y**2 - 1), A.polynomial(x * y - 1)]
    G, reps = search._extended_groebner(F)
    assert len(G) > 2  # not a Gröbner basis to begin with
    for g, rep in zip(G, reps, strict=True):
        assert g == sum((c * f for c, f in zip(rep, F, strict=True)), A.ring.zero)


def test_reduce_gives_cofactors_of_the_relations():
    S = search.Search([x**2 + y**2 - 1, x * y - 1], [])
    ideal = S.ideal([x])
    A = ideal.algebra_for([x**3 * y + x * y**3 - 1])
    r, cofactors = ideal.reduce(A, A.polynomial(x**3 * y + x * y**3 - 1))
    assert r == 0
    total = sum((A.polynomial(c) * A.relation(rel, S.constraints) for rel, c in cofactors), A.ring.zero)
    assert total == A.polynomial(x**3 * y + x * y**3 - 1)
    assert all(isinstance(rel, Relation) for rel, _ in cofactors)


def test_points_satisfy_the_constraints_exactly():
    cons = [sp.expand(qs.norm_squared(p) - 1), p.a - 2 * p.b]
    point = dict(search.Search(cons, []).point())
    for g in cons:
        assert sp.expand(g.xreplace(point)) == 0


def test_points_respect_ranges_and_declared_signs():
    th = sp.Symbol("theta", real=True)
    r = sp.Symbol("r", positive=True)
    S = search.Search([r**2 - 2], [qs.AngleRange(th, 0, sp.pi, open_lo=True, open_hi=True)])
    point = dict(S.point(extra=[th]))
    assert sign_of_number(point[r]) == 1 and point[r] ** 2 == 2
    assert sign_of_number(point[th]) == 1 and sign_of_number(sp.pi - point[th]) == 1


def test_no_point_for_unsatisfiable_assumptions():
    assert search.Search([x**2 + 1], []).point() is None
    assert search.Search([x**2 + y**2 + 1], []).point() is None


def test_arguments_are_normalized_so_that_equal_atoms_coincide():
    S = search.Search([sp.expand(qs.norm_squared(p) - 1)], [])
    e = sp.sqrt(p.b**2 + p.c**2 + p.d**2) - sp.sqrt(1 - p.a**2)
    out = S.component(e)
    assert out.proven and any(rw.rule == "ideal" for rw in out.rewrites)
