"""The control effort of one run, beside Table 2's errors (not in the paper): what a
control engineer watches first when a loop slowly loses its margins.

Rows (:data:`EFFORT_QUANTITIES`): each leg force's part above ``metrics.effort_cutoff_hz``
(``force_hf1..6``, RMS, N; :func:`dascs_repro.run.effort.high_frequency`), and the mean
over the six legs of the feedback gains k0 (N/m) and k1 (N s/m) of eq. (15) (``gain_k0``,
``gain_k1``, from the run's gain record; NaN for a controller without them). Columns
(:data:`EFFORT_COLUMNS`): the statistic over the whole run, over the first and the last
``metrics.envelope_window`` of the run's last ``metrics.trend_span`` seconds (the tail of
Table 2's ``tail_ratio``), and their ratio last / first. A ``tail_ratio`` above 1 is a
growing high-frequency effort or a drifting gain. Paths and columns:
``docs/data-contracts.md``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dascs_repro.analysis.metrics import LEGS
from dascs_repro.atomic import atomic_output
from dascs_repro.run.effort import high_frequency, window_means, window_rms

__all__ = ["EFFORT_QUANTITIES", "EFFORT_COLUMNS", "EFFORT_UNITS", "effort_metrics",
           "failed_run_effort", "write_effort", "read_effort"]

EFFORT_QUANTITIES = (*(f"force_hf{i}" for i in LEGS), "gain_k0", "gain_k1")
EFFORT_UNITS = {**{f"force_hf{i}": "N" for i in LEGS}, "gain_k0": "N/m", "gain_k1": "N s/m"}
#: ``statistic``: "rms" (forces) or "mean" (gains), the statistic of every number column.
EFFORT_COLUMNS = ("quantity", "unit", "statistic", "whole_run", "tail_first", "tail_last",
                  "tail_ratio")
_GAINS = ("k0", "k1")


def effort_metrics(series: pd.DataFrame, gains: dict | None, *, effort_cutoff_hz: float,
                   envelope_window: float, trend_span: float, **_other_metrics) -> pd.DataFrame:
    """The effort table of one run (rows :data:`EFFORT_QUANTITIES`).

    Parameters
    ----------
    series : DataFrame
        The run's time series (``t``, ``force1..6``).
    gains : dict or None
        The run's gain record (metadata ``gains``: ``names``, ``t``, ``values`` of shape
        (records, gains, legs)); None or too short: the gain rows are NaN.
    effort_cutoff_hz, envelope_window, trend_span
        Config ``metrics`` (the other ``metrics`` keys are accepted and ignored, so the
        config's section can be passed whole).
    """
    t = series["t"].to_numpy(float)
    force = series[[f"force{i}" for i in LEGS]].to_numpy(float)
    effort = high_frequency(force, t[1] - t[0], effort_cutoff_hz)
    rows = _rows(t, effort, envelope_window, trend_span, window_rms,
                 lambda v: np.sqrt(np.mean(v**2, axis=0)))
    gain_t, gain_means = _gain_means(gains)
    if gain_t is None:
        gain_rows = np.full((len(_GAINS), 4), np.nan)
    else:
        gain_rows = _rows(gain_t, gain_means, envelope_window, trend_span, window_means,
                          lambda v: np.mean(v, axis=0))
    return _labelled(np.vstack([rows, gain_rows]))


def _labelled(numbers: np.ndarray) -> pd.DataFrame:
    """The table of :data:`EFFORT_COLUMNS` with these numbers, one row per quantity."""
    table = pd.DataFrame(numbers, columns=list(EFFORT_COLUMNS[3:]))
    table.insert(0, "statistic", ["rms"] * len(LEGS) + ["mean"] * len(_GAINS))
    table.insert(0, "unit", [EFFORT_UNITS[q] for q in EFFORT_QUANTITIES])
    table.insert(0, "quantity", list(EFFORT_QUANTITIES))
    return table


def _rows(t, values, window, span, per_window, whole) -> np.ndarray:
    """Per column: the statistic over the whole run, over the first and last window of
    the last ``span`` s, and their ratio (NaN where the run is shorter than ``span``)."""
    tail = t >= t[-1] + (t[1] - t[0]) - span - 1e-9
    windows = per_window(t[tail], values[tail], window) if t[-1] - t[0] >= span - 1e-9 \
        else np.full((0, values.shape[1]), np.nan)
    if len(windows) < 2:
        first = last = np.full(values.shape[1], np.nan)
    else:
        first, last = windows[0], windows[-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(first != 0, last / first, np.nan)
    return np.column_stack([whole(values), first, last, ratio])


def _gain_means(gains: dict | None) -> tuple[np.ndarray | None, np.ndarray]:
    """Record times and the mean over the legs of k0 and k1 (NaN for one the record
    lacks); (None, empty) without a usable record."""
    if not gains or len(gains.get("t", [])) < 2:
        return None, np.empty((0, len(_GAINS)))
    values = np.asarray(gains["values"], dtype=float).mean(axis=2)
    columns = [values[:, gains["names"].index(g)] if g in gains["names"]
               else np.full(len(values), np.nan) for g in _GAINS]
    return np.asarray(gains["t"], dtype=float), np.column_stack(columns)


def failed_run_effort() -> pd.DataFrame:
    """The effort table of a recorded failed run: every row, no number."""
    return _labelled(np.full((len(EFFORT_QUANTITIES), len(EFFORT_COLUMNS) - 3), np.nan))


def write_effort(table: pd.DataFrame, path) -> None:
    """Write an effort table as CSV, atomically (floats in their shortest round-trip form,
    as :func:`dascs_repro.analysis.metrics.write_metrics`)."""
    with atomic_output(path) as tmp:
        table.loc[:, list(EFFORT_COLUMNS)].to_csv(tmp, index=False)


def read_effort(path) -> pd.DataFrame:
    """Read an effort table, checking its columns and rows."""
    table = pd.read_csv(path)
    if tuple(table.columns) != EFFORT_COLUMNS or tuple(table["quantity"]) != EFFORT_QUANTITIES:
        raise ValueError(f"{path}: not an effort table (columns {EFFORT_COLUMNS}, rows "
                         f"{EFFORT_QUANTITIES})")
    return table
