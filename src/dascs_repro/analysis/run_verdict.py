"""The whole-run verdict of a margin run (issue 36): whether a loop held over the whole
run, judged alike for every controller family.

A run **fails** where, in any window of ``judge["window"]`` s after the start transient
(``judge["start_transient"]`` s):

* a value is not finite (anywhere in the run, the transient included);
* max |q_e| over the legs exceeds ``judge["max_error_mm"]`` (eq. 6);
* the forces' part above the effort cut-off (config ``metrics.effort_cutoff_hz``; largest
  leg RMS, :func:`dascs_repro.run.effort.high_frequency`) exceeds ``judge["max_effort_n"]``;
* either of the two **grows**: it rises by more than ``growth["max_growth"]`` in each of
  ``growth["windows"]`` consecutive windows and ends above ``growth["floor"]`` of its bound
  (a loop losing its stability, caught before it reaches the bound);
* an integrating state **drifts**: any row of the controller's gain record (the adaptive
  gains of eq. 25, a PID's integral of q_e; constant gains never drift), per leg, averaged
  over windows of ``drift["window"]`` s, moves the same way in each of ``drift["windows"]``
  consecutive windows by more than ``drift["max_drift"]`` of the state's largest window
  mean, each move at least ``drift["keep"]`` times the one before (a state converging
  exponentially moves less and less; a ramp or a runaway does not).

The windows begin where the start transient ends (a run shorter than one window after it
is one window). The bounds hold in every window, so a
loop that blows up and is later calmed (by the payload landing, say) fails, and so does
a steady limit cycle: its error or its high-frequency force stays above a bound, though
it does not grow; a cycle below both bounds holds (a stiff PID's 0.1 mm at 150 Hz is a
few hundred N). The verdict is the rule that fails first in time, named with its window,
as :mod:`dascs_repro.run.diagnosis` names a stop.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dascs_repro.analysis.metrics import LEGS
from dascs_repro.run.effort import high_frequency, window_means, window_rms, windows

__all__ = ["WHOLE_RUN", "run_failure", "early_failure"]

#: How a margin record names this judge (its ``settings.margins.judged_by``).
WHOLE_RUN = "analysis.run_verdict over the whole run"


def run_failure(series: pd.DataFrame, gains: dict | None, judge: dict,
                cutoff_hz: float) -> str:
    """Why the run fails by the rules of the module docstring, empty if it holds: the
    rule that fails first in time (a bound, a growth, a drift), with its window.

    Parameters
    ----------
    series : DataFrame
        The run's time series (``t`` uniform, s; ``qe1..6`` = q_d - q, m, eq. 6;
        ``force1..6``, N).
    gains : dict or None
        The run's gain record (metadata ``gains``: ``names``, ``t``, ``values`` of shape
        (records, gains, 6)); None for a controller without one.
    judge : dict
        Config ``margins.judge``.
    cutoff_hz : float
        Config ``metrics.effort_cutoff_hz``, Hz.
    """
    t = series["t"].to_numpy(float)
    qe = series[[f"qe{i}" for i in LEGS]].to_numpy(float)
    force = series[[f"force{i}" for i in LEGS]].to_numpy(float)
    found = _window_failures(t, qe, force, judge, cutoff_hz)
    if found and found[0][0] == -np.inf:  # not finite: whatever else fails
        return found[0][1]
    found += [f for f in [_drift_failure(gains, judge["start_transient"], judge["drift"])] if f]
    return min(found, key=lambda f: f[0])[1] if found else ""


def early_failure(t: np.ndarray, qe: np.ndarray, force: np.ndarray, judge: dict,
                  cutoff_hz: float, before: float) -> str:
    """The verdict of :func:`run_failure` that a run's beginning already settles: the first
    failure of a bound or a growth, or a value not finite, in the windows that end by
    ``before`` (s), empty if none. Those windows are the same in the whole run, so a run
    that fails here fails :func:`run_failure` too (for the forces' zero-phase high-pass,
    ``before`` should lie a second or so before the record's end, where its edge
    transient has died out). The drift is left out: its scale is the state's largest
    window mean over the whole run. ``t``, ``qe`` (m) and ``force`` (N) are the series'
    columns so far."""
    found = [f for f in _window_failures(t, qe, force, judge, cutoff_hz)
             if f[0] + judge["window"] <= before]
    return min(found, key=lambda f: f[0])[1] if found else ""


def _window_failures(t, qe, force, judge: dict, cutoff_hz: float) -> list[tuple]:
    """Every (window's start, text) of the first failure of each bound and growth rule,
    or [(-inf, text)] for values not finite."""
    for name, values in (("q_e", qe), ("forces", force)):
        bad = ~np.all(np.isfinite(values), axis=1)
        if bad.any():
            return [(-np.inf, f"{name} not finite from t = {t[np.argmax(bad)]:.4g} s")]
    window, start = judge["window"], judge["start_transient"]
    after = t >= start - 1e-9
    if after.sum() < 2:
        return []
    window = min(window, t[-1] + (t[1] - t[0]) - t[after][0])  # a shorter run: one window
    index, whole = windows(t[after], window)
    error = np.array([np.abs(qe[after][index == k]).max() for k in range(whole)]) * 1e3
    effort = window_rms(t[after], high_frequency(force, t[1] - t[0], cutoff_hz)[after],
                        window).max(axis=1)
    begins = t[after][0] + window * np.arange(whole)
    found = []
    for quantity in (_Quantity("max |q_e|", "mm", error, judge["max_error_mm"]),
                     _Quantity(f"the forces' RMS above {cutoff_hz:g} Hz", "N", effort,
                               judge["max_effort_n"])):
        found += [quantity.bound_failure(begins, window),
                  quantity.growth_failure(begins, window, judge["growth"])]
    return [f for f in found if f]


class _Quantity:
    """One judged quantity's window values and its bound."""

    def __init__(self, name: str, unit: str, values: np.ndarray, bound: float):
        self.name, self.unit, self.values, self.bound = name, unit, values, bound

    def bound_failure(self, begins: np.ndarray, window: float) -> tuple | None:
        """(time, text) of the first window above the bound, or None."""
        above = np.flatnonzero(self.values > self.bound)
        if not len(above):
            return None
        k, worst = above[0], int(np.argmax(self.values))
        return begins[k], (
            f"{self.name} {self.values[k]:.3g} {self.unit} above the {self.bound:g} "
            f"{self.unit} bound in the window at t = {_span(begins[k], window)} (largest "
            f"{self.values[worst]:.3g} {self.unit} at t = {_span(begins[worst], window)})")

    def growth_failure(self, begins: np.ndarray, window: float, growth: dict) -> tuple | None:
        """(time, text) of the first window that ends a growth, or None."""
        n, rate = growth["windows"], growth["max_growth"]
        rising = self.values[1:] > (1.0 + rate) * self.values[:-1]
        for k in range(n, len(self.values)):
            if rising[k - n:k].all() and self.values[k] > growth["floor"] * self.bound:
                return begins[k], (
                    f"{self.name} grows in each of {n} windows of {window:g} s by more than "
                    f"{rate:.0%}, {self.values[k - n]:.3g} -> {self.values[k]:.3g} "
                    f"{self.unit}, t = {_span(begins[k - n], window * (n + 1))}")
        return None


def _drift_failure(gains: dict | None, start: float, drift: dict) -> tuple | None:
    """(time, text) of the first window that ends a state's drift (module docstring), or
    None."""
    if not gains or len(gains.get("t") or ()) < 2:
        return None
    t = np.asarray(gains["t"], dtype=float)
    after = t >= start - 1e-9
    if after.sum() < 2:
        return None
    window, n, share = drift["window"], drift["windows"], drift["max_drift"]
    means = window_means(t[after], np.asarray(gains["values"], dtype=float)[after], window)
    if len(means) <= n:  # too short a record for n moves
        return None
    moves = np.diff(means, axis=0)  # (windows - 1, states, legs)
    large = np.abs(moves) > share * np.abs(means).max(axis=(0, 2))[None, :, None]
    for k in range(n, len(moves) + 1):
        run = moves[k - n:k]
        steady = large[k - n:k].all(axis=0) \
            & (np.sign(run[1:]) == np.sign(run[:-1])).all(axis=0) \
            & (np.abs(run[1:]) >= drift["keep"] * np.abs(run[:-1])).all(axis=0)
        if steady.any():
            state, leg = np.argwhere(steady)[0]
            begin = t[after][0] + window * (k - n)
            name = gains["names"][state]
            return begin + window * n, (
                f"{name} drifts on leg {leg + 1}: its mean over {window:g} s moves the same "
                f"way in each of {n} windows by more than {share:.0%} of its size without "
                f"slowing, {means[k - n, state, leg]:.4g} -> {means[k, state, leg]:.4g}, "
                f"t = {_span(begin, window * (n + 1))}")
    return None


def _span(begin: float, window: float) -> str:
    return f"{begin:.4g}-{begin + window:.4g} s"
