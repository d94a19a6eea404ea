"""The article's data file (dascs_repro.pipeline.article_data) from a small synthetic
results folder: the title's rule, Table 2's cells as printed, the audit's counts and
unstated choices, each figure beside the paper's words, the comparison's verdicts and
the calibration records; no simulation, no Typst."""
from __future__ import annotations

import json

import pandas as pd
import pytest

from conftest import ROOT
from dascs_repro.pipeline.article_data import (NOT_REPRODUCED, REPRODUCED, SUPERSEDED_CAVEAT,
                                               claim_tally, gather_article_data, number,
                                               title_prefix, write_article_data)

HOLDS, FAILS, UNTESTABLE = "holds here", "does not reproduce here", "cannot be tested"


def verdict(scenario, value, rule=None, ratio=None):
    rows = [] if ratio is None else [{"quantity": "qe1", "metric": "mean_abs", "unit": "mm",
                                      "ours": {"SMRAC": 2.0, "DASCS": 1.0, "ratio": ratio},
                                      "ok": value == HOLDS}]
    return {"scenario": scenario, "settling_rule": rule, "verdict": value,
            "detail": f"{value} on {scenario}", "conditions": {}, "rows": rows}


def claim(name, *verdicts):
    return {"id": name, "location": f"Section 4.2, {name}", "statement": f"{name} holds",
            "reading": "", "threshold_reason": "", "paper_verdict": "consistent with Table 2",
            "paper_rows": [], "verdicts": list(verdicts), "rules_disagree": []}


# (verdicts of each claim in `paper`, expected prefix, holds, testable): a claim holds
# when all its verdicts there hold; one whose verdicts all cannot be tested is left out;
# [Re] needs more than half.
TITLE_CASES = [
    ([[HOLDS], [HOLDS], [FAILS]], REPRODUCED, 2, 3),
    ([[HOLDS], [FAILS]], NOT_REPRODUCED, 1, 2),
    ([[HOLDS, FAILS], [HOLDS]], NOT_REPRODUCED, 1, 2),       # a settling rule fails
    ([[HOLDS], [UNTESTABLE, UNTESTABLE], [UNTESTABLE]], REPRODUCED, 1, 1),
    ([[HOLDS, UNTESTABLE], [FAILS]], NOT_REPRODUCED, 0, 2),  # untestable under one rule
]


@pytest.mark.parametrize("claim_verdicts, prefix, holds, testable", TITLE_CASES)
def test_the_title_follows_the_stated_rule(claim_verdicts, prefix, holds, testable):
    claims = [claim(f"c{i}", *(verdict("paper", v, rule=f"r{j}") for j, v in enumerate(vs)),
                    verdict("other", HOLDS))
              for i, vs in enumerate(claim_verdicts)]
    assert claim_tally(claims, "paper") == {"scenario": "paper", "holds": holds,
                                            "testable": testable}
    assert title_prefix(claims, "paper") == prefix


def test_no_testable_claim_has_no_title_prefix():
    claims = [claim("c0", verdict("paper", UNTESTABLE)), claim("c1", verdict("other", HOLDS))]
    with pytest.raises(ValueError, match="no claim of the paper can be tested in scenario 'paper'"):
        title_prefix(claims, "paper")


#: The audit's description of Figure 8 (dascs_repro.audit.figure_descriptions), cut short.
FIGURE_8 = {
    "number": 8, "caption": "Time responses of synchronization errors for SMRAC and DASCS.",
    "stem": "fig08_sync_errors_both", "plots": "synchronization errors ε_i (eps1..eps6)",
    "statements": [
        {"quote": "Figure 8 shows ... (actuator lengths, q_i)", "location": "p. 3",
         "names": ["synchronization error", "actuator length"],
         "quantity_verdict": "names the actuator length too", "behaviour": None},
        {"quote": "much smaller", "location": "p. 3", "names": [],
         "quantity_verdict": "names none of the paper's quantities",
         "behaviour": {"test": "SMRAC / DASCS at least 3.498", "verdict": FAILS,
                       "detail": "Ratios: eps1 mean 1.34."}}]}


@pytest.fixture
def results(tmp_path):
    """A synthetic results folder: Table 2 of two rows (one controller not in the paper),
    two claims, three findings, a comparison pair and a calibration record."""
    folder = tmp_path / "results"
    folder.mkdir()
    pd.DataFrame({
        "quantity": ["X", "qe1"], "unit": ["mm", "mm"],
        "SMRAC_max_paper": ["4.6", "6.2"], "SMRAC_max_ours": [1.38594643, 0.61643803],
        "SMRAC_max_ratio": [0.30129270, 0.09942549],
        "SMRAC_mean_paper": ["0.508", "0.379"], "SMRAC_mean_ours": [0.11674157, 0.07617872],
        "SMRAC_mean_ratio": [0.22980625, 0.20099925],
        "DASCS_max_paper": ["0.9602", "3.0340"], "DASCS_max_ours": [1.18679658, 0.53044238],
        "DASCS_max_ratio": [1.23598894, 0.17483269],
        "DASCS_mean_paper": ["0.0226", "0.0988"], "DASCS_mean_ours": [0.08357983, 0.04782728],
        "DASCS_mean_ratio": [3.69822279, 0.48408179],
        "PID_max_ours": [2.44, 1.23], "PID_mean_ours": [0.89, 0.49],
    }).to_csv(folder / "table2_paper.csv", index=False)
    conditions = {"paper": {"duration": 10.0, "payload": {"mass": 40.0, "time": 3.0},
                            "sensor_noise": None, "scenario": "paper",
                            "controllers": {"DASCS": {"common_gains": {"k0": 11133.0},
                                                      "controller_config": {"type": "dascs",
                                                                            "alpha": 5.0}}},
                            "setup": [{"key": "plant.platform.mass", "paper": "4.92 kg",
                                       "ours": 4.92, "same": True}]}}
    comparison = {"conditions": "On the paper scenario.", "source": "docs/comparison_front.csv",
                  "current": False, "delay_kind": "first-order actuator lag", "margin": "lag",
                  "pairs": {"DASCS against SMRAC": {"first": ["DASCS"], "other": ["SMRAC"],
                            "verdicts": [
                                {"gain_margin": 1.0, "delay_margin_s": 0.0005, "measure": "ATE",
                                 "first_best_mm": 0.0335161, "first_family": "DASCS",
                                 "first_candidate": 12, "other_best_mm": 0.0477151,
                                 "other_family": "SMRAC", "other_candidate": 12,
                                 "ratio": 1.42365, "verdict": "better"},
                                {"gain_margin": 1.0, "delay_margin_s": 0.0005, "measure": "MTE",
                                 "first_best_mm": 0.494453, "first_family": "DASCS",
                                 "first_candidate": 4, "other_best_mm": 0.430952,
                                 "other_family": "SMRAC", "other_candidate": 12,
                                 "ratio": 0.871574, "verdict": "worse"}]}}}
    claims = {"claims": [claim("ate-ratio", verdict("paper", FAILS, ratio=1.593)),
                         claim("mean-lower", verdict("paper", HOLDS))],
              "conditions": conditions, "comparison": comparison,
              "passed_checks": [{"id": "a"}, {"id": "b"}],
              "unchecked": {"statements": [{"figures": [8], "quote": "in red and blue",
                                            "why": "a property of the image only"}]},
              "figure_descriptions": [FIGURE_8]}
    (folder / "claims.json").write_text(json.dumps(claims))
    findings = [
        {"id": "UNSTATED-duration", "kind": "unstated_parameter", "severity": "major",
         "location": "Section 4.2", "paper_value": "not stated",
         "expected_value": "simulated duration",
         "detail": "Needed by Table 2; the paper gives no value. Our choice: config/config.yaml "
                   "scenarios.paper.duration. Major: the averages depend on it."},
        {"id": "EQ5-sign", "kind": "equation", "severity": "minor", "location": "eq. (5)",
         "paper_value": "", "expected_value": "", "detail": "A sign."},
        {"id": "CLAIM-x", "kind": "internal", "severity": "major", "location": "Section 5",
         "paper_value": "", "expected_value": "",
         "detail": "The paper claims x in eq. (3). It does not follow."},
    ]
    (folder / "audit.json").write_text(json.dumps(findings))
    (folder / "calibration.json").write_text(json.dumps({
        "objective": "RMS of log(ours / paper)", "best_residual": 0.93997369,
        "within_goal": 23, "goal": {"max": 2.0, "mean": 1.5}, "history": [{}, {}, {}], "seed": 7,
        "budget": {"coarse": 2, "local": 1, "scan_per_direction": 0},
        "ratios": {"DASCS_max": {"X": 2.8, "Y": 0.5}, "SMRAC_max": {"X": 1.0}},
        "best": {"alpha": 2.1476636, "initial_condition": "desired"}}))
    figure = tmp_path / "paper_figures" / "paper" / "fig08_sync_errors_both.png"
    figure.parent.mkdir(parents=True)
    figure.write_bytes(b"")
    return tmp_path


def inputs(root, **changes):
    """The arguments of gather_article_data for the folder ``results`` made."""
    return dict(scenario="paper", table2=root / "results" / "table2_paper.csv",
                  claims_json=root / "results" / "claims.json",
                  audit_json=root / "results" / "audit.json",
                  figures=[root / "paper_figures" / "paper" / "fig08_sync_errors_both.png"],
                  metadata_yaml=ROOT / "metadata.yaml",
                  calibrations={"tables": root / "results" / "calibration.json"},
                  compared_with_paper=True, root=root) | changes


def gather(root, **changes):
    return gather_article_data(**inputs(root, **changes))


def test_table2_cells_are_the_papers_as_printed_and_ours_to_three_digits(results):
    table = gather(results)["table2"]
    assert table["controllers"] == ["SMRAC", "DASCS"]          # the PID is not the paper's
    assert table["statistics"] == ["max", "mean"]
    qe1 = table["rows"][1]
    assert (qe1["quantity"], qe1["unit"]) == ("qe1", "mm")
    # order: max (SMRAC, DASCS), then mean (SMRAC, DASCS)
    assert qe1["cells"][1] == {"paper": "3.0340", "ours": "0.530", "ratio": "0.175"}
    assert qe1["cells"][3] == {"paper": "0.0988", "ours": "0.0478", "ratio": "0.484"}


def test_a_table_without_the_paper_columns_shows_ours_only(results):
    table_path = results / "results" / "table2_paper.csv"
    table = pd.read_csv(table_path)
    table[[c for c in table.columns if c.endswith("_ours") or c in ("quantity", "unit")]] \
        .to_csv(table_path, index=False)
    data = gather(results, compared_with_paper=False)
    assert data["compared_with_paper"] is False
    assert data["table2"]["controllers"] == ["SMRAC", "DASCS"]
    assert data["table2"]["rows"][0]["cells"][0] == {"paper": "–", "ours": "1.39", "ratio": "–"}


def test_the_title_counts_and_the_claims_verdicts(results):
    data = gather(results)
    assert data["title"] == ("[¬Re] Decentralized Adaptive Control of Closed-Kinematic "
                             "Chain Mechanism Manipulators")
    assert data["tally"] == {"scenario": "paper", "holds": "1", "testable": "2"}
    # metadata.yaml's abstract, its lines joined
    assert data["abstract"].startswith("A reproduction of Section 4 of 'Decentralized")
    assert "\n" not in data["abstract"] and "  " not in data["abstract"]
    ratio_claim = data["claims"][0]
    assert ratio_claim["verdicts"][0]["ratios"] == ["qe1 1.593"]
    assert data["not_reproduced"]["claims"] == [
        {"id": "ate-ratio", "statement": "ate-ratio holds", "why": f"verdict: {FAILS}"}]
    assert data["not_reproduced"]["unchecked"] == [
        {"quote": "in red and blue", "why": "a property of the image only"}]


def test_the_audit_counts_the_major_ones_and_the_unstated_choices(results):
    audit = gather(results)["audit"]
    assert (audit["total"], audit["passed_checks"]) == ("3", "2")
    assert audit["by_severity"] == {"minor": "1", "major": "2"}
    assert {"kind": "equation", "minor": "1", "major": "0"} in audit["by_kind"]
    assert [m["id"] for m in audit["major"]] == ["UNSTATED-duration", "CLAIM-x"]
    assert audit["major"][1]["detail"] == "The paper claims x in eq. (3)."
    assert audit["unstated"] == [{"id": "UNSTATED-duration", "severity": "major",
                                  "missing": "simulated duration",
                                  "choice": "Our choice: config/config.yaml "
                                            "scenarios.paper.duration."}]


def test_the_conditions_of_the_headline_scenario(results):
    conditions = gather(results)["conditions"]
    assert conditions["settings"] == [{"key": "duration", "value": "10"},
                                      {"key": "payload", "value": "mass 40, time 3"},
                                      {"key": "sensor_noise", "value": "none"}]
    assert conditions["controllers"] == [{"name": "DASCS", "type": "dascs", "own": "alpha 5",
                                          "common": "k0 1.113e+04"}]
    assert conditions["setup"] == [{"key": "plant.platform.mass", "paper": "4.92 kg",
                                    "ours": "4.92", "same": "yes"}]
    assert conditions["leakage"] == ""    # no leakage: the paper's laws as they are


def test_the_other_scenarios_are_told_by_how_they_differ(results):
    assert gather(results)["scenarios"] == []       # the headline scenario only
    path = results / "results" / "claims.json"
    claims = json.loads(path.read_text())
    other = json.loads(json.dumps(claims["conditions"]["paper"]))
    other["sample_period"] = 0.002
    dascs = other["controllers"]["DASCS"]
    dascs["controller_config"]["alpha"] = 2.5
    dascs["common_gains"]["k1"] = 100.0
    claims["conditions"]["paper_calibrated"] = other
    claims["conditions"]["paper_again"] = claims["conditions"]["paper"]
    # a setting only the headline has, and a controller it runs that another does not
    fewer = json.loads(json.dumps(claims["conditions"]["paper"]))
    del fewer["duration"], fewer["controllers"]["DASCS"]
    claims["conditions"]["paper_fewer"] = fewer
    path.write_text(json.dumps(claims))
    assert gather(results)["scenarios"] == [
        {"name": "paper_calibrated",
         "differs": "sample_period 0.002; DASCS: alpha 2.5, other shared gains (k1)"},
        {"name": "paper_again", "differs": "nothing"},
        {"name": "paper_fewer", "differs": "duration none; no DASCS run"}]


def test_a_leakage_the_paper_does_not_have_is_named(results):
    path = results / "results" / "claims.json"
    claims = json.loads(path.read_text())
    claims["conditions"]["paper"]["controllers"]["DASCS"]["common_gains"]["leakage"] = {
        "a": 3.0, "c": 0.0, "k0": 0.1}
    # a fixed-gain controller shares no gains
    claims["conditions"]["paper"]["controllers"]["PID"] = {
        "common_gains": None, "controller_config": {"type": "pid", "kp": 1.0}}
    path.write_text(json.dumps(claims))
    assert gather(results)["conditions"]["leakage"] == "a 3, k0 0.1"   # the nonzero rates


def test_each_figure_is_set_beside_the_papers_sentences_and_our_run(results):
    (figure,) = gather(results)["figures"]
    assert figure["number"] == "8"
    assert figure["caption"] == "Time responses of synchronization errors for SMRAC and DASCS."
    assert figure["plots"] == "synchronization errors ε_i (eps1..eps6)"
    assert figure["path"] == "/paper_figures/paper/fig08_sync_errors_both.png"
    what, much = figure["statements"]
    assert what == {"quote": "Figure 8 shows ... (actuator lengths, q_i)",
                    "quantity": "names the actuator length too", "test": "–", "verdict": "–",
                    "detail": ""}
    assert much == {"quote": "much smaller", "quantity": "names none of the paper's quantities",
                    "test": "SMRAC / DASCS at least 3.498", "verdict": FAILS,
                    "detail": "Ratios: eps1 mean 1.34."}


def test_a_described_figure_without_our_image_keeps_its_words(results):
    (figure,) = gather(results, figures=[])["figures"]
    assert figure["path"] is None and len(figure["statements"]) == 2


def test_the_animation_still_and_the_numbers_of_its_caption(results):
    still = results / "results" / "animation" / "platform_circle_still.png"
    data = gather(results, animation={"still": still, "magnification": 50, "time": 3.25,
                                      "controllers": ["SMRAC", "DASCS"]})
    assert data["animation"] == {"path": "/results/animation/platform_circle_still.png",
                                 "magnification": "50", "time": "3.25",
                                 "controllers": ["SMRAC", "DASCS"]}
    assert gather(results)["animation"] is None


def test_a_figure_that_is_not_the_papers_is_refused(results):
    other = results / "paper_figures" / "paper" / "context_baseline.png"
    other.write_bytes(b"")
    with pytest.raises(ValueError, match="context_baseline.png: not one of the paper's figures"):
        gather(results, figures=[other])


def test_the_comparison_verdicts_carry_their_margins_and_ratios(results):
    comparison = gather(results)["comparison"]
    # a run whose margins are not this code's (a lag, the growth check) is provisional
    assert comparison["caveat"] == SUPERSEDED_CAVEAT and "Provisional" in SUPERSEDED_CAVEAT
    assert comparison["margin"] == "lag"
    (pair,) = comparison["pairs"]
    assert pair["measures"] == ["ATE", "MTE"]
    (row,) = pair["rows"]
    assert (row["gain_margin"], row["delay_margin_ms"]) == ("1.00", "0.500")
    # each measure's own pick, named by family and candidate
    assert row["cells"][0] == {"verdict": "better", "ratio": "1.42",
                               "first": "0.0335 (DASCS 12)", "other": "0.0477 (SMRAC 12)"}
    assert row["cells"][1]["first"] == "0.494 (DASCS 4)"
    # the delay margins after it with the same cells join its row; one that differs not
    path = results / "results" / "claims.json"
    claims = json.loads(path.read_text())
    verdicts = claims["comparison"]["pairs"]["DASCS against SMRAC"]["verdicts"]
    for delay, ratio in ((0.001, 1.42365), (0.002, 1.42365), (0.003, 2.0)):
        verdicts += [{**v, "delay_margin_s": delay, "ratio": ratio if i == 0 else v["ratio"]}
                     for i, v in enumerate(verdicts[:2])]
    path.write_text(json.dumps(claims))
    (pair,) = gather(results)["comparison"]["pairs"]
    assert [r["delay_margin_ms"] for r in pair["rows"]] == ["0.500–2.00", "3.00"]
    assert pair["rows"][1]["cells"][0]["ratio"] == "2.00"


def test_a_side_without_a_candidate_at_the_margins_prints_no_value(results):
    path = results / "results" / "claims.json"
    claims = json.loads(path.read_text())
    verdicts = claims["comparison"]["pairs"]["DASCS against SMRAC"]["verdicts"]
    verdicts[0].update(verdict="untested", ratio=None, other_best_mm=None,
                       other_family=None, other_candidate=None)
    path.write_text(json.dumps(claims))
    (pair,) = gather(results)["comparison"]["pairs"]
    cell = pair["rows"][0]["cells"][0]
    assert (cell["verdict"], cell["ratio"], cell["other"]) == ("untested", "–", "–")
    assert cell["first"] == "0.0335 (DASCS 12)"


def test_a_comparison_measured_as_this_code_measures_is_not_provisional(results):
    path = results / "results" / "claims.json"
    claims = json.loads(path.read_text())
    claims["comparison"].update(current=True, margin="delay",
                                delay_kind="transport delay of the commanded force")
    path.write_text(json.dumps(claims))
    comparison = gather(results)["comparison"]
    assert (comparison["caveat"], comparison["margin"]) == ("", "delay")


def test_without_a_comparison_run_there_is_no_comparison(results):
    path = results / "results" / "claims.json"
    claims = json.loads(path.read_text())
    claims["comparison"] = None
    path.write_text(json.dumps(claims))
    assert gather(results)["comparison"] is None


def test_the_calibration_record(results):
    (record,) = gather(results)["calibrations"]
    assert {k: record[k] for k in ("name", "residual", "within_goal", "values", "evaluations",
                                   "seed")} \
        == {"name": "tables", "residual": "0.940", "within_goal": "23", "values": "3",
            "evaluations": "3", "seed": "7"}
    assert record["budget"] == "coarse 2, local 1, scan_per_direction 0"
    assert record["goal"] == {"max": "2.00", "mean": "1.50"}
    assert record["best"][0] == {"key": "alpha", "value": "2.148"}


def test_the_data_file_is_written_as_json(results, tmp_path):
    out = tmp_path / "article_data.json"
    write_article_data(out, **inputs(results))
    assert json.loads(out.read_text(encoding="utf-8")) == gather(results)


@pytest.mark.parametrize("value, text", [(0.0826, "0.0826"), ("0.08257", "0.0826"),
                                         (111.4, "111"), ("", "–"), (None, "–")])
def test_numbers_are_printed_to_three_significant_digits(value, text):
    assert number(value) == text


@pytest.mark.parametrize("latex, text", [
    (r"q_i for $i = 1, 2, \dots, 6$", "q_i for i = 1, 2, …, 6"),
    (r"after $t \geq 3.5$ s", "after t ≥ 3.5 s"),
    (r"$f: [0, \infty] \rightarrow \mathbb{R}$", "f: [0, ∞] → ℝ"),
    (r"\Lambda_i = \Lambda_{i-1} + \theta_B \text{ deg}", "Λ_i = Λ_(i-1) + θ_B deg"),
    (r"$q_{ei}(t)$", "q_ei(t)"),
    ("no markup at all", "no markup at all"),
])
def test_quotations_lose_their_latex_markup_not_their_words(latex, text):
    from dascs_repro.pipeline.article_data import readable
    assert readable(latex) == text
