"""The fair comparison's fronts (issue 24), from its table
(:mod:`dascs_repro.search.comparison`): per family, the robust candidates no other robust
candidate of the family beats in both ATE and delay margin (a Pareto front), and each
family's least ATE among robust candidates with at least a given delay margin."""

from __future__ import annotations

import pandas as pd

__all__ = ["PAR_BAND", "VERDICT_MEASURES", "front", "matched", "best_at", "verdicts"]


def front(table: pd.DataFrame) -> pd.Series:
    """Per controller, the robust candidates with a delay margin that no other such
    candidate beats in both ATE (lower) and delay margin (higher, or equal with a lower
    ATE)."""
    on = pd.Series(False, index=table.index)
    ok = table[table["robust"] & table["delay_margin_s"].notna()]
    for _, family in ok.groupby("controller"):
        for i, row in family.iterrows():
            others = family.drop(index=i)
            beaten = ((others["ate_mm"] <= row["ate_mm"])
                      & (others["delay_margin_s"] >= row["delay_margin_s"])
                      & ((others["ate_mm"] < row["ate_mm"])
                         | (others["delay_margin_s"] > row["delay_margin_s"]))).any()
            on[i] = not beaten
    return on


def matched(table: pd.DataFrame, delay_margins) -> pd.DataFrame:
    """Each controller's least ATE (and that candidate's MTE, and its index) among robust
    candidates whose delay margin is at least each of ``delay_margins`` (s); NaN where
    none has it."""
    rows = []
    for controller, family in table[table["robust"]].groupby("controller", sort=False):
        row = {"controller": controller}
        for d in delay_margins:
            ok = family[family["delay_margin_s"] >= d]
            best = ok.loc[ok["ate_mm"].idxmin()] if len(ok) else None
            row[f"ate_mm@{d * 1e3:g}ms"] = None if best is None else best["ate_mm"]
            row[f"mte_mm@{d * 1e3:g}ms"] = None if best is None else best["mte_mm"]
            row[f"candidate@{d * 1e3:g}ms"] = None if best is None else int(best["candidate"])
        rows.append(row)
    return pd.DataFrame(rows)


#: Two bests within this fraction of each other are "on a par": the fronts are samples
#: of each family, and a closer call would flip with the next sample.
PAR_BAND = 0.10
#: What the verdicts compare: (name, measure column, what it is).
VERDICT_MEASURES = (("ATE", "ate_mm", "mean error"), ("MTE", "mte_mm", "maximum error"),
                    ("ATE after the payload", "ate_after_mm", "mean error after the payload"),
                    ("MTE after the payload", "mte_after_mm", "maximum error after the payload"))


def best_at(table: pd.DataFrame, families, column: str, delay_margin: float):
    """The least ``column`` over the robust candidates of ``families`` whose delay margin
    is at least ``delay_margin`` (s), and that candidate's family; ``(None, None)`` if
    none has it."""
    ok = table[table["robust"] & table["controller"].isin(list(families))
               & (table["delay_margin_s"] >= delay_margin)]
    if not len(ok):
        return None, None
    best = ok.loc[ok[column].idxmin()]
    return float(best[column]), best["controller"]


def verdicts(table: pd.DataFrame, delay_margins, first, other) -> pd.DataFrame:
    """Families ``first`` against families ``other``, at each delay margin and for each
    measure of :data:`VERDICT_MEASURES`: both sides' best, the ratio other / first (above
    1: ``first`` is better) and the verdict "better", "worse", "on a par" (within
    :data:`PAR_BAND`) or "untested" (a side has no robust candidate with that margin)."""
    rows = []
    for d in delay_margins:
        for name, column, _ in VERDICT_MEASURES:
            a, a_family = best_at(table, first, column, d)
            b, b_family = best_at(table, other, column, d)
            verdict = ("untested" if a is None or b is None else
                       "on a par" if abs(b / a - 1.0) <= PAR_BAND else
                       "better" if a < b else "worse")
            rows.append({"delay_margin_s": d, "measure": name, "first_best_mm": a,
                         "first_family": a_family, "other_best_mm": b, "other_family": b_family,
                         "ratio": None if verdict == "untested" else b / a, "verdict": verdict})
    return pd.DataFrame(rows)
