"""Records the audit produces: findings, passed checks and tested claims.

A finding is one inconsistency, in the DESIGN.md audit contract
``{id, kind, location, paper_value, expected_value, detail, severity}``. Checks that
pass are kept too (a :class:`PassedCheck`), so the report shows what was verified.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

__all__ = [
    "KINDS", "SEVERITIES", "VERDICTS", "AuditError", "Finding", "PassedCheck",
    "ClaimResult", "format_number", "format_value",
]

#: Finding kinds (DESIGN.md), in report order.
KINDS = ("text_vs_table", "derived_claim", "internal", "equation", "unstated_parameter",
         "reproduction")
#: Finding severities: ``major`` changes what a reproduction computes or concludes.
SEVERITIES = ("minor", "major")
#: Verdicts of a claim tested against our runs.
VERDICTS = ("holds", "does not hold", "cannot be tested")
#: Significant digits of numbers written into finding and check texts.
TEXT_DIGITS = 4


class AuditError(ValueError):
    """Paper data, metrics or arguments the audit cannot use; the message says which."""


@dataclass(frozen=True)
class Finding:
    """One inconsistency of the paper, or one claim our runs do not reproduce."""

    id: str
    kind: str
    location: str
    paper_value: str
    expected_value: str
    detail: str
    severity: str

    def __post_init__(self):
        if self.kind not in KINDS:
            raise AuditError(f"finding {self.id}: kind {self.kind!r} is not one of {KINDS}")
        if self.severity not in SEVERITIES:
            raise AuditError(
                f"finding {self.id}: severity {self.severity!r} is not one of {SEVERITIES}")

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class PassedCheck:
    """A check that found the paper consistent; ``check`` names the check family."""

    id: str
    check: str
    location: str
    detail: str

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class ClaimResult:
    """A Section 4.2 claim with its verdict on the paper's numbers and on ours.

    ``rows`` hold the compared numbers, one dict per quantity and metric with keys
    ``quantity, metric, unit_paper, unit_ours, paper, paper_ok, ours, ok``; ``paper`` and
    ``ours`` map a controller (or ``ratio``, ``bound``, ``settled``...) to a value, and
    ``paper_ok``/``ok`` say whether the row holds (None: cannot be tested).
    """

    id: str
    location: str
    statement: str
    reading: str
    paper_verdict: str
    verdict: str
    detail: str
    rows: list[dict] = field(default_factory=list)

    def __post_init__(self):
        for name in ("verdict", "paper_verdict"):
            value = getattr(self, name)
            if value not in VERDICTS:
                raise AuditError(f"claim {self.id}: {name} {value!r} is not one of {VERDICTS}")

    def as_dict(self) -> dict:
        return asdict(self)


def format_number(value: float, digits: int = TEXT_DIGITS) -> str:
    """``value`` with ``digits`` significant digits for texts; ``nan``/``inf`` spelled out."""
    value = float(value)
    if not math.isfinite(value):
        return str(value)
    return f"{value:.{digits}g}"


def format_value(value) -> str:
    """A number, flag or string of a claim row for texts; ``n/a`` for None."""
    if value is None:
        return "n/a"
    if isinstance(value, bool | str):
        return str(value)
    return format_number(value)
