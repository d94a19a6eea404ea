"""The gain-selection procedure (dascs_repro.search.tuning) on functions with known minima."""
import math

import numpy as np
import pytest

from dascs_repro.control.adaptive_law import GAIN_NAMES
from dascs_repro.search.tuning import (ALL_INTEGRAL_RATES, COORDINATES, MULTIPLIERS, START,
                                       coordinate_candidates, coordinate_search, interior_best)


def _evaluate_bowl(target, calls):
    def evaluate_many(points, incumbent_j):
        calls.append(len(points))
        return [sum((np.log10(p[k]) - np.log10(target[k])) ** 2 for k in target) for p in points]
    return evaluate_many


def _multiplied(point, coordinate):
    return [{**point, coordinate: point[coordinate] * m} for m in MULTIPLIERS]


def test_coordinate_search_finds_the_grid_minimum_of_a_separable_bowl():
    # J = sum (log10 x - log10 x*)^2 with x* on the multiplier grid around the start.
    target = {"a": 30.0, "b": 0.01, "c": 1.0}
    calls = []
    best, best_j, history, passes, by_rule = coordinate_search(
        _evaluate_bowl(target, calls), {"a": 1.0, "b": 1.0, "c": 1.0}, ("a", "b", "c"),
        candidates=_multiplied)
    assert best["c"] == 1.0 and np.isclose(best["a"], 30.0) and np.isclose(best["b"], 0.01)
    assert best_j < 1e-20
    # pass 1 reaches a = 10, b = 0.1; pass 2 the minimum; pass 3 gains nothing and ends it
    # (the stop rule, not the budget); the incumbent is never simulated again
    assert (passes, by_rule) == (3, True)
    assert sum(calls) == len(history) == 1 + 3 * 3 * 4


def test_coordinate_search_stops_when_a_pass_gains_less_than_the_threshold():
    # Each pass lowers J by 1 % only: the first pass below the 2 % rule ends the search.
    state = {"j": 1.0}

    def evaluate_many(points, incumbent_j):
        state["j"] *= 0.99
        return [state["j"]] + [2.0] * (len(points) - 1)

    _, best_j, _, passes, by_rule = coordinate_search(
        evaluate_many, {"x": 1.0}, ("x",), candidates=_multiplied, min_gain=0.02, max_passes=50)
    assert (passes, by_rule) == (1, True) and best_j == pytest.approx(0.99**2)


def test_coordinate_search_reports_an_exhausted_budget():
    state = {"j": 1.0}

    def evaluate_many(points, incumbent_j):  # every pass halves J: never converges
        state["j"] *= 0.5
        return [state["j"]] * len(points)

    *_, passes, by_rule = coordinate_search(evaluate_many, {"x": 1.0}, ("x",),
                                            candidates=_multiplied, max_passes=3)
    assert (passes, by_rule) == (3, False)


def test_candidates_keep_the_papers_sign_constraints():
    """Integral rates stay positive (eq. 25: "positive constant"); proportional rates and
    leakage may be zero, and from zero they are tried at positive seeds."""
    for coordinate in COORDINATES:
        for trial in coordinate_candidates(START, coordinate):
            moved = {k for k in trial if trial[k] != START[k]}
            assert all(trial[k] > 0 if k[0] == "integral_rates" else trial[k] >= 0 for k in moved)
            if coordinate == ALL_INTEGRAL_RATES:  # the six integral rates by one factor
                assert moved == {("integral_rates", g) for g in GAIN_NAMES}
                assert len({trial[k] / START[k] for k in moved}) == 1
            else:
                assert moved == {coordinate}
    p_k0 = ("proportional_rates", "k0")
    from_zero = [t[p_k0] for t in coordinate_candidates({**START, p_k0: 0.0}, p_k0)]
    assert from_zero and all(v > 0 for v in from_zero)
    nonzero = {**START, p_k0: 5.0}
    assert sorted(t[p_k0] for t in coordinate_candidates(nonzero, p_k0)) == \
        sorted([5.0 * m for m in MULTIPLIERS] + [0.0])
    i_k0 = ("integral_rates", "k0")
    assert 0.0 not in [t[i_k0] for t in coordinate_candidates(START, i_k0)]


def test_interior_best_skips_points_next_to_an_unstable_one():
    inf = math.inf
    grid = np.array([[5.0, 5.0, 5.0, 5.0],
                     [5.0, 1.0, 2.0, 5.0],   # 1.0 would be best, but its corner ...
                     [inf, 5.0, 3.0, 5.0],   # ... neighbour (2, 0) failed
                     [5.0, 5.0, 5.0, 5.0]])
    assert interior_best(grid) == (1, 2)
    assert interior_best(np.full((3, 3), inf)) is None
    assert interior_best(np.ones((2, 5))) is None  # no interior point at all
