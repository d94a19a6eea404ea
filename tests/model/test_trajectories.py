"""Desired trajectories (dascs_repro.model.trajectories, eqs. 42-43): the paper's circle in
closed form, and every trajectory's analytic rates against its own finite differences."""
import numpy as np
import pytest

from dascs_repro.model.trajectories import desired_leg_motion, desired_pose, period

CIRCLE = {"type": "circle", "radius": 0.1, "frequency": 1.0, "center": [0.0, 0.0, 0.5]}
TRAJECTORIES = {
    "circle": CIRCLE,
    "helix": {"type": "helix", "radius": 0.05, "frequency": 1.0, "vertical_amplitude": 0.03,
              "vertical_frequency": 2.0, "center": [0.0, 0.0, 0.5]},
    "rotation": {"type": "rotation", "frequency": 1.0, "amplitude_deg": [5.0, 5.0, 10.0],
                 "center": [0.0, 0.0, 0.5]},
}


def test_the_circle_is_eq_42_and_43():
    t = np.linspace(0.0, 2.0, 41)
    pose, rate, acc = desired_pose(CIRCLE, t)
    np.testing.assert_allclose(pose[:, 0], 0.1 * np.cos(2 * np.pi * t), atol=1e-15)
    np.testing.assert_allclose(pose[:, 1], 0.1 * np.sin(2 * np.pi * t), atol=1e-15)
    np.testing.assert_array_equal(pose[:, 2], 0.5)
    np.testing.assert_array_equal(pose[:, 3:], 0.0)
    np.testing.assert_allclose(acc[:, :2], -(2 * np.pi) ** 2 * pose[:, :2], atol=1e-13)


@pytest.mark.parametrize("name", TRAJECTORIES)
def test_rates_are_the_derivatives_of_the_pose_and_of_the_leg_lengths(name, geometry):
    """Central differences at dt = 1e-5 s agree with the analytic rates to O(dt^2)."""
    t = np.linspace(0.1, 1.9, 37)
    dt = 1e-5
    pose, rate, acc = desired_pose(TRAJECTORIES[name], t)
    ahead, behind = (desired_pose(TRAJECTORIES[name], t + s)[0] for s in (dt, -dt))
    np.testing.assert_allclose(rate, (ahead - behind) / (2 * dt), atol=1e-8)
    rate_ahead, rate_behind = (desired_pose(TRAJECTORIES[name], t + s)[1] for s in (dt, -dt))
    np.testing.assert_allclose(acc, (rate_ahead - rate_behind) / (2 * dt), atol=1e-7)
    q, q_dot, q_ddot = desired_leg_motion(geometry, pose, rate, acc)
    legs = [desired_leg_motion(geometry, *desired_pose(TRAJECTORIES[name], t + s))
            for s in (dt, -dt)]
    np.testing.assert_allclose(q_dot, (legs[0][0] - legs[1][0]) / (2 * dt), atol=1e-8)
    np.testing.assert_allclose(q_ddot, (legs[0][1] - legs[1][1]) / (2 * dt), atol=1e-6)


@pytest.mark.parametrize("name", TRAJECTORIES)
def test_each_trajectory_repeats_after_its_period(name):
    cfg = TRAJECTORIES[name]
    t = np.linspace(0.0, 3.0, 301)
    repeat = period(cfg)
    later, _, _ = desired_pose(cfg, t + 7 * repeat)
    np.testing.assert_allclose(later, desired_pose(cfg, t)[0], atol=1e-12)
    shorter, _, _ = desired_pose(cfg, t + 0.9 * repeat)
    assert np.abs(shorter - desired_pose(cfg, t)[0]).max() > 1e-3


@pytest.mark.parametrize(("frequency", "vertical", "expected"),
                         [(1.0, 2.0, 1.0), (2.0, 1.0, 1.0), (1.0, 3.0, 1.0), (2.0, 3.0, None),
                          (1.0, np.sqrt(2.0), None)])
def test_a_helix_repeats_only_when_one_frequency_is_a_multiple_of_the_other(
        frequency, vertical, expected):
    cfg = {**TRAJECTORIES["helix"], "frequency": frequency, "vertical_frequency": vertical}
    assert period(cfg) == expected
