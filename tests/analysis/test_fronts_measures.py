"""Fronts and picks by MTE as well as ATE (dascs_repro.analysis.fronts, issue 37 item 4),
and their outputs with the nominal effort beside (dascs_repro.outputs.comparison_figure)."""

from __future__ import annotations

import pandas as pd

from dascs_repro.analysis.fronts import front, matched


def _table():
    """A's #0 is best in ATE, #1 in MTE, both with 1.5 ms; #2 has the larger margin."""
    rows = [("A", 0, 0.10, 0.90, 1.5e-3, 5.0), ("A", 1, 0.20, 0.40, 1.5e-3, 7.0),
            ("A", 2, 0.30, 0.95, 3e-3, 9.0), ("B", 0, 0.25, 0.50, 2e-3, 3.0)]
    table = pd.DataFrame(rows, columns=["controller", "candidate", "ate_mm", "mte_mm",
                                        "delay_margin_s", "effort_hf_n"])
    table["robust"], table["gain_margin"] = True, 2.0
    table["ate_after_mm"], table["mte_after_mm"] = table["ate_mm"], table["mte_mm"]
    return table


def test_the_mte_front_and_pick_are_the_candidates_best_in_mte():
    table = _table()
    assert front(table).tolist() == [True, False, True, True]           # ATE
    assert front(table, "mte_mm").tolist() == [False, True, True, True]  # MTE: #1 beats #0
    by_ate = matched(table, [1e-3]).set_index("controller")
    by_mte = matched(table, [1e-3], measure="mte_mm").set_index("controller")
    assert by_ate.loc["A", "candidate@1ms"] == 0 and by_mte.loc["A", "candidate@1ms"] == 1
    assert by_mte.loc["A", "ate_mm@1ms"] == 0.20 and by_mte.loc["A", "mte_mm@1ms"] == 0.40


def test_an_equal_effort_table_renders_both_fronts_and_both_picks_with_the_effort(tmp_path):
    from dascs_repro.outputs.comparison_figure import write_comparison_outputs
    table = _table()
    table["on_front"], table["on_front_mte"] = front(table), front(table, "mte_mm")
    write_comparison_outputs(table, [1e-3], tmp_path, {"x": {"first": ["A"], "other": ["B"]}})
    assert (tmp_path / "fronts.png").exists() and (tmp_path / "fronts_mte.png").exists()
    text = (tmp_path / "matched.md").read_text()
    assert "Each family's least ATE (its MTE in brackets; then its nominal effort" in text
    assert "Each family's least MTE (its ATE first)" in text
    assert "| A | 0.1 (0.9; 5 N), #0 |" in text and "| A | 0.2 (0.4; 7 N), #1 |" in text


def test_the_mte_figure_draws_the_mte_front_against_the_transport_delay():
    from dascs_repro.outputs.comparison_figure import fronts_figure
    table = _table()
    table["on_front"], table["on_front_mte"] = front(table), front(table, "mte_mm")
    ax = fronts_figure(table, 2.0, "mte_mm").axes[0]
    assert ax.get_ylabel() == "MTE on the paper scenario, mm"
    assert ax.get_xlabel() == "delay margin: largest transport delay survived, ms"
    front_line = ax.get_lines()[0]                      # family A's front, by margin
    assert list(front_line.get_ydata()) == [0.40, 0.95]
