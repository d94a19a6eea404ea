"""Write the audit: deterministic JSON for machines, Markdown for people.

Both files render the dict :func:`dascs_repro.audit.run_audit` returns. The JSON has
sorted keys and floats rounded to :data:`JSON_DIGITS` significant digits (non-finite
ones as strings), so two runs on the same inputs are byte-identical.
"""

from __future__ import annotations

import json
import math
import os
from collections import Counter
from decimal import Decimal
from pathlib import Path

import numpy as np

from ..atomic import atomic_output
from .records import KINDS, VERDICTS, format_value

__all__ = ["JSON_DIGITS", "audit_json", "audit_markdown", "write_audit"]

#: Significant digits of floats in the JSON file.
JSON_DIGITS = 6
#: Claim-row values shown without the row's unit.
_UNITLESS = ("ratio", "settled")


def write_audit(result: dict, json_path: str | os.PathLike, md_path: str | os.PathLike,
                claims_path: str | os.PathLike) -> tuple[Path, Path, Path]:
    """Write the audit: findings, report, claims; each file atomically.

    ``json_path`` holds the list of findings (the DESIGN.md contract of
    ``results/audit/paper_audit.json``), ``claims_path`` the claims with their verdicts
    and the passed checks, ``md_path`` all of it for people. Each file is written to a
    temporary file beside it and renamed onto it (:func:`dascs_repro.atomic.atomic_output`),
    so a crash leaves no partial file. Returns the three paths.
    """
    paths = (Path(json_path), Path(md_path), Path(claims_path))
    texts = (audit_json(result["findings"]), audit_markdown(result),
             audit_json({"claims": result["claims"], "passed_checks": result["passed_checks"]}))
    for path, text in zip(paths, texts):
        path.parent.mkdir(parents=True, exist_ok=True)
        with atomic_output(path) as tmp:
            tmp.write_text(text, encoding="utf-8")
    return paths


def audit_json(result) -> str:
    """The audit as canonical JSON text (sorted keys, fixed float precision)."""
    return json.dumps(_canonical(result), sort_keys=True, indent=2, ensure_ascii=False) + "\n"


def audit_markdown(result: dict) -> str:
    """The audit for people: summary, findings by kind, claims, passed checks."""
    findings, claims, passed = result["findings"], result["claims"], result["passed_checks"]
    counts = Counter(f["kind"] for f in findings)
    verdicts = Counter(c["verdict"] for c in claims)
    lines = ["# Paper audit", "",
             "Findings are inconsistencies of the paper (or claims our runs do not reproduce);",
             "checks that passed are listed at the end.", "", "## Summary", "",
             "| kind | findings |", "|---|---|"]
    lines += [f"| {kind} | {counts[kind]} |" for kind in KINDS]
    lines += [f"| **total** | **{len(findings)}** |", "",
              "Claims of Section 4.2 in our runs: "
              + ", ".join(f"{verdicts[v]} {v}" for v in VERDICTS) + ".",
              f"Passed checks: {len(passed)}.", "", "## Findings", ""]
    for kind in KINDS:
        of_kind = [f for f in findings if f["kind"] == kind]
        lines += [f"### {kind} ({len(of_kind)})", ""]
        if not of_kind:
            lines += ["None.", ""]
            continue
        lines += _table(("id", "severity", "location", "paper", "expected", "detail"),
                        [(f["id"], f["severity"], f["location"], f["paper_value"],
                          f["expected_value"], f["detail"]) for f in of_kind])
    lines += ["## Claims of Section 4.2", "",
              "Verdicts on the paper's own numbers (Table 2, where it has them) and on our",
              "runs. The paper's ε rows (printed \"mm\") are compared with our 1000·ε.", ""]
    lines += _table(("id", "claim", "on the paper's numbers", "in our runs", "detail"),
                    [(c["id"], c["statement"], c["paper_verdict"], c["verdict"], c["detail"])
                     for c in claims])
    for claim in claims:
        lines += [f"### {claim['id']}: {claim['verdict']}", "", f"{claim['statement']}. "
                  f"Location: {claim['location']}. Test: {claim['reading']}.", ""]
        lines += _table(("quantity", "metric", "paper", "holds (paper)", "ours", "holds (ours)"),
                        [(r["quantity"], r["metric"], _values(r["paper"], r["unit_paper"]),
                          _ok(r["paper_ok"]), _values(r["ours"], r["unit_ours"]), _ok(r["ok"]))
                         for r in claim["rows"]])
    lines += ["## Passed checks", ""]
    lines += _table(("id", "check", "location", "detail"),
                    [(p["id"], p["check"], p["location"], p["detail"]) for p in passed])
    return "\n".join(lines).rstrip("\n") + "\n"


def _canonical(value):
    """Plain JSON types; floats rounded to JSON_DIGITS, non-finite floats as strings."""
    if isinstance(value, dict):
        return {str(k): _canonical(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_canonical(v) for v in value]
    if isinstance(value, bool | np.bool_):
        return bool(value)
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        value = float(value)
        return float(f"{value:.{JSON_DIGITS}g}") if math.isfinite(value) else str(value)
    if isinstance(value, Decimal):
        return str(value)
    return value


def _table(header: tuple[str, ...], rows: list[tuple]) -> list[str]:
    if not rows:
        return ["None.", ""]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return lines + [""]


def _cell(value) -> str:
    return " ".join(str(value).split()).replace("|", "\\|")


def _values(values: dict, unit: str) -> str:
    """``name value unit, ...``; ratios and flags carry no unit."""
    if not values:
        return "–"
    return ", ".join(f"{k} {format_value(v)}" + ("" if k in _UNITLESS or not unit or v is None
                                                  else f" {unit}")
                     for k, v in values.items())


def _ok(ok) -> str:
    return {True: "yes", False: "**no**", None: "n/a"}[ok]
