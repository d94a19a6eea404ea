"""The multistart of the comparison's equal-effort refinement
(dascs_repro.search.multistart, issue 37 item 1), on a cheap synthetic objective with a
planted better basin."""

from __future__ import annotations

import itertools
import math

import pytest

from dascs_repro.search.multistart import Start, multistart, random_starts

SPEC = {"first_step": 2.0, "last_step": 1.4, "min_gain": 0.02, "max_moves": 50,
        "check_batch": 2}
RANGES = {"kp": (1e-2, 1e2), "kd": (1e-2, 1e2)}
#: The planted basin: its least value, 0.5, is half the broad basin's 1.0 (a point found
#: by hand beating the refined pick by far more than the issue's 10 %).
PLANTED, PLANTED_AT = 0.5, {"kp": 20.0, "kd": 20.0}


def _landscape(point):
    """A broad log-quadratic basin (least 1.0 at kp = kd = 1), where the coarse samples
    are, and a planted one (least 0.5 at kp = kd = 20), lower within about 2.2 of it in
    log units."""
    broad = 1.0 + 0.05 * sum(math.log(v) ** 2 for v in point.values())
    planted = PLANTED + 0.5 * sum(math.log(v / PLANTED_AT[k]) ** 2 for k, v in point.items())
    return min(broad, planted)


def _coarse():
    """The 'coarse samples' all lie in the broad basin, best first."""
    points = [{"kp": 0.5, "kd": 2.0}, {"kp": 0.3, "kd": 0.4}, {"kp": 3.0, "kd": 0.2}]
    return [Start(p, _landscape(p), f"coarse {k}") for k, p in enumerate(points)]


def _run(starts, budget=400, min_starts=3, fresh_starts=100):
    counted = []

    def errors(points):
        counted.extend(points)
        return [_landscape(p) for p in points]

    result = multistart(starts, budget, min_starts, RANGES, errors,
                        lambda ps: [True] * len(ps), SPEC, fresh_starts=fresh_starts)
    return result, counted


def _found(result):
    best = result["searches"][result["best"]]
    return best["ate_mm"] <= 1.1 * PLANTED


@pytest.mark.parametrize("seed", range(10))
def test_the_best_coarse_starts_alone_never_find_the_planted_basin(seed):
    """The control: a multistart of the coarse starts only (what refining the samples'
    best does) ends in the broad basin, whatever the seed: the planted point beats it by
    half."""
    result, _ = _run(iter(_coarse()))
    assert not _found(result) and len(result["searches"]) == 3


def test_random_starts_find_the_planted_basin_within_the_budget():
    """The guard: with the best coarse starts and then seeded random ones, the multistart
    finds the planted basin within 800 points in at least 8 of 10 seeds: a search from
    a random point ends in it with probability 0.12 (measured on 300 points), and the
    budget buys about 19 random searches, 1 - 0.88^19 = 0.91 (0.95 over 40 seeds)."""
    found = sum(_found(_run(itertools.chain(_coarse()[:2], random_starts(RANGES, seed)),
                            budget=800)[0]) for seed in range(10))
    assert found >= 8, found


def test_the_budget_is_spent_but_less_than_a_poll_and_the_starts_differ():
    """The searches' points are the budget but less than one poll (2d + 2 = 6 here),
    each search has at least a poll, and the fresh points measured to find starts are
    counted beside the budget."""
    result, counted = _run(itertools.chain(_coarse()[:2], random_starts(RANGES, 3)))
    assert result["budget"] == 400 == result["used"] + result["unspent"]
    assert 0 <= result["unspent"] < 6
    assert result["used"] == sum(s["evaluations"] for s in result["searches"])
    assert all(s["evaluations"] >= 6 for s in result["searches"])
    fresh = sum(s["origin"].startswith("random") for s in result["searches"])
    assert result["screened"] == fresh + len(result["passed_over"])
    assert len(counted) == result["used"] + result["screened"]
    starts = [tuple(sorted(s["start"].items())) for s in result["searches"]]
    assert len(starts) >= 3 and len(set(starts)) == len(starts)


def test_a_family_whose_fresh_points_mostly_fail_gets_its_starts_and_its_budget():
    """Fresh points that fail the level cost nothing of the budget: with one coarse
    start and three in four random points failing (the level holds for kp < 0.1, a
    quarter of kp's log range), a budget of three polls still buys three searches of a
    poll each (the PID's case: about 3 in 11 coarse samples pass the robustness
    set)."""
    coarse = _coarse()[0]
    result = multistart(itertools.chain([coarse], random_starts(RANGES, 5)), 18, 3, RANGES,
                        lambda ps: [_landscape(p) for p in ps],
                        lambda ps: [p["kp"] < 0.1 or p == coarse.point for p in ps],
                        SPEC, fresh_starts=100)
    assert len(result["searches"]) == 3 and len(result["passed_over"]) >= 1
    assert all(s["evaluations"] == 6 for s in result["searches"])      # a poll each
    assert result["used"] == 18 and result["unspent"] == 0
    assert result["screened"] == len(result["searches"]) - 1 + len(result["passed_over"])


def test_fresh_points_run_out_at_their_limit_and_a_share_under_a_poll_starts_nothing():
    """An endless supply of fresh points that all fail ends at ``fresh_starts``; a
    budget smaller than one poll makes no search."""
    def never(points):
        return [False] * len(points)

    result = multistart(random_starts(RANGES, 1), 400, 3, RANGES,
                        lambda ps: [_landscape(p) for p in ps], never, SPEC, fresh_starts=7)
    assert result["screened"] == 7 == len(result["passed_over"])
    assert result["searches"] == [] and result["best"] is None and result["used"] == 0
    result, counted = _run(iter(_coarse()), budget=5, min_starts=1)
    assert result["searches"] == [] and counted == [] and result["unspent"] == 5


def test_an_end_on_a_range_bound_is_flagged():
    """A bowl whose least value lies beyond kp's upper bound: the search ends on it, and
    the record names kp."""
    def errors(points):
        return [1.0 + math.log(p["kp"] / 1e4) ** 2 + math.log(p["kd"]) ** 2 for p in points]

    result = multistart(iter([Start({"kp": 1.0, "kd": 1.0}, errors([{"kp": 1.0, "kd": 1.0}])[0],
                                    "coarse")]), 200, 1, RANGES, errors,
                        lambda ps: [True] * len(ps), SPEC)
    [search] = result["searches"]
    assert search["on_bound"] == ["kp"] and search["point"]["kp"] * 1.42 > 1e2


def test_random_starts_are_seeded_and_inside_the_ranges():
    first = list(itertools.islice(random_starts(RANGES, (1, 2)), 20))
    assert first == list(itertools.islice(random_starts(RANGES, (1, 2)), 20))
    assert first != list(itertools.islice(random_starts(RANGES, (1, 3)), 20))
    for start in first:
        assert start.value is None
        assert all(RANGES[k][0] <= v <= RANGES[k][1] for k, v in start.point.items())
