"""The paper's descriptions of Figures 8-14 beside what our figures show in one run.

For each of our figures (:data:`~dascs_repro.outputs.figure_names.FIGURE_STEMS`), every
sentence of config/paper/figures.yaml about the paper's figure of that number
(:func:`~dascs_repro.audit.paper.figures.figure_statements`) is set beside our run:

* the quantity: which of the paper's quantities the sentence names
  (:func:`~dascs_repro.audit.paper.figures.named_quantities`) against the one our figure
  plots; a sentence naming another quantity is the paper's finding
  ``FIG<n>-named-quantity`` (:mod:`dascs_repro.audit.paper.figures`);
* the behaviour it states, measured on our run: a statement Table 2 bears on by the same
  rows and statistics on our metrics (``higher`` over ``lower`` above 1, and at least the
  paper's own bound for "much"); a statement about the image by the claims of
  claims.yaml that test it (its ``claims``: every verdict of each in the scenario); one
  with neither "cannot be tested", with the reason figures.yaml gives.

A behaviour our run does not show is a verdict on this reproduction ("does not reproduce
here"), not a finding about the paper: the paper's figure is not in the transcription, so
our run cannot say that its description of it is wrong (:mod:`dascs_repro.audit.records`).
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from dascs_repro.audit.claims.runs import cell, indexed_runs
from dascs_repro.audit.paper.figures import figure_statements, named_quantities, table2_ratio
from dascs_repro.audit.paper_data import PaperData
from dascs_repro.audit.records import VERDICTS, ClaimResult, format_number
from dascs_repro.outputs.figure_names import FIGURE_STEMS

__all__ = ["OUR_PLOTS", "our_quantity", "describe_figures"]

#: What each of our figures plots, by the words of its stem: the column prefix of our
#: series (docs/data-contracts.md), which figures.yaml ``quantities`` names; the paths
#: (13, 14) plot the platform's position, no quantity of that list.
OUR_PLOTS = {"sync_errors": "eps", "tracking_errors": "qe", "xy_tracking": "x, y",
             "xyz_tracking": "x, y, z"}
#: Our metrics column of a Table 2 statistic.
_METRIC = {"max": "max_abs", "mean": "mean_abs"}
_HOLDS, _FAILS, _UNTESTABLE = VERDICTS


def our_quantity(stem: str) -> str:
    """The column prefix (or columns) our figure ``stem`` plots (:data:`OUR_PLOTS`)."""
    words = stem.split("_", 1)[1]
    for key, prefix in OUR_PLOTS.items():
        if words == key or words.startswith(key + "_"):
            return prefix
    raise ValueError(f"{stem}: not one of our figures' stems ({', '.join(OUR_PLOTS)})")


def describe_figures(paper: PaperData, claims: list[ClaimResult],
                     metrics: Mapping[str, pd.DataFrame] | None, scenario: str) -> list[dict]:
    """Each of our figures beside every sentence of the paper about its figure.

    Parameters
    ----------
    claims : list of ClaimResult
        The claims' verdicts (:func:`~dascs_repro.audit.claims.evaluation.evaluate_claims`).
    metrics : mapping of controller to DataFrame, or None
        Metrics of ``scenario``'s runs (:func:`dascs_repro.analysis.metrics.read_metrics`);
        None: no run, every behaviour "cannot be tested".
    scenario : str
        The run the figures are of (the article's headline scenario).

    Returns
    -------
    list of dict
        One per figure, in figure order: ``number``, ``caption``, ``stem``, ``plots`` (our
        quantity: its name and symbol, or the columns), ``statements``: per sentence
        ``quote``, ``location``, ``names`` (the paper's quantities it names),
        ``quantity_verdict`` and ``behaviour`` (``test``, ``verdict``, ``detail``).
    """
    quantities = {q["ours"]: q for q in paper.figures.get("quantities", [])}
    tables = indexed_runs(metrics, scenario) if metrics else {}
    by_id = {c.id: c for c in claims}
    captions = {f["number"]: f for f in paper.figures.get("figures", [])}
    out = []
    for stem in FIGURE_STEMS:
        number = int(stem[3:5])
        ours = our_quantity(stem)
        plotted = quantities.get(ours)
        plots = (f"{plotted['name']}s {plotted['symbols'][0]} ({ours}1..{ours}6)" if plotted
                 else f"platform's position ({ours})")
        statements = []
        for s in figure_statements(paper, number):
            names = [q["name"] for q in named_quantities(paper, s["quote"])]
            statements.append({
                "quote": s["quote"], "location": s["location"], "names": names,
                "quantity_verdict": _quantity_verdict(names, plotted, number),
                "behaviour": _behaviour(paper, s, tables, by_id, scenario)})
        out.append({"number": number, "caption": captions[number]["caption"], "stem": stem,
                    "plots": plots, "statements": statements})
    return out


def _quantity_verdict(names: list[str], plotted: dict | None, number: int) -> str:
    """Whether the quantities a sentence names are the one our figure plots."""
    if not names:
        return "names none of the paper's quantities"
    if plotted is None:
        return f"names the {', '.join(names)}; our figure plots the platform's position"
    others = [n for n in names if n != plotted["name"]]
    if not others:
        return f"names the {plotted['name']}, which our figure plots"
    return (f"names the {' and the '.join(others)} too; our figure plots the "
            f"{plotted['name']}s, as the caption says (finding FIG{number}-named-quantity)")


def _behaviour(paper, statement, tables, claims, scenario) -> dict | None:
    """The behaviour a sentence states, measured on our run; None for a sentence that
    only says what the figure shows."""
    item = statement["item"]
    if statement["source"] == "table2_statements":
        return _table2_behaviour(paper, item, tables)
    if statement["source"] == "unchecked":
        if "claims" not in item:
            return {"test": "none", "verdict": _UNTESTABLE, "detail": item["why"]}
        return _claims_behaviour(item["claims"], claims, scenario)
    return None


def _table2_behaviour(paper: PaperData, item: Mapping, tables) -> dict:
    """The statement's Table 2 rows and statistics on our metrics: ``higher`` over
    ``lower`` above 1 and, with ``much``, at least the paper's least Table 2 ratio of
    what it calls so."""
    higher, lower = item["higher"], item["lower"]
    bound, bound_text = 1.0, "above 1"
    if "much" in item:
        much = item["much"]
        bound = float(min(table2_ratio(paper, row, much["statistic"], higher, lower)
                          for row in much["rows"]))
        bound_text = (f"at least {format_number(bound)}, the least Table 2 ratio of the "
                      f"{much['statistic']}s of {', '.join(much['rows'])} that the paper "
                      f"calls '{much['quote']}'")
    test = (f"{higher} / {lower} of our {', '.join(item['statistics'])} of "
            f"{', '.join(item['rows'])} {bound_text}")
    rows, failing, missing = [], [], []
    for statistic in item["statistics"]:
        for row in item["rows"]:
            a = cell(tables, higher, row, _METRIC[statistic])
            b = cell(tables, lower, row, _METRIC[statistic])
            if a is None or not b:
                missing.append(f"{row} {statistic}")
                continue
            rows.append(f"{row} {statistic} {format_number(a / b)}")
            if not (a / b > 1 and a / b >= bound):
                failing.append(f"{row} {statistic}")
    if missing:
        return {"test": test, "verdict": _UNTESTABLE,
                "detail": f"no value of ours for {', '.join(missing)}"}
    verdict = _FAILS if failing else _HOLDS
    detail = (f"Fails for {len(failing)} of {len(rows)} ({', '.join(failing)}). "
              if failing else "") + f"Ratios: {'; '.join(rows)}."
    return {"test": test, "verdict": verdict, "detail": detail}


def _claims_behaviour(ids: list[str], claims: Mapping[str, ClaimResult], scenario) -> dict:
    """The verdicts in ``scenario`` of the claims that test the statement: holds when
    every one holds, does not reproduce when one does not, else cannot be tested."""
    unknown = [i for i in ids if i not in claims]
    if unknown:
        raise ValueError(f"figures.yaml names claim(s) {', '.join(unknown)} that claims.yaml "
                         "does not have")
    verdicts = [(i, v) for i in ids for v in claims[i].verdicts if v.scenario == scenario]
    test = "claims " + ", ".join(ids)
    if not verdicts:
        return {"test": test, "verdict": _UNTESTABLE, "detail": f"no run of {scenario}"}
    if any(v.verdict == _FAILS for _, v in verdicts):
        verdict = _FAILS
    elif all(v.verdict == _HOLDS for _, v in verdicts):
        verdict = _HOLDS
    else:
        verdict = _UNTESTABLE
    detail = "; ".join(f"{i}" + (f" ({v.settling_rule})" if v.settling_rule else "")
                       + f": {v.verdict}" for i, v in verdicts)
    return {"test": test, "verdict": verdict, "detail": detail + "."}
