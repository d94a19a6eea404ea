"""Solver-step convergence (issue 36, item 4): the nominal metrics and the stability
margins at solver steps T_s, T_s/2, T_s/4, the controller still sampling at T_s.

The plant is integrated by Exudyn's generalized-alpha at ``solver.step`` h; the controller
samples every T_s (``sample_period``) and its force is held over the T_s / h solver steps
of a sample (:class:`~dascs_repro.run.closed_loop.SampleLoop`). A finer step changes only
the integration of the plant between two samples, so a number that moves with it is a
number of the solver, not of the loop. :func:`step_convergence` measures

* the nominal metrics (Table 2's max and mean of every quantity,
  :func:`~dascs_repro.analysis.measure.run_metrics`, and the ATE and MTE of the
  comparison: mean over the legs of mean |q_e|, max over the legs of max |q_e|) of the
  controllers on one scenario, and
* the margins of committed rows of the comparison (``docs/comparison_front.csv``: a
  family and its candidate's overrides), bisected by
  :func:`~dascs_repro.search.stability_margins.bisect_margins`,

at each step of :data:`STEP_DIVISORS`, and applies the rule :func:`converged_step`: the
coarsest step at which a number is converged within :data:`CONVERGENCE_TOLERANCE`.
"""

from __future__ import annotations

import json
import math
import sys

import pandas as pd

from dascs_repro.analysis.convergence import CONVERGENCE_TOLERANCE
from dascs_repro.analysis.convergence import converged_step as _converged_step
from dascs_repro.analysis.measure import run_metrics
from dascs_repro.config.resolve import run_config
from dascs_repro.errors import SimulationError
from dascs_repro.outputs.table2 import STATISTICS
from dascs_repro.run.closed_loop import run_closed_loop
from dascs_repro.search.comparison import candidate_config
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search
from dascs_repro.search.stability_margins import MARGINS, bisect_margins, margin_settings

__all__ = ["STEP_DIVISORS", "CONVERGENCE_TOLERANCE", "converged_step", "with_solver_step",
           "nominal_metrics", "margin_rows", "front_rows", "step_convergence"]

#: The solver steps compared: h = T_s / divisor.
STEP_DIVISORS = (1, 2, 4)
_QE = [f"qe{i}" for i in range(1, 7)]


def converged_step(values, divisors=STEP_DIVISORS, tolerance: float = CONVERGENCE_TOLERANCE):
    """:func:`dascs_repro.analysis.convergence.converged_step`, at :data:`STEP_DIVISORS`
    unless told."""
    return _converged_step(values, divisors, tolerance)


def with_solver_step(config: dict, scenario: str, divisor: int) -> dict:
    """``config`` with ``solver.step`` = the ``scenario``'s sample period / ``divisor``."""
    step = config["scenarios"][scenario]["sample_period"] / divisor
    return {**config, "solver": {**config["solver"], "step": step}}


def nominal_metrics(args) -> dict:
    """One run's Table 2 numbers (``"<quantity> <max|mean>"``, mm or 1e-3), ATE and MTE
    (mm) and wall time (s); ``{"failure": why}`` for a run that fails. ``args``:
    (config, scenario, controller)."""
    config, scenario, controller = args
    try:
        series, meta = run_closed_loop(run_config(config, scenario, controller))
    except SimulationError as err:
        return {"failure": str(err)}
    metrics = run_metrics(series, meta, config["metrics"]).set_index("quantity")
    table2 = {f"{q} {stat}": float(metrics.at[q, column])
              for q in metrics.index for stat, column in STATISTICS.items()}
    return {"ate_mm": float(metrics.loc[_QE, "mean_abs"].mean()),
            "mte_mm": float(metrics.loc[_QE, "max_abs"].max()),
            "table2": table2, "wall_time_s": meta["wall_time_s"]}


def margin_rows(given, rows) -> dict:
    """``{margin: [row, ...]}`` from ``given`` names, each ``NAME`` (for every row of
    ``rows``) or ``NAME=ROW,ROW`` (for those); KeyError naming an unknown margin."""
    margins = {}
    for text in given:
        name, _, only = text.partition("=")
        if name not in MARGINS:
            raise KeyError(f"--margin {text}: not a margin (known: {', '.join(MARGINS)})")
        margins[name] = only.split(",") if only else list(rows)
    return margins


def front_rows(front: pd.DataFrame, labels) -> dict:
    """``{"FAMILY/candidate": overrides}`` of the rows ``labels`` of a comparison table
    (``docs/comparison_front.csv``); KeyError naming a label it lacks."""
    index = {f"{r.controller}/{r.candidate}": json.loads(r.overrides)
             for r in front.itertuples()}
    missing = sorted(label for label in labels if label not in index)
    if missing:
        raise KeyError(f"rows {', '.join(missing)} are not in the comparison table "
                       f"(FAMILY/candidate, e.g. {next(iter(index))})")
    return {label: index[label] for label in sorted(labels)}


def step_convergence(config: dict, scenario: str, controllers, rows: dict, margins: dict,
                     margin_duration: float | None = None, workers: int = 2,
                     executor: str = "local", checkpoint=None, stream=sys.stderr,
                     divisors=STEP_DIVISORS) -> dict:
    """The nominal metrics of ``controllers`` on ``scenario`` and margins of ``rows``
    (:func:`front_rows`) at every step T_s / n of ``divisors`` (increasing, at least two).

    ``margins``: ``{margin: [row, ...]}``, each margin of
    :data:`~dascs_repro.search.stability_margins.MARGINS` measured for the rows listed
    (one margin after the other, every row and step of one margin in the same rounds);
    ``margin_duration`` (s) replaces ``margins.duration`` (the margin runs' length);
    ``checkpoint``: a JSON-lines file of finished runs (a rerun replays them).

    Returns
    -------
    dict
        ``settings``; ``nominal``: ``{controller: {divisor: nominal_metrics}}``;
        ``margins``: ``{row: {margin: {divisor: Bisection.result()}}}`` (divisors as
        strings, as JSON keeps them); ``converged``:
        :func:`converged_step` of each ATE, MTE and margin, and of the Table 2 numbers
        (``table2``: the least converged's step, its name, and every number's step).
    """
    divisors = tuple(divisors)
    if len(divisors) < 2 or list(divisors) != sorted(set(divisors)) or min(divisors) < 1:
        raise ValueError(f"divisors = {list(divisors)}: at least two whole numbers >= 1, "
                         "increasing")
    spec = dict(config["margins"])
    if margin_duration is not None:
        spec["duration"] = float(margin_duration)
    progress = Progress(stream)
    steps = [str(n) for n in divisors]
    by_row = {label: {} for label in rows}
    with open_executor(executor, workers) as pool:
        search = Search(pool, Checkpoint(checkpoint))
        jobs = [(with_solver_step(config, scenario, n), scenario, c)
                for c in controllers for n in divisors]
        names = [f"{c} at T_s/{n}" for c in controllers for n in divisors]
        runs = search.map(nominal_metrics, jobs, on_result=lambda i, _: progress(
            "nominal runs", i + 1, len(jobs), names[i]))
        nominal = {c: dict(zip(steps, runs[k * len(steps):])) for k, c in enumerate(controllers)}
        for margin, labels in margins.items():
            subjects = {}
            for label in labels:
                base = candidate_config({**config, "margins": spec}, rows[label])
                for n in divisors:
                    subjects[f"{label} T_s/{n}"] = (
                        with_solver_step(base, spec["scenario"], n), label.split("/")[0])
            found = bisect_margins(subjects, (margin,), spec, search, progress,
                                   f"{margin} margin searches finished")
            for label in labels:
                by_row[label][margin] = {n: found[f"{label} T_s/{n}"][margin] for n in steps}
    by_row = {label: found for label, found in by_row.items() if found}
    return {"settings": _settings(config, scenario, spec, list(margins), divisors),
            "nominal": nominal, "margins": by_row,
            "converged": _verdicts(nominal, by_row, divisors)}


def _settings(config: dict, scenario: str, spec: dict, margins, divisors) -> dict:
    return {"scenario": scenario, "sample_period_s": config["scenarios"][scenario]["sample_period"],
            "divisors": list(divisors), "tolerance": CONVERGENCE_TOLERANCE,
            "spectral_radius": config["solver"]["spectral_radius"],
            "restart_each_step": config["solver"].get("restart_each_step", False),
            "configured_duration_s": config["margins"]["duration"],
            "margins": margin_settings(spec, margins)}


def _verdicts(nominal: dict, margins: dict, divisors) -> dict:
    """:func:`converged_step` of every number of the record."""
    steps = [str(n) for n in divisors]
    out = {"nominal": {}, "margins": {}}
    for controller, runs in nominal.items():
        verdict = {key: converged_step([runs[n].get(key) for n in steps], divisors)
                   for key in ("ate_mm", "mte_mm")}
        if all("table2" in runs[n] for n in steps):
            each = {name: converged_step([runs[n]["table2"][name] for n in steps],
                                         divisors)
                    for name in runs[steps[0]]["table2"]}
            worst = min(each, key=lambda name: _rank(each[name]))
            verdict["table2"] = {"step": each[worst], "decided_by": worst, "each": each}
        out["nominal"][controller] = verdict
    for row, found in margins.items():
        out["margins"][row] = {m: converged_step([found[m][n]["margin"] for n in steps],
                                                 divisors) for m in found}
    return out


def _rank(divisor: int | None) -> float:
    """Coarser converged steps rank higher; None (not converged) lowest."""
    return -math.inf if divisor is None else -divisor
