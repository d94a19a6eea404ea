"""Which of Table 2's values the calibration's evaluations reach
(dascs_repro.audit.calibration_record.cell_reach, `dascs-repro calibration-cells`)."""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from conftest import ROOT
from dascs_repro import cli
from dascs_repro.audit.calibration_record import cell_reach


def _evaluation(mean_1, mean_2, max_1, max_2):
    """An evaluation that ran: its ratios ours / paper, two rows of each statistic."""
    return {"stage": "coarse", "point": {}, "residual": 0.0, "ratios": {
        "A_mean": {"r1": mean_1, "r2": mean_2}, "A_max": {"r1": max_1, "r2": max_2}}}


FAILED = {"stage": "coarse", "point": {}, "residual": 10.0, "ratios": None}


def _rms_log(*ratios):
    return math.sqrt(sum(math.log(r) ** 2 for r in ratios) / len(ratios))


def test_each_value_counts_the_evaluations_within_its_goal_across_records():
    """Means within 1.5x, maxima within 2x (outputs.table2's goal); the closest ratio in
    log, either side of 1; the least R over all values of those within the goal; a
    value none reaches listed apart; a failed evaluation counts for nothing."""
    first = {"history": [_evaluation(1.2, 3.0, 1.9, 0.4), FAILED]}
    second = {"history": [_evaluation(2.0, 1.6, 0.45, 2.6)]}
    reach = cell_reach([first, second])
    assert reach["evaluations"] == 2
    cells = {(c["column"], c["row"]): c for c in reach["cells"]}
    assert list(cells) == [("A_mean", "r1"), ("A_mean", "r2"), ("A_max", "r1"), ("A_max", "r2")]
    assert cells["A_mean", "r1"] == {"column": "A_mean", "row": "r1", "within_goal": 1,
                                     "closest": 1.2, "best_residual": pytest.approx(
                                         _rms_log(1.2, 3.0, 1.9, 0.4))}
    assert cells["A_mean", "r2"]["within_goal"] == 0 and cells["A_mean", "r2"]["closest"] == 1.6
    assert cells["A_max", "r1"]["within_goal"] == 1  # 1.9 in, 0.45 out (below 1/2)
    assert cells["A_max", "r2"]["closest"] == 0.4     # |log 0.4| < |log 2.6|
    assert [(c["column"], c["row"]) for c in reach["never"]] == [("A_mean", "r2"),
                                                                 ("A_max", "r2")]


def test_the_best_residual_is_the_least_of_those_that_reach_the_value():
    good = _evaluation(1.1, 1.1, 1.1, 1.1)
    worse = _evaluation(1.4, 1.4, 1.4, 1.4)
    cells = cell_reach([{"history": [worse, good]}])["cells"]
    assert all(c["best_residual"] == pytest.approx(math.log(1.1)) for c in cells)


def test_a_leg_s_row_gets_its_share_of_the_other_legs_mean_paper_s_and_ours():
    """Rows eps1 ... eps6 with the paper's values 1 ... 6 and ours the paper's but eps1
    twice it: eps1 is 1/4 of the other legs' mean in the paper, 2/4 in ours; a row of
    another kind (X) gets no share."""
    rows = [f"eps{leg}" for leg in range(1, 7)] + ["X"]
    paper = pd.DataFrame({"quantity": rows, "A_mean": [str(v) for v in range(1, 8)]})
    ratios = {"A_mean": {row: 2.0 if row == "eps1" else 1.0 for row in rows}}
    reach = cell_reach([{"history": [{"stage": "coarse", "point": {}, "residual": 0.0,
                                       "ratios": ratios}]}], paper)
    cells = {c["row"]: c for c in reach["cells"]}
    assert cells["eps1"]["leg_share"] == {"paper": 0.25, "ours_least": 0.5, "ours_median": 0.5,
                                          "ours_largest": 0.5}
    assert cells["eps2"]["leg_share"]["paper"] == pytest.approx(2 / 3.8)  # 2 over mean(1, 3-6)
    assert "leg_share" not in cells["X"]


def test_a_point_failing_the_robustness_set_counts_as_failed_though_it_has_ratios():
    """In a robust fit a point that fails a member keeps its ratios (R = 10): it reaches
    nothing; one whose members all held counts."""
    held = {**_evaluation(1.2, 1.2, 1.2, 1.2), "robust": {"SMRAC": "", "DASCS": ""}}
    failed = {**_evaluation(1.0, 3.0, 1.0, 1.0), "robust": {"SMRAC": "", "DASCS": "diverged"}}
    reach = cell_reach([{"history": [held, failed]}])
    assert reach["evaluations"] == 1
    assert all(c["within_goal"] == 1 and c["closest"] == 1.2 for c in reach["cells"])


def test_records_without_a_running_evaluation_are_refused():
    with pytest.raises(ValueError, match="no evaluation of the records ran"):
        cell_reach([{"history": [FAILED]}])


def test_the_command_writes_the_reach_and_names_the_values_none_reaches(tmp_path, capsys):
    record = tmp_path / "record.json"
    record.write_text(json.dumps({"history": [_evaluation(1.2, 3.0, 1.9, 0.4)]}))
    out = tmp_path / "cells.json"
    cli.main(["calibration-cells", "--records", str(record), "--out", str(out),
              "--paper", str(ROOT / "config/paper/table2.csv")])
    written = json.loads(out.read_text())
    assert written["records"] == [str(record)] and written["evaluations"] == 1
    assert len(written["cells"]) == 4 and len(written["never"]) == 2
    assert capsys.readouterr().out == ("1 evaluations ran; values none has within the goal: "
                                       "A_mean r2 (closest x3); A_max r2 (closest x0.4)\n")
