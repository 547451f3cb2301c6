"""Tests of quatsym.bounds: a roundoff-level value printed as a bound against a fixed limit."""

import numpy as np
import pytest

import quatsym as qs
from quatsym.bounds import EXCEEDED, bound, holds_below

#: A typical roundoff limit of the notebooks.
ROUNDOFF_LIMIT = 1e-13


@pytest.mark.parametrize("value", [0.0, 8.1e-16, 8.4e-16, 2.2e-16, 9.99e-14])
def test_values_below_the_limit_print_the_same(value):
    """The digits of the value never reach the printout: 8.1e-16 and 8.4e-16 print alike."""
    assert bound(value, ROUNDOFF_LIMIT) == "< 1e-13"


def test_the_limit_is_the_callers_not_a_decade_of_the_value():
    assert bound(1.0e-15, ROUNDOFF_LIMIT) == bound(9.9e-16, ROUNDOFF_LIMIT) == "< 1e-13"
    assert bound(2.1e-9, 1e-8) == bound(2.4e-9, 1e-8) == "< 1e-08"


@pytest.mark.parametrize("value", [1e-13, 3.2e-11, np.inf])
def test_a_value_at_or_above_the_limit_is_shown_with_the_marker(value):
    text = bound(value, ROUNDOFF_LIMIT)
    assert text == f"= {value:.1e}, {EXCEEDED} 1e-13" and not holds_below(value, ROUNDOFF_LIMIT)


def test_nan_never_satisfies_a_bound():
    assert bound([1e-16, np.nan], ROUNDOFF_LIMIT) == "= nan, NOT below 1e-13"


def test_an_array_is_bounded_by_its_largest_entry():
    assert bound(np.array([[1e-16, 2e-16], [3e-16, 0.0]]), ROUNDOFF_LIMIT) == "< 1e-13"
    assert bound([1e-16, 2e-12], ROUNDOFF_LIMIT) == "= 2.0e-12, NOT below 1e-13"
    assert bound(np.array([3, 4], dtype=np.int64), 5) == "< 5"


@pytest.mark.parametrize("limit", [0, -1e-13, np.inf, np.nan, "1e-13", None, True])
def test_bad_limits_are_refused(limit):
    with pytest.raises(ValueError, match="the limit must be a finite number > 0"):
        bound(1e-16, limit)


def test_bad_values_are_refused():
    with pytest.raises(ValueError, match="an error or spread is >= 0, got -1e-16"):
        bound(-1e-16, ROUNDOFF_LIMIT)
    with pytest.raises(ValueError, match="no values"):
        bound([], ROUNDOFF_LIMIT)
    for value in ("1e-16", None, True, [1j], np.array(["a"])):
        with pytest.raises(TypeError, match="bound: expected (a )?real number"):
            bound(value, ROUNDOFF_LIMIT)


def test_bound_is_public():
    assert qs.bound is bound and "bound" in qs.__all__
