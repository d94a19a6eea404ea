"""The paper's sentences about Figures 8-14 beside our figures
(dascs_repro.audit.figure_descriptions), on the real paper data and synthetic runs."""

from __future__ import annotations

import dataclasses

import pytest

from audit_helpers import metrics_table, run_configs
from conftest import PAPER_DIR
from dascs_repro.audit.claims.conditions import run_conditions, settling_rules
from dascs_repro.audit.claims.evaluation import evaluate_claims
from dascs_repro.audit.paper_data import load_paper
from dascs_repro.audit.figure_descriptions import OUR_PLOTS, describe_figures, our_quantity
from dascs_repro.audit.runner import run_audit
from dascs_repro.outputs.figure_names import FIGURE_STEMS, PER_CONTROLLER_FIGURES


PAPER = load_paper(PAPER_DIR)


def run(config, smrac_level: float, dascs_level: float = 1.0, **dascs) -> list[dict]:
    """The figure descriptions of a synthetic paper run (the claims' verdicts as
    run_audit gives them, without the paper's own checks)."""
    metrics = {"DASCS": metrics_table(dascs_level, True, 0.4, **dascs),
               "SMRAC": metrics_table(smrac_level, False)}
    conditions = {"paper": run_conditions(PAPER, run_configs(config))}
    claims, _ = evaluate_claims(PAPER, {"paper": metrics}, conditions,
                                settling_rules(config["metrics"]))
    return describe_figures(PAPER, claims, metrics, "paper")


def statement(figures: list[dict], number: int, start: str) -> dict:
    """The one sentence about Figure ``number`` whose quote starts with ``start``."""
    [found] = [s for f in figures if f["number"] == number for s in f["statements"]
               if s["quote"].startswith(start)]
    return found


@pytest.fixture(scope="module")
def without_runs():
    return run_audit(PAPER_DIR)["figure_descriptions"]


def test_every_figure_of_ours_has_its_papers_sentences(without_runs):
    assert [f["stem"] for f in without_runs] == list(FIGURE_STEMS)
    assert [f["number"] for f in without_runs] == [8, 9, 10, 11, 12, 13, 14]
    assert all(f["statements"] for f in without_runs)
    assert without_runs[0]["caption"] == "Time responses of synchronization errors for SMRAC and DASCS."


def test_our_plotted_quantity_is_the_one_the_figure_code_draws():
    """OUR_PLOTS agrees with the kinds the figure code draws for Figures 9-12, and covers
    every stem."""
    for stem, kind, _ in PER_CONTROLLER_FIGURES:
        assert our_quantity(stem) == kind
    assert {our_quantity(s) for s in FIGURE_STEMS} <= set(OUR_PLOTS.values())
    with pytest.raises(ValueError, match="fig99_other: not one of our figures"):
        our_quantity("fig99_other")


def test_figure_8_names_q_i_beside_the_eps_ours_plots(without_runs):
    fig8 = without_runs[0]
    assert fig8["plots"].startswith("synchronization errors ε_i (eps1..eps6)")
    s = statement(without_runs, 8, "Figure 8 shows")
    assert s["names"] == ["synchronization error", "actuator length"]
    assert "actuator length too" in s["quantity_verdict"]
    assert "FIG8-named-quantity" in s["quantity_verdict"]
    assert s["behaviour"] is None           # it says what the figure shows, no behaviour
    same = statement(without_runs, 9, "as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to")
    assert same["quantity_verdict"] == "names the synchronization error, which our figure plots"


def test_without_runs_every_behaviour_cannot_be_tested(without_runs):
    behaviours = [s["behaviour"] for f in without_runs for s in f["statements"] if s["behaviour"]]
    assert behaviours and {b["verdict"] for b in behaviours} == {"cannot be tested"}


@pytest.mark.parametrize("smrac, verdict", [(100.0, "holds here"), (2.0, "does not reproduce here"),
                                           (0.5, "does not reproduce here")])
def test_much_smaller_against_the_papers_own_bound(config, smrac, verdict):
    """'much smaller' (Figure 8): our SMRAC / DASCS ASE at least the least ATE ratio of
    Table 2 (3.50): 100 passes, 2 and 0.5 do not."""
    s = statement(run(config, smrac), 8, "As we can see")
    assert s["behaviour"]["verdict"] == verdict
    assert "at least 3.498" in s["behaviour"]["test"]
    assert f"eps1 mean {smrac:g}" in s["behaviour"]["detail"]


def test_farther_is_any_margin(config):
    """'gets off track farther' (Figures 13-14) needs a ratio above 1 only."""
    s = statement(run(config, 2.0), 13, "As the figures show")
    assert s["behaviour"]["verdict"] == "holds here"
    assert "above 1" in s["behaviour"]["test"]


def test_a_statement_about_the_image_follows_its_claims(config):
    """'takes 5 s ... while the SMRAC fails' holds when DASCS settles (0.4 s) and SMRAC
    does not, under every rule; a DASCS that settles under one rule only fails."""
    s = statement(run(config, 3.0), 8, "the DASCS takes 5 s")
    assert s["behaviour"]["test"] == "claims dascs-settles-in-5s, smrac-legs-fail-to-settle"
    assert s["behaviour"]["verdict"] == "holds here"
    s = statement(run(config, 3.0, settled_abs=False), 8, "the DASCS takes 5 s")
    assert s["behaviour"]["verdict"] == "does not reproduce here"
    assert "dascs-settles-in-5s (absolute): does not reproduce here" in s["behaviour"]["detail"]


def test_a_statement_without_a_measure_says_why(config):
    s = statement(run(config, 3.0), 8, "for the DASCS and the SMRAC, indicated in red")
    assert s["behaviour"] == {"test": "none", "verdict": "cannot be tested",
                              "detail": "a property of the image only"}


def test_an_unknown_claim_is_refused():
    unchecked = [{**u, "claims": ["no-such-claim"]} if "claims" in u else u
                 for u in PAPER.figures["unchecked"]]
    paper = dataclasses.replace(PAPER, figures={**PAPER.figures, "unchecked": unchecked})
    with pytest.raises(ValueError, match="no-such-claim"):
        describe_figures(paper, [], None, "paper")
