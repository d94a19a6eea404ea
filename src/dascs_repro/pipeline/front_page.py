"""The front page's numbers, generated: ``results/summary.md`` (rule ``summary``, part of
``all``).

It holds the headline numbers of every scenario that reproduces the paper's experiment,
read from their Table 2 CSVs; the verdict of each claim of the paper in those runs, read
from ``results/audit/paper_audit_claims.json``; and the audit's counts of the paper's own
inconsistencies, read from ``results/audit/paper_audit.json``. Nothing here is typed by
hand: every number is read from a file another rule wrote. The README and ``docs/`` quote
it (:mod:`dascs_repro.pipeline.quotes`).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from dascs_repro.atomic import atomic_output
from dascs_repro.audit.records import KINDS, SEVERITIES, VERDICTS
from dascs_repro.outputs.table2 import STATISTICS, within_goal
from dascs_repro.text import PLAIN, markdown_table, significant, value_range

__all__ = ["SUMMARY", "PAIR", "build_summary", "write_summary", "summary_of_baselines",
           "rows_brief", "delay_runs"]

#: The generated file the README and docs/ quote.
SUMMARY = "results/summary.md"
#: The paper's pair, in the order of its Table 2 and of every ratio here (first / second).
PAIR = ("SMRAC", "DASCS")
_SHORT_VERDICT = {VERDICTS[0]: "holds", VERDICTS[1]: "does not reproduce",
                  VERDICTS[2]: "cannot be tested"}
_LEGS = [f"qe{i}" for i in range(1, 7)]
_EPS = [f"eps{i}" for i in range(1, 7)]


def build_summary(tables: Mapping[str, pd.DataFrame], claims: Mapping,
                  findings: list[Mapping]) -> str:
    """``results/summary.md`` from its inputs.

    Parameters
    ----------
    tables : mapping of scenario to DataFrame
        Table 2 (``results/tables/table2_{scenario}.csv``) of each scenario that
        reproduces the paper's experiment, in config order.
    claims : mapping
        ``results/audit/paper_audit_claims.json``.
    findings : list of mapping
        ``results/audit/paper_audit.json``.
    """
    scenarios = list(tables)
    if not scenarios:
        raise ValueError("no scenario reproduces the paper's experiment "
                         "(compare_with_paper: true): nothing to summarize")
    lines = [f"Numbers of `make reproduce` (rule `summary`: {', '.join(f'`{s}`' for s in scenarios)}, "
             "from `results/tables/table2_*.csv` and `results/audit/`; ε as 1000·ε).", ""]
    lines += _headline_table(tables) + [""]
    lines += ["The paper's claims in our runs (Part 2 of `results/audit/paper_audit.md`; a "
              "settling claim has one verdict per settling rule):", ""]
    lines += _claims_table(claims["claims"], scenarios) + [""]
    if claims.get("comparison"):
        lines += _comparison_lines(claims["comparison"])
    lines.append(_audit_sentence(findings, len(claims.get("passed_checks", []))))
    return "\n".join(lines) + "\n"


def write_summary(table_paths: Mapping[str, str | os.PathLike], audit_json: str | os.PathLike,
                  claims_json: str | os.PathLike, out: str | os.PathLike) -> None:
    """Read the pipeline's files, :func:`build_summary`, write ``out`` atomically."""
    tables = {s: pd.read_csv(p) for s, p in table_paths.items()}
    claims = json.loads(Path(claims_json).read_text(encoding="utf-8"))
    findings = json.loads(Path(audit_json).read_text(encoding="utf-8"))
    with atomic_output(out) as tmp:
        tmp.write_text(build_summary(tables, claims, findings), encoding="utf-8")


def summary_of_baselines(config: Mapping, baselines_dir: str | os.PathLike,
                         paper_dir: str | os.PathLike, workdir: str | os.PathLike,
                         comparison_run: str | os.PathLike | None = None, *,
                         calibration: str | os.PathLike | None = None,
                         probe: str | os.PathLike | None = None) -> str:
    """The ``results/summary.md`` the pipeline writes when its metrics are the stored
    baselines (``tests/baselines``).

    The DAG's steps on the same files: Table 2 of each scenario that reproduces the
    paper's experiment, the audit with the calibration record ``calibration`` and the
    comparison run ``comparison_run`` (the committed ``docs/comparison_front.csv``, if
    any) by the audit rule's own :func:`~dascs_repro.audit.runner.audit_files`, then
    :func:`write_summary`, each file written under ``workdir``. The literal-layout
    ``probe`` is a simulation the baselines do not hold: without it the audit's files
    lack its evidence text, which the summary does not quote. The tests compare the
    README with this; ``dascs-repro docs sync --from-baselines`` writes it without a run.
    """
    from dascs_repro.analysis.metrics import read_metrics
    from dascs_repro.audit.runner import audit_files
    from dascs_repro.config.resolve import compares_with_paper, context_controllers
    from dascs_repro.outputs.table2 import build_table2, read_paper_table2, write_table2

    baselines_dir, workdir = Path(baselines_dir), Path(workdir)
    manifest = json.loads((baselines_dir / "manifest.json").read_text(encoding="utf-8"))
    paper = read_paper_table2(Path(paper_dir) / "table2.csv")
    scenarios = [s for s, sc in config["scenarios"].items() if compares_with_paper(sc)]
    runs, run_configs, tables = {}, {}, {}
    for s in scenarios:
        controllers = config["scenarios"][s]["controllers"]
        runs[s] = {c: read_metrics(baselines_dir / s / f"{c}.csv") for c in controllers}
        run_configs[s] = {c: manifest["runs"][f"{s}/{c}"]["run_config"] for c in controllers}
        table = build_table2(runs[s], paper, True)
        tables[s] = write_table2(table, workdir / f"table2_{s}",
                                 context_controllers(config, controllers))[0]
    audit_json, _, claims_json = audit_files(
        paper_dir, runs, run_configs, manifest["metrics_settings"],
        [workdir / f for f in ("paper_audit.json", "paper_audit.md", "paper_audit_claims.json")],
        probe=probe, calibration=calibration, comparison=comparison_run, settings=config)
    write_summary(tables, audit_json, claims_json, workdir / "summary.md")
    return (workdir / "summary.md").read_text(encoding="utf-8")


def _label(quantity: str) -> str:
    """qe1 -> q_e1, eps1 -> ε1 (as in the paper's Table 2)."""
    if quantity.startswith("qe"):
        return f"q_e{quantity[2:]}"
    if quantity.startswith("eps"):
        return f"ε{quantity[3:]}"
    return quantity


def _table_controllers(table: pd.DataFrame) -> tuple[list[str], list[str]]:
    """(the paper's controllers, the others) of one Table 2, in column order."""
    ours = [c[:-len("_mean_ours")] for c in table.columns if c.endswith("_mean_ours")]
    paper = [c for c in ours if f"{c}_mean_paper" in table.columns]
    return paper, [c for c in ours if c not in paper]


def _column(table: pd.DataFrame, column: str, rows: list[str]) -> pd.Series:
    return table.set_index("quantity").loc[rows, column].astype(float)


def _fit(table: pd.DataFrame, controllers: list[str]) -> tuple[float, int, int]:
    """R = RMS of log(ours / paper) over the paper's values, and how many are within the
    calibration's goal (:data:`dascs_repro.outputs.table2.GOAL_FACTORS`), of how many."""
    ratios = table.set_index("quantity")[
        [f"{c}_{s}_ratio" for c in controllers for s in STATISTICS]].astype(float)
    ratios.columns = [c[:-len("_ratio")] for c in ratios.columns]
    logs = np.log(ratios.to_numpy(float))
    r = float(np.sqrt(np.mean(logs**2))) if np.all(np.isfinite(logs)) else math.nan
    return r, int(within_goal(ratios).to_numpy().sum()), ratios.size


def _headline_table(tables: Mapping[str, pd.DataFrame]) -> list[str]:
    scenarios = list(tables)
    first = tables[scenarios[0]]
    paper_ctrls, _ = _table_controllers(first)
    header = ["", "paper (Table 2)", *(f"`{s}`" for s in scenarios)]
    body = []

    def row(name: str, paper: str, ours) -> None:
        body.append([name, paper, *ours])

    for stat, word in (("mean", "mean"), ("max", "max")):
        for c in paper_ctrls:
            paper = value_range(_column(first, f"{c}_{stat}_paper", _LEGS))
            row(f"{c} {word} \\|q_e\\| of the legs, mm", paper,
                [value_range(_column(t, f"{c}_{stat}_ours", _LEGS)) for t in tables.values()])
    others = list(dict.fromkeys(c for t in tables.values() for c in _table_controllers(t)[1]))
    for c in others:
        row(f"{c} (not in the paper) mean \\|q_e\\| of the legs, mm", "–",
            [value_range(_column(t, f"{c}_mean_ours", _LEGS)) if f"{c}_mean_ours" in t else "–"
             for t in tables.values()])
    if set(PAIR) <= set(paper_ctrls):
        for rows, name in ((_LEGS, "ATE ratio: mean \\|q_e\\|"), (_EPS, "ASE ratio: mean \\|ε\\|")):
            paper = (_column(first, f"{PAIR[0]}_mean_paper", rows)
                     / _column(first, f"{PAIR[1]}_mean_paper", rows))
            row(f"{name}, {PAIR[0]} / {PAIR[1]}, per leg", value_range(paper),
                [value_range(_column(t, f"{PAIR[0]}_mean_ours", rows)
                             / _column(t, f"{PAIR[1]}_mean_ours", rows)) for t in tables.values()])
    fits = [_fit(t, paper_ctrls) for t in tables.values()]
    row("Table 2 values within the goal (means 1.5×, maxima 2× of the paper's)", "–",
        [f"{n} of {total}" for _, n, total in fits])
    row("R: RMS of log(ours / paper) over those values", "–",
        [significant(r, **PLAIN) for r, _, _ in fits])
    return markdown_table(header, body)


def rows_brief(verdict: Mapping) -> str:
    """What a claim's verdict's rows say, briefly (the front page's and the article's
    words): the range of a ratio, the settling times, or the rows that fail, then what
    they need to hold (the verdict's ``criterion``); "" when every row simply holds."""
    shown = _rows_shown(verdict.get("rows", []))
    criterion = verdict.get("criterion")
    return f"{shown}; needs {criterion}" if shown and criterion else shown


def _rows_shown(rows: list[Mapping]) -> str:
    """The rows' values (a ratio's range, the settling times, the last envelope and tail
    ratio) or the rows that fail; "" when every row simply holds."""
    ours = [r.get("ours", {}) for r in rows]
    if ours and all("ratio" in o for o in ours):
        return "ratio " + value_range(o["ratio"] for o in ours)
    if ours and all("settled" in o for o in ours):
        return _settling_text(rows)
    if ours and all("tail_ratio" in o for o in ours):
        return (f"last envelope {value_range(o['tail_envelope'] for o in ours)}, tail ratio "
                + value_range(o["tail_ratio"] for o in ours))
    failing = [_label(r["quantity"]) for r in rows if r.get("ok") is False]
    if failing and len(failing) < len(rows):
        return ", ".join(failing) if len(failing) <= 3 else f"{len(failing)} of {len(rows)} rows"
    return ""


def _settling_text(rows: list[Mapping]) -> str:
    """Settling rows: when they settle (s after the payload), and which never do."""
    times = [r["ours"]["settling_time"] for r in rows if r["ours"]["settled"]]
    never = [_label(r["quantity"]) for r in rows if not r["ours"]["settled"]]
    if not times:
        return "none settles"
    when = f"in {value_range(times, unit=' s')}"
    if not never:
        return f"all settle {when}"
    names = ", ".join(never) if len(never) <= 3 else f"{len(never)} of {len(rows)}"
    return f"{names} never; the others settle {when}"


def _verdict_cell(verdicts: list[Mapping]) -> str:
    parts = []
    for v in verdicts:
        text = _SHORT_VERDICT[v["verdict"]]
        rows = rows_brief(v)
        if rows:
            text += f" ({rows})"
        parts.append(f"{v['settling_rule']}: {text}" if v.get("settling_rule") else text)
    return "; ".join(parts)


def _claims_table(claims: list[Mapping], scenarios: list[str]) -> list[str]:
    header = ["claim of the paper", *(f"`{s}`" for s in scenarios)]
    return markdown_table(header, (
        [f"{claim['statement']} (`{claim['id']}`)",
         *(_verdict_cell([v for v in claim["verdicts"] if v["scenario"] == s]) or "–"
           for s in scenarios)]
        for claim in claims))


def _audit_sentence(findings: list[Mapping], passed: int) -> str:
    severity = {s: sum(f["severity"] == s for f in findings) for s in SEVERITIES}
    kinds = ", ".join(f"{sum(f['kind'] == k for f in findings)} {k.replace('_', ' ')}"
                      for k in KINDS)
    return (f"The audit finds {len(findings)} inconsistencies of the paper, "
            f"{severity['major']} major and {severity['minor']} minor: {kinds}. "
            f"It also passes {passed} checks.")


def delay_runs(keyed_cells) -> list[tuple]:
    """``[((gain margin, delay margin), cells), ...]`` in order, as
    ``[(gain margin, first delay margin, last delay margin, cells), ...]``: each run of
    consecutive delay margins at one gain margin whose cells are equal is one row (the
    comparison's tables, where the lower delay levels often bind no family)."""
    rows = []
    for (g, d), cells in keyed_cells:
        if rows and rows[-1][0] == g and rows[-1][3] == cells:
            rows[-1][2] = d
        else:
            rows.append([g, d, d, cells])
    return [tuple(row) for row in rows]


def _comparison_lines(comparison: Mapping) -> list[str]:
    """The fair comparison's verdicts (Part 4 of the audit): per pair, one row per matched
    gain margin and run of delay margins with the same cells (:func:`delay_runs`), one
    column per measure, each cell the verdict and the ratio of the other side's best to
    the first's (above 1: the first is better)."""
    lines = ["This reproduction's claims at equal robustness (Part 4 of "
             "`results/audit/paper_audit.md`, from the committed run "
             f"`{comparison['source']}`; ×: the other side's best / the first's):", ""]
    for name, pair in comparison["pairs"].items():
        measures = list(dict.fromkeys(v["measure"] for v in pair["verdicts"]))
        keyed = [((g, d), [v["verdict"] if v["ratio"] is None
                           else f"{v['verdict']} ×{significant(v['ratio'], **PLAIN)}"
                           for v in pair["verdicts"]
                           if (v["gain_margin"], v["delay_margin_s"]) == (g, d)])
                 for g, d in dict.fromkeys((v["gain_margin"], v["delay_margin_s"])
                                           for v in pair["verdicts"])]
        table = []
        for g, first, last, cells in delay_runs(keyed):
            delays = f"{first * 1e3:g}" + (f"–{last * 1e3:g}" if last != first else "")
            table.append([f"{g:g}, {delays} ms", *cells])
        lines += markdown_table([f"{name}: gain margin ≥, delay margin ≥", *measures],
                                table) + [""]
    return lines
