"""The controller contract (dascs_repro.control.contract): the built-in types keep it
(step is the law's update, gains() its gains by name), forces are checked for their shape,
and gains() is recorded as lists of numbers."""

from __future__ import annotations

import numpy as np
import pytest

from dascs_repro.control.contract import ContractError, checked_forces, recorded_gains
from dascs_repro.control.controllers import SMRAC
from dascs_repro.control.registry import make_controller

TS = 1e-3
Q_D = np.full(6, 0.6)
ZERO = np.zeros(6)


def test_a_built_in_controller_keeps_the_contract(config):
    """step(t, ...) is the law's update(...).force; gains() its gains by name."""
    common = config["controllers"]["common"]
    a, b = (make_controller({"type": "smrac"}, common, TS) for _ in range(2))
    assert isinstance(a, SMRAC) and a.gains() == {}
    q = Q_D + 1e-4 * np.arange(6)
    forces = a.step(0.0, q, ZERO, Q_D, ZERO, ZERO)
    out = b.update(q, ZERO, Q_D, ZERO, ZERO)
    np.testing.assert_array_equal(forces, out.force)
    assert list(a.gains()) == ["f", "k0", "k1", "a", "b", "c"]
    np.testing.assert_array_equal(a.gains()["k0"], out.gains[1])
    pid = make_controller(config["controllers"]["PID"], None, TS)
    pid.step(0.0, q, ZERO, Q_D, ZERO, ZERO)
    assert pid.gains()["kp"].tolist() == [config["controllers"]["PID"]["kp"]] * 6
    assert recorded_gains(pid)["kd"] == [config["controllers"]["PID"]["kd"]] * 6
    assert recorded_gains(object()) is None


def test_a_python_type_is_built_only_with_a_class_loader(config):
    """control loads no files: the factory builds a python: type by the class load gives."""
    entry = config["controllers"]["SlidingMode"]
    with pytest.raises(ValueError, match="needs load"):
        make_controller(entry, None, TS)
    built = make_controller(entry, None, TS, load=lambda kind: lambda params, ts: (params, ts))
    assert built == ({k: v for k, v in entry.items() if k != "type"}, TS)


def test_forces_are_six_numbers():
    with pytest.raises(ContractError, match=r"shape \(2, 6\)"):
        checked_forces(np.zeros((2, 6)))
    with pytest.raises(ContractError, match="not six numbers"):
        checked_forces({"a": 1})
    forces = np.ones(6)
    assert checked_forces(forces) is forces
