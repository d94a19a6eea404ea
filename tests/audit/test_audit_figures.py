"""The figures' descriptions on tiny papers (dascs_repro.audit.paper.figures).

A caption and the text describing a figure differently is one finding; a sentence about
a figure that names another of the paper's quantities than its caption is one finding; a
statement about figures that Table 2 does not support by the paper's own "much" is one
finding; and what the transcription cannot check is passed through for the report.
"""

from __future__ import annotations

import pandas as pd
import pytest

from dascs_repro.audit.paper.figures import (check_figures, figure_statements,
                                             named_quantities, unchecked_statements)
from dascs_repro.audit.paper_data import paper_from_mappings
from dascs_repro.audit.records import AuditError, Finding, PassedCheck

#: Two of the paper's quantities as figures.yaml defines them.
QUANTITIES = [
    {"name": "synchronization error", "symbols": ["ε_i"], "ours": "eps", "location": "eq. 7",
     "quote": "where ε_i represents the synchronization error"},
    {"name": "actuator length", "symbols": ["q_i"], "ours": "q", "location": "eq. 41",
     "quote": "the actuator lengths q_i for all legs"}]


def split(results) -> tuple[dict, dict]:
    return ({r.id: r for r in results if isinstance(r, Finding)},
            {r.id: r for r in results if isinstance(r, PassedCheck)})


def figure(number: int, caption_shows: str, text_shows: list[str]) -> dict:
    return {"number": number, "caption": "Simulink model.", "caption_location": "caption",
            "shows": caption_shows,
            "descriptions": [{"location": f"sentence {k}", "quote": f"Figure {number} shows",
                              "shows": s} for k, s in enumerate(text_shows)]}


@pytest.mark.parametrize("text_shows, flagged", [
    (["a visualization of the model"], True),      # as the paper's Figure 7
    (["the block diagram", "the block diagram"], False),
])
def test_caption_against_text(text_shows, flagged):
    paper = paper_from_mappings(figures={"figures": [figure(7, "the block diagram", text_shows)]})
    found, ok = split(check_figures(paper))
    assert ("FIG7-caption-vs-text" in found) is flagged
    assert ("FIG7-caption-vs-text" in ok) is not flagged
    if flagged:
        finding = found["FIG7-caption-vs-text"]
        assert finding.location == "caption; sentence 0"
        assert finding.paper_value == ("text: a visualization of the model; "
                                       "caption: the block diagram")
        assert "no image to say which is right" in finding.detail


def table2(y_max_dascs: str) -> pd.DataFrame:
    """Rows Y, qe1, qe2: qe's SMRAC/DASCS means 3.5 and 4 (the 'much higher' reference)."""
    return pd.DataFrame({
        "quantity": ["Y", "qe1", "qe2"], "printed_label": ["Y(mm)", "q1 (mm)", "q2 (mm)"],
        "unit_printed": ["mm"] * 3, "SMRAC_max": ["1.8", "6", "6"],
        "DASCS_max": [y_max_dascs, "3", "3"], "SMRAC_mean": ["0.5", "0.35", "0.4"],
        "DASCS_mean": ["0.025", "0.1", "0.1"]})


def much_smaller(y_max_dascs: str, much: bool = True):
    item = {"id": "FIG13-much", "figures": [13, 14], "location": "paragraph 6", "quote": "q",
            "statement": "a much smaller deviation", "rows": ["Y"],
            "statistics": ["max", "mean"], "lower": "DASCS", "higher": "SMRAC",
            "basis": "the only numbers"}
    if much:
        item["much"] = {"rows": ["qe1", "qe2"], "statistic": "mean", "location": "paragraph 4",
                        "quote": "much higher"}
    return check_figures(paper_from_mappings(table2=table2(y_max_dascs),
                                             figures={"figures": [],
                                                      "table2_statements": [item]}))


def test_much_smaller_is_judged_by_the_papers_own_much():
    # The paper's "much higher" ATEs are 3.5x at least; Y max 1.8 against 1.63 is 1.1x.
    found, _ = split(much_smaller("1.63"))
    finding = found["FIG13-much"]
    assert "SMRAC / DASCS at least 3.5, the least Table 2 ratio of the means" in finding.detail
    assert "fails for 1 of 2 values: Y max 1.8/1.63 = 1.104" in finding.detail
    assert finding.location == "paragraph 6; Section 4.2, Table 2"
    # A Y maximum 4x smaller supports it: the check passes.
    found, ok = split(much_smaller("0.45"))
    assert not found and "on every row" in ok["FIG13-much"].detail


def test_without_much_a_comparison_needs_only_the_order():
    found, ok = split(much_smaller("1.63", much=False))
    assert not found and "SMRAC / DASCS above 1 on every row" in ok["FIG13-much"].detail
    found, _ = split(much_smaller("1.9", much=False))
    assert "Y max 1.8/1.9" in found["FIG13-much"].detail


def test_unchecked_statements_are_passed_through():
    item = {"figures": [8], "location": "paragraph 3", "quote": "red and blue",
            "what": "colours", "why": "image only"}
    paper = paper_from_mappings(figures={"figures": [], "transcription": "No images.",
                                         "unchecked": [item]})
    assert unchecked_statements(paper) == {"transcription": "No images.", "statements": [item]}


def quantity_paper(*quotes: str, caption="Synchronization errors of DASCs.") -> object:
    """A paper whose Figure 9 has ``caption`` and one description per quote."""
    fig = {"number": 9, "caption": caption, "caption_location": "caption of Figure 9",
           "shows": "sync", "descriptions": [{"location": f"sentence {k}", "quote": q,
                                              "shows": "sync"} for k, q in enumerate(quotes)]}
    return paper_from_mappings(figures={"figures": [fig], "quantities": QUANTITIES})


@pytest.mark.parametrize("quote, flagged", [
    # as the paper's Figure 8: the synchronization errors, then 'actuator lengths, q_i'
    ("the synchronization errors of the six legs (actuator lengths, q_i for i = 1..6)", True),
    ("the synchronization errors ε_i of the six legs", False),
    ("the q_{ei} of the legs", False),          # q_i is not q_{ei}
    ("the six legs' lengths q_i", True),        # by symbol alone
])
def test_a_sentence_naming_another_quantity_is_a_finding(quote, flagged):
    found, ok = split(check_figures(quantity_paper(quote)))
    assert ("FIG9-named-quantity" in found) is flagged
    assert ("FIG9-named-quantity" in ok) is not flagged
    if flagged:
        finding = found["FIG9-named-quantity"]
        assert finding.kind == "internal" and finding.severity == "minor"
        assert "actuator length q_i" in finding.paper_value
        assert "the synchronization errors ε_i" in finding.expected_value
        assert "'the actuator lengths q_i for all legs'" in finding.detail  # its definition


def test_a_caption_naming_no_quantity_is_not_checked():
    found, ok = split(check_figures(quantity_paper("the q_i", caption="Motion tracking.")))
    assert "FIG9-named-quantity" not in found | ok


def test_named_quantities_by_name_any_case_or_symbol():
    paper = quantity_paper("x")
    assert [q["name"] for q in named_quantities(paper, "Synchronization Errors")] == [
        "synchronization error"]
    assert [q["name"] for q in named_quantities(paper, "ε_i and q_i")] == [
        "synchronization error", "actuator length"]
    assert named_quantities(paper, "q_{ei}, q_id, ε_{i}") == []


def test_a_definition_without_its_name_or_symbol_is_refused():
    bad = [{**QUANTITIES[0], "quote": "where ε_i is defined"}]
    paper = paper_from_mappings(figures={"figures": [], "quantities": bad})
    with pytest.raises(AuditError, match="synchronization error.*must hold its name"):
        named_quantities(paper, "text")


def test_figure_statements_gathers_every_sentence_once():
    item = {"figures": [9, 10], "location": "p. 3", "quote": "the same sentence",
            "what": "w", "why": "y"}
    paper = paper_from_mappings(figures={
        "figures": [{"number": 9, "caption": "c", "caption_location": "c", "shows": "s",
                     "descriptions": [{"location": "p. 3", "quote": "the same sentence",
                                       "shows": "s"}]}],
        "unchecked": [item, {**item, "quote": "another", "figures": [9]}]})
    assert [(s["quote"], s["source"]) for s in figure_statements(paper, 9)] == [
        ("the same sentence", "descriptions"), ("another", "unchecked")]
    assert [s["quote"] for s in figure_statements(paper, 10)] == ["the same sentence"]


def test_real_paper_figures(paper):
    found, ok = split(check_figures(paper))
    assert set(found) == {"FIG6-caption-vs-text", "FIG7-caption-vs-text", "FIG13-14-much-smaller",
                          "FIG8-named-quantity"}
    assert {f"FIG{n}-named-quantity" for n in (9, 10, 11, 12)} <= set(ok)
    assert "actuator length q_i" in found["FIG8-named-quantity"].paper_value
    assert {"FIG8-much-smaller", "FIG11-12-better", "FIG13-14-farther"} <= set(ok)
    assert "Y max 1.8/1.63 = 1.104" in found["FIG13-14-much-smaller"].detail
    assert len(unchecked_statements(paper)["statements"]) >= 6
