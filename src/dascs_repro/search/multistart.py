"""A multistart of the pattern search within a budget (issue 37 item 1): a family's best
at a level, sought from several different starts, not one search from one start.

The starts come in the order the caller gives (the comparison: the family's best coarse
candidates at the level, then its other coarse candidates there in a seeded random
order, then fresh seeded random points of its ranges). A start whose point was started
before is passed over; a start not yet known to hold the level (a fresh point) is
measured and checked first, and passed over if it fails. Finding a start is counted
beside the budget, as the level's checks are (``screened``, at most ``fresh_starts``
fresh points per multistart): the budget buys the searches' own points, so that a family
whose ranges are mostly unstable (PID: about 3 in 11 coarse samples pass the robustness
set) gets as many real starts as any other. Each search gets what is left of the budget
shared among the starts still owed (``min_starts``), so that an early search cannot
spend the later ones' share, and a search that converges early leaves its rest to the
next; a search starts only with at least one poll's points (2d + 2), so every search
counted as a start has polled its every move. The multistart ends when less than a
poll is left (``unspent``), or the starts or the fresh points run out.

Why this guards against a better point found by hand (issue 37's "done when"): the best
coarse starts refine where the samples already are, the random ones look elsewhere, and
the budget is the same for every family by the rule of :mod:`dascs_repro.search.effort`;
``tests/search/test_refinement_multistart.py`` plants a better basin that the best starts alone miss
and checks that the multistart finds it within its budget.
"""

from __future__ import annotations

import itertools
import json
import math
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

import numpy as np

from dascs_repro.search.refinement import on_bound, pattern_search

__all__ = ["Start", "random_starts", "multistart"]


@dataclass(frozen=True)
class Start:
    """A start of the multistart: ``point`` (parameter name -> value), its measure
    ``value`` if known to hold the level (a coarse candidate; None: to be measured and
    checked), and ``origin``, where it comes from (for the record)."""

    point: dict
    value: float | None
    origin: str


def random_starts(ranges: dict, seed) -> Iterator[Start]:
    """Endless fresh starts, each parameter drawn uniformly on the log of its range of
    ``ranges`` (name -> (low, high)); the same ``seed`` (an int or a sequence of ints),
    the same points."""
    rng = np.random.default_rng(seed)
    for k in itertools.count(1):
        u = rng.random(len(ranges))
        yield Start({name: float(math.exp(math.log(low) + x * (math.log(high) - math.log(low))))
                     for x, (name, (low, high)) in zip(u, ranges.items())}, None,
                    f"random point {k}")


def multistart(starts: Iterable[Start], budget: int, min_starts: int, ranges: dict,
               errors: Callable[[list], list], holds: Callable[[list], list], spec: dict,
               measure: str = "ate_mm",
               report: Callable[[str], None] = lambda text: None,
               fresh_starts: int = 0) -> dict:
    """Pattern searches (:func:`~dascs_repro.search.refinement.pattern_search`, ``spec``)
    from ``starts`` as the module says, ``errors`` measuring at most ``budget`` points for
    the searches and at most ``fresh_starts`` fresh points to find starts.

    Returns ``budget``, ``used`` (the searches' points), ``unspent`` (budget - used),
    ``screened`` (fresh points measured to find starts), ``checks`` (points checked),
    ``searches`` (per search: origin, start, its end as pattern_search gives it,
    ``on_bound``, the parameters its end could not move past a range bound),
    ``passed_over`` (the origins of the fresh starts that failed) and ``best``, the index
    in ``searches`` of the least end (None: no search)."""
    poll = 2 * len(ranges) + 2
    used = screened = checks = 0
    searches, passed_over, seen = [], [], set()
    for start in starts:
        share = (budget - used) // max(min_starts - len(searches), 1)
        if share < poll:
            break
        key = json.dumps(start.point, sort_keys=True)
        if key in seen:
            continue
        value = start.value
        if value is None:
            if screened >= fresh_starts:
                break
            screened += 1
            value = errors([start.point])[0]
            checks += value is not None
            if value is None or not holds([start.point])[0]:
                passed_over.append(start.origin)
                continue
        seen.add(key)
        report(f"start {len(searches) + 1} ({start.origin}), {share} points")
        result = pattern_search(start.point, value, ranges, errors, holds, spec, report,
                                measure, budget=share)
        used += result["evaluations"]
        checks += result["checks"]
        searches.append({"origin": start.origin, "start": dict(start.point),
                         f"start_{measure}": value, **result,
                         "on_bound": on_bound(result["point"], ranges, _last_factor(spec))})
    best = min(range(len(searches)), key=lambda k: searches[k][measure], default=None)
    return {"budget": budget, "used": used, "unspent": budget - used, "screened": screened,
            "checks": checks, "searches": searches, "passed_over": passed_over, "best": best}


def _last_factor(spec: dict) -> float:
    """The last factor a converged search polls: ``first_step`` square-rooted until the
    next root would fall below ``last_step``."""
    factor = spec["first_step"]
    while factor ** 0.5 >= spec["last_step"]:
        factor **= 0.5
    return factor
