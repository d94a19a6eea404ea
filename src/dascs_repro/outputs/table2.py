"""Table 2 of the paper ("Errors for SMRAC and DASCs") beside this pipeline's numbers.

A scenario that reproduces the paper's experiment (``compare_with_paper``) sets its
numbers against the paper's; any other compares its controllers with each other, with
the rows of the paper's table and no paper column. The paper's values are data,
``config/paper/table2.csv``, read as strings so the printed digits survive ("3.0340");
ours come from :func:`dascs_repro.analysis.metrics.compute_metrics`.
Units (docs/data-contracts.md): mm for X, Y, Z and q_e (eq. 6), 1000·eps for the synchronization
errors eps (eq. 7), where the paper prints "mm".
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from dascs_repro.analysis.metrics import require_columns
from dascs_repro.atomic import atomic_output
from dascs_repro.text import markdown_table, significant

__all__ = ["STATISTICS", "GOAL_FACTORS", "DIGITS", "within_goal", "read_paper_table2",
           "paper_controllers", "build_table2", "write_table2", "table2_markdown",
           "table2_latex"]

#: Table 2 statistic -> column of our metrics table.
STATISTICS = {"max": "max_abs", "mean": "mean_abs"}
#: The calibration's goal (issue 14): every mean within this factor of the paper's value,
#: every maximum within this one.
GOAL_FACTORS = {"mean": 1.5, "max": 2.0}
#: Significant digits of every number in the Markdown/LaTeX renderings: ours and the
#: ratios exactly this many (trailing zeros kept), the paper's at most this many (a value
#: it prints with fewer is shown as printed). The CSV keeps full precision.
DIGITS = 3
_MISSING = "–"
_LATEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$",
                  "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}",
                  "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}


def within_goal(ratios: pd.DataFrame, goal: dict = GOAL_FACTORS) -> pd.DataFrame:
    """For each Table 2 value, whether ours is within ``goal`` of the paper's."""
    factor = {c: goal[c.rsplit("_", 1)[1]] for c in ratios.columns}
    return ratios.apply(lambda col: (col <= factor[col.name]) & (col >= 1 / factor[col.name]))


def read_paper_table2(path: str | os.PathLike) -> pd.DataFrame:
    """Read the transcribed Table 2; every value a string, ``#`` lines are comments."""
    paper = pd.read_csv(path, dtype=str, comment="#", keep_default_na=False)
    require_columns(paper, ["quantity"], f"paper table {path}")
    return paper


def paper_controllers(paper: pd.DataFrame) -> list[str]:
    """Controllers with a ``{ctrl}_max`` or ``{ctrl}_mean`` column in the paper table."""
    pattern = re.compile(rf"(.+)_({'|'.join(STATISTICS)})$")
    found = [mt.group(1) for c in paper.columns if (mt := pattern.match(c))]
    return list(dict.fromkeys(found))


def build_table2(metrics: Mapping[str, pd.DataFrame], paper: pd.DataFrame,
                 compare_with_paper: bool = True) -> pd.DataFrame:
    """Table 2 of one scenario: beside the paper's, or the controllers against each other.

    Parameters
    ----------
    metrics : mapping of str to DataFrame
        Controller name -> metrics table of one run
        (:func:`~dascs_repro.analysis.metrics.compute_metrics`), in the column order wanted.
    paper : DataFrame
        :func:`read_paper_table2` output: ``quantity`` and ``{ctrl}_{max,mean}`` columns
        of strings. Its rows give the table's rows and their order; its values are used
        only with ``compare_with_paper``.
    compare_with_paper : bool
        True for a scenario that reproduces the paper's experiment
        (:func:`dascs_repro.config.resolve.compares_with_paper`): for each controller and
        statistic (max, mean) ``{ctrl}_{stat}_paper`` (the printed string),
        ``{ctrl}_{stat}_ours`` (float) and ``{ctrl}_{stat}_ratio`` (ours/paper); a
        controller absent from the paper gets only the ``_ours`` columns. False for any
        other scenario, whose numbers the paper's do not describe: ``{ctrl}_{stat}_ours``
        for every controller and, for all but the first, ``{ctrl}_{stat}_ratio_to_{first}``
        (its value over the first controller's), and no paper column.

    Returns
    -------
    table : DataFrame, shape (n_paper_rows, ...)
        One row per paper row, in paper order: ``quantity``, ``unit`` (ours), then the
        value columns above, grouped by controller in ``metrics`` order.

    Raises
    ------
    ValueError
        No controller, a metrics table lacking a paper quantity or column, units that
        differ between controllers, or (with ``compare_with_paper``) a paper value that is
        not a number.
    """
    require_columns(paper, ["quantity"], "paper table")
    quantities = paper["quantity"].tolist()
    table = pd.DataFrame({"quantity": quantities, "unit": _units(metrics, quantities)})
    ours = {ctrl: frame.set_index("quantity").loc[quantities] for ctrl, frame in metrics.items()}
    in_paper = set(paper_controllers(paper)) if compare_with_paper else set()
    reference = next(iter(metrics))
    for ctrl, rows in ours.items():
        for stat, column in STATISTICS.items():
            value = rows[column].to_numpy(float)
            key = f"{ctrl}_{stat}"
            if ctrl in in_paper:
                printed = _paper_column(paper, key)
                table[f"{key}_paper"] = printed.to_numpy()
                table[f"{key}_ours"] = value
                table[f"{key}_ratio"] = _ratio(value, printed.astype(float).to_numpy())
            else:
                table[f"{key}_ours"] = value
                if not compare_with_paper and ctrl != reference:
                    first = ours[reference][column].to_numpy(float)
                    table[f"{key}_ratio_to_{reference}"] = _ratio(value, first)
    return table


def _units(metrics: Mapping[str, pd.DataFrame], quantities: list[str]) -> list[str]:
    """The common unit of each quantity, after checking every metrics table has them."""
    if not metrics:
        raise ValueError("build_table2 needs the metrics of at least one controller")
    units = None
    for ctrl, frame in metrics.items():
        require_columns(frame, ["quantity", "unit", *STATISTICS.values()], f"{ctrl} metrics")
        missing = [q for q in quantities if q not in set(frame["quantity"])]
        if missing:
            raise ValueError(f"{ctrl} metrics lack quantity/quantities {', '.join(missing)}")
        these = frame.set_index("quantity").loc[quantities, "unit"].tolist()
        if units is None:
            units = these
        elif these != units:
            raise ValueError(f"{ctrl} metrics units {these} differ from {units}")
    return units


def _paper_column(paper: pd.DataFrame, key: str) -> pd.Series:
    """The printed strings of one paper column, checked to be numbers."""
    require_columns(paper, [key], "paper table")
    printed = paper[key].astype(str).str.strip()
    try:
        printed.astype(float)
    except ValueError as err:
        raise ValueError(f"paper column {key} holds a non-number: {err}") from None
    return printed


def _ratio(numerator: np.ndarray, denominator: np.ndarray) -> np.ndarray:
    """Elementwise quotient; 0/0 is NaN and x/0 infinite, without a warning."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return numerator / denominator


def write_table2(table: pd.DataFrame, stem: str | os.PathLike, context=()) -> list[Path]:
    """Write ``stem.csv``, ``stem.md`` and ``stem.tex``, each atomically.

    The CSV keeps every value (paper strings as printed, ours at full precision); the
    Markdown and LaTeX renderings show :data:`DIGITS` significant digits (the paper's as
    printed where it gives fewer), say what a ratio is and which controllers
    (``context``, and any without a paper column) are not the paper's.
    Returns the three paths.
    """
    paths = [Path(f"{stem}{suffix}") for suffix in (".csv", ".md", ".tex")]
    with atomic_output(paths[0]) as tmp:
        table.to_csv(tmp, index=False)
    for path, text in zip(paths[1:], (table2_markdown(table, context),
                                      table2_latex(table, context))):
        with atomic_output(path) as tmp:
            tmp.write_text(text, encoding="utf-8")
    return paths


def table2_markdown(table: pd.DataFrame, context=()) -> str:
    """GitHub Markdown rendering of :func:`build_table2` output.

    Headers read ``DASCS max paper``, ``DASCS max ours``, ``DASCS max ratio`` (ours/paper)
    or ``DASCS max / SMRAC`` (DASCS's value over SMRAC's).
    """
    columns = _value_columns(table)
    header = ["Quantity", "Unit", *(" ".join(_column_parts(c)) for c in columns)]
    rows = ([cell.replace("|", r"\|") for cell in
             [_plain_label(r["quantity"]), _plain_unit(r["unit"]),
              *(_cell(r[c], c) for c in columns)]] for _, r in table.iterrows())
    lines = markdown_table(header, rows, ["left", "left", *["right"] * len(columns)])
    return "\n".join(lines) + "\n" + "".join(f"\n{note}\n" for note in _notes(table, context))


def table2_latex(table: pd.DataFrame, context=()) -> str:
    """LaTeX ``tabular`` (booktabs) rendering of :func:`build_table2` output.

    One column group per controller; the unit is part of the row label, e.g.
    ``$q_{e1}$ (mm)`` and ``$\\varepsilon_1$ ($10^{-3}$)``.
    """
    columns = _value_columns(table)
    groups = list(dict.fromkeys(_column_parts(c)[0] for c in columns))
    spans = [[c for c in columns if _column_parts(c)[0] == g] for g in groups]
    top, rules, start = ["Quantity"], [], 2
    for group, span in zip(groups, spans):
        top.append(rf"\multicolumn{{{len(span)}}}{{c}}{{{_latex_escape(group)}}}")
        rules.append(rf"\cmidrule(lr){{{start}-{start + len(span) - 1}}}")
        start += len(span)
    sub = ["", *(_latex_escape(" ".join(_column_parts(c)[1:])) for c in columns)]
    lines = [rf"\begin{{tabular}}{{l{'r' * len(columns)}}}", r"\toprule",
             " & ".join(top) + r" \\", " ".join(rules), " & ".join(sub) + r" \\", r"\midrule"]
    for _, r in table.iterrows():
        cells = [_latex_label(r["quantity"], r["unit"]),
                 *(_latex_escape(_cell(r[c], c)) for c in columns)]
        lines.append(" & ".join(cells) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    lines += [rf"\par{{\footnotesize {_latex_note(note)}}}" for note in _notes(table, context)]
    return "\n".join(lines) + "\n"


#: A value column: ``{ctrl}_{stat}_{paper|ours|ratio}`` or ``{ctrl}_{stat}_ratio_to_{ref}``.
_VALUE_COLUMN = re.compile(rf"(?P<ctrl>.+?)_(?P<stat>{'|'.join(STATISTICS)})_"
                           r"(?P<kind>paper|ours|ratio(?:_to_(?P<ref>.+))?)$")


def _notes(table: pd.DataFrame, context=()) -> list[str]:
    """How to read the table (what a ratio is, the digits shown), then a note for each
    controller that is not the paper's: in ``context``, or without a paper column in a
    table set against the paper."""
    columns = _value_columns(table)
    controllers = dict.fromkeys(_column_parts(c)[0] for c in columns)
    with_paper = {_column_parts(c)[0] for c in columns if c.endswith("_paper")}
    references = list(dict.fromkeys(found["ref"] for c in columns
                                    if (found := _VALUE_COLUMN.match(c))["ref"]))
    notes = []
    if with_paper:
        notes.append("ratio = ours / paper (above 1: our error is larger than the paper's).")
    for ref in references:
        notes.append(f"/ {ref} = that controller's value over {ref}'s (below 1: smaller "
                     f"errors than {ref}).")
    digits = (f"Values to {DIGITS} significant digits"
              + (", the paper's as printed where it gives fewer" if with_paper else "")
              + "; the CSV keeps every digit. ε is given as 1000·ε (dimensionless"
              + ("; the paper prints mm)." if with_paper else ")."))
    notes.append(digits)
    notes += [f"{c}: not part of the paper (a baseline for context)"
              + (", so it has no paper column." if with_paper else ".")
              for c in controllers if (with_paper and c not in with_paper) or c in context]
    return notes


def _value_columns(table: pd.DataFrame) -> list[str]:
    """The value columns of a :func:`build_table2` table, in table order."""
    return [c for c in table.columns if _VALUE_COLUMN.match(c)]


def _column_parts(column: str) -> tuple[str, str, str]:
    """(controller, statistic, what): ``DASCS_max_ours`` -> (DASCS, max, ours),
    ``DASCS_max_ratio_to_SMRAC`` -> (DASCS, max, / SMRAC)."""
    found = _VALUE_COLUMN.match(column)
    what = f"/ {found['ref']}" if found["ref"] else found["kind"]
    return found["ctrl"], found["stat"], what


def _cell(value, column: str) -> str:
    """A value to :data:`DIGITS` significant digits; a paper value as printed when it has
    no more than that."""
    if column.endswith("_paper"):
        printed = str(value).strip()
        return (printed if _significant_digits(printed) <= DIGITS
                else significant(float(printed), DIGITS))
    value = float(value)
    if not np.isfinite(value):
        return _MISSING if np.isnan(value) else str(value)
    return significant(value, DIGITS)


def _significant_digits(printed: str) -> int:
    """Significant digits of a printed number: ``3.0340`` 5, ``0.0021`` 2, ``5`` 1."""
    mantissa = re.split("[eE]", printed.lstrip("+-"))[0]
    digits = mantissa.replace(".", "").lstrip("0")
    if "." not in mantissa:
        digits = digits.rstrip("0") or digits
    return max(len(digits), 1)


def _split_quantity(quantity: str) -> tuple[str, str] | None:
    """``qe3`` -> (``qe``, ``3``), ``eps1`` -> (``eps``, ``1``); None for other names."""
    found = re.fullmatch(r"(qe|eps)(\d+)", quantity)
    return (found.group(1), found.group(2)) if found else None


def _plain_label(quantity: str) -> str:
    parts = _split_quantity(quantity)
    if parts is None:
        return quantity
    return f"q_e{parts[1]}" if parts[0] == "qe" else f"ε_{parts[1]}"


def _plain_unit(unit: str) -> str:
    """``1e-3`` (the unit of 1000·eps) as ``×10⁻³``; other units as they are."""
    return "×10⁻³" if unit == "1e-3" else str(unit)


def _latex_label(quantity: str, unit: str) -> str:
    parts = _split_quantity(quantity)
    if quantity in ("X", "Y", "Z"):
        symbol = f"${quantity}$"
    elif parts is not None:
        index = parts[1] if len(parts[1]) == 1 else f"{{{parts[1]}}}"
        symbol = f"$q_{{e{parts[1]}}}$" if parts[0] == "qe" else rf"$\varepsilon_{index}$"
    else:
        symbol = _latex_escape(quantity)
    unit_tex = "$10^{-3}$" if unit == "1e-3" else _latex_escape(unit)
    return f"{symbol} ({unit_tex})"


def _latex_note(note: str) -> str:
    """A note of :func:`_notes` in LaTeX: escaped, its ε in math mode."""
    return (_latex_escape(note).replace("1000·ε", r"$1000\,\varepsilon$")
            .replace("ε", r"$\varepsilon$"))


def _latex_escape(text: str) -> str:
    return "".join(_LATEX_SPECIAL.get(ch, ch) for ch in str(text))
