"""Reading the calibration record (docs/calibration_record.json,
:mod:`dascs_repro.search.calibration`) as the audit quotes it.

The record is data, handed to the audit as it is; these helpers only read it: the
identifiability steps of each parameter (part 3 of the report, and evidence for the
unstated parameters of part 1), the outcomes of each value of a discrete choice, the
best evaluation whose maxima come from the payload, and which of Table 2's values the
evaluations of several records reach (issue 38).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd

from dascs_repro.analysis.metrics import LEGS
from dascs_repro.audit.records import format_number
from dascs_repro.outputs.table2 import within_goal

__all__ = ["scan_steps", "choice_outcomes", "failed_meaning", "payload_maxima_fit",
           "best_point_maxima", "cell_reach"]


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
                 entry["residual"] if _ran(entry) else None))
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
                     if _ran(e) and math.isfinite(e["residual"])]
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
    timed = [e for e in record["history"] if e.get("maxima") and _ran(e)]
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


def cell_reach(records, paper: pd.DataFrame | None = None) -> dict:
    """Which of Table 2's values the evaluations that ran in ``records`` reach (issue 38
    item 7: which values no point of the model family reaches): ``{"evaluations": how
    many ran, "cells": one per value, column by column ({"column", "row", "within_goal":
    how many evaluations have it within the goal
    (:func:`~dascs_repro.outputs.table2.within_goal`), "closest": the ratio ours / paper
    nearest 1 in log, "best_residual": the least R over all 60 values of those that have
    it within the goal, or None}), "never": the cells of ``cells`` that none has}``.

    With ``paper`` (Table 2 as :func:`~dascs_repro.outputs.table2.read_paper_table2`
    reads it), a leg's row (q_e1 ... ε_6) also gets ``leg_share``: its value over the
    mean of the other five legs' of the same row kind and column, the paper's and ours
    (from each evaluation's ratio times the paper's value: least, median, largest), so
    that a value whose pattern over the legs no point reproduces says so."""
    ran = [e for record in records for e in record["history"] if _ran(e)]
    if not ran:
        raise ValueError("no evaluation of the records ran: nothing to read")
    first = pd.DataFrame(ran[0]["ratios"])
    frames = [pd.DataFrame(e["ratios"]).reindex(index=first.index, columns=first.columns)
              for e in ran]
    ratios = np.stack([f.to_numpy(float) for f in frames])
    inside = np.stack([within_goal(f).to_numpy() for f in frames])
    residuals = np.array([_residual(e) for e in ran])
    cells = []
    for j, column in enumerate(first.columns):
        for i, row in enumerate(first.index):
            reached = inside[:, i, j]
            nearest = ratios[np.argmin(np.abs(np.log(ratios[:, i, j]))), i, j]
            cells.append({"column": column, "row": row, "within_goal": int(reached.sum()),
                          "closest": float(nearest),
                          "best_residual": float(residuals[reached].min()) if reached.any()
                          else None})
            if paper is not None and _LEG_ROW.match(row):
                cells[-1]["leg_share"] = _leg_share(ratios, paper_values(paper, first),
                                                    list(first.index), i, j)
    return {"evaluations": len(ran), "cells": cells,
            "never": [c for c in cells if not c["within_goal"]]}


def _ran(entry: dict) -> bool:
    """Whether an evaluation of a record ran: its runs held (it has ratios) and, in a
    robust fit, every member of the robustness set held too (a point failing one keeps
    its ratios but counts as failed, R = 10)."""
    return entry["ratios"] is not None and not any((entry.get("robust") or {}).values())


#: A leg's row of Table 2: its kind (q_e, ε) and its leg.
_LEG_ROW = re.compile(r"(qe|eps)([1-6])$")


def paper_values(paper: pd.DataFrame, like: pd.DataFrame) -> np.ndarray:
    """The paper's Table 2 values as floats, in the rows and columns of ``like``."""
    return paper.set_index("quantity").loc[like.index, like.columns].astype(float).to_numpy()


def _leg_share(ratios: np.ndarray, paper: np.ndarray, rows: list[str], i: int,
               j: int) -> dict:
    """Row ``i`` (of ``rows``)'s value over the mean of the other legs' rows of its kind,
    in column ``j``: the paper's, and ours over the evaluations (``ratios``: evaluation,
    row, column)."""
    ours = ratios * paper
    kind = _LEG_ROW.match(rows[i]).group(1)
    others = [k for k, row in enumerate(rows) if _LEG_ROW.match(row)
              and _LEG_ROW.match(row).group(1) == kind and k != i]
    share = ours[:, i, j] / ours[:, others, j].mean(axis=1)
    return {"paper": float(paper[i, j] / paper[others, j].mean()),
            "ours_least": float(share.min()), "ours_median": float(np.median(share)),
            "ours_largest": float(share.max())}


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
