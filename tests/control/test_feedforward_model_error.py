"""PID_FF with a wrong model (issue 37 item 3; dascs_repro.model.nominal_dynamics
with_model_error, dascs_repro.config.motion_plan): no model error, or all scales 1, gives
the exact model's forces bit for bit; held still, the forces are linear in the masses, so
the scales act on them in closed form; the plan carries the controller's own model."""
import copy

import numpy as np
import pytest

from dascs_repro.config.motion_plan import motion_plan
from dascs_repro.config.resolve import run_config
from dascs_repro.model.geometry import pose_jacobian
from dascs_repro.model.inverse_dynamics import mechanism, required_leg_forces
from dascs_repro.model.nominal_dynamics import (MODEL_ERROR_KEYS, desired_motion,
                                                nominal_leg_forces, with_model_error)
from dascs_repro.model.trajectories import desired_pose

#: The configured sample period, s.
TS = 1e-3
#: The paper's circle, 1 Hz, 0.1 m: a motion with real inertial forces.
CIRCLE = {"type": "circle", "radius": 0.1, "frequency": 1.0, "center": [0.0, 0.0, 0.5]}
#: A rotation of the platform (8, 8, 15 deg, 1 Hz): its angular acceleration needs the
#: platform's inertia.
ROTATION = {"type": "rotation", "amplitude_deg": [8.0, 8.0, 15.0], "frequency": 1.0,
            "center": [0.0, 0.0, 0.5]}
#: A model 20 % heavy, the issue's example.
HEAVY = 1.2
#: Relative tolerance of two float sums of the same terms in another order (a few ulps
#: of the largest term, ~1e-16 each, on forces of order 100 N).
ROUNDING = 1e-12


def _circle(n: int = 200):
    t = np.arange(n) * TS
    return (t, *desired_pose(CIRCLE, t))


def _still(geometry, n: int = 3):
    pose = np.tile(geometry.home_pose + [0.01, -0.02, 0.0, 0.05, 0.0, 0.1], (n, 1))
    return np.arange(n) * TS, pose, np.zeros_like(pose), np.zeros_like(pose)


@pytest.mark.parametrize("model_error", [None, {}, dict.fromkeys(MODEL_ERROR_KEYS, 1.0)],
                         ids=["absent", "empty", "all-1"])
def test_no_model_error_is_the_exact_model_bit_for_bit(config, geometry, model_error):
    t, pose, rate, acc = _circle()
    exact = required_leg_forces(mechanism(geometry, config["plant"], pose[0]),
                                desired_motion(t, pose, rate, acc))
    forces = nominal_leg_forces(geometry, config["plant"], t, pose, rate, acc, model_error)
    assert np.array_equal(forces, exact)


def test_all_masses_heavier_scale_the_forces_held_still(config, geometry):
    # at rest only gravity acts, sum_bodies m_b g dz_b/dpose, linear in every mass
    still = _still(geometry)
    exact = nominal_leg_forces(geometry, config["plant"], *still)
    heavy = nominal_leg_forces(geometry, config["plant"], *still,
                               {"platform_mass": HEAVY, "leg_mass": HEAVY})
    np.testing.assert_allclose(heavy, HEAVY * exact, rtol=ROUNDING, atol=0)


def test_a_heavier_platform_adds_its_extra_weight_through_the_statics(config, geometry):
    # J_p^T dF = (0, 0, (1.2 - 1) m_p g, 0, 0, 0): the platform's centre of mass is the
    # pose's origin, so its extra weight is a pure force along z; the legs are unchanged
    t, pose, rate, acc = _still(geometry)
    plant = config["plant"]
    extra = (HEAVY - 1.0) * plant["platform"]["mass"] * plant["gravity"]
    expected = np.linalg.solve(pose_jacobian(geometry, pose[0]).T, [0, 0, extra, 0, 0, 0])
    difference = (nominal_leg_forces(geometry, plant, t, pose, rate, acc,
                                     {"platform_mass": HEAVY})
                  - nominal_leg_forces(geometry, plant, t, pose, rate, acc))
    assert np.abs(expected).max() > 1.0   # N: the check is not of zeros
    # tolerance: rounding of ~100 N forces (1e-12 relative) against dF of ~2 N
    np.testing.assert_allclose(difference, np.tile(expected, (3, 1)), rtol=0, atol=1e-9)


def test_the_platform_inertia_acts_only_in_motion(config, geometry):
    plant = config["plant"]
    inertia = {"platform_inertia": HEAVY}
    still = _still(geometry)
    np.testing.assert_array_equal(nominal_leg_forces(geometry, plant, *still, inertia),
                                  nominal_leg_forces(geometry, plant, *still))
    t = np.arange(200) * TS
    moving = (t, *desired_pose(ROTATION, t))
    change = np.abs(nominal_leg_forces(geometry, plant, *moving, inertia)
                    - nominal_leg_forces(geometry, plant, *moving)).max()
    assert change > 0.01   # N


def test_the_model_error_changes_a_copy_not_the_plant(config):
    plant = copy.deepcopy(config["plant"])
    model = with_model_error(plant, {"platform_mass": 2.0, "platform_inertia": 3.0,
                                     "leg_mass": 0.5})
    assert plant == config["plant"]
    assert model["platform"]["mass"] == 2.0 * plant["platform"]["mass"]
    assert model["platform"]["inertia"] == [3.0 * v for v in plant["platform"]["inertia"]]
    assert model["leg"]["cylinder_mass"] == 0.5 * plant["leg"]["cylinder_mass"]
    assert model["leg"]["piston_mass"] == 0.5 * plant["leg"]["piston_mass"]
    assert model["leg"]["cylinder_length"] == plant["leg"]["cylinder_length"]


def test_the_plan_carries_the_controllers_own_model(config, geometry):
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 0.2
    exact = motion_plan(run_config(cfg, "paper", "PID_FF"))
    cfg["controllers"]["PID_FF"]["model_error"] = {"platform_mass": HEAVY}
    plan = motion_plan(run_config(cfg, "paper", "PID_FF"))
    expected = nominal_leg_forces(geometry, cfg["plant"], plan.t, plan.pose, plan.rate,
                                  plan.acceleration, {"platform_mass": HEAVY})
    assert np.array_equal(plan.nominal_forces, expected)
    assert not np.array_equal(plan.nominal_forces, exact.nominal_forces)


def test_the_plan_s_model_takes_the_drives_of_its_model_drive(config):
    """On the drives of `paper_drives`, PID_FF's model believes them (the run's plant);
    with `model_drive` naming none, its forces are those of the ideal legs of `paper`, bit
    for bit, as the verdicts' draws keep the model on the undrawn drive."""
    cfg = copy.deepcopy(config)
    for name in ("paper", "paper_drives"):
        cfg["scenarios"][name]["duration"] = 0.2
    on_drives = motion_plan(run_config(cfg, "paper_drives", "PID_FF"))
    ideal = motion_plan(run_config(cfg, "paper", "PID_FF"))
    cfg["controllers"]["PID_FF"]["model_drive"] = {"friction": None, "actuator": None}
    believed = motion_plan(run_config(cfg, "paper_drives", "PID_FF"))
    assert np.array_equal(believed.nominal_forces, ideal.nominal_forces)
    assert not np.allclose(on_drives.nominal_forces, ideal.nominal_forces)
