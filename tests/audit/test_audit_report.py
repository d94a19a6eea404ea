"""The entry point run_audit on the real paper data, the written report, and the README.

The paper's findings go to paper_audit.json (docs/data-contracts.md), our verdicts with
their conditions to paper_audit_claims.json; the Markdown keeps the two apart, and the
README's audit counts are the audit's own.
"""

from __future__ import annotations

import json
import math
import re
from collections import Counter

import numpy as np
import pandas as pd
import pytest

from audit_helpers import metrics_table, run_configs
from conftest import PAPER_DIR, ROOT
from dascs_repro.audit.claims.runs import read_runs
from dascs_repro.audit.records import AuditError
from dascs_repro.audit.report import write_audit
from dascs_repro.audit.runner import run_audit
from dascs_repro.audit.records import KINDS, SEVERITIES
from dascs_repro.audit.report import audit_json, audit_markdown
from dascs_repro.analysis.metrics import write_metrics

#: Findings the audit must report on the real paper (issues #5, #18 and #27, each verified
#: against paper.md); the audit may report more.
EXPECTED_FINDINGS = {
    "ATE-DASCS-vs-table", "ASE-SMRAC-vs-table", "UNIT-eps-mm",
    "AMBIGUOUS-dascs_settling_after_payload", "CONTRADICTION-axis_of_alpha", "NOTATION-b-frame",
    "INDEX-Delta-star", "EQ22-X-coefficient", "EQ-convergence-constant", "EQ13-literal-coupling",
    "EQ-feedback-term", "EQ-barbalat-lemma", "EQ5-sign", "EQ-convergence-citations",
    "EQ-convergence-boundedness", "NOTATION-undefined-e", "NOTATION-reused-alpha-beta-gamma",
    "NOTATION-reused-f", "NOTATION-reused-Q", "NOTATION-reused-lambda", "SECTION5-with-and-without",
    "UNSTATED-duration", "UNSTATED-payload-application", "UNSTATED-joint-layout",
    "UNSTATED-initial-velocity",
    # issue #27: claims not examined before, the figures' descriptions, merged findings
    "CLAIM-global-convergence", "CLAIM-computational-efficiency",
    "CLAIM-uncertainties-and-disturbances", "CLAIM-cause-of-improvement",
    "EQ25-lyapunov-derivative", "EQ16-constant-inertia-disturbance",
    "NOTATION-undefined-Delta-star", "FIG6-caption-vs-text", "FIG7-caption-vs-text",
    "FIG13-14-much-smaller", "UNSTATED-controller-gains", "UNSTATED-leg-mass-properties",
    "UNSTATED-time-discretization", "UNSTATED-software-release", "UNSTATED-actuator-model",
}
#: One defect, one finding: ids the audit reported before for the same defect twice or
#: three times, or for what is not a defect of the paper (issues #18 and #27).
RETIRED = {"ASE-SMRAC-leg2-missing", "ASE-SMRAC-leg5-extra", "ATE-DASCS-count",
           "ATE-DASCS-leg3-extra", "UNIT-table2-eps", "UNIT-ASE-DASCS", "UNIT-ASE-SMRAC",
           "EQ22-X-coefficient-r1c2", "EQ22-X-coefficient-r2c2",
           "CONTRADICTION-dascs_settling_after_payload", "EQ28-29-literal-layout",
           "UNSTATED-initial-pose",
           # issue #27
           "ATE-percent-leg3", "ATE-percent-leg6", "DUP-table2-DASCS_max-0.9329",
           "CLAIM-global-from-one-run", "UNSTATED-alpha", "UNSTATED-beta", "UNSTATED-Q",
           "UNSTATED-initial-gains", "UNSTATED-adaptation-rates", "UNSTATED-piston-mass",
           "UNSTATED-leg-inertias", "UNSTATED-sample-time", "UNSTATED-solver"}
#: Even granularity (issue #27): one unstated-parameter finding per part of the model or
#: the experiment that the paper leaves open, however many symbols it involves.
UNSTATED = {"UNSTATED-controller-gains", "UNSTATED-smrac-settings",
            "UNSTATED-time-discretization", "UNSTATED-duration", "UNSTATED-software-release",
            "UNSTATED-leg-mass-properties", "UNSTATED-payload-application",
            "UNSTATED-initial-velocity", "UNSTATED-joint-layout", "UNSTATED-actuator-model",
            "UNSTATED-friction", "UNSTATED-gravity", "UNSTATED-error-statistics",
            "UNSTATED-settling-criterion"}
#: Severities issue #27 re-graded against the rubric (and the merged findings').
SEVERITY = {"UNSTATED-actuator-model": "major", "UNSTATED-payload-application": "minor",
            "UNSTATED-time-discretization": "major", "UNSTATED-settling-criterion": "major",
            "UNSTATED-controller-gains": "major", "UNSTATED-leg-mass-properties": "major",
            "CLAIM-global-convergence": "major", "CLAIM-computational-efficiency": "minor"}
#: Checks that must pass on the real paper.
EXPECTED_PASSED = {"PHYS-platform-Izz", "PHYS-platform-Ixx", "EQ41-closed-form",
                   "EQ16-error-equation", "EQ14-identity-consistent-reading",
                   "MTE-DASCS-vs-table", "ASE-DASCS-vs-table", "AGREE-payload_time",
                   "UNIT-eps-reading", "ATE-percent-values", "DUP-table2-DASCS_max",
                   "FIG8-much-smaller", "FIG11-12-better", "FIG13-14-farther",
                   "FIG1-caption-vs-text"}
NAMES = ("paper_audit.json", "paper_audit.md", "paper_audit_claims.json")


@pytest.fixture(scope="module")
def audit():
    return run_audit(PAPER_DIR)


@pytest.fixture(scope="module")
def with_runs(config):
    runs = {"paper": {"DASCS": metrics_table(1.0, True, 0.4, settled_abs=False),
                      "SMRAC": metrics_table(3.7, False)}}
    return run_audit(PAPER_DIR, runs, {"paper": run_configs(config)}, config["metrics"])


def test_real_paper_findings_and_passed_checks(audit):
    ids = {f["id"] for f in audit["findings"]}
    assert EXPECTED_FINDINGS <= ids
    assert not ids & RETIRED
    assert EXPECTED_PASSED <= {p["id"] for p in audit["passed_checks"]}
    assert not ids & {p["id"] for p in audit["passed_checks"]}
    assert {i for i in ids if i.startswith("UNSTATED-")} == UNSTATED
    severity = {f["id"]: f["severity"] for f in audit["findings"]}
    assert {i: severity[i] for i in SEVERITY} == SEVERITY


def test_the_one_leg_far_from_the_others_is_dascs_mean_eps1(audit):
    """Of Table 2's 48 leg values, one is below a quarter of its other legs' mean:
    DASCS's mean eps1 (0.0021 against 0.0117-0.0211), noted as a question, not a finding."""
    outliers = {p["id"]: p["detail"] for p in audit["passed_checks"]
                if p["check"] == "leg_outliers"}
    assert set(outliers) == {f"OUTLIER-table2-{c}"
                             for c in ("SMRAC_max", "DASCS_max", "SMRAC_mean", "DASCS_mean")}
    named = {i for i, detail in outliers.items() if detail.startswith("row ")}
    assert named == {"OUTLIER-table2-DASCS_mean"}
    assert outliers["OUTLIER-table2-DASCS_mean"].startswith(
        "row eps1 ('ε_1 (mm)'), 0.0021, is 0.134 of the mean of the other 5 legs' (0.01564) "
        "(0.021 would be 1.34 of it)")
    assert "; row" not in outliers["OUTLIER-table2-DASCS_mean"]


def test_merged_findings_carry_every_place(audit):
    """One defect, one finding: the stray 0.988 and the 321 % it gave; 'global' in all
    four places; 'bounded from (9)' in the boundedness gap only."""
    by_id = {f["id"]: f for f in audit["findings"]}
    ate = by_id["ATE-DASCS-vs-table"]
    assert "paragraph 5, sentence 'In other words, the ATEs of SMRAC are 383%" in ate["location"]
    assert ate["paper_value"].endswith("; ATE-percent leg 3: 321%")
    assert "0.0988 (text ATE-DASCS value 3, 0.988 × 10^-1)" in ate["detail"]
    assert by_id["CLAIM-global-convergence"]["location"].count("; ") == 3
    assert "(9) and its derivative" not in by_id["EQ-convergence-citations"]["paper_value"]
    assert "bounded from (9)" not in by_id["EQ-convergence-citations"]["location"]
    assert "from (9)" in by_id["EQ-convergence-boundedness"]["paper_value"]
    passed = {p["id"]: p for p in audit["passed_checks"]}
    assert "leg 6: 395, computed from the text's own 0.34" in passed["ATE-percent-values"]["detail"]


def test_calibration_evidence_enters_part_1(audit):
    """With the calibration record the re-graded findings quote their evidence (the lag
    scan for the actuators, the sample periods); without it they stand on the paper."""
    record = json.loads((ROOT / "docs" / "calibration_record.json").read_text())
    result = run_audit(PAPER_DIR, extra={"calibration": record})
    by_id = {f["id"]: f for f in result["findings"]}
    assert "lag (calibrated 0.00117), moved alone: x0.8 failed; x1.25 failed" in \
        by_id["UNSTATED-actuator-model"]["detail"]
    assert "0.004: 37 evaluations, 37 failed, none succeeded" in \
        by_id["UNSTATED-time-discretization"]["detail"]
    assert "Calibration evidence" not in {f["id"]: f for f in audit["findings"]}[
        "UNSTATED-actuator-model"]["detail"]
    assert [f["id"] for f in result["findings"]] == [f["id"] for f in audit["findings"]]


def test_findings_follow_the_design_contract_and_are_the_papers_only(audit, with_runs):
    keys = {"id", "kind", "location", "paper_value", "expected_value", "detail", "severity"}
    for finding in audit["findings"]:
        assert set(finding) == keys and finding["kind"] in KINDS
    assert "reproduction" not in KINDS
    order = [(KINDS.index(f["kind"]), f["id"]) for f in audit["findings"]]
    assert order == sorted(order)
    # Runs add verdicts, never findings: the paper's findings do not depend on our runs.
    assert with_runs["findings"] == audit["findings"]


def test_without_runs_there_are_no_verdicts(audit):
    assert audit["claims"] and all(c["verdicts"] == [] for c in audit["claims"])
    assert audit["conditions"] == {} and audit["maxima"] == {}


def test_written_report_is_byte_identical_across_runs(audit, tmp_path):
    again = run_audit(PAPER_DIR, None)
    first = write_audit(audit, *(tmp_path / "a" / n for n in NAMES))
    second = write_audit(again, *(tmp_path / "b" / n for n in NAMES))
    for one, two in zip(first, second):
        assert one.read_bytes() == two.read_bytes()
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == sorted(NAMES)
    # docs/data-contracts.md: paper_audit.json is the list of findings; claims go beside it.
    assert json.loads(first[0].read_text(encoding="utf-8")) == audit["findings"]


def test_claims_file_holds_verdicts_with_conditions(with_runs, tmp_path, config):
    _, _, claims_path = write_audit(with_runs, *(tmp_path / n for n in NAMES))
    claims = json.loads(claims_path.read_text(encoding="utf-8"))
    assert set(claims) == {"claims", "conditions", "settling_rules", "maxima", "passed_checks",
                           "unchecked", "comparison", "figure_descriptions"}
    settle = next(c for c in claims["claims"] if c["id"] == "dascs-legs-settle")
    assert [(v["settling_rule"], v["verdict"]) for v in settle["verdicts"]] == [
        ("relative", "holds here"), ("absolute", "does not reproduce here")]
    gains = settle["verdicts"][0]["conditions"]["controllers"]["DASCS"]
    assert gains["controller_config"]["alpha"] == config["controllers"]["DASCS"]["alpha"]
    assert claims["conditions"]["paper"]["payload"]["time"] == 3.0
    assert all(s["same"] for s in claims["conditions"]["paper"]["setup"])
    assert claims["maxima"]["paper"][0] == {"quantity": "X", "controller": "DASCS",
                                            "max_abs": 1.0, "unit": "mm", "t_max": 3.01,
                                            "phase": "payload"}


def test_json_floats_are_canonical():
    text = audit_json({"claims": [{"x": 0.1 + 0.2, "y": math.inf, "z": np.float32(2.5),
                                   "n": np.int64(3), "b": np.bool_(True)}]})
    assert json.loads(text) == {"claims": [{"b": True, "n": 3, "x": 0.3, "y": "inf", "z": 2.5}]}


def test_markdown_keeps_the_two_parts_apart(with_runs, tmp_path):
    _, md, _ = write_audit(with_runs, *(tmp_path / n for n in NAMES))
    text = md.read_text(encoding="utf-8")
    part1, part2 = text.split("## Part 2: the paper's claims in our runs")
    counts = Counter((f["kind"], f["severity"]) for f in with_runs["findings"])
    for kind in KINDS:
        row = [counts[(kind, s)] for s in SEVERITIES]
        assert f"| {kind} | " + " | ".join(map(str, row)) + f" | {sum(row)} |" in part1
    assert "holds here" not in part1 and "does not reproduce here" in part2
    assert "| dascs-legs-settle |" in part2
    assert "relative: holds here; absolute: does not reproduce here" in part2
    assert "Where the settling rules give different verdicts: dascs-legs-settle (paper)" in part2
    assert "### Where the maxima of Table 2 occur" in part2
    assert "In all: 0 at the start, 30 at the payload, 0 in steady motion, of 30." in part2
    # What the transcription cannot check is said in part 1, statement by statement.
    assert "### What the transcription cannot check" in part1
    assert "has every caption but none of the fourteen images" in part1
    assert "'for the DASCS and the SMRAC, indicated in red and blue, respectively'" in part1
    # The conditions are tables, one row per condition, not one-line JSON.
    conditions = part2[part2.index("### Conditions"):part2.index("Settling rules:")]
    assert max(len(line) for line in conditions.splitlines()) < 200
    assert "| actuator lag (s) | none (ideal force actuators) |" in conditions
    assert "| gain | DASCS | SMRAC |" in conditions
    assert "| controller_config.beta | 1 | – |" in conditions or \
        "| controller_config.beta |" in conditions
    assert "{" not in conditions


def test_readme_counts_are_the_audits(audit):
    """README's audit sentence states the paper's findings by severity and by kind."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    findings = audit["findings"]
    severity = Counter(f["severity"] for f in findings)
    kinds = Counter(f["kind"] for f in findings)
    expected = (f"{len(findings)} inconsistencies of the paper, {severity['major']} major "
                f"and {severity['minor']} minor: " + ", ".join(
                    f"{kinds[k]} {k.replace('_', ' ')}" for k in KINDS))
    assert expected in " ".join(readme.split())


def test_runs_need_their_run_configs_and_metrics_settings(config):
    runs = {"paper": {"DASCS": metrics_table(1.0, True, 0.4)}}
    with pytest.raises(AuditError, match="no run configs for scenario.*paper"):
        run_audit(PAPER_DIR, runs, {}, config["metrics"])
    with pytest.raises(AuditError, match="metrics settings"):
        run_audit(PAPER_DIR, runs, {"paper": run_configs(config)}, None)


def test_literal_layout_runs_enter_the_unstated_layout_finding():
    extra = {"literal_layout": {"DASCS": metrics_table(12.0, False), "SMRAC": "diverged at 0.1 s"}}
    result = run_audit(PAPER_DIR, extra=extra)
    layout = next(f for f in result["findings"] if f["id"] == "UNSTATED-joint-layout")
    assert ("Simulated on the literal reading: DASCS: max |X, Y, Z| 12 mm (X), max |q_e| 12 mm "
            "(qe1)") in layout["detail"]
    assert "SMRAC: the simulation failed (diverged at 0.1 s)." in layout["detail"]


def test_unknown_extra_is_rejected():
    with pytest.raises(AuditError, match="unknown key.*literal_layout"):
        run_audit(PAPER_DIR, extra={"other": {}})


def test_metrics_without_quantity_column_are_rejected(config):
    with pytest.raises(AuditError, match="metrics of paper/DASCS lack the column 'quantity'"):
        run_audit(PAPER_DIR, {"paper": {"DASCS": pd.DataFrame({"max_abs": [1.0]})}},
                  {"paper": run_configs(config, controllers=("DASCS",))}, config["metrics"])


def test_read_runs_pairs_metrics_with_run_configs(tmp_path, config):
    rc = run_configs(config, controllers=("DASCS",))["DASCS"]
    write_metrics(metrics_table(1.0, True, 0.4), tmp_path / "m.csv")
    (tmp_path / "m.json").write_text(json.dumps({"run_config": rc}))
    runs, configs = read_runs([("paper", "DASCS")], [tmp_path / "m.csv"], [tmp_path / "m.json"])
    assert list(runs["paper"]) == ["DASCS"] and configs["paper"]["DASCS"] == rc
    (tmp_path / "bad.json").write_text(json.dumps({"versions": {}}))
    with pytest.raises(AuditError, match=re.escape("lacks the key 'run_config'")):
        read_runs([("paper", "DASCS")], [tmp_path / "m.csv"], [tmp_path / "bad.json"])
    with pytest.raises(AuditError, match="1 runs but 0 metrics files"):
        read_runs([("paper", "DASCS")], [], [])


def test_the_calibration_record_is_part_3_with_every_value_against_the_goal():
    """Part 3 renders the record: its residual and goal count, each ratio marked when it
    misses the goal (here X's DASCS mean, 3x the paper's), the scans and the robustness."""
    quantities = ("X", "qe1")
    ratios = {"SMRAC_max": {"X": 1.9, "qe1": 0.6}, "SMRAC_mean": {"X": 1.2, "qe1": 0.9},
              "DASCS_max": {"X": 0.6, "qe1": 1.1}, "DASCS_mean": {"X": 3.0, "qe1": 0.7}}
    record = {"objective": "RMS of log(ours / paper)", "best_residual": 0.5,
              "goal": {"mean": 1.5, "max": 2.0}, "within_goal": 6, "ratios": ratios,
              "identifiability": {"beta": {"value": 29.2, "within_10_percent": [0.625, 1.0]}},
              "best": {"beta": 29.2},
              "history": [{"stage": "coarse", "point": {"beta": 3.0}, "residual": 10.0,
                           "ratios": None},
                          {"stage": "scan beta", "point": {"beta": 29.2 / 1.25},
                           "residual": 0.51, "ratios": {}},
                          {"stage": "scan beta", "point": {"beta": 29.2 / 1.6},
                           "residual": 0.6, "ratios": {}},
                          {"stage": "scan beta", "point": {"beta": 29.2 * 1.25},
                           "residual": 10.0, "ratios": None}],
              "robustness": {"DASCS": [{"member": "nominal", "rms_mm": 0.1, "failure": ""},
                                       {"member": "rest_start", "rms_mm": None,
                                        "failure": "solver failure after t = 0.2 s"}]}}
    result = run_audit(PAPER_DIR, extra={"calibration": record})
    text = audit_markdown(result)
    part = text[text.index("## Part 3"):]
    assert "R = 0.5000" in part and "6 of 60 values within the goal" in part
    rows = {line.split(" | ")[0].strip("| "): line for line in part.splitlines()
            if line.startswith("| ") and line.split(" | ")[0].strip("| ") in quantities}
    assert rows["X"].count("*") == 1 and "3 *" in rows["X"] and "*" not in rows["qe1"]
    assert ("| beta | 29.2 | 0.625 | 1 | x0.8: R 0.5100; x0.625: R 0.6000; x1.25: failed |"
            in part) and "1 of 3 steps failed" in part
    assert "| DASCS | rest_start | n/a | solver failure after t = 0.2 s |" in part
    assert "## Part 3" not in audit_markdown(run_audit(PAPER_DIR))
