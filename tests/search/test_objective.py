"""The robustness set and its objective (dascs_repro.search.objective, config `tuning`)."""
import math

import numpy as np
import pandas as pd
import pytest

from dascs_repro.search import objective
from dascs_repro.search.objective import (MemberResult, evaluate, growth_failure, mean_leg_rms_mm,
                                          member_scenarios, window_maxima_mm)


GROWTH = {"window": 5.0, "max_growth": 0.10, "max_growth_under_noise": 0.25,
          "max_effort_growth": 0.25, "effort_floor": 1.0, "drift_gains": ["k0", "k1"],
          "max_gain_drift": 0.02}
CUTOFF = 50.0


def _series(amplitude, duration=20.0, dt=1e-3, chatter=lambda t: 0.0 * t):
    """q_e = amplitude(t) sin(2 pi t) on every leg, m; forces a 1 Hz motion (300 N) plus a
    150 Hz oscillation of amplitude chatter(t), N."""
    t = np.arange(int(round(duration / dt))) * dt
    qe = amplitude(t) * np.sin(2 * np.pi * t)
    force = 300.0 * np.sin(2 * np.pi * t) + chatter(t) * np.sin(2 * np.pi * 150.0 * t)
    return pd.DataFrame({"t": t, **{f"qe{i}": qe for i in range(1, 7)},
                         **{f"force{i}": force for i in range(1, 7)}})


def _meta(duration=20.0, k1=lambda t: 400.0 + 0.0 * t):
    """A gain record every 0.1 s: k0 steady at 1e5 N/m, k1(t)."""
    t = np.arange(int(round(duration / 0.1))) * 0.1
    values = np.zeros((len(t), 6, 6))
    values[:, 1], values[:, 2] = 1e5, k1(t)[:, None]
    return {"gains": {"names": ["f", "k0", "k1", "a", "b", "c"], "t": t.tolist(),
                      "values": values.tolist()}}


def test_objective_is_mean_leg_rms_in_mm():
    t = np.linspace(0, 1, 1001)
    frame = pd.DataFrame({f"qe{i}": np.full_like(t, i * 1e-3) for i in range(1, 7)})
    assert np.isclose(mean_leg_rms_mm(frame), np.mean(np.arange(1, 7)))


def test_window_maxima_of_a_known_envelope():
    series = _series(lambda t: 1e-3 * (1 + np.floor(t / 5.0)))  # 1, 2, 3, 4 mm per window
    np.testing.assert_allclose(window_maxima_mm(series, 5.0), [1, 2, 3, 4], rtol=1e-6)


@pytest.mark.parametrize("growth, fails", [(1.05, False), (1.15, True), (0.5, False)])
def test_growth_check_judges_the_last_two_windows(growth, fails):
    # A decaying start, then a last window `growth` times the one before it.
    series = _series(lambda t: 1e-3 * np.where(t < 5, 3.0, np.where(t < 15, 1.0, growth)))
    text = growth_failure(series, _meta(), GROWTH, CUTOFF)
    assert bool(text) == fails
    if fails:
        assert "grows from 1 mm to 1.15 mm" in text and "more than 10%" in text
    assert not growth_failure(series, _meta(), GROWTH, CUTOFF, noisy=True)  # 25 % under noise


def test_growth_check_needs_two_windows():
    assert growth_failure(_series(lambda t: 1e-3 * (1 + t), duration=8.0), _meta(8.0),
                          GROWTH, CUTOFF) == ""


@pytest.mark.parametrize("last, fails", [(13.0, True), (11.0, False), (0.9, False)])
def test_growth_check_judges_the_high_frequency_effort(last, fails):
    """The 150 Hz part of the forces: 10 N RMS-amplitude, then `last` in the last window
    (+30 % fails, +10 % passes; below the 1 N floor it is not judged)."""
    before = 10.0 if last >= 1 else 0.2
    series = _series(lambda t: 1e-3 + 0 * t,
                     chatter=lambda t: np.where(t < 15, before, last) * np.sqrt(2))
    text = growth_failure(series, _meta(), GROWTH, CUTOFF)
    assert bool(text) == fails
    if fails:
        assert "RMS above 50 Hz grows from 10 N to 13 N" in text


def test_growth_check_judges_the_drift_of_k0_and_k1_in_a_long_run():
    """k1 rising 3 % per 5 s window fails a run of four windows, not one of two (still
    adapting from its start); a settled k1 passes."""
    rising = lambda t: 400.0 * 1.03 ** (t / 5.0)  # noqa: E731
    long = _series(lambda t: 1e-3 + 0 * t)
    assert "gain k1 drifts" in growth_failure(long, _meta(k1=rising), GROWTH, CUTOFF)
    assert not growth_failure(long, _meta(), GROWTH, CUTOFF)
    short = _series(lambda t: 1e-3 + 0 * t, duration=10.0)
    assert not growth_failure(short, _meta(10.0, k1=rising), GROWTH, CUTOFF)


def test_members_are_the_tuning_scenario_with_their_overrides(config):
    members = member_scenarios(config)
    base = config["scenarios"][config["tuning"]["scenario"]]
    assert list(members) == list(config["tuning"]["robustness"])
    for name, overrides in config["tuning"]["robustness"].items():
        for key, value in overrides.items():  # a config key goes to the scenario's overrides
            on = members[name]["overrides"] if key.startswith("plant.") else members[name]
            assert on[key] == value
        untouched = {k: v for k, v in base.items() if k not in overrides}
        untouched.pop("compare_with_paper")  # a variant is not the paper's experiment
        assert {k: members[name][k] for k in untouched} == untouched
        assert members[name]["compare_with_paper"] is False
    assert members["nominal"] == {**base, "compare_with_paper": False}
    assert "overrides" not in base


def test_evaluate_takes_the_worst_member_and_stops_early(config, monkeypatch):
    values = {"nominal": 0.2, "rest_start": 0.5, "rest_start_double_sample_period": 0.3,
              "noise_double_sample_period": 0.1, "actuator_lag": 0.4}
    ran = []

    def fake_member(cfg, name, scenario, controller):
        ran.append(name)
        return MemberResult(name, values[name], "" if values[name] < 1 else "diverged")

    monkeypatch.setattr(objective, "run_member", fake_member)
    assert evaluate(config, "SMRAC")[0] == 0.5 and len(ran) == len(values)
    ran.clear()
    j, results = evaluate(config, "SMRAC", stop_above=0.45)  # rest_start already loses
    assert j == 0.5 and ran == ["nominal", "rest_start"]
    ran.clear()
    values["nominal"] = 2.0  # a failed member ends the evaluation with J = inf
    j, results = evaluate(config, "SMRAC")
    assert math.isinf(j) and ran == ["nominal"] and results[0].failure == "diverged"
