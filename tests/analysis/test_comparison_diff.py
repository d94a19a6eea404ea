"""What a rerun of the comparison changed (dascs_repro.analysis.comparison_diff): the
verdicts of two tables cell by cell, with the bests behind them, and the margins of the
candidates both hold."""

from __future__ import annotations

import pandas as pd

from conftest import ROOT
from dascs_repro import cli
from dascs_repro.analysis.comparison_diff import diff_page, margin_changes, verdict_changes

PAIRS = {"A against B": {"first": ["A"], "other": ["B"]}}


def _table(rows) -> pd.DataFrame:
    """Candidates ``(family, number, ATE mm, delay margin ms, gain margin)``, each robust,
    its MTE ten times its ATE and its errors after the payload equal to the whole run's."""
    return pd.DataFrame([{
        "controller": family, "candidate": number, "overrides": f'{{"k": {number}}}',
        "robust": True, "ate_mm": ate, "mte_mm": 10 * ate, "delay_margin_s": delay * 1e-3,
        "gain_margin": gain, "ate_after_mm": ate, "mte_after_mm": 10 * ate}
        for family, number, ate, delay, gain in rows])


BEFORE = _table([("A", 0, 1.0, 2.0, 3.0), ("A", 1, 0.5, 1.6, 3.0), ("B", 0, 0.8, 2.0, 3.0)])


def test_a_best_that_loses_its_margin_changes_the_verdict_and_says_why():
    """A/1 beat B at 1.5 ms with 1.6 ms; rerun at 1.4 ms it no longer qualifies, A's best
    there is A/0, and the verdict turns, naming A/1's new margin; at 1 ms, where A/1
    still qualifies, nothing changes."""
    after = _table([("A", 0, 1.0, 2.0, 3.0), ("A", 1, 0.5, 1.4, 3.0), ("B", 0, 0.8, 2.0, 3.0)])
    changes = verdict_changes(BEFORE, after, PAIRS, [1e-3, 1.5e-3], [1.0])
    assert len(changes) == 2 * 4 and changes["changed"].sum() == 4  # 4 measures at 1.5 ms
    at = changes[changes["delay_margin_s"] == 1.5e-3].set_index("measure").loc["ATE"]
    assert (at["verdict_before"], at["verdict_after"]) == ("better", "worse")
    assert at["ratio_before"] == 0.8 / 0.5 and at["ratio_after"] == 0.8 / 1.0
    assert (at["picks_before"], at["picks_after"]) == ("A/1 against B/0", "A/0 against B/0")
    assert at["why"] == "A/1 → A/0 (A/1: delay margin 1.40 ms, gain margin 3.00)"
    assert not changes[changes["delay_margin_s"] == 1e-3]["changed"].any()


def test_a_best_no_longer_robust_or_gone_is_named_so():
    for after, reason in ((_table([("A", 0, 1.0, 2.0, 3.0), ("B", 0, 0.8, 2.0, 3.0)]),
                           "not in the rerun"),
                          (BEFORE.assign(robust=[True, False, True]), "not robust in the rerun")):
        at = verdict_changes(BEFORE, after, PAIRS, [1.5e-3], [1.0]).iloc[0]
        assert at["why"] == f"A/1 → A/0 (A/1: {reason})"


def test_the_same_bests_with_other_values_change_only_the_ratio():
    after = BEFORE.assign(ate_mm=[1.0, 0.6, 0.8])
    at = verdict_changes(BEFORE, after, PAIRS, [1.5e-3], [1.0]).iloc[0]
    assert at["changed"] and not at["verdict_changed"]
    assert at["why"] == "the same bests, their values moved"


def test_margins_are_matched_by_family_number_and_overrides():
    """A candidate renumbered or with other config values is another candidate (a
    refinement may number its ends differently)."""
    after = BEFORE.copy()
    after.loc[2, "overrides"] = '{"k": 9}'
    after.loc[1, "delay_margin_s"] = 1.2e-3
    joined = margin_changes(BEFORE, after)
    assert joined[["controller", "candidate"]].values.tolist() == [["A", 0], ["A", 1]]
    assert joined.loc[1, "delay_margin_s_before"] == 1.6e-3
    assert joined.loc[1, "delay_margin_s_after"] == 1.2e-3


def test_the_page_counts_the_changes_and_lists_every_robust_candidate(tmp_path):
    after = _table([("A", 0, 1.0, 2.0, 3.0), ("A", 1, 0.5, 1.4, 3.0), ("B", 0, 0.8, 2.0, 3.0)])
    page = diff_page(BEFORE, after, PAIRS, [1.5e-3], [1.0], ("before.csv", "after.csv"))
    assert "Of 4 verdicts (pair, gain margin, delay margin, measure), 4 changed their word" in page
    assert "| A against B | 1.00 | 1.50 ms | ATE | better ×1.60 (A/1 against B/0) | worse ×0.800 " \
           "(A/0 against B/0) |" in page
    assert "| A/1 | yes → yes | 1.60 ms → 1.40 ms | 3.00 → 3.00 | 0.500 → 0.500 |" in page
    assert "3 candidates robust in either run" in page


def test_the_command_writes_the_page(tmp_path, config, capsys, monkeypatch):
    """`dascs-repro comparison-diff` with the config's pairs and levels, on the committed
    run against itself: no verdict changed."""
    monkeypatch.chdir(ROOT)
    out = tmp_path / "diff.md"
    cli.main(["comparison-diff", "--after", "docs/comparison_front.csv", "--out", str(out)])
    levels = (len(config["comparison"]["matched_delay_margins"])
              * len(config["comparison"]["matched_gain_margins"]))
    verdicts = levels * 4 * len(config["comparison"]["verdicts"])
    assert f"Of {verdicts} verdicts" in out.read_text()
    assert (f"0 changed their word and 0 only their ratio; {verdicts} are the same"
            in capsys.readouterr().out)
