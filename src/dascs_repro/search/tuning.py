"""The documented, reproducible procedure that chose the controller gains.

The paper gives no gain. We choose them with one robust objective, applied identically
to both controllers and never by comparing one against the other: J is the worst, over
the robustness set of config ``tuning`` (the paper scenario, a start at rest, at rest
with twice the sample period, 90 s of sensor noise at twice the sample period, 60 s of a
drive lag), of the mean over the six legs of RMS(q_e) in mm; a failed or growing run
(error, high-frequency effort or feedback-gain drift) makes J infinite
(:mod:`dascs_repro.search.objective`).

Stage 1 chooses the gains common to every controller -- the integral rates, the
proportional rates and the leakage of eq. (25) -- by a coordinate search on SMRAC (which
is DASCS at alpha = beta = 0, so whatever DASCS gains afterwards is not given to it by
the common gains). Each pass tries every coordinate at the incumbent times
:data:`MULTIPLIERS`, and at zero for a proportional rate or a leakage (both may be zero
after eq. 25; from zero it tries :data:`PROPORTIONAL_TIMES` and :data:`LEAKAGE_SEEDS`).
The search stops after a pass that lowers J by less than :data:`MIN_PASS_GAIN`
(:data:`MAX_PASSES` is a budget that the record says if it was reached). The
paper's sign constraints hold throughout: integral rates stay positive, proportional
rates and leakage zero or positive.

Stage 2 chooses DASCS's alpha > 0 and beta > 0 on the grid :data:`ALPHA_GRID` x
:data:`BETA_GRID` with the same J and the stage-1 gains fixed: the grid point of least J
among those whose eight grid neighbours are all stable (finite J), so the chosen point
is inside the stable region, not on its edge.

Stage 3 chooses the fixed-gain PID's kp, ki, kd (the baseline, not in the paper) by a
coordinate search with the same J, from :data:`PID_START`.

Stages 1 and 3, which choose the gains a controller is built on, demand a margin (config
``tuning.rate_margin``): a candidate counts only if its controller also survives the
whole robustness set with every rate of eq. (25) (PID: every gain) times the margin;
otherwise its J is infinite. Without it, stage 1 drives the rates to the edge where the
start at rest or twice the sample period just survives. Stage 2 protects alpha and beta
by the neighbour rule instead; the record measures the rate margin every chosen
controller actually has (:data:`MARGIN_FACTORS`), DASCS's included.

The initial gains k0(0), k1(0) are not searched: they are a conventional servo design
(config comment); a search over them finds the stiffest loop the sampling tolerates,
where neither adaptation nor synchronization matters any more.

Candidates are evaluated through the search harness (:mod:`dascs_repro.search.harness`:
parallel processes, a checkpoint of finished evaluations, a progress line); results are
deterministic because every candidate is an independent deterministic simulation, results
come back in candidate order and ties are broken by that order.
"""

from __future__ import annotations

import copy
import json
import math
import time

import numpy as np

from dascs_repro.control.adaptive_law import GAIN_NAMES
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search
from dascs_repro.search.objective import evaluate

__all__ = ["COORDINATES", "MULTIPLIERS", "MIN_PASS_GAIN", "MAX_PASSES", "START", "PID_START",
           "ALPHA_GRID", "BETA_GRID", "coordinate_candidates", "coordinate_search",
           "interior_best", "tune", "write_tuning"]

#: The stage-1 direction that scales every integral rate together (first in a pass: the
#: common level of adaptation, before each rate is balanced against the others).
ALL_INTEGRAL_RATES = ("integral_rates", "all")
#: Stage-1 coordinates: (group of ``controllers.common``, gain).
COORDINATES = (ALL_INTEGRAL_RATES,) + tuple(
    (group, gain) for group in ("integral_rates", "proportional_rates", "leakage")
    for gain in GAIN_NAMES)
#: Factors tried on a non-zero coordinate per pass, besides the incumbent (factor 1).
MULTIPLIERS = (0.1, 0.3, 3.0, 10.0)
#: From zero, a proportional rate is tried at the gain's integral rate times these
#: times (s): the proportional term then equals what the integral term gathers in that time.
PROPORTIONAL_TIMES = (1e-3, 1e-2, 1e-1)
#: From zero, a leakage is tried at these values (1/s): time constants of 100, 10, 1 s.
LEAKAGE_SEEDS = (0.01, 0.1, 1.0)
#: The search stops after a pass that lowers J by less than this fraction ...
MIN_PASS_GAIN = 0.02
#: ... or, as a budget the record reports, after this many passes.
MAX_PASSES = 10
#: Fixed start of stage 1, so that rerunning the procedure reproduces the config: the
#: previous tuning's result (docs/tuning_record.json before issue 23, a robustness set of
#: runs of at most 30 s) with the leakage of k0 and k1 raised from 0 to 0.1 /s, the value
#: with which those gains survived the long members (90 s of noise at twice the sample
#: period, 60 s of a 1.5 ms drive lag) where without it they diverged at 24-58 s.
START = {
    **{("integral_rates", g): v for g, v in
       {"f": 1e6, "k0": 9e12, "k1": 3e7, "a": 1e6, "b": 8.1e6, "c": 1e5}.items()},
    **{("proportional_rates", g): v for g, v in
       {"f": 1e4, "k0": 9e9, "k1": 3e5, "a": 1e4, "b": 2.7e4, "c": 1e3}.items()},
    **{("leakage", g): v for g, v in
       {"f": 0.001, "k0": 0.1, "k1": 0.1, "a": 3.0, "b": 0.3, "c": 0.0}.items()},
}
#: Start of stage 3 (PID): the adaptive controllers' initial servo gains k0(0), k1(0)
#: and an integral at the reference model's 10 rad/s (ki = 10 kp).
PID_START = {"kp": 11133.0, "ki": 111330.0, "kd": 354.0}
ALPHA_GRID = (0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0)  # 1/s
BETA_GRID = (0.3, 1.0, 3.0, 10.0, 30.0, 100.0)  # m/s


def coordinate_candidates(point: dict, coordinate) -> list[dict]:
    """The points a pass tries on one coordinate of ``point`` (incumbent excluded)."""
    group, gain = coordinate
    if coordinate == ALL_INTEGRAL_RATES:
        return [{**point, **{(group, g): point[(group, g)] * m for g in GAIN_NAMES}}
                for m in MULTIPLIERS]
    value = point[coordinate]
    if value > 0:
        values = [value * m for m in MULTIPLIERS]
        if group != "integral_rates":
            values.append(0.0)
    elif group == "proportional_rates":
        values = [point[("integral_rates", gain)] * tau for tau in PROPORTIONAL_TIMES]
    else:
        values = list(LEAKAGE_SEEDS)
    return [{**point, coordinate: v} for v in values]


def coordinate_search(evaluate_many, start: dict, coordinates, candidates=coordinate_candidates,
                      min_gain: float = MIN_PASS_GAIN, max_passes: int = MAX_PASSES,
                      report=lambda *args: None):
    """Minimize one coordinate at a time until a pass gains less than ``min_gain``.

    ``evaluate_many(points, incumbent_j) -> list of J`` (a J at or above ``incumbent_j``
    may be a lower bound); ``candidates(point, coordinate)`` lists the trial points.
    Returns the best point, its J, the history (list of (point, J)) and the number of
    passes, and whether the stop rule (not the budget) ended the search. The search is a
    deterministic function of the J values: rerun over a checkpoint of them
    (:class:`~dascs_repro.search.harness.Checkpoint`), it replays to where it stopped.
    """
    best = dict(start)
    best_j = evaluate_many([best], math.inf)[0]
    history = [(dict(best), best_j)]
    for n_pass in range(1, max_passes + 1):
        j_before = best_j
        for k, coordinate in enumerate(coordinates):
            trials = candidates(best, coordinate)
            js = evaluate_many(trials, best_j)
            history += list(zip(trials, js))
            i = int(np.argmin(js))
            if js[i] < best_j:
                best, best_j = trials[i], js[i]
            report(n_pass, k + 1, len(coordinates), best_j, best)
        if not best_j < (1.0 - min_gain) * j_before:
            return best, best_j, history, n_pass, True
    return best, best_j, history, max_passes, False


def interior_best(grid_j: np.ndarray) -> tuple[int, int] | None:
    """Index of the least finite J whose eight grid neighbours all exist and are finite."""
    finite = np.isfinite(grid_j)
    best = None
    for i in range(1, grid_j.shape[0] - 1):
        for j in range(1, grid_j.shape[1] - 1):
            if finite[i - 1:i + 2, j - 1:j + 2].all() and (best is None or grid_j[i, j] < grid_j[best]):
                best = (i, j)
    return best


def _with_common(config: dict, point: dict) -> dict:
    cfg = copy.deepcopy(config)
    for (group, gain), value in point.items():
        cfg["controllers"]["common"][group][gain] = float(value)
    return cfg


def _with_alpha_beta(config: dict, controller: str, alpha: float, beta: float) -> dict:
    cfg = copy.deepcopy(config)
    cfg["controllers"][controller].update(alpha=float(alpha), beta=float(beta))
    return cfg


def _finite(value: float) -> float | None:
    """JSON has no infinity: a failed candidate's J is recorded as null."""
    return value if math.isfinite(value) else None


def _with_margin(config: dict, controller: str, factor: float) -> dict:
    """The adaptive rates (a fixed-gain PID: its gains) times ``factor``."""
    cfg = copy.deepcopy(config)
    block = cfg["controllers"][controller]
    if block["type"] == "pid":
        block.update({k: block[k] * factor for k in ("kp", "ki", "kd")})
    else:
        cfg["controllers"]["common"]["adaptation_rate_scale"] *= factor
    return cfg


def _j_of(args) -> float:
    """J of one candidate; with ``margin``, infinite unless it survives the rate margin
    too (checked only for a candidate whose J is finite and below ``stop_above``: one
    that can win)."""
    config, controller, stop_above, margin = args
    j = evaluate(config, controller, stop_above)[0]
    if margin and math.isfinite(j) and j < stop_above:
        margin = config["tuning"]["rate_margin"]
        if not math.isfinite(evaluate(_with_margin(config, controller, margin), controller)[0]):
            return math.inf
    return j


#: Factors at which the chosen gains' margin is measured (rates, or the PID's gains).
MARGIN_FACTORS = (1.5, 2.0, 3.0, 5.0)


def _measured_margins(search, chosen: dict, progress) -> dict:
    """For each chosen controller (name -> its config), the largest of
    :data:`MARGIN_FACTORS` (1 if none) at which it still survives the robustness set with
    its rates (PID: gains) times the factor, the smaller ones included; one round of the
    search per factor, every controller still surviving in it."""
    survived, alive = {c: 1.0 for c in chosen}, list(chosen)
    for k, factor in enumerate(MARGIN_FACTORS):
        js = search.map(_j_of, [(_with_margin(chosen[c], c, factor), c, math.inf, False)
                                for c in alive])
        alive = [c for c, j in zip(alive, js) if math.isfinite(j)]
        survived |= {c: factor for c in alive}
        progress("measured margins, factors", k + 1, len(MARGIN_FACTORS),
                 ", ".join(f"{c} x{m:g}" for c, m in survived.items()))
        if not alive:
            break
    return survived


def _details(args) -> list[dict]:
    """Each robustness member's result for one (config, controller)."""
    config, controller = args
    return [{"member": r.name, "rms_mm": _finite(r.rms_mm), "failure": r.failure,
             "window_max_mm": r.window_max_mm} for r in evaluate(config, controller)[1]]


def _stage1(config, search, smrac, progress, max_passes) -> dict:
    """Stage 1: the coordinate search of the common gains on SMRAC."""
    def evaluate_common(points, incumbent_j):
        jobs = [(_with_common(config, p), smrac, incumbent_j, True) for p in points]
        return search.map(_j_of, jobs)

    start = time.perf_counter()
    best, best_j, history, passes, converged = coordinate_search(
        evaluate_common, START, COORDINATES, max_passes=max_passes,
        report=lambda n, k, total, j, point: progress(
            f"stage 1 pass {n}, coordinate", k, total, f"best J {j:.4g} mm; at {_named(point)}"))
    return {
        "common": _named(best),
        "common_J_smrac": best_j, "stage1_passes": passes, "stage1_stopped_by_rule": converged,
        "stage1_wall_time_s": time.perf_counter() - start,
        # a J at or above the incumbent's is a lower bound (objective.evaluate stopped early)
        "stage1_history": [(_named(p), _finite(j)) for p, j in history],
    }


def _named(point: dict) -> dict:
    """A stage-1 point with "group.gain" keys (JSON)."""
    return {f"{g}.{n}": v for (g, n), v in point.items()}


def _keyed(named: dict) -> dict:
    return {tuple(k.split(".")): v for k, v in named.items()}


def _stage2(tuned, search, dascs, progress) -> dict:
    start = time.perf_counter()
    grid = [(a, b) for a in ALPHA_GRID for b in BETA_GRID]
    jobs = [(_with_alpha_beta(tuned, dascs, a, b), dascs, math.inf, False) for a, b in grid]
    done = []

    def report(k, j):
        done.append(j)
        progress("stage 2 grid", k + 1, len(grid), f"best J {min(done):.4g} mm")

    grid_j = np.reshape(search.map(_j_of, jobs, on_result=report),
                        (len(ALPHA_GRID), len(BETA_GRID)))
    chosen = interior_best(grid_j)
    return {"alpha": None if chosen is None else ALPHA_GRID[chosen[0]],
            "beta": None if chosen is None else BETA_GRID[chosen[1]],
            "dascs_J": None if chosen is None else float(grid_j[chosen]),
            "stage2_wall_time_s": time.perf_counter() - start,
            "stage2_grid": {"alpha": list(ALPHA_GRID), "beta": list(BETA_GRID),
                            "J": [[_finite(v) for v in row] for row in grid_j.tolist()]}}


def _stage3(config, search, pid, progress, max_passes) -> dict:
    """The fixed-gain PID by the same objective: a coordinate search on kp, ki, kd."""
    def evaluate_pid(points, incumbent_j):
        jobs = [(_with_pid(config, pid, p), pid, incumbent_j, True) for p in points]
        return search.map(_j_of, jobs)

    start = time.perf_counter()
    best, best_j, history, passes, converged = coordinate_search(
        evaluate_pid, PID_START, tuple(PID_START), candidates=_pid_candidates,
        max_passes=max_passes,
        report=lambda n, k, total, j, point: progress(f"stage 3 (PID) pass {n}, gain", k,
                                                      total, f"best J {j:.4g} mm; at {point}"))
    return {"pid": best, "pid_J": best_j, "stage3_passes": passes,
            "stage3_stopped_by_rule": converged, "stage3_wall_time_s": time.perf_counter() - start,
            "stage3_history": [(p, _finite(j)) for p, j in history]}


def _pid_candidates(point: dict, gain: str) -> list[dict]:
    return [{**point, gain: point[gain] * m} for m in MULTIPLIERS]


def _with_pid(config: dict, pid: str, gains: dict) -> dict:
    cfg = copy.deepcopy(config)
    cfg["controllers"][pid].update({k: float(v) for k, v in gains.items()})
    return cfg


def tune(config: dict, smrac: str = "SMRAC", dascs: str = "DASCS", pid: str | None = "PID",
         workers: int = 2, checkpoint=None, executor: str = "local",
         max_passes: int = MAX_PASSES) -> dict:
    """Run the three stages; return the chosen gains, every evaluated candidate and the
    robustness set's results for the chosen gains.

    ``checkpoint``: a file of finished evaluations
    (:class:`~dascs_repro.search.harness.Checkpoint`); a tuning rerun with it replays them
    and continues where it stopped. ``executor``, ``workers``: where the candidates run
    (:func:`~dascs_repro.search.executors.open_executor`; the record does not depend on
    them). ``max_passes``: the budget of stages 1 and 3 (:data:`MAX_PASSES`; fewer for a
    quick look, which the record's ``stage1_stopped_by_rule`` then shows). The chosen
    gains' member results and measured margins run through the same search. A stage 2
    without an interior stable point leaves
    ``alpha``, ``beta`` None and says so in the record: that is a result, not a crash.
    """
    progress, wall = Progress(), time.perf_counter()
    with open_executor(executor, workers) as pool:
        search = Search(pool, Checkpoint(checkpoint))
        result = _stage1(config, search, smrac, progress, max_passes)
        tuned = _with_common(config, _keyed(result["common"]))
        result |= _stage2(tuned, search, dascs, progress)
        if pid is not None:
            result |= _stage3(config, search, pid, progress, max_passes)
        final = tuned if result["alpha"] is None else _with_alpha_beta(
            tuned, dascs, result["alpha"], result["beta"])
        chosen = {smrac: final}
        if result["alpha"] is not None:
            chosen[dascs] = final
        if pid is not None:
            chosen[pid] = _with_pid(final, pid, result["pid"])
        # the chosen gains' own runs, through the search too (parallel, checkpointed)
        members = dict(zip(chosen, search.map(_details, [(cfg, c) for c, cfg in chosen.items()])))
        margins = _measured_margins(search, chosen, progress)
    return {"objective": ("worst over tuning.robustness of the mean over legs of RMS(q_e) "
                          "[mm]; a failed or growing run, or one that fails with its rates "
                          "(PID: gains) times tuning.rate_margin, is J = inf"),
            "robustness": config["tuning"],
            "start": _named(START), "pid_start": PID_START,
            **result, "members": members, "measured_margin": margins,
            "wall_time_s": time.perf_counter() - wall}


def write_tuning(result: dict, path) -> None:
    """Write the tuning record as JSON (sorted keys, reproducible bytes but wall times)."""
    with open(path, "w") as fh:
        json.dump(result, fh, indent=2, sort_keys=True, default=str)
        fh.write("\n")
