"""Table 2 side by side (dascs_repro.outputs.table2) on hand-made metrics."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis import metrics as m
from dascs_repro.outputs import table2

PAPER_CSV = Path(__file__).resolve().parents[2] / "config" / "paper" / "table2.csv"
PAPER_ORDER = ["X", "Y", "Z", *(f"qe{i}" for i in range(1, 7)),
               *(f"eps{i}" for i in range(1, 7))]


def fake_metrics(max_abs, mean_abs, order=m.QUANTITIES) -> pd.DataFrame:
    """A metrics table with the given max/mean per quantity (other columns NaN)."""
    out = pd.DataFrame({"quantity": list(order), "unit": [m.UNITS[q] for q in order]})
    for col in m.METRIC_COLUMNS[2:]:
        out[col] = np.nan
    out["max_abs"], out["mean_abs"] = np.asarray(max_abs, float), np.asarray(mean_abs, float)
    out["settled"] = False
    return out


@pytest.fixture(scope="module")
def paper():
    return table2.read_paper_table2(PAPER_CSV)


@pytest.fixture
def table(paper):
    """DASCS = 2 × paper (ratio exactly 2), SMRAC = 1.2 mm everywhere, plus a PID."""
    dascs = fake_metrics(2 * paper["DASCS_max"].astype(float), 2 * paper["DASCS_mean"].astype(float),
                         order=paper["quantity"])
    smrac = fake_metrics(np.full(15, 1.2), np.full(15, 0.25))
    # Reversed row order: build_table2 must align by quantity, not by position.
    pid = fake_metrics(np.arange(15.0), np.arange(15.0) / 10)[::-1].reset_index(drop=True)
    return table2.build_table2({"SMRAC": smrac, "DASCS": dascs, "PID": pid}, paper)


def test_paper_read_as_strings(paper):
    assert paper["quantity"].tolist() == PAPER_ORDER
    assert paper.set_index("quantity").loc["qe1", "DASCS_max"] == "3.0340"
    assert table2.paper_controllers(paper) == ["SMRAC", "DASCS"]


def test_rows_in_paper_order_with_units(table):
    assert table["quantity"].tolist() == PAPER_ORDER
    assert table["unit"].tolist() == ["mm"] * 9 + ["1e-3"] * 6


def test_columns_and_hand_ratios(table):
    expected = ["quantity", "unit"]
    for ctrl in ("SMRAC", "DASCS"):
        for stat in ("max", "mean"):
            expected += [f"{ctrl}_{stat}_{k}" for k in ("paper", "ours", "ratio")]
    expected += ["PID_max_ours", "PID_mean_ours"]           # not in the paper: ours only
    assert table.columns.tolist() == expected
    r = table.set_index("quantity")
    # SMRAC X: 1.2 mm against the printed 4.6 mm; mean 0.25 against 0.508.
    assert r.loc["X", "SMRAC_max_ratio"] == pytest.approx(1.2 / 4.6, rel=1e-15)
    assert r.loc["X", "SMRAC_mean_ratio"] == pytest.approx(0.25 / 0.508, rel=1e-15)
    assert r.loc["qe1", "DASCS_max_paper"] == "3.0340"      # printed digits kept
    assert r.loc["qe1", "DASCS_max_ours"] == pytest.approx(6.068)
    assert (table["DASCS_max_ratio"] == 2.0).all() and (table["DASCS_mean_ratio"] == 2.0).all()
    # PID aligned by name despite its reversed rows: eps6 is index 14.
    assert r.loc["eps6", "PID_max_ours"] == 14.0 and r.loc["X", "PID_mean_ours"] == 0.0


def test_missing_quantity_is_named(paper):
    short = fake_metrics(np.ones(14), np.ones(14), order=m.QUANTITIES[:-1])
    with pytest.raises(ValueError, match="eps6"):
        table2.build_table2({"DASCS": short}, paper)


def test_empty_metrics_rejected(paper):
    with pytest.raises(ValueError, match="at least one controller"):
        table2.build_table2({}, paper)


def test_non_numeric_paper_value(paper):
    bad = paper.copy()
    bad.loc[0, "DASCS_max"] = "0.96o2"
    with pytest.raises(ValueError, match="DASCS_max"):
        table2.build_table2({"DASCS": fake_metrics(np.ones(15), np.ones(15))}, bad)


def test_write_three_files(table, tmp_path):
    paths = table2.write_table2(table, tmp_path / "table2_paper")
    assert [p.name for p in paths] == ["table2_paper.csv", "table2_paper.md", "table2_paper.tex"]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(p.name for p in paths)

    csv = pd.read_csv(paths[0], dtype={"quantity": str, "unit": str, "DASCS_max_paper": str})
    assert csv["quantity"].tolist() == PAPER_ORDER
    assert csv.loc[3, "DASCS_max_paper"] == "3.0340"
    assert csv["SMRAC_max_ratio"].tolist() == table["SMRAC_max_ratio"].tolist()  # exact

    lines = [ln for ln in paths[1].read_text(encoding="utf-8").splitlines() if ln]
    md, notes = lines[:17], lines[17:]
    assert len(md) == 2 + 15                                 # header, rule, rows
    # what a ratio is, the digits shown, and that the controller without paper columns
    # is no part of the paper
    assert notes == [
        "ratio = ours / paper (above 1: our error is larger than the paper's).",
        "Values to 3 significant digits, the paper's as printed where it gives fewer; the "
        "CSV keeps every digit. ε is given as 1000·ε (dimensionless; the paper prints mm).",
        "PID: not part of the paper (a baseline for context), so it has no paper column."]
    n_cols = len(table.columns)
    assert all(ln.startswith("|") and ln.endswith("|") and ln.count("|") == n_cols + 1
               for ln in md)
    assert "SMRAC max paper" in md[0] and "PID mean ours" in md[0]
    assert "PID max paper" not in md[0]
    assert md[2].split("|")[1].strip() == "X" and md[-1].split("|")[1].strip() == "ε_6"
    assert md[-1].split("|")[2].strip() == "×10⁻³"

    tex = paths[2].read_text(encoding="utf-8")
    lines = tex.splitlines()
    assert lines[0] == r"\begin{tabular}{l" + "r" * (n_cols - 2) + "}"
    assert lines[-4] == r"\end{tabular}" and "PID: not part of the paper" in lines[-1]
    assert lines[-3] == r"\par{\footnotesize ratio = ours / paper (above 1: our error is " \
        r"larger than the paper's).}"
    assert r"$1000\,\varepsilon$" in lines[-2] and "ε" not in tex
    assert r"\toprule" in lines and r"\midrule" in lines and r"\bottomrule" in lines
    body = lines[lines.index(r"\midrule") + 1: lines.index(r"\bottomrule")]
    assert len(body) == 15
    assert all(ln.endswith(r"\\") and ln.count("&") == n_cols - 2 for ln in body)
    assert body[9].startswith(r"$\varepsilon_1$ ($10^{-3}$) & 1.83 &")   # 1.8325, 3 digits
    assert body[3].startswith(r"$q_{e1}$ (mm) & 6.2 & 1.20 & 0.194 &")  # 1.2/6.2


def test_latex_escapes_controller_names(paper):
    tex = table2.table2_latex(table2.build_table2(
        {"PID_v2&50%": fake_metrics(np.ones(15), np.ones(15))}, paper))
    assert r"\multicolumn{2}{c}{PID\_v2\&50\%}" in tex
    assert "PID_v2" not in tex


def test_nan_rendered_as_dash(paper):
    md = table2.table2_markdown(table2.build_table2(
        {"DASCS": fake_metrics(np.full(15, np.nan), np.ones(15))}, paper))
    assert "| – |" in md


@pytest.fixture
def controllers_table(paper):
    """A scenario that is not the paper's: the same controllers as `table`, compared with
    the first listed (SMRAC = 1.2 mm max, 0.25 mm mean on every row)."""
    dascs = fake_metrics(2 * paper["DASCS_max"].astype(float),
                         2 * paper["DASCS_mean"].astype(float), order=paper["quantity"])
    smrac = fake_metrics(np.full(15, 1.2), np.full(15, 0.25))
    pid = fake_metrics(np.zeros(15), np.zeros(15))
    return table2.build_table2({"SMRAC": smrac, "DASCS": dascs, "PID": pid}, paper,
                               compare_with_paper=False)


def test_other_scenario_compares_controllers_not_the_paper(controllers_table, paper):
    expected = ["quantity", "unit", "SMRAC_max_ours", "SMRAC_mean_ours"]
    for ctrl in ("DASCS", "PID"):
        for stat in ("max", "mean"):
            expected += [f"{ctrl}_{stat}_ours", f"{ctrl}_{stat}_ratio_to_SMRAC"]
    assert controllers_table.columns.tolist() == expected         # no paper column
    assert controllers_table["quantity"].tolist() == PAPER_ORDER  # the paper's rows
    r = controllers_table.set_index("quantity")
    # DASCS qe1 max is 2 x 3.0340 = 6.068 mm against SMRAC's 1.2 mm.
    assert r.loc["qe1", "DASCS_max_ratio_to_SMRAC"] == pytest.approx(6.068 / 1.2, rel=1e-15)
    assert r.loc["X", "DASCS_mean_ratio_to_SMRAC"] == pytest.approx(2 * 0.0226 / 0.25, rel=1e-15)
    assert (controllers_table["PID_max_ratio_to_SMRAC"] == 0.0).all()


def test_other_scenario_ignores_the_paper_values(paper):
    """Only the paper's row layout is used: a non-number in it does not matter."""
    bad = paper.copy()
    bad.loc[0, "DASCS_max"] = "0.96o2"
    table = table2.build_table2({"DASCS": fake_metrics(np.ones(15), np.ones(15))}, bad,
                                compare_with_paper=False)
    assert table.columns.tolist() == ["quantity", "unit", "DASCS_max_ours", "DASCS_mean_ours"]


def test_other_scenario_renderings(controllers_table):
    md = table2.table2_markdown(controllers_table).splitlines()
    header = [cell.strip() for cell in md[0].strip("|").split("|")]
    assert header[:6] == ["Quantity", "Unit", "SMRAC max ours", "SMRAC mean ours",
                          "DASCS max ours", "DASCS max / SMRAC"]
    assert not any("paper" in cell for cell in header)
    qe1 = [cell.strip() for cell in md[5].strip("|").split("|")]
    assert qe1[:6] == ["q_e1", "mm", "1.20", "0.250", "6.07", "5.06"]   # 6.068/1.2, 3 digits
    assert "/ SMRAC = that controller's value over SMRAC's (below 1: smaller errors than " \
        "SMRAC)." in md
    tex = table2.table2_latex(controllers_table)
    assert r"\multicolumn{2}{c}{SMRAC} & \multicolumn{4}{c}{DASCS}" in tex
    assert "max / SMRAC" in tex and "paper" not in tex


def _digits(cell: str) -> int:
    mantissa = cell.split("e")[0].replace(".", "").lstrip("-").lstrip("0")
    return len(mantissa)


def test_markdown_digits_are_consistent(table):
    """Every value of ours and every ratio has exactly 3 significant digits; the paper's
    at most 3 (those printed with fewer as printed, e.g. 4.6 and 5): no 4.6 beside 3.0340
    beside 0.08257."""
    md = table2.table2_markdown(table).splitlines()
    header = [cell.strip() for cell in md[0].strip("|").split("|")]
    rows = [[cell.strip() for cell in line.strip("|").split("|")] for line in md[2:17]]
    for row in rows:
        for name, cell in zip(header[2:], row[2:]):
            if name.endswith("paper"):
                assert _digits(cell) <= 3, (name, cell)
            elif cell != "0":        # the fixture's PID has a zero error on row X
                assert _digits(cell) == 3, (name, cell)
    by_quantity = {row[0]: dict(zip(header, row)) for row in rows}
    assert by_quantity["q_e1"]["DASCS max paper"] == "3.03"      # printed 3.0340
    assert by_quantity["X"]["SMRAC max paper"] == "4.6"          # printed 4.6
    assert by_quantity["q_e4"]["SMRAC max paper"] == "5"         # printed 5


def test_other_scenario_labels_the_controllers_not_in_the_paper(controllers_table):
    """A scenario not set against the paper has no paper column to tell a baseline from
    the paper's controllers: the controllers named in ``context`` get a note."""
    md = table2.table2_markdown(controllers_table, context=["PID"]).splitlines()
    assert "PID: not part of the paper (a baseline for context)." in md
    assert not any(line.startswith(("SMRAC:", "DASCS:")) for line in md)
    assert "PID: not part of the paper" not in table2.table2_markdown(controllers_table)
    assert "PID: not part of the paper" in table2.table2_latex(controllers_table, ["PID"])
