"""Every number and quotation of the article (``article/article.typ``), gathered from the
pipeline's files into one JSON data file that the template typesets.

Nothing here is typed by hand: Table 2 from ``results/tables/table2_{scenario}.csv``,
the paper's claims and their verdicts with their conditions, and the fair comparison's
verdicts, from ``results/audit/paper_audit_claims.json``; the paper's inconsistencies
from ``results/audit/paper_audit.json``; the paper's figure captions and the sentences
that describe them, each beside what our figure shows in the headline run, from the
claims file's ``figure_descriptions`` (:mod:`dascs_repro.audit.figure_descriptions`); the calibration from its committed
records (``docs/calibration_record.json``, ``docs/calibration_drives_record.json``, the
drive search at the default budget from three seeds,
``docs/calibration_seeds/drives_seed2026.json``, ``drives_seed2.json`` and
``drives_seed3.json``); the
title, authors and the original's reference from ``metadata.yaml``. Numbers are written
as the strings the article prints (:func:`number`), so a test can look them up in the
PDF's text.

The title's prefix follows ReScience C: "[Re]" for a successful reproduction, "[¬Re]"
for a failed one. :func:`title_prefix` states the rule (:data:`TITLE_RULE`).
"""

from __future__ import annotations

import json
import os
import re
from collections import Counter
from collections.abc import Mapping
from pathlib import Path

import pandas as pd
import yaml

from dascs_repro.atomic import atomic_output
from dascs_repro.audit.records import KINDS, SEVERITIES, VERDICTS, format_value
from dascs_repro.outputs.table2 import STATISTICS
from dascs_repro.pipeline.article_plan import HEADLINE
from dascs_repro.pipeline.front_page import delay_runs, rows_brief
from dascs_repro.text import significant

__all__ = ["HEADLINE", "REPRODUCED", "NOT_REPRODUCED", "TITLE_RULE", "readable", "number",
           "claim_tally",
           "title_prefix", "gather_article_data", "write_article_data"]

#: ReScience C's title prefixes of a successful and of a failed reproduction.
REPRODUCED, NOT_REPRODUCED = "[Re]", "[¬Re]"
#: The rule :func:`title_prefix` applies, as the article states it.
TITLE_RULE = ("A claim of the paper holds when every verdict on it in the headline "
              "scenario (under every settling rule it is tested with) is 'holds here'; a "
              "claim none of whose verdicts can be tested is left out. The title is [Re] "
              "when more than half of the testable claims hold, [¬Re] otherwise.")
#: Significant digits of our numbers and of the ratios in the article (as Table 2's
#: Markdown rendering, dascs_repro.outputs.table2.DIGITS).
DIGITS = 3
_FIGURE_NUMBER = re.compile(r"^fig(\d+)_")
#: The transcription's LaTeX as the article prints it (Typst would show it raw): the
#: commands it uses, by their symbols; other commands lose their backslash.
_LATEX = {"dots": "…", "geq": "≥", "leq": "≤", "infty": "∞", "rightarrow": "→",
          "varepsilon": "ε", "theta": "θ", "lambda": "λ", "Lambda": "Λ", "alpha": "α",
          "beta": "β", "gamma": "γ", "Delta": "Δ", "varphi": "φ"}
_LATEX_COMMAND = re.compile(r"\\(mathbb|mathbf|text)\{([^}]*)\}|\\([A-Za-z]+)")
_BRACED_INDEX = re.compile(r"_\{([^}]*)\}")
_HOLDS, _UNTESTABLE = VERDICTS[0], VERDICTS[2]
_UNSTATED = "unstated_parameter"     # the kind of KINDS for a value the paper omits
#: Where an unstated value's finding names the value this reproduction chose.
_CHOICE = "Our choice"
#: Keys of a scenario's audit conditions that are not one of its settings.
_NOT_SETTINGS = ("controllers", "setup", "scenario")
#: What the article says of a comparison whose margins were not measured as this code
#: measures them (``comparison.current`` false; the committed run of issue 24).
SUPERSEDED_CAVEAT = ("Provisional: these margins were not measured as this code measures "
                     "them (a transport delay, every run judged over its whole length "
                     "under each payload condition); the committed run is being remeasured "
                     "so, and a verdict here may change (the README's comparison paragraph "
                     "names those already known to).")
#: How Table 2 reads the synchronization errors (docs/data-contracts.md, Metrics).
EPS_UNIT_NOTE = ("1e-3 for the synchronization errors: 1000·ε, the only reading under "
                 "which the paper's 'mm' for ε is numerically meaningful; the audit flags it")


def readable(text: str) -> str:
    """A quotation of the transcription with its inline LaTeX as text: ``$`` dropped,
    ``\\geq`` as ≥ (:data:`_LATEX`), ``\\mathbb{R}`` as ℝ, ``\\text{deg}`` as deg,
    ``q_{ei}`` as q_ei, ``_{i-1}`` as _(i-1). The words are the paper's; only the markup
    goes."""
    def command(match: re.Match) -> str:
        if match.group(1):
            return "ℝ" if (match.group(1), match.group(2)) == ("mathbb", "R") else match.group(2)
        return _LATEX.get(match.group(3), match.group(3))
    text = _LATEX_COMMAND.sub(command, text.replace("$", ""))
    text = _BRACED_INDEX.sub(lambda m: "_" + (m.group(1) if m.group(1).isalnum()
                                              else f"({m.group(1)})"), text)
    return re.sub(r" {2,}", " ", text)


def number(value) -> str:
    """A number of ours (or its text, as a CSV cell) as the article prints it:
    :data:`DIGITS` significant digits, ``–`` for a missing one."""
    missing = value is None or (isinstance(value, str) and not value.strip())
    return significant(None if missing else float(value), DIGITS, missing="–")


def claim_tally(claims: list[Mapping], scenario: str) -> dict:
    """How many of the paper's ``claims`` (``paper_audit_claims.json``'s ``claims``)
    hold in ``scenario``, and how many can be tested there (:data:`TITLE_RULE`)."""
    holds = testable = 0
    for claim in claims:
        verdicts = [v["verdict"] for v in claim["verdicts"] if v["scenario"] == scenario]
        if not verdicts or all(v == _UNTESTABLE for v in verdicts):
            continue
        testable += 1
        holds += all(v == _HOLDS for v in verdicts)
    return {"scenario": scenario, "holds": holds, "testable": testable}


def title_prefix(claims: list[Mapping], scenario: str) -> str:
    """"[Re]" or "[¬Re]" for the verdicts of ``claims`` in ``scenario`` by
    :data:`TITLE_RULE`; a ValueError when no claim can be tested there."""
    tally = claim_tally(claims, scenario)
    if tally["testable"] == 0:
        raise ValueError(f"no claim of the paper can be tested in scenario {scenario!r}: "
                         "the title's [Re]/[¬Re] has nothing to follow")
    return REPRODUCED if 2 * tally["holds"] > tally["testable"] else NOT_REPRODUCED


def gather_article_data(*, scenario: str, table2: str | os.PathLike,
                        claims_json: str | os.PathLike, audit_json: str | os.PathLike,
                        figures: list[str | os.PathLike], metadata_yaml: str | os.PathLike,
                        calibrations: Mapping[str, str | os.PathLike],
                        compared_with_paper: bool, animation: Mapping | None = None,
                        root: str | os.PathLike = ".") -> dict:
    """The article's data file.

    Parameters
    ----------
    scenario : str
        The headline scenario (Section 4.2's experiment: ``paper``).
    table2 : path
        Its ``results/tables/table2_{scenario}.csv``.
    claims_json, audit_json : path
        ``results/audit/paper_audit_claims.json`` and ``paper_audit.json``.
    figures : list of path
        Our figures of the scenario (``paper_figures/{scenario}/fig*.png``), in order; a
        figure the paper describes but not given here is set beside its words without
        its image.
    metadata_yaml : path
        ReScience's ``metadata.yaml``: title, authors, keywords, code, the original.
    calibrations : mapping of str to path
        The calibration records by name (``tables``, ``drives``).
    compared_with_paper : bool
        Whether the scenario reproduces the paper's experiment (``compare_with_paper``):
        if not, Table 2 has no paper columns and the article says its numbers are not
        comparable with the paper's.
    animation : mapping, optional
        The animation's still (``results/animation/platform_circle_still.png``): ``still``
        (its path), ``magnification`` (``animation.error_magnification``), ``time`` (s,
        :func:`~dascs_repro.outputs.animation_plan.still_time`) and ``controllers``; None: the
        article has no still.
    root : path
        The repository root; figure paths are written relative to it, as Typst's root
        (leading ``/``).
    """
    claims = json.loads(Path(claims_json).read_text(encoding="utf-8"))
    findings = json.loads(Path(audit_json).read_text(encoding="utf-8"))
    metadata = yaml.safe_load(Path(metadata_yaml).read_text(encoding="utf-8"))
    tally = claim_tally(claims["claims"], scenario)
    # No claim tested (a run without the paper's experiment): neither prefix, said so.
    prefix = title_prefix(claims["claims"], scenario) if tally["testable"] else ""
    return {
        "title": f"{prefix} {_original(metadata)['title']}".strip(),
        "prefix": prefix,
        "title_rule": TITLE_RULE,
        "tally": {k: str(v) for k, v in tally.items()},
        "authors": [a["name"] for a in metadata["authors"]],
        "keywords": metadata["keywords"],
        "abstract": " ".join(metadata["abstract"].split()),
        "code": metadata["code"][0]["url"] or "not yet published",
        "original": _original(metadata),
        "scenario": scenario,
        "compared_with_paper": compared_with_paper,
        # None when no claim was tested on the scenario (not the paper's experiment)
        "conditions": _conditions(claims["conditions"].get(scenario)),
        # every cell a string: the paper's values as printed (3.0340, not 3.034)
        "table2": _table2(pd.read_csv(table2, dtype=str, keep_default_na=False)),
        "eps_unit_note": EPS_UNIT_NOTE,
        "figures": _figures(figures, claims.get("figure_descriptions", []), root),
        "animation": None if animation is None else _animation(animation, root),
        "audit": _audit(findings, len(claims.get("passed_checks", []))),
        "claims": [_claim(c) for c in claims["claims"]],
        "scenarios": _scenarios(claims["conditions"], scenario),
        "not_reproduced": _not_reproduced(claims, scenario),
        "comparison": _comparison(claims.get("comparison")),
        "calibrations": [_calibration(name, Path(p)) for name, p in calibrations.items()],
    }


def write_article_data(out: str | os.PathLike, **inputs) -> None:
    """:func:`gather_article_data` of ``inputs``, written to ``out`` atomically."""
    data = gather_article_data(**inputs)
    with atomic_output(out) as tmp:
        tmp.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


# --- the parts ------------------------------------------------------------------------

def _original(metadata: Mapping) -> dict:
    """The replicated article of ``metadata.yaml`` (its ``replication`` list of one-key
    maps), as strings."""
    fields = {k: v for item in metadata["replication"] for k, v in item.items()}
    return {k: str(fields.get(k) or "") for k in ("title", "cite", "url", "doi")}


def _conditions(conditions: Mapping | None) -> dict | None:
    """A scenario's conditions as the audit records them: its settings, each
    controller's own constants (the shared gains are in ``common_gains``) and the
    values the paper states beside ours (``setup``), one line each, and the leakage on the
    adapted gains that the shared gains add to the paper's laws (``leakage``, the nonzero
    rates, 1/s; empty without one); None if the audit tested no claim on it."""
    if conditions is None:
        return None
    settings = [{"key": k, "value": _plain(v)} for k, v in conditions.items()
                if k not in _NOT_SETTINGS]
    controllers = []
    for name, controller in conditions["controllers"].items():
        own = {k: v for k, v in controller["controller_config"].items() if k != "type"}
        controllers.append({"name": name, "type": controller["controller_config"]["type"],
                            "own": _plain(own),
                            "common": _plain(controller["common_gains"])})
    setup = [{"key": s["key"], "paper": s["paper"], "ours": _plain(s["ours"]),
              "same": "yes" if s["same"] else "no"} for s in conditions.get("setup", [])]
    leakage = {k: v for c in conditions["controllers"].values()
               for k, v in ((c["common_gains"] or {}).get("leakage") or {}).items() if v}
    return {"settings": settings, "controllers": controllers, "setup": setup,
            "leakage": _plain(leakage) if leakage else ""}


def _scenarios(conditions: Mapping, headline: str) -> list[dict]:
    """How each other scenario the claims were tested on differs from ``headline``: its
    settings, each controller's own constants, and the names of the shared gains that
    differ (their values are in the config); [] without the headline's conditions."""
    base = conditions.get(headline)
    if base is None:
        return []
    rows = []
    for name, measured in conditions.items():
        if name == headline:
            continue
        parts = [f"{k} {_plain(measured.get(k))}" for k in dict.fromkeys([*base, *measured])
                 if k not in _NOT_SETTINGS and measured.get(k) != base.get(k)]
        missing = [c for c in base["controllers"] if c not in measured["controllers"]]
        if missing:
            parts.append(f"no {', '.join(missing)} run")
        for controller, used in measured["controllers"].items():
            ref = base["controllers"].get(controller, {})
            own = {k: v for k, v in used["controller_config"].items()
                   if ref.get("controller_config", {}).get(k) != v}
            gains, ref_gains = used["common_gains"] or {}, ref.get("common_gains") or {}
            shared = sorted(k for k in gains.keys() | ref_gains.keys()
                            if gains.get(k) != ref_gains.get(k))
            if own or shared:
                parts.append(f"{controller}: " + ", ".join(
                    ([_plain(own)] if own else [])
                    + ([f"other shared gains ({', '.join(shared)})"] if shared else [])))
        rows.append({"name": name, "differs": "; ".join(parts) or "nothing"})
    return rows


def _plain(value) -> str:
    """A setting as text: numbers by :func:`~dascs_repro.audit.records.format_value`,
    mappings as ``key value`` lists, None as ``none``."""
    if isinstance(value, Mapping):
        return ", ".join(f"{k} {_plain(v)}" for k, v in value.items()) or "none"
    if isinstance(value, list):
        return "[" + ", ".join(_plain(v) for v in value) + "]"
    return "none" if value is None else format_value(value)


def _table2(table: pd.DataFrame) -> dict:
    """Table 2 (every cell a string) by row: the paper's value as printed, ours and
    ours / paper per controller and statistic; controllers not in the paper are left
    out (a table without the paper's columns shows the SMRAC and DASCS, if they ran)."""
    controllers = [c[:-len("_mean_ours")] for c in table.columns if c.endswith("_mean_ours")]
    in_paper = [c for c in controllers if f"{c}_mean_paper" in table.columns]
    shown = in_paper or [c for c in controllers if c in ("SMRAC", "DASCS")] or controllers
    rows = []
    for _, row in table.iterrows():
        cells = []
        for stat in STATISTICS:
            for c in shown:
                key = f"{c}_{stat}"
                cells.append({
                    "paper": row[f"{key}_paper"] if c in in_paper else "–",
                    "ours": number(row[f"{key}_ours"]),
                    "ratio": number(row[f"{key}_ratio"]) if c in in_paper else "–"})
        rows.append({"quantity": row["quantity"], "unit": row["unit"], "cells": cells})
    return {"controllers": shown, "statistics": list(STATISTICS), "rows": rows}


def _figures(paths: list, descriptions: list[Mapping], root) -> list[dict]:
    """Each figure the audit describes (``figure_descriptions``): the paper's caption,
    every sentence about it (quoted verbatim) with the quantities it names against ours
    and the behaviour it states as our run shows it, and our figure's path (None when
    ``paths`` lacks it)."""
    described = {d["number"]: d for d in descriptions}
    found = {}
    for path in paths:
        path = Path(path)
        match = _FIGURE_NUMBER.match(path.name)
        if not match or int(match.group(1)) not in described:
            raise ValueError(f"{path}: not one of the paper's figures (fig<number>_*.png)")
        found[int(match.group(1))] = _from_root(path, root)
    return [{"number": str(n), "caption": d["caption"], "plots": readable(d["plots"]),
             "path": found.get(n),
             "statements": [{"quote": readable(s["quote"]), "quantity": s["quantity_verdict"],
                             **({"test": s["behaviour"]["test"],
                                 "verdict": s["behaviour"]["verdict"],
                                 "detail": readable(s["behaviour"]["detail"])}
                                if s["behaviour"] else
                                {"test": "–", "verdict": "–", "detail": ""})}
                            for s in d["statements"]]}
            for n, d in described.items()]


def _animation(animation: Mapping, root) -> dict:
    """The still of the animation: its path from the root and the numbers its caption
    prints (as the config states them: ``%g``)."""
    return {"path": _from_root(animation["still"], root),
            "magnification": f"{float(animation['magnification']):g}",
            "time": f"{float(animation['time']):g}", "controllers": list(animation["controllers"])}


def _from_root(path, root) -> str:
    """``path`` relative to ``root``, with a leading ``/`` (Typst's root)."""
    return "/" + Path(os.path.relpath(Path(path).resolve(), Path(root).resolve())).as_posix()


def _audit(findings: list[Mapping], passed: int) -> dict:
    """The counts of the paper's inconsistencies by severity and kind, the major ones
    (id, where, and the first sentence of the detail), and every value the paper leaves
    unstated with the audit's "Our choice" for it."""
    counts = Counter((f["severity"], f["kind"]) for f in findings)
    return {
        "total": str(len(findings)), "passed_checks": str(passed),
        "by_severity": {s: str(sum(counts[s, k] for k in KINDS)) for s in SEVERITIES},
        "by_kind": [{"kind": k, **{s: str(counts[s, k]) for s in SEVERITIES}} for k in KINDS],
        "major": [{"id": f["id"], "kind": f["kind"], "location": f["location"],
                   "detail": readable(_first_sentence(f["detail"]))}
                  for f in findings if f["severity"] == "major"],
        "unstated": [{"id": f["id"], "severity": f["severity"], "missing": f["expected_value"],
                      "choice": _first_sentence(f["detail"][f["detail"].find(_CHOICE):])
                      if _CHOICE in f["detail"] else "–"}
                     for f in findings if f["kind"] == _UNSTATED],
    }


def _first_sentence(text: str) -> str:
    head = re.split(r"(?<=[a-z0-9)'])\. (?=[A-Z])", text, maxsplit=1)[0]
    return head if head.endswith(".") else head + "."


def _claim(claim: Mapping) -> dict:
    """A claim of the paper, its verdict on the paper's own Table 2 and each verdict in
    our runs: what its rows show, briefly, as the front page says it
    (:func:`~dascs_repro.pipeline.front_page.rows_brief`; the row-by-row evidence is the
    audit report's), and the ratio rows it read."""
    return {
        "id": claim["id"], "statement": claim["statement"],
        "location": readable(claim["location"]),
        "paper_verdict": claim["paper_verdict"],
        "verdicts": [{"scenario": v["scenario"], "rule": v["settling_rule"] or "–",
                      "verdict": v["verdict"], "brief": rows_brief(v) or "–",
                      "ratios": [f"{r['quantity']} {format_value(r['ours']['ratio'])}"
                                 for r in v["rows"] if "ratio" in r.get("ours", {})]}
                     for v in claim["verdicts"]],
    }


def _not_reproduced(claims: Mapping, scenario: str) -> dict:
    """The claims that do not hold in ``scenario`` and what the transcription cannot
    check (statements about images, with the reason)."""
    failing = []
    for claim in claims["claims"]:
        verdicts = [v for v in claim["verdicts"] if v["scenario"] == scenario
                    and v["verdict"] != _HOLDS]
        if verdicts:
            failing.append({"id": claim["id"], "statement": claim["statement"],
                            "why": "; ".join(f"{v['settling_rule'] or 'verdict'}: "
                                             f"{v['verdict']}" for v in verdicts)})
    unchecked = [{"quote": readable(s["quote"]), "why": readable(s["why"])}
                 for s in claims.get("unchecked", {}).get("statements", [])]
    return {"claims": failing, "unchecked": unchecked}


def _comparison(comparison: Mapping | None) -> dict | None:
    """The fair comparison's verdicts per pair: one row per gain margin and run of delay
    margins with the same cells (:func:`~dascs_repro.pipeline.front_page.delay_runs`, as
    the front page has them), one cell (verdict, ratio) per measure; None without a
    committed comparison run."""
    if not comparison:
        return None
    pairs = []
    for name, pair in comparison["pairs"].items():
        measures = list(dict.fromkeys(v["measure"] for v in pair["verdicts"]))
        rows = {}
        for v in pair["verdicts"]:
            key = (v["gain_margin"], v["delay_margin_s"])
            rows.setdefault(key, {})[v["measure"]] = {
                "verdict": v["verdict"],
                "ratio": "–" if v["ratio"] is None else number(v["ratio"]),
                "first": _best(v, "first"), "other": _best(v, "other")}
        keyed = [(key, [cells.get(m) for m in measures]) for key, cells in rows.items()]
        pairs.append({"name": name, "measures": measures, "rows": [
            {"gain_margin": number(g),
             "delay_margin_ms": number(1000 * first) + (
                 f"–{number(1000 * last)}" if last != first else ""),
             "cells": cells}
            for g, first, last, cells in delay_runs(keyed)]})
    return {"conditions": comparison["conditions"], "source": str(comparison["source"]),
            "caveat": "" if comparison["current"] else SUPERSEDED_CAVEAT,
            "margin": comparison["margin"],
            "pairs": pairs}


def _best(verdict: Mapping, side: str) -> str:
    """One side's best of a verdict as the article prints it: value (family candidate);
    "–" where the side has no candidate with the margins (an untested verdict)."""
    if verdict[f"{side}_best_mm"] is None:
        return "–"
    return (f"{number(verdict[f'{side}_best_mm'])} ({verdict[f'{side}_family']} "
            f"{verdict[f'{side}_candidate']})")


def _calibration(name: str, path: Path) -> dict:
    """A calibration record's result: R (RMS of log ours / paper), how many Table 2
    values are within the goal, the goal, the evaluations made and the budget they were
    allowed (per stage), the seed of its coarse samples and the best point."""
    record = json.loads(path.read_text(encoding="utf-8"))
    values = sum(len(v) for v in record["ratios"].values())
    return {"name": name, "path": path.as_posix(), "objective": record["objective"],
            "residual": number(record["best_residual"]),
            "within_goal": str(record["within_goal"]), "values": str(values),
            "goal": {k: number(v) for k, v in record["goal"].items()},
            "evaluations": str(len(record["history"])), "seed": str(record["seed"]),
            "budget": ", ".join(f"{stage} {n}" for stage, n in record["budget"].items()),
            "best": [{"key": k, "value": _plain(v)} for k, v in record["best"].items()]}
