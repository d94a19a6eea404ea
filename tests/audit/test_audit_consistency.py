"""Numeric consistency checks on a tiny hand-made paper (dascs_repro.audit.paper.consistency).

Each check meets one planted inconsistency, which it must report, and one consistent
case, which it must pass.
"""

from __future__ import annotations

from decimal import Decimal

import pandas as pd
import pytest

from dascs_repro.audit.paper.consistency import (check_counts, check_derived, check_duplicates,
                                                 check_leg_outliers, check_lists,
                                                 check_text_vs_table, round_like)
from dascs_repro.audit.paper_data import paper_from_mappings
from dascs_repro.audit.records import Finding, PassedCheck

ROWS = ["q1", "q2", "q3"]


def table2(**columns) -> pd.DataFrame:
    """Three rows q1..q3 (unit mm) with the given value columns."""
    return pd.DataFrame({"quantity": ROWS, "printed_label": [f"{q} (mm)" for q in ROWS],
                         "unit_printed": ["mm"] * 3, **columns})


def text_list(list_id: str, values: list[str], unit: str = "mm", quantity: str = "q") -> dict:
    return {"id": list_id, "what": f"list {list_id}", "quantity": quantity, "unit": unit,
            "values": values, "expected_count": 3, "count_basis": "three legs",
            "location": f"paragraph of {list_id}", "quote": " ".join(values)}


def tiny_paper(lists: list[dict], checks: dict, **columns):
    return paper_from_mappings(table2=table2(**columns), text={"lists": lists}, checks=checks)


def findings(results) -> dict[str, Finding]:
    return {r.id: r for r in results if isinstance(r, Finding)}


def passed(results) -> dict[str, PassedCheck]:
    return {r.id: r for r in results if isinstance(r, PassedCheck)}


# --- text vs table -------------------------------------------------------------------

COLUMN = {"B_mean": ["0.0988", "0.0905", "0.341"]}


def vs_table(values: list[str]):
    spec = {"text_vs_table": [{"list": "L", "column": "B_mean", "rows": ROWS}]}
    return check_text_vs_table(tiny_paper([text_list("L", values)], spec, **COLUMN))


def test_equal_list_passes_and_rounded_value_is_noted():
    results = vs_table(["0.0988", "0.0905", "0.34"])  # 0.34 = 0.341 at two decimals
    assert not findings(results)
    assert "leg 3: 0.34 for 0.341" in passed(results)["L-vs-table"].detail


def test_value_that_does_not_round_to_the_table_is_a_mismatch():
    results = findings(vs_table(["0.0988", "0.0905", "0.35"]))
    assert list(results) == ["L-vs-table"]
    finding = results["L-vs-table"]
    assert finding.kind == "text_vs_table"
    assert "Leg 3 is 0.35 in the text, 0.341 in Table 2 row q3." in finding.detail
    assert finding.location == "paragraph of L; Section 4.2, Table 2, column 'B_mean', rows 'q3 (mm)'"


def test_slipped_decimal_point_is_named():
    results = findings(vs_table(["0.0988", "0.905", "0.341"]))
    assert list(results) == ["L-vs-table"]
    assert "0.905 is 10^1 × the table value" in results["L-vs-table"].detail


def test_inserted_value_is_one_finding_with_the_count_not_a_shift():
    # As the paper's ATE list: an extra value 10 x leg 1's, later legs shifted by one.
    # One defect, one finding: the extra value explains the count (4 values, 3 legs),
    # so check_counts does not report that list again.
    paper = tiny_paper([text_list("L", ["0.0988", "0.988", "0.0905", "0.341"])],
                       {"text_vs_table": [{"list": "L", "column": "B_mean", "rows": ROWS}]},
                       **COLUMN)
    results = findings(check_text_vs_table(paper))
    assert list(results) == ["L-vs-table"]
    detail = results["L-vs-table"].detail
    assert "The list has 4 values for 3 legs" in detail
    assert "10^1 × Table 2 row q1 (0.0988)" in detail
    assert "text value 3 = Table 2 q2" in detail
    assert not findings(check_counts(paper))


def test_skipped_and_foreign_values_are_one_finding_as_in_the_ase_list():
    # As the paper's SMRAC ASE list: table value 2 skipped, a foreign value inserted.
    results = findings(vs_table(["0.0988", "0.341", "0.54"]))
    assert list(results) == ["L-vs-table"]
    detail = results["L-vs-table"].detail
    assert "Table 2 row q2 (0.0905) is missing from the text." in detail
    assert "0.54, matches no Table 2 value left after the alignment: it appears nowhere" in detail


def test_swapped_values_are_reported_out_of_order():
    results = findings(vs_table(["0.0988", "0.341", "0.0905"]))
    assert "out of order" in results["L-vs-table"].detail


# --- counts -----------------------------------------------------------------------------

def test_count_of_values_against_named_legs():
    paper = tiny_paper([text_list("ok", ["1", "2", "3"]), text_list("long", ["1", "2", "3", "4"])],
                       {}, B_mean=["1", "2", "3"])
    results = check_counts(paper)
    assert list(findings(results)) == ["long-count"]
    assert findings(results)["long-count"].kind == "internal"
    assert "ok-count" in passed(results)


# --- derived ----------------------------------------------------------------------------

def derived_paper(printed: list[str], b_text=("0.0988", "0.0905", "0.0860"),
                  candidates=("half_up", "floor")):
    """Percentages P = 100 A/B of three legs, the text lists A and B beside them, and
    B compared with Table 2 (its text_vs_table check), as the paper's ATE lists."""
    spec = {"derived": [{
        "id": "P", "list": "P", "scale": "100", "rounding_candidates": list(candidates),
        "numerator": {"column": "A_mean", "rows": ROWS},
        "denominator": {"column": "B_mean", "rows": ROWS},
        "alternatives": {"numerator": "A", "denominator": "B"}}],
        "text_vs_table": [{"list": "B", "column": "B_mean", "rows": ROWS}]}
    lists = [text_list("P", printed, unit="%", quantity="ratio"),
             text_list("A", ["0.379", "0.323", "0.34"]),
             text_list("B", list(b_text))]
    # 100 A/B from the table: 383.60..., 356.90..., 396.51...
    return tiny_paper(lists, spec, A_mean=["0.379", "0.323", "0.341"],
                      B_mean=["0.0988", "0.0905", "0.0860"])


def derived(printed: list[str], candidates=("half_up", "floor")):
    return check_derived(derived_paper(printed, candidates=candidates))


def test_rounding_rule_is_inferred_and_consistent_values_pass():
    results = derived(["383", "356", "396"])
    assert not findings(results)
    assert "is floor (half_up: 0 of 3, floor: 3 of 3)" in passed(results)["P-rounding"].detail


def test_value_computed_from_the_texts_accepted_rounding_is_no_slip():
    # As the paper's 395 % for leg 6: 100 x 0.34 / 0.0860 = 395.3, with 0.34 the text's
    # printing of Table 2's 0.341, which the text-vs-table check accepts. The table gives
    # 396, but the text computed from its own accepted number: it passes, with a note.
    results = derived(["383", "356", "395"])
    assert not findings(results)
    detail = passed(results)["P-values"].detail
    assert "leg 3: 395, computed from the text's own 0.34 (text A value 3, 0.34)" in detail
    assert "Table 2 gives 100 × 0.341 / 0.0860 = 396.512, floor-rounded to 396" in detail


def test_value_computed_from_a_stray_text_value_joins_that_lists_finding():
    # As the paper's 321 % for leg 3, computed from its stray 0.988: list B prints 0.905
    # for leg 2 (Table 2: 0.0905, a slipped decimal point), and the percentage printed
    # for leg 2, 35 %, is 100 x 0.323 / 0.905 = 35.69 floored: the stray value again.
    paper = derived_paper(["383", "35", "396"], b_text=("0.0988", "0.905", "0.0860"))
    alone = findings(check_derived(paper))
    assert list(alone) == ["P-leg2"]
    assert "reproduced by 0.323 (Table 2) / 0.905 (text B value 2, 0.905)" in alone["P-leg2"].detail
    # One defect, one finding: in check_lists the percentage joins list B's finding.
    merged = findings(check_lists(paper))
    assert list(merged) == ["B-vs-table"]
    finding = merged["B-vs-table"]
    assert finding.location.endswith("; paragraph of P")
    assert finding.paper_value.endswith("; P leg 2: 35%")
    assert finding.expected_value.endswith("; P leg 2: 356%")
    assert "The same slip reaches P (paragraph of P): leg 2 prints 35%" in finding.detail
    assert "0.905 is 10^1 × the table value" in finding.detail


def test_value_no_combination_explains_is_a_finding():
    results = findings(check_lists(derived_paper(["383", "356", "371"])))
    assert list(results) == ["P-leg3"]
    finding = results["P-leg3"]
    assert finding.kind == "derived_claim"
    assert (finding.paper_value, finding.expected_value) == ("371%", "396%")
    assert "No same-leg combination of table and text values reproduces it." in finding.detail


def test_half_up_wins_when_it_reproduces_more():
    results = derived(["384", "357", "397"])
    assert not findings(results)
    assert "is half_up" in passed(results)["P-rounding"].detail


@pytest.mark.parametrize("value, printed, mode, expected", [
    ("396.51", "395", "floor", "396"), ("396.51", "395", "half_up", "397"),
    ("0.17933", "0.18", "half_up", "0.18"), ("2.5", "3", "half_even", "2"),
])
def test_round_like_uses_the_printed_decimals(value, printed, mode, expected):
    assert round_like(Decimal(value), printed, mode) == Decimal(expected)


# --- duplicates -------------------------------------------------------------------------

def test_repeat_with_four_significant_digits_is_noted_not_a_finding():
    # Suspicious, not an inconsistency (config/paper/README.md: a finding is an
    # inconsistency): the 4-digit repeat is named in the passed check, the 2-digit one
    # (chance) is not.
    paper = tiny_paper([], {"duplicates": {"min_significant_digits": 4,
                                           "columns": ["A_max", "B_max"]}},
                       A_max=["6.2", "6.1", "6.2"], B_max=["0.9329", "1.4477", "0.9329"])
    results = check_duplicates(paper)
    assert not findings(results)
    noted = passed(results)["DUP-table2-B_max"].detail
    assert "rows q1, q3" in noted and "are all 0.9329, 4 significant digits" in noted
    assert "Suspicious, not an inconsistency" in noted and "no finding" in noted
    assert "no value with 4 or more significant digits repeats" in \
        passed(results)["DUP-table2-A_max"].detail


# --- a leg far from the others ----------------------------------------------------------

def test_a_leg_far_from_the_others_is_noted_with_its_tenfold_reading_not_a_finding():
    """q1 of B_mean is 0.002 against 0.02 and 0.03: 0.08 of their mean, below 1/4; ten
    times it, 0.02, would be 0.8 of it. A_mean's legs are within 4x: passed plainly."""
    spec = {"leg_outliers": {"factor": 4, "columns": ["A_mean", "B_mean"],
                             "rows": {"q": ROWS}}}
    results = check_leg_outliers(tiny_paper([], spec, A_mean=["0.3", "0.2", "0.5"],
                                            B_mean=["0.002", "0.02", "0.03"]))
    assert not findings(results)
    noted = passed(results)["OUTLIER-table2-B_mean"].detail
    assert noted.startswith("row q1 ('q1 (mm)'), 0.002, is 0.08 of the mean of the other 2 "
                            "legs' (0.025) (0.02 would be 0.8 of it)")
    assert "Suspicious, not an inconsistency" in noted and "no finding" in noted
    assert passed(results)["OUTLIER-table2-A_mean"].detail == (
        "every leg within 4x of its other legs' mean (0.5 to 2 of it)")


def test_a_leg_far_above_the_others_is_noted_too_and_the_factor_is_the_config_s():
    """With factor 2: 0.7 against 0.3 and 0.3 is 2.33 of their mean (noted, and neither
    0.07 nor 7 would be within 2x); 0.3 is 0.6 of 0.5 (not noted)."""
    spec = {"leg_outliers": {"factor": 2, "columns": ["A_mean"], "rows": {"q": ROWS}}}
    detail = passed(check_leg_outliers(tiny_paper([], spec, A_mean=["0.3", "0.3", "0.7"])))[
        "OUTLIER-table2-A_mean"].detail
    assert detail.startswith("row q3 ('q3 (mm)'), 0.7, is 2.33 of the mean of the other 2 "
                             "legs' (0.3): the six legs")
    assert "row q1" not in detail and "row q2" not in detail
