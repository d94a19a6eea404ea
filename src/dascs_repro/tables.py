"""Table 2 of the paper ("Errors for SMRAC and DASCs") beside this pipeline's numbers.

The paper's values are data, ``config/paper/table2.csv``, read as strings so the printed
digits survive ("3.0340"); ours come from :func:`dascs_repro.metrics.compute_metrics`.
Units follow DESIGN.md: mm for X, Y, Z and q_e (eq. 6), 1000·eps for the synchronization
errors eps (eq. 7), where the paper prints "mm".
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from .atomic import atomic_output
from .metrics import require_columns

__all__ = ["STATISTICS", "read_paper_table2", "paper_controllers", "build_table2",
           "write_table2", "table2_markdown", "table2_latex"]

#: Table 2 statistic -> column of our metrics table.
STATISTICS = {"max": "max_abs", "mean": "mean_abs"}
#: Significant digits of our values and of the ratios in the Markdown/LaTeX renderings
#: (the CSV keeps full precision).
_OURS_DIGITS = 4
_RATIO_DIGITS = 3
_MISSING = "–"
_LATEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$",
                  "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}",
                  "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}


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


def build_table2(metrics: Mapping[str, pd.DataFrame], paper: pd.DataFrame) -> pd.DataFrame:
    """Paper and reproduced Table 2 side by side, with ratios ours/paper.

    Parameters
    ----------
    metrics : mapping of str to DataFrame
        Controller name -> metrics table of one run (:func:`~dascs_repro.metrics.compute_metrics`),
        in the column order wanted.
    paper : DataFrame
        :func:`read_paper_table2` output: ``quantity`` and ``{ctrl}_{max,mean}`` columns
        of strings.

    Returns
    -------
    table : DataFrame, shape (n_paper_rows, ...)
        One row per paper row, in paper order: ``quantity``, ``unit`` (ours), then for
        each controller and statistic (max, mean) ``{ctrl}_{stat}_paper`` (the printed
        string), ``{ctrl}_{stat}_ours`` (float) and ``{ctrl}_{stat}_ratio`` (ours/paper);
        a controller absent from the paper gets only the ``_ours`` columns.

    Raises
    ------
    ValueError
        No controller, a metrics table lacking a paper quantity or column, units that
        differ between controllers, or a paper value that is not a number.
    """
    if not metrics:
        raise ValueError("build_table2 needs the metrics of at least one controller")
    require_columns(paper, ["quantity"], "paper table")
    quantities = paper["quantity"].tolist()
    in_paper = set(paper_controllers(paper))
    table = pd.DataFrame({"quantity": quantities})
    units = None
    for ctrl, frame in metrics.items():
        require_columns(frame, ["quantity", "unit", *STATISTICS.values()], f"{ctrl} metrics")
        ours = frame.set_index("quantity")
        missing = [q for q in quantities if q not in ours.index]
        if missing:
            raise ValueError(f"{ctrl} metrics lack quantity/quantities {', '.join(missing)}")
        ours = ours.loc[quantities]
        if units is None:
            units = ours["unit"].tolist()
            table["unit"] = units
        elif ours["unit"].tolist() != units:
            raise ValueError(f"{ctrl} metrics units {ours['unit'].tolist()} differ from {units}")
        for stat, column in STATISTICS.items():
            value = ours[column].to_numpy(float)
            key = f"{ctrl}_{stat}"
            if ctrl in in_paper:
                require_columns(paper, [key], "paper table")
                printed = paper[key].astype(str).str.strip()
                try:
                    reference = printed.astype(float).to_numpy()
                except ValueError as err:
                    raise ValueError(f"paper column {key} holds a non-number: {err}") from None
                table[f"{key}_paper"] = printed.to_numpy()
                table[f"{key}_ours"] = value
                with np.errstate(divide="ignore", invalid="ignore"):
                    table[f"{key}_ratio"] = value / reference
            else:
                table[f"{key}_ours"] = value
    return table


def write_table2(table: pd.DataFrame, stem: str | os.PathLike) -> list[Path]:
    """Write ``stem.csv``, ``stem.md`` and ``stem.tex``, each atomically.

    The CSV keeps every value (paper strings as printed, ours at full precision); the
    Markdown and LaTeX renderings round ours to 4 and ratios to 3 significant digits.
    Returns the three paths.
    """
    paths = [Path(f"{stem}{suffix}") for suffix in (".csv", ".md", ".tex")]
    with atomic_output(paths[0]) as tmp:
        table.to_csv(tmp, index=False)
    for path, text in zip(paths[1:], (table2_markdown(table), table2_latex(table))):
        with atomic_output(path) as tmp:
            tmp.write_text(text, encoding="utf-8")
    return paths


def table2_markdown(table: pd.DataFrame) -> str:
    """GitHub Markdown rendering of :func:`build_table2` output."""
    columns = _value_columns(table)
    header = ["Quantity", "Unit", *(" ".join(c.rsplit("_", 2)) for c in columns)]
    lines = ["| " + " | ".join(header) + " |",
             "|" + "|".join([":---", ":---"] + ["---:"] * len(columns)) + "|"]
    for _, r in table.iterrows():
        cells = [_plain_label(r["quantity"]), str(r["unit"]),
                 *(_cell(r[c], c) for c in columns)]
        lines.append("| " + " | ".join(cell.replace("|", r"\|") for cell in cells) + " |")
    return "\n".join(lines) + "\n"


def table2_latex(table: pd.DataFrame) -> str:
    """LaTeX ``tabular`` (booktabs) rendering of :func:`build_table2` output.

    One column group per controller; the unit is part of the row label, e.g.
    ``$q_{e1}$ (mm)`` and ``$\\varepsilon_1$ ($10^{-3}$)``.
    """
    columns = _value_columns(table)
    groups = list(dict.fromkeys(c.rsplit("_", 2)[0] for c in columns))
    spans = [[c for c in columns if c.rsplit("_", 2)[0] == g] for g in groups]
    top, rules, start = ["Quantity"], [], 2
    for group, span in zip(groups, spans):
        top.append(rf"\multicolumn{{{len(span)}}}{{c}}{{{_latex_escape(group)}}}")
        rules.append(rf"\cmidrule(lr){{{start}-{start + len(span) - 1}}}")
        start += len(span)
    sub = ["", *(_latex_escape(" ".join(c.split("_")[-2:])) for c in columns)]
    lines = [rf"\begin{{tabular}}{{l{'r' * len(columns)}}}", r"\toprule",
             " & ".join(top) + r" \\", " ".join(rules), " & ".join(sub) + r" \\", r"\midrule"]
    for _, r in table.iterrows():
        cells = [_latex_label(r["quantity"], r["unit"]),
                 *(_latex_escape(_cell(r[c], c)) for c in columns)]
        lines.append(" & ".join(cells) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines) + "\n"


def _value_columns(table: pd.DataFrame) -> list[str]:
    """Columns ``{ctrl}_{stat}_{paper|ours|ratio}`` in table order."""
    pattern = re.compile(rf".+_({'|'.join(STATISTICS)})_(paper|ours|ratio)$")
    return [c for c in table.columns if pattern.match(c)]


def _cell(value, column: str) -> str:
    """Printed string for paper values, rounded significant digits otherwise."""
    if column.endswith("_paper"):
        return str(value)
    value = float(value)
    if not np.isfinite(value):
        return _MISSING if np.isnan(value) else str(value)
    digits = _RATIO_DIGITS if column.endswith("_ratio") else _OURS_DIGITS
    return f"{value:.{digits}g}"


def _split_quantity(quantity: str) -> tuple[str, str] | None:
    """``qe3`` -> (``qe``, ``3``), ``eps1`` -> (``eps``, ``1``); None for other names."""
    found = re.fullmatch(r"(qe|eps)(\d+)", quantity)
    return (found.group(1), found.group(2)) if found else None


def _plain_label(quantity: str) -> str:
    parts = _split_quantity(quantity)
    if parts is None:
        return quantity
    return f"q_e{parts[1]}" if parts[0] == "qe" else f"ε_{parts[1]}"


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


def _latex_escape(text: str) -> str:
    return "".join(_LATEX_SPECIAL.get(ch, ch) for ch in str(text))
