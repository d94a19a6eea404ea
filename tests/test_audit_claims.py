"""Claims of Section 4.2 against synthetic metrics (dascs_repro.audit.claims)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from conftest import PAPER_DIR, TABLE1_GEOMETRY
from dascs_repro.audit import AuditError
from dascs_repro.audit.claims import check_setup, evaluate_claims, summarize_runs
from dascs_repro.audit.paper_data import load_paper
from dascs_repro.audit.records import Finding, PassedCheck
from dascs_repro.metrics import METRIC_COLUMNS, QUANTITIES, UNITS

GEOMETRY = TABLE1_GEOMETRY



def metrics_table(level: float, settled: bool, settling_time: float = math.nan,
                  eps_level: float | None = None) -> pd.DataFrame:
    """A metrics table (dascs_repro.metrics layout): every error statistic is ``level``,
    ``eps_level`` (default ``level``) for the eps rows."""
    levels = np.array([level if eps_level is None or not q.startswith("eps") else eps_level
                       for q in QUANTITIES])
    table = {"quantity": list(QUANTITIES), "unit": [UNITS[q] for q in QUANTITIES]}
    for column in METRIC_COLUMNS[2:-2]:
        table[column] = levels
    table["settled"] = np.full(levels.size, settled)
    table["settling_time"] = np.full(levels.size, settling_time if settled else math.nan)
    return pd.DataFrame(table, columns=list(METRIC_COLUMNS))


def verdicts(claims) -> dict[str, str]:
    return {c.id: c.verdict for c in claims}


def test_dascs_better_every_claim_holds(paper):
    # DASCS errors 3.5 times smaller (within 3.21-3.97 widened), eps 35 times (>= 10),
    # settled 0.4 s after the payload.
    metrics = {"DASCS": metrics_table(1.0, True, 0.4, eps_level=0.1),
               "SMRAC": metrics_table(3.5, False)}
    claims, findings = evaluate_claims(paper, metrics)
    assert set(verdicts(claims).values()) == {"holds"}
    assert not findings


def test_dascs_worse_comparisons_do_not_hold(paper):
    metrics = {"DASCS": metrics_table(3.5, False), "SMRAC": metrics_table(1.0, True, 0.2)}
    claims, findings = evaluate_claims(paper, metrics)
    v = verdicts(claims)
    for claim_id in ("max-errors-lower", "mean-errors-lower", "ate-ratio", "ase-much-smaller",
                     "dascs-legs-settle", "smrac-legs-fail-to-settle", "dascs-settles-in-5s",
                     "xyz-after-payload-lower", "better-with-and-without-payload"):
        assert v[claim_id] == "does not hold"
    repro = {f.id: f for f in findings if f.kind == "reproduction"}
    assert "REPRO-max-errors-lower" in repro
    assert "15 of 15 rows fail" in repro["REPRO-max-errors-lower"].detail


def test_settling_claims_use_the_stated_bounds(paper):
    # Settled 2 s after the payload: within "takes 5 s", not by "t >= 3.5 s" (0.5 s).
    metrics = {"DASCS": metrics_table(1.0, True, 2.0), "SMRAC": metrics_table(3.5, False)}
    v = verdicts(evaluate_claims(paper, metrics)[0])
    assert v["dascs-settles-in-5s"] == "holds"
    assert v["dascs-settles-by-3p5s"] == "does not hold"


def test_ratio_claim_outside_the_printed_range(paper):
    # SMRAC 20 times DASCS: DASCS is better everywhere, but not "3.2 to 4 times".
    metrics = {"DASCS": metrics_table(1.0, True, 0.4), "SMRAC": metrics_table(20.0, False)}
    claims, _ = evaluate_claims(paper, metrics)
    ate = next(c for c in claims if c.id == "ate-ratio")
    assert ate.verdict == "does not hold" and ate.paper_verdict == "holds"
    assert ate.rows[0]["ours"]["ratio"] == pytest.approx(20.0)
    assert ate.rows[0]["paper"]["SMRAC"] == "0.379"


def test_no_metrics_nothing_can_be_tested(paper):
    claims, findings = evaluate_claims(paper, {})
    assert set(verdicts(claims).values()) == {"cannot be tested"}
    assert all("no metrics for" in c.detail for c in claims)
    assert not findings


def test_nan_rows_cannot_be_tested_but_a_failing_row_decides(paper):
    dascs = metrics_table(1.0, True, 0.4)
    dascs.loc[dascs["quantity"] == "X", "max_abs"] = math.nan
    v = verdicts(evaluate_claims(paper, {"DASCS": dascs, "SMRAC": metrics_table(3.5, False)})[0])
    assert v["max-errors-lower"] == "cannot be tested"
    dascs.loc[dascs["quantity"] == "Y", "max_abs"] = 9.0
    v = verdicts(evaluate_claims(paper, {"DASCS": dascs, "SMRAC": metrics_table(3.5, False)})[0])
    assert v["max-errors-lower"] == "does not hold"


def test_settled_flags_read_from_csv_strings(paper):
    dascs = metrics_table(1.0, True, 0.4).astype({"settled": str})
    v = verdicts(evaluate_claims(paper, {"DASCS": dascs, "SMRAC": metrics_table(3.5, False)})[0])
    assert v["dascs-legs-settle"] == "holds"


def test_paper_verdicts_on_table2(paper):
    claims, findings = evaluate_claims(paper, {})
    by_id = {c.id: c for c in claims}
    assert by_id["max-errors-lower"].paper_verdict == "holds"
    assert by_id["max-errors-lower"].rows[0]["paper"] == {"DASCS": "0.9602", "SMRAC": "4.6"}
    assert by_id["dascs-legs-settle"].paper_verdict == "cannot be tested"
    assert not [f for f in findings if f.kind == "derived_claim"]


def test_setup_matches_table1_and_payload_time(paper):
    results = check_setup(paper, GEOMETRY, 3.0)
    assert all(isinstance(r, PassedCheck) for r in results)
    assert {r.id for r in results} >= {"SETUP-base_radius", "SETUP-payload_time"}


def test_setup_deviation_is_a_reproduction_finding(paper):
    results = check_setup(paper, {**GEOMETRY, "platform_radius": 0.3}, 2.0)
    found = {r.id: r for r in results if isinstance(r, Finding)}
    assert set(found) == {"SETUP-platform_radius", "SETUP-payload_time"}
    assert found["SETUP-payload_time"].expected_value == "2.0 s"


def test_setup_needs_every_mapped_key(paper):
    with pytest.raises(AuditError, match="home_height"):
        check_setup(paper, {k: v for k, v in GEOMETRY.items() if k != "home_height"}, 3.0)


def test_run_summary_names_the_worst_leg():
    table = metrics_table(1.0, False)
    table.loc[table["quantity"] == "qe4", "max_abs"] = 7.5
    summary = summarize_runs({"DASCS": table})
    assert "max |q_e| 7.5 mm (qe4)" in summary and "legs settled 0 of 6" in summary
