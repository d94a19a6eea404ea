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

__all__ = ["scan_steps", "choice_outcomes", "failed_meaning", "payload_maxima_fit",
           "best_point_maxima"]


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
    evaluations record their phases, "best": the one of lowest R or None, "closest": the
    evaluation with the most of those maxima at the payload, the lowest R among equals,
    or None}``. ``best`` is ``{stage, point, residual, within_goal}`` with R over all 60
    values from its ratios (to their 6 decimals), whatever the stage fitted; ``closest``
    adds ``at_payload`` and ``maxima`` (how many of the ``kinds`` maxima there are)."""
    timed = [e for e in record["history"] if e.get("maxima") and e["ratios"] is not None]
    scored = [(e, _at_payload(e, kinds), _residual(e)) for e in timed]
    everyone = [item for item in scored if item[1] == _maxima_count(item[0], kinds)]
    best = min(everyone, key=lambda item: item[2], default=None)
    closest = min(scored, key=lambda item: (-item[1], item[2]), default=None)
    return {"evaluations": len(everyone), "with_phases": len(timed),
            "best": best and _summary(best[0], best[2]),
            "closest": closest and {**_summary(closest[0], closest[2]),
                                    "at_payload": closest[1],
                                    "maxima": _maxima_count(closest[0], kinds)}}


def best_point_maxima(record: dict) -> dict | None:
    """Where the leg maxima of the record's best point fall (its evaluation's history
    ``maxima``), or None if that evaluation did not record them."""
    entry = next((e for e in record["history"] if e["point"] == record["best"]), None)
    return entry and entry.get("maxima")


def _at_payload(entry: dict, kinds) -> int:
    """How many leg maxima of the row kinds ``kinds`` of ``entry`` fall at the payload,
    over its controllers."""
    return sum(phases.get(kind, {}).get("payload", 0) for phases in entry["maxima"].values()
               for kind in kinds)


def _maxima_count(entry: dict, kinds) -> int:
    """How many leg maxima of the row kinds ``kinds`` ``entry`` has: six per kind and
    controller."""
    return len(LEGS) * len(kinds) * len(entry["maxima"])


def _residual(entry: dict) -> float:
    """R over all 60 values of an evaluation, from its ratios."""
    ratios = pd.DataFrame(entry["ratios"]).to_numpy(float)
    return float(np.sqrt(np.mean(np.log(ratios) ** 2)))


def _summary(entry: dict, residual: float) -> dict:
    return {"stage": entry["stage"], "point": entry["point"], "residual": residual,
            "within_goal": int(within_goal(pd.DataFrame(entry["ratios"])).to_numpy().sum())}
