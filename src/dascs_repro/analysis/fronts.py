"""The fair comparison's fronts (issue 24), from its table
(:mod:`dascs_repro.search.comparison`): per family, the robust candidates no other robust
candidate of the family beats in both ATE and delay margin (a Pareto front), and each
family's least ATE among robust candidates with at least a given delay margin."""

from __future__ import annotations

import pandas as pd

__all__ = ["front", "matched"]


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
