"""The plant linearised in leg space (issue 36, item 5): Exudyn's null-space mass matrix
mapped to leg space, gravity's stiffness."""
import numpy as np
import pytest

from dascs_repro.model.geometry import forward_kinematics, leg_lengths
from dascs_repro.model.linearization import circle_poses, linearize
from dascs_repro.model.plant import build_plant
from dascs_repro.model.statics import potential_energy

pytestmark = pytest.mark.exudyn

#: Issue 36 quotes the checked start to three significant figures: half a unit of the
#: last quoted digit is the rounding it allows.
QUOTED = {"diagonal": (12.5, 14.1, 0.05), "eigenvalues": (3.39, 29.3, (0.005, 0.05))}


@pytest.fixture(scope="module")
def paper(config):
    return config["scenarios"]["paper"]


@pytest.fixture(scope="module")
def start(config, geometry, paper):
    """At the paper scenario's start (t = 0 on its circle: x = 0.1 m), no payload."""
    return linearize(geometry, config["plant"], circle_poses(paper["trajectory"], 1)[0])


@pytest.fixture(scope="module")
def over_the_circle(config, geometry, paper):
    """Four poses a quarter period apart, each without and with the 40 kg payload."""
    return [[linearize(geometry, config["plant"], pose, payload) for pose in
             circle_poses(paper["trajectory"], 4)] for payload in (None, paper["payload"])]


def test_the_start_pose_gives_the_issues_leg_space_mass(start):
    """Diagonal 12.5-14.1 kg, eigenvalues 3.39-29.3 kg (issue 36, as an independent Kane
    model gives)."""
    np.testing.assert_allclose(start.pose, [0.1, 0, 0.5, 0, 0, 0], atol=1e-15)
    diagonal, eigenvalues = np.diag(start.mass), np.linalg.eigvalsh(start.mass)
    low, high, tol = QUOTED["diagonal"]
    assert abs(diagonal.min() - low) <= tol and abs(diagonal.max() - high) <= tol
    low, high, (tol_low, tol_high) = QUOTED["eigenvalues"]
    assert abs(eigenvalues.min() - low) <= tol_low
    assert abs(eigenvalues.max() - high) <= tol_high


def test_mass_is_symmetric_positive_definite_and_stiffness_symmetric(over_the_circle):
    """M to rounding (1e-12 of its norm); K to its finite differences' error, 1e-5 of
    its norm (~1e-3 N/m: truncation of the 1e-4 step on forces that vary over 0.1 m)."""
    for model in [m for row in over_the_circle for m in row]:
        scale_m, scale_k = np.abs(model.mass).max(), np.abs(model.stiffness).max()
        assert np.abs(model.mass - model.mass.T).max() <= 1e-12 * scale_m
        assert np.linalg.eigvalsh(model.mass).min() > 0
        assert np.abs(model.stiffness - model.stiffness.T).max() <= 1e-5 * scale_k


def test_kinetic_energy_of_a_twist_is_that_of_the_leg_space_mass(config, geometry, start):
    """1/2 q'^T M q' equals the Exudyn model's own kinetic energy for a platform twist
    (energy minus the potential at rest), to 1e-9 relative: M holds every body."""
    velocity, omega = np.array([0.05, -0.02, 0.03]), np.array([0.2, -0.1, 0.3])
    moving = build_plant(geometry, config["plant"], start.pose, velocity, omega)
    at_rest = build_plant(geometry, config["plant"], start.pose, np.zeros(3), np.zeros(3))
    kinetic = moving.mechanical_energy() - at_rest.mechanical_energy()
    q_dot = moving.read_state().q_dot
    assert 0.5 * q_dot @ start.mass @ q_dot == pytest.approx(kinetic, rel=1e-9)


def test_stiffness_is_the_hessian_of_gravity_in_leg_coordinates(config, geometry, start):
    """K = d^2 V / dq^2, by second differences of V through the forward kinematics (an
    independent route: no pose Jacobian, no static forces); step 1e-4 m, so the
    differences' error is ~1e-3 N/m on entries of hundreds."""
    q0, h = leg_lengths(geometry, start.pose), 1e-4

    def energy(q):
        pose = forward_kinematics(geometry, q, start.pose)
        return potential_energy(geometry, config["plant"], pose)

    steps = h * np.eye(6)
    hessian = np.array([[(energy(q0 + a + b) - energy(q0 + a - b) - energy(q0 - a + b)
                          + energy(q0 - a - b)) / (4 * h * h) for b in steps] for a in steps])
    np.testing.assert_allclose(start.stiffness, hessian, atol=1e-2)
    assert np.abs(start.stiffness).max() > 10.0  # gravity's term is there, and small:
    assert np.abs(start.stiffness).max() < 1e-2 * config["controllers"]["PID"]["kp"]


def test_the_payload_raises_the_lightest_modal_mass(over_the_circle):
    """Issue 36: 3.3 -> 4.1 kg, the least over the circle (quoted to two figures)."""
    lightest = [min(np.linalg.eigvalsh(m.mass).min() for m in row) for row in over_the_circle]
    assert lightest[0] == pytest.approx(3.3, abs=0.05)
    assert lightest[1] == pytest.approx(4.1, abs=0.05)
    assert all(m.payload_mass == 40.0 for m in over_the_circle[1])
