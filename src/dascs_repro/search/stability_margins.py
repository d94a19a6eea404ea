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
values are within ``margins.tolerance`` of each other. A condition's margin is the largest
value seen to survive; the record keeps the bracket and every run's verdict. Every
bisection of every (controller, margin, condition) advances in the same round, so that a
round is one batch of the search harness (parallel, checkpointed, with a progress line).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field

from dascs_repro.analysis.run_verdict import run_failure
from dascs_repro.config.overrides import variant_scenario
from dascs_repro.config.resolve import run_config
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search
from dascs_repro.search.objective import judged_run

__all__ = ["MARGINS", "BRACKET_FACTOR", "MAX_BRACKET_STEPS", "Bisection", "survives",
           "condition_failure", "least_margin", "bisect_margins", "stability_margins",
           "margin_settings"]

#: margin name -> the plant key it moves.
MARGINS = {"delay": "plant.actuator_delay", "lag": "plant.actuator_time_constant",
           "gain": "plant.actuator_gain"}
#: Factor between two values while the bracket is sought.
BRACKET_FACTOR = 2.0
#: Steps of the bracket search in either direction before the margin is reported as
#: beyond (or below) the range tried.
MAX_BRACKET_STEPS = 6


@dataclass
class Bisection:
    """The search of one margin on a log scale: :meth:`next_value` proposes the value to
    run, :meth:`record` takes its verdict; ``done`` once bracketed to ``tolerance``."""

    start: float
    tolerance: float
    survived: float | None = None     # largest value seen to survive
    failed: float | None = None       # smallest value seen to fail
    runs: list = field(default_factory=list)   # (value, failure or "")
    steps: int = 0

    @property
    def done(self) -> bool:
        if self.survived is not None and self.failed is not None:
            return self.failed / self.survived <= 1.0 + self.tolerance
        return self.steps >= MAX_BRACKET_STEPS and bool(self.runs) and (
            self.failed is None or self.survived is None)

    def next_value(self) -> float:
        if not self.runs:
            return self.start
        if self.failed is None:
            return self.survived * BRACKET_FACTOR
        if self.survived is None:
            return self.failed / BRACKET_FACTOR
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
        the range tried ended the search (``beyond``: nothing tried failed), and the runs."""
        return {"margin": self.survived, "bracket": [self.survived, self.failed],
                "beyond_range": self.failed is None,
                "runs": [{"value": v, "failure": f} for v, f in self.runs]}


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
    spec = config["margins"]
    scenario = variant_scenario(config["scenarios"][spec["scenario"]],
                                {**spec["conditions"][condition], key: value,
                                 "duration": spec["duration"]},
                                f"margins.conditions.{condition}")
    label = f"{spec['scenario']}-margin-{condition}"
    rc = run_config({**config, "scenarios": {label: scenario}}, label, controller)
    rc = {**rc, "solver": {**rc["solver"], **spec.get("solver", {})}}
    run = judged_run(rc, spec["judge"]["window"])
    if run.series is None:
        return run.failure
    return run_failure(run.series, run.meta.get("gains"), spec["judge"],
                       config["metrics"]["effort_cutoff_hz"])


def least_margin(by_condition: dict) -> dict:
    """The reported margin of ``{condition: Bisection.result()}``: the result of the
    condition with the least margin (one where even the smallest value tried failed is
    least; the first in order among equals) with ``condition`` naming it, and
    ``conditions``, every condition's result."""
    worst = min(by_condition, key=lambda c: -math.inf if by_condition[c]["margin"] is None
                else by_condition[c]["margin"])
    return {**by_condition[worst], "condition": worst, "conditions": by_condition}


def bisect_margins(subjects: dict, margins, spec: dict, search: Search, progress: Progress,
                   part: str = "margin searches finished") -> dict:
    """Every margin of ``margins`` for each subject ``{label: (config, controller)}``:
    ``{label: {margin: least_margin(...)}}`` over the conditions of ``spec`` (the config's
    ``margins`` block). All bisections advance together, one round one batch of
    ``search``."""
    conditions = list(spec["conditions"])
    searches = {(s, m, c): Bisection(spec[m]["start"], spec["tolerance"])
                for s in subjects for m in margins for c in conditions}
    rounds = 0
    while active := [k for k, b in searches.items() if not b.done]:
        values = [searches[k].next_value() for k in active]
        verdicts = search.map(survives, [(*subjects[s], MARGINS[m], v, c)
                                         for (s, m, c), v in zip(active, values)])
        for key, value, failure in zip(active, values, verdicts):
            searches[key].record(value, failure)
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
        found = bisect_margins({c: (config, c) for c in controllers}, margins, spec,
                               Search(pool, Checkpoint(checkpoint)), Progress(stream))
    return {"settings": margin_settings(spec, margins), "margins": found}


def margin_settings(spec: dict, margins) -> dict:
    """What a margin record was measured with (config ``margins``)."""
    return {"scenario": spec["scenario"], "duration_s": spec["duration"],
            "solver": spec.get("solver", {}),
            "tolerance": spec["tolerance"], "keys": {m: MARGINS[m] for m in margins},
            "conditions": spec["conditions"], "reported": "the least over the conditions",
            "judged_by": "analysis.run_verdict over the whole run", "judge": spec["judge"]}


def _shown(b: Bisection) -> str:
    low = "?" if b.survived is None else f"{b.survived:.4g}"
    high = "?" if b.failed is None else f"{b.failed:.4g}"
    return f"[{low}, {high})"
