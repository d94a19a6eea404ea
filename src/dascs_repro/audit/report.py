"""Write the audit: deterministic JSON for machines, Markdown for people.

The files render the dict :func:`dascs_repro.audit.runner.run_audit` returns, in two parts kept
apart: the paper's inconsistencies (``paper_audit.json``, docs/data-contracts.md) and
our reproduction verdicts with their conditions (``paper_audit_claims.json``). The JSON
has sorted keys and floats rounded to :data:`JSON_DIGITS` significant digits (non-finite
ones as strings), so two runs on the same inputs are byte-identical.
"""

from __future__ import annotations

import json
import math
import os
from collections import Counter
from decimal import Decimal
from pathlib import Path

import numpy as np
import pandas as pd

from dascs_repro.analysis.metrics import PHASES, QUANTITIES
from dascs_repro.atomic import atomic_output
from dascs_repro.audit.calibration_record import scan_steps
from dascs_repro.audit.records import KINDS, SEVERITIES, VERDICTS, format_value
from dascs_repro.outputs.table2 import within_goal
from dascs_repro.text import markdown_table

__all__ = ["JSON_DIGITS", "CLAIMS_KEYS", "audit_json", "audit_markdown", "write_audit"]

#: Significant digits of floats in the JSON file.
JSON_DIGITS = 6
#: Keys of the audit result written to the claims file.
CLAIMS_KEYS = ("claims", "conditions", "settling_rules", "maxima", "passed_checks", "unchecked",
               "comparison", "figure_descriptions")
#: Claim-row values shown without the row's unit.
_UNITLESS = ("ratio", "settled", "converging", "tail_ratio")


def write_audit(result: dict, json_path: str | os.PathLike, md_path: str | os.PathLike,
                claims_path: str | os.PathLike) -> tuple[Path, Path, Path]:
    """Write the audit: findings, report, claims; each file atomically.

    ``json_path`` holds the list of the paper's findings (the contract, docs/data-contracts.md, of
    ``results/audit/paper_audit.json``), ``claims_path`` the claim verdicts with their
    conditions, the settling rules, where the maxima occur, the passed checks and what
    the transcription cannot check (``unchecked``); ``md_path`` all of it for people. Each file is written to a temporary file beside
    it and renamed onto it (:func:`dascs_repro.atomic.atomic_output`), so a crash
    leaves no partial file. Returns the three paths.
    """
    paths = (Path(json_path), Path(md_path), Path(claims_path))
    texts = (audit_json(result["findings"]), audit_markdown(result),
             audit_json({k: result[k] for k in CLAIMS_KEYS}))
    for path, text in zip(paths, texts):
        path.parent.mkdir(parents=True, exist_ok=True)
        with atomic_output(path) as tmp:
            tmp.write_text(text, encoding="utf-8")
    return paths


def audit_json(result) -> str:
    """The audit as canonical JSON text (sorted keys, fixed float precision)."""
    return json.dumps(_canonical(result), sort_keys=True, indent=2, ensure_ascii=False) + "\n"


def audit_markdown(result: dict) -> str:
    """The audit for people: part 1 the paper's inconsistencies, part 2 our verdicts,
    part 3 (with a calibration record) how close the paper's magnitudes can be brought,
    part 4 (with a committed comparison run) this reproduction's own claims."""
    lines = (_paper_part(result) + _claims_part(result)
             + _figures_part(result.get("figure_descriptions", [])))
    if result.get("calibration"):
        lines += _calibration_part(result["calibration"])
    if result.get("comparison"):
        lines += _comparison_part(result["comparison"])
    return "\n".join(lines).rstrip("\n") + "\n"


def _paper_part(result: dict) -> list[str]:
    findings, passed = result["findings"], result["passed_checks"]
    counts = Counter((f["kind"], f["severity"]) for f in findings)
    lines = ["# Paper audit", "",
             "Two parts, kept apart. Part 1 lists the paper's own inconsistencies, one finding",
             "per defect (a defect seen in several places lists them all), with the severity",
             "rubric of config/paper/README.md: major changes a conclusion or blocks",
             "reproduction, minor is a slip whose intent is clear (or an unstated value a",
             "reader can fill in without changing the results that matter); a finding whose",
             "severity is not obvious says why. Part 1 also says what the transcription cannot",
             "check (it has no images). Part 2 gives the verdicts of the paper's claims in our",
             "runs; they describe this reproduction, under the conditions stated there, and",
             "are not findings about the paper.", "",
             "## Part 1: the paper's inconsistencies", ""]
    rows = []
    for kind in KINDS:
        row = [counts[(kind, s)] for s in SEVERITIES]
        rows.append([kind, *map(str, row), str(sum(row))])
    totals = [sum(counts[(k, s)] for k in KINDS) for s in SEVERITIES]
    rows.append([f"**{n}**" for n in ("total", *totals, len(findings))])
    lines += markdown_table(["kind", *SEVERITIES, "total"], rows)
    lines += ["", f"Passed checks: {len(passed)}.", ""]
    lines += _unchecked_lines(result.get("unchecked"))
    for kind in KINDS:
        of_kind = [f for f in findings if f["kind"] == kind]
        lines += [f"### {kind} ({len(of_kind)})", ""]
        lines += _table(("id", "severity", "location", "paper", "expected", "detail"),
                        [(f["id"], f["severity"], f["location"], f["paper_value"],
                          f["expected_value"], f["detail"]) for f in of_kind])
    lines += ["### Passed checks", ""]
    lines += _table(("id", "check", "location", "detail"),
                    [(p["id"], p["check"], p["location"], p["detail"]) for p in passed])
    return lines


def _unchecked_lines(unchecked: dict | None) -> list[str]:
    """What the transcription cannot check: its limits, then the statements about
    images, each with where it stands and why."""
    if not unchecked:
        return []
    statements = unchecked["statements"]
    lines = ["### What the transcription cannot check", "",
             unchecked["transcription"], "",
             f"Statements about the images, not checked ({len(statements)}):", ""]
    lines += _table(("figures", "location", "statement", "what it says", "why not checked"),
                    [(", ".join(map(str, s["figures"])), s["location"], f"'{s['quote']}'",
                      s["what"], s["why"]) for s in statements])
    return lines


def _claims_part(result: dict) -> list[str]:
    claims, conditions = result["claims"], result["conditions"]
    lines = ["## Part 2: the paper's claims in our runs", ""]
    if not conditions:
        return lines + ["No runs were given: no claim was tested.", ""]
    lines += ["Verdicts: " + ", ".join(f'"{v}"' for v in VERDICTS) + ". The paper's ε rows",
              "(printed \"mm\") are compared with our 1000·ε.", "", "### Conditions", ""]
    for scenario, measured in conditions.items():
        lines += _conditions_lines(scenario, measured)
    lines += ["Settling rules:", ""]
    lines += [f"* **{name}**: {rule['description']}." for name, rule in
              result["settling_rules"].items()]
    lines += ["", "### Verdicts", ""]
    lines += _table(("claim", "statement", "on Table 2", "scenario", "in our runs"),
                    [(c["id"], c["statement"], c["paper_verdict"], scenario,
                      _verdicts_text(c, scenario))
                     for c in claims for scenario in conditions])
    disagree = [(c["id"], s) for c in claims for s in c["rules_disagree"]]
    lines += ["Where the settling rules give different verdicts: "
              + ("; ".join(f"{cid} ({s})" for cid, s in disagree) if disagree else "nowhere")
              + ".", ""]
    for claim in claims:
        lines += [f"#### {claim['id']}", "", f"{claim['statement']}. Location: "
                  f"{claim['location']}. Test: {claim['reading']}. Threshold: "
                  f"{claim['threshold_reason']}. On Table 2: {claim['paper_verdict']}.", ""]
        if claim["paper_rows"]:
            lines += _table(("quantity", "metric", "Table 2", "holds"),
                            [(r["quantity"], r["metric"], _values(r["paper"], r["unit"]),
                              _ok(r["ok"])) for r in claim["paper_rows"]])
        for verdict in claim["verdicts"]:
            rule = f", rule {verdict['settling_rule']}" if verdict["settling_rule"] else ""
            lines += [f"Scenario {verdict['scenario']}{rule}: **{verdict['verdict']}**. "
                      f"{verdict['detail']}", ""]
            lines += _table(("quantity", "metric", "ours", "holds"),
                            [(r["quantity"], r["metric"], _values(r["ours"], r["unit"]),
                              _ok(r["ok"])) for r in verdict["rows"]])
    lines += ["### Where the maxima of Table 2 occur", "",
              "Phases: " + ", ".join(PHASES) + " (metrics.transient_window after the start "
              "and after the payload).", ""]
    for scenario, rows in result["maxima"].items():
        lines += [f"Scenario {scenario}:", ""]
        lines += _table(("quantity", "controller", "max", "at t (s)", "phase"),
                        [(r["quantity"], r["controller"],
                          f"{format_value(r['max_abs'])} {r['unit']}", format_value(r["t_max"]),
                          format_value(r["phase"])) for r in rows])
        tally = Counter(r["phase"] for r in rows)
        lines += ["In all: " + ", ".join(f"{tally[p]} at the {p}" if p != "steady motion"
                                         else f"{tally[p]} in steady motion" for p in PHASES)
                  + f", of {len(rows)}.", ""]
    return lines


def _figures_part(figures: list[dict]) -> list[str]:
    """The paper's sentences about Figures 8-14 beside what our figures show
    (:func:`dascs_repro.audit.figure_descriptions.describe_figures`), one table a figure."""
    if not figures:
        return []
    lines = ["### The paper's figures beside ours", "",
             "Every sentence of the paper about Figures 8-14 beside our figure of the paper",
             "scenario: the quantities it names against the one ours plots, and the behaviour",
             "it states as our run shows it (a verdict on this reproduction, not a finding).",
             ""]
    for f in figures:
        lines += [f"#### Figure {f['number']}: '{f['caption']}'", "",
                  f"Ours: `{f['stem']}`, plotting the {f['plots']}.", ""]
        lines += _table(("sentence", "quantity", "test", "in our run"),
                        [(f"'{s['quote']}' ({s['location']})", s["quantity_verdict"],
                          s["behaviour"]["test"] if s["behaviour"] else "–",
                          (f"**{s['behaviour']['verdict']}**: {s['behaviour']['detail']}"
                           if s["behaviour"] else "–")) for s in f["statements"]])
    return lines


def _calibration_part(record: dict) -> list[str]:
    """Part 3: the calibration's fit to Table 2 (:mod:`dascs_repro.search.calibration`): its
    residual, the ratio ours/paper of every value against the goal, how far each
    parameter can move, and the calibrated point on the tuning's robustness set."""
    goal = record["goal"]
    ratios = pd.DataFrame(record["ratios"])
    ratios = ratios.loc[[q for q in QUANTITIES if q in ratios.index], sorted(ratios.columns)]
    met = within_goal(ratios, goal)

    lines = ["## Part 3: can Table 2's magnitudes be reproduced?", "",
             f"The calibration (`dascs-repro calibrate`, record docs/calibration_record.json) "
             f"searched the choices the paper leaves open for the least {record['objective']}: "
             f"R = {record['best_residual']:.4f} (a factor e^R = "
             f"{math.exp(record['best_residual']):.2f} off on the RMS of the logs), with "
             f"{record['within_goal']} of 60 values within the goal (means within "
             f"{goal['mean']}x, maxima within {goal['max']}x of the paper's). The scenario "
             "paper_calibrated runs this point; its Table 2 and its claims are above."
             + (f" Each evaluation ran {record['stability_factor']:g} times the scenario's "
                "duration, and a point whose longer run diverged or grew counted as failed."
                if record.get("stability_factor") else ""), "",
             "Ratio ours / paper at the calibrated point (* : outside the goal):", ""]
    lines += _table(("quantity", *ratios.columns),
                    [(q, *(f"{ratios.at[q, c]:.3g}" + ("" if met.at[q, c] else " *")
                           for c in ratios.columns)) for q in ratios.index])
    steps = scan_steps(record)
    failed = sum(r is None for tried in steps.values() for _, r in tried)
    lines += ["Identifiability: the factors each parameter can move by, alone, while R stays "
              "within 10 % of the best (1: not even the first step), and every step tried "
              f"(its factor and R; \"failed\": a run diverged, or grew in its longer run). "
              f"{failed} of {sum(map(len, steps.values()))} steps failed.", ""]
    lines += _table(("parameter", "calibrated value", "down to", "up to", "steps tried"),
                    [(name, format_value(scan["value"]), f"{scan['within_10_percent'][0]:.3g}",
                      f"{scan['within_10_percent'][1]:.3g}",
                      "; ".join(f"x{f:.3g}: " + ("failed" if r is None else f"R {r:.4f}")
                                for f, r in steps.get(name, [])))
                     for name, scan in sorted(record["identifiability"].items())])
    lines += ["The calibrated point on the tuning's robustness set (tuning.robustness; a "
              "controller's members after its first failure are not run):", ""]
    lines += _table(("controller", "member", "RMS q_e (mm)", "failure"),
                    [(c, m["member"], format_value(m["rms_mm"]), m["failure"] or "")
                     for c, members in sorted(record["robustness"].items()) for m in members])
    return lines


def _comparison_part(claims: dict) -> list[str]:
    """Part 4: the fair comparison's verdicts (:mod:`dascs_repro.analysis.comparison_claims`),
    claims of this reproduction about the controllers, not findings about the paper."""
    lines = ["## Part 4: this reproduction's claims: the fair comparison", "",
             f"From the committed run {claims['source']} (docs/comparison.md). "
             + claims["conditions"] + " Robust candidates per family: "
             + ", ".join(f"{c} {n}" for c, n in claims["robust_candidates"].items()) + ".", ""]
    for name, pair in claims["pairs"].items():
        lines += [f"**{name}** ({', '.join(pair['first'])} against {', '.join(pair['other'])}; "
                  "ratio: the other's best / the first's, above 1 the first is better):", ""]
        lines += _table(("gain margin ≥", "delay margin ≥", "measure", "verdict",
                         "first's best (mm)", "other's best (mm)", "ratio"),
                        [(f"{v['gain_margin']:g}", f"{v['delay_margin_s'] * 1e3:g} ms",
                          v["measure"], v["verdict"],
                          _best_text(v, "first"), _best_text(v, "other"),
                          "–" if v["ratio"] is None else f"{v['ratio']:.3g}")
                         for v in pair["verdicts"]])
    return lines


def _best_text(verdict: dict, side: str) -> str:
    """A side's best: value (family candidate), each measure's own pick."""
    value = verdict[f"{side}_best_mm"]
    return ("–" if value is None else
            f"{value:.3g} ({verdict[f'{side}_family']} {verdict[f'{side}_candidate']})")


def _conditions_lines(scenario: str, measured: dict) -> list[str]:
    """One scenario's conditions as two tables, one row per condition: the scenario's
    settings, then every gain of every controller (a column per controller)."""
    payload = measured.get("payload")
    payload_text = ("none" if payload is None else
                    f"{format_value(payload['mass'])} kg at t = {format_value(payload['time'])} s"
                    + (f", inertia {_flat_value(payload['inertia'])} kg m²"
                       if payload.get("inertia") is not None else ""))
    noise = measured.get("sensor_noise")
    settings = [
        ("duration (s)", format_value(measured.get("duration"))),
        ("sample period (s)", format_value(measured.get("sample_period"))),
        ("initial condition", format_value(measured.get("initial_condition"))),
        ("payload", payload_text),
        ("joint layout", format_value(measured.get("joint_layout"))),
        ("sensor noise", "none" if not noise else ", ".join(
            f"{k} {_flat_value(v)}" for k, v in sorted(noise.items()))),
        ("actuator lag (s)", "none (ideal force actuators)"
         if measured.get("actuator_time_constant") is None
         else format_value(measured["actuator_time_constant"])),
        ("actuator force limit (N)", "none" if measured.get("actuator_force_limit") is None
         else format_value(measured["actuator_force_limit"])),
        ("leg friction", "none" if not measured.get("friction") else ", ".join(
            f"{k} {format_value(v)}" for k, v in sorted(measured["friction"].items()))),
        ("leg drive inertia", "none" if not measured.get("actuator") else ", ".join(
            f"{k} {format_value(v)}" for k, v in sorted(measured["actuator"].items()))),
    ]
    lines = [f"Scenario **{scenario}**:", ""]
    lines += _table(("condition", "value"), settings)
    controllers = list(measured["controllers"])
    gains: dict[str, dict[str, str]] = {}
    for group in ("controller_config", "common_gains"):
        for controller, values in measured["controllers"].items():
            if values.get(group) is None:
                continue  # e.g. the PID baseline has no common adaptive gains
            for key, value in _flatten(values[group]).items():
                gains.setdefault(f"{group}.{key}", {})[controller] = value
    lines += _table(("gain", *controllers),
                    [(key, *(per.get(c, "–") for c in controllers))
                     for key, per in gains.items()])
    differ = [s for s in measured["setup"] if not s["same"]]
    lines += ["Set-up against the paper: "
              + (f"all {len(measured['setup'])} compared values as the paper."
                 if not differ else "differs in " + "; ".join(
                     f"{s['key']} (paper {s['paper']}, ours {format_value(s['ours'])})"
                     for s in differ) + "."), ""]
    return lines


def _flatten(value, prefix: str = "") -> dict[str, str]:
    """Dotted key -> text of every leaf of nested dicts (a list is one leaf)."""
    if isinstance(value, dict):
        flat: dict[str, str] = {}
        for key in sorted(value):
            flat.update(_flatten(value[key], f"{prefix}.{key}" if prefix else str(key)))
        return flat
    return {prefix: _flat_value(value)}


def _flat_value(value) -> str:
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_flat_value(v) for v in value) + "]"
    return format_value(value)


def _verdicts_text(claim: dict, scenario: str) -> str:
    """The verdict(s) of one claim on one scenario, each rule named if there are rules."""
    found = [v for v in claim["verdicts"] if v["scenario"] == scenario]
    if not found:
        return "–"
    return "; ".join(v["verdict"] if v["settling_rule"] is None
                     else f"{v['settling_rule']}: {v['verdict']}" for v in found)


def _canonical(value):
    """Plain JSON types; floats rounded to JSON_DIGITS, non-finite floats as strings."""
    if isinstance(value, dict):
        return {str(k): _canonical(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_canonical(v) for v in value]
    if isinstance(value, bool | np.bool_):
        return bool(value)
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        value = float(value)
        return float(f"{value:.{JSON_DIGITS}g}") if math.isfinite(value) else str(value)
    if isinstance(value, Decimal):
        return str(value)
    return value


def _table(header: tuple[str, ...], rows: list[tuple]) -> list[str]:
    if not rows:
        return ["None.", ""]
    return markdown_table(header, ([_cell(c) for c in row] for row in rows)) + [""]


def _cell(value) -> str:
    return " ".join(str(value).split()).replace("|", "\\|")


def _values(values: dict, unit: str) -> str:
    """``name value unit, ...``; ratios and flags carry no unit."""
    if not values:
        return "–"
    return ", ".join(f"{k} {format_value(v)}" + ("" if k in _UNITLESS or not unit or v is None
                                                  or isinstance(v, bool) else f" {unit}")
                     for k, v in values.items())


def _ok(ok) -> str:
    return {True: "yes", False: "**no**", None: "n/a"}[ok]
