"""Audit of the paper: its numbers, equations and claims (issue #5).

The paper's published numbers live as data under ``config/paper/``; the checks are
driven by those files. :func:`run_audit` returns findings (inconsistencies, in the
DESIGN.md format), passed checks and the Section 4.2 claims tested against our metrics;
:func:`write_audit` writes ``results/audit/paper_audit.{json,md}`` and ``paper_audit_claims.json``.
"""

from .records import AuditError
from .report import write_audit
from .runner import run_audit

__all__ = ["run_audit", "write_audit", "AuditError"]
