"""What reaches the legs (dascs_repro.model.actuators): the first-order lag tau F' = F_cmd
- F solved exactly over each step for a held command, the transport delay (a delay line of
whole steps plus the delayed hold's mean over the step in which it switches), their order
(delay, lag, gain), the config check of ``plant.actuator_delay``, and the delay in the
closed loop."""
import copy
import math
import re

import numpy as np
import pandas as pd
import pytest

from dascs_repro.config.resolve import run_config
from dascs_repro.config.validation import validate_config
from dascs_repro.errors import ConfigError
from dascs_repro.model.actuators import ActuatorLag, TransportDelay
from dascs_repro.model.plant import StewartPlant
from dascs_repro.run.closed_loop import run_closed_loop

#: Ten distinct commands, one a step: command n is n + (1, ..., 6) / 10, N.
COMMANDS = [n + np.arange(1, 7) / 10 for n in range(10)]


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


def test_over_a_step_the_lag_can_apply_its_exact_mean():
    """``mean_over_step`` (the restarted solver's): the force over each step is the mean of
    the continuous response 100 (1 - exp(-t / tau)) over the step (the exact impulse,
    here against the closed-form integral), while the lag's state follows the same
    exponential as without it, and the gain scales the mean."""
    tau, h, gain = 2e-3, 1e-4, 1.25
    lag, end = ActuatorLag(tau, h, gain, mean_over_step=True), ActuatorLag(tau, h)
    lag.apply(np.zeros(6))
    end.apply(np.zeros(6))
    t0 = h * np.arange(100)
    mean = 100.0 * (1.0 - tau * (np.exp(-t0 / tau) - np.exp(-(t0 + h) / tau)) / h)
    for k in range(100):
        np.testing.assert_allclose(lag.apply(np.full(6, 100.0)), gain * mean[k], rtol=1e-12)
        end.apply(np.full(6, 100.0))
        np.testing.assert_array_equal(lag.force, end.force)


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


def _delayed(delay, step, commands=COMMANDS):
    line = TransportDelay(delay, step)
    return np.array([line.apply(c) for c in commands])


@pytest.mark.parametrize("delay, step, whole", [(0.5, 0.5, 1), (2.0, 0.5, 4),
                                                (0.0003, 0.0001, 3), (0.002, 0.001, 2)])
def test_a_delay_of_whole_steps_shifts_the_commands_exactly(delay, step, whole):
    """0.0003 / 0.0001 is 2.9999999999999996 in floating point: three whole steps."""
    applied = _delayed(delay, step)
    np.testing.assert_array_equal(applied[whole:], COMMANDS[:-whole])
    np.testing.assert_array_equal(applied[:whole], [COMMANDS[0]] * whole)  # the first, held


@pytest.mark.parametrize("delay, whole, fraction", [(0.125, 0, 0.25), (1.625, 3, 0.25),
                                                    (0.75, 1, 0.5)])
def test_a_fractional_delay_gives_the_delayed_hold_s_mean_over_the_step(delay, whole, fraction):
    """h = 0.5 s, d / h = whole + fraction (exact in binary): step n gets
    (1 - f) u_(n-m) + f u_(n-m-1), the first command before any has arrived."""
    applied = _delayed(delay, 0.5)
    held = [COMMANDS[0]] * (whole + 1) + COMMANDS
    for n in range(len(COMMANDS)):
        newer, older = held[n + 1], held[n]
        np.testing.assert_array_equal(applied[n], (1 - fraction) * newer + fraction * older)
    np.testing.assert_array_equal(applied[:whole + 1], [COMMANDS[0]] * (whole + 1))


def test_a_fractional_delay_mixes_only_the_step_where_the_delayed_command_switches():
    """Two solver steps per sample (the command held over two steps), d = 0.75 h: the step
    where the delayed command switches mixes the two samples' commands, 1/4 : 3/4 (its
    first three quarters still on the older command); the other step is the command
    itself, bit for bit."""
    held = [c for c in COMMANDS for _ in range(2)]
    applied = _delayed(0.75, 1.0, held)
    for k in range(1, len(COMMANDS)):
        np.testing.assert_array_equal(applied[2 * k], 0.25 * COMMANDS[k] + 0.75 * COMMANDS[k - 1])
        np.testing.assert_array_equal(applied[2 * k + 1], COMMANDS[k])


def test_no_delay_is_the_identity():
    for delay in (None, 0.0):
        actuators = ActuatorLag(None, 1e-3, delay=delay)
        assert actuators.ideal and actuators.delay is None
        for command in COMMANDS:
            np.testing.assert_array_equal(actuators.apply(command), command)


def test_delay_then_lag_then_gain():
    """The lag runs on the delayed command, the gain scales the lagged force."""
    tau, h, gain, delay = 2e-3, 1e-4, 1.25, 2.5e-4
    actuators = ActuatorLag(tau, h, gain, delay)
    assert not actuators.ideal
    lag, line = ActuatorLag(tau, h), TransportDelay(delay, h)
    for command in COMMANDS:
        np.testing.assert_array_equal(actuators.apply(command),
                                      gain * lag.apply(line.apply(command)))
    assert not ActuatorLag(None, h, delay=delay).ideal  # a delay alone updates every step


@pytest.mark.parametrize("value, message", [
    (-0.001, "config key `plant.actuator_delay` = -0.001: must be null or a finite number "
             ">= 0 (optional: transport delay"),
    (math.nan, "config key `plant.actuator_delay` = .nan: must be a finite number"),
    (math.inf, "config key `plant.actuator_delay` = .inf: must be a finite number")])
def test_a_negative_or_non_finite_delay_is_rejected_naming_the_key(config, value, message):
    bad = copy.deepcopy(config)
    bad["plant"]["actuator_delay"] = value
    with pytest.raises(ConfigError, match=re.escape(message)):
        validate_config(bad)


def _closed_loop(config, delay="absent"):
    """1 s of the paper scenario under DASCS on the default plant (h = T_s = 1 ms): the
    series and the forces the plant was given, one per solver step."""
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 1.0
    if delay != "absent":
        cfg["plant"]["actuator_delay"] = delay
    forces = []
    set_leg_forces = StewartPlant.set_leg_forces

    def recording(plant, value):
        forces.append(np.array(value, dtype=float))
        set_leg_forces(plant, value)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(StewartPlant, "set_leg_forces", recording)
        series, _ = run_closed_loop(run_config(cfg, "paper", "DASCS"))
    return series, np.array(forces)


@pytest.mark.exudyn
def test_the_closed_loop_gets_the_delayed_commands(config):
    """d = 0 is bit for bit the run without the key; d = T_s / 2 gives the legs the
    mean of this sample's command and the one before (the first one at t = 0), and a
    run that differs from the undelayed one. (DASCS as configured leaves its stroke at
    0.08 s with d = 2 T_s, measured.)"""
    assert config["solver"]["step"] == config["scenarios"]["paper"]["sample_period"] == 0.001
    series, applied = _closed_loop(config)
    zero, applied_zero = _closed_loop(config, 0.0)
    pd.testing.assert_frame_equal(zero, series, check_exact=True)
    np.testing.assert_array_equal(applied_zero, applied)

    half, applied_half = _closed_loop(config, 0.0005)
    command = half[[f"force{i}" for i in range(1, 7)]].to_numpy()
    np.testing.assert_array_equal(applied_half[1:], 0.5 * command[1:] + 0.5 * command[:-1])
    np.testing.assert_array_equal(applied_half[0], command[0])
    assert np.abs(half["qe1"] - series["qe1"]).max() > 1e-6  # m: the delay acts
