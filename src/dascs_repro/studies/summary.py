"""What a study found: one row per point x controller, the share of points where each
claim of Section 4.2 holds, and a summary in words.

Inputs are the runs of a :class:`~dascs_repro.studies.plan.StudyPlan`: each run's metadata
(``status``, ``failure``, ``run_config``) and metrics table. Outputs follow docs/data-contracts.md's
contract for ``results/studies/{study}/points.csv``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from dascs_repro.audit.claims.conditions import settling_rules
from dascs_repro.audit.claims.evaluation import evaluate_claims
from dascs_repro.audit.paper_data import PaperData
from dascs_repro.audit.records import VERDICTS
from dascs_repro.studies.plan import StudyPlan
from dascs_repro.text import markdown_table

__all__ = ["POINT_COLUMNS", "RATIO", "param_column", "point_table", "ate_ratios", "claim_shares",
           "summary_markdown"]

#: Columns of points.csv after ``point`` and the ``param:<key>`` columns.
POINT_COLUMNS = ("controller", "status", "failure", "series", "ate_mm", "mte_mm", "ase", "mse",
                 "settled", "settled_abs")
_QE = [f"qe{i}" for i in range(1, 7)]
_EPS = [f"eps{i}" for i in range(1, 7)]
#: The pair whose ratio the summary and the heat maps report.
RATIO = ("SMRAC", "DASCS")


def param_column(key: str) -> str:
    return f"param:{key}"


def point_table(plan: StudyPlan, meta: Mapping, metrics: Mapping) -> pd.DataFrame:
    """points.csv: one row per point x controller, failed points included.

    Parameters
    ----------
    meta, metrics : mapping of (scenario, controller) to dict / DataFrame
        Each run's metadata and metrics table (``results/sim``, ``results/metrics``).

    Notes
    -----
    ``ate_mm`` is the mean over the legs of mean |q_e|, ``mte_mm`` the max over the legs
    of max |q_e| (mm); ``ase``, ``mse`` the same for |eps| (x1000); ``settled``: every leg's
    q_e settled after the payload under the configured rule, ``settled_abs`` under the
    absolute band (False without a payload). A failed run has status ``failed``, its
    error in ``failure``, no series and NaN numbers.
    """
    rows = []
    for index, values in enumerate(plan.values):
        for controller in plan.controllers:
            scenario = plan.runs[(index, controller)]
            run_meta, table = meta[(scenario, controller)], metrics[(scenario, controller)]
            ok = run_meta.get("status", "ok") == "ok"
            table = table.set_index("quantity")
            row = {"point": plan.point_name(index),
                   **{param_column(k): _cell(values.get(k)) for k in plan.keys},
                   "controller": controller, "status": "ok" if ok else "failed",
                   "failure": "" if ok else run_meta.get("failure", ""),
                   "series": f"results/sim/{scenario}/{controller}.csv.gz" if ok else "",
                   "ate_mm": table.loc[_QE, "mean_abs"].mean(),
                   "mte_mm": table.loc[_QE, "max_abs"].max(),
                   "ase": table.loc[_EPS, "mean_abs"].mean(),
                   "mse": table.loc[_EPS, "max_abs"].max(),
                   "settled": ok and bool(table.loc[_QE, "settled"].all()),
                   "settled_abs": ok and bool(table.loc[_QE, "settled_abs"].all())}
            rows.append(row)
    columns = ["point", *(param_column(k) for k in plan.keys), *POINT_COLUMNS]
    return pd.DataFrame(rows, columns=columns)


def _cell(value):
    """A parameter value as one CSV cell (a list, e.g. an inertia, as its text)."""
    return str(value) if isinstance(value, (list, dict)) else value


def claim_shares(plan: StudyPlan, paper: PaperData, meta: Mapping, metrics: Mapping,
                 metrics_settings: Mapping) -> pd.DataFrame:
    """For each claim (and settling rule), at how many points it holds, fails, or cannot
    be tested, and the share of tested points where it holds."""
    runs, conditions = {}, {}
    for index in range(len(plan.values)):
        name = plan.point_name(index)
        scenarios = {c: plan.runs[(index, c)] for c in plan.controllers}
        runs[name] = {c: metrics[(s, c)] for c, s in scenarios.items()}
        conditions[name] = {"scenario": name, "controllers": {
            c: {k: meta[(s, c)]["run_config"][k] for k in ("common_gains", "controller_config")}
            for c, s in scenarios.items()}}
    claims, _ = evaluate_claims(paper, runs, conditions, settling_rules(metrics_settings))
    rows = []
    for claim in claims:
        by_rule = {}
        for verdict in claim.verdicts:
            by_rule.setdefault(verdict.settling_rule, []).append(verdict.verdict)
        for rule, verdicts in by_rule.items():
            holds, fails = verdicts.count(VERDICTS[0]), verdicts.count(VERDICTS[1])
            rows.append({"claim": claim.id, "statement": claim.statement,
                         "settling_rule": rule or "", "holds": holds, "fails": fails,
                         "untested": verdicts.count(VERDICTS[2]),
                         "share_holds": holds / (holds + fails) if holds + fails else math.nan})
    return pd.DataFrame(rows)


def summary_markdown(plan: StudyPlan, description: str, points: pd.DataFrame,
                     claims: pd.DataFrame) -> str:
    """The study's summary: what it varies, where DASCS wins and by how much, where a
    controller fails, and the claims table."""
    lines = [f"# Study `{plan.name}`", "", description, "",
             f"{len(plan.values)} points x {len(plan.controllers)} controllers "
             f"({', '.join(plan.controllers)}); varied: "
             + ", ".join(f"`{k}` (base {plan.base_values[k]!r})" for k in plan.keys), ""]
    lines += _headline(points) + [""]
    failed = points[points["status"] == "failed"]
    if len(failed):
        lines += ["## Failed runs", "", *markdown_table(
            ["point", "controller", "parameters", "failure"],
            ([str(r["point"]), str(r["controller"]), _params_text(r, plan),
              str(r["failure"])[-160:]] for _, r in failed.iterrows())), ""]
    lines += ["## Per point", "", _points_markdown(points, plan), "",
              "## Claims of Section 4.2 over the points", ""]
    lines += markdown_table(
        ["claim", "settling rule", "holds", "fails", "cannot be tested", "share holds"],
        ([str(c["claim"]), str(c["settling_rule"] or "–"), str(c["holds"]), str(c["fails"]),
          str(c["untested"]), "–" if math.isnan(c["share_holds"]) else f"{c['share_holds']:.0%}"]
         for _, c in claims.iterrows()),
        [None, None, "right", "right", "right", "right"])
    return "\n".join(lines) + "\n"


def ate_ratios(points: pd.DataFrame) -> pd.Series:
    """SMRAC/DASCS ratio of ate_mm per point (NaN where either failed)."""
    by = points.pivot(index="point", columns="controller", values="ate_mm")
    if not set(RATIO) <= set(by.columns):
        return pd.Series(dtype=float)
    return by[RATIO[0]] / by[RATIO[1]]


def _headline(points: pd.DataFrame) -> list[str]:
    ratio = ate_ratios(points)
    lines = ["## Headline", ""]
    if len(ratio):
        finite = ratio[np.isfinite(ratio)]
        wins = int((finite > 1).sum())
        lines.append(f"* DASCS has the lower mean tracking error (ATE) at {wins} of "
                     f"{len(finite)} points where both ran; SMRAC/DASCS ATE ratio "
                     + (f"{finite.min():.3g}-{finite.max():.3g} (median {finite.median():.3g})."
                        if len(finite) else "undefined."))
    for controller, group in points.groupby("controller", sort=False):
        n_failed = int((group["status"] == "failed").sum())
        ok = group[group["status"] == "ok"]
        text = (f"ATE {ok['ate_mm'].min():.3g}-{ok['ate_mm'].max():.3g} mm" if len(ok)
                else "no run finished")
        lines.append(f"* {controller}: {text}; {n_failed} of {len(group)} points failed.")
    return lines


def _params_text(row, plan: StudyPlan) -> str:
    return ", ".join(f"{k} = {row[param_column(k)]}" for k in plan.keys)


def _points_markdown(points: pd.DataFrame, plan: StudyPlan) -> str:
    header = ["point", *plan.keys, "controller", "status", "ATE (mm)", "MTE (mm)", "ASE",
              "MSE", "settled"]
    rows = []
    for _, r in points.iterrows():
        numbers = [("–" if not np.isfinite(r[c]) else f"{r[c]:.4g}")
                   for c in ("ate_mm", "mte_mm", "ase", "mse")]
        rows.append([r["point"], *(str(r[param_column(k)]) for k in plan.keys),
                     r["controller"], r["status"], *numbers, str(r["settled"])])
    return "\n".join(markdown_table(header, rows))
