"""The audit's entry point: the paper's consistency, then its claims on our runs."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from dascs_repro.analysis.comparison_claims import committed_comparison
from dascs_repro.analysis.probe import read_probe
from dascs_repro.audit.claims.conditions import run_conditions, settling_rules
from dascs_repro.audit.claims.evaluation import evaluate_claims
from dascs_repro.audit.claims.runs import summarize_runs, where_maxima_occur
from dascs_repro.audit.figure_descriptions import describe_figures
from dascs_repro.audit.paper import (
    consistency,
    equations,
    figures,
    physics,
    reasoning,
    statements,
    unit_readings,
)
from dascs_repro.audit.paper_data import load_paper
from dascs_repro.audit.records import KINDS, AuditError, Finding, PassedCheck
from dascs_repro.audit.report import write_audit

__all__ = ["EXTRA_KEYS", "PAPER_SCENARIO", "CALIBRATION_RECORD", "run_audit", "audit_files"]

#: Keys ``extra`` may hold: ``literal_layout`` maps controller name to the metrics of the
#: paper scenario run with the literal joint layout of eqs. (28)-(29); ``calibration`` is
#: the calibration record (docs/calibration_record.json, :mod:`dascs_repro.search.calibration`),
#: reported as it is in part 3; ``comparison`` the fair comparison's verdicts
#: (:func:`dascs_repro.analysis.comparison_claims.comparison_claims`), reported in part 4 and
#: the claims file as claims of this reproduction.
EXTRA_KEYS = ("literal_layout", "calibration", "comparison")
#: The scenario that reproduces Section 4.2 (docs/data-contracts.md); the literal-layout
#: probe runs it.
PAPER_SCENARIO = "paper"
#: The calibration record the audit reports, relative to the repository.
CALIBRATION_RECORD = "docs/calibration_record.json"


def run_audit(paper_dir: Path, runs: Mapping[str, Mapping[str, pd.DataFrame]] | None = None,
              run_configs: Mapping[str, Mapping[str, dict]] | None = None,
              metrics_settings: Mapping | None = None, extra: dict | None = None) -> dict:
    """Audit the paper against itself and its equations, and test its claims on our runs.

    Parameters
    ----------
    paper_dir : Path
        The paper data, ``config/paper`` (see its README.md).
    runs : mapping of scenario to (mapping of controller to DataFrame), optional
        Metrics of each scenario compared with the paper, as
        :func:`dascs_repro.analysis.metrics.read_metrics` returns them. None or empty: no claim
        verdicts.
    run_configs : mapping of scenario to (mapping of controller to dict), optional
        ``run_config`` of each run's metadata; required for every scenario of ``runs``,
        because each verdict carries its gains.
    metrics_settings : mapping, optional
        The config's ``metrics`` block (the settling rules); required with ``runs``.
    extra : dict, optional
        ``{"literal_layout": {controller: metrics or failure message}}``: runs of the
        literal reading of eqs. (28)-(29) (:mod:`dascs_repro.analysis.probe`), quoted in the
        finding that the joint layout is unstated; a string value is the reason the run
        failed. ``{"calibration": record}``: part 3 of the report, and the evidence its
        scans and choices give for the unstated parameters that name them
        (:func:`~dascs_repro.audit.paper.statements.calibration_evidence`).
        ``{"comparison": claims}``: the fair comparison's verdicts, part 4.

    Returns
    -------
    dict
        ``findings``: the paper's inconsistencies (dicts of
        :class:`~dascs_repro.audit.records.Finding`, by kind in
        :data:`~dascs_repro.audit.records.KINDS` order, then id); ``passed_checks`` (by
        check family, then id); ``unchecked``: what the transcription cannot check
        (:func:`~dascs_repro.audit.paper.figures.unchecked_statements`); ``claims``
        (claims.yaml order); ``conditions``
        (per scenario), ``settling_rules`` and ``maxima`` (per scenario, where each
        Table 2 maximum occurs); ``figure_descriptions``: the paper's sentences about
        Figures 8-14 beside our figures of the paper scenario
        (:func:`~dascs_repro.audit.figure_descriptions.describe_figures`; every
        behaviour "cannot be tested" without its runs); ``calibration`` and
        ``comparison`` (``extra``'s, or None).

    Raises
    ------
    AuditError
        Unusable paper data or arguments (unknown ``extra`` key, runs without their run
        configs or metrics settings), or two checks reporting the same id.
    """
    paper = load_paper(paper_dir)
    runs = dict(runs or {})
    run_configs = dict(run_configs or {})
    extra = dict(extra or {})
    unknown = sorted(set(extra) - set(EXTRA_KEYS))
    if unknown:
        raise AuditError(f"extra has unknown key(s) {', '.join(unknown)}; allowed: "
                         f"{', '.join(EXTRA_KEYS)}")
    lacking = [s for s in runs if s not in run_configs]
    if lacking:
        raise AuditError(f"no run configs for scenario(s) {', '.join(lacking)}: every claim "
                         "verdict carries the gains it was measured with")
    if runs and metrics_settings is None:
        raise AuditError("metrics settings are needed with runs: they define the settling rules")
    evidence = _merge_evidence(
        equations.joint_layout_evidence(
            paper, _literal_layout_text(extra.get("literal_layout"), runs.get(PAPER_SCENARIO))),
        statements.calibration_evidence(paper, extra.get("calibration")))
    results = [
        *consistency.check_lists(paper), *consistency.check_counts(paper),
        *consistency.check_duplicates(paper), *consistency.check_leg_outliers(paper),
        *figures.check_figures(paper),
        *unit_readings.check_units(paper), *physics.check_physics(paper),
        *statements.check_statements(paper), *statements.check_restatements(paper),
        *statements.check_index_ranges(paper),
        *statements.check_needed_parameters(paper, evidence),
        *reasoning.check_reasoning(paper),
        *equations.check_identities(paper), *equations.check_command_identity(paper),
        *equations.check_inverse_kinematics(paper), *equations.check_reference_model(paper),
    ]
    rules = settling_rules(metrics_settings) if runs else {}
    conditions = {s: run_conditions(paper, run_configs[s]) for s in runs}
    claims, claim_findings = evaluate_claims(paper, runs, conditions, rules)
    findings = [r for r in results if isinstance(r, Finding)] + claim_findings
    passed = [r for r in results if isinstance(r, PassedCheck)]
    _require_unique(findings, "finding")
    _require_unique(passed, "passed check")
    findings.sort(key=lambda f: (KINDS.index(f.kind), f.id))
    passed.sort(key=lambda p: (p.check, p.id))
    return {"findings": [f.as_dict() for f in findings],
            "passed_checks": [p.as_dict() for p in passed],
            "unchecked": figures.unchecked_statements(paper),
            "claims": [c.as_dict() for c in claims],
            "conditions": conditions,
            "settling_rules": rules,
            "maxima": {s: where_maxima_occur(metrics) for s, metrics in runs.items()},
            "figure_descriptions": describe_figures(paper, claims, runs.get(PAPER_SCENARIO),
                                                    PAPER_SCENARIO),
            "calibration": extra.get("calibration"),
            "comparison": extra.get("comparison")}


def audit_files(paper_dir: str | os.PathLike, runs: Mapping, run_configs: Mapping,
                metrics_settings: Mapping | None, outputs, *, probe=None, calibration=None,
                comparison=None, settings: Mapping | None = None) -> tuple[Path, Path, Path]:
    """The audit of the pipeline's files, written: what rule ``audit`` runs, and
    :func:`dascs_repro.pipeline.front_page.summary_of_baselines` with the baselines.

    Parameters
    ----------
    paper_dir : path-like
        ``config/paper``.
    runs, run_configs, metrics_settings
        As :func:`run_audit` takes them.
    outputs : (path-like, path-like, path-like)
        ``paper_audit.json``, ``paper_audit.md`` and ``paper_audit_claims.json``
        (:func:`~dascs_repro.audit.report.write_audit`).
    probe : path-like, optional
        ``results/audit/literal_layout_probe.json``
        (:func:`~dascs_repro.analysis.probe.read_probe`): ``extra["literal_layout"]``.
    calibration : path-like, optional
        The calibration record (:data:`CALIBRATION_RECORD`): ``extra["calibration"]``.
    comparison : path-like, optional
        The comparison's committed table, read under ``settings`` (the config's
        ``comparison`` and ``margins``,
        :func:`~dascs_repro.analysis.comparison_claims.committed_comparison`):
        ``extra["comparison"]``.
    """
    extra = {}
    if probe is not None:
        extra["literal_layout"] = read_probe(probe)
    if calibration is not None:
        extra["calibration"] = json.loads(Path(calibration).read_text())
    found = committed_comparison(settings, comparison) if comparison is not None else None
    if found:
        extra["comparison"] = found
    result = run_audit(Path(paper_dir), runs, run_configs, metrics_settings, extra)
    return write_audit(result, *outputs)


def _literal_layout_text(literal_runs, paper_runs) -> str | None:
    """What the literal-layout probe gave, beside the configured layout's runs."""
    if not literal_runs:
        return None
    completed = {c: m for c, m in literal_runs.items() if not isinstance(m, str)}
    failed = {c: m for c, m in literal_runs.items() if isinstance(m, str)}
    text = " ".join(([summarize_runs(completed)] if completed else [])
                    + [f"{c}: the simulation failed ({msg})." for c, msg in sorted(failed.items())])
    if paper_runs:
        text += f" Paper scenario, configured layout: {summarize_runs(paper_runs)}"
    return text


def _merge_evidence(*sources: dict[str, str]) -> dict[str, str]:
    """Evidence texts by finding id; texts for one id are joined in order."""
    merged: dict[str, str] = {}
    for source in sources:
        for key, text in source.items():
            merged[key] = f"{merged[key]} {text}" if key in merged else text
    return merged


def _require_unique(records, what: str) -> None:
    seen = set()
    for record in records:
        if record.id in seen:
            raise AuditError(f"two checks report the {what} id {record.id!r}")
        seen.add(record.id)
