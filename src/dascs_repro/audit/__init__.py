"""Audit of the paper: its numbers, equations and claims (issues #5, #18).

The paper's published numbers live as data under ``config/paper/``; the checks are
driven by those files. :func:`run_audit` returns the paper's findings (inconsistencies,
in the DESIGN.md format), passed checks, and the claims of Sections 4.2 and 5 tested on
our runs with the conditions they were measured under; :func:`write_audit` writes
``results/audit/paper_audit.{json,md}`` and ``paper_audit_claims.json``.
"""

from .records import AuditError
from .report import write_audit
from .runner import run_audit
from .runs import read_runs

__all__ = ["run_audit", "write_audit", "read_runs", "AuditError"]
