"""The fair comparison's verdicts as claims of this reproduction
(dascs_repro.analysis.comparison_claims): in the audit's claims file, its part 4 and the
front page's summary, computed from the comparison's table under the config's conditions."""

from __future__ import annotations

import json

import pandas as pd

from conftest import PAPER_DIR
from dascs_repro.analysis.comparison_claims import (CURRENT_DELAY, comparison_claims,
                                                    committed_comparison, measured_margins)
from dascs_repro.audit.report import audit_markdown, write_audit
from dascs_repro.audit.runner import run_audit
from dascs_repro.pipeline.front_page import _comparison_lines
from dascs_repro.search.stability_margins import MARGINS as MARGIN_KEYS, margin_settings

SETTINGS = {"matched_delay_margins": [1e-3, 2e-3], "matched_gain_margins": [1.0, 3.0],
            "verdicts": {"DASCS against SMRAC": {"first": ["DASCS"], "other": ["SMRAC"]}}}
#: The margins' run length (s), bisection tolerance and conditions, as
#: config/config.yaml has them.
MARGINS = {"duration": 60.0, "tolerance": 0.05,
           "conditions": {"no_payload": {}, "payload_from_start": {}, "landing": {}}}
#: As this code measures them; and as the committed run of issue 24 recorded them.
MEASURED = measured_margins(MARGINS)
LAG_RUN = {"duration_s": 60.0, "judged_by": "tuning.growth_check", "tolerance": 0.05,
           "keys": {"delay": "plant.actuator_time_constant", "gain": "plant.actuator_gain"},
           "scenario": "paper"}


def _table():
    rows = [("DASCS", 0, True, 0.05, 0.50, 1.2e-3), ("DASCS", 1, False, 0.01, 0.1, None),
            ("SMRAC", 0, True, 0.08, 0.45, 2.5e-3)]
    table = pd.DataFrame(rows, columns=["controller", "candidate", "robust", "ate_mm",
                                        "mte_mm", "delay_margin_s"])
    table["ate_after_mm"] = [0.06, 0.01, 0.061]
    table["mte_after_mm"] = [0.5, 0.1, 0.45]
    table["gain_margin"] = [4.0, None, 2.0]
    return table


def test_the_claims_compare_each_side_s_best_robust_candidate_at_each_margin():
    claims = comparison_claims(_table(), SETTINGS, MEASURED, "docs/comparison_front.csv")
    rows = {(v["gain_margin"], v["delay_margin_s"], v["measure"]): v
            for v in claims["pairs"]["DASCS against SMRAC"]["verdicts"]}
    ate = rows[(1.0, 1e-3, "ATE")]
    assert ate["verdict"] == "better" and abs(ate["ratio"] - 1.6) < 1e-12   # 0.08 / 0.05
    assert rows[(1.0, 1e-3, "MTE")]["verdict"] == "on a par"                # 0.45 / 0.50
    assert rows[(1.0, 1e-3, "ATE after the payload")]["verdict"] == "on a par"
    # DASCS's one robust candidate survives 1.2 ms only; the unrobust one never counts
    assert rows[(1.0, 2e-3, "ATE")]["verdict"] == "untested"
    assert rows[(1.0, 2e-3, "ATE")]["ratio"] is None
    # SMRAC's gain margin of 2 is below 3: nothing to compare DASCS with there
    assert rows[(3.0, 1e-3, "ATE")]["verdict"] == "untested"
    assert rows[(3.0, 1e-3, "ATE")]["first_best_mm"] == 0.05
    assert claims["robust_candidates"] == {"DASCS": 1, "SMRAC": 1}


def test_the_audit_reports_them_in_part_4_and_its_claims_file(tmp_path):
    claims = comparison_claims(_table(), SETTINGS, MEASURED, "docs/comparison_front.csv")
    result = run_audit(PAPER_DIR, extra={"comparison": claims})
    text = audit_markdown(result)
    assert "## Part 4: this reproduction's claims: the fair comparison" in text
    assert "| 1 | 1 ms | ATE | better | 0.05 (DASCS 0) | 0.08 (SMRAC 0) | 1.6 |" in text
    _, _, claims_path = write_audit(result, tmp_path / "a.json", tmp_path / "a.md",
                                    tmp_path / "c.json")
    written = json.loads(claims_path.read_text())["comparison"]
    assert written["pairs"]["DASCS against SMRAC"]["verdicts"][0]["verdict"] == "better"
    assert "## Part 4" not in audit_markdown(run_audit(PAPER_DIR))


def test_the_summary_gives_each_pair_a_row_per_margin(tmp_path):
    claims = comparison_claims(_table(), SETTINGS, MEASURED, "docs/comparison_front.csv")
    lines = _comparison_lines(claims)
    assert "| 1, 1 ms | better ×1.60 | on a par ×0.900 | on a par ×1.02 | on a par ×0.900 |" in lines
    assert "| 1, 2 ms | untested | untested | untested | untested |" in lines
    # the same cells at successive delay margins share a row
    assert "| 3, 1–2 ms | untested | untested | untested | untested |" in lines


def test_without_a_committed_run_or_section_there_are_no_claims(tmp_path):
    path = tmp_path / "front.csv"
    config = {"comparison": SETTINGS, "margins": MARGINS}
    assert committed_comparison(config, path) is None
    _table().to_csv(path, index=False)
    assert committed_comparison({}, path) is None
    assert committed_comparison(config, path)["source"] == "docs/comparison_front.csv"


def test_the_conditions_state_how_the_record_measured_its_margins():
    """The conditions read the margins' run, judge, conditions and tolerance from what
    the table was measured with (the record's settings.margins), not from the config."""
    def claims(measured):
        return comparison_claims(_table(), SETTINGS, measured, "x")

    now = claims(MEASURED)
    assert ("(the largest transport delay of the commanded force under which each run "
            "held for its whole 60 s (no window over its bound, no growth, no drift) under "
            "each of the payload conditions no_payload, payload_from_start, landing (the "
            "least of them)) and the gain margin (the largest factor on the commanded force "
            "under which it held likewise; 1 asks nothing, 2 is the textbook 6 dB), each "
            "bisected to 5 %;") in now["conditions"]
    assert "each measure picks its own best" in now["conditions"]
    assert now["current"] and now["delay_kind"] == "transport delay of the commanded force"
    other = claims(measured_margins({"duration": 30.0, "tolerance": 0.02}))["conditions"]
    assert "for its whole 30 s (no window over its bound, no growth, no drift))" in other
    assert "each bisected to 2 %;" in other
    lag = claims(LAG_RUN)
    assert ("at least the lag margin (the largest first-order actuator lag under which the "
            "landing run of 60 s "
            "passed tuning.growth_check, which compares only its last two windows)"
            in lag["conditions"])
    assert not lag["current"] and lag["margin"] == "lag" and now["margin"] == "delay"
    assert not claims({**MEASURED, "judged_by": "tuning.growth_check"})["current"]
    # this code's delay key is the one the margin runs move, and a record as the margin
    # search writes it reads as this code's
    assert CURRENT_DELAY == MARGIN_KEYS["delay"]
    spec = {"scenario": "paper", "duration": 60.0, "tolerance": 0.05,
            "conditions": MARGINS["conditions"], "judge": {}}
    recorded = claims(margin_settings(spec, ["delay", "lag", "gain"], predicted=True))
    assert recorded["current"] and recorded["margin"] == "delay"
    assert recorded["conditions"] == now["conditions"]


def test_the_committed_claims_name_the_delay_their_record_measured(tmp_path):
    """The kind of the delay margin is the record's (the plant key its delay runs moved,
    beside the table), and this code's transport delay without a record."""
    path = tmp_path / "front.csv"
    _table().to_csv(path, index=False)
    config = {"comparison": SETTINGS, "margins": MARGINS}
    without = committed_comparison(config, path)
    assert "transport delay of the commanded force" in without["conditions"]
    assert without["current"]
    path.with_suffix(".json").write_text(json.dumps({"settings": {"margins": LAG_RUN}}))
    recorded = committed_comparison(config, path)
    assert "first-order actuator lag under which the landing run" in recorded["conditions"]
    assert not recorded["current"]
