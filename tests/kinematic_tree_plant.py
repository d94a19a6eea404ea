"""A second Exudyn formulation of the Stewart platform (test-only cross-check).

``dascs_repro.model.plant`` models the mechanism in redundant coordinates: 13 rigid bodies
(91 ODE2 unknowns) held together by 18 joints and 13 Euler-parameter constraints (97
algebraic unknowns). Here the same mechanism is built from minimal coordinates: each leg
is an ``ObjectKinematicTree`` rooted at its base joint b_i with three joints --
RevoluteX, RevoluteY (the Cardan joint, axes c1 and c2 of ``plant.leg_frame``) and
PrismaticZ (the piston, coordinate = leg length) -- and only the platform is a rigid
body, closed to the six legs by six spherical joints: 6 x 3 + 7 = 25 ODE2 and
6 x 3 + 1 = 19 algebraic unknowns. The actuator force is the prismatic joint's
generalized force, which acts on the piston and, reversed, on the cylinder along the leg
axis, as the plant's spring-damper does.

:func:`build_kinematic_tree_plant` has the signature of ``plant.build_plant`` and returns
an object with the interface the closed-loop runner uses, so that
``dascs_repro.run.closed_loop.run_closed_loop`` can drive either formulation unchanged.
"""

from __future__ import annotations

import exudyn as exu
import exudyn.itemInterface as eii
import exudyn.utilities as exu_util
import numpy as np

from dascs_repro.model.geometry import Geometry, rotation_zyx
from dascs_repro.model.plant import StewartPlant

from dascs_repro.model.inverse_dynamics import PlatformMotion, leg_coordinates, mechanism

__all__ = ["KinematicTreePlant", "build_kinematic_tree_plant"]

#: Joints of one leg tree, from the base: the Cardan joint's two axes, then the piston.
LEG_JOINTS = (exu.JointType.RevoluteX, exu.JointType.RevoluteY, exu.JointType.PrismaticZ)


class KinematicTreePlant:
    """Six leg trees and a platform body, with the runner's plant interface.

    The state sensor (:meth:`read_state`: pose and twist of the platform node, leg lengths
    from them), the payload event (the platform body's mass and inertia raised) and the
    DOF count are borrowed from ``StewartPlant``: both formulations share the platform
    body, so a comparison under one controller isolates the model of the legs and joints.
    The actuator input is this formulation's own.
    """

    read_state = StewartPlant.read_state
    add_payload = StewartPlant.add_payload
    degrees_of_freedom = StewartPlant.degrees_of_freedom

    def __init__(self, system_container, mbs, geometry, platform, trees, platform_cfg):
        self.system_container = system_container
        self.mbs = mbs
        self.geometry = geometry
        self.platform = platform
        self.platform_node = mbs.GetObject(platform)["nodeNumber"]
        self.trees = trees
        self.tree_nodes = [mbs.GetObject(tree)["nodeNumber"] for tree in trees]
        self.platform_mass = float(platform_cfg["mass"])
        self.platform_inertia = np.asarray(platform_cfg["inertia"], dtype=float)
        self.payload_added = False

    def set_leg_forces(self, forces) -> None:
        """Actuator forces (N, positive pushing) as the prismatic joints' forces."""
        for tree, force in zip(self.trees, np.asarray(forces, dtype=float).tolist()):
            self.mbs.SetObjectParameter(tree, "jointForceVector", [0.0, 0.0, force])

    def joint_coordinates(self) -> np.ndarray:
        """(phi1, phi2, leg length) of every leg tree, shape (6, 3)."""
        return np.array([self.mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates)
                         for node in self.tree_nodes])

    def unknowns(self) -> tuple[int, int]:
        """Numbers of ODE2 and algebraic unknowns of the assembled system."""
        data = self.mbs.systemData
        return data.GetODE2Coordinates().size, data.GetAECoordinates().size


def _leg_tree(mbs, b, frame, d0, rates0, leg_cfg, gravity):
    """One leg: massless Cardan cross, cylinder on RevoluteY, piston on PrismaticZ."""
    inertias, coms, masses = exu.Matrix3DList(), exu.Vector3DList(), []
    transformations, offsets = exu.Matrix3DList(), exu.Vector3DList()
    bodies = ((0.0, 0.0, 0.0, 0.0),  # the cross of the Cardan joint carries no mass
              (leg_cfg["cylinder_mass"], leg_cfg["cylinder_length"], leg_cfg["cylinder_radius"],
               leg_cfg["cylinder_length"] / 2.0),
              (leg_cfg["piston_mass"], leg_cfg["piston_length"], leg_cfg["piston_radius"],
               -leg_cfg["piston_length"] / 2.0))  # the piston's frame sits at a_i
    for j, (mass, length, radius, com) in enumerate(bodies):
        transverse = mass * (3 * radius**2 + length**2) / 12.0
        inertias.Append(np.diag([transverse, transverse, mass * radius**2 / 2.0]))
        coms.Append([0.0, 0.0, com])
        masses.append(mass)
        transformations.Append(frame if j == 0 else np.eye(3))
        offsets.Append([0.0, 0.0, 0.0])
    node = mbs.AddNode(eii.NodeGenericODE2(
        referenceCoordinates=[0.0, 0.0, 0.0], initialCoordinates=[0.0, 0.0, d0],
        initialCoordinates_t=list(rates0), numberOfODE2Coordinates=3))
    return mbs.AddObject(eii.ObjectKinematicTree(
        nodeNumber=node, gravity=gravity, baseOffset=b, jointTypes=list(LEG_JOINTS),
        linkParents=[-1, 0, 1], jointTransformations=transformations, jointOffsets=offsets,
        linkInertiasCOM=inertias, linkCOMs=coms, linkMasses=masses,
        jointForceVector=[0.0, 0.0, 0.0], visualization=eii.VObjectKinematicTree(show=False)))


def build_kinematic_tree_plant(geometry: Geometry, plant_cfg: dict, initial_pose,
                               initial_velocity, initial_angular_velocity):
    """The mechanism of ``plant.build_plant`` (same arguments) in minimal coordinates."""
    gravity = [0.0, 0.0, -float(plant_cfg["gravity"])]
    pose = np.asarray(initial_pose, dtype=float)
    R0 = rotation_zyx(*pose[3:])
    v0 = np.asarray(initial_velocity, dtype=float)
    w0 = np.asarray(initial_angular_velocity, dtype=float)
    mech = mechanism(geometry, plant_cfg, pose)
    still = np.zeros((1, 3))
    (_, _, d0), rates0, _ = leg_coordinates(mech, PlatformMotion(
        pose[None, :3], R0[None], v0[None], w0[None], still, still))
    rates0 = np.stack(rates0, axis=-1)[0]  # (6 legs, 3): phi1', phi2', d'

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    platform_cfg = plant_cfg["platform"]
    platform = mbs.CreateRigidBody(
        referencePosition=pose[:3], referenceRotationMatrix=R0, initialVelocity=v0,
        initialAngularVelocity=w0, gravity=gravity,
        inertia=exu_util.RigidBodyInertia(
            mass=float(platform_cfg["mass"]), inertiaTensor=np.diag(platform_cfg["inertia"])))
    trees = []
    for i in range(6):
        tree = _leg_tree(mbs, geometry.base_joints[i], mech.joint_frames[i], d0[0, i],
                         rates0[i], plant_cfg["leg"], gravity)
        top = mbs.AddMarker(eii.MarkerKinematicTreeRigid(objectNumber=tree, linkNumber=2,
                                                         localPosition=[0.0, 0.0, 0.0]))
        joint = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=platform,
                                                  localPosition=geometry.platform_joints[i]))
        mbs.AddObject(eii.ObjectJointSpherical(markerNumbers=[top, joint],
                                               visualization=eii.VObjectJointSpherical(show=False)))
        trees.append(tree)
    mbs.Assemble()
    return KinematicTreePlant(system_container, mbs, geometry, platform, trees, platform_cfg)
