"""Why a run stopped (dascs_repro.run.diagnosis): an unstable loop, a runaway gain and a
calm numerical failure told apart on records with known answers."""
import numpy as np
import pytest

from dascs_repro.run.diagnosis import CUTOFF_HZ, GROWTH_FACTOR, diagnose

TS = 1e-3
NAMES = ("f", "k0", "k1", "a", "b", "c")


def _record(seconds=3.0, hf_growth_per_s=0.0, gain_growth_per_s=0.0, frequency=150.0, seed=0):
    """Forces: a 1 Hz motion term (200 N), a small noise and a 150 Hz oscillation whose
    amplitude grows exp(rate t); gains: k1 grows as exp(rate t) from 400 N s/m."""
    t = np.arange(int(round(seconds / TS))) * TS
    rng = np.random.default_rng(seed)
    force = 200.0 * np.sin(2 * np.pi * t)[:, None] + rng.normal(0.0, 1.0, (len(t), 6))
    force += 5.0 * np.exp(hf_growth_per_s * t)[:, None] * np.sin(
        2 * np.pi * frequency * t[:, None] + np.arange(6))
    gains = np.ones((len(t), 6, 6)) * np.array([0.0, 1e4, 400.0, 0.0, 0.0, 0.0])[:, None]
    gains[:, 2] = 400.0 * np.exp(gain_growth_per_s * t)[:, None]
    return force, gains


def test_a_growing_oscillation_is_the_loop_going_unstable_with_its_frequency_and_growth():
    force, gains = _record(hf_growth_per_s=3.0)  # x20 per second
    why = diagnose(force, gains, TS, NAMES)
    assert why.startswith("control loop unstable: forces oscillate at 150 Hz")
    growth = float(why.rsplit("(x", 1)[1].rstrip(")"))
    assert growth == pytest.approx(np.exp(3.0 * 0.9), rel=0.25)  # first vs last tenth


def test_a_gain_growing_while_the_forces_stay_calm_ran_away():
    force, gains = _record(gain_growth_per_s=1.5)  # x4.5 per second
    why = diagnose(force, gains, TS, NAMES)
    assert why.startswith("adaptive gain k1 ran away: mean |k1| over the legs")
    assert GROWTH_FACTOR <= float(why.split("(x")[1].split(")")[0]) < 5


def test_steady_forces_and_gains_are_a_numerical_failure_with_the_loop_calm():
    force, gains = _record(hf_growth_per_s=0.1, gain_growth_per_s=0.1)
    why = diagnose(force, gains, TS, NAMES)
    assert why.startswith("numerical failure with the loop calm: forces oscillate at 150 Hz")
    assert why.endswith("gains steady")
    assert f"RMS above {CUTOFF_HZ:g} Hz" in why


def test_a_growing_servo_band_oscillation_is_named_at_its_own_frequency():
    """A 10 Hz force growing 20-fold: the loop unstable in the servo band, not the sampled
    instability (its leak through the 50 Hz filter is not read as a 50 Hz oscillation)."""
    force, gains = _record(hf_growth_per_s=3.0, frequency=10.0)
    why = diagnose(force, gains, TS, NAMES)
    assert why.startswith("control loop unstable in the servo band: forces oscillate at 10 Hz")


def test_the_motion_alone_is_not_an_oscillation():
    """The 1 Hz motion growing 20-fold lies below both bands: not an oscillation."""
    force, gains = _record(hf_growth_per_s=3.0, frequency=1.0)
    assert diagnose(force, gains, TS, NAMES).startswith("numerical failure with the loop calm")


def test_a_stop_in_the_first_instants_is_too_short_to_judge_and_a_short_one_uses_what_it_has():
    force, gains = _record(seconds=0.03)
    assert diagnose(force, gains, TS, NAMES).startswith("too little record")
    force, gains = _record(seconds=0.3, hf_growth_per_s=20.0)
    assert diagnose(force, gains, TS, NAMES).startswith("control loop unstable")
    assert "over the last 0.29 s" in diagnose(force, gains, TS, NAMES)


def test_a_controller_without_adaptive_gains_is_judged_on_its_forces():
    force, _ = _record(hf_growth_per_s=0.0)
    fixed = np.ones((len(force), 3, 6))
    assert diagnose(force, fixed, TS, ("kp", "ki", "kd")).endswith("gains steady")


def test_a_gain_adapting_from_zero_and_slowing_down_did_not_run_away():
    """c rising as 1 - exp(-t / 0.7 s) from zero (x2.7 over the last second of a 1.5 s
    record, but slowing): the forces are steady, so the loop was calm."""
    force, gains = _record(seconds=1.5)
    t = np.arange(len(force)) * TS
    gains[:, 5] = 20.0 * (1 - np.exp(-t / 0.7))[:, None]
    assert diagnose(force, gains, TS, NAMES).startswith("numerical failure with the loop calm")


def test_a_short_stop_at_a_long_sample_period_is_still_judged():
    """At 5 ms sampling a stop just after MIN_RECORD leaves a tenth of one sample: the
    frequency is read from more (a calibration point at 5 ms failed this way in the
    cluster test's search)."""
    ts = 5e-3
    t = np.arange(16) * ts
    force = 200.0 * np.sin(2 * np.pi * t)[:, None] + 5.0 * np.exp(30.0 * t)[:, None] * \
        np.sin(2 * np.pi * 90.0 * t[:, None] + np.arange(6))
    why = diagnose(force, None, ts, ())
    assert not why.startswith("too little record") and "Hz" in why
