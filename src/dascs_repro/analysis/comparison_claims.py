"""The fair comparison's verdicts as claims of this reproduction (issue 24), beside the
fronts they are read by (:func:`dascs_repro.analysis.fronts.verdicts`): from its committed
table (``docs/comparison_front.csv``, :mod:`dascs_repro.search.comparison`), for the
audit's claims file and the front page. They are claims about the controllers in our
plant, and their conditions are the config's (``comparison`` and ``margins``)."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from dascs_repro.analysis.fronts import PAR_BAND, verdicts
from dascs_repro.analysis.record_paths import COMMITTED_RUN

__all__ = ["COMMITTED_RUN", "DELAY_KINDS", "comparison_claims", "committed_comparison"]


#: What the table's delay margin is, by the plant key its runs moved (the record's
#: ``settings.margins.keys.delay``): the first-order lag of the run of issue 24, the
#: transport delay since issue 36.
DELAY_KINDS = {"plant.actuator_time_constant": "first-order actuator lag",
               "plant.actuator_delay": "transport delay of the commanded force"}


def comparison_claims(table: pd.DataFrame, comparison: Mapping, margins: Mapping,
                      source: str, delay_key: str = "plant.actuator_delay") -> dict:
    """Per verdict pair of ``comparison.verdicts`` (name -> {first, other} families), its
    verdict at each of ``comparison.matched_gain_margins`` and
    ``comparison.matched_delay_margins`` for each measure, with both sides' best robust
    candidate and the ratio; ``conditions`` says what "robust", "best" and "on a par"
    mean, with the margins' run length and bisection tolerance (``margins.duration``,
    ``margins.tolerance``) the table was measured with and what its delay margin moved
    (``delay_key``, :data:`DELAY_KINDS`); ``source`` names the table."""
    delays, gains = comparison["matched_delay_margins"], comparison["matched_gain_margins"]
    pairs = {}
    for name, pair in comparison.get("verdicts", {}).items():
        rows = verdicts(table, delays, pair["first"], pair["other"], gains)
        pairs[name] = {"first": list(pair["first"]), "other": list(pair["other"]),
                       "verdicts": rows.astype(object).where(rows.notna(), None)
                       .to_dict("records")}
    robust = table[table["robust"]].groupby("controller").size()
    return {"source": source, "pairs": pairs,
            "robust_candidates": {c: int(n) for c, n in robust.items()},
            "conditions": (
                "On the paper scenario; each side's best is its least value among the "
                "candidates that pass the robustness set (comparison.skip_members left out) "
                f"and have at least the delay margin (the largest {DELAY_KINDS[delay_key]} "
                f"survived for {margins['duration']:g} s) and the gain margin (the largest "
                "factor on the commanded force survived; 1 asks nothing, 2 is the textbook "
                f"6 dB), each bisected to {margins['tolerance'] * 100:g} %; within "
                f"{PAR_BAND:.0%} of each other the two are 'on a par'. "
                + _search_text(comparison))}


def _search_text(comparison: Mapping) -> str:
    """How the candidates were found: the samples and refinement of issue 24, or the
    equal effort of issue 37 (``comparison.effort``)."""
    effort = comparison.get("effort")
    if effort is None:
        return ("The candidates are seeded samples of each family, points by "
                "hand and, at the levels of comparison.refine, the ends of a pattern search "
                "from each family's best there (converged at a factor sqrt(2) on its "
                "parameters): a front is what the family reached, not a proven optimum.")
    scale = " per searched parameter" if effort["rule"] == "per_parameter" else ""
    return (f"Every family had the same effort: {effort['samples']} seeded samples{scale}, "
            "no point by hand, and at each level of comparison.effort, for each of "
            f"{' and '.join(m.split('_')[0].upper() for m in effort['objectives'])}, a "
            f"multistart pattern search of at least {effort['starts']} starts (its best "
            f"{effort['best_starts']} candidates there, then random ones) within "
            f"{effort['evaluations']} measured points{scale}: a front is what the family "
            "reached with that effort, not a proven optimum.")


def committed_comparison(config: Mapping, path: str | os.PathLike) -> dict | None:
    """:func:`comparison_claims` of the table at ``path`` under ``config``'s ``comparison``
    and ``margins``, its delay margin's kind read from the record beside it (``.json``;
    without one, this code's transport delay), or None without the table (or without a
    ``comparison`` section)."""
    if "comparison" not in config or not Path(path).is_file():
        return None
    record = Path(path).with_suffix(".json")
    delay_key = (json.loads(record.read_text())["settings"]["margins"]["keys"]["delay"]
                 if record.is_file() else "plant.actuator_delay")
    return comparison_claims(pd.read_csv(path), config["comparison"], config["margins"],
                             COMMITTED_RUN, delay_key)
