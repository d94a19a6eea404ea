"""The plant's dynamics against an independent inverse dynamics (tests/inverse_dynamics.py).

Fast part: the hand-derived model itself -- its statics equal the package's virtual-work
statics, its leg kinematics reproduce the legs and their rates, and the forces it
computes deliver the power that its kinetic and potential energy take up.

Slow part: short closed-loop runs of the real runner (``run_closed_loop``) on the paper's
circle and on a rotation, each through the payload event (:data:`SHORT_RUN`: 1 s, the
40 kg payload at 0.5 s instead of 3 s, so that CI and ``make mutation`` stay fast). The platform's motion is read
from the plant at every control sample (pose, twist and the accelerations the solver
found). The state at t_k ends the solver step [t_(k-1), t_k], over which the runner held
force[k-1] with the payload present if t_(k-1) is at or after the payload time; the
inverse dynamics of that motion must give back force[k-1] (mass *and* inertia of the
payload, the gravity of every body, the Cardan joint's spin). Each run is made on ideal
legs and on legs with the drives of :data:`DRIVES` (issue 25): then force[k-1] must also
hold the reflected mass times the leg acceleration and the friction of the leg rate at
the end of the step, to the same TOLERANCE.
"""
import copy
from dataclasses import replace

import numpy as np
import pytest
import exudyn as exu

from dascs_repro.model.geometry import rotation_zyx
from dascs_repro.model.plant import StewartPlant
from dascs_repro.config.resolve import run_config
from dascs_repro.run.closed_loop import run_closed_loop
from dascs_repro.model.statics import static_leg_forces
from dascs_repro.model.trajectories import angular_velocity, desired_pose

from dascs_repro.model.inverse_dynamics import (PlatformMotion, kinetic_energy, leg_coordinates, leg_friction,
                              mechanism, potential_energy, required_leg_forces, with_payload)

pytestmark = pytest.mark.exudyn

#: A rotation the circle lacks: the issue's 8 / 8 / 15 deg at 1 Hz about the home pose.
ROTATION = {"type": "rotation", "amplitude_deg": [8.0, 8.0, 15.0], "frequency": 1.0,
            "center": [0.0, 0.0, 0.5]}
#: Scenario changes of the short runs: 0.5 s on the circle before the payload and 0.5 s
#: after it (shared with tests/model/test_second_formulation.py).
SHORT_RUN = {"duration": 1.0, "payload_time": 0.5}
#: Leg drives of the runs that check them (issue 25): friction stronger than the catalog
#: values of scenario paper_drives, and a rotor inertia that a 10 mm lead reflects as
#: m_r = 2.0e-5 (2 pi / 0.01)^2 = 7.9 kg, so that each term is far above TOLERANCE.
DRIVES = {"friction": {"coulomb": 40.0, "viscous": 100.0, "velocity_scale": 0.002},
          "actuator": {"rotor_inertia": 2.0e-5, "screw_lead": 0.01}}
#: Central-difference step of the fast checks, s: truncation O(DT^2 x third derivative)
#: ~ 1e-12 relative, rounding ~ 1e-16 / DT ~ 1e-10 relative.
DT = 1e-6
#: First samples after t = 0 in which generalized-alpha settles its accelerations: the
#: initial ones are computed with zero actuator force, the first step applies ~50-100 N.
START_UP = 0.05  # s
#: Residual bound inside START_UP, N: measured 0.17 N (circle) and 0.06 N (rotation),
#: an O(h) transient (0.024 N at a 0.5 ms step); 3x for other machines.
START_UP_TOLERANCE = 0.5
#: The same with the leg drives of :data:`DRIVES`, N: measured 0.27 N (circle) and 0.49 N
#: (rotation); the first step's force jump now also accelerates the reflected masses and
#: crosses the steep friction law near q' = 0. 3x. After START_UP the drives runs keep
#: TOLERANCE (measured 0.030 N and 0.020 N at most, RMS 1.7e-3 and 1.4e-3 N).
DRIVES_START_UP_TOLERANCE = 1.5
#: Residual bound everywhere else, N. Measured 0.027 N at most (RMS 0.6-2.1e-3 N): the
#: Newton-termination error of the configured solver (1.6e-4 N with 1e-11 Newton
#: tolerances) plus the generalized-alpha transient after the payload's jump in mass
#: (0.01-0.027 N within 50 ms). 4x for other machines; 1/13 of the smallest model error
#: this test must see, the payload's inertia on the circle (1.4 N; 4.6 N on the rotation).
TOLERANCE = 0.1


def _motion_along(trajectory, t):
    """PlatformMotion of a desired trajectory; angular acceleration by central differences."""
    def sample(times):
        pose, rate, acc = desired_pose(trajectory, times)
        return pose, rate, acc, angular_velocity(pose, rate)

    pose, rate, acc, omega = sample(t)
    alpha = (sample(t + DT)[3] - sample(t - DT)[3]) / (2 * DT)
    return PlatformMotion(pose[:, :3], rotation_zyx(pose[:, 3], pose[:, 4], pose[:, 5]),
                          rate[:, :3], omega, acc[:, :3], alpha)


def _combined(t):
    """The circle and the rotation at once: a motion in all six platform coordinates."""
    circle = dict(type="circle", radius=0.05, frequency=0.7, center=[0.0, 0.0, 0.0])
    rot = _motion_along(ROTATION, t)
    trans = _motion_along(circle, t)
    return PlatformMotion(rot.position + trans.position, rot.rotation,
                          rot.velocity + trans.velocity, rot.angular_velocity,
                          rot.acceleration + trans.acceleration, rot.angular_acceleration)


@pytest.fixture(scope="module")
def mech(config, geometry):
    return mechanism(geometry, config["plant"], geometry.home_pose)


@pytest.mark.parametrize("pose_offset", [np.zeros(6), [0.03, -0.02, 0.04, 0.1, -0.08, 0.2]])
@pytest.mark.parametrize("payload", [0.0, 40.0])
def test_statics_equal_virtual_work(config, geometry, mech, pose_offset, payload):
    """At rest the forces are the package's statics (virtual work of gravity, central
    differences of 1e-6: error ~1e-8 N; 1e-6 N allowed)."""
    pose = geometry.home_pose + np.asarray(pose_offset)
    zero = np.zeros((1, 3))
    rest = PlatformMotion(pose[None, :3], rotation_zyx(*pose[3:])[None], zero, zero, zero, zero)
    model = with_payload(mech, payload, [0.0, 0.0, 0.0])
    np.testing.assert_allclose(required_leg_forces(model, rest)[0],
                               static_leg_forces(geometry, config["plant"], pose, payload),
                               rtol=0, atol=1e-6)


def test_leg_coordinates_rebuild_the_legs_and_their_rates(mech):
    """d u(phi1, phi2) is the leg vector in C_i, and the rates are the derivatives of the
    coordinates (central differences: rounding ~1e-10 rad/s, measured 4e-10; 1e-8 allowed)."""
    t = np.linspace(0.0, 1.0, 11)
    (phi1, phi2, d), rates, accelerations = leg_coordinates(mech, _combined(t))
    u = np.stack([np.sin(phi2), -np.sin(phi1) * np.cos(phi2), np.cos(phi1) * np.cos(phi2)], -1)
    motion = _combined(t)
    legs = (np.einsum("njk,ik->nij", motion.rotation, mech.platform_joints)
            + motion.position[:, None, :] - mech.base_joints)
    np.testing.assert_allclose(np.einsum("ijk,nik->nij", mech.joint_frames, u * d[..., None]),
                               legs, rtol=0, atol=1e-15)
    for order, values in ((0, rates), (1, accelerations)):
        ahead, behind = (leg_coordinates(mech, _combined(t + s))[order] for s in (DT, -DT))
        for value, a, b in zip(values, ahead, behind):
            np.testing.assert_allclose(value, (a - b) / (2 * DT), rtol=0, atol=1e-8)


@pytest.mark.parametrize("drives", [False, True], ids=["ideal-legs", "drives"])
def test_leg_forces_deliver_the_power_the_energy_takes(config, geometry, drives):
    """sum_i F_i q_i' = d/dt (T + V) + sum_i F_f,i q_i' on a 6-DOF motion (Kane's equations
    against the energy of the same bodies, the reflected masses' m_r q'^2 / 2 included, and
    the friction's dissipation; central differences: measured 6e-8 W of 17 W, 1e-6 allowed)."""
    plant_cfg = {**config["plant"], **(DRIVES if drives else {})}
    t = np.linspace(0.05, 1.0, 20)
    model = with_payload(mechanism(geometry, plant_cfg, geometry.home_pose), 40.0,
                         [0.1333, 0.1333, 0.2])
    motion = _combined(t)
    forces = required_leg_forces(model, motion)
    _, (_, _, q_dot), _ = leg_coordinates(model, motion)
    power = np.sum((forces - leg_friction(model, q_dot)) * q_dot, axis=1)
    energy = [kinetic_energy(model, _combined(t + s)) + potential_energy(model, _combined(t + s))
              for s in (DT, -DT)]
    rate = (energy[0] - energy[1]) / (2 * DT)
    assert np.abs(power).max() > 10.0  # W: the motion does work (17 W)
    np.testing.assert_allclose(power, rate, rtol=0, atol=1e-6)


# -- the plant ------------------------------------------------------------------------

def short_paper_run(config, trajectory, controller, drives=None):
    """Run config of the paper scenario shortened to :data:`SHORT_RUN`, on ``trajectory``
    (None: the paper's circle), with the plant's ``drives`` (None: ideal legs)."""
    cfg = copy.deepcopy(config)
    cfg["plant"].update(drives or {})
    sc = cfg["scenarios"]["paper"]
    sc["duration"] = SHORT_RUN["duration"]
    sc["payload"]["time"] = SHORT_RUN["payload_time"]
    if trajectory is not None:
        sc["trajectory"] = trajectory
    return run_config(cfg, "paper", controller)


def _recorded_run(config, trajectory, controller, drives=None):
    """A short paper run with the platform's motion read from the plant at every control
    sample; also the six cylinders' orientations."""
    rc = short_paper_run(config, trajectory, controller, drives)
    samples = []
    read_state = StewartPlant.read_state

    def recording_read_state(plant):
        state = read_state(plant)
        node, mbs = plant.platform_node, plant.mbs
        samples.append((state,
                        mbs.GetNodeOutput(node, exu.OutputVariableType.Acceleration),
                        mbs.GetNodeOutput(node, exu.OutputVariableType.AngularAcceleration),
                        [mbs.GetObjectOutputBody(body, exu.OutputVariableType.RotationMatrix,
                                                 [0.0, 0.0, 0.0]).reshape(3, 3)
                         for body in plant.bodies[1::2]]))  # platform, (cylinder, piston) x 6
        return state

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(StewartPlant, "read_state", recording_read_state)
        series, _ = run_closed_loop(rc)
    assert len(samples) == len(series)
    states = [s[0] for s in samples]
    motion = PlatformMotion(*(np.array([getattr(s, name) for s in states]) for name in
                              ("position", "rotation", "velocity", "angular_velocity")),
                            np.array([s[1] for s in samples]), np.array([s[2] for s in samples]))
    return rc, series, motion, np.array([s[3] for s in samples])


@pytest.fixture(scope="module", params=[("circle", "DASCS"), ("rotation", "SMRAC"),
                                        ("circle-drives", "DASCS"), ("rotation-drives", "SMRAC")],
                ids=lambda p: "-".join(p))
def recorded(request, config, geometry):
    name, controller = request.param
    rc, series, motion, cylinders = _recorded_run(
        config, ROTATION if name.startswith("rotation") else None, controller,
        DRIVES if name.endswith("drives") else None)
    p0 = desired_pose(rc["trajectory"], 0.0)[0][0]
    mech = mechanism(geometry, rc["plant"], p0)
    return rc, series, motion, cylinders, mech


def _residual(rc, series, motion, mech, payload_inertia=None, payload_delay=0, gain=1.0,
              **changes):
    """required force(state k) - gain force[k-1] for k >= 1, shape (n - 1, 6); the payload
    is on during the step that starts at sample j >= its sample (+ ``payload_delay``);
    ``gain``: applied over commanded force; ``changes``: Mechanism fields of a model that
    differs from the plant."""
    payload = rc["payload"]
    inertia = payload["inertia"] if payload_inertia is None else payload_inertia
    mech = replace(mech, **changes)
    loaded = with_payload(mech, payload["mass"], inertia)
    first = int(round(payload["time"] / rc["sample_period"])) + payload_delay
    step = np.arange(len(series) - 1)  # the step [t_j, t_(j+1)] that led to state j + 1
    after = PlatformMotion(*(np.asarray(v)[1:] for v in vars(motion).values()))
    required = np.where((step >= first)[:, None], required_leg_forces(loaded, after),
                        required_leg_forces(mech, after))
    force = series[[f"force{i}" for i in range(1, 7)]].to_numpy()
    return required - gain * force[:-1], series["t"].to_numpy()[1:]


def test_recorded_forces_are_the_inverse_dynamics_of_the_recorded_motion(recorded):
    rc, series, motion, _, mech = recorded
    residual, t = _residual(rc, series, motion, mech)
    start = t <= START_UP
    start_up = START_UP_TOLERANCE if mech.friction is None else DRIVES_START_UP_TOLERANCE
    windows = {"start-up": (start, start_up),
               "before the payload": (~start & (t <= rc["payload"]["time"]), TOLERANCE),
               "after the payload": (t > rc["payload"]["time"], TOLERANCE)}
    for name, (window, tolerance) in windows.items():
        worst = np.abs(residual[window]).max(axis=1)
        assert worst.max() < tolerance, (
            f"{name}: max {worst.max():.3g} N at t = {t[window][np.argmax(worst)]:.3f} s, "
            f"RMS {np.sqrt(np.mean(residual[window] ** 2)):.3g} N (allowed {tolerance} N)")
    assert np.abs(series["force1"]).max() > 100.0  # N: the legs carry real loads


def test_the_check_sees_the_payload_inertia_and_its_timing(recorded):
    """The same residual with a model that drops the payload's inertia, or lands it one
    sample late, breaks TOLERANCE: the check has the power the mutations need."""
    rc, series, motion, _, mech = recorded
    no_inertia, t = _residual(rc, series, motion, mech, payload_inertia=[0.0, 0.0, 0.0])
    late, _ = _residual(rc, series, motion, mech, payload_delay=1)
    after = t > rc["payload"]["time"]
    assert np.abs(no_inertia[after]).max() > 5 * TOLERANCE  # measured 1.4 N / 4.6 N
    assert np.abs(late).max() > 100 * TOLERANCE  # measured 65 N / 24 N, one sample


def test_the_check_sees_each_drive_term(recorded):
    """On the runs with drives, a model without the reflected mass, or without either
    friction term, breaks TOLERANCE: the recorded thrust holds m_r q'' and F_f(q')."""
    rc, series, motion, _, mech = recorded
    if mech.friction is None:
        pytest.skip("a run on ideal legs")
    coulomb, viscous, scale = mech.friction
    for name, changes in {"reflected mass": {"reflected_mass": 0.0},
                          "Coulomb friction": {"friction": (0.0, viscous, scale)},
                          "viscous friction": {"friction": (coulomb, 0.0, scale)}}.items():
        residual, _ = _residual(rc, series, motion, mech, **changes)
        assert np.abs(residual).max() > 10 * TOLERANCE, name


def test_cylinders_turn_as_the_cardan_joint_of_the_model(recorded):
    """The plant's cylinders have the orientation C_i Rx(phi1) Ry(phi2) that the model
    derives from the platform pose (constraint residuals ~1e-10; 1e-8 allowed)."""
    _, _, motion, cylinders, mech = recorded
    (phi1, phi2, _), _, _ = leg_coordinates(mech, motion)
    zero, one = np.zeros_like(phi1), np.ones_like(phi1)
    c1, s1, c2, s2 = np.cos(phi1), np.sin(phi1), np.cos(phi2), np.sin(phi2)
    rx = np.stack([one, zero, zero, zero, c1, -s1, zero, s1, c1], -1).reshape(*phi1.shape, 3, 3)
    ry = np.stack([c2, zero, s2, zero, one, zero, -s2, zero, c2], -1).reshape(*phi1.shape, 3, 3)
    model = np.einsum("ijk,nikl->nijl", mech.joint_frames, rx @ ry)
    np.testing.assert_allclose(cylinders, model, rtol=0, atol=1e-8)
    assert np.abs(phi2).max() > 0.05  # rad: the legs really swing


def test_a_gain_error_applies_gain_times_the_recorded_command(config, geometry):
    """plant.actuator_gain = 1.2: the motion is the inverse dynamics of 1.2 times the
    recorded command (the command of eq. 15 is what the series records), not of the
    command itself."""
    gain = 1.2
    rc, series, motion, _ = _recorded_run(config, ROTATION, "SMRAC", {"actuator_gain": gain})
    mech = mechanism(geometry, rc["plant"], desired_pose(rc["trajectory"], 0.0)[0][0])
    residual, t = _residual(rc, series, motion, mech, gain=gain)
    assert np.abs(residual[t > START_UP]).max() < TOLERANCE
    as_commanded, _ = _residual(rc, series, motion, mech)
    assert np.abs(as_commanded[t > START_UP]).max() > 100 * TOLERANCE
