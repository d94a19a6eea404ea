"""The nominal inverse dynamics a model-based controller feeds forward (not in the paper):
the leg forces that carry the plant of the config, without the payload, along a desired
motion (Table 1's model; :mod:`dascs_repro.model.inverse_dynamics`, Kane's equations with
Cardan legs: the platform, the legs' swing and slide, and the drives if the plant has
them). The desired pose's angular velocity is omega_d = E(eta_d) eta_d' and its angular
acceleration alpha_d = E eta_d'' + E' eta_d', E' by central differences along the
samples (second order at the ends as well: error O(T_s^2)).

A controller's model may be wrong (``model_error``, issue 37 item 3): scale factors on the
platform's mass and inertia and on the legs' masses (each leg body's inertia scales with
its mass, as for a solid cylinder). Absent, or all 1: the exact model, the upper bound of
what a model-based baseline can reach.
"""

from __future__ import annotations

import numpy as np

from dascs_repro.model.geometry import Geometry, euler_rate_matrix, rotation_zyx
from dascs_repro.model.inverse_dynamics import PlatformMotion, mechanism, required_leg_forces

__all__ = ["MODEL_ERROR_KEYS", "with_model_error", "desired_motion", "nominal_leg_forces"]

#: The scale factors of a model error, each > 0, 1 (the exact model) when absent.
MODEL_ERROR_KEYS = ("platform_mass", "platform_inertia", "leg_mass")


def with_model_error(plant: dict, model_error: dict | None) -> dict:
    """The ``plant`` config as a model with ``model_error`` believes it: ``plant`` itself
    when ``model_error`` is None, else a copy with platform.mass, platform.inertia and the
    legs' cylinder_mass and piston_mass times ``platform_mass``, ``platform_inertia`` and
    ``leg_mass`` (the config layer has checked them: > 0, no other keys)."""
    if model_error is None:
        return plant
    mass, inertia, leg_mass = (float(model_error.get("platform_mass", 1.0)),
                               float(model_error.get("platform_inertia", 1.0)),
                               float(model_error.get("leg_mass", 1.0)))
    leg = plant["leg"]
    return {**plant,
            "platform": {**plant["platform"], "mass": mass * plant["platform"]["mass"],
                         "inertia": [inertia * v for v in plant["platform"]["inertia"]]},
            "leg": {**leg, "cylinder_mass": leg_mass * leg["cylinder_mass"],
                    "piston_mass": leg_mass * leg["piston_mass"]}}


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


def nominal_leg_forces(geometry: Geometry, plant: dict, t, pose, rate, acceleration,
                       model_error: dict | None = None):
    """The forces (N, shape (n, 6)) along the desired motion, the Cardan frames those of
    its first pose (as the plant takes them at t = 0), of ``plant`` as a model with
    ``model_error`` believes it (:func:`with_model_error`; None: the exact model)."""
    return required_leg_forces(mechanism(geometry, with_model_error(plant, model_error), pose[0]),
                               desired_motion(t, pose, rate, acceleration))
