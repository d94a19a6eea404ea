"""The comparison's phase 4 under equal effort (issue 37 items 1, 2 and 4; config
``comparison.effort``, which replaces ``comparison.refine``).

Every family of ``comparison.families`` is refined at every level of ``effort.levels``
(a delay margin and a gain margin) for every objective of ``effort.objectives`` (ATE,
MTE) by a :func:`~dascs_repro.search.multistart.multistart` within its
:class:`~dascs_repro.search.effort.Budget`: its starts are the family's best
``effort.best_starts`` coarse candidates with the level's margins, then its other coarse
candidates there in a seeded random order, then fresh seeded random points of its ranges
(:func:`~dascs_repro.search.multistart.random_starts`; at most ``effort.fresh_starts`` of
them measured, counted beside the budget). The record keeps every search, the budget each
family used at each level and objective, the fresh points it measured to find starts, and
the parameters on which a search's end met a range bound (widen that range in
``comparison.families``).

The plant is behind ``probe(family, delay, gain, measure, step)``, an object with
``ranges``, ``point_of(row)``, ``overrides(point)``, ``errors``, ``holds`` and ``report``
(:class:`dascs_repro.search.comparison._Refinement`), so that this module knows only the
table and the searches.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable, Iterator

import numpy as np
import pandas as pd

from dascs_repro.analysis.fronts import with_margins
from dascs_repro.search.effort import budgets
from dascs_repro.search.multistart import Start, multistart, random_starts

__all__ = ["coarse_starts", "refine_with_effort"]


def coarse_starts(table: pd.DataFrame, family: str, delay: float, gain: float, measure: str,
                  best: int, point_of: Callable, seed) -> Iterator[Start]:
    """The starts of ``family``'s coarse candidates with at least the level's margins: the
    ``best`` of least ``measure`` first, then the others in an order seeded by ``seed``.
    A config point (source "config": a reference of the baseline pick) is not a start."""
    own = table[(table["controller"] == family) & (table.get("source", "sample") != "config")]
    ok = with_margins(own, delay, gain)
    ok = ok[ok[measure].notna()].sort_values([measure, "candidate"], kind="stable")
    rest = ok.iloc[best:]
    order = np.random.default_rng(seed).permutation(len(rest))
    for kind, rows in (("best", ok.iloc[:best]), ("random", rest.iloc[order])):
        for _, row in rows.iterrows():
            yield Start(point_of(row), float(row[measure]),
                        f"{kind} coarse {family}/{int(row['candidate'])}")


def refine_with_effort(spec: dict, table: pd.DataFrame, probe: Callable,
                       progress) -> tuple[list[tuple[str, dict]], list[dict]]:
    """Every family at every level and objective, as the module says. Returns the
    searches' best ends as (family, overrides), one per multistart with a search (in
    the record's order), and the record: per multistart its family, level, objective,
    budget, points used and checked, and its searches."""
    effort = spec["effort"]
    plan = [(family, delay, gain, measure)
            for delay, gain in effort["levels"] for measure in effort["objectives"]
            for family in spec["families"]]
    allotted = budgets(spec)
    families = list(spec["families"])
    ends, record = [], []
    for done, (family, delay, gain, measure) in enumerate(plan):
        p = probe(family, delay, gain, measure, (done, len(plan)))
        seed = [effort["seed"], families.index(family),
                [list(level) for level in effort["levels"]].index([delay, gain]),
                effort["objectives"].index(measure)]
        starts = itertools.chain(
            coarse_starts(table, family, delay, gain, measure, effort["best_starts"],
                          p.point_of, [*seed, 0]),
            random_starts(p.ranges, [*seed, 1]))
        result = multistart(starts, allotted[family].evaluations, effort["starts"],
                            p.ranges, p.errors, p.holds, effort, measure, p.report,
                            effort["fresh_starts"])
        entry = {"family": family, "delay_margin_s": delay, "gain_margin": gain,
                 "objective": measure, **result}
        if result["best"] is not None:
            best = result["searches"][result["best"]]
            ends.append((family, p.overrides(best["point"])))
            entry["best_overrides"] = json.dumps(ends[-1][1], sort_keys=True)
        record.append(entry)
        shown = "none held" if result["best"] is None else \
            f"best {result['searches'][result['best']][measure]:.4g} mm"
        progress("equal-effort refinements", done + 1, len(plan),
                 f"{family} at {delay * 1e3:g} ms, {gain:g}, {measure}: {shown}, "
                 f"{result['used']}/{result['budget']} points, "
                 f"{len(result['searches'])} starts")
    return ends, record
