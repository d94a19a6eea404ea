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
from dascs_repro.analysis.run_verdict import WHOLE_RUN

__all__ = ["COMMITTED_RUN", "DELAY_KINDS", "CURRENT_DELAY", "comparison_claims",
           "committed_comparison", "measured_margins", "is_current"]


#: What the table's delay margin is, by the plant key its runs moved (the record's
#: ``settings.margins.keys.delay``): the first-order lag of the run of issue 24, the
#: transport delay since issue 36.
DELAY_KINDS = {"plant.actuator_time_constant": "first-order actuator lag",
               "plant.actuator_delay": "transport delay of the commanded force"}
#: The delay margin's key as this code measures it (with the judge
#: :data:`~dascs_repro.analysis.run_verdict.WHOLE_RUN`, as
#: :func:`dascs_repro.search.stability_margins.margin_settings` records them).
CURRENT_DELAY = "plant.actuator_delay"


def comparison_claims(table: pd.DataFrame, comparison: Mapping, measured: Mapping,
                      source: str) -> dict:
    """Per verdict pair of ``comparison.verdicts`` (name -> {first, other} families), its
    verdict at each of ``comparison.matched_gain_margins`` and
    ``comparison.matched_delay_margins`` for each measure, with both sides' best robust
    candidate and the ratio; ``conditions`` says what "robust", "best" and "on a par"
    mean and how the table's margins were measured (``measured``: a record's
    ``settings.margins``, :func:`measured_margins`; ``delay_kind`` and ``margin``, "lag"
    or "delay", what its delay margin moved); ``current`` whether that is how this
    code measures them (:data:`CURRENT_DELAY`, :data:`WHOLE_RUN`); ``source`` names the
    table."""
    delays, gains = comparison["matched_delay_margins"], comparison["matched_gain_margins"]
    pairs = {}
    for name, pair in comparison.get("verdicts", {}).items():
        rows = verdicts(table, delays, pair["first"], pair["other"], gains)
        candidates = ["first_candidate", "other_candidate"]  # integers, None where untested
        rows[candidates] = rows[candidates].astype("Int64")
        pairs[name] = {"first": list(pair["first"]), "other": list(pair["other"]),
                       "verdicts": rows.astype(object).where(rows.notna(), None)
                       .to_dict("records")}
    robust = table[table["robust"]].groupby("controller").size()
    return {"source": source, "pairs": pairs,
            "robust_candidates": {c: int(n) for c, n in robust.items()},
            "delay_kind": DELAY_KINDS[measured["keys"]["delay"]],
            "margin": _margin_word(measured),
            "current": is_current(measured),
            "conditions": (
                "On the paper scenario; each side's best is its least value among the "
                "candidates that pass the robustness set (comparison.skip_members left out) "
                f"and have at least the {_margin_word(measured)} margin (the largest "
                f"{DELAY_KINDS[measured['keys']['delay']]} under which {_judged(measured)}) "
                "and the gain margin (the largest factor on the commanded force under which "
                "it held likewise; 1 asks nothing, 2 is the textbook 6 dB), each bisected to "
                f"{measured['tolerance'] * 100:g} %; each measure picks its own best, so "
                "the measures of one margin may compare different candidates; within "
                f"{PAR_BAND:.0%} of each other the two are 'on a par'. "
                + _search_text(comparison))}


def measured_margins(margins: Mapping) -> dict:
    """How this code measures the margins of config ``margins`` (the ``settings.margins``
    a rerun's record would hold, in the keys :func:`comparison_claims` reads)."""
    return {"duration_s": margins["duration"], "tolerance": margins["tolerance"],
            "keys": {"delay": CURRENT_DELAY}, "judged_by": WHOLE_RUN,
            "conditions": margins.get("conditions", {})}


def is_current(measured: Mapping) -> bool:
    """Whether margins measured with ``measured`` are measured as this code does: a
    transport delay, every run judged over its whole length."""
    return measured["keys"]["delay"] == CURRENT_DELAY and measured["judged_by"] == WHOLE_RUN


def _margin_word(measured: Mapping) -> str:
    """What the table's delay-margin column measures, in one word: a lag or a delay."""
    return "lag" if measured["keys"]["delay"] == "plant.actuator_time_constant" else "delay"


def _judged(measured: Mapping) -> str:
    """What a margin's runs had to pass, in words: the whole-run judge under each payload
    condition, or the growth check of the run of issue 24, which reads only the last two
    windows of the landing run."""
    duration = f"{measured['duration_s']:g} s"
    if measured["judged_by"] != WHOLE_RUN:
        return (f"the landing run of {duration} passed {measured['judged_by']}, which "
                "compares only its last two windows")
    conditions = list(measured.get("conditions") or {})
    under = (f" under each of the payload conditions {', '.join(conditions)} (the least of "
             "them)" if conditions else "")
    return (f"each run held for its whole {duration} (no window over its bound, no growth, "
            f"no drift){under}")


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
    """:func:`comparison_claims` of the table at ``path`` under ``config``'s
    ``comparison``, its margins as the record beside it (``.json``) measured them (without
    one, as this code measures config ``margins``, :func:`measured_margins`), or None
    without the table (or without a ``comparison`` section)."""
    if "comparison" not in config or not Path(path).is_file():
        return None
    record = Path(path).with_suffix(".json")
    measured = (json.loads(record.read_text())["settings"]["margins"] if record.is_file()
                else measured_margins(config["margins"]))
    return comparison_claims(pd.read_csv(path), config["comparison"], measured,
                             COMMITTED_RUN)
