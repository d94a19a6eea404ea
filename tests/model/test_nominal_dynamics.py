"""The feedforward of the model-based baseline (dascs_repro.model.nominal_dynamics): the
inverse dynamics along the desired motion equals the one along the same motion with the
angular acceleration taken exactly (central differences of omega at 1e-6 s), and at rest
it is the statics by virtual work."""
import numpy as np
import pytest

from dascs_repro.model.inverse_dynamics import mechanism, required_leg_forces
from dascs_repro.model.nominal_dynamics import nominal_leg_forces
from dascs_repro.model.statics import static_leg_forces
from dascs_repro.model.trajectories import desired_pose
from model.test_inverse_dynamics import ROTATION, _motion_along

#: The paper's circle (1 Hz, 0.1 m) and a rotation of the platform (8, 8, 15 deg, 1 Hz).
MOTIONS = {"circle": {"type": "circle", "radius": 0.1, "frequency": 1.0,
                      "center": [0.0, 0.0, 0.5]}, "rotation": ROTATION}
#: The configured sample period, s: E' by central differences over it is O(T_s^2).
TS = 1e-3


@pytest.mark.parametrize("motion", MOTIONS)
def test_the_feedforward_is_the_inverse_dynamics_of_the_desired_motion(config, geometry, motion):
    t = np.arange(0.1, 1.1, TS)
    pose, rate, acc = desired_pose(MOTIONS[motion], t)
    exact = required_leg_forces(mechanism(geometry, config["plant"], pose[0]),
                                _motion_along(MOTIONS[motion], t))
    feedforward = nominal_leg_forces(geometry, config["plant"], t, pose, rate, acc)
    assert np.abs(exact).max() > 50.0   # N: the motion needs real forces
    np.testing.assert_allclose(feedforward, exact, rtol=0, atol=1e-3)   # N


def test_at_rest_it_is_the_statics(config, geometry):
    pose = np.tile(geometry.home_pose + [0.01, -0.02, 0.0, 0.05, 0.0, 0.1], (3, 1))
    zero = np.zeros_like(pose)
    np.testing.assert_allclose(
        nominal_leg_forces(geometry, config["plant"], np.arange(3) * TS, pose, zero, zero),
        [static_leg_forces(geometry, config["plant"], p) for p in pose], rtol=1e-7, atol=1e-6)
