"""Probe runs: simulations whose failure is itself the finding (audit, eqs. 28-29).

A probe never writes a time series. It records either the run's metrics or the reason it
failed, so that a diverged run cannot be mistaken for a result.
"""

from __future__ import annotations

import copy
import json

import pandas as pd

from .atomic import atomic_output
from .metrics import compute_metrics
from .simulate import SimulationError, run_closed_loop

__all__ = ["with_joint_layout", "probe_run", "write_probe", "read_probe"]


def with_joint_layout(rc: dict, layout: str) -> dict:
    """The resolved run config ``rc`` on another reading of eqs. (28)-(29)."""
    probe = copy.deepcopy(rc)
    probe["plant"]["geometry"]["joint_layout"] = layout
    return probe


def probe_run(rc: dict, metrics_settings: dict) -> dict:
    """``{"status": "completed", "metrics": [...]}`` or ``{"status": "failed", "detail": ...}``.

    ``metrics_settings`` is the config's ``metrics`` block (keyword arguments of
    :func:`dascs_repro.metrics.compute_metrics`).
    """
    try:
        series, _ = run_closed_loop(rc)
    except SimulationError as err:
        return {"status": "failed", "detail": str(err)}
    payload = rc.get("payload")
    metrics = compute_metrics(series, payload["time"] if payload else None, **metrics_settings)
    return {"status": "completed", "metrics": metrics.to_dict(orient="records")}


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
