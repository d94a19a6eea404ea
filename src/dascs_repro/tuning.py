"""The documented, reproducible procedure that chose the controller gains.

The paper gives no gain. We choose them with one robust objective, applied identically
to both controllers and never by comparing one against the other: J is the worst, over
the robustness set of config ``tuning`` (the paper scenario, a start at rest, at rest
with twice the sample period, twice the sample period for 30 s, sensor noise for 30 s),
of the mean over the six legs of RMS(q_e) in mm; a failed or growing run makes J
infinite (:mod:`dascs_repro.robustness`).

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

The initial gains k0(0), k1(0) are not searched: they are a conventional servo design
(config comment); a search over them finds the stiffest loop the sampling tolerates,
where neither adaptation nor synchronization matters any more.

Candidates are evaluated in parallel processes; results are deterministic because every
candidate is an independent deterministic simulation and ties are broken by candidate
order.
"""

from __future__ import annotations

import copy
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from .controllers import GAIN_NAMES
from .robustness import evaluate

__all__ = ["COORDINATES", "MULTIPLIERS", "MIN_PASS_GAIN", "MAX_PASSES", "START",
           "ALPHA_GRID", "BETA_GRID", "coordinate_candidates", "coordinate_search",
           "interior_best", "tune", "write_tuning"]

#: Stage-1 coordinates: (group of ``controllers.common``, gain).
COORDINATES = tuple((group, gain) for group in ("integral_rates", "proportional_rates", "leakage")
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
#: integral rates of the previous tuning (nominal objective only) times 0.03, which is
#: where a start at rest stops diverging; no proportional rate, no leakage.
START = {
    **{("integral_rates", g): v for g, v in
       {"f": 3e5, "k0": 2.7e12, "k1": 9e7, "a": 3e4, "b": 2.7e6, "c": 3e4}.items()},
    **{("proportional_rates", g): 0.0 for g in GAIN_NAMES},
    **{("leakage", g): 0.0 for g in GAIN_NAMES},
}
ALPHA_GRID = (0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0)  # 1/s
BETA_GRID = (0.3, 1.0, 3.0, 10.0, 30.0, 100.0)  # m/s


def coordinate_candidates(point: dict, coordinate) -> list[dict]:
    """The points a pass tries on one coordinate of ``point`` (incumbent excluded)."""
    group, gain = coordinate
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
    passes, and whether the stop rule (not the budget) ended the search.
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
            report(n_pass, k + 1, len(coordinates), best_j)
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


def _j_of(args) -> float:
    config, controller, stop_above = args
    return evaluate(config, controller, stop_above)[0]


def _details(config: dict, controller: str) -> list[dict]:
    return [{"member": r.name, "rms_mm": _finite(r.rms_mm), "failure": r.failure,
             "window_max_mm": r.window_max_mm} for r in evaluate(config, controller)[1]]


class _Progress:
    """One line per finished unit of work: done/total, best so far, time left."""

    def __init__(self, stream=sys.stderr):
        self.stream, self.start = stream, time.perf_counter()

    def __call__(self, stage: str, done: int, total: int, best: float) -> None:
        elapsed = time.perf_counter() - self.start
        self.stream.write(f"[{elapsed / 60:5.1f} min] {stage}: {done}/{total}, best J "
                          f"{best:.4g} mm, ~{elapsed / max(done, 1) * (total - done) / 60:.1f} "
                          "min left in this stage\n")
        self.stream.flush()


def tune(config: dict, smrac: str = "SMRAC", dascs: str = "DASCS", workers: int = 2) -> dict:
    """Run both stages; return the chosen gains, every evaluated candidate and the
    robustness set's results for the chosen gains."""
    progress, wall = _Progress(), time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        def evaluate_common(points, incumbent_j):
            jobs = [(_with_common(config, p), smrac, incumbent_j) for p in points]
            return list(pool.map(_j_of, jobs))

        stage1_start = time.perf_counter()
        best, best_j, history, passes, converged = coordinate_search(
            evaluate_common, START, COORDINATES,
            report=lambda n, k, total, j: progress(f"stage 1 pass {n}, coordinate", k, total, j))
        stage1_time = time.perf_counter() - stage1_start
        tuned = _with_common(config, best)
        grid = [(a, b) for a in ALPHA_GRID for b in BETA_GRID]
        jobs = [(_with_alpha_beta(tuned, dascs, a, b), dascs, math.inf) for a, b in grid]
        grid_j = []
        for k, j in enumerate(pool.map(_j_of, jobs)):
            grid_j.append(j)
            progress("stage 2 grid", k + 1, len(grid), min(grid_j))
    grid_j = np.reshape(grid_j, (len(ALPHA_GRID), len(BETA_GRID)))
    chosen = interior_best(grid_j)
    if chosen is None:
        raise RuntimeError("stage 2: no grid point with all eight neighbours stable; widen "
                           "ALPHA_GRID x BETA_GRID or revisit stage 1")
    alpha, beta = ALPHA_GRID[chosen[0]], BETA_GRID[chosen[1]]
    final = _with_alpha_beta(tuned, dascs, alpha, beta)
    return {
        "objective": ("worst over tuning.robustness of the mean over legs of RMS(q_e) [mm]; "
                      "a failed or growing run is J = inf"),
        "robustness": config["tuning"],
        "start": {f"{g}.{n}": v for (g, n), v in START.items()},
        "common": {f"{g}.{n}": v for (g, n), v in best.items()},
        "common_J_smrac": best_j,
        "stage1_passes": passes,
        "stage1_stopped_by_rule": converged,
        "stage1_wall_time_s": stage1_time,
        # a J at or above the incumbent's is a lower bound (robustness.evaluate stopped early)
        "stage1_history": [({f"{g}.{n}": v for (g, n), v in p.items()}, _finite(j))
                           for p, j in history],
        "alpha": alpha, "beta": beta, "dascs_J": float(grid_j[chosen]),
        "stage2_grid": {"alpha": list(ALPHA_GRID), "beta": list(BETA_GRID),
                        "J": [[_finite(v) for v in row] for row in grid_j.tolist()]},
        "members": {smrac: _details(final, smrac), dascs: _details(final, dascs)},
        "wall_time_s": time.perf_counter() - wall,
    }


def write_tuning(result: dict, path) -> None:
    """Write the tuning record as JSON (sorted keys, reproducible bytes but wall times)."""
    with open(path, "w") as fh:
        json.dump(result, fh, indent=2, sort_keys=True, default=str)
        fh.write("\n")
