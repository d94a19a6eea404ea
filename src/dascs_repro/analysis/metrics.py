"""Error statistics of one simulated run, the numbers behind Table 2 (paper Section 4.2).

A run is the time series of ``results/sim/{scenario}/{controller}.csv.gz`` (docs/data-contracts.md,
"Data contracts"). Its metrics are tidy rows, one per reported quantity, in the order
of Table 2: ``X Y Z qe1..qe6 eps1..eps6``.

Units (docs/data-contracts.md): the pose errors X, Y, Z = desired - actual and the tracking errors
q_e (eq. 6) are reported in mm; the dimensionless synchronization errors eps (eq. 7)
are reported as 1000·eps (unit string ``"1e-3"``), i.e. q_e in mm over q_d in m, the
only reading under which the paper's "mm" for eps is numerically meaningful.

Besides the statistics of Table 2, each row says when the paper's claims about it can be
judged: settling after the payload under two rules (a band relative to the row's own
pre-payload level, and an absolute band in mm), where in the run the maximum occurs, and
whether the error envelope still shrinks at the end of the run (convergence to zero).
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pandas as pd

from dascs_repro.analysis.quantities import LEGS, QUANTITIES, UNITS
from dascs_repro.atomic import atomic_output

__all__ = [
    "LEGS", "QUANTITIES", "UNITS", "MM_PER_M", "EPS_SCALE", "METRIC_COLUMNS",
    "EXACT_COLUMNS", "PHASES", "SETTLING_REFERENCES", "SeriesError", "require_columns",
    "required_series_columns", "quantity_values", "compute_metrics", "failed_run_metrics",
    "write_metrics", "read_metrics",
]

#: Conversion from the time-series unit (m) to the reported unit (mm).
MM_PER_M = 1000.0
#: eps (dimensionless) is reported as EPS_SCALE·eps, unit string ``"1e-3"`` (UNITS).
EPS_SCALE = 1000.0

#: Pose errors X, Y, Z: (desired column, actual column) of the time series.
_POSE_ERRORS = {"X": ("x_d", "x"), "Y": ("y_d", "y"), "Z": ("z_d", "z")}
_STATS = ("max_abs", "mean_abs", "rms")
#: Columns of a metrics table, in order.
METRIC_COLUMNS = (
    "quantity", "unit", *_STATS,
    *(f"{s}_before" for s in _STATS), *(f"{s}_after" for s in _STATS),
    "settled", "settling_time",
    "absolute_band", "settled_abs", "settling_time_abs",
    "t_max", "t_max_phase", "tail_envelope", "tail_ratio",
)
#: Columns that hold no number (strings and flags): compared for equality, never with a
#: tolerance.
EXACT_COLUMNS = ("unit", "settled", "settled_abs", "t_max_phase")
#: Rules of the ``settled`` / ``settling_time`` columns (see :func:`compute_metrics`).
SETTLING_REFERENCES = ("absolute", "pre_payload")
#: Where a maximum can occur: the initial transient, the payload transient, or neither.
PHASES = ("start", "payload", "steady motion")
#: ``t_max_phase`` of a row whose maximum is undefined (a NaN sample).
_NO_PHASE = "undefined"
#: Relative slack when checking that ``trend_span`` is a whole number of windows.
_MULTIPLE_SLACK = 1e-9
#: Slack (s) on the settling hold, so that t_end - t_enter = hold is not lost to rounding
#: of sample times k·dt; far below any control sample time.
_TIME_SLACK = 1e-9


class SeriesError(ValueError):
    """A time series or metrics table that breaks its contract (docs/data-contracts.md)."""


def require_columns(frame: pd.DataFrame, columns: Iterable[str], what: str) -> None:
    """Raise :class:`SeriesError` naming every column of ``columns`` missing in ``frame``."""
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        raise SeriesError(f"{what} lacks column(s) {', '.join(missing)}")


def required_series_columns() -> tuple[str, ...]:
    """Time-series columns that :func:`compute_metrics` reads."""
    pose = [c for pair in _POSE_ERRORS.values() for c in pair]
    return ("t", *pose, *(f"qd{i}" for i in LEGS), *(f"qe{i}" for i in LEGS),
            *(f"eps{i}" for i in LEGS))


def quantity_values(series: pd.DataFrame) -> np.ndarray:
    """Reported quantities sample by sample, in reported units.

    Parameters
    ----------
    series : DataFrame
        Time series (docs/data-contracts.md) (must hold
        :func:`required_series_columns`).

    Returns
    -------
    values : ndarray, shape (n_samples, 15)
        Columns in :data:`QUANTITIES` order: X, Y, Z = (desired - actual) in mm,
        q_e (eq. 6) in mm, 1000·eps (eq. 7).
    """
    require_columns(series, required_series_columns(), "time series")
    pose = np.column_stack([series[d].to_numpy(float) - series[a].to_numpy(float)
                            for d, a in _POSE_ERRORS.values()])
    qe = series[[f"qe{i}" for i in LEGS]].to_numpy(float)
    eps = series[[f"eps{i}" for i in LEGS]].to_numpy(float)
    return np.hstack([pose * MM_PER_M, qe * MM_PER_M, eps * EPS_SCALE])


def compute_metrics(series: pd.DataFrame, payload_time: float | None,
                    settling_band: float, settling_hold: float,
                    settling_reference: str = "absolute", *, absolute_settling_band: float,
                    transient_window: float, envelope_window: float,
                    trend_span: float, effort_cutoff_hz: float | None = None) -> pd.DataFrame:
    """Max, mean and RMS of |error| (whole run, before and after the payload), settling
    under two rules, time of the maximum, and the envelope's trend at the end of the run.

    Parameters
    ----------
    series : DataFrame, shape (n_samples, ...)
        One run (docs/data-contracts.md, time series), one row per control sample, ``t`` (s)
        strictly increasing. Reads ``t``, ``x_d y_d z_d x y z``, ``qd1..qd6``,
        ``qe1..qe6`` (m) and ``eps1..eps6`` (dimensionless).
    payload_time : float or None
        Time (s) the payload is applied (paper: 3 s). ``None``: no payload; then the
        ``*_before``/``*_after`` statistics and ``settling_time`` are NaN and
        ``settled`` is False.
    settling_band : float
        Half-width of the settling band: in the unit of each row (mm, or 1e-3 for eps)
        when ``settling_reference`` is ``"absolute"``; a factor of the row's own
        pre-payload level when it is ``"pre_payload"``.
    settling_hold : float
        Minimum time (s) the value must have stayed inside the band before the run ends;
        also the length of the pre-payload window.
    settling_reference : {"absolute", "pre_payload"}
        ``"pre_payload"``: the band of each row is ``settling_band`` times its max |v|
        over [payload_time - settling_hold, payload_time), i.e. "back to its steady
        state before the payload" (scale-free, so the same rule serves controllers whose
        errors differ by orders of magnitude).
    absolute_settling_band : float
        Band (mm) of the second settling rule (``settled_abs``, ``settling_time_abs``),
        the same for every run: |X|, |Y|, |Z| and |q_e| <= this. An eps row gets the
        band that two legs inside it can produce by eq. (7) (see Notes).
    transient_window : float
        Length (s) of the initial transient and of the payload transient that
        ``t_max_phase`` names ``"start"`` and ``"payload"``.
    envelope_window : float
        Length (s) of the windows whose max |v| is the error envelope at the end of the
        run (``tail_envelope``, ``tail_ratio``).
    trend_span : float
        The last ``trend_span`` s of the run, a whole number >= 2 of envelope windows,
        over which the envelope's trend is fitted.
    effort_cutoff_hz : float, optional
        Not used here: config ``metrics`` holds it for the effort table
        (:mod:`dascs_repro.analysis.effort_metrics`), and is passed whole.

    Returns
    -------
    metrics : DataFrame, shape (15, 20)
        One row per :data:`QUANTITIES`, columns :data:`METRIC_COLUMNS`.

    Raises
    ------
    SeriesError
        A needed column is missing (the message names it), the series is empty, or
        ``t`` is not finite and strictly increasing.
    ValueError
        A negative or non-finite band or hold, or a non-finite ``payload_time``.

    Notes
    -----
    Samples are taken as equally weighted (uniform control sampling), so ``mean_abs`` is
    the sample mean of |v| and ``rms`` is sqrt(mean(v²)); NaN samples propagate. The
    windows are ``t < payload_time`` (before) and ``t >= payload_time`` (after); an empty
    window gives NaN. ``settling_time`` = t_enter - payload_time, where t_enter is the
    first sample from which |v| <= settling_band holds to the end of the run (NaN counts
    as outside); ``settled`` requires t_end - t_enter >= settling_hold. The value is
    therefore within one sample time of the continuous-time band entry.

    ``absolute_band`` is the band of the absolute rule in the row's unit: B =
    ``absolute_settling_band`` for X, Y, Z and q_e; for eps_i, B·min_t(1/q_di + 1/q_d(i+1))
    (q_d in m, so the value is in 1e-3): by eq. (7), |eps_i| <= |q_ei|/q_di +
    |q_e(i+1)|/q_d(i+1), so this is the largest |eps_i| that two legs within ±B are
    guaranteed to allow at every sample. ``settled_abs`` and ``settling_time_abs`` apply
    the settling rule above with it.

    ``t_max`` is the first time at which |v| reaches ``max_abs``; ``t_max_phase`` is
    ``"start"`` if it lies within ``transient_window`` of the first sample, ``"payload"``
    if within ``transient_window`` after ``payload_time``, else ``"steady motion"``.

    The tail is the last ``trend_span`` s of the run, cut into windows of
    ``envelope_window`` s; each window's max |v| is the envelope e_k.
    ``tail_envelope`` is the last e_k. ``tail_ratio`` is exp(b (c_K - c_1)), where b
    is the least-squares slope of log e_k against the window centres c_k: the factor by
    which the fitted envelope changes across the tail (< 1 shrinking, about 1 flat).
    Both are NaN when the run is shorter than the tail or the tail begins before the
    payload transient is over; ``tail_ratio`` also when some e_k is 0 or NaN.
    """
    for name, value in (("settling_band", settling_band), ("settling_hold", settling_hold),
                        ("transient_window", transient_window)):
        if not (np.isfinite(value) and value >= 0):
            raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
    for name, value in (("absolute_settling_band", absolute_settling_band),
                        ("envelope_window", envelope_window)):
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    n_windows = trend_span / envelope_window if np.isfinite(trend_span) else math.nan
    if not (n_windows >= 2 - _MULTIPLE_SLACK
            and abs(n_windows - round(n_windows)) <= _MULTIPLE_SLACK * n_windows):
        raise ValueError(f"trend_span must be a whole multiple >= 2 of envelope_window = "
                         f"{envelope_window!r} s, got {trend_span!r}")
    if settling_reference not in SETTLING_REFERENCES:
        raise ValueError(f"settling_reference must be 'absolute' or 'pre_payload', "
                         f"got {settling_reference!r}")
    if payload_time is not None and not np.isfinite(payload_time):
        raise ValueError(f"payload_time must be finite or None, got {payload_time!r}")
    values = quantity_values(series)
    t = series["t"].to_numpy(float)
    if t.size == 0:
        raise SeriesError("time series has no samples")
    if not (np.all(np.isfinite(t)) and np.all(np.diff(t) > 0)):
        raise SeriesError("time series column t must be finite and strictly increasing")

    table = {"quantity": list(QUANTITIES), "unit": [UNITS[q] for q in QUANTITIES]}
    table.update(zip(_STATS, _window_stats(values)))
    absolute = _absolute_bands(series, absolute_settling_band)
    n_q = len(QUANTITIES)
    if payload_time is None:
        nan = np.full(n_q, np.nan)
        for window in ("before", "after"):
            table.update({f"{s}_{window}": nan for s in _STATS})
        table.update(settled=np.zeros(n_q, bool), settling_time=nan,
                     settled_abs=np.zeros(n_q, bool), settling_time_abs=nan)
    else:
        after = t >= payload_time
        table.update({f"{s}_before": v for s, v in zip(_STATS, _window_stats(values[~after]))})
        table.update({f"{s}_after": v for s, v in zip(_STATS, _window_stats(values[after]))})
        band = settling_band
        if settling_reference == "pre_payload":
            window = (t >= payload_time - settling_hold) & ~after
            band = settling_band * _window_stats(values[window])[0]
        for suffix, row_band in (("", band), ("_abs", absolute)):
            table[f"settled{suffix}"], table[f"settling_time{suffix}"] = _settling(
                t[after], values[after], payload_time, row_band, settling_hold)
    table["absolute_band"] = absolute
    table["t_max"], table["t_max_phase"] = _time_of_max(t, values, payload_time,
                                                        transient_window)
    tail_start = _tail_start(t, trend_span)
    if payload_time is not None and tail_start < payload_time + transient_window:
        tail_start = math.nan
    table["tail_envelope"], table["tail_ratio"] = _tail_trend(
        t, values, tail_start, envelope_window, int(round(n_windows)))
    return pd.DataFrame(table, columns=list(METRIC_COLUMNS))


def failed_run_metrics() -> pd.DataFrame:
    """The metrics table of a recorded failed run: every row present, no number (NaN),
    nothing settled, no phase."""
    table = {c: np.full(len(QUANTITIES), np.nan) for c in METRIC_COLUMNS}
    never = np.zeros(len(QUANTITIES), bool)
    table.update(quantity=list(QUANTITIES), unit=[UNITS[q] for q in QUANTITIES],
                 settled=never, settled_abs=never, t_max_phase=[_NO_PHASE] * len(QUANTITIES))
    return pd.DataFrame(table, columns=list(METRIC_COLUMNS))


def write_metrics(metrics: pd.DataFrame, path: str | os.PathLike) -> Path:
    """Write a metrics table as CSV, atomically (temp file in the same folder, then rename).

    Floats are written in Python's shortest round-trip form, so :func:`read_metrics`
    returns exactly the numbers written. Returns the path written.
    """
    require_columns(metrics, METRIC_COLUMNS, "metrics table")
    path = Path(path)
    with atomic_output(path) as tmp:
        metrics.loc[:, list(METRIC_COLUMNS)].to_csv(tmp, index=False)
    return path


def read_metrics(path: str | os.PathLike) -> pd.DataFrame:
    """Read a table written by :func:`write_metrics` (``quantity``/``unit`` as strings)."""
    metrics = pd.read_csv(path, dtype={"quantity": str, "unit": str, "settled": bool,
                                       "settled_abs": bool, "t_max_phase": str})
    require_columns(metrics, METRIC_COLUMNS, f"metrics file {path}")
    return metrics


def _window_stats(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Max |v|, mean |v| and RMS per column of ``values`` (n, k); NaN for n = 0."""
    if values.shape[0] == 0:
        nan = np.full(values.shape[1], np.nan)
        return nan, nan, nan
    magnitude = np.abs(values)
    return (magnitude.max(axis=0), magnitude.mean(axis=0),
            np.sqrt(np.mean(values ** 2, axis=0)))


def _settling(t_after: np.ndarray, values_after: np.ndarray, payload_time: float,
              band: float, hold: float) -> tuple[np.ndarray, np.ndarray]:
    """Settled flags and settling times (s) per column, from the samples t >= payload."""
    n, k = values_after.shape
    if n == 0:
        return np.zeros(k, bool), np.full(k, np.nan)
    outside = ~(np.abs(values_after) <= band)          # NaN counts as outside
    any_outside = outside.any(axis=0)
    last_outside = n - 1 - np.argmax(outside[::-1], axis=0)
    enter = np.where(any_outside, last_outside + 1, 0)  # first index of the final stay
    inside_at_end = enter < n
    t_enter = t_after[np.minimum(enter, n - 1)]
    settled = inside_at_end & (t_after[-1] - t_enter >= hold - _TIME_SLACK)
    return settled, np.where(settled, t_enter - payload_time, np.nan)


def _absolute_bands(series: pd.DataFrame, band_mm: float) -> np.ndarray:
    """Band of the absolute rule per row: ``band_mm`` for mm rows, eq. (7)'s for eps."""
    qd = series[[f"qd{i}" for i in LEGS]].to_numpy(float)
    inverse = 1.0 / qd
    eps_band = band_mm * np.min(inverse + np.roll(inverse, -1, axis=1), axis=0)
    return np.array([band_mm] * 9 + list(eps_band))


def _time_of_max(t: np.ndarray, values: np.ndarray, payload_time: float | None,
                 window: float) -> tuple[np.ndarray, list[str]]:
    """First time of max |v| per column and its phase (:data:`PHASES`)."""
    magnitude = np.abs(values)
    defined = ~np.isnan(magnitude).any(axis=0)
    t_max = np.where(defined, t[np.argmax(np.nan_to_num(magnitude, nan=-1.0), axis=0)], np.nan)
    phases = []
    for time, ok in zip(t_max, defined):
        if not ok:
            phases.append(_NO_PHASE)
        elif time < t[0] + window:
            phases.append("start")
        elif payload_time is not None and payload_time <= time < payload_time + window:
            phases.append("payload")
        else:
            phases.append("steady motion")
    return t_max, phases


def _tail_start(t: np.ndarray, span: float) -> float:
    """Start (s) of the last ``span`` s of the run, NaN if the run is shorter."""
    step = t[-1] - t[-2] if t.size > 1 else 0.0
    start = t[-1] + step - span
    return start if start >= t[0] - _MULTIPLE_SLACK * span else math.nan


def _tail_trend(t: np.ndarray, values: np.ndarray, start: float, window: float,
                n_windows: int) -> tuple[np.ndarray, np.ndarray]:
    """Last window's envelope and the fitted envelope ratio across the tail, per column."""
    k = values.shape[1]
    if math.isnan(start):
        return np.full(k, np.nan), np.full(k, np.nan)
    index = np.floor((t - start) / window + _MULTIPLE_SLACK).astype(int)
    envelopes = np.full((n_windows, k), np.nan)
    for w in range(n_windows):
        in_window = index == w
        if in_window.any():
            envelopes[w] = np.abs(values[in_window]).max(axis=0)
    centres = start + (np.arange(n_windows) + 0.5) * window
    usable = np.all(np.isfinite(envelopes) & (envelopes > 0), axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        logs = np.log(envelopes)
    x = centres - centres.mean()
    slope = (x @ np.where(usable, logs, 0.0)) / (x @ x)
    ratio = np.where(usable, np.exp(slope * (centres[-1] - centres[0])), np.nan)
    return envelopes[-1], ratio
