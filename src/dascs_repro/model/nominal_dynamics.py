"""The nominal inverse dynamics a model-based controller feeds forward (not in the paper):
the leg forces that carry the plant of the config, without the payload, along a desired
motion (Table 1's model; :mod:`dascs_repro.model.inverse_dynamics`, Kane's equations with
Cardan legs: the platform, the legs' swing and slide, and the drives if the plant has
them). The desired pose's angular velocity is omega_d = E(eta_d) eta_d' and its angular
acceleration alpha_d = E eta_d'' + E' eta_d', E' by central differences along the
samples (second order at the ends as well: error O(T_s^2)).
"""

from __future__ import annotations

import numpy as np

from dascs_repro.model.geometry import Geometry, euler_rate_matrix, rotation_zyx
from dascs_repro.model.inverse_dynamics import PlatformMotion, mechanism, required_leg_forces

__all__ = ["desired_motion", "nominal_leg_forces"]


def desired_motion(t, pose, rate, acceleration) -> PlatformMotion:
    """The platform motion of a desired pose, its rate and acceleration (each (n, 6): x,
    y, z, roll, pitch, yaw) at the sample times ``t`` (n,)."""
    E = euler_rate_matrix(pose)
    omega = np.einsum("nij,nj->ni", E, rate[:, 3:])
    E_dot = np.gradient(E, t, axis=0, edge_order=2)
    alpha = (np.einsum("nij,nj->ni", E, acceleration[:, 3:])
             + np.einsum("nij,nj->ni", E_dot, rate[:, 3:]))
    return PlatformMotion(pose[:, :3], rotation_zyx(pose[:, 3], pose[:, 4], pose[:, 5]),
                          rate[:, :3], omega, acceleration[:, :3], alpha)


def nominal_leg_forces(geometry: Geometry, plant: dict, t, pose, rate, acceleration):
    """The forces (N, shape (n, 6)) along the desired motion, the Cardan frames those of
    its first pose (as the plant takes them at t = 0)."""
    return required_leg_forces(mechanism(geometry, plant, pose[0]),
                               desired_motion(t, pose, rate, acceleration))
