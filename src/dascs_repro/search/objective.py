"""The robustness set of the gain tuning (config ``tuning``): one scenario under the
conditions a real servo loop meets (a start at rest, a longer sample period, sensor
noise, an actuator lag, minutes rather than seconds), and the robust objective J over it.

J is the worst, over the set, of the mean over the six legs of RMS(q_e) in mm. A member
fails, and makes J infinite, when its run fails (solver failure, non-finite state) or
grows (:func:`growth_failure`, config ``tuning.growth_check``): over its last two windows,
max |q_e|, the control effort's high-frequency part, or the feedback gains' drift.
:func:`judged_run` is that run and its growth check, shared by every search (tuning,
calibration, margin checks).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from dascs_repro.config.overrides import variant_scenario
from dascs_repro.config.resolve import run_config
from dascs_repro.errors import SimulationError
from dascs_repro.run.closed_loop import Watch, run_closed_loop
from dascs_repro.run.effort import high_frequency, window_means, window_rms, windows

__all__ = ["GAIN_DRIFT_WINDOWS", "JudgedRun", "MemberResult", "member_scenarios",
           "mean_leg_rms_mm", "tracking_errors_mm", "effort_n", "window_maxima_mm",
           "effort_windows_n", "gain_windows",
           "growth_failure", "judged_run", "run_member", "evaluate"]

_QE = [f"qe{i}" for i in range(1, 7)]
_FORCE = [f"force{i}" for i in range(1, 7)]
#: Runs of fewer whole growth windows are not judged on their gains' drift: they are
#: still adapting from the start (a 10 s run's k0 rises 6 % in its second 5 s window).
GAIN_DRIFT_WINDOWS = 4


@dataclass
class MemberResult:
    """One member's run: ``rms_mm`` (mean leg RMS(q_e)), or why it failed."""

    name: str
    rms_mm: float
    failure: str = ""
    window_max_mm: list = field(default_factory=list)  # max |q_e| per growth window

    @property
    def ok(self) -> bool:
        return not self.failure


def member_scenarios(config: dict) -> dict[str, dict]:
    """Each robustness member as a scenario: ``tuning.scenario`` with its overrides."""
    tuning = config["tuning"]
    base = config["scenarios"][tuning["scenario"]]
    return {name: variant_scenario(base, overrides, f"tuning.robustness.{name}")
            for name, overrides in tuning["robustness"].items()}


def mean_leg_rms_mm(series) -> float:
    """Mean over the six legs of RMS(q_e), mm (the objective of one run)."""
    qe = series[_QE].to_numpy() * 1000.0
    return float(np.mean(np.sqrt(np.mean(qe**2, axis=0))))


def tracking_errors_mm(series, since: float | None = None) -> tuple[float, float] | None:
    """ATE (mean over the legs of mean |q_e|) and MTE (max over the legs of max |q_e|), mm,
    as the comparison and the verdicts measure a run; from t >= ``since`` if given (None if
    no sample is that late)."""
    qe = np.abs(series[_QE].to_numpy()) * 1000.0
    if since is not None:
        qe = qe[series["t"].to_numpy() >= since]
        if not len(qe):
            return None
    return float(qe.mean(axis=0).mean()), float(qe.max())


def effort_n(series, cutoff_hz: float) -> float:
    """The largest leg's RMS of the force above ``cutoff_hz`` over the run, N (issue 23's
    effort of a nominal run)."""
    t = series["t"].to_numpy()
    force = series[_FORCE].to_numpy()
    return float(np.sqrt(np.mean(high_frequency(force, t[1] - t[0], cutoff_hz) ** 2,
                                 axis=0)).max())


def window_maxima_mm(series, window: float) -> list[float]:
    """max |q_e| over all legs in consecutive windows [k w, (k+1) w), mm (whole windows only)."""
    t = series["t"].to_numpy()
    qe = np.abs(series[_QE].to_numpy()).max(axis=1) * 1000.0
    index, whole = windows(t, window)
    return [float(qe[index == k].max()) for k in range(whole)]


def effort_windows_n(series, window: float, cutoff_hz: float) -> np.ndarray:
    """The largest over the legs of the forces' RMS above ``cutoff_hz`` per window, N."""
    t = series["t"].to_numpy()
    force = series[_FORCE].to_numpy()
    return window_rms(t, high_frequency(force, t[1] - t[0], cutoff_hz), window).max(axis=1)


def gain_windows(meta: dict, window: float, names) -> dict[str, np.ndarray]:
    """Each named gain's mean over the legs and over each window (from the run's gain
    record, ``meta["gains"]``); gains the controller does not have are left out."""
    record = meta.get("gains") or {}
    if not record.get("t") or len(record["t"]) < 2:
        return {}
    values = np.asarray(record["values"], dtype=float)
    t = np.asarray(record["t"], dtype=float)
    means = window_means(t, values.mean(axis=2), window)
    return {name: means[:, record["names"].index(name)] for name in names
            if name in record["names"]}


def growth_failure(series, meta: dict, growth: dict, cutoff_hz: float,
                   noisy: bool = False) -> str:
    """Why the run counts as growing (empty if it does not), by its last two windows of
    ``growth["window"]`` s:

    * max |q_e| grew by more than ``max_growth`` (``max_growth_under_noise`` for a run
      with sensor noise, whose window maxima are extremes of the noise);
    * the control effort's part above ``cutoff_hz`` (config ``metrics.effort_cutoff_hz``;
      largest leg RMS) grew by more than ``max_effort_growth``, unless it stays below
      ``effort_floor`` N (a loop with no high-frequency effort at all);
    * in a run of at least :data:`GAIN_DRIFT_WINDOWS` windows, the mean of a gain of
      ``drift_gains`` moved by more than ``max_gain_drift`` of its value (a shorter run is
      still adapting from its start).
    """
    window = growth["window"]
    maxima = window_maxima_mm(series, window)
    if len(maxima) < 2:
        return ""
    limit = growth["max_growth_under_noise"] if noisy else growth["max_growth"]
    if maxima[-1] > (1.0 + limit) * maxima[-2]:
        return (f"max |q_e| grows from {maxima[-2]:.4g} mm to {maxima[-1]:.4g} mm between the "
                f"last two {window:g} s windows (more than {limit:.0%})")
    effort = effort_windows_n(series, window, cutoff_hz)
    if effort[-1] > growth["effort_floor"] and \
            effort[-1] > (1.0 + growth["max_effort_growth"]) * effort[-2]:
        return (f"the forces' RMS above {cutoff_hz:g} Hz grows from "
                f"{effort[-2]:.3g} N to {effort[-1]:.3g} N between the last two {window:g} s "
                f"windows (more than {growth['max_effort_growth']:.0%})")
    if len(maxima) >= GAIN_DRIFT_WINDOWS:
        for name, means in gain_windows(meta, window, growth["drift_gains"]).items():
            drift = abs(means[-1] - means[-2])
            if drift > growth["max_gain_drift"] * abs(means[-1]):
                return (f"gain {name} drifts: its mean moves from {means[-2]:.4g} to "
                        f"{means[-1]:.4g} between the last two {window:g} s windows (more "
                        f"than {growth['max_gain_drift']:.0%})")
    return ""


@dataclass
class JudgedRun:
    """A run and its verdict: ``failure`` is the simulation's error or the growth
    check's text, empty for a run that completed without growing; ``series`` and
    ``meta`` are None when the simulation failed."""

    series: pd.DataFrame | None
    meta: dict | None
    failure: str
    window_max_mm: list = field(default_factory=list)  # max |q_e| per window, mm

    @property
    def ok(self) -> bool:
        return not self.failure


def judged_run(rc: dict, window: float, growth: dict | None = None,
               cutoff_hz: float | None = None, watch: Watch | None = None) -> JudgedRun:
    """Simulate a resolved run config (checked by ``watch`` while it runs, if given) and
    judge it: failed, grown (with a ``growth`` check, config ``tuning.growth_check``, and
    the effort's ``cutoff_hz``: :func:`growth_failure`) or ok; max |q_e| is reported per
    ``window`` s."""
    try:
        series, meta = run_closed_loop(rc, watch)
    except SimulationError as err:
        return JudgedRun(None, None, str(err))
    grown = "" if growth is None else growth_failure(series, meta, growth, cutoff_hz, _noisy(rc))
    return JudgedRun(series, meta, grown, window_maxima_mm(series, window))


def _noisy(rc: dict) -> bool:
    noise = rc.get("sensor_noise") or {}
    return bool(noise.get("position_std") or noise.get("velocity_std"))


def run_member(config: dict, name: str, scenario: dict, controller: str) -> MemberResult:
    """Simulate one member under ``controller`` and judge it."""
    growth = config["tuning"]["growth_check"]
    label = f"{config['tuning']['scenario']}-{name}"
    run = judged_run(run_config({**config, "scenarios": {label: scenario}}, label, controller),
                     growth["window"], growth, config["metrics"]["effort_cutoff_hz"])
    if run.series is None:
        return MemberResult(name, math.inf, run.failure)
    return MemberResult(name, mean_leg_rms_mm(run.series), run.failure, run.window_max_mm)


def evaluate(config: dict, controller: str, stop_above: float = math.inf
             ) -> tuple[float, list[MemberResult]]:
    """J of ``controller`` with the gains of ``config``, and each member's result.

    Members run in config order. The evaluation stops at the first member that fails
    (J = inf) or whose value reaches ``stop_above`` (then J >= stop_above is all that is
    known, and J is returned as that member's value): a search uses this to skip the rest
    of a candidate that cannot beat its incumbent.
    """
    results = []
    for name, scenario in member_scenarios(config).items():
        result = run_member(config, name, scenario, controller)
        results.append(result)
        if not result.ok:
            return math.inf, results
        if result.rms_mm >= stop_above:
            return result.rms_mm, results
    return max(r.rms_mm for r in results), results
