"""make_controller passes every config value on, and PID reports what it computed.

Mutation testing found these unguarded: with the default config (no leakage, rate scale
1, consistent reading) dropping any of them changes nothing, so each test sets a value
whose loss shows.
"""
import copy

import numpy as np
import pytest

from dascs_repro.controllers import make_controller

TS = 0.001
Q, Q_DOT = np.full(6, 0.55), np.zeros(6)
QD, QD_DOT, QD_DDOT = np.full(6, 0.551), np.full(6, 0.01), np.zeros(6)


def _forces(controller, steps=5):
    return np.array([controller.step(Q, Q_DOT, QD, QD_DOT, QD_DDOT).force for _ in range(steps)])


@pytest.fixture
def common(config):
    return copy.deepcopy(config["controllers"]["common"])


def test_rate_scale_defaults_to_one_and_scales(config, common):
    smrac = config["controllers"]["SMRAC"]
    reference = _forces(make_controller(smrac, common, TS))
    del common["adaptation_rate_scale"]
    np.testing.assert_array_equal(_forces(make_controller(smrac, common, TS)), reference)
    common["adaptation_rate_scale"] = 2.0
    assert not np.allclose(_forces(make_controller(smrac, common, TS)), reference)


def test_leakage_reaches_the_law(config, common):
    smrac = config["controllers"]["SMRAC"]
    reference = _forces(make_controller(smrac, common, TS))
    common["leakage"] = {g: 50.0 for g in common["leakage"]}
    assert not np.allclose(_forces(make_controller(smrac, common, TS)), reference)


def test_coupling_reading_reaches_dascs(config, common):
    literal = dict(config["controllers"]["DASCS"], coupling_reading="literal", beta=3.0)
    assert make_controller(literal, common, TS).reading == "literal"


def test_pid_step_reports_its_error_and_gains():
    pid = make_controller({"type": "pid", "kp": 2.0, "ki": 3.0, "kd": 5.0}, {}, TS)
    out = pid.step(Q, Q_DOT, QD, QD_DOT, QD_DDOT)
    np.testing.assert_array_equal(out.r, QD - Q)
    np.testing.assert_array_equal(out.gains, np.repeat([[2.0], [3.0], [5.0]], 6, axis=1))
    np.testing.assert_allclose(out.force, 2.0 * (QD - Q) + 5.0 * (QD_DOT - Q_DOT), rtol=1e-15)
