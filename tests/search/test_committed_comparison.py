"""The comparison's committed run (docs/comparison_front.csv and .json, the run behind
the README; issue 24's bar) and the config's points that it picks."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from conftest import ROOT
from dascs_repro.analysis.fronts import equal_margin_pick, front
from dascs_repro.analysis.comparison_claims import COMMITTED_RUN, committed_comparison
from dascs_repro.search.comparison import COLUMNS, FRONT_CHECK_FACTORS



@pytest.fixture(scope="module")
def table():
    return pd.read_csv(ROOT / COMMITTED_RUN)


@pytest.fixture(scope="module")
def record():
    return json.loads((ROOT / COMMITTED_RUN).with_suffix(".json").read_text())


def test_it_has_the_contract_s_columns_four_families_and_five_robust_each(table):
    assert list(table.columns) == list(COLUMNS)
    robust = table[table["robust"]].groupby("controller").size()
    assert set(robust.index) >= {"SMRAC", "DASCS", "PID", "PID_FF"}
    assert (robust >= 5).all(), robust.to_dict()
    assert table["on_front"].tolist() == front(table).tolist()


def test_every_front_candidate_survives_0p8x_its_margin_and_fails_1p25x_unless_beyond(table,
                                                                                      record):
    """The issue's check that the bisection found one edge: rerun at 0.8x the recorded
    delay margin, the loop holds; at 1.25x, it fails; except where the margin is only a
    lower bound (the bracket never failed up to its last step), which 1.25x then cannot
    contradict."""
    on = table[table["on_front"]]
    assert len(on) and set(record["front_check"]) == {f"{c}/{i}" for c, i in
                                                     zip(on["controller"], on["candidate"])}
    low, high = (f"{f:g}" for f in FRONT_CHECK_FACTORS)
    for label, check in record["front_check"].items():
        beyond = record["margins"][label]["delay"]["beyond_range"]
        assert check[low] == "", (label, check[low])
        assert check[high] != "" or beyond, label


def test_the_config_s_fixed_gain_points_are_the_equal_margin_picks(config, table):
    """docs/comparison.md's rule (config comparison.baseline_pick): the config's PID (the
    one `paper` shows) and PID_FF are their families' least-ATE robust candidates with
    the delay margin of the weaker of the paper's controllers' config points and the
    textbook gain margin."""
    rule = config["comparison"]["baseline_pick"]
    for family in rule["families"]:
        _is_the_pick(table, family, rule["references"], rule["gain_margin"])


def _is_the_pick(table, family, references, gain_margin):
    pick = equal_margin_pick(table, family, references, gain_margin)
    own = table[(table["controller"] == family) & (table["candidate"] == 0)].iloc[0]
    assert pick is not None and own["ate_mm"] == pick["ate_mm"], (own.to_dict(), pick.to_dict())


def test_each_refinement_converged_on_a_point_with_its_level_s_margins(config, table, record):
    """The check of hand tuning (comparison.refine): every search of the committed run
    ended because no move by sqrt(2) (each parameter, or all together) lowered the ATE by
    more than min_gain while passing the level, and the point it ended on, bisected like
    every candidate, has the level's margins (the search's two single runs agree with the
    bisections)."""
    spec = config["comparison"]["refine"]
    searches = record["refinement"]
    assert {(s["family"], s["delay_margin_s"], s["gain_margin"]) for s in searches} == {
        (f, d, g) for d, g in spec["levels"] for f in spec["families"]}
    for search in searches:
        level = (search["family"], search["delay_margin_s"], search["gain_margin"])
        assert search["converged"], level
        family, index = search["result"].split("/")
        end = table[(table["controller"] == family) & (table["candidate"] == int(index))].iloc[0]
        assert end["robust"] and end["ate_mm"] == search["ate_mm"], level
        assert end["delay_margin_s"] >= search["delay_margin_s"], level
        assert end["gain_margin"] >= search["gain_margin"], level


def test_the_claims_name_the_delay_the_committed_run_measured(config, record):
    """The audit's Part 4 says what the table's delay margin is: a first-order lag in a
    run before issue 36 (its record holds no lag margin beside the delay), a transport
    delay in a run since (the lag measured beside it, search.comparison.MEASURED_MARGINS).
    The text reads the kind from the record's margin keys, so a rerun that replaces the
    committed run changes it with the record."""
    measured_lag = any("lag" in margins for margins in record["margins"].values())
    conditions = committed_comparison(config, ROOT / COMMITTED_RUN)["conditions"]
    assert ("transport delay" in conditions) == measured_lag
    assert ("first-order actuator lag" in conditions) == (not measured_lag)



def test_every_front_candidate_holds_at_its_credited_margins_under_every_condition(config,
                                                                                    table,
                                                                                    record):
    """Issue 36's bar, read from the committed record's replay (search.comparison: every
    front candidate rerun at its credited delay margin and at its credited gain margin,
    under each of margins.conditions: without the payload, with it from the start, and
    the landing): no run failed the whole-run judge (margins.judge: every 0.5 s window
    under 5 mm, no growth, no drift), each with a finite largest error under the bound.
    The committed run predates the replay; the rerun on the new margins brings it."""
    if "replay" not in record:
        pytest.skip("the committed comparison predates issue 36's replay: the rerun in "
                    "docs/comparison_rerun/ brings it")
    front = table[table["on_front"]]
    assert set(record["replay"]) == {f"{c}/{i}" for c, i in zip(front["controller"],
                                                                 front["candidate"])}
    bound = config["margins"]["judge"]["max_error_mm"]
    for label, replay in record["replay"].items():
        assert set(replay) == {"delay", "gain"}, label
        for margin, runs in replay.items():
            assert set(runs) == set(config["margins"]["conditions"]), (label, margin)
            for condition, run in runs.items():
                where = (label, margin, condition, run["value"])
                assert run["failure"] == "", (*where, run["failure"])
                assert run["max_error_mm"] is not None and 0 < run["max_error_mm"] <= bound, where
