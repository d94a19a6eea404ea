"""The fair comparison's fronts (issue 24), from its table
(:mod:`dascs_repro.search.comparison`): per family, the robust candidates no other robust
candidate of the family beats in both ATE and delay margin (a Pareto front), and each
family's least ATE among robust candidates with at least a given delay margin and gain
margin (a gain margin of 1 asks nothing: every robust candidate survives its nominal
drive). Each takes another measure too (``measure``: MTE, issue 37 item 4)."""

from __future__ import annotations

import pandas as pd

__all__ = ["PAR_BAND", "VERDICT_MEASURES", "front", "with_margins", "matched",
           "best_candidate", "best_at", "verdicts", "equal_margin_pick"]


def front(table: pd.DataFrame, measure: str = "ate_mm") -> pd.Series:
    """Per controller, the robust candidates with a delay margin that no other such
    candidate beats in both ``measure`` (lower; default ATE) and delay margin (higher, or
    equal with a lower ``measure``)."""
    on = pd.Series(False, index=table.index)
    ok = table[table["robust"] & table["delay_margin_s"].notna()]
    for _, family in ok.groupby("controller"):
        for i, row in family.iterrows():
            others = family.drop(index=i)
            beaten = ((others[measure] <= row[measure])
                      & (others["delay_margin_s"] >= row["delay_margin_s"])
                      & ((others[measure] < row[measure])
                         | (others["delay_margin_s"] > row["delay_margin_s"]))).any()
            on[i] = not beaten
    return on


def with_margins(table: pd.DataFrame, delay_margin: float, gain_margin: float) -> pd.DataFrame:
    """The robust candidates with at least both margins."""
    return table[table["robust"] & (table["delay_margin_s"] >= delay_margin)
                 & (table["gain_margin"] >= gain_margin)]


def matched(table: pd.DataFrame, delay_margins, gain_margin: float = 1.0,
            measure: str = "ate_mm") -> pd.DataFrame:
    """Each controller's least ``measure`` (default ATE) among robust candidates whose
    delay margin is at least each of ``delay_margins`` (s) and whose gain margin is at
    least ``gain_margin``, with that candidate's ATE, MTE and index; NaN where none has
    it."""
    rows = []
    for controller, family in table[table["robust"]].groupby("controller", sort=False):
        row = {"controller": controller, "gain_margin_at_least": gain_margin}
        for d in delay_margins:
            ok = with_margins(family, d, gain_margin)
            best = ok.loc[ok[measure].idxmin()] if len(ok) else None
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


def best_candidate(table: pd.DataFrame, families, column: str, delay_margin: float,
                   gain_margin: float = 1.0) -> pd.Series | None:
    """The row of least ``column`` among the robust candidates of ``families`` with a delay
    margin of at least ``delay_margin`` (s) and a gain margin of at least ``gain_margin``;
    None if none has them."""
    ok = with_margins(table[table["controller"].isin(list(families))], delay_margin,
                       gain_margin)
    return ok.loc[ok[column].idxmin()] if len(ok) else None


def best_at(table: pd.DataFrame, families, column: str, delay_margin: float,
            gain_margin: float = 1.0):
    """:func:`best_candidate`'s ``column``, family and candidate number; ``(None, None,
    None)`` if none."""
    best = best_candidate(table, families, column, delay_margin, gain_margin)
    if best is None:
        return None, None, None
    return float(best[column]), best["controller"], int(best["candidate"])


def verdicts(table: pd.DataFrame, delay_margins, first, other,
             gain_margins=(1.0,)) -> pd.DataFrame:
    """Families ``first`` against families ``other``, at each gain margin and delay margin
    and for each measure of :data:`VERDICT_MEASURES`: both sides' best (value, family and
    candidate number: each measure picks its own, so one margin's measures may compare
    different candidates), the ratio other /
    first (above 1: ``first`` is better) and the verdict "better", "worse", "on a par"
    (within :data:`PAR_BAND`) or "untested" (a side has no robust candidate with those
    margins)."""
    rows = []
    for g in gain_margins:
        for d in delay_margins:
            rows += _verdict_rows(table, first, other, d, g)
    return pd.DataFrame(rows)


def _verdict_rows(table, first, other, d: float, g: float) -> list[dict]:
    rows = []
    for name, column, _ in VERDICT_MEASURES:
        a, a_family, a_candidate = best_at(table, first, column, d, g)
        b, b_family, b_candidate = best_at(table, other, column, d, g)
        verdict = ("untested" if a is None or b is None else
                   "on a par" if abs(b / a - 1.0) <= PAR_BAND else
                   "better" if a < b else "worse")
        rows.append({"gain_margin": g, "delay_margin_s": d, "measure": name,
                     "first_best_mm": a, "first_family": a_family,
                     "first_candidate": a_candidate, "other_best_mm": b,
                     "other_family": b_family, "other_candidate": b_candidate,
                     "ratio": None if verdict == "untested" else b / a,
                     "verdict": verdict})
    return rows


def equal_margin_pick(table: pd.DataFrame, family: str, references,
                      gain_margin: float) -> pd.Series | None:
    """The candidate of ``family`` a scenario shows beside the paper's controllers
    (config ``comparison.baseline_pick``): the least ATE among its robust candidates with
    at least the delay margin of the weaker of the ``references``' config points
    (candidate 0: the gains the scenario runs them with) and at least ``gain_margin``.
    None if no candidate of ``family`` has both margins."""
    refs = table[table["controller"].isin(list(references)) & (table["candidate"] == 0)]
    if len(refs) != len(set(references)) or refs["delay_margin_s"].isna().any():
        raise ValueError(f"the config points of {', '.join(references)} need a delay margin "
                         "in the table (robust candidates 0)")
    return best_candidate(table, [family], "ate_mm", refs["delay_margin_s"].min(), gain_margin)
