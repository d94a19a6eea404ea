"""Reading the calibration record (docs/calibration_record.json,
:mod:`dascs_repro.search.calibration`) as the audit quotes it.

The record is data, handed to the audit as it is; these helpers only read it: the
identifiability steps of each parameter (part 3 of the report, and evidence for the
unstated parameters of part 1), the outcomes of each value of a discrete choice, and the
best evaluation whose maxima come from the payload (issue 38).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from dascs_repro.analysis.metrics import LEGS
from dascs_repro.audit.records import format_number
from dascs_repro.outputs.table2 import within_goal

__all__ = ["scan_steps", "choice_outcomes", "failed_meaning", "payload_maxima_fit"]


def scan_steps(record: dict) -> dict[str, list[tuple[float, float | None]]]:
    """Parameter -> (factor, R or None if the run failed) of each identifiability step in
    the record's history (stages ``scan <parameter>``), in the order tried."""
    best, steps = record["best"], {}
    for entry in record["history"]:
        stage = entry["stage"].split()
        if stage[0] == "scan":
            name = stage[1]
            steps.setdefault(name, []).append(
                (entry["point"][name] / best[name],
                 None if entry["ratios"] is None else entry["residual"]))
    return steps


def choice_outcomes(record: dict, name: str) -> list[dict]:
    """For each value of the discrete choice ``name`` (record ``choices``), over every
    evaluation of the search (stages other than the scans): ``{value, evaluations,
    failed, best_residual}`` (``best_residual`` None when every one failed)."""
    outcomes = []
    for value in record.get("choices", {}).get(name, []):
        tried = [e for e in record["history"]
                 if not e["stage"].startswith("scan") and e["point"].get(name) == value]
        residuals = [e["residual"] for e in tried
                     if e["ratios"] is not None and math.isfinite(e["residual"])]
        outcomes.append({"value": value, "evaluations": len(tried),
                         "failed": len(tried) - len(residuals),
                         "best_residual": min(residuals) if residuals else None})
    return outcomes


def failed_meaning(record: dict) -> str:
    """What a failed evaluation of the record is, in words."""
    factor = record.get("stability_factor")
    longer = (f", or grew in its run {format_number(factor)} times as long" if factor
              else "")
    return f"a run diverged{longer}"


def payload_maxima_fit(record: dict, kinds=("qe",)) -> dict:
    """The record's evaluations whose every leg maximum of the row kinds ``kinds``
    (``"qe"``, ``"eps"``), of every controller, falls at the payload (history
    ``maxima``: :func:`dascs_repro.analysis.maxima_timing.phase_tally`), as the paper's
    text describes them (issue 38): ``{"evaluations": how many, "with_phases": how many
    evaluations record their phases, "best": the one of lowest R or None}``, ``best``
    being ``{stage, point, residual, within_goal}`` with R over all 60 values from its
    ratios (to their 6 decimals), whatever the stage fitted."""
    timed = [e for e in record["history"] if e.get("maxima") and e["ratios"] is not None]
    at_payload = [e for e in timed if all(
        phases.get(kind, {}) == {"payload": len(LEGS)} for phases in e["maxima"].values()
        for kind in kinds)]
    best = None
    for entry in at_payload:
        ratios = pd.DataFrame(entry["ratios"])
        residual = float(np.sqrt(np.mean(np.log(ratios.to_numpy(float)) ** 2)))
        if best is None or residual < best["residual"]:
            best = {"stage": entry["stage"], "point": entry["point"], "residual": residual,
                    "within_goal": int(within_goal(ratios).to_numpy().sum())}
    return {"evaluations": len(at_payload), "with_phases": len(timed), "best": best}
