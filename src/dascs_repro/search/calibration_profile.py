"""Profiles of the calibration (issue 38 item 2): R against one parameter, the others
refitted at each of its values.

A calibrated point whose value sits on its range's bound (the drive fit's beta = 100,
its viscous friction = 1 N s/m) says nothing of that value but that the fit wanted it
further out. A profile fixes the parameter at each value of a log-spaced grid
(:func:`profile_grid`, well past the calibration's range) and refits every other
continuous parameter by a short local search (the calibration's Nelder-Mead stage, a
small budget of evaluations per grid value) from the best point of a calibration
record, the discrete choices kept at its values. Each refit runs over the ranges of
:func:`refit_space`: the calibration's, widened where the drive fit's optimum sits on a
bound (:data:`WIDENED`), and every refitted value that ends on a bound is flagged
(:func:`on_bound`). The evaluations are the calibration's own (the same jobs, keyed by
what their runs read), so a profile is checkpointed and resumed as a calibration is, and
``robust`` makes it one of robust fits (:func:`~dascs_repro.search.calibration.
calibrate`).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import replace

import numpy as np
import pandas as pd

from dascs_repro.outputs.table2 import within_goal
from dascs_repro.search.calibration import (
    FAILED_RESIDUAL,
    Evaluator,
    local_fit,
    robust_sections,
)
from dascs_repro.search.calibration_space import (
    ALL_PARAMETERS,
    DRIVE_KEY,
    RESULT,
    Parameter,
    Stage,
)
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search

__all__ = ["PROFILED", "WIDENED", "ON_BOUND_LOG", "profile_grid", "check_profile",
           "refit_space", "on_bound", "profile_points", "profile"]

#: The parameters a profile may fix -> its default grid's range: beta from 10 to 1000 m/s
#: (the drive fit's beta = 100 sat on its bound), the reflected mass from 1 to 200 kg
#: (its 47.7 kg, 3.5 times the catalog drive's 13.6 kg, near the range's 60 kg).
PROFILED = {"beta": (10.0, 1000.0), "reflected_mass": (1.0, 200.0)}
#: Refit ranges widened past the calibration's (:data:`~dascs_repro.search.
#: calibration_space.PARAMETERS`, ``DRIVE_PARAMETERS``): beta and the reflected mass to the
#: profiles' ranges, and the viscous friction down to 0.01 N s/m (the drive fit's 1 N s/m
#: sat on its bound; the physical bound is 0, which a log scale does not reach, and
#: 0.01 N s/m is nothing beside the 20 N s/m of the catalog drive).
WIDENED = {"beta": (0.1, 1000.0), "reflected_mass": (0.5, 200.0), "viscous": (0.01, 1000.0)}
#: A refitted value within this distance in log of its range's bound is on the bound
#: (Nelder-Mead's xatol; the search clips a value past a bound to it).
ON_BOUND_LOG = 0.02


def profile_grid(low: float, high: float, points: int) -> list[float]:
    """``points`` values log-spaced from ``low`` to ``high``, both included."""
    return [float(v) for v in np.exp(np.linspace(math.log(low), math.log(high), points))]


def check_profile(name: str, points: int, bounds: tuple[float, float] | None,
                  evaluations: int) -> tuple[float, float]:
    """The grid's range of a profile (``bounds``, None: :data:`PROFILED`'s), or an error
    naming the argument if the request is not one to run: ``name`` one of
    :data:`PROFILED`, at least 2 ``points``, 0 < low < high (log spacing),
    ``evaluations`` >= 1."""
    if name not in PROFILED:
        raise ValueError(f"--profile = {name!r}: a profiled parameter must be one of "
                         f"{', '.join(PROFILED)}")
    if points < 2:
        raise ValueError(f"--points = {points}: a profile needs at least 2 points")
    low, high = PROFILED[name] if bounds is None else bounds
    if not 0.0 < low < high:
        raise ValueError(f"--range = {low:g},{high:g}: a log-spaced grid needs "
                         "0 < LOW < HIGH")
    if evaluations < 1:
        raise ValueError(f"--evaluations = {evaluations}: at least 1 per point")
    return low, high


def refit_space(record: dict, name: str) -> tuple[Parameter, ...]:
    """The continuous parameters a profile of ``name`` refits: the record's
    (``record["parameters"]``) but ``name``, over their ranges widened by
    :data:`WIDENED`."""
    names = set(record["parameters"])
    if name not in names:
        raise ValueError(f"--profile = {name!r}: the calibration record does not search "
                         f"it (its parameters: {', '.join(sorted(names))})")
    if DRIVE_KEY in record["best"]:
        raise ValueError(f"--record: a null-model record fixes the drive to scenario "
                         f"{record['best'][DRIVE_KEY]!r}; profile a drive fit instead")
    return tuple(replace(p, low=min(p.low, WIDENED[p.name][0]),
                         high=max(p.high, WIDENED[p.name][1])) if p.name in WIDENED else p
                 for p in ALL_PARAMETERS if p.name in names and p.name != name)


def on_bound(point: dict, parameters) -> dict:
    """Name -> ``"low"`` or ``"high"`` for each of ``parameters`` whose value in ``point``
    lies within :data:`ON_BOUND_LOG` (in log) of its range's bound."""
    flags = {}
    for p in parameters:
        x = math.log(point[p.name])
        if x - math.log(p.low) < ON_BOUND_LOG:
            flags[p.name] = "low"
        elif math.log(p.high) - x < ON_BOUND_LOG:
            flags[p.name] = "high"
    return flags


def profile_points(ev, start: dict, name: str, grid, free, evaluations: int) -> list[dict]:
    """At each value of ``grid``: ``start`` with ``name`` fixed at it, every one of
    ``free`` refitted by Nelder-Mead (``evaluations`` at most,
    :func:`~dascs_repro.search.calibration.local_fit`) through ``ev`` (an object whose
    ``many(points, stage, cells)`` gives their R, keeping each in ``ev.history``). One
    result per value: the value, its best point (``parameters``), R, whether it failed,
    the count within the goal, the evaluations it took and :func:`on_bound` of its best
    point."""
    results = []
    for value in grid:
        stage = f"profile {name} = {value:.4g}"
        first = len(ev.history)
        local_fit(ev, {**start, name: value}, Stage(None), free, evaluations, stage)
        runs = ev.history[first:]
        best = min(runs, key=lambda h: h["residual"])
        failed = best["residual"] >= FAILED_RESIDUAL
        results.append({
            "value": value, "parameters": best["point"], "residual": best["residual"],
            "failed": failed, "evaluations": len(runs),
            "within_goal": None if failed or best["ratios"] is None else
            int(within_goal(pd.DataFrame(best["ratios"])).to_numpy().sum()),
            "on_bound": on_bound(best["point"], free)})
    return results


def profile(config: dict, paper: pd.DataFrame, record: dict, name: str, grid,
            evaluations: int, workers: int = 2, executor: str = "local",
            checkpoint=None, stream=sys.stderr, robust: bool = False) -> dict:
    """The profile of ``name`` over ``grid`` (:func:`profile_points`) from the best point
    of the calibration ``record``, the evaluations through the harness (``workers`` on
    ``executor``; ``checkpoint``: a file of finished evaluations, replayed when rerun).

    ``robust``: each point that runs is also run on the tuning's robustness set, and one
    failing a member counts as failed (as a robust calibration's,
    :func:`~dascs_repro.search.calibration.calibrate`: about 12 times the runs of an
    evaluation for each point that runs).

    Returns the record: the profiled parameter, the grid, the start point and its
    residual, the refit ranges (and which were widened), one entry per grid value, the
    names of the refitted parameters on a bound at any grid value, and every evaluation.
    """
    free = refit_space(record, name)
    if robust:
        robust_sections(config)
    start_time = time.perf_counter()
    total = len(grid) * evaluations
    with open_executor(executor, workers) as pool:
        ev = Evaluator(config, paper, Search(pool, Checkpoint(checkpoint)), Progress(stream),
                        total, robust, label=f"profile of {name} (evaluations, at most)")
        points = profile_points(ev, record["best"], name, list(grid), free, evaluations)
    return {"profiled": name, "grid": list(grid), "evaluations_per_point": evaluations,
            "robust": robust, "start": record["best"],
            "start_residual": record["best_residual"], "start_result": record.get("result", RESULT),
            "refit_ranges": {p.name: [p.low, p.high] for p in free},
            "widened": {p.name: record["parameters"][p.name][:2] for p in free
                        if [p.low, p.high] != record["parameters"][p.name][:2]},
            "points": points,
            "on_bound_anywhere": sorted({k for p in points for k in p["on_bound"]}),
            "history": ev.history, "wall_time_s": time.perf_counter() - start_time}
