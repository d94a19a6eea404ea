"""The first-order actuator lag (dascs_repro.model.actuators): tau F' = F_cmd - F solved
exactly over each step for a held command."""
import math

import numpy as np

from dascs_repro.model.actuators import ActuatorLag


def test_ideal_actuators_apply_the_command():
    for tau in (None, 0.0):
        lag = ActuatorLag(tau, 1e-3)
        assert lag.ideal
        np.testing.assert_array_equal(lag.apply(np.arange(6.0)), np.arange(6.0))
        np.testing.assert_array_equal(lag.apply(np.ones(6)), np.ones(6))


def test_a_step_of_the_command_is_the_exact_exponential_response():
    """Started at 0 N, the command steps to 100 N: F(t) = 100 (1 - exp(-t / tau)) at every
    step, to rounding (the update is exact for a command held over the step)."""
    tau, h = 2e-3, 1e-4
    lag = ActuatorLag(tau, h)
    lag.apply(np.zeros(6))  # the lag starts at its first command
    applied = np.array([lag.apply(np.full(6, 100.0))[0] for _ in range(100)])
    t = h * np.arange(1, 101)
    np.testing.assert_allclose(applied, 100.0 * (1.0 - np.exp(-t / tau)), rtol=1e-12)
    assert math.isclose(lag.keep, math.exp(-h / tau))


def test_the_first_command_is_applied_at_once():
    lag = ActuatorLag(5e-3, 1e-3)
    np.testing.assert_array_equal(lag.apply(np.full(6, 42.0)), np.full(6, 42.0))


def test_a_gain_error_scales_the_applied_force_after_the_lag():
    tau, h, gain = 2e-3, 1e-4, 1.25
    exact, off = ActuatorLag(tau, h), ActuatorLag(tau, h, gain)
    for command in (np.zeros(6), np.full(6, 100.0), np.arange(6.0), np.arange(6.0)):
        np.testing.assert_allclose(off.apply(command), gain * exact.apply(command), rtol=1e-15)
    ideal = ActuatorLag(None, h, 0.5)
    assert ideal.ideal   # a gain alone needs no update between samples
    np.testing.assert_array_equal(ideal.apply(np.full(6, 8.0)), np.full(6, 4.0))
