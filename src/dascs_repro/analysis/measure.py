"""A run's metrics from its files, and runs simulated and measured in one process.

:func:`measure_to_file` is the metrics rule's one call. :func:`simulate_and_measure_batch`
is a study batch's: it makes many runs in one process (so that starting Python and
importing is paid once), each written as the simulate and metrics rules would write it.
Paths and columns: ``docs/data-contracts.md``.
"""

from __future__ import annotations

import json
from collections.abc import Iterable

import pandas as pd

from dascs_repro.analysis.effort_metrics import effort_metrics, failed_run_effort, write_effort
from dascs_repro.analysis.metrics import compute_metrics, failed_run_metrics, write_metrics
from dascs_repro.run.files import simulate_to_files
from dascs_repro.run.output_capture import output_to
from dascs_repro.run.series import read_series

__all__ = ["run_metrics", "run_effort", "measure_to_file", "simulate_and_measure_batch"]


def run_metrics(series: pd.DataFrame, meta: dict, metrics_settings: dict) -> pd.DataFrame:
    """The run's metrics (:func:`~dascs_repro.analysis.metrics.compute_metrics`), or the
    table of a recorded failure."""
    if meta.get("status") == "failed":
        return failed_run_metrics()
    payload = meta["run_config"].get("payload")
    return compute_metrics(series, payload["time"] if payload else None, **metrics_settings)


def run_effort(series: pd.DataFrame, meta: dict, metrics_settings: dict) -> pd.DataFrame:
    """The run's control-effort table (:mod:`dascs_repro.analysis.effort_metrics`), or
    the table of a recorded failure."""
    if meta.get("status") == "failed":
        return failed_run_effort()
    return effort_metrics(series, meta.get("gains"), **metrics_settings)


def measure_to_file(series_path, meta_path, metrics_settings: dict, metrics_path,
                    effort_path) -> None:
    """Read a run's files and write its metrics and its effort table (the metrics rule)."""
    with open(meta_path) as fh:
        meta = json.load(fh)
    series = read_series(series_path) if meta.get("status") != "failed" else None
    write_metrics(run_metrics(series, meta, metrics_settings), metrics_path)
    write_effort(run_effort(series, meta, metrics_settings), effort_path)


def simulate_and_measure_batch(run_configs: Iterable[dict], outputs: Iterable,
                               metrics_settings: dict, log) -> None:
    """Simulate each run config and write its series, metadata and metrics, in that
    order of ``outputs`` (three paths per run). A diverging run's solver messages go to
    ``log`` (a text stream with a file descriptor), as does one line per run."""
    files = iter(outputs)
    with output_to(log):
        for rc in run_configs:
            series_path, meta_path, metrics_path = next(files), next(files), next(files)
            series, meta = simulate_to_files(rc, series_path, meta_path, log=log)
            write_metrics(run_metrics(series, meta, metrics_settings), metrics_path)
