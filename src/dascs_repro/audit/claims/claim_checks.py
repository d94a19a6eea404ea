"""The tests a claim of claims.yaml can name, on the paper's numbers and on ours.

Each test gives rows: one per compared quantity (and metric), with the numbers and
whether the row holds (``ok``: True, False, or None when a number is missing). A test
about settling is evaluated once per settling rule (:mod:`.conditions`). Our ε rows are
1000·ε (unit ``1e-3``) and the paper's ε rows are compared with them as printed.

Tests (the ``test`` of a claim):

* ``compare``: every quantity and metric, ``lower`` controller below ``higher``;
* ``compare_rss``: the root-sum-square over the quantities of each RMS metric (for X, Y,
  Z: the RMS of the 3-D distance from the desired point), ``lower`` below ``higher``;
* ``ratio``: every quantity, numerator / denominator within the bounds: a literal
  ``min``, or ``paper_bound`` from the paper's own Table 2 ratios (``range``: their
  [min, max]; ``lower``: at least their min);
* ``settled``: every quantity's settled flag under the rule equals ``expected``;
* ``settling_within``: every quantity settled under the rule within the bound (s);
* ``converges``: every quantity converging toward zero, by the claim's ``criterion``,
  equals ``expected``. ``band``: the last envelope (``tail_envelope``) lies within the
  absolute band (small: near zero); ``trend``: the fitted envelope ratio across the tail
  (``tail_ratio``) is at most ``max_tail_ratio`` (still shrinking: converging);
  ``either``: one of the two.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from dascs_repro.audit.claims.runs import cell
from dascs_repro.audit.paper_data import PaperData, to_decimal

__all__ = ["CRITERIA", "ClaimTest", "TESTS", "ratio_bounds"]


@dataclass(frozen=True)
class ClaimTest:
    """How one test type compares: on Table 2 (``paper``) and on a run (``ours``).

    ``paper(paper, spec)`` and ``ours(paper, spec, tables, rule)`` return rows;
    ``rule`` is a settling rule of :func:`.conditions.settling_rules` when
    ``uses_settling``, else None.
    """

    paper: Callable
    ours: Callable
    uses_settling: bool = False


def ratio_bounds(paper: PaperData, spec: Mapping) -> tuple[float, float]:
    """[low, high] of a ratio claim: a literal ``min``, or from Table 2 (``paper_bound``)."""
    if "paper_bound" in spec:
        ratios = [row["paper"]["ratio"] for row in _paper_ratio_rows(paper, spec)]
        low = min(ratios)
        return low, (max(ratios) if spec["paper_bound"] == "range" else math.inf)
    return float(to_decimal(spec["min"])), math.inf


def _no_paper_rows(paper, spec):
    return []


def _compare_paper(paper, spec):
    lower, higher = spec["lower"], spec["higher"]
    rows = []
    for metric in spec["metrics"]:
        columns = spec.get("paper_columns", {}).get(metric)
        if columns is None:
            continue
        for quantity in spec["quantities"]:
            values = {c: paper.table2_cell(quantity, columns[c]) for c in (lower, higher)}
            rows.append(_row(quantity, metric, _paper_unit(paper, quantity), "paper", values,
                             to_decimal(values[lower]) < to_decimal(values[higher])))
    return rows


def _compare_ours(paper, spec, tables, rule):
    lower, higher = spec["lower"], spec["higher"]
    rows = []
    for metric in spec["metrics"]:
        for quantity in spec["quantities"]:
            values = {c: cell(tables, c, quantity, metric) for c in (lower, higher)}
            rows.append(_row(quantity, metric, _unit(tables, quantity), "ours", values,
                             _less(values[lower], values[higher])))
    return rows


def _compare_rss_ours(paper, spec, tables, rule):
    lower, higher = spec["lower"], spec["higher"]
    name = "|" + ", ".join(spec["quantities"]) + "|"
    rows = []
    for metric in spec["metrics"]:
        values = {}
        for c in (lower, higher):
            parts = [cell(tables, c, q, metric) for q in spec["quantities"]]
            values[c] = None if None in parts else math.sqrt(sum(p * p for p in parts))
        rows.append(_row(name, metric, _unit(tables, spec["quantities"][0]), "ours", values,
                         _less(values[lower], values[higher])))
    return rows


def _paper_ratio_rows(paper, spec):
    columns = spec.get("paper_columns")
    if not columns:
        return []
    numerator, denominator = spec["numerator"], spec["denominator"]
    rows = []
    for quantity in spec["quantities"]:
        values = {c: paper.table2_cell(quantity, columns[c]) for c in (numerator, denominator)}
        values["ratio"] = float(to_decimal(values[numerator]) / to_decimal(values[denominator]))
        rows.append(_row(quantity, spec["metric"], _paper_unit(paper, quantity), "paper",
                         values, None))
    return rows


def _ratio_paper(paper, spec):
    low, high = ratio_bounds(paper, spec)
    return [{**row, "ok": low <= row["paper"]["ratio"] <= high}
            for row in _paper_ratio_rows(paper, spec)]


def _ratio_ours(paper, spec, tables, rule):
    low, high = ratio_bounds(paper, spec)
    numerator, denominator, metric = spec["numerator"], spec["denominator"], spec["metric"]
    rows = []
    for quantity in spec["quantities"]:
        values = {c: cell(tables, c, quantity, metric) for c in (numerator, denominator)}
        values["ratio"] = _quotient(values[numerator], values[denominator])
        ok = None if values["ratio"] is None else low <= values["ratio"] <= high
        rows.append(_row(quantity, metric, _unit(tables, quantity), "ours", values, ok))
    return rows


def _settled_ours(paper, spec, tables, rule):
    rows = []
    for quantity in spec["quantities"]:
        values = _settling_values(tables, spec["controller"], quantity, rule)
        ok = None if values["settled"] is None else values["settled"] == spec["expected"]
        rows.append(_row(quantity, "settled", "s", "ours", values, ok))
    return rows


def _settling_within_ours(paper, spec, tables, rule):
    bound = float(paper.decimal(spec["bound"]))
    rows = []
    for quantity in spec["quantities"]:
        values = _settling_values(tables, spec["controller"], quantity, rule)
        settled, time = values["settled"], values["settling_time"]
        ok = False if settled is False else None if settled is None or time is None \
            else time <= bound
        rows.append(_row(quantity, "settling_time", "s", "ours", {**values, "bound": bound}, ok))
    return rows


def _converges_ours(paper, spec, tables, rule):
    controller, criterion = spec["controller"], spec["criterion"]
    max_ratio = float(to_decimal(spec["max_tail_ratio"])) if "max_tail_ratio" in spec else None
    rows = []
    for quantity in spec["quantities"]:
        values = {name: cell(tables, controller, quantity, name)
                  for name in ("tail_envelope", "absolute_band", "tail_ratio")}
        values["converging"] = _converging(values, criterion, max_ratio)
        ok = None if values["converging"] is None else values["converging"] == spec["expected"]
        rows.append(_row(quantity, "convergence", _unit(tables, quantity), "ours", values, ok))
    return rows


#: The test types by name (claims.yaml ``test``).
TESTS = {
    "compare": ClaimTest(_compare_paper, _compare_ours),
    "compare_rss": ClaimTest(_no_paper_rows, _compare_rss_ours),
    "ratio": ClaimTest(_ratio_paper, _ratio_ours),
    "settled": ClaimTest(_no_paper_rows, _settled_ours, uses_settling=True),
    "settling_within": ClaimTest(_no_paper_rows, _settling_within_ours, uses_settling=True),
    "converges": ClaimTest(_no_paper_rows, _converges_ours),
}


#: Convergence criteria of the ``converges`` test (claims.yaml ``criterion``).
CRITERIA = ("band", "trend", "either")


def _converging(values: dict, criterion: str, max_ratio: float | None) -> bool | None:
    """Converging toward zero by ``criterion`` (see the module docstring); None where a
    number it needs is missing."""
    envelope, band, ratio = values["tail_envelope"], values["absolute_band"], values["tail_ratio"]
    small = None if envelope is None or band is None else envelope <= band
    shrinking = None if ratio is None or max_ratio is None else ratio <= max_ratio
    if criterion == "band":
        return small
    if criterion == "trend":
        return shrinking
    if small or shrinking:
        return True
    return None if small is None or shrinking is None else False


def _settling_values(tables, controller, quantity, rule) -> dict:
    return {"settled": cell(tables, controller, quantity, rule["flag"], as_flag=True),
            "settling_time": cell(tables, controller, quantity, rule["time"])}


def _row(quantity, metric, unit, side, values, ok) -> dict:
    return {"quantity": quantity, "metric": metric, "unit": unit, side: values, "ok": ok}


def _paper_unit(paper: PaperData, quantity: str) -> str:
    return paper.table2.at[quantity, "unit_printed"] if quantity in paper.table2.index else ""


def _unit(tables: Mapping, quantity: str) -> str:
    return ", ".join(sorted({t.at[quantity, "unit"] for t in tables.values()
                             if quantity in t.index and "unit" in t.columns}))


def _less(a, b) -> bool | None:
    return None if a is None or b is None else bool(a < b)


def _quotient(numerator, denominator):
    if numerator is None or denominator is None:
        return None
    if denominator == 0:
        return math.inf if numerator else None
    return numerator / denominator
