"""The claims of paper Sections 4.2 and 5 (claims.yaml), on the paper's numbers and ours.

A claim is tested on the paper's own Table 2 where it has the numbers; a contradiction
there is a finding of the paper (``derived_claim``). It is then tested on every scenario
we compare with the paper, under each settling rule if it is about settling. Those
verdicts speak only of our runs ("holds here", "does not reproduce here", "cannot be
tested") and carry the conditions they were measured under (:mod:`.conditions`).
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from dascs_repro.audit.claims.claim_checks import TESTS, ratio_bounds
from dascs_repro.audit.claims.conditions import scenario_settings
from dascs_repro.audit.claims.runs import indexed_runs
from dascs_repro.audit.paper_data import PaperData
from dascs_repro.audit.records import (
    PAPER_VERDICTS,
    VERDICTS,
    ClaimResult,
    ClaimVerdict,
    Finding,
    format_number,
    format_value,
)

__all__ = ["evaluate_claims"]

#: Claim keys that name a controller the claim reads.
_CONTROLLER_KEYS = ("lower", "higher", "numerator", "denominator", "controller")


def evaluate_claims(paper: PaperData, runs: Mapping[str, Mapping[str, pd.DataFrame]],
                    conditions: Mapping[str, dict], rules: Mapping[str, dict]
                    ) -> tuple[list[ClaimResult], list[Finding]]:
    """Verdict of every claim on the paper's numbers and on each scenario's runs.

    Parameters
    ----------
    runs : mapping of scenario to (mapping of controller to DataFrame)
        Metrics tables (:func:`dascs_repro.analysis.metrics.read_metrics`); a missing controller,
        row or column makes the rows that need it "cannot be tested".
    conditions : mapping of scenario to dict
        :func:`.conditions.run_conditions` of each scenario in ``runs``.
    rules : mapping of str to dict
        :func:`.conditions.settling_rules`.

    Returns
    -------
    claims : list of ClaimResult
        In claims.yaml order; verdicts by scenario (``runs`` order), then rule.
    findings : list of Finding
        ``derived_claim`` for each claim the paper's own Table 2 contradicts.

    Notes
    -----
    A verdict is "holds here" when every row holds, "does not reproduce here" when a
    row fails, and "cannot be tested" when no row fails but some row lacks a number.
    """
    tables = {scenario: indexed_runs(metrics, scenario) for scenario, metrics in runs.items()}
    claims, findings = [], []
    for spec in paper.claims["claims"]:
        test = TESTS[spec["test"]]
        paper_rows = test.paper(paper, spec)
        paper_verdict = _paper_verdict([r["ok"] for r in paper_rows])
        verdicts = [_verdict(paper, spec, scenario, tables[scenario], conditions[scenario],
                             rule_name, rules.get(rule_name))
                    for scenario in tables
                    for rule_name in (rules if test.uses_settling else [None])]
        disagree = [s for s in tables
                    if len({v.verdict for v in verdicts if v.scenario == s}) > 1]
        claims.append(ClaimResult(spec["id"], spec["location"], spec["statement"],
                                  spec["reading"], spec["threshold_reason"], paper_verdict,
                                  paper_rows, verdicts, disagree))
        failing = [r for r in paper_rows if r["ok"] is False]
        if failing:
            findings.append(Finding(
                f"CLAIM-{spec['id']}", "derived_claim", spec["location"], spec["statement"],
                "; ".join(_row_text(r, "paper") for r in failing),
                f"The paper's own Table 2 contradicts the claim ({spec['reading']}).", "minor"))
    return claims, findings


def _verdict(paper, spec, scenario, tables, conditions, rule_name, rule) -> ClaimVerdict:
    rows = TESTS[spec["test"]].ours(paper, spec, tables, rule)
    oks = [r["ok"] for r in rows]
    verdict = (VERDICTS[1] if False in oks else VERDICTS[0] if oks and all(oks)
               else VERDICTS[2])
    controllers = sorted({spec[k] for k in _CONTROLLER_KEYS if k in spec})
    measured = {
        "scenario": scenario,
        "settings": scenario_settings(conditions),
        "settling_rule": None if rule is None else {"name": rule_name,
                                                    "description": rule["description"]},
        "controllers": {c: conditions["controllers"].get(c, "no run") for c in controllers},
    }
    return ClaimVerdict(scenario, rule_name, verdict,
                        _detail(paper, spec, rows, tables, controllers), measured, rows,
                        _criterion(paper, spec))


def _paper_verdict(oks: list) -> str:
    if False in oks:
        return PAPER_VERDICTS[1]
    if oks and all(oks):
        return PAPER_VERDICTS[0]
    return PAPER_VERDICTS[2]


def _detail(paper, spec, rows, tables, controllers) -> str:
    """What a verdict compared, and why it could not be tested or failed."""
    parts = []
    missing = [c for c in controllers if c not in tables]
    if missing:
        parts.append(f"no metrics for {', '.join(missing)}")
    untested = [r["quantity"] for r in rows if r["ok"] is None]
    if untested and not missing:
        parts.append(f"no finite value for {', '.join(dict.fromkeys(untested))}")
    criterion = _criterion(paper, spec)
    if criterion:   # a settling bound with the statement it comes from
        parts.append(f"needs {criterion}" + (f" ({spec['bound']})"
                                             if spec["test"] == "settling_within" else ""))
    failing = [r for r in rows if r["ok"] is False]
    if failing:
        parts.append(f"failing ({len(failing)} of {len(rows)} rows): "
                     + "; ".join(_row_text(r, "ours") for r in failing))
    return "; ".join(parts) + "." if parts else "all rows compared."


def _criterion(paper, spec) -> str:
    """What every row must show for the claim to hold, briefly: a ratio's bounds, a
    settling time's, a convergence test's (its negation for a claim that an error does not
    converge, ``expected: false``); "" for the other tests, whose statement says it (lower
    on every row, settled or not)."""
    if spec["test"] == "ratio":
        low, high = ratio_bounds(paper, spec)
        return (f"ratio ≥ {format_number(low)}" if high == float("inf")
                else f"ratio {format_number(low)}–{format_number(high)}")
    if spec["test"] == "settling_within":
        return f"≤ {paper.printed(spec['bound'])} s after the payload"
    if spec["test"] == "converges":
        tail = spec.get("max_tail_ratio")
        if spec["expected"]:
            band, trend, either = "within", f"tail ratio ≤ {tail}", " or "
        else:
            band, trend, either = "outside", f"tail ratio > {tail}", " and "
        band = f"last envelope {band} the absolute band"
        return {"band": band, "trend": trend, "either": band + either + trend}[spec["criterion"]]
    return ""


def _row_text(row: dict, side: str) -> str:
    values = ", ".join(f"{k} {format_value(v)}" for k, v in row[side].items())
    return f"{row['quantity']} {row['metric']}: {values}"
