"""Records the audit produces: the paper's findings, passed checks, and our claim verdicts.

A finding is one inconsistency of the paper, in the audit contract of docs/data-contracts.md
``{id, kind, location, paper_value, expected_value, detail, severity}``; a defect seen in
several places is one finding whose ``location`` names them all. Checks that pass are
kept too (a :class:`PassedCheck`), so the report shows what was verified. A claim of the
paper tested on our runs is a :class:`ClaimResult`: it is never a finding, because a
claim that does not reproduce here is not evidence against the paper.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

from dascs_repro.text import significant

__all__ = [
    "KINDS", "SEVERITIES", "VERDICTS", "PAPER_VERDICTS", "AuditError", "Finding",
    "PassedCheck", "ClaimVerdict", "ClaimResult", "format_number", "format_value",
]

#: Kinds of the paper's findings, in report order. Our verdicts on the paper's claims
#: (paper vs this pipeline) are claims (``paper_audit_claims.json``), not findings.
KINDS = ("text_vs_table", "derived_claim", "internal", "equation", "unstated_parameter")
#: Severities (rubric in config/paper/README.md): ``major`` changes a conclusion of the
#: paper or blocks its reproduction; ``minor`` is a slip whose intent is clear.
SEVERITIES = ("minor", "major")
#: Verdicts of a claim in our runs; they speak of this reproduction only.
VERDICTS = ("holds here", "does not reproduce here", "cannot be tested")
#: Verdicts of a claim on the paper's own numbers (Table 2).
PAPER_VERDICTS = ("consistent with Table 2", "contradicted by Table 2", "not in Table 2")
#: Significant digits of numbers written into finding and check texts.
TEXT_DIGITS = 4


class AuditError(ValueError):
    """Paper data, metrics or arguments the audit cannot use; the message says which."""


@dataclass(frozen=True)
class Finding:
    """One inconsistency of the paper."""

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
class ClaimVerdict:
    """A claim's verdict on one scenario, under one settling rule (None: no settling).

    ``conditions`` says what it was measured under: the scenario, the settling rule and
    the gains of the controllers the claim reads. ``rows`` hold the compared numbers,
    one dict per quantity and metric with keys ``quantity, metric, unit, ours, ok``;
    ``ours`` maps a controller (or ``ratio``, ``settled``...) to a value and ``ok`` says
    whether the row holds (None: cannot be tested). ``criterion`` is what every row must
    show for the verdict to hold, briefly ("" where the statement says it, as "lower on
    every row").
    """

    scenario: str
    settling_rule: str | None
    verdict: str
    detail: str
    conditions: dict
    rows: list[dict] = field(default_factory=list)
    criterion: str = ""

    def __post_init__(self):
        if self.verdict not in VERDICTS:
            raise AuditError(f"verdict {self.verdict!r} is not one of {VERDICTS}")


@dataclass(frozen=True)
class ClaimResult:
    """A claim of Section 4.2 (or 5): its verdict on the paper's numbers and on our runs.

    ``paper_rows`` are the compared Table 2 numbers (keys ``quantity, metric, unit,
    paper, ok``); ``verdicts`` one :class:`ClaimVerdict` per scenario and settling rule;
    ``rules_disagree`` the scenarios where the settling rules give different verdicts.
    """

    id: str
    location: str
    statement: str
    reading: str
    threshold_reason: str
    paper_verdict: str
    paper_rows: list[dict]
    verdicts: list[ClaimVerdict]
    rules_disagree: list[str] = field(default_factory=list)

    def __post_init__(self):
        if self.paper_verdict not in PAPER_VERDICTS:
            raise AuditError(f"claim {self.id}: paper verdict {self.paper_verdict!r} is not "
                             f"one of {PAPER_VERDICTS}")

    def as_dict(self) -> dict:
        return asdict(self)


def format_number(value: float, digits: int = TEXT_DIGITS) -> str:
    """``value`` with ``digits`` significant digits for texts, in Python's general format
    (trailing zeros dropped, scientific notation from ``digits`` integer digits on);
    ``nan``/``inf`` spelled out."""
    return significant(float(value), digits, scientific=(-4, digits), trailing_zeros=False)


def format_value(value) -> str:
    """A number, flag or string of a claim row for texts; ``n/a`` for None."""
    if value is None:
        return "n/a"
    if isinstance(value, bool | str):
        return str(value)
    return format_number(value)
