"""The verdict tables (issue 37 item 5) from the outcomes of the verdict runs
(:mod:`dascs_repro.search.verdicts`): per level, pair of families and measure, the win
rate over the Monte Carlo draws with its bootstrap 95 % interval, each family's failure
rate and the median ratio (:func:`~dascs_repro.analysis.win_rates.win_rate`); and per
named scenario, the ratio.

A measure (ATE, MTE) compares the picks chosen by that measure where the comparison
record has them (``objective`` = the measure's column), else the picks by ATE (a record of
issue 24's protocol): ``picked_by`` says which. A failed run's value is NaN (a loss).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dascs_repro.analysis.win_rates import win_rate

__all__ = ["MEASURES", "WIN_COLUMNS", "SCENARIO_RATIO_COLUMNS", "win_rate_table",
           "scenario_ratio_table"]

#: The measures of the verdicts: name -> the outcome's column (mm, lower better).
MEASURES = {"ATE": "ate_mm", "MTE": "mte_mm"}
#: Columns of the win-rate table (verdicts.json ``win_rates``).
WIN_COLUMNS = ["delay_margin_s", "gain_margin", "first", "other", "measure", "picked_by",
               "draws", "win_rate", "low", "high", "failure_first", "failure_other",
               "median_ratio"]
#: Columns of the per-scenario table (verdicts.json ``scenario_ratios``).
SCENARIO_RATIO_COLUMNS = ["delay_margin_s", "gain_margin", "first", "other", "measure",
                          "picked_by", "scenario", "first_mm", "other_mm", "first_failed",
                          "other_failed", "ratio"]


def win_rate_table(draws: pd.DataFrame, pairs, seed: int) -> pd.DataFrame:
    """Per level, pair ``[first, other]`` and measure: the win rate of first over other on
    the draws both were run on (by draw index: common random numbers), its interval, the
    failure rates and the median first / other (rows of :data:`WIN_COLUMNS`; a pair with a
    family without a pick at the level has ``draws`` 0 and NaN values)."""
    rows = []
    for key, _, a, b in _comparisons(draws, pairs, "draw"):
        both = a.index.intersection(b.index)
        row = {**key, "draws": len(both)}
        if len(both):
            found = win_rate(a[both].to_numpy(), b[both].to_numpy(), seed)
            row.update(win_rate=found.win_rate, low=found.low, high=found.high,
                       failure_first=found.failure_a, failure_other=found.failure_b,
                       median_ratio=found.median_ratio)
        rows.append(row)
    return pd.DataFrame(rows).reindex(columns=WIN_COLUMNS)


def scenario_ratio_table(scenarios: pd.DataFrame, pairs) -> pd.DataFrame:
    """Per level, pair, measure and named scenario: each side's value (NaN: failed, or no
    pick) and the ratio first / other (rows of :data:`SCENARIO_RATIO_COLUMNS`)."""
    rows = []
    for key, level, a, b in _comparisons(scenarios, pairs, "scenario"):
        for name in dict.fromkeys(level["scenario"]):
            x, y = a.get(name, np.nan), b.get(name, np.nan)
            rows.append({**key, "scenario": name, "first_mm": x, "other_mm": y,
                         "first_failed": _failed(level, key["first"], key["picked_by"], name),
                         "other_failed": _failed(level, key["other"], key["picked_by"], name),
                         "ratio": x / y})
    return pd.DataFrame(rows).reindex(columns=SCENARIO_RATIO_COLUMNS)


def _comparisons(outcomes: pd.DataFrame, pairs, index: str):
    """Per level, pair ``[first, other]`` and measure: the row's key columns, the level's
    outcomes, and first's and other's values per ``index`` (draw or scenario), NaN where
    failed (:func:`_values`)."""
    for (d, g), level in outcomes.groupby(["delay_margin_s", "gain_margin"], sort=False):
        for first, other in pairs:
            for measure, column in MEASURES.items():
                picked_by = _picked_by(level, column)
                key = {"delay_margin_s": d, "gain_margin": g, "first": first, "other": other,
                       "measure": measure, "picked_by": picked_by}
                yield key, level, *(_values(level, f, picked_by, column, index)
                                    for f in (first, other))


def _picked_by(level: pd.DataFrame, column: str) -> str:
    """The objective whose picks a measure compares: its own where the level has them."""
    return column if (level["objective"] == column).any() else "ate_mm"


def _values(level: pd.DataFrame, family: str, picked_by: str, column: str,
            index: str) -> pd.Series:
    """``family``'s ``column`` per ``index`` (draw or scenario), NaN where it failed."""
    rows = level[(level["family"] == family) & (level["objective"] == picked_by)]
    values = rows[column].astype(float).where(~rows["failed"].astype(bool))
    return pd.Series(values.to_numpy(), index=rows[index].to_numpy())


def _failed(level: pd.DataFrame, family: str, picked_by: str, scenario: str):
    rows = level[(level["family"] == family) & (level["objective"] == picked_by)
                 & (level["scenario"] == scenario)]
    return bool(rows["failed"].iloc[0]) if len(rows) else None
