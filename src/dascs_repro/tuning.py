"""The documented, reproducible procedure that chose the controller gains.

The paper gives no gain. We choose them with one objective applied identically to both
controllers and never by comparing one against the other:

    J = max over sample periods (T_s, 2 T_s) of
        [mean over the six legs of RMS(q_e) in mm over the whole scenario]
    (a run that fails counts as J = inf).

Taking the worse of T_s and 2 T_s demands a stability margin: gains that are only stable
at the nominal 1 ms sampling (the unbounded "high gain" optimum of the nominal J) are
rejected, as any real servo loop would reject them.

The initial feedback gains k0(0), k1(0) are not searched: they are a conventional servo
design (config comment), because a search over them only finds the stiffest loop the
sampling tolerates, and then neither adaptation nor synchronization matters any more.
Stage 1 -- the adaptation rates common to every controller -- is a coordinate search on
the logarithm of each rate, evaluated with SMRAC (which is DASCS at alpha = beta = 0,
so any advantage DASCS shows afterwards is not given to it by the common gains).
Stage 2 chooses DASCS's own alpha and beta on a grid, with the same J and the stage-1
common gains fixed. Candidates are evaluated in parallel processes; results are
deterministic because every candidate is an independent deterministic simulation and
ties are broken by candidate order.
"""

from __future__ import annotations

import copy
import itertools
import json
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from .config import validate_config
from .simulate import SimulationError, run_closed_loop, run_config

__all__ = ["objective", "coordinate_search", "tune", "COMMON_PARAMETERS", "MULTIPLIERS",
           "ALPHA_GRID", "BETA_GRID"]

#: Sample periods, as multiples of the scenario's, at which each candidate must perform.
ROBUSTNESS_SAMPLE_FACTORS = (1, 2)
#: Common gains searched in stage 1, as paths into ``controllers.common``.
COMMON_PARAMETERS = (
    ("integral_rates", "f"), ("integral_rates", "k0"), ("integral_rates", "k1"),
    ("integral_rates", "a"), ("integral_rates", "b"), ("integral_rates", "c"),
)
#: Factors tried on each coordinate per pass, besides the incumbent (factor 1).
MULTIPLIERS = (0.1, 0.3, 3.0, 10.0)
#: The search stops after a pass that improves nothing, or after MAX_PASSES passes.
MAX_PASSES = 6
#: Fixed starting point of stage 1 (so that rerunning the procedure reproduces the
#: config's values): f 1e5 N/s, k0 1e9, k1 1e7, a 1e4, b 1e3, c 1e3 (eq. 25 units).
START_RATES = {"f": 1e5, "k0": 1e9, "k1": 1e7, "a": 1e4, "b": 1e3, "c": 1e3}
ALPHA_GRID = (0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0)  # 1/s
BETA_GRID = (0.0, 1.0, 3.0, 10.0, 30.0, 100.0)  # m/s


def objective(series) -> float:
    """Mean over legs of RMS(q_e), mm, of one run."""
    qe = series[[f"qe{i}" for i in range(1, 7)]].to_numpy() * 1000.0
    return float(np.mean(np.sqrt(np.mean(qe**2, axis=0))))


def _evaluate(args) -> float:
    config, scenario, controller = args
    worst = 0.0
    for factor in ROBUSTNESS_SAMPLE_FACTORS:
        cfg = copy.deepcopy(config)
        cfg["scenarios"][scenario]["sample_period"] *= factor
        validate_config(cfg)  # e.g. the payload time must be a sample of the longer period
        try:
            series, _ = run_closed_loop(run_config(cfg, scenario, controller))
        except SimulationError:
            return float("inf")
        worst = max(worst, objective(series))
    return worst


def coordinate_search(evaluate_many, start: dict, parameters, multipliers, passes):
    """Minimize over one coordinate at a time, trying ``value * m`` for each multiplier.

    ``evaluate_many(list_of_points) -> list_of_J``; a point is a dict keyed by
    ``parameters``. At most ``passes`` passes; stops early after a pass that improved
    nothing. Returns the best point, its J and the full history (list of (point, J)).
    """
    best = dict(start)
    best_j = evaluate_many([best])[0]
    history = [(dict(best), best_j)]
    for _ in range(passes):
        j_before_pass = best_j
        for p in parameters:
            candidates = [{**best, p: best[p] * m} for m in multipliers if m != 1.0]
            js = evaluate_many(candidates)
            history += list(zip(candidates, js))
            k = int(np.argmin(js))
            if js[k] < best_j:
                best, best_j = candidates[k], js[k]
        if best_j >= j_before_pass:
            break
    return best, best_j, history


def _with_common(config, point):
    cfg = copy.deepcopy(config)
    for (group, name), value in point.items():
        cfg["controllers"]["common"][group][name] = float(value)
    return cfg


def tune(config: dict, scenario: str = "paper", smrac: str = "SMRAC", dascs: str = "DASCS",
         workers: int = 2) -> dict:
    """Run both stages; return the chosen gains and every evaluated candidate."""
    start = {p: START_RATES[p[1]] for p in COMMON_PARAMETERS}
    with ProcessPoolExecutor(max_workers=workers) as pool:
        def evaluate_common(points):
            jobs = [(_with_common(config, pt), scenario, smrac) for pt in points]
            return list(pool.map(_evaluate, jobs))

        best, best_j, history = coordinate_search(evaluate_common, start, COMMON_PARAMETERS,
                                                  MULTIPLIERS, MAX_PASSES)
        tuned = _with_common(config, best)
        grid = list(itertools.product(ALPHA_GRID, BETA_GRID))
        jobs = []
        for alpha, beta in grid:
            cfg = copy.deepcopy(tuned)
            cfg["controllers"][dascs].update(alpha=alpha, beta=beta)
            jobs.append((cfg, scenario, dascs))
        grid_j = list(pool.map(_evaluate, jobs))
    k = int(np.argmin(grid_j))
    return {
        "objective": "mean over legs of RMS(q_e) [mm], scenario " + scenario,
        "common": {f"{g}.{n}": v for (g, n), v in best.items()},
        "common_J_smrac": best_j,
        "alpha": grid[k][0], "beta": grid[k][1], "dascs_J": grid_j[k],
        "stage1_history": [({f"{g}.{n}": v for (g, n), v in pt.items()}, j) for pt, j in history],
        "stage2_grid": [{"alpha": a, "beta": b, "J": j} for (a, b), j in zip(grid, grid_j)],
    }


def write_tuning(result: dict, path) -> None:
    """Write the tuning record as JSON (sorted keys, reproducible bytes)."""
    with open(path, "w") as fh:
        json.dump(result, fh, indent=2, sort_keys=True)
        fh.write("\n")
