"""How far the calibrated point lies from divergence (docs/calibration.md).

The calibration's scans move each value by 25 % and more; this check looks closer. It
runs the scenario ``paper_calibrated``
(:data:`dascs_repro.search.calibration_space.RESULT`) for
:data:`LONG_FACTOR` times its duration, and with each value of :data:`PERTURBED` changed
alone by the factors of :data:`PERTURBATIONS` (0.1 %), for the controllers it acts on. A
run that fails is a result here, recorded with the solver's message and time.

:func:`stable_fit` asks the next question: which of the calibration's evaluated points,
best residual first, is the first to pass the same check, and how close does it come to
the paper? A held-out fit's stages score different cells, so its points are ranked by
one objective, R over every fitted cell (:func:`ranking`), never by the held-out ones.
"""

from __future__ import annotations

import copy
import json
import sys

import pandas as pd

from dascs_repro.atomic import atomic_output
from dascs_repro.config.resolve import run_config
from dascs_repro.outputs.table2 import within_goal
from dascs_repro.search.calibration import cells_residual, cells_score
from dascs_repro.search.calibration_space import (
    CONTROLLERS,
    RESULT,
    calibrated_scenario,
    variant_values,
)
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Progress, Search
from dascs_repro.search.objective import judged_run

__all__ = ["LONG_FACTOR", "PERTURBATIONS", "PERTURBED", "margin_cases", "margin_check",
           "ranking", "stable_fit", "write_margin"]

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
    """One case: its status, the simulation's failure, and max |q_e| per :data:`WINDOW`."""
    config, scenario, controller = args
    run = judged_run(run_config(config, scenario, controller), WINDOW)
    if not run.ok:
        return {"status": "failed", "failure": run.failure, "window_max_mm": None}
    return {"status": "ok", "failure": "",
            "window_max_mm": [round(w, 4) for w in run.window_max_mm]}


def margin_check(config: dict, scenario: str = RESULT, workers: int = 2,
                 stream=sys.stderr, executor: str = "local") -> list[dict]:
    """Run :func:`margin_cases` in parallel; one result per case: controller, change,
    status (ok / failed), the failure message, and max |q_e| (mm) per WINDOW s."""
    cases = margin_cases(config, scenario)
    progress, results = Progress(stream), []

    def report(k, outcome):
        case = cases[k]
        results.append({"controller": case["controller"], "change": case["change"], **outcome})
        progress("margin check runs", k + 1, len(cases),
                 f"{case['controller']}, {case['change']}: {outcome['status']}")

    with open_executor(executor, workers) as pool:
        Search(pool).map(_run, [(c["config"], scenario, c["controller"]) for c in cases],
                         on_result=report)
    return results


def _passes(args) -> str:
    """The empty string if every margin case of ``config`` runs, else its first failure."""
    config, scenario = args
    for case in margin_cases(config, scenario):
        outcome = _run((case["config"], scenario, case["controller"]))
        if outcome["status"] == "failed":
            return f"{case['controller']}, {case['change']}: {outcome['failure']}"
    return ""


def ranking(record: dict):
    """What :func:`stable_fit` ranks a calibration record's evaluated points by: a text
    naming it, and a function of a history entry.

    A fit on all 60 values: each entry's residual. A held-out fit (the record has a
    ``split``): each stage's entries hold R over that stage's cells only, so every entry
    is ranked by R over the union of the stages' cells (from its ratios, which the history
    keeps to 6 digits), never by the held-out ones.
    """
    if "split" not in record:
        return "R over the 60 Table 2 values", lambda h: h["residual"]
    cells = list(dict.fromkeys(tuple(c) for stage in record["split"]["stages"]
                               for c in stage["cells"]))
    return (f"R over the {len(cells)} fitted values of the held-out fit "
            f"{record['fit_on']!r}, none held out",
            lambda h: cells_residual(pd.DataFrame(h["ratios"]), cells))


def stable_fit(config: dict, record: dict, candidates: int = 30, workers: int = 2,
               stream=sys.stderr, executor: str = "local") -> dict:
    """The best point of the calibration ``record``'s history that passes the margin
    check: its evaluated points that ran, best first by one objective (:func:`ranking`),
    ``candidates`` at most, each checked (in parallel, ``workers`` at a time) until one
    passes. Returns what they were ranked by, every candidate's residual by it and first
    failure, and the first that passed (its point, that residual, the ratios ours / paper
    and how many of them meet the goal; for a held-out fit also R and the count over the
    held-out values, ``held_out``), or None."""
    ranked_by, rank = ranking(record)
    ran = sorted(({**h, "residual": rank(h)} for h in record["history"]
                  if h["ratios"] is not None), key=lambda h: h["residual"])
    seen, queue = set(), []
    for entry in ran:
        key = json.dumps(entry["point"], sort_keys=True)
        if key not in seen:
            seen.add(key)
            queue.append(entry)
    queue = queue[:candidates]
    checked, winner, progress = [], None, Progress(stream)
    with open_executor(executor, workers) as pool:
        search = Search(pool)
        for k in range(0, len(queue), workers):
            chunk = queue[k:k + workers]
            jobs = [({**config, "scenarios": {**config["scenarios"], RESULT: calibrated_scenario(
                config, {"scenario_values": variant_values(config, e["point"])})}}, RESULT)
                for e in chunk]
            for entry, failure in zip(chunk, search.map(_passes, jobs)):
                checked.append({"residual": entry["residual"], "stage": entry["stage"],
                                "failure": failure})
                if not failure and winner is None:
                    winner = entry
            progress("stable fit, candidates checked (at most)", len(checked), len(queue),
                     f"best R {checked[0]['residual']:.4f}, first to pass: "
                     + ("none yet" if winner is None else f"{winner['residual']:.4f}"))
            if winner is not None:
                break
    result = {"ranked_by": ranked_by, "candidates": checked, "passed": None}
    if winner is not None:
        ratios = pd.DataFrame(winner["ratios"])
        result["passed"] = {"point": winner["point"], "residual": winner["residual"],
                            "ratios": winner["ratios"],
                            "within_goal": int(within_goal(ratios).to_numpy().sum())}
        if "split" in record:
            result["passed"]["held_out"] = cells_score(
                ratios, [tuple(c) for c in record["split"]["held_out"]])
    return result


def write_margin(results, path) -> None:
    """Write the check's results as JSON (atomically)."""
    with atomic_output(path) as tmp:
        tmp.write_text(json.dumps(results, indent=2) + "\n")
