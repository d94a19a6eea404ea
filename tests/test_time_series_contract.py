"""Every column and metadata key of a closed-loop run against its definition (DESIGN.md).

A 0.2 s run of the real runner, with the plant's state and the forces it receives
recorded at the plant boundary: the pose columns are the plant's pose, q and qdot its leg
lengths and rates, qd the inverse kinematics (eq. 41) of the desired pose, qe = qd - q
(eq. 6), eps eq. (7) of them, and force what the plant was given. Mutation testing found
these columns unchecked by the fast tests (e.g. ``qe = qd + q`` survived). The circle runs
at 0.7 Hz so that the start pose differs from the pose one second later; a second case
steps the solver twice per control sample, and a third adds a first-order actuator lag
(``plant.actuator_time_constant``), whose applied forces are checked against the exact
step response tau F' = F_cmd - F. (Starting at rest is not covered: with the configured
gains both controllers fail within 5 ms from rest.)
"""
import copy
import time
from importlib import metadata

import numpy as np
import pytest

from dascs_repro.geometry import geometry_from_config, leg_lengths
from dascs_repro.plant import StewartPlant
from dascs_repro.simulate import RECORDED_PACKAGES, TIME_SERIES_COLUMNS, run_closed_loop, run_config
from dascs_repro.trajectories import desired_pose

pytestmark = pytest.mark.dynamics

LEGS = range(1, 7)
POSE = ("x", "y", "z", "roll", "pitch", "yaw")


def _run(config, solver_step, time_constant):
    cfg = copy.deepcopy(config)
    sc = cfg["scenarios"]["paper"]
    sc["duration"] = 0.2
    sc["trajectory"] = dict(sc["trajectory"], frequency=0.7)
    sc["payload"]["time"] = 0.1
    cfg["solver"]["step"] = solver_step
    cfg["plant"]["actuator_time_constant"] = time_constant
    rc = run_config(cfg, "paper", "DASCS")
    states, forces = [], []
    read_state, set_leg_forces = StewartPlant.read_state, StewartPlant.set_leg_forces

    def recording_read_state(plant):
        states.append(read_state(plant))
        return states[-1]

    def recording_set_leg_forces(plant, value):
        forces.append(np.array(value, dtype=float))
        set_leg_forces(plant, value)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(StewartPlant, "read_state", recording_read_state)
        patch.setattr(StewartPlant, "set_leg_forces", recording_set_leg_forces)
        start = time.perf_counter()
        series, meta = run_closed_loop(rc)
        elapsed = time.perf_counter() - start
    return rc, series, meta, states, np.array(forces), elapsed


@pytest.mark.parametrize("solver_step, time_constant", [(0.001, None), (0.0005, None),
                                                        (0.0005, 0.0002)])
def test_columns_and_metadata_are_their_definitions(config, solver_step, time_constant):
    rc, series, meta, states, applied, elapsed = _run(config, solver_step, time_constant)
    n = int(round(rc["duration"] / rc["sample_period"]))
    assert list(series.columns) == list(TIME_SERIES_COLUMNS) and len(series) == n
    assert all(series[c].dtype == float for c in TIME_SERIES_COLUMNS)
    assert len(states) == n  # the controller runs once per sample only
    command = series[[f"force{i}" for i in LEGS]].to_numpy()
    if time_constant is None:  # ideal: the command, once per sample
        np.testing.assert_array_equal(applied, command)
    else:  # the lag advances every solver step on the command held over the sample
        held = np.repeat(command, int(round(rc["sample_period"] / solver_step)), axis=0)
        expected = [held[0]]
        for value in held[1:]:
            expected.append(value + (expected[-1] - value) * np.exp(-solver_step / time_constant))
        np.testing.assert_allclose(applied, expected, rtol=1e-13, atol=1e-9)
    t = series["t"].to_numpy()
    np.testing.assert_array_equal(t, np.arange(n) * rc["sample_period"])
    pose_d = desired_pose(rc["trajectory"], t)[0]
    np.testing.assert_array_equal(series[[f"{p}_d" for p in POSE]].to_numpy(), pose_d)
    np.testing.assert_allclose(series[list(POSE)].to_numpy(), [s.pose for s in states],
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(series[list(POSE)].to_numpy()[0], pose_d[0], rtol=0, atol=1e-12)
    geometry = geometry_from_config(rc["plant"]["geometry"])
    qd = series[[f"qd{i}" for i in LEGS]].to_numpy()
    q = series[[f"q{i}" for i in LEGS]].to_numpy()
    qe = series[[f"qe{i}" for i in LEGS]].to_numpy()
    np.testing.assert_allclose(qd, leg_lengths(geometry, pose_d), rtol=0, atol=1e-14)
    np.testing.assert_array_equal(q, [s.q for s in states])
    np.testing.assert_array_equal(series[[f"qdot{i}" for i in LEGS]].to_numpy(),
                                  [s.q_dot for s in states])
    np.testing.assert_array_equal(qe, qd - q)
    np.testing.assert_allclose(series[[f"eps{i}" for i in LEGS]].to_numpy(),
                               qe / qd - np.roll(qe / qd, -1, axis=1), rtol=0, atol=1e-15)
    assert np.abs(states[0].q_dot).max() > 0.05  # m/s: on the circle from t = 0

    assert meta["run_config"] == rc and meta["payload"] == rc["payload"]
    assert meta["sensor_noise"] == rc["sensor_noise"] and meta["legs"] == rc["plant"]["leg"]
    assert meta["versions"] == {"python": meta["versions"]["python"],
                                **{p: metadata.version(p) for p in RECORDED_PACKAGES}}
    assert meta["solver_statistics"]["dof"] == 6
    np.testing.assert_array_equal(meta["base_joints"], geometry.base_joints)
    np.testing.assert_array_equal(meta["platform_joints"], geometry.platform_joints)
    assert 0.0 < meta["wall_time_s"] <= elapsed
