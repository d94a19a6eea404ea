"""Numeric consistency of the paper's text and tables (paper Section 4.2).

Driven by ``checks.yaml``: text lists against Table 2 columns, list lengths against the
legs they name, percentages the text derives from the table, and repeated table values.
A list that differs from its column is one finding, however many legs it gets wrong; a
derived number that the text computed from one of that list's stray values is the same
slip and joins that finding (:func:`check_lists`).
"""

from __future__ import annotations

import dataclasses
import decimal
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from decimal import Decimal

from dascs_repro.audit.paper_data import TABLE2_HEADERS, TABLE2_LOCATION, PaperData, to_decimal
from dascs_repro.audit.records import Finding, PassedCheck

__all__ = ["ROUNDING_MODES", "check_lists", "check_text_vs_table", "check_counts",
           "check_derived", "check_duplicates", "check_leg_outliers", "round_like"]

#: Rounding rules a derived number may have been printed with (checks.yaml names).
ROUNDING_MODES = {"half_up": decimal.ROUND_HALF_UP, "half_even": decimal.ROUND_HALF_EVEN,
                  "floor": decimal.ROUND_FLOOR, "ceiling": decimal.ROUND_CEILING}
#: Powers of ten tried when a value looks like a slipped decimal point.
_DECIMAL_SLIPS = (-2, -1, 1, 2)


def round_like(value: Decimal, printed: str, mode: str) -> Decimal:
    """``value`` rounded to the decimals of ``printed`` by rule ``mode``."""
    exponent = Decimal(1).scaleb(to_decimal(printed).as_tuple().exponent)
    return value.quantize(exponent, rounding=ROUNDING_MODES[mode])


def check_text_vs_table(paper: PaperData) -> list[Finding | PassedCheck]:
    """Each text list against its Table 2 column (checks.yaml ``text_vs_table``).

    The two sequences are aligned (longest common subsequence), so that a value the
    text skips or inserts is reported once instead of shifting every later leg. A text
    value printed with fewer decimals matches the table value rounded half-up.
    """
    results = []
    for spec in paper.checks.get("text_vs_table", []):
        text_list = paper.text_list(spec["list"])
        column, rows = spec["column"], spec["rows"]
        text = text_list["values"]
        table = [paper.table2_cell(row, column) for row in rows]
        where = f"{TABLE2_LOCATION}, column '{TABLE2_HEADERS.get(column, column)}'"
        pairs = _align(text, table, lambda a, b: _match(a, b) is not None)
        gaps = _gaps(pairs, len(text), len(table))
        if not any(t or b for t, b in gaps) and all(i == j for i, j in pairs):
            rounded = [f"leg {i + 1}: {text[i]} for {table[j]}" for i, j in pairs
                       if _match(text[i], table[j]) == "rounded"]
            note = f"; printed with fewer decimals: {', '.join(rounded)}" if rounded else ""
            results.append(PassedCheck(
                f"{spec['list']}-vs-table", "text_vs_table", text_list["location"],
                f"all {len(text)} values equal {where}, rows {', '.join(rows)}{note}"))
            continue
        shifted = [f"text value {i + 1} = Table 2 {rows[j]} ({table[j]})"
                   for i, j in pairs if i != j]
        sentences = [sentence for text_gap, table_gap in gaps
                     for sentence in _gap_sentences(paper, spec, text, table, text_gap,
                                                    table_gap)]
        if len(text) != text_list["expected_count"]:
            sentences.insert(0, f"The list has {len(text)} values for "
                                f"{text_list['expected_count']} legs ({text_list['count_basis']}).")
        if shifted:
            sentences.append(f"Aligned values off their leg: {'; '.join(shifted)}.")
        off = sorted({rows[j] for _, gap in gaps for j in gap}
                     | {rows[j] for i, j in pairs if i != j}, key=rows.index)
        labels = [repr(paper.table2.at[row, "printed_label"]) for row in off]
        cells = f"{where}, rows {', '.join(labels)}" if off else where
        unit = text_list["unit"]
        results.append(Finding(
            f"{spec['list']}-vs-table", "text_vs_table", f"{text_list['location']}; {cells}",
            ", ".join(_with_unit(v, unit) for v in text),
            ", ".join(_with_unit(v, unit) for v in table) + f" (Table 2, rows {', '.join(rows)})",
            f"The text list {spec['list']} ({text_list['what']}) does not follow {where}. "
            + " ".join(sentences), "minor"))
    return results


def check_counts(paper: PaperData) -> list[Finding | PassedCheck]:
    """Each text list has as many values as the legs it names.

    A list compared with Table 2 (``text_vs_table``) reports a wrong count in that
    finding, where the alignment says which value is extra or missing, so it is counted
    once.
    """
    compared = {spec["list"] for spec in paper.checks.get("text_vs_table", [])}
    results = []
    for item in paper.text.get("lists", []):
        n, expected = len(item["values"]), item["expected_count"]
        if n == expected:
            results.append(PassedCheck(f"{item['id']}-count", "count", item["location"],
                                       f"{n} values for {expected} legs ({item['count_basis']})"))
        elif item["id"] not in compared:
            results.append(Finding(
                f"{item['id']}-count", "internal", item["location"],
                f"{n} values: {', '.join(item['values'])}", f"{expected} values",
                f"The text list {item['id']} ({item['what']}) has {n} values but names "
                f"{expected} legs ({item['count_basis']}).", "minor"))
    return results


@dataclass(frozen=True)
class _Slip:
    """A derived value that the text computed from a stray value of one of its lists:
    the list's slip, seen again (``finding`` is how it reads on its own)."""

    list_id: str
    finding: Finding
    sentence: str
    paper_value: str
    expected_value: str


def check_lists(paper: PaperData) -> list[Finding | PassedCheck]:
    """Text lists against Table 2, then the numbers the text derives from them.

    One defect, one finding: a derived value reproduced only by a text value that is
    off its Table 2 row (:func:`check_derived`) is the slip of that list, so it joins
    the list's ``text_vs_table`` finding (location, values and a sentence) instead of
    being a finding of its own. A list not compared with Table 2 keeps it separate.
    """
    results = check_text_vs_table(paper)
    derived, slips = _derived(paper)
    index = {r.id: k for k, r in enumerate(results) if isinstance(r, Finding)}
    for slip in slips:
        k = index.get(f"{slip.list_id}-vs-table")
        if k is None:
            results.append(slip.finding)
            continue
        finding = results[k]
        results[k] = dataclasses.replace(
            finding, location=f"{finding.location}; {slip.finding.location}",
            paper_value=f"{finding.paper_value}; {slip.paper_value}",
            expected_value=f"{finding.expected_value}; {slip.expected_value}",
            detail=f"{finding.detail} {slip.sentence}")
    return results + derived


def check_derived(paper: PaperData) -> list[Finding | PassedCheck]:
    """Numbers the text derives from Table 2, recomputed (checks.yaml ``derived``).

    Notes
    -----
    Each printed value p_k is compared with ``scale * N_k / D_k`` from the table, rounded
    to p_k's decimals. The rounding rule is the candidate reproducing the most printed
    values (ties: the first listed), i.e. the paper's own rule. A value no rule explains
    is retried with the text's own lists (same leg, also shifted by a power of ten) in
    place of the table values, to say where it came from:

    * from text values that equal their table value or are its accepted rounding (as
      :func:`check_text_vs_table` accepts 0.34 for 0.341): the text computed from its
      own printed numbers, which is no slip, so the value passes with a note;
    * from a text value off its table row (a stray or shifted value): a finding, which
      :func:`check_lists` folds into that list's finding;
    * from nothing: a finding.
    """
    derived, slips = _derived(paper)
    return derived + [slip.finding for slip in slips]


def _derived(paper: PaperData) -> tuple[list[Finding | PassedCheck], list[_Slip]]:
    results, slips = [], []
    for spec in paper.checks.get("derived", []):
        text_list = paper.text_list(spec["list"])
        printed = text_list["values"]
        unit = text_list["unit"]
        scale = to_decimal(spec["scale"])
        numerators = [paper.decimal(f"table2:{r}:{spec['numerator']['column']}")
                      for r in spec["numerator"]["rows"]]
        denominators = [paper.decimal(f"table2:{r}:{spec['denominator']['column']}")
                        for r in spec["denominator"]["rows"]]
        exact = [scale * n / d for n, d in zip(numerators, denominators)]
        legs = range(min(len(printed), len(exact)))
        scores = {mode: sum(round_like(exact[k], printed[k], mode) == to_decimal(printed[k])
                            for k in legs) for mode in spec["rounding_candidates"]}
        mode = max(spec["rounding_candidates"], key=lambda m: scores[m])
        tally = ", ".join(f"{m}: {scores[m]} of {len(legs)}" for m in spec["rounding_candidates"])
        formula = (f"{spec['scale']} × Table 2 {spec['numerator']['column']} / "
                   f"{spec['denominator']['column']}")
        results.append(PassedCheck(
            f"{spec['id']}-rounding", "derived", text_list["location"],
            f"{formula}, rounded to the printed decimals: the rule reproducing most printed "
            f"values is {mode} ({tally}); used for every leg"))
        agreeing = []
        for k in legs:
            value = round_like(exact[k], printed[k], mode)
            if value == to_decimal(printed[k]):
                agreeing.append(f"leg {k + 1}: {printed[k]}")
                continue
            computed = (f"{spec['scale']} × {numerators[k]} / {denominators[k]} = "
                        f"{_short(exact[k])}, {mode}-rounded to {value}")
            sources = _explain(paper, spec, k, printed[k], scale, mode, numerators[k],
                               denominators[k])
            if sources is not None and not any(s["off_table"] for s in sources):
                agreeing.append(
                    f"leg {k + 1}: {printed[k]}, computed from the text's own "
                    f"{_sources_text(sources)} (Table 2 gives {computed}); the text list's "
                    "rounding is accepted where it is compared with Table 2, so this is no "
                    "slip")
                continue
            explanation = ("No same-leg combination of table and text values reproduces it."
                           if sources is None else
                           f"The printed value is reproduced by {_sources_text(sources)}.")
            finding = Finding(
                f"{spec['id']}-leg{k + 1}", "derived_claim", text_list["location"],
                _with_unit(printed[k], unit), _with_unit(str(value), unit),
                f"Leg {k + 1}: {computed} from Table 2; the text prints {printed[k]}. "
                f"{explanation}",
                "minor")
            stray = [s for s in sources or [] if s["off_table"]]
            if not stray:
                results.append(finding)
                continue
            slips.append(_Slip(
                stray[0]["list"], finding,
                f"The same slip reaches {spec['list']} ({text_list['location']}): leg "
                f"{k + 1} prints {_with_unit(printed[k], unit)}, which is reproduced by "
                f"{_sources_text(sources)}, the stray value in place of Table 2's; Table 2 "
                f"gives {computed}.",
                f"{spec['list']} leg {k + 1}: {_with_unit(printed[k], unit)}",
                f"{spec['list']} leg {k + 1}: {_with_unit(str(value), unit)}"))
        if agreeing:
            results.append(PassedCheck(f"{spec['id']}-values", "derived", text_list["location"],
                                       f"reproduced ({mode}): {'; '.join(agreeing)}"))
    return results, slips


def check_duplicates(paper: PaperData) -> list[PassedCheck]:
    """Equal values within a Table 2 column, printed with many significant digits.

    Independent simulation results agree to four or more significant digits only by
    chance, so such a repeat suggests a copied cell. It is suspicious, not an
    inconsistency (config/paper/README.md: a finding is an inconsistency, and no other
    number of the paper disagrees with the repeated cell), so the check passes and its
    record names the repeat as a question for the authors.
    """
    spec = paper.checks.get("duplicates")
    if spec is None:
        return []
    min_digits = spec["min_significant_digits"]
    results = []
    for column in spec["columns"]:
        cells = paper.table2[column]
        groups: dict[Decimal, list[str]] = {}
        for quantity, cell in cells.items():
            if len(to_decimal(cell).as_tuple().digits) >= min_digits:
                groups.setdefault(to_decimal(cell), []).append(quantity)
        header = TABLE2_HEADERS.get(column, column)
        repeats = {v: q for v, q in groups.items() if len(q) > 1}
        texts = []
        for value, quantities in sorted(repeats.items()):
            printed = cells[quantities[0]]
            labels = [paper.table2.at[q, "printed_label"] for q in quantities]
            texts.append(
                f"rows {', '.join(quantities)} ({' and '.join(map(repr, labels))}) are all "
                f"{printed}, {len(to_decimal(printed).as_tuple().digits)} significant digits: "
                "separate results agree to that many digits only by chance, so a copied cell "
                "is likely. Suspicious, not an inconsistency: no other number of the paper "
                "disagrees with it, so it is no finding; a question for the authors")
        results.append(PassedCheck(
            f"DUP-table2-{column}", "duplicates", f"{TABLE2_LOCATION}, column '{header}'",
            "; ".join(texts) + "." if texts
            else f"no value with {min_digits} or more significant digits repeats"))
    return results


def check_leg_outliers(paper: PaperData) -> list[PassedCheck]:
    """A leg's value far from its other five legs' in one Table 2 column and row kind.

    The mechanism's six legs are alike (Table 1), so on the circle their errors differ by
    the motion alone; a leg below 1/``factor`` or above ``factor`` times the mean of the
    other five suggests a misprinted cell or an asymmetry the paper does not state. It is
    suspicious, not an inconsistency (no other number of the paper disagrees with the
    cell), so the check passes and its record names the leg as a question for the
    authors, with the share a value ten times as large or small would have (a dropped or
    added digit) where that share is within ``factor``.
    """
    spec = paper.checks.get("leg_outliers")
    if spec is None:
        return []
    factor = float(spec["factor"])
    results = []
    for column in spec["columns"]:
        cells = paper.table2[column]
        shares, texts = [], []
        for rows in spec["rows"].values():
            values = [float(cells[row]) for row in rows]
            for k, row in enumerate(rows):
                others = (sum(values) - values[k]) / (len(values) - 1)
                share = values[k] / others
                shares.append(share)
                if 1 / factor <= share <= factor:
                    continue
                label = paper.table2.at[row, "printed_label"]
                tenfold = [f"{values[k] * m:g} would be {values[k] * m / others:.3g} of it"
                           for m in (10, 0.1) if 1 / factor <= share * m <= factor]
                texts.append(
                    f"row {row} ({label!r}), {cells[row]}, is {share:.3g} of the mean of the "
                    f"other {len(values) - 1} legs' ({others:.4g})"
                    + (f" ({'; '.join(tenfold)})" if tenfold else "")
                    + ": the six legs are alike (Table 1), so a leg this far from the others "
                    "suggests a misprinted cell or an unstated asymmetry. Suspicious, not an "
                    "inconsistency: no other number of the paper disagrees with it, so it is "
                    "no finding; a question for the authors")
        header = TABLE2_HEADERS.get(column, column)
        results.append(PassedCheck(
            f"OUTLIER-table2-{column}", "leg_outliers", f"{TABLE2_LOCATION}, column '{header}'",
            "; ".join(texts) + "." if texts
            else f"every leg within {factor:g}x of its other legs' mean "
                 f"({min(shares):.3g} to {max(shares):.3g} of it)"))
    return results


def _match(text: str, table: str) -> str | None:
    """``equal``, ``rounded`` (text = table rounded half-up to fewer decimals) or None."""
    a, b = to_decimal(text), to_decimal(table)
    if a == b:
        return "equal"
    if a.as_tuple().exponent > b.as_tuple().exponent and round_like(b, text, "half_up") == a:
        return "rounded"
    return None


def _align(a: Sequence, b: Sequence, same: Callable) -> list[tuple[int, int]]:
    """Index pairs of a longest common subsequence of ``a`` and ``b`` under ``same``."""
    n, m = len(a), len(b)
    length = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n - 1, -1, -1):
        for j in range(m - 1, -1, -1):
            length[i][j] = (length[i + 1][j + 1] + 1 if same(a[i], b[j])
                            else max(length[i + 1][j], length[i][j + 1]))
    pairs, i, j = [], 0, 0
    while i < n and j < m:
        if same(a[i], b[j]) and length[i][j] == length[i + 1][j + 1] + 1:
            pairs.append((i, j))
            i, j = i + 1, j + 1
        elif length[i + 1][j] >= length[i][j + 1]:
            i += 1
        else:
            j += 1
    return pairs


def _gaps(pairs: list[tuple[int, int]], n: int, m: int) -> list[tuple[list[int], list[int]]]:
    """Unmatched indices of both sequences between consecutive aligned pairs."""
    bounds = [(-1, -1), *pairs, (n, m)]
    return [(list(range(i0 + 1, i1)), list(range(j0 + 1, j1)))
            for (i0, j0), (i1, j1) in zip(bounds, bounds[1:])]


def _gap_sentences(paper, spec, text, table, text_gap, table_gap) -> list[str]:
    """What one gap of the alignment is: paired mismatches, values only in the text or
    only in the table."""
    rows = spec["rows"]
    if len(text_gap) == len(table_gap):
        sentences = []
        for i, j in zip(text_gap, table_gap):
            slip = _slip(to_decimal(text[i]), [to_decimal(table[j])])
            reason = (f" ({text[i]} is 10^{slip[1]} × the table value: a slipped decimal "
                      "point)" if slip is not None else "")
            sentences.append(f"Leg {i + 1} is {text[i]} in the text, {table[j]} in Table 2 row "
                             f"{rows[j]}{reason}.")
        return sentences
    column_values = [to_decimal(v) for v in table]
    sentences = []
    for i in text_gap:
        slip = _slip(to_decimal(text[i]), column_values)
        if to_decimal(text[i]) in column_values:
            k = column_values.index(to_decimal(text[i]))
            origin = f"it equals Table 2 row {rows[k]}, out of order"
        elif slip is None:
            origin = "it appears nowhere in the Table 2 column"
        else:
            k, power = slip
            origin = (f"it is 10^{power} × Table 2 row {rows[k]} ({table[k]}), a slipped "
                      "decimal point")
        sentences.append(f"Value {i + 1} of {len(text)}, {text[i]}, matches no Table 2 value "
                         f"left after the alignment: {origin}.")
    sentences += [f"Table 2 row {rows[j]} ({table[j]}) is missing from the text."
                  for j in table_gap]
    return sentences


def _slip(value: Decimal, candidates: list[Decimal]) -> tuple[int, int] | None:
    """``(k, p)`` for the first candidate k with value = 10^p × candidate, else None."""
    for k, candidate in enumerate(candidates):
        for power in _DECIMAL_SLIPS:
            if candidate != 0 and value == candidate.scaleb(power):
                return k, power
    return None


def _explain(paper, spec, k, printed, scale, mode, numerator, denominator) -> list[dict] | None:
    """Which values (Table 2's, or the text's of the same leg, maybe shifted by 10^p)
    reproduce a printed value: one dict per part (``list`` None for Table 2), or None.

    ``off_table`` marks a text value that is neither its Table 2 value nor that value
    rounded to fewer decimals (the rounding :func:`check_text_vs_table` accepts).
    """
    alternatives = spec.get("alternatives", {})
    options = {}
    for part, table_value in (("numerator", numerator), ("denominator", denominator)):
        options[part] = [{"value": table_value, "list": None, "text": f"{table_value} (Table 2)",
                          "off_table": False}]
        if part in alternatives:
            list_id = alternatives[part]
            values = paper.text_list(list_id)["values"]
            if k < len(values):
                row = spec[part]["rows"][k]
                table_printed = paper.table2_cell(row, spec[part]["column"])
                accepted = _match(values[k], table_printed) is not None
                options[part] += [{"value": to_decimal(values[k]).scaleb(p), "list": list_id,
                                   "text": _text_source(list_id, k, values[k], p),
                                   "off_table": p != 0 or not accepted}
                                  for p in (0, *_DECIMAL_SLIPS)]
    for n, d in itertools.product(options["numerator"], options["denominator"]):
        if d["value"] != 0 and round_like(scale * n["value"] / d["value"], printed, mode) \
                == to_decimal(printed):
            return [n, d]
    return None


def _sources_text(sources: list[dict]) -> str:
    return " / ".join(s["text"] for s in sources)


def _text_source(list_id: str, k: int, printed: str, power: int) -> str:
    shift = "" if power == 0 else f" × 10^{power}"
    return f"{to_decimal(printed).scaleb(power)} (text {list_id} value {k + 1}, {printed}{shift})"


def _short(value: Decimal) -> str:
    return f"{value:.6g}"


def _with_unit(printed: str, unit: str) -> str:
    return f"{printed}{unit}" if unit in ("", "%") else f"{printed} {unit}"
