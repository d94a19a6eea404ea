"""The multibody plant linearised at a pose, in leg space: leg force (N) -> leg length (m).

Near a pose held still by the static actuator forces f_0, the plant in leg coordinates
q (which are generalized coordinates of the 6-DOF mechanism away from singular poses) is

    M dq'' + D dq' + K dq = df,

with M, D, K the leg-space mass, damping and stiffness matrices (6 x 6). The actuator
forces are exactly the generalized forces conjugate to q (virtual work f . dq), so no
input matrix appears.

* M (and D) come from Exudyn: ``mbs.ComputeLinearizedSystem(...,
  projectIntoConstraintNullspace=True, returnConstraintNullspace=True)`` returns the
  mass matrix N M_x N^T on the six null-space directions N (rows) of the constraint
  Jacobian; with A = dq/dz the leg-length changes along those directions (6 x 6),
  M = A^-T (N M_x N^T) A^-1, likewise D.
* K is gravity's: the Hessian of the gravitational potential V(q), computed as
  df_0/dq from the virtual-work statics (:func:`~dascs_repro.model.statics.static_leg_forces`),
  f_0 = dV/dq. Exudyn's projected stiffness N K_x N^T is not used: it omits the
  curvature of the constraints (lambda . C_xx), so it is zero at the assembled state
  (lambda = 0) and, at the static equilibrium, a third to a fifth of the exact Hessian.
  K is small against a position loop's gains (hundreds of N/m against 1e5) and
  indefinite: a platform on its legs is an inverted pendulum.
"""

from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import numpy as np
from exudyn.rigidBodyUtilities import EulerParameters2RotationMatrix

from dascs_repro.model.geometry import Geometry, pose_jacobian
from dascs_repro.model.plant import StewartPlant, build_plant
from dascs_repro.model.statics import static_leg_forces
from dascs_repro.model.trajectories import desired_pose

__all__ = ["LegSpaceModel", "linearize", "circle_poses"]

#: Central-difference step of the leg-length changes along the null-space directions
#: (dimensionless: those directions are unit vectors of the coordinates); q is smooth,
#: the error is O(step^2).
NULL_SPACE_STEP = 1e-6
#: Central-difference step of the static forces over the pose (m or rad), larger than
#: the statics' own gradient step so that its rounding (~1e-8 N) stays near 1e-4 N/m;
#: the truncation error is ~1e-3 N/m (forces that vary over 0.1 m), on entries of 1e2.
STIFFNESS_STEP = 1e-4


@dataclass(frozen=True)
class LegSpaceModel:
    """The plant linearised at one pose, in leg space.

    Attributes
    ----------
    pose : ndarray, shape (6,)
        x, y, z, roll, pitch, yaw (m, rad).
    payload_mass : float
        kg carried by the platform (0: none).
    mass : ndarray, shape (6, 6)
        M, kg (symmetric positive definite).
    damping : ndarray, shape (6, 6)
        D, N s/m (zero for the ideal legs).
    stiffness : ndarray, shape (6, 6)
        K, N/m, gravity's (symmetric, indefinite).
    """

    pose: np.ndarray
    payload_mass: float
    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray


def linearize(geometry: Geometry, plant_cfg: dict, pose, payload: dict | None = None
              ) -> LegSpaceModel:
    """Linearise the Exudyn plant at ``pose``, with or without the payload.

    Parameters
    ----------
    geometry : Geometry
    plant_cfg : dict
        The ``plant`` block of the config (as :func:`~dascs_repro.model.plant.build_plant`).
    pose : array_like, shape (6,)
        m, rad; the platform at rest there.
    payload : dict, optional
        ``mass`` (kg) and ``inertia`` (shape (3,), kg m^2) of a payload carried at the
        platform's centre of mass (a scenario's ``payload``); None: none.

    Returns
    -------
    LegSpaceModel
    """
    pose = np.asarray(pose, dtype=float)
    plant = build_plant(geometry, plant_cfg, pose, np.zeros(3), np.zeros(3))
    payload_mass = float(payload["mass"]) if payload else 0.0
    if payload:
        plant.add_payload(payload_mass, payload["inertia"])
    mass, _, damping, _, null_space = plant.mbs.ComputeLinearizedSystem(
        exu.SimulationSettings(), projectIntoConstraintNullspace=True,
        returnConstraintNullspace=True)
    to_legs = np.linalg.inv(_leg_changes(plant, null_space))
    return LegSpaceModel(pose, payload_mass, to_legs.T @ mass @ to_legs,
                         to_legs.T @ damping @ to_legs,
                         _gravity_stiffness(geometry, plant_cfg, pose, payload_mass))


def circle_poses(trajectory_cfg: dict, n_poses: int) -> np.ndarray:
    """``n_poses`` poses equally spaced in time over one period of a circle trajectory
    (eq. 42), the first at t = 0: shape (n_poses, 6), m and rad."""
    t = np.arange(n_poses) / (n_poses * float(trajectory_cfg["frequency"]))
    return desired_pose(trajectory_cfg, t)[0]


def _leg_changes(plant: StewartPlant, null_space: np.ndarray) -> np.ndarray:
    """A = dq/dz: the leg-length changes along the null-space directions, shape (6, 6).

    The leg lengths follow from the platform node's coordinates alone (position and
    Euler parameters: q_i = |p + R a_i - b_i|); ``null_space`` has shape (6, n_ODE2).
    """
    mbs, node = plant.mbs, plant.platform_node
    start = mbs.GetNodeODE2Index(node)
    reference = np.asarray(mbs.GetNodeParameter(node, "referenceCoordinates"), dtype=float)
    current = np.asarray(mbs.systemData.GetODE2Coordinates())[start:start + 7]
    geometry = plant.geometry

    def lengths(coordinates):
        x = reference + coordinates
        legs = (geometry.platform_joints @ EulerParameters2RotationMatrix(x[3:]).T + x[:3]
                - geometry.base_joints)
        return np.linalg.norm(legs, axis=1)

    step = NULL_SPACE_STEP * null_space[:, start:start + 7]
    return np.column_stack([(lengths(current + d) - lengths(current - d)) / (2 * NULL_SPACE_STEP)
                            for d in step])


def _gravity_stiffness(geometry: Geometry, plant_cfg: dict, pose: np.ndarray,
                       payload_mass: float) -> np.ndarray:
    """K = df_0/dq = (df_0/dp) J_p^-1, N/m, shape (6, 6): f_0 the static leg forces,
    J_p = dq/dp the pose Jacobian."""
    d_forces = np.empty((6, 6))
    for k in range(6):
        dp = np.zeros(6)
        dp[k] = STIFFNESS_STEP
        d_forces[:, k] = (static_leg_forces(geometry, plant_cfg, pose + dp, payload_mass)
                          - static_leg_forces(geometry, plant_cfg, pose - dp, payload_mass)
                          ) / (2 * STIFFNESS_STEP)
    return d_forces @ np.linalg.inv(pose_jacobian(geometry, pose))

