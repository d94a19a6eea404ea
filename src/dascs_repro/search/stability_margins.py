"""Stability margins measured the same way for every controller (issue 24): how far the
plant may move from the nominal one before the closed loop no longer holds.

* the **delay margin**: the largest transport delay of the commanded force
  (``plant.actuator_delay``, s) the loop survives;
* the **lag margin**: the largest first-order actuator lag
  (``plant.actuator_time_constant``, s) it survives;
* the **gain margin**: the largest factor on the commanded force (``plant.actuator_gain``)
  it survives.

"Survives" is judged over the whole run (issue 36): the run of config ``margins.scenario``,
``margins.duration`` s long, completes, and no window of it fails the rules of
:func:`~dascs_repro.analysis.run_verdict.run_failure` (config ``margins.judge``: bounds on
max |q_e| and on the forces above ``metrics.effort_cutoff_hz``, their growth, the drift of
every integrating state), the same for every family. Each margin is bisected under every
operating condition of ``margins.conditions`` (variants of the scenario: no payload, the
payload from t = 0, the landing); the reported margin is the least of them, and the
record keeps each condition's bisection.

Each margin is found on a log scale from ``margins.<margin>.start``: the bracket widens by
:data:`BRACKET_FACTOR` until one value survives and the next does not (at most
:data:`MAX_BRACKET_STEPS` steps each way), then bisects (geometric mean) until the two
values are within ``margins.tolerance`` of each other. A bisection may instead start
around a predicted margin (:meth:`Bisection.around`; the fixed-gain loops' frequency-domain
margins, :mod:`dascs_repro.search.margin_starts`): its first values straddle the prediction
by the tolerance, and each further bracket step squares the factor up to
:data:`BRACKET_FACTOR`, over the same range as from ``start``. A prediction changes which
values are run, not the rule: the margin is still the largest value seen to survive, with a
failing one within the tolerance. A condition's margin is the largest
value seen to survive; the record keeps the bracket and every run's verdict. Where the
first value fails, the loop is first run as configured (:data:`NOMINAL`: the same run for
every margin, so it is made once per controller and condition): a loop that fails it has
no margin (None) and is not walked down the range, whose every run would fail as well (a
drifting integrator fails the whole run at any delay). Every
bisection of every (controller, margin, condition) advances in the same round, so that a
round is one batch of the search harness (parallel, checkpointed, with a progress line).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field

from dascs_repro.analysis.run_verdict import WHOLE_RUN, early_failure, run_failure
from dascs_repro.config.resolve import margin_run_config
from dascs_repro.run.closed_loop import Watch
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search
from dascs_repro.search.margin_starts import predicted_margins
from dascs_repro.search.objective import judged_run, tracking_errors_mm

__all__ = ["MARGINS", "NOMINAL", "BRACKET_FACTOR", "MAX_BRACKET_STEPS", "Bisection", "survives",
           "condition_failure", "replayed", "early_stop", "least_margin", "with_verified",
           "bisect_margins",
           "stability_margins", "margin_settings"]

#: margin name -> the plant key it moves.
MARGINS = {"delay": "plant.actuator_delay", "lag": "plant.actuator_time_constant",
           "gain": "plant.actuator_gain"}
#: The loop as configured, as a margin run: the gain margin's key at a factor of 1 on the
#: force (no delay, no lag added), one job for every margin.
NOMINAL = ("plant.actuator_gain", 1.0)
#: Factor between two values while the bracket is sought.
BRACKET_FACTOR = 2.0
#: Steps of the bracket search in either direction before the margin is reported as
#: beyond (or below) the range tried.
MAX_BRACKET_STEPS = 6
#: The range (largest over smallest value) a bracket search spans before it gives up:
#: that of :data:`MAX_BRACKET_STEPS` values a factor :data:`BRACKET_FACTOR` apart.
_REACH = BRACKET_FACTOR ** (MAX_BRACKET_STEPS - 1)


@dataclass
class Bisection:
    """The search of one margin on a log scale: :meth:`next_value` proposes the value to
    run, :meth:`record` takes its verdict; ``done`` once bracketed to ``tolerance``."""

    start: float
    tolerance: float
    factor: float = BRACKET_FACTOR    # the first bracket step's factor
    predicted: float | None = None    # the margin the start was placed around, if any
    survived: float | None = None     # largest value seen to survive
    failed: float | None = None       # smallest value seen to fail
    runs: list = field(default_factory=list)   # (value, failure or "")
    steps: int = 0
    nominal: str | None = None        # the verdict of the loop as configured, once run

    @classmethod
    def around(cls, predicted: float, tolerance: float) -> "Bisection":
        """A bisection whose first two values straddle ``predicted`` by ``tolerance``
        (a right prediction is bracketed in two runs)."""
        return cls(predicted / math.sqrt(1.0 + tolerance), tolerance, 1.0 + tolerance,
                   predicted)

    @property
    def wants_nominal(self) -> bool:
        """Whether the next run is the loop as configured (:data:`NOMINAL`): the first
        value failed, nothing survived yet, and it has not been run."""
        return self.survived is None and self.failed is not None and self.nominal is None

    @property
    def done(self) -> bool:
        if self.nominal:  # the loop fails as configured: no margin
            return True
        if self.survived is not None and self.failed is not None:
            # (within rounding: a bracket made by one step of the factor 1 + tolerance)
            return self.failed / self.survived <= (1.0 + self.tolerance) * (1.0 + 1e-12)
        values = [v for v, _ in self.runs]
        return bool(values) and max(values) / min(values) >= _REACH * (1.0 - 1e-12)

    def next_value(self) -> float:
        if not self.runs:
            return self.start
        # the k-th bracket step's factor: factor ** (2 ** (k - 1)), at most BRACKET_FACTOR
        step = min(self.factor ** (2.0 ** (self.steps - 1)), BRACKET_FACTOR)
        if self.failed is None:
            return self.survived * step
        if self.survived is None:
            return self.failed / step
        return math.sqrt(self.survived * self.failed)

    def record(self, value: float, failure: str) -> None:
        self.runs.append((value, failure))
        if self.failed is None or self.survived is None:
            self.steps += 1
        if failure:
            self.failed = value if self.failed is None else min(self.failed, value)
        else:
            self.survived = value if self.survived is None else max(self.survived, value)

    def result(self) -> dict:
        """The margin (None: even the smallest value tried failed), the bracket, whether
        the range tried ended the search (``beyond``: nothing tried failed), the runs, and
        the prediction the search started around (``predicted``, if any)."""
        found = {"margin": self.survived, "bracket": [self.survived, self.failed],
                 "beyond_range": self.failed is None,
                 "runs": [{"value": v, "failure": f} for v, f in self.runs]}
        if self.nominal is not None:
            found["nominal"] = {"failure": self.nominal}
        return found if self.predicted is None else {**found, "predicted": self.predicted}


def survives(args) -> str:
    """The verdict of one margin run, empty if the loop holds: ``args`` is (config,
    controller, the plant key of :data:`MARGINS`, its value[, condition]). With a
    condition of ``margins.conditions``, that condition's :func:`condition_failure`;
    without, the first failure over every condition in config order, named by its
    condition (the value holds only if it holds under all)."""
    config, controller, key, value, *condition = args
    for name in condition or config["margins"]["conditions"]:
        failure = condition_failure(config, controller, key, value, name)
        if failure:
            return failure if condition else f"{name}: {failure}"
    return ""


def condition_failure(config: dict, controller: str, key: str, value: float,
                      condition: str) -> str:
    """Why ``controller`` fails with ``key`` = ``value`` under ``condition`` (the run's
    stop, or :func:`~dascs_repro.analysis.run_verdict.run_failure` of its whole run);
    empty if it holds."""
    return _judged(config, controller, key, value, condition)[1]


def replayed(args) -> dict:
    """One margin run, ``args`` = (config, controller, the plant key of :data:`MARGINS`,
    its value, condition), as a replay reports it: ``failure``
    (:func:`condition_failure`'s verdict, empty if the loop holds) and ``max_error_mm``,
    the largest |q_e| of the whole run, its start included: the largest of every window's
    (mm; None for a run that stopped)."""
    run, failure = _judged(*args)
    return {"failure": failure, "max_error_mm": None if run.series is None
            else tracking_errors_mm(run.series)[1]}


def _judged(config: dict, controller: str, key: str, value: float, condition: str):
    """The margin run (:class:`~dascs_repro.search.objective.JudgedRun`) and its verdict;
    with ``margins.judge.stop_early``, the run stops as soon as its beginning settles a
    failure (:func:`early_stop`)."""
    spec = config["margins"]
    run = judged_run(margin_run_config(config, controller, condition, {key: value}),
                     spec["judge"]["window"],
                     watch=early_stop(spec["judge"], config["metrics"]["effort_cutoff_hz"]))
    if run.series is None:
        return run, run.failure
    return run, run_failure(run.series, run.meta.get("gains"), spec["judge"],
                            config["metrics"]["effort_cutoff_hz"])


def early_stop(judge: dict, cutoff_hz: float) -> Watch | None:
    """The watch of a margin run under config ``margins.judge`` (None without its
    ``stop_early``): every ``stop_early.every`` s of the run, the failure that the windows
    ending ``stop_early.guard`` s or more before its last sample already settle
    (:func:`~dascs_repro.analysis.run_verdict.early_failure`: a bound, a growth, a value
    not finite); the run fails then as it would at its end, and stops."""
    stop = judge.get("stop_early")
    if not stop:
        return None

    def check(t, qe, force):
        return early_failure(t, qe, force, judge, cutoff_hz, t[-1] - stop["guard"])

    return Watch(stop["every"], check)


def least_margin(by_condition: dict) -> dict:
    """The reported margin of ``{condition: Bisection.result()}``: the result of the
    condition with the least margin (one where even the smallest value tried failed is
    least; the first in order among equals) with ``condition`` naming it, and
    ``conditions``, every condition's result."""
    worst = min(by_condition, key=lambda c: -math.inf if by_condition[c]["margin"] is None
                else by_condition[c]["margin"])
    return {**by_condition[worst], "condition": worst, "conditions": by_condition}


def with_verified(result: dict, value: float) -> dict:
    """A margin's :func:`least_margin` result with ``value`` seen to survive under every
    condition (a refinement's check at its level, run apart from the bisections): each
    condition's margin, the largest value seen to survive, becomes ``value`` where that is
    larger and no value at or below it failed there (``verified`` names it); the least over
    the conditions again. A bisection stops within the tolerance of the edge, below it, so
    without this a point checked at a level could be credited just under it."""
    conditions = {}
    for name, found in result["conditions"].items():
        failed = found["bracket"][1]
        if (found["margin"] is None or found["margin"] < value) and \
                (failed is None or failed > value):
            found = {**found, "margin": value, "bracket": [value, failed], "verified": value}
        conditions[name] = found
    return least_margin(conditions)


def bisect_margins(subjects: dict, margins, spec: dict, search: Search, progress: Progress,
                   part: str = "margin searches finished", predicted: dict | None = None
                   ) -> dict:
    """Every margin of ``margins`` for each subject ``{label: (config, controller)}``:
    ``{label: {margin: least_margin(...)}}`` over the conditions of ``spec`` (the config's
    ``margins`` block). A bisection with a ``predicted`` margin (``{(label, margin,
    condition): value}``) starts around it (:meth:`Bisection.around`), the others at
    ``spec[margin]["start"]``. All bisections advance together, one round one batch of
    ``search``; a progress line per finished run (a round of 60 s margin runs can take
    hours) and one per round."""
    conditions, predicted = list(spec["conditions"]), predicted or {}
    searches = {(s, m, c): Bisection.around(predicted[(s, m, c)], spec["tolerance"])
                if (s, m, c) in predicted else Bisection(spec[m]["start"], spec["tolerance"])
                for s in subjects for m in margins for c in conditions}
    rounds = 0
    while active := [k for k, b in searches.items() if not b.done]:
        runs_of = [NOMINAL if searches[k].wants_nominal else (MARGINS[k[1]], searches[k].next_value())
                   for k in active]
        runs, replayed_before, failed = f"{part}, round {rounds + 1}'s runs", search.replayed, []

        def show(_, failure):
            failed.append(bool(failure))
            progress(runs, len(failed), len(active), f"{sum(failed)} failed",
                     replayed=min(len(failed), search.replayed - replayed_before))

        verdicts = search.map(survives, [(*subjects[s], plant_key, v, c)
                                         for (s, _, c), (plant_key, v) in zip(active, runs_of)],
                              on_result=show)
        for key, run, failure in zip(active, runs_of, verdicts):
            if searches[key].wants_nominal:
                searches[key].nominal = failure
            else:
                searches[key].record(run[1], failure)
        rounds += 1
        done = sum(b.done for b in searches.values())
        open_ones = [(k, b) for k, b in searches.items() if not b.done][:4]
        progress(part, done, len(searches), f"round {rounds}" + "".join(
            f"; {s} {m} {c} {_shown(b)}" for (s, m, c), b in open_ones))
    return {s: {m: least_margin({c: searches[(s, m, c)].result() for c in conditions})
                for m in margins} for s in subjects}


def stability_margins(config: dict, controllers, margins=tuple(MARGINS), workers: int = 2,
                      executor: str = "local", checkpoint=None, stream=sys.stderr) -> dict:
    """Every margin of :data:`MARGINS` in ``margins`` for each controller: ``{controller:
    {margin: least_margin(...)}}``, and the settings they were measured with."""
    spec = config["margins"]
    with open_executor(executor, workers) as pool:
        subjects = {c: (config, c) for c in controllers}
        found = bisect_margins(subjects, margins, spec, Search(pool, Checkpoint(checkpoint)),
                               Progress(stream), predicted=predicted_margins(subjects, margins))
    return {"settings": margin_settings(spec, margins, predicted=True), "margins": found}


def margin_settings(spec: dict, margins, predicted: bool = False) -> dict:
    """What a margin record was measured with (config ``margins``; with ``predicted``,
    the fixed-gain loops' bisections started around their frequency-domain margins where
    ``margins.start_from_frequency_domain`` is set)."""
    starts = {"start_from_frequency_domain": spec["start_from_frequency_domain"]} \
        if predicted and "start_from_frequency_domain" in spec else {}
    return {"scenario": spec["scenario"], "duration_s": spec["duration"],
            "solver": spec.get("solver", {}), **starts,
            "tolerance": spec["tolerance"], "keys": {m: MARGINS[m] for m in margins},
            "conditions": spec["conditions"], "reported": "the least over the conditions",
            "judged_by": WHOLE_RUN, "judge": spec["judge"]}


def _shown(b: Bisection) -> str:
    low = "?" if b.survived is None else f"{b.survived:.4g}"
    high = "?" if b.failed is None else f"{b.failed:.4g}"
    return f"[{low}, {high})"
