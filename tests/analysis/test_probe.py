"""Probe runs (dascs_repro.analysis.probe): a run whose failure is the finding records
its metrics or its failure, never a series, and says so in one console line."""
import copy

import pytest

from dascs_repro.analysis.probe import probe_run, probe_summary, read_probe, write_probe
from dascs_repro.config.resolve import run_config, with_joint_layout


def test_probe_summary_is_one_line_naming_the_outcome():
    failed = {"SMRAC": {"status": "failed", "detail": "solver failure"},
              "DASCS": {"status": "failed", "detail": "solver failure"}}
    line = probe_summary(failed, "logs/audit/literal_layout_probe.log")
    assert line == ("literal-layout probe: SMRAC, DASCS failed, as the audit expects "
                    "(UNSTATED-joint-layout); the runs' console output is in "
                    "logs/audit/literal_layout_probe.log")
    mixed = {"SMRAC": {"status": "completed", "metrics": []}, **{"DASCS": failed["DASCS"]}}
    line = probe_summary(mixed, "x.log")
    assert "DASCS failed" in line and "SMRAC completed" in line and "\n" not in line
    assert "no run" in probe_summary({}, "x.log")


def test_written_outcomes_read_back_as_metrics_or_the_failure(tmp_path):
    outcomes = {"SMRAC": {"status": "failed", "detail": "diverged at t = 0.1 s"},
                "DASCS": {"status": "completed", "metrics": [{"quantity": "X", "max_abs": 1.0}]}}
    write_probe(outcomes, tmp_path / "probe.json")
    back = read_probe(tmp_path / "probe.json")
    assert back["SMRAC"] == "diverged at t = 0.1 s"
    assert back["DASCS"].to_dict("records") == [{"max_abs": 1.0, "quantity": "X"}]


@pytest.mark.exudyn
def test_the_literal_joint_layout_fails_and_is_recorded_as_failed(config):
    """The printed reading of eqs. (28)-(29) diverges within 0.2 s (the audit's
    UNSTATED-joint-layout); the probe records the failure instead of raising."""
    short = copy.deepcopy(config)
    short["scenarios"]["paper"]["duration"] = 0.5
    rc = with_joint_layout(run_config(short, "paper", "SMRAC"), "literal")
    assert rc["plant"]["geometry"]["joint_layout"] == "literal"
    outcome = probe_run(rc, config["metrics"] | {"settling_reference": "absolute"})
    assert outcome["status"] == "failed" and "SMRAC" in outcome["detail"]
