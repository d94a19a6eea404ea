"""Probe runs: simulations whose failure is itself the finding (audit, eqs. 28-29).

A probe never writes a time series. It records either the run's metrics or the reason it
failed, so that a diverged run cannot be mistaken for a result.
"""

from __future__ import annotations

import json

import pandas as pd

from dascs_repro.analysis.metrics import compute_metrics
from dascs_repro.atomic import atomic_output
from dascs_repro.errors import SimulationError
from dascs_repro.run.closed_loop import run_closed_loop
from dascs_repro.run.output_capture import output_to

__all__ = ["LITERAL_LAYOUT_FINDING", "probe_run", "run_probes", "probe_summary", "write_probe",
           "read_probe"]

#: The audit finding the probe of eqs. (28)-(29) feeds (config/paper/equations.yaml).
LITERAL_LAYOUT_FINDING = "UNSTATED-joint-layout"


def probe_run(rc: dict, metrics_settings: dict) -> dict:
    """``{"status": "completed", "metrics": [...]}`` or ``{"status": "failed", "detail": ...}``.

    ``metrics_settings`` is the config's ``metrics`` block (keyword arguments of
    :func:`dascs_repro.analysis.metrics.compute_metrics`).
    """
    try:
        series, _ = run_closed_loop(rc)
    except SimulationError as err:
        return {"status": "failed", "detail": str(err)}
    payload = rc.get("payload")
    metrics = compute_metrics(series, payload["time"] if payload else None, **metrics_settings)
    return {"status": "completed", "metrics": metrics.to_dict(orient="records")}


def run_probes(run_configs: dict, metrics_settings: dict, log) -> dict:
    """:func:`probe_run` of each ``{controller: run config}``; what a failing run prints
    goes to ``log`` (a text stream with a file descriptor), not the console."""
    with output_to(log):
        return {c: probe_run(rc, metrics_settings) for c, rc in run_configs.items()}


def probe_summary(outcomes: dict, log) -> str:
    """One console line on the literal-layout probe: which runs failed (as the audit
    expects of the printed joint layout) or completed, and where the runs' console output
    went, e.g. ``literal-layout probe: SMRAC, DASCS failed, as the audit expects
    (UNSTATED-joint-layout); the runs' console output is in logs/...``."""
    failed = [c for c, o in outcomes.items() if o["status"] == "failed"]
    completed = [c for c, o in outcomes.items() if o["status"] == "completed"]
    parts = [] if outcomes else ["no run (the config has no scenario `paper`)"]
    if failed:
        parts.append(f"{', '.join(failed)} failed, as the audit expects ({LITERAL_LAYOUT_FINDING})")
    if completed:
        parts.append(f"{', '.join(completed)} completed (the audit reports its metrics)")
    return f"literal-layout probe: {'; '.join(parts)}; the runs' console output is in {log}"


def write_probe(outcomes: dict, path) -> None:
    """Write ``{controller: outcome}`` as JSON (atomically, sorted keys)."""
    with atomic_output(path) as tmp:
        tmp.write_text(json.dumps(outcomes, indent=2, sort_keys=True, default=str) + "\n")


def read_probe(path) -> dict:
    """``{controller: metrics DataFrame or failure message}`` (the audit's input)."""
    with open(path) as fh:
        outcomes = json.load(fh)
    return {c: pd.DataFrame(o["metrics"]) if o["status"] == "completed" else o["detail"]
            for c, o in outcomes.items()}
