"""The audit's entry point: every check on the paper data, and the claims on our runs."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from . import consistency, equations, physics, statements
from .claims import check_setup, evaluate_claims, summarize_runs
from .paper_data import load_paper
from .records import KINDS, AuditError, Finding, PassedCheck

__all__ = ["EXTRA_KEYS", "run_audit"]

#: Keys ``extra`` may hold: ``literal_layout`` maps controller name to the metrics of a
#: pipeline scenario run with the literal joint layout of eqs. (28)-(29).
EXTRA_KEYS = ("literal_layout",)


def run_audit(paper_dir: Path, metrics: Mapping[str, pd.DataFrame] | None,
              geometry_config: dict, payload_time: float, extra: dict | None = None) -> dict:
    """Audit the paper against itself, its equations and our runs.

    Parameters
    ----------
    paper_dir : Path
        The paper data, ``config/paper`` (see its README.md).
    metrics : mapping of str to DataFrame, or None
        Metrics of the paper scenario by controller (``DASCS``, ``SMRAC``), as
        :func:`dascs_repro.metrics.read_metrics` returns them. Empty or None: every claim
        "cannot be tested".
    geometry_config : dict
        The ``plant.geometry`` block of the pipeline config (Table 1 dimensions, m and
        deg); the equation checks build both joint layouts from it.
    payload_time : float
        Time (s) our paper scenario applies the payload; compared with the paper's 3 s.
    extra : dict, optional
        ``{"literal_layout": {controller: metrics or failure message}}``: runs of the
        literal reading of eqs. (28)-(29) (:mod:`dascs_repro.probe`), summarized in that
        equation finding; a string value is the reason the run failed.

    Returns
    -------
    dict
        ``findings`` (dicts of :class:`~dascs_repro.audit.records.Finding`, sorted by
        kind in :data:`~dascs_repro.audit.records.KINDS` order, then id),
        ``passed_checks`` (sorted by check family, then id) and ``claims`` (in
        claims.yaml order).

    Raises
    ------
    AuditError
        Unusable paper data or arguments (unknown ``extra`` key, missing geometry key),
        or two checks reporting the same id.
    """
    paper = load_paper(paper_dir)
    extra = dict(extra or {})
    unknown = sorted(set(extra) - set(EXTRA_KEYS))
    if unknown:
        raise AuditError(f"extra has unknown key(s) {', '.join(unknown)}; allowed: "
                         f"{', '.join(EXTRA_KEYS)}")
    literal_runs = extra.get("literal_layout")
    simulated = None
    if literal_runs:
        completed = {c: m for c, m in literal_runs.items() if not isinstance(m, str)}
        failed = {c: m for c, m in literal_runs.items() if isinstance(m, str)}
        simulated = " ".join(([summarize_runs(completed)] if completed else [])
                             + [f"{c}: the simulation failed ({msg})." for c, msg in
                                sorted(failed.items())])
        if metrics:
            simulated += f" Paper scenario, configured layout: {summarize_runs(metrics)}"
    results = [
        *consistency.check_text_vs_table(paper), *consistency.check_counts(paper),
        *consistency.check_derived(paper), *consistency.check_duplicates(paper),
        *consistency.check_units(paper), *physics.check_physics(paper),
        *statements.check_statements(paper), *statements.check_restatements(paper),
        *statements.check_index_ranges(paper), *statements.check_needed_parameters(paper),
        *equations.check_identities(paper), *equations.check_command_identity(paper),
        *equations.check_joint_layout(paper, geometry_config, simulated),
        *equations.check_inverse_kinematics(paper, geometry_config),
        *equations.check_reference_model(paper),
        *check_setup(paper, geometry_config, payload_time),
    ]
    claims, claim_findings = evaluate_claims(paper, metrics or {})
    findings = [r for r in results if isinstance(r, Finding)] + claim_findings
    passed = [r for r in results if isinstance(r, PassedCheck)]
    _require_unique(findings, "finding")
    _require_unique(passed, "passed check")
    findings.sort(key=lambda f: (KINDS.index(f.kind), f.id))
    passed.sort(key=lambda p: (p.check, p.id))
    return {"findings": [f.as_dict() for f in findings],
            "passed_checks": [p.as_dict() for p in passed],
            "claims": [c.as_dict() for c in claims]}


def _require_unique(records, what: str) -> None:
    seen = set()
    for record in records:
        if record.id in seen:
            raise AuditError(f"two checks report the {what} id {record.id!r}")
        seen.add(record.id)
