"""The studies' overview, generated: ``results/studies/summary.md`` (rule
``studies_summary``, part of ``studies``), one line per study, read from each study's
``points.csv`` and ``claims.csv``, and the fingerprint of the study plans it was made
from. Each study's own page is :mod:`dascs_repro.studies.summary`'s; the README and
``docs/`` quote this one (:mod:`dascs_repro.pipeline.quotes`).
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping

import numpy as np
import pandas as pd

from dascs_repro.atomic import atomic_output
from dascs_repro.pipeline.front_page import PAIR
from dascs_repro.text import markdown_table, value_range

__all__ = ["STUDIES_SUMMARY", "build_studies_summary", "write_studies_summary"]

#: The generated file the README and docs/ quote.
STUDIES_SUMMARY = "results/studies/summary.md"


def build_studies_summary(points: Mapping[str, pd.DataFrame], claims: Mapping[str, pd.DataFrame],
                          descriptions: Mapping[str, str], fingerprint: str) -> str:
    """``results/studies/summary.md`` from each study's ``points.csv`` and
    ``claims.csv`` (config order) and the fingerprint of the plans they were run from."""
    lines = [f"Numbers of `make studies` (rule `studies_summary`, from "
             f"`results/studies/*/points.csv` and `claims.csv`; study plans {fingerprint}). "
             f"Ratios are {PAIR[0]} / {PAIR[1]} per point where both ran (above 1: {PAIR[1]} "
             "better); ATE is the mean over the legs of mean \\|q_e\\|, MTE the max of max \\|q_e\\|.",
             ""]
    rows = []
    for study, frame in points.items():
        ate, mte = _ratio_by_point(frame, "ate_mm"), _ratio_by_point(frame, "mte_mm")
        failed = ", ".join(f"{c} {int((g['status'] == 'failed').sum())}"
                           for c, g in frame.groupby("controller", sort=False)
                           if (g["status"] == "failed").any()) or "none"
        rows.append([f"`{study}`: {descriptions.get(study, '')}", _varied(frame),
                     str(frame["point"].nunique()), f"at {int((ate > 1).sum())} of {len(ate)}",
                     value_range(ate), value_range(mte), failed])
    lines += markdown_table(["study", "varied", "points", "DASCS has the lower ATE",
                             "ATE ratio", "MTE ratio", "failed points"], rows,
                            [None, None, "right", None, None, None, None])
    lines += ["", "Share of the points where each claim holds here (of the points where it "
              "could be tested):", ""]
    studies = list(claims)
    keys = list(dict.fromkeys((r["claim"], _rule(r["settling_rule"]))
                              for frame in claims.values() for _, r in frame.iterrows()))
    rows = []
    for claim, rule in keys:
        cells = []
        for frame in claims.values():
            match = frame[(frame["claim"] == claim) & (frame["settling_rule"].map(_rule) == rule)]
            share = float(match["share_holds"].iloc[0]) if len(match) else math.nan
            cells.append("–" if not math.isfinite(share) else f"{share:.0%}")
        rows.append([f"`{claim}`", rule or "–", *cells])
    lines += markdown_table(["claim", "settling rule", *(f"`{s}`" for s in studies)], rows,
                            [None, None, *["right"] * len(studies)])
    return "\n".join(lines) + "\n"


def write_studies_summary(points_paths: Mapping[str, str | os.PathLike],
                          claims_paths: Mapping[str, str | os.PathLike],
                          descriptions: Mapping[str, str], fingerprint: str,
                          out: str | os.PathLike) -> None:
    """Read each study's files, :func:`build_studies_summary`, write ``out`` atomically."""
    points = {s: pd.read_csv(p, keep_default_na=True) for s, p in points_paths.items()}
    claims = {s: pd.read_csv(p) for s, p in claims_paths.items()}
    with atomic_output(out) as tmp:
        tmp.write_text(build_studies_summary(points, claims, descriptions, fingerprint),
                       encoding="utf-8")


def _ratio_by_point(points: pd.DataFrame, column: str) -> pd.Series:
    ok = points[points["status"] == "ok"]
    by = ok.pivot(index="point", columns="controller", values=column)
    if not set(PAIR) <= set(by.columns):
        return pd.Series(dtype=float)
    ratio = by[PAIR[0]] / by[PAIR[1]]
    return ratio[np.isfinite(ratio)]


def _varied(points: pd.DataFrame) -> str:
    keys = [c[len("param:"):] for c in points.columns if c.startswith("param:")]
    return ", ".join(f"`{k}`" for k in keys)


def _rule(value) -> str:
    return "" if value is None or (isinstance(value, float) and math.isnan(value)) else str(value)
