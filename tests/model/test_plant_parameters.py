"""The assembled plant's parameters against their closed forms (no time integration).

Every body's mass, inertia and gravity load, its placement at a tilted initial pose, and
the payload event, read back from the Exudyn model. Mutation testing showed that the
short closed-loop checks cannot see the cylinders' axial inertia or the initial
orientation (the test trajectories start level); these checks can. Exact up to the
rounding of the formulas (1e-12 relative allowed).
"""
import copy

import exudyn as exu
import numpy as np
import pytest

from dascs_repro.model.geometry import leg_lengths, leg_vectors, rotation_zyx
from dascs_repro.model.plant import build_plant

from dascs_repro.model.inverse_dynamics import PlatformMotion, kinetic_energy, mechanism, potential_energy

pytestmark = pytest.mark.exudyn

#: Inside the workspace, with all three angles non-zero and different.
TILTED = np.array([0.02, -0.03, 0.52, 0.06, -0.04, 0.09])


def _cylinder(mass, length, radius):
    """Exudyn's inertia 6-vector [Ixx, Iyy, Izz, Iyz, Ixz, Ixy] of a solid cylinder along z."""
    transverse = mass * (3 * radius**2 + length**2) / 12.0
    return [transverse, transverse, mass * radius**2 / 2.0, 0.0, 0.0, 0.0]


@pytest.fixture
def plant(config, geometry):
    """Function-scoped (50 ms): mutmut attributes a test to the code it runs itself, so a
    plant built once for the module would hide build_plant from the later tests."""
    return build_plant(geometry, config["plant"], TILTED, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])


def _bodies(plant):
    return [plant.mbs.GetObject(body) for body in plant.bodies]


def test_masses_and_inertias_are_the_closed_forms(config, plant):
    leg = config["plant"]["leg"]
    platform = config["plant"]["platform"]
    expected = [(platform["mass"], [*platform["inertia"], 0.0, 0.0, 0.0])]
    for _ in range(6):
        expected.append((leg["cylinder_mass"], _cylinder(
            leg["cylinder_mass"], leg["cylinder_length"], leg["cylinder_radius"])))
        expected.append((leg["piston_mass"], _cylinder(
            leg["piston_mass"], leg["piston_length"], leg["piston_radius"])))
    for body, (mass, inertia) in zip(_bodies(plant), expected, strict=True):
        assert body["mass"] == pytest.approx(mass, rel=1e-12)
        np.testing.assert_allclose(body["inertia"], inertia, rtol=1e-12, atol=0)
        np.testing.assert_array_equal(body["centerOfMass"], [0.0, 0.0, 0.0])


def test_gravity_acts_on_every_body(config, plant):
    mbs = plant.mbs
    loads = [mbs.GetLoad(i) for i in range(mbs.systemData.NumberOfLoads())]
    loaded = sorted(int(mbs.GetMarker(load["markerNumber"])["bodyNumber"]) for load in loads
                    if load["loadType"] == "MassProportional")
    assert loaded == sorted(map(int, plant.bodies))
    for load in loads:
        np.testing.assert_array_equal(load["loadVector"], [0.0, 0.0, -config["plant"]["gravity"]])


def test_bodies_start_on_the_initial_pose(config, geometry, plant):
    """Platform at the pose; cylinder COM at b_i + n L_c / 2 and piston COM at
    a_i - n L_p / 2, both turned so that their z axis is the leg axis n."""
    leg = config["plant"]["leg"]
    get = plant.mbs.GetNodeOutput
    nodes = [body["nodeNumber"] for body in _bodies(plant)]
    np.testing.assert_allclose(get(nodes[0], exu.OutputVariableType.Position), TILTED[:3],
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(get(nodes[0], exu.OutputVariableType.RotationMatrix).reshape(3, 3),
                               rotation_zyx(*TILTED[3:]), rtol=0, atol=1e-15)
    legs = leg_vectors(geometry, TILTED)
    n = legs / np.linalg.norm(legs, axis=1, keepdims=True)
    for i in range(6):
        for node, com in ((nodes[1 + 2 * i], geometry.base_joints[i] + n[i] * leg["cylinder_length"] / 2),
                          (nodes[2 + 2 * i], geometry.base_joints[i] + legs[i]
                           - n[i] * leg["piston_length"] / 2)):
            np.testing.assert_allclose(get(node, exu.OutputVariableType.Position), com,
                                       rtol=0, atol=1e-15)
            axes = get(node, exu.OutputVariableType.RotationMatrix).reshape(3, 3)
            np.testing.assert_allclose(axes[:, 2], n[i], rtol=0, atol=1e-15)
            np.testing.assert_allclose(axes.T @ axes, np.eye(3), rtol=0, atol=1e-15)


def test_payload_adds_its_mass_and_each_moment(config, geometry):
    platform = config["plant"]["platform"]
    plant = build_plant(geometry, copy.deepcopy(config["plant"]), geometry.home_pose,
                        [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    assert not plant.payload_added
    plant.add_payload(40.0, [0.1, 0.2, 0.3])  # three different moments
    body = plant.mbs.GetObject(plant.platform)
    assert body["mass"] == pytest.approx(platform["mass"] + 40.0, rel=1e-15)
    np.testing.assert_allclose(body["inertia"],
                               [*(np.add(platform["inertia"], [0.1, 0.2, 0.3])), 0.0, 0.0, 0.0],
                               rtol=1e-15, atol=0)
    assert plant.payload_added is True


def test_actuators_measure_the_leg_lengths(geometry, plant):
    np.testing.assert_allclose(plant.measured_leg_lengths(), leg_lengths(geometry, TILTED),
                               rtol=0, atol=1e-15)


def test_mechanical_energy_is_that_of_the_hand_model(config, geometry):
    """At a moving initial state the plant's kinetic + potential energy equals the
    independent model's (dascs_repro.model.inverse_dynamics; the legs start without spin, as the
    Cardan model does at its reference), to rounding."""
    velocity, omega = np.array([0.3, -0.2, 0.1]), np.array([0.4, -0.3, 0.5])
    moving = build_plant(geometry, config["plant"], TILTED, velocity, omega)
    mech = mechanism(geometry, config["plant"], TILTED)
    zero = np.zeros((1, 3))
    motion = PlatformMotion(TILTED[None, :3], rotation_zyx(*TILTED[3:])[None], velocity[None],
                            omega[None], zero, zero)
    expected = kinetic_energy(mech, motion)[0] + potential_energy(mech, motion)[0]
    assert kinetic_energy(mech, motion)[0] > 1.0  # J: the bodies move
    assert moving.mechanical_energy() == pytest.approx(expected, rel=1e-12)
