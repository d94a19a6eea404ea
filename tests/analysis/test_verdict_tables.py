"""The verdict tables (dascs_repro.analysis.verdict_tables) on synthetic outcomes: a known
win rate, a failing family counted as failed, the pairs matched draw by draw, the picks
by each measure, and the per-scenario ratio."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis.verdict_tables import (SCENARIO_RATIO_COLUMNS, WIN_COLUMNS,
                                                 scenario_ratio_table, win_rate_table)


def _rows(family, values, objective="ate_mm", failed=None, level=(0.001, 1.0), mte=None,
          index="draw", keys=None):
    """Outcome rows of one family at one level: ATE ``values`` (MTE ``mte``, default 10 x)."""
    n = len(values)
    failed = [False] * n if failed is None else failed
    mte = [10 * v for v in values] if mte is None else mte
    return pd.DataFrame({"delay_margin_s": level[0], "gain_margin": level[1],
                         "objective": objective, "family": family,
                         index: list(range(n)) if keys is None else keys,
                         "ate_mm": values, "mte_mm": mte, "failed": failed})


def test_a_known_win_rate_and_median_ratio():
    """A lower on 3 of 4 draws, higher on one: 75 %; the ratios 0.5, 0.5, 0.5, 2."""
    draws = pd.concat([_rows("A", [1.0, 1.0, 1.0, 4.0]), _rows("B", [2.0, 2.0, 2.0, 2.0])])
    row = win_rate_table(draws, [["A", "B"]], seed=0).set_index("measure").loc["ATE"]
    assert row["win_rate"] == 0.75 and row["draws"] == 4
    assert row["median_ratio"] == 0.5
    assert row["failure_first"] == row["failure_other"] == 0.0
    assert 0.0 <= row["low"] <= 0.75 <= row["high"] <= 1.0
    assert list(win_rate_table(draws, [["A", "B"]], 0)) == WIN_COLUMNS


def test_a_failing_family_is_counted_as_failed_and_loses():
    """B fails on every draw, though its recorded errors are lower: A wins all, B's failure
    rate is 1, and no ratio (no draw where both held)."""
    draws = pd.concat([_rows("A", [3.0, 3.0, 3.0]),
                       _rows("B", [0.1, 0.1, 0.1], failed=[True] * 3)])
    row = win_rate_table(draws, [["A", "B"]], seed=0).iloc[0]
    assert row["win_rate"] == 1.0 and row["low"] == row["high"] == 1.0
    assert row["failure_first"] == 0.0 and row["failure_other"] == 1.0
    assert math.isnan(row["median_ratio"])


def test_the_pairs_are_matched_draw_by_draw():
    """B's rows in another order: draw k of A meets draw k of B (A lower on each)."""
    a = _rows("A", [1.0, 2.0, 3.0])
    b = _rows("B", [3.5, 2.5, 1.5], keys=[2, 1, 0])
    row = win_rate_table(pd.concat([a, b]), [["A", "B"]], seed=0).iloc[0]
    assert row["win_rate"] == 1.0
    assert row["median_ratio"] == pytest.approx(np.median([1 / 1.5, 2 / 2.5, 3 / 3.5]))


def test_each_measure_compares_the_picks_by_it_where_there_are():
    """MTE compares the picks by MTE: there A wins, while A's ATE pick loses in MTE."""
    draws = pd.concat([_rows("A", [1.0, 1.0], mte=[9.0, 9.0]), _rows("B", [2.0, 2.0], mte=[8.0, 8.0]),
                       _rows("A", [5.0, 5.0], "mte_mm", mte=[3.0, 3.0]),
                       _rows("B", [5.0, 5.0], "mte_mm", mte=[6.0, 6.0])])
    found = win_rate_table(draws, [["A", "B"]], seed=0).set_index("measure")
    assert found.loc["ATE", "win_rate"] == 1.0 and found.loc["ATE", "picked_by"] == "ate_mm"
    assert found.loc["MTE", "win_rate"] == 1.0 and found.loc["MTE", "picked_by"] == "mte_mm"
    ate_only = win_rate_table(draws[draws["objective"] == "ate_mm"], [["A", "B"]], 0)
    row = ate_only.set_index("measure").loc["MTE"]
    assert row["picked_by"] == "ate_mm" and row["win_rate"] == 0.0


def test_a_family_without_a_pick_gives_no_draws():
    draws = _rows("A", [1.0, 2.0])
    row = win_rate_table(draws, [["A", "B"]], seed=0).iloc[0]
    assert row["draws"] == 0 and math.isnan(row["win_rate"])


def test_the_levels_are_kept_apart():
    draws = pd.concat([_rows("A", [1.0]), _rows("B", [2.0]),
                       _rows("A", [3.0], level=(0.002, 1.0)), _rows("B", [2.0], level=(0.002, 1.0))])
    found = win_rate_table(draws, [["A", "B"]], seed=0)
    ate = found[found["measure"] == "ATE"].set_index("delay_margin_s")["win_rate"]
    assert ate.to_dict() == {0.001: 1.0, 0.002: 0.0}


def test_the_scenario_ratio():
    scenarios = pd.concat([_rows("A", [1.0, 2.0], index="scenario", keys=["paper", "rest"],
                                 failed=[False, True]),
                           _rows("B", [4.0, 1.0], index="scenario", keys=["paper", "rest"])])
    found = scenario_ratio_table(scenarios, [["A", "B"]])
    assert list(found) == SCENARIO_RATIO_COLUMNS
    ate = found[found["measure"] == "ATE"].set_index("scenario")
    assert ate.loc["paper", "ratio"] == 0.25
    assert math.isnan(ate.loc["rest", "ratio"]) and ate.loc["rest", "first_failed"]
    assert not ate.loc["rest", "other_failed"]
