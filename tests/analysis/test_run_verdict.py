"""The whole-run verdict (dascs_repro.analysis.run_verdict) on synthetic series
(tests/synthetic_series.py) with the config's ``margins.judge``: a calm run and a
landing's jump hold; a growing oscillation, a blow-up later rescued, a steady limit cycle,
non-finite values and a drifting PID integrator fail, each named with its window."""
import copy

import numpy as np
import pytest

from dascs_repro.analysis.run_verdict import early_failure, run_failure
from synthetic_series import make_series, uniform_time

#: Sample period (s): the controller's; the 50 Hz cut-off lies below its 500 Hz Nyquist.
DT = 1e-3
DURATION = 10.0
CUTOFF_HZ = 50.0
#: The sampled loop's oscillation of these plants (issue 23: 100-170 Hz).
OSCILLATION_HZ = 150.0
T = uniform_time(DURATION, DT)


@pytest.fixture
def judge(config):
    return copy.deepcopy(config["margins"]["judge"])


def _series(qe=0.0, force_oscillation=0.0):
    """Every leg with error ``qe`` (m) and a force of 300 N plus ``force_oscillation``."""
    series = make_series(T, {f"qe{i}": qe for i in range(1, 7)})
    for i in range(1, 7):
        series[f"force{i}"] = 300.0 + 10.0 * np.sin(2 * np.pi * T) + force_oscillation
    return series


def _calm_error():
    """The circle's tracking error of a loop that holds: 0.05 mm at 1 Hz."""
    return 5e-5 * np.sin(2 * np.pi * T)


def _gain_record(duration=DURATION, **states):
    """A gain record every 0.1 s over ``duration`` s (as the runner writes it): kp, ki, kd
    fixed, and each state of ``states`` (name -> function of t, the same on every leg)."""
    t = np.arange(0.0, duration, 0.1)
    rows = [np.full_like(t, 1e6), np.full_like(t, 1e5), np.full_like(t, 3.5e3),
            *(f(t) for f in states.values())]
    values = np.repeat(np.stack(rows, axis=1)[:, :, None], 6, axis=2)
    return {"names": ["kp", "ki", "kd", *states], "t": t.tolist(), "values": values.tolist()}


def test_a_calm_run_holds(judge):
    assert run_failure(_series(_calm_error()), _gain_record(), judge, CUTOFF_HZ) == ""


def test_a_landing_jump_that_decays_holds(judge):
    """0.8 mm at the landing (3 s), decaying in 0.3 s: one rise, not growth."""
    landing = np.where(T >= 3.0, 8e-4 * np.exp(-(T - 3.0) / 0.3), 0.0)
    assert run_failure(_series(_calm_error() + landing), None, judge, CUTOFF_HZ) == ""


def test_a_growing_oscillation_fails_by_growth_before_any_bound(judge):
    """0.02 mm at 150 Hz growing x e^(0.45 t) (x1.25 a window): 1.8 mm at 10 s, under
    the 5 mm bound; above a tenth of it (the growth's floor) from 7.2 s."""
    qe = 2e-5 * np.exp(0.45 * T) * np.sin(2 * np.pi * OSCILLATION_HZ * T)
    failure = run_failure(_series(_calm_error() + qe), None, judge, CUTOFF_HZ)
    assert failure.startswith("max |q_e| grows in each of 4 windows"), failure
    assert np.abs(qe).max() * 1e3 < judge["max_error_mm"]


def test_a_blow_up_rescued_later_fails_at_its_window(judge):
    """The issue's PID_FF 4: 70 mm from 1 to 3 s, calm again from the landing."""
    burst = np.where((T >= 1.0) & (T < 3.0), 0.07, 0.0) * np.sin(2 * np.pi * OSCILLATION_HZ * T)
    failure = run_failure(_series(_calm_error() + burst), None, judge, CUTOFF_HZ)
    assert failure.startswith("max |q_e| 70 mm above the 5 mm bound in the window at "
                              "t = 0.6-1.1 s"), failure


def test_a_steady_limit_cycle_fails_by_its_high_frequency_force(judge):
    """0.5 mm at 150 Hz, steady, with 2 kN RMS of force at it: under the error bound and
    not growing, but above the force bound from the first window."""
    qe = 5e-4 * np.sin(2 * np.pi * OSCILLATION_HZ * T)
    force = 2000.0 * np.sqrt(2) * np.sin(2 * np.pi * OSCILLATION_HZ * T)
    failure = run_failure(_series(_calm_error() + qe, force), None, judge, CUTOFF_HZ)
    assert failure.startswith("the forces' RMS above 50 Hz 2e+03 N above the 500 N bound "
                              "in the window at t = 0.1-0.6 s"), failure
    # the same cycle's error alone is caught by neither bound nor growth: it is the force
    # bound that catches a cycle below the error bound
    assert run_failure(_series(_calm_error() + qe), None, judge, CUTOFF_HZ) == ""


def test_non_finite_values_fail_even_in_the_start_transient(judge):
    series = _series(_calm_error())
    series.loc[50, "force3"] = np.nan
    assert run_failure(series, None, judge, CUTOFF_HZ) == "forces not finite from t = 0.05 s"


#: A gain record long enough for the drift rule: three moves of 5 s windows need 20 s.
DRIFT_RECORD = 30.0


def test_a_drifting_pid_integrator_fails_and_a_converging_one_holds(judge):
    series = _series(_calm_error())
    ramp = _gain_record(DRIFT_RECORD, int_qe=lambda t: 1e-4 * (1.0 + 0.1 * t))
    failure = run_failure(series, ramp, judge, CUTOFF_HZ)
    assert failure.startswith("int_qe drifts on leg 1: its mean over 5 s moves the same way "
                              "in each of 3 windows"), failure
    assert failure.endswith("t = 0.1-20.1 s"), failure
    # the integrator taking up the payload's weight (time constant 3 s) moves less and less
    settling = _gain_record(DRIFT_RECORD, int_qe=lambda t: 1e-4 * (2.0 - np.exp(-t / 3.0)))
    assert run_failure(series, settling, judge, CUTOFF_HZ) == ""
    # the same ramp on a 10 s record has one move only: not judged
    assert run_failure(series, _gain_record(int_qe=lambda t: 1e-4 * (1.0 + 0.1 * t)), judge,
                       CUTOFF_HZ) == ""


def test_adaptive_gains_converging_hold_and_one_drifting_fails(judge):
    """k0 rising 1e5 -> 1.8e5 N/m with a 2 s time constant (DASCS as configured, 30 s on
    `paper`, measured) holds; k1 rising at a steady 1 % of its value a second (the drift
    under noise without leakage, issue 23) fails."""
    series = _series(_calm_error())
    k0 = _gain_record(DRIFT_RECORD, k0=lambda t: 1.8e5 - 8e4 * np.exp(-t / 2.0))
    assert run_failure(series, k0, judge, CUTOFF_HZ) == ""
    k1 = _gain_record(DRIFT_RECORD, k0=lambda t: 1.8e5 - 8e4 * np.exp(-t / 2.0),
                      k1=lambda t: 400.0 * (1.0 + 0.01 * t))
    assert run_failure(series, k1, judge, CUTOFF_HZ).startswith("k1 drifts on leg 1")


def test_a_record_too_short_for_the_drift_windows_is_not_judged_on_drift(judge):
    """1 s of a ramping integrator: no whole 5 s window, no drift verdict."""
    short = {"names": ["int_qe"], "t": [0.0, 0.5], "values": [[[0.0] * 6], [[1.0] * 6]]}
    assert run_failure(_series(_calm_error()), short, judge, CUTOFF_HZ) == ""


def test_a_run_shorter_than_a_window_is_judged_as_one(judge):
    """0.4 s (the tiny comparison's runs): 0.3 s after the transient, one window."""
    short = _series(_calm_error())[T < 0.4].reset_index(drop=True)
    assert run_failure(short, None, judge, CUTOFF_HZ) == ""
    short["qe2"] = 0.01
    assert run_failure(short, None, judge, CUTOFF_HZ).startswith(
        "max |q_e| 10 mm above the 5 mm bound in the window at t = 0.1-0.4 s")


def _columns(series, upto: float):
    """The t, q_e and force columns of ``series`` before ``upto`` s (a run so far)."""
    part = series[series["t"] < upto - 1e-9]
    return (part["t"].to_numpy(), part[[f"qe{i}" for i in range(1, 7)]].to_numpy(),
            part[[f"force{i}" for i in range(1, 7)]].to_numpy())


@pytest.mark.parametrize("kind", ["bound", "growth", "force"])
def test_a_failure_is_settled_early_once_its_window_ends_before_the_guard(judge, kind):
    """early_failure on a run so far (up to 4 s, 6 s, 8 s, the guard 1 s): nothing before
    the failing window ends before the guard, then the whole run's verdict, named by the
    same window (its 'largest' is the run's so far)."""
    if kind == "bound":  # 7 mm from 3.3 s
        qe, oscillation = np.where(T >= 3.3, 7e-3, 0.0) + _calm_error(), 0.0
    elif kind == "growth":
        qe, oscillation = _calm_error() + 2e-5 * np.exp(0.45 * T) * np.sin(
            2 * np.pi * OSCILLATION_HZ * T), 0.0
    else:  # a limit cycle of forces from 3.3 s
        qe = _calm_error()
        oscillation = np.where(T >= 3.3, 2e3, 0.0) * np.sin(2 * np.pi * OSCILLATION_HZ * T)
    series = _series(qe, oscillation)
    whole = run_failure(series, None, judge, CUTOFF_HZ)
    assert whole
    settled = {}
    for upto in (4.0, 6.0, 8.0, DURATION):
        early = early_failure(*_columns(series, upto), judge, CUTOFF_HZ, upto - 1.0)
        settled[upto] = early
        if early:
            assert early.split(" (largest")[0] == whole.split(" (largest")[0], (early, whole)
    first = next(upto for upto, early in settled.items() if early)
    assert first == {"bound": 6.0, "growth": 10.0, "force": 6.0}[kind], settled


def test_a_run_that_holds_is_never_settled_early(judge):
    series = _series(_calm_error())
    for upto in (2.0, 5.0, DURATION):
        assert early_failure(*_columns(series, upto), judge, CUTOFF_HZ, upto - 1.0) == ""
