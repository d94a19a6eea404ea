"""The pattern search of the comparison's phase 4 (dascs_repro.search.refinement), on
analytic landscapes with a known constrained minimum."""

from __future__ import annotations

import math

from dascs_repro.search.refinement import moves, pattern_search

SPEC = {"first_step": 2.0, "last_step": 1.4, "min_gain": 0.02, "max_moves": 50,
        "check_batch": 2}
RANGES = {"kp": (1e-3, 1e3), "kd": (1e-3, 1e3)}


def _bowl(point):
    """ATE of a log-quadratic bowl with its minimum 0.01 at kp = 8, kd = 1."""
    return 0.01 + math.log(point["kp"] / 8.0) ** 2 + math.log(point["kd"]) ** 2


def test_moves_are_each_parameter_and_all_together_inside_the_ranges():
    found = dict(moves({"kp": 1.0, "kd": 1.0}, RANGES, 2.0))
    assert found == {"kp x2": {"kp": 2.0, "kd": 1.0}, "kd x2": {"kp": 1.0, "kd": 2.0},
                     "kp /2": {"kp": 0.5, "kd": 1.0}, "kd /2": {"kp": 1.0, "kd": 0.5},
                     "all x2": {"kp": 2.0, "kd": 2.0}, "all /2": {"kp": 0.5, "kd": 0.5}}
    edge = dict(moves({"kp": 1e3, "kd": 1.0}, RANGES, 2.0))
    assert "kp x2" not in edge and "all x2" not in edge and "kp /2" in edge


def test_an_unconstrained_bowl_is_found_from_far_away():
    result = pattern_search({"kp": 0.01, "kd": 50.0}, _bowl({"kp": 0.01, "kd": 50.0}),
                            RANGES, lambda ps: [_bowl(p) for p in ps],
                            lambda ps: [True] * len(ps), SPEC)
    assert result["converged"]
    # powers of sqrt(2) from the start: within one step of the minimum, and at least as
    # good as every point a factor sqrt(2) away
    assert abs(math.log(result["point"]["kp"] / 8.0)) <= math.log(math.sqrt(2.0))
    assert abs(math.log(result["point"]["kd"])) <= math.log(math.sqrt(2.0))
    assert result["ate_mm"] == _bowl(result["point"])
    for _, p in moves(result["point"], RANGES, math.sqrt(2.0)):
        assert _bowl(p) >= result["ate_mm"] * (1 - SPEC["min_gain"])
    ates = [step["ate_mm"] for step in result["path"] if "ate_mm" in step]
    assert ates == sorted(ates, reverse=True) and len(ates) == result["moves"] + 1


def test_a_move_that_fails_its_checks_is_never_taken():
    """The minimum (kp = 8) lies beyond a stability-like bound kp * kd <= 2: the search
    ends on the bound, and no point it took breaks it."""
    def holds(points):
        return [p["kp"] * p["kd"] <= 2.0 * (1 + 1e-12) for p in points]

    checked = []
    result = pattern_search({"kp": 0.5, "kd": 1.0}, _bowl({"kp": 0.5, "kd": 1.0}), RANGES,
                            lambda ps: [_bowl(p) for p in ps],
                            lambda ps: checked.extend(ps) or holds(ps), SPEC)
    assert result["converged"] and result["point"]["kp"] * result["point"]["kd"] <= 2.0 + 1e-9
    assert result["ate_mm"] < _bowl({"kp": 0.5, "kd": 1.0})
    assert any(not ok for ok in holds(checked))                  # the bound was met
    assert all(holds([step["point"]])[0] for step in result["path"] if "point" in step)


def test_a_search_that_runs_out_of_moves_says_it_did_not_converge():
    result = pattern_search({"kp": 1e-3, "kd": 1.0}, _bowl({"kp": 1e-3, "kd": 1.0}), RANGES,
                            lambda ps: [_bowl(p) for p in ps], lambda ps: [True] * len(ps),
                            {**SPEC, "max_moves": 3})
    assert result["moves"] == 3 and not result["converged"]


def test_a_failed_nominal_run_is_not_a_move():
    result = pattern_search({"kp": 8.0, "kd": 1.0}, 0.5, RANGES,
                            lambda ps: [None] * len(ps), lambda ps: [True] * len(ps), SPEC)
    assert result["moves"] == 0 and result["converged"] and result["ate_mm"] == 0.5
