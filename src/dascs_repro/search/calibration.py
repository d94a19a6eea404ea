"""Calibration: the unstated choices that bring our Table 2 closest to the paper's.

The paper states no gain, no sample period, no initial velocity, and models ideal sensors
and actuators. This search looks for the values of those choices under which our 60
Table 2 numbers (15 rows x max, mean x SMRAC, DASCS; eps as 1000 eps) come closest to the
paper's, by the residual

    R = sqrt(mean over the 60 values of log(ours / paper)^2)

(a run that fails, or whose run :data:`STABILITY_FACTOR` times longer fails or grows,
gives :data:`FAILED_RESIDUAL`). Both controllers share every common
value; only alpha and beta are DASCS's own, as in the paper, so the comparison stays fair.

The search is staged, with a stated budget (:data:`BUDGET`):

1. a coarse pass: seeded samples of the parameters over their ranges (:data:`PARAMETERS`,
   log-uniform, and the discrete choices uniformly), each turned into a variant of the
   paper scenario exactly as a study point is
   (:func:`dascs_repro.config.overrides.variant_scenario`) and run in parallel processes;
2. a local optimizer (scipy's Nelder-Mead) on the logarithms of the continuous
   parameters, from the best coarse point, the discrete choices fixed at its values;
3. identifiability: each continuous parameter alone moved by factors of
   :data:`SCAN_FACTORS` until the residual exceeds 1.1 times the best;
4. the calibrated point on the tuning's robustness set (:mod:`dascs_repro.search.objective`).

Issue 38 asks the fit to be a test as well: a held-out fit (``fit_on``, a split of
:data:`~dascs_repro.search.calibration_space.SPLITS`) takes R over part of Table 2 only,
in stages, and reports it on the rest; the null model (``null_model``) fixes the catalog
drive; a robust fit (``robust``) counts a point that fails the tuning's robustness set
as failed; and every evaluation records where its leg maxima fall.
"""

from __future__ import annotations

import json
import math
import sys
import time

import numpy as np
import pandas as pd
from scipy.optimize import minimize

from dascs_repro.analysis.maxima_timing import phase_tally
from dascs_repro.analysis.measure import run_metrics
from dascs_repro.atomic import atomic_output
from dascs_repro.config.overrides import variant_scenario
from dascs_repro.config.resolve import run_config
from dascs_repro.outputs.table2 import GOAL_FACTORS, STATISTICS, within_goal
from dascs_repro.search.calibration_space import (
    BASE,
    BUDGET,
    CHOICES,
    CONTROLLERS,
    DRIVE_KEY,
    NULL_DRIVE,
    RESULT,
    RESULT_DRIVES,
    RESULT_NULL,
    SCAN_FACTORS,
    SPLITS,
    STABILITY_FACTOR,
    Stage,
    evaluation_count,
    space,
    table_cells,
    variant_values,
)
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search, config_sections
from dascs_repro.search.objective import evaluate, judged_run

__all__ = ["FAILED_RESIDUAL", "RUN_READS", "ROBUST_READS", "residual", "cells_residual",
           "cells_score", "run_sections", "robust_sections", "Evaluator", "local_fit",
           "calibrate", "write_calibration"]

#: The residual of a point whose run fails (larger than any fit we would keep).
FAILED_RESIDUAL = 10.0
#: Coarse samples run between two progress lines.
PROGRESS_EVERY = 4
#: Seed of the coarse samples.
SEED = 2026


def _paper_values(paper: pd.DataFrame) -> pd.DataFrame:
    """The 60 Table 2 values, indexed by quantity, columns {controller}_{max|mean}."""
    columns = [f"{c}_{s}" for c in CONTROLLERS for s in STATISTICS]
    return paper.set_index("quantity")[columns].astype(float)


def residual(metrics: dict, paper: pd.DataFrame) -> tuple[float, pd.DataFrame]:
    """R of one point, and ours / paper for every Table 2 value (our eps is 1000 eps)."""
    reference = _paper_values(paper)
    ours = pd.DataFrame({f"{c}_{s}": metrics[c].set_index("quantity").loc[reference.index, col]
                         for c in CONTROLLERS for s, col in STATISTICS.items()})
    ratio = ours / reference
    return _rms_log(ratio.to_numpy(float)), ratio


def cells_residual(ratios: pd.DataFrame, cells=None) -> float:
    """R over ``cells`` only (``(quantity, column)`` pairs of ``ratios``, the ours /
    paper of :func:`residual`; None: all of them, as :func:`residual`)."""
    if cells is None:
        return _rms_log(ratios.to_numpy(float))
    return _rms_log(np.array([ratios.at[q, c] for q, c in cells], dtype=float))


def _rms_log(ratios: np.ndarray) -> float:
    """sqrt(mean(log(ratio)^2)), or :data:`FAILED_RESIDUAL` if a ratio is not finite
    and positive."""
    with np.errstate(divide="ignore", invalid="ignore"):
        logs = np.log(ratios)
    return float(np.sqrt(np.mean(logs**2))) if np.all(np.isfinite(logs)) else FAILED_RESIDUAL


#: What an evaluation's runs read of the config (:func:`_run`), besides the calibrated
#: scenario: an evaluation's job, and so its checkpoint key, holds only these.
RUN_READS = ("plant", "solver", "controllers", "metrics", "tuning.growth_check")


def run_sections(config: dict) -> dict:
    """The part of ``config`` an evaluation reads (:data:`RUN_READS` and the scenario
    :data:`~dascs_repro.search.calibration_space.BASE`;
    :func:`~dascs_repro.search.harness.config_sections`)."""
    return config_sections(config, *RUN_READS, scenarios=[BASE])


def _jobs(config: dict, points: list[dict]) -> list[tuple]:
    """The jobs of :func:`_run` that evaluate ``points``: each point under each of
    :data:`CONTROLLERS`, with the part of the config it reads (:func:`run_sections`)."""
    part = run_sections(config)
    return [(part, variant_values(config, p), c) for p in points for c in CONTROLLERS]


def _run(args) -> dict | None:
    """Table 2's statistics (``quantity`` and the columns of
    :data:`~dascs_repro.outputs.table2.STATISTICS`, as lists) of one controller at one
    point over the scenario's duration, and where each row's maximum falls
    (``t_max_phase``, :mod:`dascs_repro.analysis.maxima_timing`), from a run
    :data:`STABILITY_FACTOR` times longer; None if that run fails or grows (the tuning's
    growth check)."""
    config, values, controller = args
    scenario = variant_scenario(config["scenarios"][BASE], values, "calibration")
    duration = scenario["duration"]
    cfg = {**config, "scenarios": {RESULT: {**scenario, "duration": STABILITY_FACTOR * duration}}}
    growth = config["tuning"]["growth_check"]
    run = judged_run(run_config(cfg, RESULT, controller), growth["window"], growth,
                     config["metrics"]["effort_cutoff_hz"])
    if not run.ok:
        return None
    # the causal run's first `duration` seconds are the scenario's run, bit for bit
    within = run.series[run.series["t"] < duration - 0.5 * scenario["sample_period"]]
    metrics = run_metrics(within.reset_index(drop=True), run.meta, config["metrics"])
    return metrics[["quantity", *STATISTICS.values(), "t_max_phase"]].to_dict("list")


class Evaluator:
    """R of points, both controllers in parallel; every evaluation kept.

    ``robust``: a point that runs is also run on the tuning's robustness set
    (:func:`_robust_run`), and counts as failed if a member fails under either
    controller; its history entry says which (``robust``: controller -> the first
    failing member and why, empty if none).
    """

    def __init__(self, config, paper, search, progress, total, robust=False,
                 label="calibration (then the robustness check)"):
        self.config, self.paper, self.search = config, paper, search
        self.progress, self.total, self.robust, self.label = progress, total, robust, label
        self.history = []
        self.exact = []   # each history entry's ours / paper, unrounded (None if failed)
        self.checked = 0  # points run on the robustness set

    def many(self, points: list[dict], stage: str, cells=None) -> list[float]:
        """R of each point over ``cells`` (None: all 60; :func:`cells_residual`)."""
        results = self.search.map(_run, _jobs(self.config, points))
        scored = []
        for k in range(len(points)):
            metrics = dict(zip(CONTROLLERS, results[2 * k:2 * k + 2]))
            if any(m is None for m in metrics.values()):
                scored.append((metrics, FAILED_RESIDUAL, None))
                continue
            value, ratio = residual({c: pd.DataFrame(m) for c, m in metrics.items()},
                                    self.paper)
            scored.append((metrics, value if cells is None else cells_residual(ratio, cells),
                           ratio))
        verdicts = self._robustness(points, [ratio is not None for _, _, ratio in scored])
        values = []
        for point, (metrics, value, ratio), verdict in zip(points, scored, verdicts):
            entry = {"stage": stage, "point": point, "residual": value,
                     "ratios": None if ratio is None else ratio.round(6).to_dict(),
                     "maxima": _maxima(metrics)}
            if self.robust:
                entry["robust"] = verdict
                if verdict and any(verdict.values()):
                    value = entry["residual"] = FAILED_RESIDUAL
            self.history.append(entry)
            self.exact.append(ratio)
            values.append(value)
        best = min(h["residual"] for h in self.history)
        cost = ""
        if self.robust:
            members = len(self.config["tuning"]["robustness"])
            cost = (f"; robust: each point that runs adds {members} members x "
                    f"{len(CONTROLLERS)} controllers, {self.checked} points checked")
        self.progress(self.label, len(self.history), self.total,
                      f"best R {best:.4f} ({stage}){cost}",
                      replayed=self.search.replayed // len(CONTROLLERS))
        return values

    def _robustness(self, points: list[dict], ran: list[bool]) -> list[dict | None]:
        """Per point, controller -> its first failing member of the robustness set (empty
        if none), for the points that ``ran``; None for the others (or without robust)."""
        if not self.robust or not any(ran):
            return [None] * len(points)
        checked = [p for p, r in zip(points, ran) if r]
        failures = iter(self.search.map(_robust_run, _robust_jobs(self.config, checked)))
        self.checked += len(checked)
        return [dict(zip(CONTROLLERS, (next(failures) for _ in CONTROLLERS))) if r else None
                for r in ran]


#: What a robustness job reads besides :data:`RUN_READS`: the tuning's set and the
#: scenario it varies (which must be :data:`~dascs_repro.search.calibration_space.BASE`).
ROBUST_READS = RUN_READS + ("tuning.scenario", "tuning.robustness")


def robust_sections(config: dict) -> dict:
    """The part of ``config`` a robustness job reads (:data:`ROBUST_READS` and the
    scenario :data:`~dascs_repro.search.calibration_space.BASE`); an error naming
    ``tuning.scenario`` if the set varies another scenario than the calibration's."""
    if config["tuning"]["scenario"] != BASE:
        raise ValueError(f"config key `tuning.scenario` = {config['tuning']['scenario']!r}: "
                         f"a robust calibration varies the scenario {BASE!r}, and its "
                         "robustness set must vary that scenario too")
    return config_sections(config, *ROBUST_READS, scenarios=[BASE])


def _robust_jobs(config: dict, points: list[dict]) -> list[tuple]:
    """The jobs of :func:`_robust_run` for ``points``, each under each controller."""
    part = robust_sections(config)
    return [(part, variant_values(config, p), c) for p in points for c in CONTROLLERS]


def _robust_run(args) -> str:
    """The first member of the tuning's robustness set (config ``tuning.robustness``,
    :func:`~dascs_repro.search.objective.evaluate`, which stops there) that one controller
    fails at one point, with its failure; empty if it passes every member."""
    config, values, controller = args
    scenario = variant_scenario(config["scenarios"][BASE], values, "calibration")
    _, results = evaluate({**config, "scenarios": {BASE: scenario}}, controller)
    return next((f"{r.name}: {r.failure}" for r in results if not r.ok), "")


def _maxima(metrics: dict) -> dict | None:
    """Controller -> where its leg maxima fall (:func:`~dascs_repro.analysis.
    maxima_timing.phase_tally`); None for a failed point, or one replayed from a
    checkpoint older than the phases."""
    if any(m is None or "t_max_phase" not in m for m in metrics.values()):
        return None
    return {c: phase_tally(pd.DataFrame(m)) for c, m in metrics.items()}


def _coarse_points(n: int, seed: int, parameters=space(False)) -> list[dict]:
    rng = np.random.default_rng(seed)
    points = []
    for _ in range(n):
        point = {p.name: float(math.exp(rng.uniform(math.log(p.low), math.log(p.high))))
                 for p in parameters}
        point.update({k: values[int(rng.integers(len(values)))] for k, values in CHOICES.items()})
        points.append(point)
    return points


def _to_log(point: dict, parameters) -> np.ndarray:
    return np.array([math.log(point[p.name]) for p in parameters])


def _from_log(x: np.ndarray, fixed: dict, parameters) -> dict:
    """The point of log-values ``x`` of ``parameters`` (clipped to their ranges), with
    the ``fixed`` values (the choices, and the parameters a stage does not move)."""
    clipped = [min(max(v, math.log(p.low)), math.log(p.high)) for v, p in zip(x, parameters)]
    return {**{p.name: float(math.exp(v)) for v, p in zip(clipped, parameters)}, **fixed}


def calibrate(config: dict, paper: pd.DataFrame, workers: int = 2, budget: dict = BUDGET,
              stream=sys.stderr, checkpoint=None, executor: str = "local",
              drives: bool = False, seed: int | None = None, fit_on: str | None = None,
              null_model: bool = False, robust: bool = False) -> dict:
    """Run the four stages; return the best point, its ratios, the scans and the record.

    ``seed``: of the coarse pass's samples (None: :data:`SEED`, the committed records'),
    so that fits from several seeds show whether the best point is identifiable
    (issue 38).

    ``drives``: search the drive's friction and reflected mass as well
    (:data:`~dascs_repro.search.calibration_space.DRIVE_PARAMETERS`; the result is the
    scenario ``paper_drives_calibrated``).

    ``null_model``: the null model (issue 38): the parameters of the fit without drives
    over the catalog drive of scenario
    :data:`~dascs_repro.search.calibration_space.NULL_DRIVE`, fixed (each point names
    it under ``DRIVE_KEY``; the same coarse samples as that fit's, the same seed; the
    result is ``paper_drives_null_calibrated``).

    ``fit_on``: a held-out fit, a name of
    :data:`~dascs_repro.search.calibration_space.SPLITS` (issue 38): R is taken over its
    stages' cells only, and the record adds R and the count within the goal on the
    held-out cells (``"held_out"``), on the fitted ones and on all 60; its
    ``best_residual`` is then R over all 60. None: the fit on all 60 values.

    ``robust``: a robust fit (issue 38 item 6): the tuning's robustness set (config
    ``tuning.robustness``, the set the gains were tuned on) as a constraint. Every point
    whose runs succeed is also run on each member under both controllers
    (:func:`_robust_run`; today 5 members, 180 s of simulated time against an
    evaluation's 15 s, for each point that runs; the progress line says so), and a point that fails a member
    counts as failed (:data:`FAILED_RESIDUAL`); the history says which member failed,
    and the result is named ``..._robust``.

    ``checkpoint``: a file of finished evaluations (:class:`~dascs_repro.search.harness.
    Checkpoint`); an interrupted calibration rerun with it continues where it stopped.
    ``executor``, ``workers``: where the evaluations run
    (:func:`~dascs_repro.search.executors.open_executor`; the record does not depend on
    them).
    """
    if drives and null_model:
        raise ValueError("a calibration searches the drive (drives) or fixes it "
                         "(null_model), not both")
    if robust:
        robust_sections(config)
    seed = SEED if seed is None else seed
    split = None if fit_on is None else SPLITS[fit_on]
    stages = (Stage(None),) if split is None else split.stages
    start = time.perf_counter()
    with open_executor(executor, workers) as pool:
        search = Search(pool, Checkpoint(checkpoint))
        parameters = space(drives)
        ev = Evaluator(config, paper, search, Progress(stream),
                       evaluation_count(budget, drives, split), robust)
        coarse = _coarse_points(budget["coarse"], seed, parameters)
        if null_model:
            coarse = [{**p, DRIVE_KEY: NULL_DRIVE} for p in coarse]
        coarse_r = [r for k in range(0, len(coarse), PROGRESS_EVERY)
                    for r in ev.many(coarse[k:k + PROGRESS_EVERY], "coarse", stages[0].cells)]
        best = coarse[int(np.argmin(coarse_r))]
        locals_ = []
        for k, stage in enumerate(stages):
            best, local = local_fit(ev, best, stage, stage.free(parameters),
                                    budget["local"],
                                    "local" if split is None else f"local {k + 1}")
            locals_.append(local)
        best_r = ev.many([best], "best")[0]
        best_entry, exact = ev.history[-1], ev.exact[-1]
        scans = {}
        for stage in stages:
            stage_r = best_r if stage.cells is None else cells_score(exact, stage.cells)["residual"]
            scans.update(_scans(ev, best, stage_r, budget["scan_per_direction"],
                                stage.free(parameters), stage.cells))
    final = variant_values(config, best)
    robust_cfg = {**config, "scenarios": {**config["scenarios"], BASE: variant_scenario(
        config["scenarios"][BASE], final, "calibration")}}
    checks = {c: evaluate(robust_cfg, c)[1] for c in CONTROLLERS}
    record = {"objective": "RMS over the 60 Table 2 values of log(ours / paper), eps as 1000 eps",
              "stability_factor": STABILITY_FACTOR,
              "budget": budget, "seed": seed,
              "result": RESULT_DRIVES if drives else RESULT_NULL if null_model else RESULT,
              "parameters": {p.name: [p.low, p.high, p.description] for p in parameters},
              "choices": {k: list(v) for k, v in CHOICES.items()},
              "best": best, "best_residual": best_r, "ratios": best_entry["ratios"],
              "goal": GOAL_FACTORS,
              "within_goal": int(within_goal(pd.DataFrame(best_entry["ratios"]))
                                 .to_numpy().sum()),
              "scenario_values": final, "local_optimizer": _optimizer_record(locals_[0]),
              "identifiability": scans,
              "robustness": {c: [{"member": r.name, "rms_mm": r.rms_mm if r.ok else None,
                                  "failure": r.failure} for r in results]
                             for c, results in checks.items()},
              "history": ev.history, "wall_time_s": time.perf_counter() - start}
    if split is not None:
        record.update(_split_record(fit_on, split, exact, locals_, parameters))
        record["result"] = f"{record['result']}_fit_on_{fit_on}"
    if robust:
        record.update(robust=True, result=f"{record['result']}_robust",
                      objective=f"{record['objective']}; a point failing a member of the "
                                "robustness set (tuning.robustness) counts as failed")
    return record


def local_fit(ev: Evaluator, best: dict, stage: Stage, free, budget: int, label: str):
    """Nelder-Mead on the log-values of ``free`` from ``best``, the rest of it fixed, R
    over the stage's cells; the best point and scipy's result."""
    fixed = {k: v for k, v in best.items() if k not in {p.name for p in free}}
    local = minimize(lambda x: ev.many([_from_log(x, fixed, free)], label, stage.cells)[0],
                     _to_log(best, free),
                     method="Nelder-Mead",
                     options={"maxfev": budget, "xatol": 0.02, "fatol": 1e-3,
                              "initial_simplex": _simplex(_to_log(best, free))})
    return _from_log(local.x, fixed, free), local


def _optimizer_record(local) -> dict:
    return {"method": "Nelder-Mead", "evaluations": int(local.nfev),
            "converged": bool(local.success), "message": str(local.message)}


def _split_record(name: str, split, ratios: pd.DataFrame | None, locals_, parameters) -> dict:
    """What a held-out fit adds to the record: the split, and R and the count within the
    goal (:func:`cells_score`) over its held-out cells, its fitted cells, its reported groups
    and all 60, at the best point (``ratios``: its ours / paper, None if it failed)."""
    return {"fit_on": name,
            "objective": f"RMS of log(ours / paper) over each stage's cells ({name}: "
                         f"{split.description})",
            "split": {"description": split.description, "stages": [
                {"cells": [list(c) for c in stage.cells],
                 "parameters": [p.name for p in stage.free(parameters)],
                 "local_optimizer": _optimizer_record(local)}
                for stage, local in zip(split.stages, locals_)],
                "held_out": [list(c) for c in split.held_out()]},
            "held_out": cells_score(ratios, split.held_out()),
            "fitted": cells_score(ratios, split.fitted()),
            "reported": {k: cells_score(ratios, cells) for k, cells in split.reported.items()},
            "all": cells_score(ratios, table_cells())}


def cells_score(ratios: pd.DataFrame | None, cells) -> dict:
    """R over ``cells``, how many of them, and how many are within the goal (a failed
    point, ``ratios`` None: :data:`FAILED_RESIDUAL` and none)."""
    if ratios is None:
        return {"residual": FAILED_RESIDUAL, "cells": len(cells), "within_goal": 0}
    goal = within_goal(ratios)
    return {"residual": cells_residual(ratios, cells), "cells": len(cells),
            "within_goal": int(sum(bool(goal.at[q, c]) for q, c in cells))}


def _simplex(x0: np.ndarray) -> np.ndarray:
    """Nelder-Mead's first simplex: each log-parameter moved by log(2)."""
    return np.vstack([x0] + [x0 + math.log(2.0) * np.eye(len(x0))[k] for k in range(len(x0))])


def _scans(ev: Evaluator, best: dict, best_r: float, per_direction: int, parameters,
           cells=None) -> dict:
    """For each continuous parameter: the factors it can move by, down and up, while R
    (over ``cells``, None: all 60) stays within 10 % of the best (``None``: even the
    first step leaves that band)."""
    scans = {}
    for p in parameters:
        reach = {}
        for direction in ("down", "up"):
            last_ok = 1.0
            for factor in SCAN_FACTORS[:per_direction]:
                f = 1.0 / factor if direction == "down" else factor
                value = best[p.name] * f
                if not p.low <= value <= p.high:
                    break
                r = ev.many([{**best, p.name: value}], f"scan {p.name}", cells)[0]
                if r > 1.1 * best_r:
                    break
                last_ok = f
            reach[direction] = last_ok
        scans[p.name] = {"within_10_percent": [reach["down"], reach["up"]],
                         "value": best[p.name]}
    return scans


def write_calibration(result: dict, path) -> None:
    """Write the calibration record as JSON (sorted keys; atomically)."""
    with atomic_output(path) as tmp:
        tmp.write_text(json.dumps(result, indent=2, sort_keys=True, default=str) + "\n")
