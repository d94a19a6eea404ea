"""The claims of paper Section 4.2 against our runs (claims.yaml), and our set-up
against the paper's.

Our numbers are read at run time from the metrics tables of ``dascs_repro.metrics``
(one per controller, rows ``X Y Z qe1..qe6 eps1..eps6``); the paper's from Table 2 or
from the text. The paper prints ε in "mm"; our ε rows are 1000·ε (unit ``1e-3``), the
only reading under which the paper's numbers are meaningful (DESIGN.md), so the two
are compared as they stand.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import pandas as pd

from .paper_data import PaperData, to_decimal
from .records import AuditError, ClaimResult, Finding, PassedCheck, format_number, format_value

__all__ = ["evaluate_claims", "check_setup", "summarize_runs"]

#: Relative agreement of a configured value with the paper's printed one.
SETUP_RTOL = 1e-9


def evaluate_claims(paper: PaperData, metrics: Mapping[str, pd.DataFrame]
                    ) -> tuple[list[ClaimResult], list[Finding]]:
    """Verdict of every claim on the paper's numbers and on ours.

    Parameters
    ----------
    metrics : mapping of controller name to DataFrame
        Metrics tables of the paper scenario; a missing controller, row or column
        makes the claims that need it "cannot be tested".

    Returns
    -------
    claims : list of ClaimResult
        In claims.yaml order.
    findings : list of Finding
        ``reproduction`` for each claim our runs contradict, ``derived_claim`` for each
        claim the paper's own Table 2 contradicts.

    Notes
    -----
    A claim holds when every compared row holds, does not hold when one row fails, and
    cannot be tested when no row fails but some row lacks a finite number.
    """
    tables = {name: _indexed(frame, name) for name, frame in metrics.items()}
    claims, findings = [], []
    for spec in paper.claims["claims"]:
        rows = _TESTS[spec["test"]](paper, spec, tables)
        claim = ClaimResult(
            spec["id"], spec["location"], spec["statement"], spec["reading"],
            _verdict([r["paper_ok"] for r in rows]), _verdict([r["ok"] for r in rows]),
            _detail(spec, rows, tables), rows)
        claims.append(claim)
        failing = [r for r in rows if r["ok"] is False]
        if failing:
            findings.append(Finding(
                f"REPRO-{spec['id']}", "reproduction", spec["location"], spec["statement"],
                "; ".join(_row_text(r, "ours") for r in failing),
                f"Does not hold in our runs ({spec['reading']}): {len(failing)} of "
                f"{len(rows)} rows fail.", "major"))
        paper_failing = [r for r in rows if r["paper_ok"] is False]
        if paper_failing:
            findings.append(Finding(
                f"CLAIM-{spec['id']}", "derived_claim", spec["location"], spec["statement"],
                "; ".join(_row_text(r, "paper") for r in paper_failing),
                f"The paper's own numbers contradict the claim ({spec['reading']}).", "minor"))
    return claims, findings


def check_setup(paper: PaperData, geometry_config: Mapping, payload_time: float
                ) -> list[Finding | PassedCheck]:
    """Our geometry config and payload time against Table 1 and the text (checks.yaml)."""
    spec = paper.checks.get("setup")
    if spec is None:
        return []
    compared = [(f"geometry_config[{key!r}]", geometry_config.get(key), ref)
                for key, ref in spec["geometry"].items()]
    compared.append(("payload_time", payload_time, spec["payload_time"]))
    results = []
    for name, ours, ref in compared:
        if ours is None:
            raise AuditError(f"{name} is missing; the audit compares it with {ref}")
        paper_value = float(paper.decimal(ref))
        unit = paper.unit(ref)
        if math.isclose(float(ours), paper_value, rel_tol=SETUP_RTOL, abs_tol=0.0):
            results.append(PassedCheck(f"SETUP-{ref.split(':')[1]}", "setup", paper.location(ref),
                                       f"our {name} = {ours} {unit} as the paper"))
        else:
            results.append(Finding(
                f"SETUP-{ref.split(':')[1]}", "reproduction", paper.location(ref),
                f"{paper.printed(ref)} {unit}".strip(), f"{ours} {unit}".strip(),
                f"Our {name} differs from the paper's value; the comparison is not of the "
                "paper's set-up.", "major"))
    return results


def summarize_runs(metrics: Mapping[str, pd.DataFrame]) -> str:
    """One line per controller: largest pose and leg errors and settled legs."""
    parts = []
    for name in sorted(metrics):
        table = _indexed(metrics[name], name)
        pose = _largest(table, ("X", "Y", "Z"))
        legs = _largest(table, tuple(f"qe{i}" for i in range(1, 7)))
        settled = [_flag(table.at[q, "settled"]) for q in table.index if q.startswith("qe")] \
            if "settled" in table.columns else []
        parts.append(f"{name}: max |X, Y, Z| {pose}, max |q_e| {legs}, legs settled "
                     f"{sum(bool(s) for s in settled)} of {len(settled)}")
    return "; ".join(parts) + "." if parts else "no runs."


def _compare(paper, spec, tables):
    lower, higher = spec["lower"], spec["higher"]
    rows = []
    for metric in spec["metrics"]:
        columns = spec.get("paper_columns", {}).get(metric)
        for quantity in spec["quantities"]:
            ours = {c: _value(tables, c, quantity, metric) for c in (lower, higher)}
            paper_values = ({c: paper.table2_cell(quantity, columns[c]) for c in (lower, higher)}
                            if columns else {})
            rows.append(_row(paper, quantity, metric, tables, paper_values,
                             _less(paper_values, lower, higher), ours,
                             _less(ours, lower, higher)))
    return rows


def _ratio(paper, spec, tables):
    low, high = _bounds(paper, spec)
    numerator, denominator, metric = spec["numerator"], spec["denominator"], spec["metric"]
    columns = spec.get("paper_columns")
    rows = []
    for quantity in spec["quantities"]:
        ours = {c: _value(tables, c, quantity, metric) for c in (numerator, denominator)}
        ours["ratio"] = _quotient(ours[numerator], ours[denominator])
        paper_values, paper_ok = {}, None
        if columns:
            paper_values = {c: paper.table2_cell(quantity, columns[c])
                            for c in (numerator, denominator)}
            paper_values["ratio"] = float(to_decimal(paper_values[numerator])
                                          / to_decimal(paper_values[denominator]))
            paper_ok = _within(paper_values["ratio"], low, high)
        rows.append(_row(paper, quantity, metric, tables, paper_values, paper_ok, ours,
                         _within(ours["ratio"], low, high)))
    return rows


def _settled(paper, spec, tables):
    controller, expected = spec["controller"], spec["expected"]
    rows = []
    for quantity in spec["quantities"]:
        settled = _value(tables, controller, quantity, "settled", flag=True)
        time = _value(tables, controller, quantity, "settling_time")
        ok = None if settled is None else settled == expected
        rows.append(_row(paper, quantity, "settled", tables, {}, None,
                         {"settled": settled, "settling_time": time}, ok, time_valued=True))
    return rows


def _settling_within(paper, spec, tables):
    controller = spec["controller"]
    bound = float(paper.decimal(spec["bound"]))
    rows = []
    for quantity in spec["quantities"]:
        settled = _value(tables, controller, quantity, "settled", flag=True)
        time = _value(tables, controller, quantity, "settling_time")
        if settled is False:
            ok = False
        elif settled is None or time is None:
            ok = None
        else:
            ok = time <= bound
        rows.append(_row(paper, quantity, "settling_time", tables, {"bound": bound}, None,
                         {"settled": settled, "settling_time": time}, ok, time_valued=True))
    return rows


_TESTS = {"compare": _compare, "ratio": _ratio, "settled": _settled,
          "settling_within": _settling_within}


def _indexed(frame: pd.DataFrame, name: str) -> pd.DataFrame:
    if "quantity" not in frame.columns:
        raise AuditError(f"metrics of {name} lack the column 'quantity'")
    return frame.set_index("quantity")


def _value(tables, controller, quantity, column, flag=False):
    """A metrics cell as float (or bool for ``flag``); None when absent or not finite."""
    table = tables.get(controller)
    if table is None or quantity not in table.index or column not in table.columns:
        return None
    cell = table.at[quantity, column]
    if flag:
        return _flag(cell)
    value = float(cell)
    return None if math.isnan(value) else value


def _flag(cell) -> bool | None:
    if isinstance(cell, str):
        return {"true": True, "false": False}.get(cell.strip().lower())
    return None if pd.isna(cell) else bool(cell)


def _row(paper, quantity, metric, tables, paper_values, paper_ok, ours, ok,
         time_valued=False) -> dict:
    """One compared row; units are the quantity's (seconds for settling rows)."""
    if time_valued:
        unit_paper = unit_ours = "s"
    else:
        unit_paper = (paper.table2.at[quantity, "unit_printed"]
                      if quantity in paper.table2.index else "")
        unit_ours = ", ".join(sorted({t.at[quantity, "unit"] for t in tables.values()
                                      if quantity in t.index and "unit" in t.columns}))
    return {"quantity": quantity, "metric": metric, "unit_paper": unit_paper,
            "unit_ours": unit_ours, "paper": paper_values, "paper_ok": paper_ok,
            "ours": ours, "ok": ok}


def _less(values: dict, lower: str, higher: str) -> bool | None:
    if not values or any(v is None for v in values.values()):
        return None
    a, b = (to_decimal(values[c]) if isinstance(values[c], str) else values[c]
            for c in (lower, higher))
    return bool(a < b)


def _quotient(numerator, denominator):
    if numerator is None or denominator is None:
        return None
    if denominator == 0:
        return math.inf if numerator else None
    return numerator / denominator


def _within(value, low, high) -> bool | None:
    return None if value is None else bool(low <= value <= high)


def _bounds(paper: PaperData, spec: dict) -> tuple[float, float]:
    """[min, max] of a ratio claim, from literals or a text list, widened by the tolerance."""
    low = float(to_decimal(spec["min"])) if "min" in spec else -math.inf
    high = float(to_decimal(spec["max"])) if "max" in spec else math.inf
    if "range_from" in spec:
        scale = to_decimal(spec["range_from"]["scale"])
        values = [to_decimal(v) * scale for v in paper.text_list(spec["range_from"]["list"])["values"]]
        low, high = float(min(values)), float(max(values))
    tolerance = float(to_decimal(spec.get("relative_tolerance", "0")))
    return low * (1 - tolerance), high * (1 + tolerance)


def _verdict(oks: list) -> str:
    if any(ok is False for ok in oks):
        return "does not hold"
    if oks and all(ok is True for ok in oks):
        return "holds"
    return "cannot be tested"


def _detail(spec: dict, rows: list[dict], tables: Mapping) -> str:
    """Why a claim could not be tested, or what it compared."""
    needed = {spec[k] for k in ("lower", "higher", "numerator", "denominator", "controller")
              if k in spec}
    missing = sorted(needed - set(tables))
    parts = []
    if missing:
        parts.append(f"no metrics for {', '.join(missing)}")
    untested = [r["quantity"] for r in rows if r["ok"] is None]
    if untested and not missing:
        parts.append(f"no finite value for {', '.join(dict.fromkeys(untested))}")
    if spec["test"] == "ratio":
        parts.append(f"bounds of the ratio: {_range_text(spec)}")
    if spec["test"] == "settling_within":
        parts.append(f"bound: {format_number(rows[0]['paper']['bound'])} s after the payload "
                     f"({spec['bound']})")
    failing = [r for r in rows if r["ok"] is False]
    if failing:
        parts.append("failing: " + "; ".join(_row_text(r, "ours") for r in failing))
    return "; ".join(parts) + "." if parts else "all rows compared."


def _range_text(spec: dict) -> str:
    if "range_from" in spec:
        tolerance = spec.get("relative_tolerance", "0")
        return (f"range of {spec['range_from']['list']} × {spec['range_from']['scale']}, "
                f"widened by {tolerance} relative")
    return f"min {spec.get('min', '-inf')}, max {spec.get('max', 'inf')}"


def _row_text(row: dict, side: str) -> str:
    values = ", ".join(f"{k} {format_value(v)}" for k, v in row[side].items())
    return f"{row['quantity']} {row['metric']}: {values}"


def _largest(table: pd.DataFrame, quantities: tuple[str, ...]) -> str:
    present = [q for q in quantities if q in table.index]
    if not present or "max_abs" not in table.columns:
        return "n/a"
    values = table.loc[present, "max_abs"].astype(float)
    worst = values.idxmax() if values.notna().any() else present[0]
    unit = table.at[worst, "unit"] if "unit" in table.columns else ""
    return f"{format_number(values[worst])} {unit} ({worst})".replace("  ", " ")
