"""The entry point run_audit on the real paper data, and the written report."""

from __future__ import annotations

import json
import math
from collections import Counter

import numpy as np
import pandas as pd
import pytest

from conftest import PAPER_DIR, TABLE1_GEOMETRY
from dascs_repro.audit import AuditError, run_audit, write_audit
from dascs_repro.audit.records import KINDS
from dascs_repro.audit.report import audit_json
from dascs_repro.metrics import METRIC_COLUMNS, QUANTITIES, UNITS

GEOMETRY = TABLE1_GEOMETRY
#: Findings the audit must report on the real paper (the issue's list, each verified
#: against paper.md); the audit may report more.
EXPECTED_FINDINGS = {
    "ATE-DASCS-count", "ATE-DASCS-leg3-extra", "ASE-SMRAC-leg2-missing", "ASE-SMRAC-leg5-extra",
    "ATE-percent-leg3", "ATE-percent-leg6", "DUP-table2-DASCS_max-0.9329", "UNIT-table2-eps",
    "CONTRADICTION-dascs_settling_after_payload", "CONTRADICTION-axis_of_alpha",
    "NOTATION-b-frame", "INDEX-Delta-star", "EQ22-X-coefficient-r2c2", "EQ-convergence-constant",
    "EQ13-literal-coupling", "EQ28-29-literal-layout", "EQ-feedback-term", "EQ-barbalat-lemma",
    "UNSTATED-alpha", "UNSTATED-beta", "UNSTATED-Q", "UNSTATED-sample-time", "UNSTATED-duration",
    "UNSTATED-piston-mass", "UNSTATED-payload-application", "UNSTATED-solver",
}
#: Checks that must pass on the real paper.
EXPECTED_PASSED = {"PHYS-platform-Izz", "PHYS-platform-Ixx", "EQ41-closed-form",
                   "EQ16-error-equation", "EQ14-identity-consistent-reading",
                   "MTE-DASCS-vs-table", "ASE-DASCS-vs-table", "AGREE-payload_time"}


@pytest.fixture(scope="module")
def audit():
    return run_audit(PAPER_DIR, {}, GEOMETRY, 3.0)


def metrics_table(level: float) -> pd.DataFrame:
    table = {"quantity": list(QUANTITIES), "unit": [UNITS[q] for q in QUANTITIES]}
    table.update({c: np.full(len(QUANTITIES), level) for c in METRIC_COLUMNS[2:-2]})
    table.update(settled=False, settling_time=math.nan)
    return pd.DataFrame(table, columns=list(METRIC_COLUMNS))


def test_real_paper_findings_and_passed_checks(audit):
    ids = {f["id"] for f in audit["findings"]}
    assert EXPECTED_FINDINGS <= ids
    assert EXPECTED_PASSED <= {p["id"] for p in audit["passed_checks"]}
    assert not ids & {p["id"] for p in audit["passed_checks"]}


def test_findings_follow_the_design_contract(audit):
    keys = {"id", "kind", "location", "paper_value", "expected_value", "detail", "severity"}
    for finding in audit["findings"]:
        assert set(finding) == keys and finding["kind"] in KINDS
    order = [(KINDS.index(f["kind"]), f["id"]) for f in audit["findings"]]
    assert order == sorted(order)


def test_without_metrics_every_claim_cannot_be_tested(audit):
    assert {c["verdict"] for c in audit["claims"]} == {"cannot be tested"}
    assert not [f for f in audit["findings"] if f["kind"] == "reproduction"]


def test_written_report_is_byte_identical_across_runs(audit, tmp_path):
    again = run_audit(PAPER_DIR, None, GEOMETRY, 3.0)
    names = ("paper_audit.json", "paper_audit.md", "paper_audit_claims.json")
    first = write_audit(audit, *(tmp_path / "a" / n for n in names))
    second = write_audit(again, *(tmp_path / "b" / n for n in names))
    for one, two in zip(first, second):
        assert one.read_bytes() == two.read_bytes()
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == sorted(names)
    # DESIGN.md: paper_audit.json is the list of findings; claims go beside it.
    assert json.loads(first[0].read_text(encoding="utf-8")) == audit["findings"]
    claims = json.loads(first[2].read_text(encoding="utf-8"))
    assert [c["id"] for c in claims["claims"]] == [c["id"] for c in audit["claims"]]
    assert len(claims["passed_checks"]) == len(audit["passed_checks"])


def test_json_floats_are_canonical():
    text = audit_json({"claims": [{"x": 0.1 + 0.2, "y": math.inf, "z": np.float32(2.5),
                                   "n": np.int64(3), "b": np.bool_(True)}]})
    assert json.loads(text) == {"claims": [{"b": True, "n": 3, "x": 0.3, "y": "inf", "z": 2.5}]}


def test_markdown_sections_and_counts(audit, tmp_path):
    _, md, _ = write_audit(audit, tmp_path / "a.json", tmp_path / "a.md", tmp_path / "c.json")
    text = md.read_text(encoding="utf-8")
    counts = Counter(f["kind"] for f in audit["findings"])
    for kind in KINDS:
        assert f"| {kind} | {counts[kind]} |" in text
        assert f"### {kind} ({counts[kind]})" in text
    for heading in ("## Summary", "## Claims of Section 4.2", "## Passed checks"):
        assert heading in text
    assert "0 holds, 0 does not hold, 12 cannot be tested" in text


def test_claims_with_metrics_and_reproduction_findings():
    metrics = {"DASCS": metrics_table(5.0), "SMRAC": metrics_table(1.0)}
    result = run_audit(PAPER_DIR, metrics, GEOMETRY, 3.0)
    by_id = {c["id"]: c for c in result["claims"]}
    assert by_id["max-errors-lower"]["verdict"] == "does not hold"
    assert "REPRO-max-errors-lower" in {f["id"] for f in result["findings"]}


def test_literal_layout_runs_enter_the_equation_finding():
    extra = {"literal_layout": {"DASCS": metrics_table(12.0)}}
    result = run_audit(PAPER_DIR, {}, GEOMETRY, 3.0, extra=extra)
    layout = next(f for f in result["findings"] if f["id"] == "EQ28-29-literal-layout")
    assert "Simulated: DASCS: max |X, Y, Z| 12 mm (X), max |q_e| 12 mm (qe1)" in layout["detail"]


def test_unknown_extra_is_rejected():
    with pytest.raises(AuditError, match="unknown key.*literal_layout"):
        run_audit(PAPER_DIR, {}, GEOMETRY, 3.0, extra={"other": {}})


def test_metrics_without_quantity_column_are_rejected():
    with pytest.raises(AuditError, match="metrics of DASCS lack the column 'quantity'"):
        run_audit(PAPER_DIR, {"DASCS": pd.DataFrame({"max_abs": [1.0]})}, GEOMETRY, 3.0)
