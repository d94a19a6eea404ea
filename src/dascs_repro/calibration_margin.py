"""How far the calibrated point lies from divergence (README "Can the paper's numbers be
reproduced?").

The calibration's scans move each value by 25 % and more; this check looks closer. It
runs the scenario ``paper_calibrated`` (:data:`dascs_repro.calibration.RESULT`) for
:data:`LONG_FACTOR` times its duration, and with each value of :data:`PERTURBED` changed
alone by the factors of :data:`PERTURBATIONS` (0.1 %), for the controllers it acts on. A
run that fails is a result here, recorded with the solver's message and time.
"""

from __future__ import annotations

import copy
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor

from .atomic import atomic_output
from .calibration import CONTROLLERS, RESULT
from .robustness import window_maxima_mm
from .simulate import SimulationError, run_closed_loop, run_config

__all__ = ["LONG_FACTOR", "PERTURBATIONS", "PERTURBED", "margin_cases", "margin_check",
           "write_margin"]

#: The long runs last this many times the scenario's duration.
LONG_FACTOR = 3
#: Factors each value of PERTURBED is changed by, one at a time.
PERTURBATIONS = (0.999, 1.001)
#: Values changed (keys of the scenario's overrides) -> the controllers they act on.
PERTURBED = {"controllers.DASCS.beta": ("DASCS",),
             "controllers.common.initial_gains.k1": CONTROLLERS,
             "plant.actuator_time_constant": CONTROLLERS}
#: Window of the max |q_e| reported per run (s).
WINDOW = 2.0


def margin_cases(config: dict, scenario: str = RESULT) -> list[dict]:
    """The runs of the check: ``{"controller", "change", "config"}``, ``change`` a text
    ("duration x 3", "<key> x 1.001"), ``config`` the full config with the scenario changed."""
    cases = []
    for controller in CONTROLLERS:
        cfg = copy.deepcopy(config)
        cfg["scenarios"][scenario]["duration"] *= LONG_FACTOR
        cases.append({"controller": controller, "change": f"duration x {LONG_FACTOR}",
                      "config": cfg})
    for key, controllers in PERTURBED.items():
        for factor in PERTURBATIONS:
            for controller in controllers:
                cfg = copy.deepcopy(config)
                cfg["scenarios"][scenario]["overrides"][key] *= factor
                cases.append({"controller": controller, "change": f"{key} x {factor}",
                              "config": cfg})
    return cases


def _run(args) -> dict:
    config, scenario, controller = args
    try:
        series, _ = run_closed_loop(run_config(config, scenario, controller))
    except SimulationError as error:
        return {"status": "failed", "failure": str(error), "window_max_mm": None}
    return {"status": "ok", "failure": "",
            "window_max_mm": [round(w, 4) for w in window_maxima_mm(series, WINDOW)]}


def margin_check(config: dict, scenario: str = RESULT, workers: int = 2,
                 stream=sys.stderr) -> list[dict]:
    """Run :func:`margin_cases` in parallel; one result per case: controller, change,
    status (ok / failed), the failure message, and max |q_e| (mm) per WINDOW s."""
    cases = margin_cases(config, scenario)
    start, results = time.perf_counter(), []
    with ProcessPoolExecutor(max_workers=workers) as pool:
        jobs = [(c["config"], scenario, c["controller"]) for c in cases]
        for case, outcome in zip(cases, pool.map(_run, jobs)):
            results.append({"controller": case["controller"], "change": case["change"],
                            **outcome})
            elapsed = time.perf_counter() - start
            stream.write(f"[{elapsed / 60:4.1f} min] {len(results)} of {len(cases)} runs "
                         f"({case['controller']}, {case['change']}: {outcome['status']}), "
                         f"~{elapsed / len(results) * (len(cases) - len(results)) / 60:.1f}"
                         " min left\n")
            stream.flush()
    return results


def write_margin(results: list[dict], path) -> None:
    """Write the check's results as JSON (atomically)."""
    with atomic_output(path) as tmp:
        tmp.write_text(json.dumps(results, indent=2) + "\n")
